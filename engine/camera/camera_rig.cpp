#include "engine/camera/camera_rig.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "engine/camera/terrain_mesh.hpp"
#include "engine/core/archive.hpp"
#include "engine/core/rng.hpp"

namespace terrace {

const char* const kDepthEncoding = "16UC1";

std::vector<CameraMount> cameraMounts(const PerceptionSpec& spec) {
  // Camera body (x forward, y left, z up) <- optical (z forward, x right, y down).
  Eigen::Matrix3d body_R_optical;
  body_R_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  std::vector<CameraMount> out;
  for (const CameraSpec& c : spec.cameras) {
    CameraMount m;
    m.name = c.name;
    m.topic = "/sensors/depth/" + c.name;
    const double d = M_PI / 180.0;
    const Eigen::Matrix3d base_R_body = (Eigen::AngleAxisd(c.rpy_deg[2] * d, Eigen::Vector3d::UnitZ()) *
                                         Eigen::AngleAxisd(c.rpy_deg[1] * d, Eigen::Vector3d::UnitY()) *
                                         Eigen::AngleAxisd(c.rpy_deg[0] * d, Eigen::Vector3d::UnitX()))
                                            .toRotationMatrix();
    m.base_T_camera.linear() = base_R_body * body_R_optical;
    m.base_T_camera.translation() = Eigen::Vector3d(c.position[0], c.position[1], c.position[2]);
    m.intrinsics = CameraIntrinsics::fromFov(c.width, c.height, c.hfov_deg, c.vfov_deg, c.near, c.far);
    m.noise.stddev_per_m2 = c.noise_stddev_per_m2;
    m.noise.dropout = c.dropout;
    out.push_back(m);
  }
  return out;
}

foxglove::RawImage depthImageMessage(const CameraMount& mount, Time t, const std::vector<float>& depth) {
  foxglove::RawImage m;
  m.mutable_timestamp()->set_seconds(t / kSecond);
  m.mutable_timestamp()->set_nanos(static_cast<std::int32_t>(t % kSecond));
  m.set_frame_id(mount.name);
  m.set_width(static_cast<std::uint32_t>(mount.intrinsics.width));
  m.set_height(static_cast<std::uint32_t>(mount.intrinsics.height));
  m.set_encoding(kDepthEncoding);
  m.set_step(static_cast<std::uint32_t>(mount.intrinsics.width * sizeof(std::uint16_t)));
  std::vector<std::uint16_t> mm(depth.size(), 0);
  for (std::size_t i = 0; i < depth.size(); ++i)
    if (std::isfinite(depth[i])) mm[i] = static_cast<std::uint16_t>(std::clamp(std::lround(depth[i] * 1000.0), 1L, 65535L));
  // x86-64 and every supported target are little-endian, as 16UC1 requires.
  m.set_data(reinterpret_cast<const char*>(mm.data()), mm.size() * sizeof(std::uint16_t));
  return m;
}

bool depthFromMessage(const foxglove::RawImage& msg, const CameraMount& mount, std::vector<float>& depth, std::string& why) {
  const auto W = static_cast<std::uint32_t>(mount.intrinsics.width), H = static_cast<std::uint32_t>(mount.intrinsics.height);
  if (msg.encoding() != kDepthEncoding) why = "encoding '" + msg.encoding() + "' (expected " + kDepthEncoding + ")";
  else if (msg.width() != W || msg.height() != H)
    why = "size " + std::to_string(msg.width()) + "x" + std::to_string(msg.height()) + " (expected " + std::to_string(W) + "x" +
          std::to_string(H) + ")";
  else if (msg.step() != W * sizeof(std::uint16_t)) why = "step " + std::to_string(msg.step());
  else if (msg.data().size() != static_cast<std::size_t>(W) * H * sizeof(std::uint16_t))
    why = "data of " + std::to_string(msg.data().size()) + " bytes";
  else {
    depth.resize(static_cast<std::size_t>(W) * H);
    for (std::size_t i = 0; i < depth.size(); ++i) {
      std::uint16_t mm;
      std::memcpy(&mm, msg.data().data() + 2 * i, sizeof mm);
      depth[i] = mm == 0 ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(mm * 1e-3);
    }
    return true;
  }
  return false;
}

CameraRig::CameraRig(const TerrainModel& terrain, const std::vector<CameraMount>& mounts, std::uint64_t seed) : mounts_(mounts) {
  const TriangleMesh mesh = terrainMesh(terrain);
  for (std::size_t i = 0; i < mounts_.size(); ++i)
    cameras_.push_back(std::make_unique<DepthCamera>(mesh, mounts_[i].intrinsics, mounts_[i].noise, deriveSeed(seed, "camera/" + mounts_[i].name)));
}

void CameraRig::render(const Eigen::Isometry3d& world_T_base, Time t, std::vector<foxglove::RawImage>& images) {
  images.clear();
  for (std::size_t i = 0; i < mounts_.size(); ++i) {
    cameras_[i]->render(world_T_base * mounts_[i].base_T_camera, depth_);
    images.push_back(depthImageMessage(mounts_[i], t, depth_));
  }
}


}  // namespace terrace
