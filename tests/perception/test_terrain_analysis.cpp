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

TEST(TerrainAnalysis, RampSlopeWithin1DegreeInEveryInteriorCell) {
  const TerrainFeature ramp = fixtures::ramp(15.0);
  const TerrainModel model(terrainOf({plane(0.0), ramp}));
  ElevationMap map;
  mapFrames(model, map, {tilted({-1.0, 0.0, 0.5}, 30.0), tilted({-0.9, 0.05, 0.5}, 30.0), tilted({-0.8, 0.0, 0.5}, 30.0)});

  // (a) The fit itself: the rendered map's observed cells, heights replaced by the terrain at the cell
  // centres (and no centroid offsets).
  ElevationMapState exact = map.state();
  exact.offset_x.clear();
  exact.offset_y.clear();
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
  EXPECT_LT(ex.max_err, 0.01);
  EXPECT_EQ(ex.steppable, ex.interior);

  // (b) The rendered map. A cell's height is the mean of its points, which the oblique camera spreads
  // unevenly over the cell: fitted at the cell centres (offsets dropped) the 3x3 slope is off by up to
  // ~5°; fitted at the point centroids the map keeps, every interior cell is within 1° for every window.
  ElevationMapState centres = map.state();
  centres.offset_x.clear();
  centres.offset_y.clear();
  const SlopeStats old = rampStats(map, centres, {});
  std::printf("[ terrain ] ramp 15deg, rendered map, 3x3 at cell centres: max |slope - 15| %.2f deg, %d / %d "
              "within 1 deg\n",
              old.max_err, old.within_1deg, old.interior);
  EXPECT_GT(old.max_err, 2.0);  // why the centroids are needed
  for (int w : {3, 5, 7}) {
    SteppabilityConfig c;
    c.window = w;
    const SlopeStats st = rampStats(map, map.state(), c);
    std::printf("[ terrain ] ramp 15deg, rendered map, %dx%d at point centroids: %d interior, mean slope %.3f deg, "
                "max |slope - 15| %.3f deg, %d within 1 deg, max roughness %.2f mm, %d steppable\n",
                w, w, st.interior, st.sum / st.interior, st.max_err, st.within_1deg, 1e3 * st.max_rough, st.steppable);
    EXPECT_GE(st.interior, w == 3 ? 1000 : 400);
    EXPECT_EQ(st.within_1deg, st.interior);  // EVERY interior cell within 1°
    EXPECT_LT(st.max_err, 1.0);
    EXPECT_EQ(st.steppable, st.interior);  // 15° < 30°, smooth, step over the window < 15 cm
  }

  // The query layer: steppable cells' heights moved to their centres along the local plane.
  const TerrainLayers L = analyseTerrain(map.state(), map.config().resolution);
  double raw_err = 0.0, centre_err = 0.0;
  for (int r = 0; r < 100; ++r)
    for (int c = 0; c < 100; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * 100 + c;
      if (!L.steppable[i] || map.cellCenter(r, c).x() < 0.06) continue;  // clear of the kink
      const Eigen::Vector2d p = map.cellCenter(r, c);
      raw_err = std::max(raw_err, std::fabs(map.state().height[i] - model.heightAt(p.x(), p.y())));
      centre_err = std::max(centre_err, std::fabs(L.centre_height[i] - model.heightAt(p.x(), p.y())));
    }
  std::printf("[ terrain ] ramp 15deg: max |height - terrain at the cell centre|: raw %.3f mm, centre_height %.4f mm\n",
              1e3 * raw_err, 1e3 * centre_err);
  EXPECT_GT(raw_err, 0.002);
  EXPECT_LT(centre_err, 1e-4);

  // A stricter slope limit alone rejects the ramp.
  SteppabilityConfig strict;
  strict.max_slope_deg = 10.0;
  EXPECT_EQ(rampStats(map, map.state(), strict).steppable, 0);
}

TEST(TerrainAnalysis, StepIsNonSteppableOnlyOnItsEdgeBand) {
  const Terrain t = stepTerrain();
  const TerrainModel model(t);
  ElevationMap map;
  mapFrames(model, map, stepViews());
  const double res = map.config().resolution, m = 1.5 * res;
  // Within ±1 cell of the cell that the edge line crosses (the 3x3 window straddles the edge).
  auto nearEdge = [&](const Eigen::Vector2d& p) { return nearStepEdge(p, m); };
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

  // Why the window is 3x3: with the seed's 15 cm step limit only the slope stops the edge, and a 7x7 plane
  // across a 10 cm step tilts less than 30°.
  SteppabilityConfig wide;
  wide.window = 7;
  const TerrainLayers W = analyseTerrain(map.state(), res, wide);
  int wide_front_blocked = 0;
  for (int r = 0; r < 100; ++r)
    for (int c = 0; c < 100; ++c) {
      const Eigen::Vector2d p = map.cellCenter(r, c);
      const std::size_t i = static_cast<std::size_t>(r) * 100 + c;
      if (!std::isnan(map.state().height[i]) && std::fabs(p.x() - 0.7) < 0.5 * res && std::fabs(p.y()) < 0.9)
        wide_front_blocked += W.steppable[i] == 0;
    }
  std::printf("[ terrain ] step 10cm, 7x7 window: front edge row %d blocked (3x3: %d)\n", wide_front_blocked,
              front_edge_blocked);
  EXPECT_LT(wide_front_blocked, front_edge_blocked / 2);

  // The SDF of this map: negative on the front edge, positive on the box top and on the ground before it.
  const GridGeometry grid{100, res, map.state().origin};
  const SignedDistanceField f = signedDistance(grid, L.steppable);
  EXPECT_TRUE(f.any_free);
  EXPECT_LT(f.query(0.7, 0.0), 0.0);
  EXPECT_GT(f.query(1.0, 0.0), 0.0);
  EXPECT_GT(f.query(0.5, 0.0), 0.0);
  // Deterministic: a second run is bit-identical.
  const TerrainLayers L2 = analyseTerrain(map.state(), res);
  const SignedDistanceField f2 = signedDistance(grid, L2.steppable);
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
  ElevationMapState odd = map.state();
  odd.offset_y.pop_back();
  EXPECT_THROW(analyseTerrain(odd, 0.04), std::invalid_argument);
}

// Unobserved cells take the height of the nearest observed cell; nothing observed gives 0.
TEST(TerrainAnalysis, FilledHeightsComeFromTheNearestObservedCell) {
  const int n = 20;
  ElevationMapState s;
  s.height.assign(n * n, std::numeric_limits<float>::quiet_NaN());
  s.height[2 * n + 3] = 0.25f;    // (2, 3)
  s.height[15 * n + 16] = -0.1f;  // (15, 16)
  s.height[15 * n + 2] = 0.5f;    // (15, 2)
  const TerrainLayers L = analyseTerrain(s, 0.04);
  int checked = 0;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double d[3] = {std::hypot(r - 2, c - 3), std::hypot(r - 15, c - 16), std::hypot(r - 15, c - 2)};
      const float h[3] = {0.25f, -0.1f, 0.5f};
      const int k = static_cast<int>(std::min_element(d, d + 3) - d);
      double second = 1e9;
      for (int j = 0; j < 3; ++j)
        if (j != k) second = std::min(second, d[j]);
      const float f = L.centre_height[static_cast<std::size_t>(r) * n + c];
      ASSERT_TRUE(std::isfinite(f));
      if (second - d[k] < 1.0) continue;  // the 5x5 chamfer metric may pick either of two near-equidistant cells
      EXPECT_EQ(f, h[k]) << r << ", " << c;
      ++checked;
    }
  EXPECT_GT(checked, 300);
  ElevationMapState empty;
  empty.height.assign(n * n, std::numeric_limits<float>::quiet_NaN());
  for (float f : analyseTerrain(empty, 0.04).centre_height) EXPECT_EQ(f, 0.0f);
}


namespace {

constexpr double kRes = 0.04;

// All free except an axis-aligned obstacle block rows [r0, r1] x cols [c0, c1] (empty if r1 < r0).
std::vector<std::uint8_t> blockMask(int n, int r0, int r1, int c0, int c1) {
  std::vector<std::uint8_t> m(static_cast<std::size_t>(n) * n, 1);
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) m[static_cast<std::size_t>(r) * n + c] = 0;
  return m;
}

// Cells of the block inflated by a disc of k cells: centre within k cells of a block cell centre.
bool inInflatedBlock(int r, int c, int r0, int r1, int c0, int c1, int k) {
  const int dr = std::max({0, r0 - r, r - r1}), dc = std::max({0, c0 - c, c - c1});
  return dr * dr + dc * dc <= k * k;
}

// Exact signed distance [cells] by brute force: + distance to the nearest obstacle cell for a free cell,
// − distance to the nearest free cell for an obstacle cell (centre to centre).
std::vector<double> bruteForceSdf(int n, const std::vector<bool>& obstacle) {
  std::vector<double> d(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n * n; ++i) {
    double best = 1e9;
    for (int j = 0; j < n * n; ++j)
      if (obstacle[j] != obstacle[i]) best = std::min(best, std::hypot(i / n - j / n, i % n - j % n));
    d[i] = obstacle[i] ? -best : best;
  }
  return d;
}

SdfConfig sdfConfig(int dilation, double sigma = 0.0) {
  SdfConfig c;
  c.dilation_cells = dilation;
  c.smoothing_sigma_cells = sigma;
  return c;
}

}  // namespace

TEST(SignedDistance, SingleBlockMatchesAnalyticDistance) {
  const int n = 40, r0 = 15, r1 = 22, c0 = 8, c1 = 17;
  const GridGeometry grid{n, kRes, {0.3, -0.5}};
  const SignedDistanceField f = signedDistance(grid, blockMask(n, r0, r1, c0, c1), sdfConfig(0));
  ASSERT_EQ(f.grid.size, n);
  EXPECT_TRUE(f.any_free);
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
      const double e = std::fabs(v - d * kRes);
      max_err = std::max(max_err, e);
      EXPECT_LT(e, 0.5 * kRes) << "cell (" << r << ", " << c << ")";
      EXPECT_EQ(v > 0, !obstacle) << "cell (" << r << ", " << c << ")";
      EXPECT_EQ(f.obstacle[r * n + c], obstacle ? 1 : 0);
      // query at a cell centre returns the cell value
      const Eigen::Vector2d p = grid.cellCenter(r, c);
      EXPECT_NEAR(f.query(p.x(), p.y()), v, 1e-6);
    }
  std::printf("[ sdf ] single block: max |sdf - analytic| %.3g m (%.3g cells)\n", max_err, max_err / kRes);

  // Zero crossing on the block boundary: midway between an obstacle and a free cell centre.
  const Eigen::Vector2d left = 0.5 * (grid.cellCenter(18, c0 - 1) + grid.cellCenter(18, c0));
  EXPECT_NEAR(f.query(left.x(), left.y()), 0.0, 1e-6);

  // Gradient points away from the obstacle at free points near and far from it.
  const Eigen::Vector2d lo = grid.cellCenter(r0, c0), hi = grid.cellCenter(r1, c1);
  int checked = 0;
  double min_cos = 1.0;
  for (int r = 0; r < n - 1; ++r)
    for (int c = 0; c < n - 1; ++c) {
      const Eigen::Vector2d p = grid.cellCenter(r, c) + kRes * Eigen::Vector2d(0.3, 0.6);
      const Eigen::Vector2d q = p.cwiseMax(lo).cwiseMin(hi);  // nearest point of the obstacle centres' box
      const Eigen::Vector2d away = p - q;
      if (away.norm() < 1.5 * kRes) continue;  // skip the band where the bilinear patch spans the boundary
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
  const Eigen::Vector2d in = grid.cellCenter(18, c0 + 1) + kRes * Eigen::Vector2d(0.5, 0.0);
  EXPECT_LT(f.query(in.x(), in.y(), &g), 0.0);
  EXPECT_LT(g.x(), 0.0);  // nearest free side is −x
}

// Inflation by 1 and 2 cells: the obstacle set is the block grown by the disc, and the field is the exact
// signed distance of that set, within half a cell.
TEST(SignedDistance, InflatedObstaclesMatchTheDiscDilation) {
  const int n = 30, r0 = 10, r1 = 14, c0 = 8, c1 = 19;
  const GridGeometry grid{n, kRes, {0.0, 0.0}};
  const std::vector<std::uint8_t> mask = blockMask(n, r0, r1, c0, c1);
  for (int k : {1, 2}) {
    const SignedDistanceField f = signedDistance(grid, mask, sdfConfig(k));
    std::vector<bool> inflated(static_cast<std::size_t>(n) * n);
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) inflated[r * n + c] = inInflatedBlock(r, c, r0, r1, c0, c1, k);
    const std::vector<double> truth = bruteForceSdf(n, inflated);
    double max_err = 0.0;
    for (int i = 0; i < n * n; ++i) {
      ASSERT_EQ(f.obstacle[i], inflated[i] ? 1 : 0) << "k " << k << " cell " << i;
      max_err = std::max(max_err, std::fabs(f.value[i] - truth[i] * kRes));
    }
    std::printf("[ sdf ] block inflated by %d: max |sdf - exact| %.3g cells\n", k, max_err / kRes);
    EXPECT_LT(max_err, 0.5 * kRes);
    // The free side of the original boundary moved out by k cells: the cell k + 1 left of the block
    // is one cell from the inflated set.
    EXPECT_NEAR(f.value[12 * n + c0 - k - 1], kRes, 1e-6);
  }
}

// Gaussian smoothing (BORDER_REPLICATE) keeps the zero crossing of a straight edge (the blurred step is
// antisymmetric about it) and a linear stretch of the field, and is deterministic.
TEST(SignedDistance, SmoothingKeepsStraightEdgesAndLinearStretches) {
  const int n = 40;
  const GridGeometry grid{n, kRes, {0.0, 0.0}};
  const std::vector<std::uint8_t> mask = blockMask(n, 10, 29, 10, 29);
  const SignedDistanceField raw = signedDistance(grid, mask, sdfConfig(0));
  const SignedDistanceField f = signedDistance(grid, mask, sdfConfig(0, 1.0));
  const SignedDistanceField f2 = signedDistance(grid, mask, sdfConfig(0, 1.0));
  EXPECT_TRUE(bitIdentical(f.value, f2.value));
  EXPECT_FALSE(bitIdentical(f.value, raw.value));
  for (float v : f.value) ASSERT_TRUE(std::isfinite(v));
  // Mid-edge crossing (row 19.5 between cols 9 and 10): still zero.
  const Eigen::Vector2d mid = 0.5 * (grid.cellCenter(19, 9) + grid.cellCenter(20, 10));
  EXPECT_NEAR(f.query(mid.x(), mid.y()), 0.0, 1e-6);
  // Col 5, rows 16..23: the kernel (radius 4) sees only the linear stretch 10 − col of the free side.
  for (int r = 16; r <= 23; ++r) EXPECT_NEAR(f.value[r * n + 5], raw.value[r * n + 5], 1e-6);
  EXPECT_NEAR(raw.value[20 * n + 5], 5 * kRes, 1e-6);
  // Near the edge the step is softened: |value| shrinks there.
  EXPECT_LT(std::fabs(f.value[20 * n + 9]), std::fabs(raw.value[20 * n + 9]));
  EXPECT_THROW(signedDistance(grid, mask, sdfConfig(0, -1.0)), std::invalid_argument);
  EXPECT_THROW(signedDistance(grid, mask, sdfConfig(-1)), std::invalid_argument);
}

TEST(SignedDistance, QueriesOutsideTheGridClamp) {
  const int n = 20;
  const GridGeometry grid{n, kRes, {0.02, 0.02}};
  const SignedDistanceField f = signedDistance(grid, blockMask(n, 5, 9, 5, 9));
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d c00 = grid.cellCenter(0, 0), cnn = grid.cellCenter(n - 1, n - 1);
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
  int r, c;
  EXPECT_FALSE(grid.cellOf(nan, 0.0, r, c));
  EXPECT_FALSE(grid.cellOf(1e300, 0.0, r, c));
  ASSERT_TRUE(grid.cellOf(cnn.x() + 0.49 * kRes, cnn.y() - 0.49 * kRes, r, c));
  EXPECT_EQ(r, n - 1);
  EXPECT_EQ(c, n - 1);
}

TEST(SignedDistance, NoSteppableCellGivesAnyFreeFalseAndFiniteQueries) {
  const int n = 30;
  const GridGeometry grid{n, kRes, {0.0, 0.0}};
  const SignedDistanceField f = signedDistance(grid, blockMask(n, 0, n - 1, 0, n - 1));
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
  const SignedDistanceField e = signedDistance({100, 0.04, map.state().origin}, L.steppable);
  EXPECT_FALSE(e.any_free);
  EXPECT_TRUE(std::isfinite(e.query(0.0, 0.0)));

  // Inflation can take the last free cell away: a single free cell with dilation 1.
  std::vector<std::uint8_t> one(static_cast<std::size_t>(n) * n, 0);
  one[15 * n + 15] = 1;
  EXPECT_TRUE(signedDistance(grid, one, sdfConfig(0)).any_free);
  EXPECT_FALSE(signedDistance(grid, one, sdfConfig(1)).any_free);

  // And the opposite: everything free gives positive values everywhere.
  const SignedDistanceField a = signedDistance(grid, blockMask(n, 0, -1, 0, -1));
  EXPECT_TRUE(a.any_free);
  for (float v : a.value) EXPECT_GT(v, 0.0f);
}

// Obstacle heights: cells of the inflated obstacle set take the highest height within the disc plus the
// margin; the rest keep their height.
TEST(SignedDistance, ObstacleHeightsAreRaisedAndInflated) {
  const int n = 12;
  const GridGeometry grid{n, kRes, {0.0, 0.0}};
  std::vector<float> h(static_cast<std::size_t>(n) * n, 0.1f);
  h[5 * n + 5] = 0.3f;
  std::vector<std::uint8_t> steppable(h.size(), 1);
  steppable[5 * n + 5] = 0;  // a tall post
  steppable[0] = 0;          // a low obstacle in the corner
  SdfConfig c;               // dilation 1, margin 2 cm
  const std::vector<float> o = obstacleHeights(signedDistance(grid, steppable, c), h, c);
  EXPECT_FLOAT_EQ(o[5 * n + 5], 0.32f);
  for (int d : {-1, 1}) {
    EXPECT_FLOAT_EQ(o[(5 + d) * n + 5], 0.32f);
    EXPECT_FLOAT_EQ(o[5 * n + 5 + d], 0.32f);
    EXPECT_FLOAT_EQ(o[(5 + d) * n + 5 + d], 0.1f);  // diagonal: √2 > 1 cell, not inflated
  }
  EXPECT_FLOAT_EQ(o[0], 0.12f);
  EXPECT_FLOAT_EQ(o[1], 0.12f);
  EXPECT_FLOAT_EQ(o[n + 1], 0.1f);
  EXPECT_FLOAT_EQ(o[8 * n + 8], 0.1f);
  // A step edge: the non-steppable edge cell holds a mix of both levels; every inflated cell next to the
  // top stands the margin above the top.
  std::vector<float> edge(h.size(), 0.0f);
  std::vector<std::uint8_t> free_cells(h.size(), 1);
  for (int r = 0; r < n; ++r) {
    for (int col = 6; col < n; ++col) edge[r * n + col] = 0.1f;
    edge[r * n + 6] = 0.06f;
    free_cells[r * n + 6] = 0;
  }
  const std::vector<float> e = obstacleHeights(signedDistance(grid, free_cells, c), edge, c);
  EXPECT_FLOAT_EQ(e[4 * n + 5], 0.08f);   // inflated, ground side: its disc holds 0, 0.06
  EXPECT_FLOAT_EQ(e[4 * n + 6], 0.12f);   // the edge cell: the top next to it + margin
  EXPECT_FLOAT_EQ(e[4 * n + 7], 0.12f);   // inflated, top side
  EXPECT_FLOAT_EQ(e[4 * n + 8], 0.1f);    // free
  c.dilation_cells = 0;
  const std::vector<float> o0 = obstacleHeights(signedDistance(grid, steppable, c), h, c);
  EXPECT_FLOAT_EQ(o0[5 * n + 5], 0.32f);
  EXPECT_FLOAT_EQ(o0[5 * n + 6], 0.1f);
  EXPECT_THROW(obstacleHeights(signedDistance(grid, steppable, c), std::vector<float>(3), c), std::invalid_argument);
}
