#pragma once
// Shared by the perception tests: noise-free rendered frames fused into a map.
#include "engine/perception/elevation_map.hpp"
#include "engine/sim/terrain.hpp"
#include "tests/camera/scene_fixtures.hpp"

namespace terrace::fixtures {

// Renders one noise-free frame per pose and fuses it, one predict per frame (10 Hz).
inline void mapFrames(const TerrainModel& model, ElevationMap& map, const std::vector<Eigen::Isometry3d>& poses) {
  DepthCamera cam(terrainMesh(model), CameraIntrinsics{}, DepthNoise{}, 1);
  std::vector<float> depth;
  std::vector<Eigen::Vector3f> pts;
  Time t = 0;
  for (const Eigen::Isometry3d& T : poses) {
    cam.render(T, depth);
    cam.pointCloud(depth, pts);
    map.predict(t);
    EXPECT_GT(map.fuse(t, T, pts), 0);
    t += 100 * kMillisecond;
  }
}

}  // namespace terrace::fixtures
