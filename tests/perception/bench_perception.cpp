// Perception timings on this machine; not a test. Prints:
//  1. the median time of ElevationMap::fuse for one depth-camera frame (212 x 120, the courses'
//     cameras: a RealSense D435 downsampled) over a ramp-and-step terrain;
//  2. for a robot walking over that terrain with a front and a rear camera (one 212 x 120 frame each per
//     update, 100 x 100 cells): the medians of the map update (predict + recenter + fuse of both clouds),
//     of the analysis stages (steppability, segmentation, SDF + obstacle heights) on the same map, and
//     of PerceptionPipeline::update as a whole (both parts plus building the snapshot) — issue 10's
//     target is ≤ 3 ms for map update + steppability + segmentation (with foothold regions) + SDF;
//     on one thread, then with the analysis's cell loops split over two (the same layers).
// Usage: bench_perception [fuse_frames=500] [updates=100]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/camera/depth_camera.hpp"
#include "engine/core/profiler.hpp"
#include "engine/perception/elevation_map.hpp"
#include "engine/perception/perception_pipeline.hpp"
#include "engine/perception/plane_segmentation.hpp"
#include "engine/perception/terrain_analysis.hpp"
#include "engine/sim/terrain.hpp"
#include "tests/camera/scenes.hpp"

using namespace terrace;

namespace {

// The courses' cameras (scenarios/courses/*.yaml): 212 x 120 with the D435's 87° x 58° field of view.
CameraIntrinsics coursesCamera() { return CameraIntrinsics::fromFov(212, 120, 87.0, 58.0); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void benchFuse(const TerrainModel& model, int frames) {
  DepthCamera cam(terrainMesh(model), coursesCamera(), DepthNoise{0.002, 0.01}, 1);
  ElevationMap map;
  std::vector<float> depth;
  std::vector<Eigen::Vector3f> pts;
  std::vector<double> ms;
  int fused = 0;
  for (int i = 0; i < frames; ++i) {
    const Eigen::Isometry3d T = fixtures::tilted({-1.0 + 0.002 * i, 0.0, 0.5}, 30.0);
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
  std::printf("bench_perception: %d frames 212x120, fuse median %.4f ms, p90 %.4f ms, min %.4f ms, %zu points / %d fused last frame\n",
              frames, ms[ms.size() / 2], ms[ms.size() * 9 / 10], ms.front(), pts.size(), fused);
}

void benchPipeline(const TerrainModel& model, int updates, bool split) {
  DepthCamera cam(terrainMesh(model), coursesCamera(), DepthNoise{0.002, 0.01}, 2);
  const PerceptionConfig cfg;
  PerceptionPipeline pipe(cfg);
  pipe.setSplit(split);
  SplitLoop loops(split);
  ElevationMap map(cfg.map);  // fed the same input, for the map-update time alone
  std::vector<float> depth;
  std::vector<std::vector<Eigen::Vector3f>> clouds(2);
  std::vector<double> map_ms, steppability_ms, planes_ms, sdf_ms, analysis_ms, update_ms;
  std::size_t points = 0, planes = 0;
  for (int i = 0; i < updates; ++i) {
    const Time t = i * 50 * kMillisecond;  // 20 Hz
    const Eigen::Vector2d robot(-1.0 + 0.01 * i, 0.0);
    const Eigen::Isometry3d poses[2] = {fixtures::tilted({robot.x() + 0.3, 0.0, 0.5}, 30.0), fixtures::tilted({robot.x() - 0.3, 0.0, 0.5}, 30.0, 180.0)};
    std::vector<CloudView> views;
    points = 0;
    for (int k = 0; k < 2; ++k) {
      cam.render(poses[k], depth);
      cam.pointCloud(depth, clouds[k]);
      views.push_back({poses[k], &clouds[k]});
      points += clouds[k].size();
    }
    double t0 = Profiler::nowMs();
    map.predict(t);
    map.recenter(robot.x(), robot.y());
    for (const CloudView& v : views) map.fuse(t, v.world_T_camera, *v.points_camera);
    map_ms.push_back(Profiler::nowMs() - t0);

    t0 = Profiler::nowMs();
    const TerrainLayers L = analyseTerrain(map.state(), cfg.map.resolution, cfg.steppability, split ? &loops : nullptr);
    const double t1 = Profiler::nowMs();
    const PlaneSegmentation seg = segmentPlanes(L, map.state(), cfg.planes, split ? &loops : nullptr);
    const double t2 = Profiler::nowMs();
    const SignedDistanceField sdf = signedDistance(seg.grid, seg.refined_steppable, cfg.sdf, split ? &loops : nullptr);
    const std::vector<float> obstacle = obstacleHeights(sdf, L.centre_height, cfg.sdf);
    const double t3 = Profiler::nowMs();
    steppability_ms.push_back(t1 - t0);
    planes_ms.push_back(t2 - t1);
    sdf_ms.push_back(t3 - t2);
    analysis_ms.push_back(t3 - t0);
    planes = seg.planes.size();

    t0 = Profiler::nowMs();
    const auto snapshot = pipe.update(t, robot, views);
    update_ms.push_back(Profiler::nowMs() - t0);
    if (snapshot->planes.planes.size() != planes) std::printf("bench_perception: pipeline and stages disagree\n");
  }
  std::printf("bench_perception: %s, %d updates (2 cameras 212x120, %zu points, 100x100 cells, %zu planes last): "
              "map update median %.3f ms; analysis median %.3f ms (steppability %.3f, segmentation %.3f, "
              "SDF + obstacle heights %.3f); map update + analysis %.3f ms (target <= 3 ms); "
              "PerceptionPipeline::update median %.3f ms\n",
              split ? "cell loops over two threads" : "one thread", updates, points, planes, median(map_ms), median(analysis_ms), median(steppability_ms), median(planes_ms),
              median(sdf_ms), median(map_ms) + median(analysis_ms), median(update_ms));
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 500;
  const int updates = std::max(50, argc > 2 ? std::atoi(argv[2]) : 100);
  const Terrain terrain = fixtures::rampAndStep();
  const TerrainModel model(terrain);
  benchFuse(model, frames);
  benchPipeline(model, updates, false);
  benchPipeline(model, updates, true);
  return 0;
}
