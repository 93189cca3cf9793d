#pragma once
// The trunk's depth cameras as the scenario mounts them: the sensor side
// renders them from the simulated base pose into foxglove.RawImage messages
// (depth in metres, "32FC1", NaN = no return); the stack side turns such
// messages back into camera-frame point clouds with the same mounts.
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "engine/camera/depth_camera.hpp"
#include "engine/core/time.hpp"
#include "engine/msgs/foxglove/RawImage.pb.h"
#include "engine/scenario/scenario.hpp"

namespace terrace {

struct CameraMount {
  std::string name;
  std::string topic;                                             // /sensors/depth/<name>
  Eigen::Isometry3d base_T_camera = Eigen::Isometry3d::Identity();  // optical frame (z along the view, x right, y down)
  CameraIntrinsics intrinsics;
  DepthNoise noise;
};

// Mounts of a scenario's cameras, in the scenario's order.
std::vector<CameraMount> cameraMounts(const PerceptionSpec& spec);

// A depth image message of `depth` (k.width x k.height) taken at t.
foxglove::RawImage depthImageMessage(const CameraMount& mount, Time t, const std::vector<float>& depth);
// The depth values of a message; false (and `why` says which field) when it does
// not match the mount: encoding, size, step or data length.
bool depthFromMessage(const foxglove::RawImage& msg, const CameraMount& mount, std::vector<float>& depth, std::string& why);

class CameraRig {
 public:
  // One DepthCamera per mount over the terrain's triangles; each draws its noise
  // from its own stream, derived from `seed` and the camera's name.
  CameraRig(const TerrainModel& terrain, const std::vector<CameraMount>& mounts, std::uint64_t seed);

  const std::vector<CameraMount>& mounts() const { return mounts_; }
  // Renders every camera from the base pose (world <- base), in mount order.
  void render(const Eigen::Isometry3d& world_T_base, Time t, std::vector<foxglove::RawImage>& images);

  void save(ArchiveWriter& out) const;
  void load(ArchiveReader& in);

 private:
  std::vector<CameraMount> mounts_;
  std::vector<std::unique_ptr<DepthCamera>> cameras_;
  std::vector<float> depth_;
};

}  // namespace terrace
