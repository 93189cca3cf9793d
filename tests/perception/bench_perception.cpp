// Median time of ElevationMap::fuse for one default depth-camera frame (64 x 48)
// over a ramp-and-step terrain. Not a test; prints one line.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/camera/depth_camera.hpp"
#include "engine/core/profiler.hpp"
#include "engine/perception/elevation_map.hpp"
#include "engine/sim/terrain.hpp"

using namespace terrace;

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 500;
  Terrain t;
  TerrainFeature plane;
  plane.type = TerrainFeature::Type::Plane;
  TerrainFeature ramp;
  ramp.type = TerrainFeature::Type::Ramp;
  ramp.origin = {2.0, 0.0, 0.0};
  ramp.slope_deg = 15.0;
  TerrainFeature step;
  step.type = TerrainFeature::Type::Box;
  step.center = {0.8, 0.0, 0.05};
  step.size = {0.6, 2.0, 0.1};
  t.features = {plane, ramp, step};
  const TerrainModel model(t);
  DepthCamera cam(terrainMesh(model), CameraIntrinsics{}, DepthNoise{0.002, 0.01}, 1);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const double p = 30.0 * M_PI / 180.0;
  T.linear().col(2) = Eigen::Vector3d(std::cos(p), 0, -std::sin(p));
  T.linear().col(0) = Eigen::Vector3d(0, -1, 0);
  T.linear().col(1) = T.linear().col(2).cross(T.linear().col(0));
  ElevationMap map;
  std::vector<float> depth;
  std::vector<Eigen::Vector3f> pts;
  std::vector<double> ms;
  int fused = 0;
  for (int i = 0; i < frames; ++i) {
    T.translation() = Eigen::Vector3d(-1.0 + 0.002 * i, 0.0, 0.5);
    cam.render(T, depth);
    cam.pointCloud(depth, pts);
    const Time ti = i * 10 * kMillisecond;
    map.recenter(T.translation().x(), T.translation().y());
    map.predict(ti);
    const double t0 = Profiler::nowMs();
    fused = map.fuse(ti, T, pts);
    ms.push_back(Profiler::nowMs() - t0);
  }
  std::sort(ms.begin(), ms.end());
  std::printf("bench_perception: %d frames 64x48, fuse median %.4f ms, p90 %.4f ms, min %.4f ms, %zu points / %d fused last frame\n",
              frames, ms[ms.size() / 2], ms[ms.size() * 9 / 10], ms.front(), pts.size(), fused);
  return 0;
}
