// The perception pipeline (engine/perception/perception_pipeline): rendered depth frames in, one immutable
// snapshot per update out — accuracy of its queries on analytic terrains (noise-free camera), the bad-input
// statuses, bit-identical output between pipelines and across save / load.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "engine/camera/depth_camera.hpp"
#include "engine/camera/terrain_mesh.hpp"
#include "engine/core/archive.hpp"
#include "engine/perception/perception_pipeline.hpp"
#include "engine/sim/terrain.hpp"

#include "tests/perception/map_fixtures.hpp"

using namespace terrace;
using namespace terrace::fixtures;
using S = PerceptionStatus;

namespace {

constexpr Time kPeriod = 50 * kMillisecond;  // 20 Hz

TerrainModel stepModel() { return TerrainModel(stepTerrain()); }

TerrainModel rampModel(double slope_deg) {
  return TerrainModel(terrainOf({plane(0.0), fixtures::ramp(slope_deg, 8.0)}));
}

// A trunk at (x, y) with a front camera (0.5 m up, 30° down) and a rear one (looking back, 30° down).
Eigen::Isometry3d frontCamera(double x, double y) { return tilted({x, y, 0.5}, 30.0); }
Eigen::Isometry3d rearCamera(double x, double y) {
  return cameraPose({x, y, 0.5}, {-std::cos(30.0 * kDeg), 0, -std::sin(30.0 * kDeg)}, {0, 1, 0});
}

// One update's input: the robot position and a cloud per camera.
struct Frame {
  Eigen::Vector2d robot;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<std::vector<Eigen::Vector3f>> clouds;
  std::vector<CloudView> views() const {
    std::vector<CloudView> v;
    for (std::size_t i = 0; i < poses.size(); ++i) v.push_back({poses[i], &clouds[i]});
    return v;
  }
};

// Frames of a robot walking along +x from x0 by dx per update, with the front (and optionally rear) camera.
std::vector<Frame> walk(const TerrainModel& model, double x0, double dx, int count, bool rear,
                        const DepthNoise& noise = {}) {
  DepthCamera cam(terrainMesh(model), CameraIntrinsics{}, noise, 7);
  std::vector<Frame> frames;
  std::vector<float> depth;
  for (int i = 0; i < count; ++i) {
    Frame f;
    const double x = x0 + dx * i, y = 0.01 * i;
    f.robot = {x, y};
    f.poses.push_back(frontCamera(x, y));
    if (rear) f.poses.push_back(rearCamera(x, y));
    for (const Eigen::Isometry3d& T : f.poses) {
      cam.render(T, depth);
      f.clouds.emplace_back();
      cam.pointCloud(depth, f.clouds.back());
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

std::shared_ptr<const PerceptionSnapshot> run(PerceptionPipeline& p, const std::vector<Frame>& frames, int first = 0,
                                              int last = -1) {
  std::shared_ptr<const PerceptionSnapshot> s;
  for (int i = first; i < (last < 0 ? static_cast<int>(frames.size()) : last); ++i)
    s = p.update(i * kPeriod, frames[static_cast<std::size_t>(i)].robot, frames[static_cast<std::size_t>(i)].views());
  return s;
}

template <class T>
bool sameBytes(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}
template <class Derived>
bool sameMatrix(const Eigen::MatrixBase<Derived>& a, const Eigen::MatrixBase<Derived>& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.derived().data(), b.derived().data(), sizeof(double) * a.size()) == 0;
}
bool samePoints(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Eigen::Vector2d)) == 0;
}

// Every layer, plane, polygon, counter and flag of two snapshots, bit for bit.
void expectBitIdentical(const PerceptionSnapshot& a, const PerceptionSnapshot& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.status, b.status);
  EXPECT_TRUE(sameBytes(a.counters, b.counters));
  EXPECT_EQ(a.grid.size, b.grid.size);
  EXPECT_TRUE(sameMatrix(a.grid.origin, b.grid.origin));
  EXPECT_TRUE(bitIdentical(a.map.height, b.map.height));
  EXPECT_TRUE(bitIdentical(a.map.variance, b.map.variance));
  EXPECT_TRUE(bitIdentical(a.map.offset_x, b.map.offset_x));
  EXPECT_TRUE(bitIdentical(a.map.offset_y, b.map.offset_y));
  EXPECT_TRUE(bitIdentical(a.map.update_time, b.map.update_time));
  EXPECT_EQ(a.map.stamp, b.map.stamp);
  for (auto layer : {&TerrainLayers::slope_deg, &TerrainLayers::roughness, &TerrainLayers::step_height,
                     &TerrainLayers::gradient_x, &TerrainLayers::gradient_y, &TerrainLayers::centre_height})
    EXPECT_TRUE(bitIdentical(a.terrain.*layer, b.terrain.*layer));
  EXPECT_TRUE(bitIdentical(a.terrain.steppable, b.terrain.steppable));
  EXPECT_TRUE(bitIdentical(a.planes.segment, b.planes.segment));
  EXPECT_TRUE(bitIdentical(a.planes.refined_steppable, b.planes.refined_steppable));
  EXPECT_EQ(a.planes.split, b.planes.split);
  EXPECT_EQ(a.planes.rejected_small, b.planes.rejected_small);
  EXPECT_EQ(a.planes.rejected_rough, b.planes.rejected_rough);
  ASSERT_EQ(a.planes.planes.size(), b.planes.planes.size());
  for (std::size_t k = 0; k < a.planes.planes.size(); ++k) {
    const PlaneSegment &p = a.planes.planes[k], &q = b.planes.planes[k];
    EXPECT_EQ(p.label, q.label);
    EXPECT_EQ(p.cells, q.cells);
    EXPECT_TRUE(sameMatrix(p.centroid, q.centroid));
    EXPECT_TRUE(sameMatrix(p.normal, q.normal));
    EXPECT_TRUE(sameBytes(p.offset, q.offset));
    EXPECT_TRUE(sameBytes(p.rms, q.rms));
    EXPECT_EQ(p.degenerate, q.degenerate);
    EXPECT_TRUE(samePoints(p.boundary, q.boundary));
    ASSERT_EQ(p.polygons.size(), q.polygons.size());
    for (std::size_t j = 0; j < p.polygons.size(); ++j) {
      EXPECT_TRUE(samePoints(p.polygons[j].vertices, q.polygons[j].vertices));
      EXPECT_TRUE(sameMatrix(p.polygons[j].A, q.polygons[j].A));
      EXPECT_TRUE(sameMatrix(p.polygons[j].b, q.polygons[j].b));
    }
  }
  EXPECT_TRUE(bitIdentical(a.sdf.value, b.sdf.value));
  EXPECT_TRUE(bitIdentical(a.sdf.obstacle, b.sdf.obstacle));
  EXPECT_EQ(a.sdf.any_free, b.sdf.any_free);
  EXPECT_TRUE(bitIdentical(a.obstacle_height, b.obstacle_height));
}

// A snapshot with nothing to stand on: every query still finite and defined.
void expectDefinedButEmpty(const PerceptionSnapshot& s) {
  EXPECT_TRUE(s.has(S::NO_STEPPABLE));
  EXPECT_TRUE(s.has(S::NO_PLANES));
  EXPECT_FALSE(s.sdf.any_free);
  EXPECT_TRUE(s.planes.planes.empty());
  for (float v : s.sdf.value) ASSERT_TRUE(std::isfinite(v) && v < 0.0f);
  for (float v : s.obstacle_height) ASSERT_TRUE(std::isfinite(v));
  for (float v : s.terrain.centre_height) ASSERT_TRUE(std::isfinite(v));
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1e3, -1e3),
                                   Eigen::Vector2d(std::nan(""), 0.0)}) {
    Eigen::Vector2d g1, g2;
    bool observed = true;
    EXPECT_TRUE(std::isfinite(s.sdfValue(p.x(), p.y(), &g1)));
    EXPECT_TRUE(std::isfinite(s.terrainHeight(p.x(), p.y(), &g2, &observed)));
    EXPECT_TRUE(g1.allFinite() && g2.allFinite());
    EXPECT_EQ(s.planeAt(p.x(), p.y()), -1);
    EXPECT_EQ(s.foothold(p).plane, -1);
  }
  EXPECT_TRUE(std::isfinite(s.torsoReferenceHeight({Eigen::Vector2d(0.3, 0.2), Eigen::Vector2d(0.3, -0.2),
                                                    Eigen::Vector2d(-0.3, 0.2), Eigen::Vector2d(-0.3, -0.2)})));
}

}  // namespace

// A robot walking up to a 10 cm step with front and rear cameras: heights, their gradient, the SDF, the
// footholds and the torso reference height against the analytic terrain.
TEST(PerceptionPipeline, StepSceneQueriesMatchTheTerrain) {
  const TerrainModel model = stepModel();
  const std::vector<Frame> frames = walk(model, -0.2, 0.02, 6, true);
  PerceptionPipeline pipe;
  const std::shared_ptr<const PerceptionSnapshot> s = run(pipe, frames);
  ASSERT_TRUE(s);
  const PerceptionCounters& k = s->counters;
  std::printf("[ pipeline ] step: status 0x%x, %d points in, %d fused, %d invalid, %d outside, %d rejected; %zu planes\n",
              s->status, k.points_in, k.points_fused, k.points_invalid, k.points_outside, k.points_rejected,
              s->planes.planes.size());
  EXPECT_EQ(s->stamp, 5 * kPeriod);
  EXPECT_EQ(k.points_in, k.points_fused + k.points_invalid + k.points_outside + k.points_rejected);
  EXPECT_GT(k.points_fused, 1000);
  EXPECT_EQ(k.points_invalid, 0);
  EXPECT_EQ(s->status & ~S::POINTS_OUTSIDE_MAP, 0u);  // the cameras see beyond the 4 m map, nothing else

  // Heights within 1 cm where observed (away from the box edges), gradient ~0 on the flats; finite and
  // flagged unobserved elsewhere.
  const double res = s->grid.resolution;
  int checked = 0, unobserved = 0;
  double max_err = 0.0;
  for (int r = 0; r < s->grid.size; ++r)
    for (int c = 0; c < s->grid.size; ++c) {
      const Eigen::Vector2d p = s->grid.cellCenter(r, c);
      Eigen::Vector2d g;
      bool observed = false;
      const double h = s->terrainHeight(p.x(), p.y(), &g, &observed);
      ASSERT_TRUE(std::isfinite(h) && g.allFinite());
      if (!observed) {
        ++unobserved;
        continue;
      }
      const bool near_edge = (std::fabs(p.x() - 0.7) < 2.5 * res || std::fabs(p.x() - 1.3) < 2.5 * res ||
                              std::fabs(std::fabs(p.y()) - 1.0) < 2.5 * res);
      if (near_edge) continue;
      max_err = std::max(max_err, std::fabs(h - model.heightAt(p.x(), p.y())));
      EXPECT_LT(g.norm(), 1e-3) << p.transpose();
      ++checked;
    }
  std::printf("[ pipeline ] step: terrain height at %d observed cell centres, max |err| %.3f mm; %d unobserved\n",
              checked, 1e3 * max_err, unobserved);
  EXPECT_GT(checked, 1500);
  EXPECT_GT(unobserved, 100);
  EXPECT_LT(max_err, 0.01);

  // SDF of the refined, inflated set: negative at the front edge, positive on the top and before the box.
  EXPECT_LT(s->sdfValue(0.7, 0.0), 0.0);
  EXPECT_GT(s->sdfValue(1.0, 0.0), 0.0);
  EXPECT_GT(s->sdfValue(0.4, 0.0), 0.0);
  // Obstacle heights at the front edge: the margin above the box top.
  int r, c;
  ASSERT_TRUE(s->grid.cellOf(0.7, 0.0, r, c));
  EXPECT_GE(s->obstacle_height[static_cast<std::size_t>(r) * s->grid.size + c], 0.1 + 0.02 - 1e-3);

  // Torso reference: feet on the ground, on the top, straddling.
  const std::array<Eigen::Vector2d, 4> ground = {Eigen::Vector2d(0.3, 0.15), Eigen::Vector2d(0.3, -0.15),
                                                 Eigen::Vector2d(0.0, 0.15), Eigen::Vector2d(0.0, -0.15)};
  const std::array<Eigen::Vector2d, 4> top = {Eigen::Vector2d(1.1, 0.15), Eigen::Vector2d(1.1, -0.15),
                                              Eigen::Vector2d(0.9, 0.15), Eigen::Vector2d(0.9, -0.15)};
  const std::array<Eigen::Vector2d, 4> straddle = {top[0], top[1], ground[0], ground[1]};
  for (const Eigen::Vector2d& f : top) EXPECT_GE(s->planeAt(f.x(), f.y()), 0);
  std::printf("[ pipeline ] torso reference: ground %.4f, top %.4f, straddling %.4f m\n", s->torsoReferenceHeight(ground),
              s->torsoReferenceHeight(top), s->torsoReferenceHeight(straddle));
  EXPECT_NEAR(s->torsoReferenceHeight(ground), 0.48, 0.005);
  EXPECT_NEAR(s->torsoReferenceHeight(top), 0.58, 0.005);
  EXPECT_NEAR(s->torsoReferenceHeight(straddle), 0.53, 0.005);
  // Footholds: a point on the top stays; a point on the edge goes to a piece within a few cells.
  const Foothold on_top = s->foothold({1.0, 0.0});
  EXPECT_TRUE(on_top.under);
  EXPECT_EQ(on_top.distance, 0.0);
  EXPECT_GE(s->foothold({0.7, 0.0}).plane, 0);
  EXPECT_LT(s->foothold({0.7, 0.0}).distance, 4 * res);
}

// On a 15° ramp: the terrain-height gradient is the ramp's, and the torso reference follows the plane.
TEST(PerceptionPipeline, RampHeightGradientAndTorsoReference) {
  const TerrainModel model = rampModel(15.0);
  const std::vector<Frame> frames = walk(model, -1.0, 0.02, 4, false);
  PerceptionPipeline pipe;
  const std::shared_ptr<const PerceptionSnapshot> s = run(pipe, frames);
  const double g = std::tan(15.0 * kDeg);
  double max_gerr = 0.0;
  int checked = 0;
  for (double x = 0.2; x <= 0.8; x += 0.05)
    for (double y = -0.3; y <= 0.3; y += 0.05) {
      Eigen::Vector2d grad;
      bool observed = false;
      const double h = s->terrainHeight(x, y, &grad, &observed);
      if (!observed) continue;
      EXPECT_NEAR(h, model.heightAt(x, y), 0.01);
      max_gerr = std::max(max_gerr, (grad - Eigen::Vector2d(g, 0.0)).norm());
      ++checked;
    }
  std::printf("[ pipeline ] ramp 15deg: %d height queries, max |grad - (tan15, 0)| %.4f\n", checked, max_gerr);
  EXPECT_GT(checked, 80);
  EXPECT_LT(max_gerr, 1e-3);
  const std::array<Eigen::Vector2d, 4> feet = {Eigen::Vector2d(0.7, 0.15), Eigen::Vector2d(0.7, -0.15),
                                               Eigen::Vector2d(0.3, 0.15), Eigen::Vector2d(0.3, -0.15)};
  for (const Eigen::Vector2d& f : feet) ASSERT_GE(s->planeAt(f.x(), f.y()), 0);
  EXPECT_NEAR(s->torsoReferenceHeight(feet), 0.5 * g + 0.48, 0.005);  // mean foot x = 0.5
  EXPECT_EQ(s->status & ~S::POINTS_OUTSIDE_MAP, 0u);
}

// Empty clouds, no clouds, a null cloud, a camera looking at the sky: NO_POINTS, the map stale and empty,
// no planes, "no free space" — and every query finite.
TEST(PerceptionPipeline, NoPointsGivesDefinedOutput) {
  const TerrainModel model = stepModel();
  DepthCamera cam(terrainMesh(model), CameraIntrinsics{}, DepthNoise{}, 1);
  std::vector<float> depth;
  std::vector<Eigen::Vector3f> sky;
  const Eigen::Isometry3d up = cameraPose({0.0, 0.0, 0.5}, {0.3, 0.0, 1.0}, {0, -1, 0});
  cam.render(up, depth);
  cam.pointCloud(depth, sky);
  EXPECT_TRUE(sky.empty());
  const std::vector<Eigen::Vector3f> none;
  PerceptionPipeline pipe;
  const std::vector<std::vector<CloudView>> inputs = {
      {}, {CloudView{frontCamera(0, 0), &none}}, {CloudView{frontCamera(0, 0), nullptr}}, {CloudView{up, &sky}}};
  Time t = 0;
  for (const std::vector<CloudView>& in : inputs) {
    const std::shared_ptr<const PerceptionSnapshot> s = pipe.update(t, {0.0, 0.0}, in);
    t += kPeriod;
    EXPECT_EQ(s->status, S::NO_POINTS | S::MAP_STALE | S::NO_STEPPABLE | S::NO_PLANES | S::MAP_EMPTY);
    EXPECT_EQ(s->counters.points_in, 0);
    EXPECT_EQ(s->counters.points_fused, 0);
    bool observed = true;
    EXPECT_EQ(s->terrainHeight(0.3, 0.0, nullptr, &observed), 0.0);  // the documented 0 fill
    EXPECT_FALSE(observed);
    EXPECT_DOUBLE_EQ(s->torsoReferenceHeight({Eigen::Vector2d(0.3, 0.2), Eigen::Vector2d(0.3, -0.2),
                                              Eigen::Vector2d(-0.3, 0.2), Eigen::Vector2d(-0.3, -0.2)}),
                     0.48);
    expectDefinedButEmpty(*s);
  }
}

// NaN/inf points (and a pose that makes every point non-finite), points 100 m away: counted and flagged;
// the valid points of the same cloud are still fused.
TEST(PerceptionPipeline, InvalidAndFarPointsAreCountedAndFlagged) {
  const TerrainModel model = stepModel();
  const std::vector<Frame> good = walk(model, 0.0, 0.0, 1, false);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<Eigen::Vector3f> mixed = good[0].clouds[0];
  const int valid = static_cast<int>(mixed.size());
  mixed.insert(mixed.begin() + valid / 2, {{nan, 0, 1}, {0, inf, 1}, {0, 0, -inf}});
  std::vector<Eigen::Vector3f> far(50, Eigen::Vector3f(0.0f, 0.0f, 100.0f));  // 100 m along the optical axis
  PerceptionPipeline pipe;
  std::shared_ptr<const PerceptionSnapshot> s =
      pipe.update(0, {0.0, 0.0}, {CloudView{good[0].poses[0], &mixed}, CloudView{good[0].poses[0], &far}});
  EXPECT_EQ(s->counters.points_in, valid + 3 + 50);
  EXPECT_EQ(s->counters.points_invalid, 3);
  EXPECT_GE(s->counters.points_outside, 50);
  EXPECT_GT(s->counters.points_fused, valid / 2);
  EXPECT_TRUE(s->has(S::INVALID_POINTS));
  EXPECT_TRUE(s->has(S::POINTS_OUTSIDE_MAP));
  EXPECT_FALSE(s->has(S::NO_POINTS) || s->has(S::MAP_STALE) || s->has(S::NO_PLANES) || s->has(S::NO_STEPPABLE));

  // Only far points, then a NaN pose: nothing fused, the map goes stale after stale_after (1 s).
  Eigen::Isometry3d bad = good[0].poses[0];
  bad.translation().x() = std::nan("");
  Time t = 0;
  for (int i = 1; i <= 24; ++i) {
    t = i * kPeriod;
    s = pipe.update(t, {0.0, 0.0}, {CloudView{good[0].poses[0], &far}, CloudView{bad, &good[0].clouds[0]}});
    EXPECT_EQ(s->counters.points_fused, 0);
    EXPECT_EQ(s->counters.points_outside, 50);
    EXPECT_EQ(s->counters.points_invalid, valid);
    EXPECT_TRUE(s->has(S::POINTS_OUTSIDE_MAP) && s->has(S::INVALID_POINTS));
    EXPECT_EQ(s->has(S::MAP_STALE), t > kSecond) << "t " << t;
    EXPECT_FALSE(s->has(S::NO_PLANES));  // the old map still holds its planes
  }
  // A robot position of NaN does not move the map.
  const Eigen::Vector2d origin = s->grid.origin;
  s = pipe.update(t + kPeriod, {std::nan(""), 0.0}, {});
  EXPECT_TRUE(sameMatrix(s->grid.origin, origin));
  EXPECT_TRUE(s->has(S::NO_POINTS));
}

// A 40° slope everywhere in view: observed, but no cell is steppable.
TEST(PerceptionPipeline, NoSteppableCellGivesNoFreeSpace) {
  const TerrainModel model = rampModel(40.0);
  // Start on the slope so that the whole view is the 40° surface.
  std::vector<Frame> frames = walk(model, 0.5, 0.02, 3, false);
  for (Frame& f : frames)
    for (Eigen::Isometry3d& T : f.poses) T.translation().z() += model.heightAt(f.robot.x(), f.robot.y());
  DepthCamera cam(terrainMesh(model), CameraIntrinsics{}, DepthNoise{}, 1);
  std::vector<float> depth;
  for (Frame& f : frames) {
    cam.render(f.poses[0], depth);
    cam.pointCloud(depth, f.clouds[0]);
  }
  PerceptionPipeline pipe;
  const std::shared_ptr<const PerceptionSnapshot> s = run(pipe, frames);
  EXPECT_GT(s->counters.points_fused, 1000);
  EXPECT_FALSE(s->has(S::MAP_EMPTY) || s->has(S::NO_POINTS) || s->has(S::MAP_STALE));
  int steppable = 0;
  for (std::uint8_t v : s->terrain.steppable) steppable += v;
  EXPECT_EQ(steppable, 0);
  expectDefinedButEmpty(*s);
  // Heights on the slope are still measured and queried (the torso reference falls back to them); not
  // steppable, they stay at the point centroids: within tan 40° · 2.8 cm of the terrain at the centre.
  int observed_cells = 0;
  double max_err = 0.0;
  for (int r = 0; r < s->grid.size; ++r)
    for (int c = 0; c < s->grid.size; ++c) {
      const Eigen::Vector2d p = s->grid.cellCenter(r, c);
      bool observed = false;
      const double h = s->terrainHeight(p.x(), p.y(), nullptr, &observed);
      if (!observed || p.x() < 0.1) continue;
      max_err = std::max(max_err, std::fabs(h - model.heightAt(p.x(), p.y())));
      ++observed_cells;
    }
  std::printf("[ pipeline ] 40deg slope: %d observed cells, max |height - terrain| %.2f mm\n", observed_cells,
              1e3 * max_err);
  EXPECT_GT(observed_cells, 100);
  EXPECT_LT(max_err, std::tan(40.0 * kDeg) * 0.028);
}

// Two pipelines fed the same (noisy, two-camera) input give bit-identical snapshots.
TEST(PerceptionPipeline, BitIdenticalBetweenPipelines) {
  const std::vector<Frame> frames = walk(stepModel(), -0.3, 0.03, 8, true, DepthNoise{0.003, 0.05});
  PerceptionPipeline a, b;
  for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
    const auto sa = a.update(i * kPeriod, frames[i].robot, frames[i].views());
    const auto sb = b.update(i * kPeriod, frames[i].robot, frames[i].views());
    expectBitIdentical(*sa, *sb);
  }
}

// The analysis's cell loops over two threads give the snapshot one thread gives.
TEST(PerceptionPipeline, CellLoopsOverTwoThreadsGiveTheSameSnapshot) {
  const std::vector<Frame> frames = walk(stepModel(), -0.3, 0.03, 8, true, DepthNoise{0.003, 0.05});
  PerceptionPipeline one, two;
  two.setSplit(true);
  std::size_t steppable = 0;
  for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
    const auto sa = one.update(i * kPeriod, frames[i].robot, frames[i].views());
    const auto sb = two.update(i * kPeriod, frames[i].robot, frames[i].views());
    expectBitIdentical(*sa, *sb);
    steppable = static_cast<std::size_t>(std::count(sa->terrain.steppable.begin(), sa->terrain.steppable.end(), 1));
  }
  EXPECT_GT(steppable, 100u);  // a map with content, both halves of it
}

// Snapshot, restore into a fresh pipeline, continue: bit-identical to the pipeline that never stopped.
TEST(PerceptionPipeline, SaveLoadResumesBitIdentically) {
  const std::vector<Frame> frames = walk(stepModel(), -0.3, 0.03, 8, true, DepthNoise{0.003, 0.05});
  PerceptionPipeline a;
  run(a, frames, 0, 4);
  PerceptionPipeline b;
  fixtures::archiveRoundTrip(a, b);
  for (int i = 4; i < 8; ++i) {
    const auto sa = a.update(i * kPeriod, frames[i].robot, frames[i].views());
    const auto sb = b.update(i * kPeriod, frames[i].robot, frames[i].views());
    expectBitIdentical(*sa, *sb);
  }
  ArchiveWriter wa, wb;
  wa(a);
  wb(b);
  EXPECT_EQ(wa.bytes(), wb.bytes());
  // A pipeline with another map size refuses the snapshot.
  PerceptionConfig small;
  small.map.size = 50;
  PerceptionPipeline s(small);
  ArchiveReader rd2(wa.bytes());
  EXPECT_THROW(rd2(s), ArchiveError);
}

TEST(PerceptionPipeline, RejectsInvalidConfiguration) {
  PerceptionConfig c;
  c.steppability.window = 4;
  EXPECT_THROW(PerceptionPipeline{c}, std::invalid_argument);
  c = {};
  c.sdf.dilation_cells = -1;
  EXPECT_THROW(PerceptionPipeline{c}, std::invalid_argument);
  c = {};
  c.planes.min_cells = 0;
  EXPECT_THROW(PerceptionPipeline{c}, std::invalid_argument);
  c = {};
  c.stale_after = -1;
  EXPECT_THROW(PerceptionPipeline{c}, std::invalid_argument);
  c = {};
  c.map.resolution = 0.0;
  EXPECT_THROW(PerceptionPipeline{c}, std::invalid_argument);
}
