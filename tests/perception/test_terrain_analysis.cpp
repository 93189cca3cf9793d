// Terrain analysis (engine/perception/terrain_analysis): steppability layers on
// elevation maps built from the OSMesa depth camera (as in test_perception), and
// the signed distance field on synthetic layouts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include "engine/camera/depth_camera.hpp"
#include "engine/camera/terrain_mesh.hpp"
#include "engine/perception/elevation_map.hpp"
#include "engine/perception/terrain_analysis.hpp"
#include "engine/sim/terrain.hpp"

#include "tests/perception/map_fixtures.hpp"

using namespace terrace;
using namespace terrace::fixtures;

namespace {

// True when every cell of the (2·half+1)² window around (r, c) is inside and observed.
bool fullWindow(const ElevationMap& map, int r, int c, int half = 1) {
  const int n = map.config().size;
  for (int dr = -half; dr <= half; ++dr)
    for (int dc = -half; dc <= half; ++dc) {
      const int rr = r + dr, cc = c + dc;
      if (rr < 0 || rr >= n || cc < 0 || cc >= n) return false;
      if (std::isnan(map.state().height[static_cast<std::size_t>(rr) * n + cc])) return false;
    }
  return true;
}

}  // namespace

TEST(TerrainAnalysis, FlatGroundIsLevelAndSteppable) {
  const TerrainModel model(terrainOf({plane(0.0)}));
  ElevationMap map;
  const Eigen::Isometry3d T = tilted({0.0, 0.0, 0.5}, 30.0);
  mapFrames(model, map, {T, T, T});
  const TerrainLayers L = analyseTerrain(map.state(), map.config().resolution);
  ASSERT_EQ(L.size, 100);
  int observed = 0, steppable = 0, undetermined = 0;
  double max_slope = 0.0, max_rough = 0.0, max_step = 0.0;
  for (std::size_t i = 0; i < L.steppable.size(); ++i) {
    const bool obs = !std::isnan(map.state().height[i]);
    if (!obs) {
      EXPECT_EQ(L.steppable[i], 0);
      EXPECT_TRUE(std::isnan(L.slope_deg[i]));
      continue;
    }
    ++observed;
    if (std::isnan(L.slope_deg[i])) {
      ++undetermined;
      // Only the sparse far field (> 1 m ahead) has windows with < 3 non-collinear observed cells.
      EXPECT_GT(map.cellCenter(static_cast<int>(i / 100), static_cast<int>(i % 100)).x(), 1.0);
      continue;
    }
    steppable += L.steppable[i];
    max_slope = std::max(max_slope, double(L.slope_deg[i]));
    max_rough = std::max(max_rough, double(L.roughness[i]));
    max_step = std::max(max_step, double(L.step_height[i]));
  }
  std::printf("[ terrain ] flat: %d observed, %d steppable, %d undetermined plane; max slope %.4f deg, "
              "roughness %.4f mm, step %.4f mm\n",
              observed, steppable, undetermined, max_slope, 1e3 * max_rough, 1e3 * max_step);
  EXPECT_GE(observed, 200);
  EXPECT_GE(steppable, 500);
  EXPECT_EQ(steppable + undetermined, observed);  // every observed cell with a determined plane is steppable
  EXPECT_LT(max_slope, 0.5);
}

// Slope statistics over the interior cells of a ramp map: the window lies on the ramp (clear of the
// kink at x = 0) and every cell of it is observed.
struct SlopeStats {
  int interior = 0, within_1deg = 0, steppable = 0;
  double max_err = 0.0, sum = 0.0, max_rough = 0.0;
};
SlopeStats rampStats(const ElevationMap& map, const ElevationMapState& s, const SteppabilityConfig& c) {
  const TerrainLayers L = analyseTerrain(s, map.config().resolution, c);
  const int half = c.window / 2;
  SlopeStats st;
  for (int r = 0; r < 100; ++r)
    for (int col = 0; col < 100; ++col) {
      if (map.cellCenter(r, col).x() < (half + 0.5) * map.config().resolution || !fullWindow(map, r, col, half)) continue;
      const std::size_t i = static_cast<std::size_t>(r) * 100 + col;
      const double e = std::fabs(L.slope_deg[i] - 15.0);
      ++st.interior;
      st.within_1deg += e < 1.0;
      st.max_err = std::max(st.max_err, e);
      st.sum += L.slope_deg[i];
      st.max_rough = std::max(st.max_rough, double(L.roughness[i]));
      st.steppable += L.steppable[i];
    }
  return st;
}

TEST(TerrainAnalysis, RampSlopeWithin1DegreeInTheInterior) {
  TerrainFeature ramp;
  ramp.type = TerrainFeature::Type::Ramp;
  ramp.origin = {0.0, 0.0, 0.0};
  ramp.slope_deg = 15.0;
  ramp.length = 4.0;
  ramp.width = 4.0;
  const TerrainModel model(terrainOf({plane(0.0), ramp}));
  ElevationMap map;
  mapFrames(model, map, {tilted({-1.0, 0.0, 0.5}, 30.0), tilted({-0.9, 0.05, 0.5}, 30.0), tilted({-0.8, 0.0, 0.5}, 30.0)});

  // (a) The fit: the rendered map's observed cells, heights replaced by the terrain at the cell centres.
  ElevationMapState exact = map.state();
  for (int r = 0; r < 100; ++r)
    for (int c = 0; c < 100; ++c) {
      float& h = exact.height[static_cast<std::size_t>(r) * 100 + c];
      if (std::isnan(h)) continue;
      const Eigen::Vector2d p = map.cellCenter(r, c);
      h = static_cast<float>(model.heightAt(p.x(), p.y()));
    }
  const SlopeStats ex = rampStats(map, exact, {});
  std::printf("[ terrain ] ramp 15deg, cell-centre heights, 3x3: %d interior, max |slope - 15| %.2e deg, "
              "max roughness %.2e mm\n",
              ex.interior, ex.max_err, 1e3 * ex.max_rough);
  EXPECT_GE(ex.interior, 100);
  EXPECT_EQ(ex.within_1deg, ex.interior);  // every interior cell within 1°
  EXPECT_LT(ex.max_err, 0.01);
  EXPECT_EQ(ex.steppable, ex.interior);

  // (b) The rendered map itself. A cell's height is the mean of the points that fell in it, not the
  // height at its centre: on a 15° slope that is off by up to ±tan15°·2 cm ≈ ±5 mm, i.e. up to ~±3.5° of
  // slope over the 8 cm base of a 3x3 window. So per cell the 3x3 slope is within 1° only for some cells;
  // the mean over the interior is within 1°, and a 7x7 window brings the per-cell error down.
  for (int w : {3, 5, 7}) {
    SteppabilityConfig c;
    c.window = w;
    const SlopeStats st = rampStats(map, map.state(), c);
    std::printf("[ terrain ] ramp 15deg, rendered map, %dx%d: %d interior, mean slope %.3f deg, max |slope - 15| "
                "%.2f deg, %d within 1 deg, max roughness %.2f mm, %d steppable\n",
                w, w, st.interior, st.sum / st.interior, st.max_err, st.within_1deg, 1e3 * st.max_rough, st.steppable);
    EXPECT_GE(st.interior, 100);
    EXPECT_NEAR(st.sum / st.interior, 15.0, 1.0);
    EXPECT_LT(st.max_err, w == 3 ? 6.0 : w == 5 ? 2.5 : 1.0);  // measured 5.13 / 1.97 / 0.97
    // 15° < 30° and the step over a 3x3 window is tan15°·0.08 m ≈ 2.1 cm < 5 cm (larger windows exceed
    // max_step on the slope: tan15°·0.16 m ≈ 4.3 cm plus map error for 5x5, 6.4 cm for 7x7).
    if (w == 3) {
      EXPECT_EQ(st.steppable, st.interior);
    }
  }

  // A stricter slope limit alone rejects the ramp (7x7 so that no cell's noisy slope slips under 10°;
  // max_step lifted so that only the slope test decides).
  SteppabilityConfig strict;
  strict.max_slope_deg = 10.0;
  strict.max_step = 1.0;
  strict.window = 7;
  EXPECT_EQ(rampStats(map, map.state(), strict).steppable, 0);
}

TEST(TerrainAnalysis, StepIsNonSteppableOnlyOnItsEdgeBand) {
  TerrainFeature step;
  step.type = TerrainFeature::Type::Box;
  step.center = {1.0, 0.0, 0.05};
  step.size = {0.6, 2.0, 0.1};
  const TerrainModel model(terrainOf({plane(0.0), step}));
  ElevationMap map;
  mapFrames(model, map, {tilted({0.0, 0.0, 0.5}, 30.0), tilted({0.05, 0.02, 0.5}, 30.0), tilted({0.1, 0.0, 0.5}, 30.0)});
  const double res = map.config().resolution, m = 1.5 * res;
  // Within ±1 cell of the cell that the edge line crosses (the 3x3 window straddles the edge).
  auto nearEdge = [&](const Eigen::Vector2d& p) {
    const bool in_y = std::fabs(p.y()) < 1.0 + m, in_x = p.x() > 0.7 - m && p.x() < 1.3 + m;
    return (in_y && (std::fabs(p.x() - 0.7) < m || std::fabs(p.x() - 1.3) < m)) ||
           (in_x && std::fabs(std::fabs(p.y()) - 1.0) < m);
  };
  const TerrainLayers L = analyseTerrain(map.state(), res);
  int band_blocked = 0, band_observed = 0, off_band = 0, off_band_blocked = 0, undetermined = 0, top = 0;
  int front_edge_blocked = 0;
  for (int r = 0; r < 100; ++r)
    for (int c = 0; c < 100; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * 100 + c;
      if (std::isnan(map.state().height[i])) continue;
      const Eigen::Vector2d p = map.cellCenter(r, c);
      if (nearEdge(p)) {
        ++band_observed;
        band_blocked += L.steppable[i] == 0;
        if (std::fabs(p.x() - 0.7) < 0.5 * res && std::fabs(p.y()) < 0.9) front_edge_blocked += L.steppable[i] == 0;
        continue;
      }
      if (std::isnan(L.slope_deg[i])) {
        ++undetermined;
        continue;
      }
      ++off_band;
      if (map.state().height[i] > 0.05f) ++top;
      if (!L.steppable[i]) {
        ++off_band_blocked;
        ADD_FAILURE() << "non-steppable off the edge band: cell (" << r << ", " << c << ") at " << p.transpose()
                      << " slope " << L.slope_deg[i] << " rough " << L.roughness[i] << " step " << L.step_height[i];
      }
    }
  std::printf("[ terrain ] step 10cm: edge band %d observed / %d non-steppable (front edge row %d blocked); "
              "off band %d determined (%d on top) / %d non-steppable, %d undetermined\n",
              band_observed, band_blocked, front_edge_blocked, off_band, top, off_band_blocked, undetermined);
  EXPECT_EQ(off_band_blocked, 0);
  EXPECT_GE(off_band, 200);
  EXPECT_GE(top, 50);
  EXPECT_GE(front_edge_blocked, 30);  // the visible front edge (x = 0.7) is blocked along its length

  // The SDF of this map: negative on the front edge, positive on the box top and on the ground before it.
  const SignedDistanceField f = signedDistance(L, map.state().origin);
  EXPECT_TRUE(f.any_free);
  EXPECT_LT(f.query(0.7, 0.0), 0.0);
  EXPECT_GT(f.query(1.0, 0.0), 0.0);
  EXPECT_GT(f.query(0.5, 0.0), 0.0);
  // Deterministic: a second run is bit-identical.
  const TerrainLayers L2 = analyseTerrain(map.state(), res);
  const SignedDistanceField f2 = signedDistance(L2, map.state().origin);
  EXPECT_TRUE(bitIdentical(L.slope_deg, L2.slope_deg));
  EXPECT_TRUE(bitIdentical(L.roughness, L2.roughness));
  EXPECT_TRUE(bitIdentical(L.steppable, L2.steppable));
  EXPECT_TRUE(bitIdentical(f.value, f2.value));
}

TEST(TerrainAnalysis, RejectsBadInput) {
  ElevationMap map;
  SteppabilityConfig c;
  c.window = 4;
  EXPECT_THROW(analyseTerrain(map.state(), 0.04, c), std::invalid_argument);
  c.window = 1;
  EXPECT_THROW(analyseTerrain(map.state(), 0.04, c), std::invalid_argument);
  EXPECT_THROW(analyseTerrain(map.state(), 0.0), std::invalid_argument);
  ElevationMapState bad;
  bad.height.assign(10, 0.0f);
  EXPECT_THROW(analyseTerrain(bad, 0.04), std::invalid_argument);
}

namespace {

// Synthetic layers: all free except an axis-aligned obstacle block rows [r0, r1] x cols [c0, c1].
TerrainLayers blockLayers(int n, int r0, int r1, int c0, int c1) {
  TerrainLayers L;
  L.size = n;
  L.resolution = 0.04;
  L.slope_deg.assign(n * n, 0.0f);
  L.roughness.assign(n * n, 0.0f);
  L.step_height.assign(n * n, 0.0f);
  L.steppable.assign(n * n, 1);
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) L.steppable[r * n + c] = 0;
  return L;
}

Eigen::Vector2d centreOf(const SignedDistanceField& f, int r, int c) {
  return f.origin + f.resolution * Eigen::Vector2d(c - f.size / 2, r - f.size / 2);
}

}  // namespace

TEST(SignedDistance, SingleBlockMatchesAnalyticDistance) {
  const int n = 40, r0 = 15, r1 = 22, c0 = 8, c1 = 17;
  const TerrainLayers L = blockLayers(n, r0, r1, c0, c1);
  const Eigen::Vector2d origin(0.3, -0.5);
  const SignedDistanceField f = signedDistance(L, origin);
  ASSERT_EQ(f.size, n);
  EXPECT_TRUE(f.any_free);
  const double res = f.resolution;
  double max_err = 0.0;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const bool obstacle = r >= r0 && r <= r1 && c >= c0 && c <= c1;
      double d;  // analytic, cell centre to cell centre [cells]
      if (obstacle) {
        d = -std::min({r - r0 + 1, r1 - r + 1, c - c0 + 1, c1 - c + 1});
      } else {
        const int dr = std::max({0, r0 - r, r - r1}), dc = std::max({0, c0 - c, c - c1});
        d = std::hypot(dr, dc);
      }
      const double v = f.value[r * n + c];
      const double e = std::fabs(v - d * res);
      max_err = std::max(max_err, e);
      EXPECT_LT(e, 0.5 * res) << "cell (" << r << ", " << c << ")";
      EXPECT_EQ(v > 0, !obstacle) << "cell (" << r << ", " << c << ")";
      // query at a cell centre returns the cell value
      const Eigen::Vector2d p = centreOf(f, r, c);
      EXPECT_NEAR(f.query(p.x(), p.y()), v, 1e-6);
    }
  std::printf("[ sdf ] single block: max |sdf - analytic| %.3g m (%.3g cells)\n", max_err, max_err / res);

  // Zero crossing on the block boundary: midway between an obstacle and a free cell centre.
  const Eigen::Vector2d left = 0.5 * (centreOf(f, 18, c0 - 1) + centreOf(f, 18, c0));
  EXPECT_NEAR(f.query(left.x(), left.y()), 0.0, 1e-6);

  // Gradient points away from the obstacle at free points near and far from it.
  const Eigen::Vector2d lo = centreOf(f, r0, c0), hi = centreOf(f, r1, c1);
  int checked = 0;
  double min_cos = 1.0;
  for (int r = 0; r < n - 1; ++r)
    for (int c = 0; c < n - 1; ++c) {
      const Eigen::Vector2d p = centreOf(f, r, c) + res * Eigen::Vector2d(0.3, 0.6);
      const Eigen::Vector2d q = p.cwiseMax(lo).cwiseMin(hi);  // nearest point of the obstacle centres' box
      const Eigen::Vector2d away = p - q;
      if (away.norm() < 1.5 * res) continue;  // skip the band where the bilinear patch spans the boundary
      Eigen::Vector2d g;
      const double v = f.query(p.x(), p.y(), &g);
      EXPECT_GT(v, 0.0);
      const double cosang = g.dot(away) / (g.norm() * away.norm());
      min_cos = std::min(min_cos, cosang);
      EXPECT_GT(cosang, 0.5) << "at " << p.transpose() << " grad " << g.transpose();
      ++checked;
    }
  std::printf("[ sdf ] single block: gradient checked at %d free points, min cos(grad, away) %.3f\n", checked, min_cos);
  EXPECT_GT(checked, 1000);
  // Inside the block the gradient points towards the nearest free boundary (value grows outward):
  Eigen::Vector2d g;
  const Eigen::Vector2d in = centreOf(f, 18, c0 + 1) + res * Eigen::Vector2d(0.5, 0.0);
  EXPECT_LT(f.query(in.x(), in.y(), &g), 0.0);
  EXPECT_LT(g.x(), 0.0);  // nearest free side is −x
}

TEST(SignedDistance, QueriesOutsideTheGridClamp) {
  const int n = 20;
  const SignedDistanceField f = signedDistance(blockLayers(n, 5, 9, 5, 9), Eigen::Vector2d(0.02, 0.02));
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d c00 = centreOf(f, 0, 0), cnn = centreOf(f, n - 1, n - 1);
  const double pts[][2] = {{-1e6, -1e6}, {1e6, 1e6}, {-1e6, 1e6}, {c00.x() - 5.0, 0.1}, {nan, 0.0}, {0.0, nan},
                           {inf, -inf},  {nan, nan}, {1e300, -1e300}};
  for (const auto& p : pts) {
    Eigen::Vector2d g;
    const double v = f.query(p[0], p[1], &g);
    EXPECT_TRUE(std::isfinite(v)) << p[0] << ", " << p[1];
    EXPECT_TRUE(g.allFinite());
  }
  EXPECT_DOUBLE_EQ(f.query(-1e6, -1e6), f.value[0]);
  EXPECT_DOUBLE_EQ(f.query(1e6, 1e6), f.value[n * n - 1]);
  EXPECT_DOUBLE_EQ(f.query(c00.x() - 3.0, c00.y()), f.query(c00.x(), c00.y()));
  EXPECT_DOUBLE_EQ(f.query(cnn.x() + 3.0, cnn.y()), f.query(cnn.x(), cnn.y()));
}

TEST(SignedDistance, NoSteppableCellGivesAnyFreeFalseAndFiniteQueries) {
  const int n = 30;
  const SignedDistanceField f = signedDistance(blockLayers(n, 0, n - 1, 0, n - 1), Eigen::Vector2d::Zero());
  EXPECT_FALSE(f.any_free);
  for (float v : f.value) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_LT(v, 0.0f);
  }
  Eigen::Vector2d g;
  EXPECT_TRUE(std::isfinite(f.query(0.0, 0.0, &g)));
  EXPECT_TRUE(g.allFinite());
  EXPECT_TRUE(std::isfinite(f.query(1e9, -1e9)));

  // An unobserved map analysed end to end: nothing steppable either.
  ElevationMap map;
  const TerrainLayers L = analyseTerrain(map.state(), map.config().resolution);
  const SignedDistanceField e = signedDistance(L, map.state().origin);
  EXPECT_FALSE(e.any_free);
  EXPECT_TRUE(std::isfinite(e.query(0.0, 0.0)));

  // And the opposite: everything free gives positive values everywhere.
  TerrainLayers all = blockLayers(n, 0, -1, 0, -1);
  const SignedDistanceField a = signedDistance(all, Eigen::Vector2d::Zero());
  EXPECT_TRUE(a.any_free);
  for (float v : a.value) EXPECT_GT(v, 0.0f);
}


TEST(PlaneSegmentation, TiltedPlaneAndSmallIslands) {
  // Synthetic 30x30 map: z = 0.1 + 0.2·x − 0.1·y everywhere. Steppable: cols 0..19 (left of a wall at
  // col 20); right of the wall rows 6..29; in row 0 a 3-cell island (cols 21..23) and a 4-cell
  // collinear strip (cols 25..28); everything else blocked.
  const int n = 30;
  ElevationMapState s;
  s.origin = {0.3, -0.2};
  s.height.assign(n * n, 0.0f);
  const double res = 0.04;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double x = s.origin.x() + (c - n / 2) * res, y = s.origin.y() + (r - n / 2) * res;
      s.height[r * n + c] = static_cast<float>(0.1 + 0.2 * x - 0.1 * y);
    }
  TerrainLayers L = blockLayers(n, 0, n - 1, 20, 20);  // wall
  for (int c = 21; c < n; ++c) L.steppable[5 * n + c] = 0;
  for (int r = 0; r <= 4; ++r)
    for (int c = 21; c < n; ++c) L.steppable[r * n + c] = (r == 0 && c <= 23) ? 1 : 0;
  // A collinear strip of 4 cells in row 0 at cols 25..28: separated by col 24.
  for (int c = 25; c <= 28; ++c) L.steppable[c] = 1;
  const PlaneSegmentation seg = segmentPlanes(L, s);
  ASSERT_EQ(seg.size, n);
  // Components: left part (cols 0..19), island (3 cells, dropped), strip (4 cells), right part rows 6..29.
  ASSERT_EQ(seg.planes.size(), 3u);
  for (std::size_t i = 1; i < seg.planes.size(); ++i) EXPECT_LT(seg.planes[i - 1].label, seg.planes[i].label);
  const Eigen::Vector3d truth = Eigen::Vector3d(-0.2, 0.1, 1.0).normalized();
  const PlaneSegment& left = seg.planes[0];
  EXPECT_EQ(left.cell_count, 20 * n);
  EXPECT_FALSE(left.degenerate);
  EXPECT_GT(left.normal.dot(truth), 1.0 - 1e-9);
  EXPECT_LT(left.rms, 1e-6);
  const PlaneSegment& strip = seg.planes[1];
  EXPECT_EQ(strip.cell_count, 4);
  EXPECT_TRUE(strip.degenerate);
  EXPECT_GT(strip.normal.z(), 0.0);
  // The strip runs along x: its plane contains the x direction of the true plane, (1, 0, 0.2).
  EXPECT_NEAR(strip.normal.dot(Eigen::Vector3d(1.0, 0.0, 0.2).normalized()), 0.0, 1e-6);
  const PlaneSegment& right = seg.planes[2];
  EXPECT_EQ(right.cell_count, 9 * 24);
  EXPECT_GT(right.normal.dot(truth), 1.0 - 1e-9);
  EXPECT_EQ(seg.segment[0], 0);
  EXPECT_EQ(seg.segment[21], -1);  // island dropped
  EXPECT_EQ(seg.segment[20], -1);  // wall
  std::printf("[ planes ] synthetic: %zu planes, normal error left %.2e rad right %.2e rad\n", seg.planes.size(),
              std::acos(std::min(1.0, left.normal.dot(truth))), std::acos(std::min(1.0, right.normal.dot(truth))));
}

TEST(PlaneSegmentation, StepMapGivesGroundAndTop) {
  TerrainFeature step;
  step.type = TerrainFeature::Type::Box;
  step.center = {1.0, 0.0, 0.05};
  step.size = {0.6, 2.0, 0.1};
  const TerrainModel model(terrainOf({plane(0.0), step}));
  ElevationMap map;
  mapFrames(model, map, {tilted({0.0, 0.0, 0.5}, 30.0), tilted({0.05, 0.02, 0.5}, 30.0), tilted({0.1, 0.0, 0.5}, 30.0)});
  const TerrainLayers L = analyseTerrain(map.state(), map.config().resolution);
  const PlaneSegmentation seg = segmentPlanes(L, map.state());
  const PlaneSegment* ground = nullptr;
  const PlaneSegment* top = nullptr;
  for (const PlaneSegment& p : seg.planes) {
    if (std::fabs(p.centroid.z()) < 0.02 && (!ground || p.cell_count > ground->cell_count)) ground = &p;
    if (std::fabs(p.centroid.z() - 0.1) < 0.02 && (!top || p.cell_count > top->cell_count)) top = &p;
  }
  ASSERT_NE(ground, nullptr);
  ASSERT_NE(top, nullptr);
  std::printf("[ planes ] step 10cm: %zu planes; ground %d cells z %.4f tilt %.3f deg; top %d cells z %.4f tilt %.3f deg\n",
              seg.planes.size(), ground->cell_count, ground->centroid.z(), std::acos(ground->normal.z()) / kDeg,
              top->cell_count, top->centroid.z(), std::acos(top->normal.z()) / kDeg);
  EXPECT_GE(ground->cell_count, 200);
  EXPECT_GE(top->cell_count, 50);
  EXPECT_LT(std::acos(std::min(1.0, ground->normal.z())), 1.0 * kDeg);
  EXPECT_LT(std::acos(std::min(1.0, top->normal.z())), 1.0 * kDeg);
  EXPECT_GT(top->centroid.x(), 0.7);
  EXPECT_LT(top->centroid.x(), 1.3);
}
