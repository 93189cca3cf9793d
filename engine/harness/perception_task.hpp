#pragma once
// The stack's perception task (20 Hz; seed §67.2 perception thread): the
// newest depth image of every camera and the robot's pose in, one perception
// update out, published at start + modelled latency as two messages of the
// same stamp, delivered at the same instant (the seed's double buffer):
//   /perception/map       foxglove.Grid — every cell layer (see kMapLayers),
//                         every perception.map_every-th update
//   /perception/planes    foxglove.SceneUpdate — each plane's boundary and
//                         convex foothold regions as line loops, its normal
//                         as an arrow (replaces the previous update's)
//   /perception/snapshot  terrace.PerceptionOutput — status, counters,
//                         planes with convex foothold regions, torso reference
//                         height, and the XXH3-128 of the grid's cell data.
// Pose: the estimated base pose (/estimation/state) when the stack has an
// estimator, otherwise the simulator's (/sim/ground_truth). An image is fused
// once: images not newer than the last fused one of their camera are skipped.
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/camera/camera_rig.hpp"
#include "engine/core/engine.hpp"
#include "engine/msgs/foxglove/Grid.pb.h"
#include "engine/msgs/foxglove/SceneUpdate.pb.h"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/perception/perception_pipeline.hpp"
#include "engine/robot/robot_model.hpp"

namespace terrace {

PerceptionConfig perceptionConfig(const PerceptionSpec& spec);

// The cell layers of /perception/map, in field order.
struct MapLayer {
  const char* name;
  const char* unit;
};
extern const std::array<MapLayer, 11> kMapLayers;

// The grid message of a snapshot (frame "world", pose = the outer corner of cell (0, 0)).
foxglove::Grid mapGrid(const PerceptionSnapshot& s);
// The planes for Foxglove's 3D panel: delete everything older, then one entity
// per plane (id "plane/<index>").
foxglove::SceneUpdate planeScene(const PerceptionSnapshot& s);
// What the MPC solves against (/perception/terrain): the snapshot's ground
// heights, obstacle heights, SDF and every plane's foothold regions.
TerrainMap terrainMessage(const PerceptionSnapshot& s);
// Names of the set PerceptionStatus bits.
std::vector<std::string> perceptionFlagNames(std::uint32_t status);

// Estimates the bus keeps for the perception task to fuse each image with the
// pose at its capture time (400 Hz: 0.5 s, past the seed's 50 ms budget and a
// delayed camera's lag).
constexpr std::size_t kPoseHistoryDepth = 200;

// The estimated pose (world <- base) at an image's capture time: interpolated
// (position linearly, orientation by slerp) between the two estimates the bus
// keeps on `estimate` around `stamp`, the nearest one outside them; `fallback`
// when none is kept.
Eigen::Isometry3d estimatedPoseAt(const Bus& bus, TopicId estimate, Time stamp, const Eigen::Isometry3d& fallback);

struct PerceptionTopics {
  std::vector<TopicId> depth;  // one per camera, in mount order
  TopicId pose = 0;            // /estimation/state or /sim/ground_truth
  bool pose_is_estimate = true;
  TopicId map = 0, planes = 0, snapshot = 0;  // outputs
  TopicId terrain = 0;                        // the MPC's terrain (0: no MPC reads it)
  TopicId map_frame = 0;                      // the localization's map-to-odom transform (0: identity)
};

class PerceptionTask {
 public:
  PerceptionTask(const RobotModel& model, const PerceptionSpec& spec, const PerceptionTopics& topics);

  void run(TaskContext& ctx);
  // At a release: the pose and the new images from the bus; the returned work
  // fuses them, analyses the map and publishes (Engine::addConcurrentTask).
  Engine::TaskFn prepare(TaskContext& ctx);
  // The analysis's cell loops over two threads (PerceptionPipeline::setSplit).
  void setSplit(bool split) { pipeline_.setSplit(split); }

  // Snapshot state (engine/core/archive.hpp); one image stamp per camera.
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("perception");
    a(s.pipeline_, s.updates_);
    for (auto& t : s.last_image_) a(t);
  }

 private:
  // Pose (world <- base) and the feet of the newest pose message; false before the first.
  bool pose(const Bus& bus, Eigen::Isometry3d& world_T_base, std::array<Eigen::Vector2d, 4>& feet,
            std::array<double, 4>& feet_z) const;

  struct Images {
    std::uint32_t used = 0, rejected = 0;
    std::string problem;  // the first rejected image's
  };
  // Fuses the clouds, analyses the map and publishes; map_frame: x, y, z, yaw (null: identity).
  void update(TaskContext& ctx, const Eigen::Isometry3d& world_T_base, const std::array<Eigen::Vector2d, 4>& feet,
              const std::array<double, 4>& feet_z, const std::vector<CloudView>& clouds, const Images& images,
              const std::array<double, 4>* map_frame);

  const RobotModel& model_;
  std::vector<CameraMount> mounts_;
  PerceptionTopics topics_;
  PerceptionPipeline pipeline_;
  int map_every_;
  std::uint64_t updates_ = 0;
  std::vector<Time> last_image_;  // stamp of the last fused image per camera, -1 = none
  std::vector<std::vector<float>> depth_;
  std::vector<std::vector<Eigen::Vector3f>> points_;
};

}  // namespace terrace
