#pragma once
// The trunk's depth cameras as the scenario mounts them: the sensor side
// renders them from the simulated base pose into foxglove.RawImage messages
// ("16UC1" depth in millimetres, 0 = no return: what a RealSense D435 sends);
// the stack side turns such messages back into metres and camera-frame point
// clouds with the same mounts. Millimetre integers also keep the logs small:
// a noisy float32 image is incompressible, its 1 mm quantization is not.
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "engine/camera/depth_camera.hpp"
#include "engine/core/time.hpp"
#include "engine/msgs/foxglove/RawImage.pb.h"
#include "engine/scenario/scenario.hpp"

namespace terrace {

class ArchiveWriter;
class ArchiveReader;

extern const char* const kDepthEncoding;  // "16UC1"

struct CameraMount {
  std::string name;
  std::string topic;                                             // /sensors/depth/<name>
  Eigen::Isometry3d base_T_camera = Eigen::Isometry3d::Identity();  // optical frame (z along the view, x right, y down)
  CameraIntrinsics intrinsics;
  DepthNoise noise;
};

// Mounts of a scenario's cameras, in the scenario's order.
std::vector<CameraMount> cameraMounts(const PerceptionSpec& spec);

// A depth image message of `depth` [m] (k.width x k.height, NaN = no return)
// taken at t, rounded to whole millimetres (1 mm .. 65.535 m).
foxglove::RawImage depthImageMessage(const CameraMount& mount, Time t, const std::vector<float>& depth);
// The depth values of a message in metres (NaN = no return); false (and `why`
// says which field) when it does not match the mount: encoding, size, step or
// data length.
bool depthFromMessage(const foxglove::RawImage& msg, const CameraMount& mount, std::vector<float>& depth, std::string& why);

class CameraRig {
 public:
  // One DepthCamera per mount over the terrain's triangles; each draws its noise
  // from its own stream, derived from `seed` and the camera's name.
  CameraRig(const TerrainModel& terrain, const std::vector<CameraMount>& mounts, std::uint64_t seed);

  const std::vector<CameraMount>& mounts() const { return mounts_; }
  // Renders every camera from the base pose (world <- base), in mount order.
  void render(const Eigen::Isometry3d& world_T_base, Time t, std::vector<foxglove::RawImage>& images);

  // Snapshot state (engine/core/archive.hpp): each camera's, in mount order.
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("CameraRig");
    for (const auto& c : s.cameras_) a(*c);
  }

 private:
  std::vector<CameraMount> mounts_;
  std::vector<std::unique_ptr<DepthCamera>> cameras_;
  std::vector<float> depth_;
};

}  // namespace terrace
