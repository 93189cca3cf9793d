// Median render + point-cloud time per frame of the default depth camera
// (64 x 48) over a ramp-and-step terrain. Not a test; prints one line.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/camera/depth_camera.hpp"
#include "engine/core/profiler.hpp"
#include "engine/sim/terrain.hpp"
#include "tests/camera/scenes.hpp"

using namespace terrace;

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 500;
  const Terrain t = fixtures::rampAndStep();
  const TerrainModel model(t);
  DepthCamera cam(terrainMesh(model), CameraIntrinsics{}, DepthNoise{0.002, 0.01}, 1);
  std::vector<float> depth;
  std::vector<Eigen::Vector3f> pts;
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    const Eigen::Isometry3d T = fixtures::tilted({-1.0 + 0.002 * i, 0.0, 0.5}, 30.0);
    const double t0 = Profiler::nowMs();
    cam.render(T, depth);
    cam.pointCloud(depth, pts);
    ms.push_back(Profiler::nowMs() - t0);
  }
  std::sort(ms.begin(), ms.end());
  std::printf("bench_camera: %d frames 64x48, median %.3f ms, p90 %.3f ms, min %.3f ms, %zu points last frame\n",
              frames, ms[ms.size() / 2], ms[ms.size() * 9 / 10], ms.front(), pts.size());
  return 0;
}
