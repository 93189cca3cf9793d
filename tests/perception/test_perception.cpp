// Robot-centric elevation map (engine/perception), fed by the OSMesa depth
// camera (engine/camera) and checked against TerrainModel::heightAt.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "engine/camera/depth_camera.hpp"
#include "engine/camera/terrain_mesh.hpp"
#include "engine/core/archive.hpp"
#include "engine/perception/elevation_map.hpp"
#include "engine/sim/terrain.hpp"

#include "tests/perception/map_fixtures.hpp"

using namespace terrace;
using namespace terrace::fixtures;

namespace {

bool sameState(const ElevationMapState& a, const ElevationMapState& b) {
  return bitIdentical(a.height, b.height) && bitIdentical(a.variance, b.variance) &&
         bitIdentical(a.offset_x, b.offset_x) && bitIdentical(a.offset_y, b.offset_y) &&
         bitIdentical(a.update_time, b.update_time) && a.stamp == b.stamp && a.center_ix == b.center_ix &&
         a.center_iy == b.center_iy && std::memcmp(a.origin.data(), b.origin.data(), 2 * sizeof(double)) == 0;
}

struct Accuracy {
  int observed = 0, checked = 0;
  double max_err = 0.0, sum_err = 0.0;
};

// Compares every observed cell with heightAt at its centre, skipping cells `skip` says to.
template <class Skip>
Accuracy compare(const ElevationMap& map, const TerrainModel& model, Skip skip) {
  Accuracy a;
  const int n = map.config().size;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const float h = map.state().height[static_cast<std::size_t>(r) * n + c];
      if (std::isnan(h)) continue;
      ++a.observed;
      const Eigen::Vector2d p = map.cellCenter(r, c);
      if (skip(p)) continue;
      const double e = std::fabs(h - model.heightAt(p.x(), p.y()));
      ++a.checked;
      a.sum_err += e;
      a.max_err = std::max(a.max_err, e);
      EXPECT_LT(e, 0.01) << "cell (" << r << ", " << c << ") at " << p.transpose() << " height " << h;
    }
  return a;
}

void report(const char* what, const Accuracy& a) {
  std::printf("[ accuracy ] %s: %d cells observed, %d checked, max |err| %.3f mm, mean %.3f mm\n", what, a.observed,
              a.checked, 1e3 * a.max_err, a.checked ? 1e3 * a.sum_err / a.checked : 0.0);
}

// Points at world cell centres (identity camera pose: camera frame = world).
std::vector<Eigen::Vector3f> gridPoints(const ElevationMap& map, int stride) {
  std::vector<Eigen::Vector3f> pts;
  const int n = map.config().size;
  for (int r = 0; r < n; r += stride)
    for (int c = 0; c < n; c += stride) {
      const Eigen::Vector2d p = map.cellCenter(r, c);
      pts.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                       static_cast<float>(0.1 * std::sin(3.0 * p.x()) + 0.05 * p.y()));
    }
  return pts;
}

}  // namespace

TEST(ElevationMap, GridGeometry) {
  ElevationMap map;
  EXPECT_DOUBLE_EQ(map.state().origin.x(), 0.02);
  EXPECT_DOUBLE_EQ(map.state().origin.y(), 0.02);
  int r, c;
  ASSERT_TRUE(map.cellOf(0.01, 0.01, r, c));
  EXPECT_EQ(r, 50);
  EXPECT_EQ(c, 50);
  ASSERT_TRUE(map.cellOf(-1.999, 1.999, r, c));
  EXPECT_EQ(r, 99);
  EXPECT_EQ(c, 0);
  EXPECT_FALSE(map.cellOf(2.001, 0.0, r, c));
  EXPECT_FALSE(map.cellOf(0.0, -2.001, r, c));
  EXPECT_FALSE(map.cellOf(std::numeric_limits<double>::quiet_NaN(), 0.0, r, c));
  EXPECT_TRUE(std::isnan(map.heightAt(0.0, 0.0)));
  EXPECT_TRUE(std::isnan(map.heightAt(5.0, 0.0)));
}

// 1. Flat ground, camera 0.5 m up, 30° down.
TEST(ElevationMap, FlatGroundHeightsWithin1cmWhereObserved) {
  const Terrain t = terrainOf({plane(0.0)});
  const TerrainModel model(t);
  ElevationMap map;
  const Eigen::Isometry3d T = tilted({0.0, 0.0, 0.5}, 30.0);
  mapFrames(model, map, {T, T, T});
  const Accuracy a = compare(map, model, [](const Eigen::Vector2d&) { return false; });
  report("flat", a);
  EXPECT_GE(a.observed, 200);
  EXPECT_EQ(a.checked, a.observed);
}

// 2a. A 15° ramp rising along +x from the origin.
TEST(ElevationMap, RampHeightsWithin1cm) {
  const TerrainFeature ramp = fixtures::ramp(15.0);
  const Terrain t = terrainOf({plane(0.0), ramp});
  const TerrainModel model(t);
  ElevationMap map;
  mapFrames(model, map, {tilted({-1.0, 0.0, 0.5}, 30.0), tilted({-0.9, 0.05, 0.5}, 30.0), tilted({-0.8, 0.0, 0.5}, 30.0)});
  const Accuracy a = compare(map, model, [](const Eigen::Vector2d&) { return false; });
  report("ramp 15deg", a);
  EXPECT_GE(a.observed, 200);
  // Cells well up the slope were seen.
  int on_ramp = 0;
  for (int r = 0; r < 100; ++r)
    for (int c = 0; c < 100; ++c)
      if (!std::isnan(map.state().height[r * 100 + c]) && map.cellCenter(r, c).x() > 0.5) ++on_ramp;
  EXPECT_GE(on_ramp, 100);
  EXPECT_GT(map.heightAt(1.5, 0.0), 0.35);
}

// 2b. A 10 cm box step; cells within one cell of its edges are not checked.
TEST(ElevationMap, StepHeightsWithin1cmAwayFromTheEdge) {
  const Terrain t = stepTerrain();
  const TerrainModel model(t);
  ElevationMap map;
  mapFrames(model, map, stepViews());
  const double m = 1.5 * map.config().resolution;
  auto nearEdge = [&](const Eigen::Vector2d& p) { return nearStepEdge(p, m); };
  const Accuracy a = compare(map, model, nearEdge);
  report("box step 10cm", a);
  EXPECT_GE(a.checked, 200);
  int top = 0, ground = 0;
  for (int r = 0; r < 100; ++r)
    for (int c = 0; c < 100; ++c) {
      const float h = map.state().height[r * 100 + c];
      if (std::isnan(h) || nearEdge(map.cellCenter(r, c))) continue;
      (h > 0.05f ? top : ground)++;
    }
  EXPECT_GE(top, 50);
  // For the record: the largest error among the excluded edge cells.
  double edge_err = 0.0;
  for (int r = 0; r < 100; ++r)
    for (int c = 0; c < 100; ++c) {
      const float h = map.state().height[r * 100 + c];
      const Eigen::Vector2d p = map.cellCenter(r, c);
      if (!std::isnan(h) && nearEdge(p)) edge_err = std::max(edge_err, std::fabs(h - model.heightAt(p.x(), p.y())));
    }
  std::printf("[ accuracy ] box step 10cm: %d edge cells excluded, max |err| there %.1f mm\n", a.observed - a.checked,
              1e3 * edge_err);
  EXPECT_GE(ground, 100);
}

// 3. Recentring by whole cells.
TEST(ElevationMap, RecenterKeepsCellsThatStayBitIdentical) {
  ElevationMap map;
  ASSERT_EQ(map.fuse(7, Eigen::Isometry3d::Identity(), gridPoints(map, 1)), 100 * 100);
  const ElevationMap before = map;
  const double res = map.config().resolution;
  map.recenter(before.state().origin.x() + 3 * res, before.state().origin.y() - 2 * res);
  EXPECT_EQ(map.state().center_ix, 3);
  EXPECT_EQ(map.state().center_iy, -2);
  EXPECT_DOUBLE_EQ(map.state().origin.x(), 3.5 * res);
  EXPECT_DOUBLE_EQ(map.state().origin.y(), -1.5 * res);
  int kept = 0, fresh = 0, r0_, c0_;
  for (int r = 0; r < 100; ++r)
    for (int c = 0; c < 100; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * 100 + c;
      const Eigen::Vector2d p = map.cellCenter(r, c);
      int r0, c0;
      if (before.cellOf(p.x(), p.y(), r0, c0)) {
        const std::size_t j = static_cast<std::size_t>(r0) * 100 + c0;
        ASSERT_EQ(std::memcmp(&map.state().height[i], &before.state().height[j], sizeof(float)), 0);
        ASSERT_EQ(std::memcmp(&map.state().variance[i], &before.state().variance[j], sizeof(float)), 0);
        ASSERT_EQ(map.state().update_time[i], 7);
        ASSERT_EQ(r0, r - 2);
        ASSERT_EQ(c0, c + 3);
        ++kept;
      } else {
        ASSERT_TRUE(std::isnan(map.state().height[i]));
        ASSERT_TRUE(std::isnan(map.state().variance[i]));
        ASSERT_EQ(map.state().update_time[i], -1);
        ++fresh;
      }
    }
  EXPECT_EQ(kept, 97 * 98);
  EXPECT_EQ(fresh, 100 * 100 - 97 * 98);
  // World heights of kept cells are unchanged at arbitrary points inside them.
  EXPECT_EQ(map.heightAt(0.123, -0.456), before.heightAt(0.123, -0.456));
  ASSERT_TRUE(map.cellOf(2.05, 0.0, r0_, c0_));  // new cell on the +x side
  EXPECT_TRUE(std::isnan(map.heightAt(2.05, 0.0)));
  EXPECT_TRUE(std::isnan(map.heightAt(-1.999, 0.0)));  // dropped: now outside

  // Recentring within the same cell changes nothing; far away clears everything.
  const ElevationMap same = map;
  map.recenter(map.state().origin.x() + 0.4 * res, map.state().origin.y() - 0.4 * res);
  EXPECT_TRUE(sameState(map.state(), same.state()));
  map.recenter(100.0, -100.0);
  for (float h : map.state().height) ASSERT_TRUE(std::isnan(h));
  for (std::int64_t u : map.state().update_time) ASSERT_EQ(u, -1);
}

// 4. Invalid input, empty clouds, variance bookkeeping and the outlier rule.
TEST(ElevationMap, SkipsInvalidPointsAndTracksVariance) {
  ElevationMap map;
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  ASSERT_EQ(map.fuse(1, I, gridPoints(map, 7)), 15 * 15);
  const ElevationMap before = map;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const std::vector<Eigen::Vector3f> bad = {{nan, 0, 0}, {0, nan, 0}, {0, 0, nan}, {inf, 0, 0}, {0, 0, -inf},
                                            {2.5f, 0, 0}, {0, -2.01f, 0}, {1e30f, 1e30f, 0}};
  FuseCounts counts;
  EXPECT_EQ(map.fuse(2, I, bad, &counts), 0);
  EXPECT_EQ(counts.invalid, 5);
  EXPECT_EQ(counts.outside, 3);
  EXPECT_EQ(counts.fused + counts.rejected, 0);
  EXPECT_TRUE(sameState(map.state(), before.state()));
  EXPECT_EQ(map.fuse(3, I, {}), 0);
  EXPECT_TRUE(sameState(map.state(), before.state()));
  // A camera pose with NaN translation: nothing fused.
  Eigen::Isometry3d B = I;
  B.translation().x() = std::nan("");
  EXPECT_EQ(map.fuse(4, B, gridPoints(map, 7)), 0);
  EXPECT_TRUE(sameState(map.state(), before.state()));

  // Repeated observations of one cell: variance strictly decreases (until the clamp).
  ElevationMap m2;
  const Eigen::Vector3f p(1.0f, 1.0f, 0.25f);  // range² = 2.0625 -> σ_p² = 2.06e-4
  double prev = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 20; ++k) {
    ASSERT_EQ(m2.fuse(10 + k, I, {p}), 1);
    const double v = m2.varianceAt(1.0, 1.0);
    EXPECT_LT(v, prev) << k;
    EXPECT_GE(v, m2.config().min_variance);
    prev = v;
  }
  EXPECT_NEAR(m2.varianceAt(1.0, 1.0), 1e-4 * p.cast<double>().squaredNorm() / 20, 1e-9);
  EXPECT_NEAR(m2.heightAt(1.0, 1.0), 0.25, 1e-6);
  // Two measurements of one cell: the 1-D Kalman update weights them by the range-dependent σ_p².
  {
    ElevationMap m;
    Eigen::Isometry3d far = I, nearby = I;
    far.translation() = Eigen::Vector3d(-0.5, -0.5, 3.0);
    nearby.translation() = Eigen::Vector3d(-0.5, -0.5, 0.5);
    ASSERT_EQ(m.fuse(1, far, {Eigen::Vector3f(0, 0, -2.75f)}), 1);  // z = 0.25, range 2.75
    const double v1 = 1e-4 * 2.75 * 2.75;
    EXPECT_NEAR(m.varianceAt(-0.5, -0.5), v1, 1e-9);
    ASSERT_EQ(m.fuse(2, nearby, {Eigen::Vector3f(0, 0, -0.2f)}), 1);  // z = 0.3, range 0.2
    const double v2 = 1e-4 * 0.2 * 0.2;
    EXPECT_NEAR(m.heightAt(-0.5, -0.5), (v2 * 0.25 + v1 * 0.3) / (v1 + v2), 1e-6);
    EXPECT_NEAR(m.varianceAt(-0.5, -0.5), v1 * v2 / (v1 + v2), 1e-9);
  }
  // predict(): the first call sets the stamp only; then variance grows by process_variance · dt.
  const double v0 = m2.varianceAt(1.0, 1.0);
  m2.predict(0);
  EXPECT_EQ(m2.varianceAt(1.0, 1.0), v0);
  m2.predict(2 * kSecond);
  EXPECT_NEAR(m2.varianceAt(1.0, 1.0), v0 + 2e-4, 1e-9);
  m2.predict(kSecond);  // backwards: no change
  EXPECT_NEAR(m2.varianceAt(1.0, 1.0), v0 + 2e-4, 1e-9);
  EXPECT_TRUE(std::isnan(m2.varianceAt(0.0, 0.0)));  // unobserved cells stay unobserved
  m2.predict(10000 * kSecond);
  EXPECT_FLOAT_EQ(static_cast<float>(m2.varianceAt(1.0, 1.0)), static_cast<float>(m2.config().max_variance));

  // Outlier rule: a confident cell rejects a point far above / below; a stale one is replaced from above.
  ElevationMap m3;
  for (int k = 0; k < 10; ++k) m3.fuse(k, I, {p});
  EXPECT_EQ(m3.fuse(20, I, {Eigen::Vector3f(1.0f, 1.0f, 0.5f)}, &counts), 0);
  EXPECT_EQ(counts.rejected, 1);
  EXPECT_EQ(m3.fuse(21, I, {Eigen::Vector3f(1.0f, 1.0f, 0.0f)}, &counts), 0);
  EXPECT_EQ(counts.rejected, 1);
  EXPECT_NEAR(m3.heightAt(1.0, 1.0), 0.25, 1e-6);
  m3.predict(0);
  m3.predict(5 * kSecond);  // σ² ≈ 5e-4 > σ_p², gate 3·sqrt(σ² + σ_p²) ≈ 8 cm
  EXPECT_EQ(m3.fuse(30, I, {Eigen::Vector3f(1.0f, 1.0f, 0.5f)}), 1);
  EXPECT_NEAR(m3.heightAt(1.0, 1.0), 0.5, 1e-6);
  EXPECT_NEAR(m3.varianceAt(1.0, 1.0), 1e-4 * (2.0 + 0.25), 1e-9);
  int r, c;
  ASSERT_TRUE(m3.cellOf(1.0, 1.0, r, c));
  EXPECT_EQ(m3.state().update_time[static_cast<std::size_t>(r) * 100 + c], 30);
}

// 4b. The point centroid of a cell: the Kalman-weighted mean of its points' x-y, as an offset from the
// cell centre; set by the first point and by a replacing point, kept by a rejected one.
TEST(ElevationMap, CellsKeepTheirPointCentroid) {
  ElevationMap map;
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  int r, c;
  ASSERT_TRUE(map.cellOf(0.41, 0.41, r, c));
  const std::size_t i = static_cast<std::size_t>(r) * 100 + c;
  const Eigen::Vector2d centre = map.cellCenter(r, c);  // (0.42, 0.42)
  // Two points of equal range (equal σ_p²) on one cell: the centroid is their mean.
  const Eigen::Vector3f a(0.405f, 0.415f, 0.1f), b(0.415f, 0.405f, 0.1f);
  ASSERT_EQ(map.fuse(1, I, {a}), 1);
  EXPECT_NEAR(map.state().offset_x[i], 0.405 - centre.x(), 1e-7);
  EXPECT_NEAR(map.state().offset_y[i], 0.415 - centre.y(), 1e-7);
  ASSERT_EQ(map.fuse(2, I, {b}), 1);
  EXPECT_NEAR(map.state().offset_x[i], 0.41 - centre.x(), 1e-7);
  EXPECT_NEAR(map.state().offset_y[i], 0.41 - centre.y(), 1e-7);
  // A point far below is rejected and leaves the centroid alone.
  const float ox = map.state().offset_x[i];
  EXPECT_EQ(map.fuse(3, I, {Eigen::Vector3f(0.439f, 0.401f, -0.5f)}), 0);
  EXPECT_EQ(map.state().offset_x[i], ox);
  // Unobserved cells have NaN offsets.
  EXPECT_TRUE(std::isnan(map.state().offset_x[0]));
  EXPECT_TRUE(std::isnan(map.state().offset_y[0]));
}

// 5. save / load mid-run, then both maps continue bit-identically.
TEST(ElevationMap, SaveLoadContinuesBitIdentically) {
  TerrainFeature step = box({1.0, 0.2, 0.05}, {0.6, 1.0, 0.1});
  step.yaw_deg = 20.0;
  const Terrain t = terrainOf({plane(0.0), step});
  const TerrainModel model(t);
  DepthCamera cam(terrainMesh(model), CameraIntrinsics{}, DepthNoise{0.003, 0.05}, 42);
  std::vector<std::vector<Eigen::Vector3f>> clouds;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<float> depth;
  for (int i = 0; i < 8; ++i) {
    poses.push_back(tilted({-0.5 + 0.1 * i, 0.01 * i, 0.5}, 30.0));
    cam.render(poses.back(), depth);
    clouds.emplace_back();
    cam.pointCloud(depth, clouds.back());
  }
  auto step_map = [&](ElevationMap& m, int i) {
    const Time ti = i * 100 * kMillisecond;
    m.recenter(poses[i].translation().x(), poses[i].translation().y());
    m.predict(ti);
    m.fuse(ti, poses[i], clouds[i]);
  };
  ElevationMap a;
  for (int i = 0; i < 4; ++i) step_map(a, i);
  ArchiveWriter w;
  w(a);
  ElevationMap b;
  ArchiveReader rd(w.bytes());
  rd(b);
  EXPECT_TRUE(rd.atEnd());
  EXPECT_TRUE(sameState(a.state(), b.state()));
  for (int i = 4; i < 8; ++i) {
    step_map(a, i);
    step_map(b, i);
  }
  EXPECT_TRUE(sameState(a.state(), b.state()));
  ArchiveWriter wa, wb;
  wa(a);
  wb(b);
  EXPECT_EQ(wa.bytes(), wb.bytes());
  EXPECT_NE(wa.bytes(), w.bytes());
  // A map of another size refuses the snapshot.
  ElevationMapConfig small;
  small.size = 50;
  ElevationMap s(small);
  ArchiveReader rd2(w.bytes());
  EXPECT_THROW(rd2(s), ArchiveError);
}
