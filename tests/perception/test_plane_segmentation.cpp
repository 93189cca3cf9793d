// Plane segmentation (engine/perception/plane_segmentation): components, PCA planes, refinement (rejection
// and the split by normals), boundary polygons, convex foothold pieces and foothold queries — on synthetic
// layouts with exact answers and on maps rendered by the noise-free camera.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "engine/perception/elevation_map.hpp"
#include "engine/perception/plane_segmentation.hpp"
#include "engine/perception/terrain_analysis.hpp"
#include "engine/sim/terrain.hpp"

#include "tests/perception/map_fixtures.hpp"

using namespace terrace;
using namespace terrace::fixtures;

namespace {

constexpr double kRes = 0.04;

// A synthetic n x n map of the plane z = z0 + gx·x + gy·y (cell centres, no offsets) with matching layers,
// every cell steppable unless `blocked` says otherwise.
struct Synthetic {
  ElevationMapState map;
  TerrainLayers layers;
  GridGeometry grid;
};
template <class Blocked>
Synthetic synthetic(int n, const Eigen::Vector2d& origin, double z0, double gx, double gy, Blocked blocked) {
  Synthetic s;
  s.grid = GridGeometry{n, kRes, origin};
  s.map.origin = origin;
  s.map.height.resize(static_cast<std::size_t>(n) * n);
  TerrainLayers& L = s.layers;
  L.size = n;
  L.resolution = kRes;
  for (auto* v : {&L.slope_deg, &L.roughness, &L.step_height}) v->assign(s.map.height.size(), 0.0f);
  L.gradient_x.assign(s.map.height.size(), static_cast<float>(gx));
  L.gradient_y.assign(s.map.height.size(), static_cast<float>(gy));
  L.steppable.assign(s.map.height.size(), 1);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const Eigen::Vector2d p = s.grid.cellCenter(r, c);
      s.map.height[static_cast<std::size_t>(r) * n + c] = static_cast<float>(z0 + gx * p.x() + gy * p.y());
      if (blocked(r, c)) L.steppable[static_cast<std::size_t>(r) * n + c] = 0;
    }
  return s;
}

// Every piece is a strictly convex counter-clockwise polygon of at most 16 vertices with unit half-plane
// rows agreeing with its vertices, and every point of it (sampled every half cell) lies in a cell of its
// plane at least the inset (less 1 cm: the bilinear distance between cell centres cuts corners) from
// every cell that is not.
// Returns the area the pieces cover (their union, by the samples) [m²].
double checkPieces(const PlaneSegmentation& seg, int k, const PlaneConfig& c = {}) {
  const PlaneSegment& p = seg.planes[static_cast<std::size_t>(k)];
  const GridGeometry& g = seg.grid;
  std::vector<Eigen::Vector2d> outside;  // centres of the cells not in the plane
  for (int i = 0; i < g.size * g.size; ++i)
    if (seg.segment[static_cast<std::size_t>(i)] != k) outside.push_back(g.cellCenter(i / g.size, i % g.size));
  const double step = 0.5 * kRes;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = -lo;
  for (const ConvexPolygon& q : p.polygons) {
    const std::size_t m = q.vertices.size();
    EXPECT_GE(m, 3u);
    EXPECT_LE(m, 16u);
    EXPECT_EQ(q.A.rows(), static_cast<Eigen::Index>(m));
    EXPECT_GE(q.area(), c.min_polygon_area);
    for (std::size_t i = 0; i < m; ++i) {
      const Eigen::Vector2d a = q.vertices[i], b = q.vertices[(i + 1) % m], d = q.vertices[(i + 2) % m];
      EXPECT_GT((b - a).x() * (d - b).y() - (b - a).y() * (d - b).x(), 0.0) << "not convex at vertex " << (i + 1) % m;
      EXPECT_NEAR(q.A.row(static_cast<Eigen::Index>(i)).norm(), 1.0, 1e-12);
      EXPECT_GE((q.A * a + q.b).minCoeff(), -1e-9);
      lo = lo.cwiseMin(a);
      hi = hi.cwiseMax(a);
    }
  }
  int covered = 0;
  for (double x = lo.x(); x <= hi.x(); x += step)
    for (double y = lo.y(); y <= hi.y(); y += step) {
      const Eigen::Vector2d pt(x, y);
      bool in = false;
      for (const ConvexPolygon& q : p.polygons) in = in || q.contains(pt);
      if (!in) continue;
      ++covered;
      EXPECT_EQ(seg.planeAt(x, y), k) << "at " << pt.transpose();
      double nearest = 1e9;  // to the squares of the cells not in the plane
      for (const Eigen::Vector2d& o : outside)
        nearest = std::min(nearest, ((pt - o).cwiseAbs().array() - 0.5 * kRes).cwiseMax(0.0).matrix().norm());
      EXPECT_GE(nearest, c.foothold_inset - 0.01) << "at " << pt.transpose();
    }
  return covered * step * step;
}

}  // namespace

TEST(PlaneSegmentation, TiltedPlaneAndSmallIslands) {
  // 30x30 map of z = 0.1 + 0.2·x − 0.1·y. Steppable: cols 0..19 (left of a wall at col 20); right of the
  // wall rows 6..29; in row 0 a 3-cell island (cols 21..23) and a 4-cell collinear strip (cols 25..28).
  const int n = 30;
  const Synthetic s = synthetic(n, {0.3, -0.2}, 0.1, 0.2, -0.1, [](int r, int c) {
    if (c == 20) return true;
    if (c < 20 || r >= 6) return false;
    if (r == 0) return c == 24 || c == 29;
    return true;
  });
  const PlaneSegmentation seg = segmentPlanes(s.layers, s.map);
  ASSERT_EQ(seg.grid.size, n);
  // Components: left part, island (3 cells, dropped), strip (4 cells), right part rows 6..29.
  ASSERT_EQ(seg.planes.size(), 3u);
  EXPECT_EQ(seg.rejected_small, 1);
  EXPECT_EQ(seg.rejected_rough, 0);
  EXPECT_EQ(seg.split, 0);
  for (std::size_t i = 1; i < seg.planes.size(); ++i) EXPECT_LT(seg.planes[i - 1].label, seg.planes[i].label);
  const Eigen::Vector3d truth = Eigen::Vector3d(-0.2, 0.1, 1.0).normalized();
  const PlaneSegment& left = seg.planes[0];
  EXPECT_EQ(left.cell_count, 20 * n);
  EXPECT_FALSE(left.degenerate);
  EXPECT_GT(left.normal.dot(truth), 1.0 - 1e-9);
  EXPECT_LT(left.rms, 1e-6);
  EXPECT_NEAR(left.offset, left.normal.dot(left.centroid), 1e-9);  // an exact plane: the robust refinement only rounds
  EXPECT_NEAR(left.heightAt(0.1, 0.2), 0.1 + 0.2 * 0.1 - 0.1 * 0.2, 1e-6);
  const PlaneSegment& strip = seg.planes[1];
  EXPECT_EQ(strip.cell_count, 4);
  EXPECT_TRUE(strip.degenerate);
  EXPECT_GT(strip.normal.z(), 0.0);
  EXPECT_NEAR(strip.normal.dot(Eigen::Vector3d(1.0, 0.0, 0.2).normalized()), 0.0, 1e-6);
  EXPECT_TRUE(strip.polygons.empty());  // one cell wide: no room inside the inset
  const PlaneSegment& right = seg.planes[2];
  EXPECT_EQ(right.cell_count, 9 * 24);
  EXPECT_GT(right.normal.dot(truth), 1.0 - 1e-9);
  EXPECT_EQ(seg.segment[0], 0);
  EXPECT_EQ(seg.segment[21], -1);  // island dropped ...
  EXPECT_EQ(seg.refined_steppable[21], 0);  // ... and no longer steppable
  EXPECT_EQ(s.layers.steppable[21], 1);
  EXPECT_EQ(seg.segment[20], -1);  // wall
  for (std::size_t i = 0; i < seg.segment.size(); ++i) ASSERT_EQ(seg.refined_steppable[i], seg.segment[i] >= 0);

  // The left region's boundary is the four corner cells' centres, counter-clockwise.
  ASSERT_EQ(left.boundary.size(), 4u);
  double area = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d &a = left.boundary[i], &b = left.boundary[(i + 1) % 4];
    area += 0.5 * (a.x() * b.y() - b.x() * a.y());
  }
  EXPECT_NEAR(area, (19 * kRes) * ((n - 1) * kRes), 1e-12);  // positive: counter-clockwise
  for (const Eigen::Vector2d& corner : {s.grid.cellCenter(0, 0), s.grid.cellCenter(0, 19), s.grid.cellCenter(n - 1, 0),
                                        s.grid.cellCenter(n - 1, 19)}) {
    bool found = false;
    for (const Eigen::Vector2d& b : left.boundary) found |= b.isApprox(corner);
    EXPECT_TRUE(found) << corner.transpose();
  }
  // Foothold regions grown inside the inset rectangles: the first (largest) covers most of each.
  const PlaneConfig c;
  const double inset_left = (20 * kRes - 2 * c.foothold_inset) * (n * kRes - 2 * c.foothold_inset);
  const double inset_right = (9 * kRes - 2 * c.foothold_inset) * (24 * kRes - 2 * c.foothold_inset);
  ASSERT_FALSE(left.polygons.empty());
  ASSERT_FALSE(right.polygons.empty());
  std::printf("[ planes ] grown regions: left %zu (first %.0f%% of the inset), right %zu (first %.0f%%)\n",
              left.polygons.size(), 100 * left.polygons[0].area() / inset_left, right.polygons.size(),
              100 * right.polygons[0].area() / inset_right);
  EXPECT_GT(left.polygons[0].area(), 0.8 * inset_left);
  EXPECT_GT(right.polygons[0].area(), 0.8 * inset_right);
  // (89 % here: the first seed is the roomy cell nearest the map centre, not the rectangle's centre.)
  EXPECT_GT(checkPieces(seg, 0), 0.85 * inset_left);
  EXPECT_GT(checkPieces(seg, 2), 0.85 * inset_right);
  std::printf("[ planes ] synthetic: %zu planes, normal error left %.2e rad right %.2e rad\n", seg.planes.size(),
              std::acos(std::min(1.0, left.normal.dot(truth))), std::acos(std::min(1.0, right.normal.dot(truth))));
}

// An L-shaped region and a square ring: regions grown inside, avoiding the hole, largest first.
TEST(PlaneSegmentation, ConvexRegionsOfNonConvexRegions) {
  const int n = 40;
  // L: rows 2..21 x cols 2..7 plus rows 2..7 x cols 8..21. Ring: rows 25..38 x cols 25..38 minus 29..34.
  auto inL = [](int r, int c) { return r >= 2 && c >= 2 && ((r <= 21 && c <= 7) || (r <= 7 && c <= 21)); };
  auto inRing = [](int r, int c) {
    return r >= 25 && r <= 38 && c >= 25 && c <= 38 && !(r >= 29 && r <= 34 && c >= 29 && c <= 34);
  };
  const Synthetic s = synthetic(n, {0.0, 0.0}, 0.05, 0.0, 0.0, [&](int r, int c) { return !inL(r, c) && !inRing(r, c); });
  const PlaneSegmentation seg = segmentPlanes(s.layers, s.map);
  ASSERT_EQ(seg.planes.size(), 2u);
  const PlaneSegment& l = seg.planes[0];
  const PlaneSegment& ring = seg.planes[1];
  EXPECT_EQ(l.cell_count, 20 * 6 + 6 * 14);
  EXPECT_EQ(ring.cell_count, 14 * 14 - 6 * 6);
  // L: one region per bar (convex pieces cannot turn the corner), covering most of the inset L.
  const PlaneConfig c;
  const double bar = 6 * kRes - 2 * c.foothold_inset;
  const double inset_l = bar * (20 * kRes - 2 * c.foothold_inset) + bar * (14 * kRes);
  ASSERT_GE(l.polygons.size(), 2u);
  const double l_area = checkPieces(seg, 0);
  std::printf("[ planes ] L: %zu regions covering %.0f%% of the inset; ring: %zu regions\n", l.polygons.size(),
              100 * l_area / inset_l, ring.polygons.size());
  EXPECT_GT(l_area, 0.75 * inset_l);
  // Ring: regions along its sides, none over the hole.
  EXPECT_GE(ring.polygons.size(), 2u);
  checkPieces(seg, 1);
  for (const ConvexPolygon& q : ring.polygons)
    for (int r = 29; r <= 34; ++r)
      for (int col = 29; col <= 34; ++col) EXPECT_FALSE(q.contains(s.grid.cellCenter(r, col)));
  for (std::size_t j = 1; j < ring.polygons.size(); ++j) EXPECT_GE(ring.polygons[j - 1].area(), ring.polygons[j].area() - 1e-12);
  // The L's boundary (outer contour through the boundary cells' centres): its 6 corners, the inner one
  // cut diagonally by the 8-connected trace (cells (7, 8) -> (8, 7)), so 7 vertices.
  ASSERT_EQ(l.boundary.size(), 7u);
  for (const Eigen::Vector2d& corner : {s.grid.cellCenter(2, 2), s.grid.cellCenter(2, 21), s.grid.cellCenter(7, 21),
                                        s.grid.cellCenter(7, 8), s.grid.cellCenter(8, 7), s.grid.cellCenter(21, 7),
                                        s.grid.cellCenter(21, 2)}) {
    bool found = false;
    for (const Eigen::Vector2d& b : l.boundary) found |= b.isApprox(corner);
    EXPECT_TRUE(found) << corner.transpose();
  }
  // max_polygons caps the regions.
  PlaneConfig one;
  one.max_polygons = 1;
  EXPECT_EQ(segmentPlanes(s.layers, s.map, one).planes[1].polygons.size(), 1u);
}

// A stair tread: a long strip (0.32 m deep, 4 m wide) that notches every 0.48 m cut into pieces no convex
// polygon can cross, a cell deeper at one end (as a stale or noisy map makes a tread look). Past a few
// centimetres of room every piece serves a foot as well, so the few polygons the plane gets must go where
// the robot (the map centre) is: deepest first (seed_room unbounded) puts them all at the deeper end.
TEST(PlaneSegmentation, ATreadsPolygonsGoWhereTheRobotIs) {
  const int n = 100;
  const auto tread = [](int r, int c) { return c >= 58 && c <= (r < 36 ? 66 : 65) && (r % 12 != 0 || c == 58); };
  const Synthetic s = synthetic(n, {0.0, 0.0}, 0.15, 0.0, 0.0, [&](int r, int c) { return !tread(r, c); });
  const Eigen::Vector2d beside = s.grid.cellCenter(50, 62);  // on the tread, nearest the robot
  const auto covers = [&](const PlaneConfig& c) {
    const PlaneSegmentation seg = segmentPlanes(s.layers, s.map, c);
    EXPECT_EQ(seg.planes.size(), 1u);
    bool in = false;
    for (const ConvexPolygon& q : seg.planes.at(0).polygons) in = in || q.contains(beside);
    checkPieces(seg, 0, c);
    return in;
  };
  const PlaneConfig c;
  EXPECT_TRUE(covers(c)) << "no polygon on the tread beside the robot";
  PlaneConfig deepest = c;
  deepest.seed_room = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(covers(deepest)) << "the test's tread no longer tells the seed orders apart";
}

// Projection onto a piece and the foothold rule: the plane under the point, else the nearest piece.
TEST(PlaneSegmentation, FootholdQueriesAndProjection) {
  const int n = 30;
  // Two flat rectangles at different heights: rows 2..12 x cols 2..12 (z = 0) and rows 2..12 x cols 18..27
  // (z = 0.1 via a blocked gap), plus a 1-cell wide strip rows 20..25 at col 5 (a plane without pieces).
  Synthetic s = synthetic(n, {0.02, 0.02}, 0.0, 0.0, 0.0, [](int r, int c) {
    const bool a = r >= 2 && r <= 12 && c >= 2 && c <= 12, b = r >= 2 && r <= 12 && c >= 18 && c <= 27;
    return !(a || b || (c == 5 && r >= 20 && r <= 25));
  });
  for (int r = 0; r < n; ++r)
    for (int c = 18; c < n; ++c) s.map.height[static_cast<std::size_t>(r) * n + c] = 0.1f;
  const PlaneSegmentation seg = segmentPlanes(s.layers, s.map);
  ASSERT_EQ(seg.planes.size(), 3u);
  ASSERT_FALSE(seg.planes[0].polygons.empty());
  ASSERT_FALSE(seg.planes[1].polygons.empty());
  EXPECT_TRUE(seg.planes[2].polygons.empty());
  EXPECT_NEAR(seg.planes[1].heightAt(0.5, 0.3), 0.1, 1e-6);
  checkPieces(seg, 0);
  checkPieces(seg, 1);
  const ConvexPolygon& A = seg.planes[0].polygons[0];
  const Eigen::Vector2d centre = s.grid.cellCenter(7, 7);

  // Inside a piece: the point itself.
  Foothold f = seg.foothold(centre);
  EXPECT_EQ(f.plane, 0);
  EXPECT_EQ(f.polygon, 0);
  EXPECT_TRUE(f.under);
  EXPECT_EQ(f.distance, 0.0);
  EXPECT_EQ(f.projection, centre);
  // On the plane's border cell, outside its (inset) piece: projected onto the piece, from under it.
  const Eigen::Vector2d rim = s.grid.cellCenter(2, 7);
  f = seg.foothold(rim);
  EXPECT_EQ(f.plane, 0);
  EXPECT_TRUE(f.under);
  EXPECT_GT(f.distance, 0.0);
  EXPECT_LT(f.distance, 0.05);
  EXPECT_NEAR((f.projection - rim).norm(), f.distance, 1e-12);
  // Off every plane, in the gap nearer the second rectangle: its piece, not under.
  const Eigen::Vector2d gap = s.grid.cellCenter(7, 16);
  f = seg.foothold(gap);
  EXPECT_EQ(f.plane, 1);
  EXPECT_FALSE(f.under);
  EXPECT_GT(f.projection.x(), gap.x());
  // On the strip (a plane without pieces): the nearest piece elsewhere.
  const Eigen::Vector2d on_strip = s.grid.cellCenter(22, 5);
  EXPECT_EQ(seg.planeAt(on_strip.x(), on_strip.y()), 2);
  f = seg.foothold(on_strip);
  EXPECT_EQ(f.plane, 0);
  EXPECT_FALSE(f.under);
  // Far outside the grid: still the nearest piece, finite.
  f = seg.foothold({-50.0, -50.0});
  EXPECT_EQ(f.plane, 0);
  EXPECT_TRUE(f.projection.allFinite());
  EXPECT_EQ(seg.planeAt(-50.0, -50.0), -1);
  // The projection of an outside point is on the polygon's boundary and no farther than any vertex;
  // A·p + b ≥ 0 decides containment.
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(-1.0, 0.2), Eigen::Vector2d(0.3, 5.0), Eigen::Vector2d(0.2, 0.25)}) {
    const Eigen::Vector2d q = A.project(p);
    EXPECT_GE((A.A * q + A.b).minCoeff(), -1e-9);
    for (const Eigen::Vector2d& v : A.vertices) EXPECT_LE((q - p).norm(), (v - p).norm() + 1e-12);
    EXPECT_EQ(A.contains(p), ((A.A * p + A.b).array() >= 0.0).all());
  }
  // Nothing steppable: no plane, no piece.
  Synthetic none = synthetic(n, {0.0, 0.0}, 0.0, 0.0, 0.0, [](int, int) { return true; });
  const PlaneSegmentation empty = segmentPlanes(none.layers, none.map);
  EXPECT_TRUE(empty.planes.empty());
  f = empty.foothold({0.0, 0.0});
  EXPECT_EQ(f.plane, -1);
  EXPECT_EQ(f.polygon, -1);
  EXPECT_FALSE(f.under);
}

// Refinement: a component that is not one plane (a 10 cm step inside it, all cells marked steppable) is
// split by normals; with one consistent normal everywhere the split cannot separate it and it is rejected.
TEST(PlaneSegmentation, RoughComponentsAreSplitOrRejected) {
  const int n = 30;
  Synthetic s = synthetic(n, {0.0, 0.0}, 0.0, 0.0, 0.0, [](int r, int c) { return r < 5 || r > 24 || c < 5 || c > 24; });
  for (int r = 0; r < n; ++r)
    for (int c = 15; c < n; ++c) s.map.height[static_cast<std::size_t>(r) * n + c] = 0.1f;
  PlaneSegmentation seg = segmentPlanes(s.layers, s.map);
  EXPECT_TRUE(seg.planes.empty());
  EXPECT_EQ(seg.split, 1);
  EXPECT_EQ(seg.rejected_rough, 1);
  for (std::uint8_t v : seg.refined_steppable) ASSERT_EQ(v, 0);
  // A generous limit keeps it as one plane.
  PlaneConfig loose;
  loose.max_plane_rms = 0.1;
  seg = segmentPlanes(s.layers, s.map, loose);
  ASSERT_EQ(seg.planes.size(), 1u);
  EXPECT_GT(seg.planes[0].rms, 0.02);

  // Level ground running into a 15° ramp (a kink at col 15): split into the two planes.
  const double g = std::tan(15.0 * kDeg);
  Synthetic k = synthetic(n, {0.0, 0.0}, 0.0, 0.0, 0.0, [](int r, int c) { return r < 5 || r > 24; });
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double x = std::max(0.0, k.grid.cellCenter(r, c).x() - k.grid.cellCenter(0, 15).x());
      k.map.height[static_cast<std::size_t>(r) * n + c] = static_cast<float>(g * x);
      k.layers.gradient_x[static_cast<std::size_t>(r) * n + c] = c > 15 ? static_cast<float>(g) : c == 15 ? static_cast<float>(0.5 * g) : 0.0f;
      k.layers.roughness[static_cast<std::size_t>(r) * n + c] = c == 15 ? 1e-3f : 0.0f;
    }
  seg = segmentPlanes(k.layers, k.map);
  EXPECT_EQ(seg.split, 1);
  std::printf("[ planes ] ground + 15deg ramp: split into %zu planes (%d rejected small, %d rough)\n", seg.planes.size(),
              seg.rejected_small, seg.rejected_rough);
  ASSERT_GE(seg.planes.size(), 2u);
  const Eigen::Vector3d ramp_n = Eigen::Vector3d(-g, 0.0, 1.0).normalized();
  int ground = 0, ramp = 0;
  for (const PlaneSegment& p : seg.planes) {
    ground += p.normal.z() > std::cos(0.5 * kDeg) && p.cell_count >= 15 * 20;
    ramp += p.normal.dot(ramp_n) > std::cos(0.5 * kDeg) && p.cell_count >= 14 * 20;
  }
  EXPECT_EQ(ground, 1);
  EXPECT_EQ(ramp, 1);
}

TEST(PlaneSegmentation, RejectsBadInput) {
  Synthetic s = synthetic(10, {0.0, 0.0}, 0.0, 0.0, 0.0, [](int, int) { return false; });
  PlaneConfig c;
  c.min_cells = 0;
  EXPECT_THROW(segmentPlanes(s.layers, s.map, c), std::invalid_argument);
  c = {};
  c.max_plane_rms = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(segmentPlanes(s.layers, s.map, c), std::invalid_argument);
  s.layers.gradient_x.pop_back();
  EXPECT_THROW(segmentPlanes(s.layers, s.map), std::invalid_argument);
}

namespace {

struct RenderedPlanes {
  ElevationMap map;
  TerrainLayers layers;
  PlaneSegmentation seg;
};

void renderAndSegment(const TerrainModel& model, RenderedPlanes& out, const std::vector<Eigen::Isometry3d>& poses) {
  mapFrames(model, out.map, poses);
  out.layers = analyseTerrain(out.map.state(), out.map.config().resolution);
  out.seg = segmentPlanes(out.layers, out.map.state());
}

double tiltDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::acos(std::min(1.0, a.dot(b))) / kDeg; }

}  // namespace

TEST(PlaneSegmentation, StepMapGivesGroundAndTopWithPieces) {
  const Terrain t = stepTerrain();
  const TerrainModel model(t);
  RenderedPlanes m;
  renderAndSegment(model, m, stepViews());
  const PlaneSegmentation& seg = m.seg;
  int ground = -1, top = -1;
  for (int k = 0; k < static_cast<int>(seg.planes.size()); ++k) {
    const PlaneSegment& p = seg.planes[static_cast<std::size_t>(k)];
    if (std::fabs(p.centroid.z()) < 0.02 && (ground < 0 || p.cell_count > seg.planes[ground].cell_count)) ground = k;
    if (std::fabs(p.centroid.z() - 0.1) < 0.02 && (top < 0 || p.cell_count > seg.planes[top].cell_count)) top = k;
  }
  ASSERT_GE(ground, 0);
  ASSERT_GE(top, 0);
  const PlaneSegment& G = seg.planes[static_cast<std::size_t>(ground)];
  const PlaneSegment& T = seg.planes[static_cast<std::size_t>(top)];
  std::printf("[ planes ] step 10cm: %zu planes (%d small, %d rough rejected); ground %d cells z %.4f tilt %.3f deg, "
              "%zu pieces; top %d cells z %.4f tilt %.3f deg, %zu pieces\n",
              seg.planes.size(), seg.rejected_small, seg.rejected_rough, G.cell_count, G.centroid.z(),
              tiltDeg(G.normal, Eigen::Vector3d::UnitZ()), G.polygons.size(), T.cell_count, T.centroid.z(),
              tiltDeg(T.normal, Eigen::Vector3d::UnitZ()), T.polygons.size());
  EXPECT_GE(G.cell_count, 200);
  EXPECT_GE(T.cell_count, 50);
  EXPECT_LT(tiltDeg(G.normal, Eigen::Vector3d::UnitZ()), 2.0);
  EXPECT_LT(tiltDeg(T.normal, Eigen::Vector3d::UnitZ()), 2.0);
  EXPECT_GT(T.centroid.x(), 0.7);
  EXPECT_LT(T.centroid.x(), 1.3);
  EXPECT_FALSE(T.polygons.empty());
  EXPECT_FALSE(G.polygons.empty());
  checkPieces(seg, ground);
  checkPieces(seg, top);
  // The top's pieces lie on the box top (with the half-cell margin), the ground's in front of the box.
  for (const ConvexPolygon& q : T.polygons)
    for (const Eigen::Vector2d& v : q.vertices) {
      EXPECT_GT(v.x(), 0.7);
      EXPECT_LT(v.x(), 1.3);
      EXPECT_NEAR(T.heightAt(v.x(), v.y()), 0.1, 0.005);
    }
  for (const ConvexPolygon& q : G.polygons)
    for (const Eigen::Vector2d& v : q.vertices) EXPECT_LT(v.x(), 0.7);
  // A foot aimed at the edge lands on a piece within a few cells of it.
  const Foothold f = seg.foothold({0.7, 0.0});
  ASSERT_GE(f.plane, 0);
  EXPECT_LT(f.distance, 4 * kRes);
}

TEST(PlaneSegmentation, RampMapNormalWithin2Degrees) {
  const TerrainFeature ramp = fixtures::ramp(15.0);
  const TerrainModel model(terrainOf({plane(0.0), ramp}));
  RenderedPlanes m;
  renderAndSegment(model, m,
                   {tilted({-1.0, 0.0, 0.5}, 30.0), tilted({-0.9, 0.05, 0.5}, 30.0), tilted({-0.8, 0.0, 0.5}, 30.0)});
  const Eigen::Vector3d ramp_n = Eigen::Vector3d(-std::tan(15.0 * kDeg), 0.0, 1.0).normalized();
  const PlaneSegment* best = nullptr;
  const PlaneSegment* flat = nullptr;
  for (const PlaneSegment& p : m.seg.planes) {
    if (p.normal.dot(ramp_n) > std::cos(2.0 * kDeg) && (!best || p.cell_count > best->cell_count)) best = &p;
    if (p.normal.z() > std::cos(2.0 * kDeg) && (!flat || p.cell_count > flat->cell_count)) flat = &p;
  }
  ASSERT_NE(best, nullptr);
  ASSERT_NE(flat, nullptr);
  std::printf("[ planes ] ramp 15deg: %zu planes, %d split; ramp plane %d cells, normal error %.3f deg, %zu pieces; "
              "ground %d cells, tilt %.3f deg\n",
              m.seg.planes.size(), m.seg.split, best->cell_count, tiltDeg(best->normal, ramp_n), best->polygons.size(),
              flat->cell_count, tiltDeg(flat->normal, Eigen::Vector3d::UnitZ()));
  EXPECT_GE(best->cell_count, 500);
  EXPECT_GE(flat->cell_count, 100);
  EXPECT_FALSE(best->polygons.empty());
  // The plane height under a ramp point: within 1 cm of the terrain.
  EXPECT_NEAR(best->heightAt(0.8, 0.1), model.heightAt(0.8, 0.1), 0.01);
}

TEST(PlaneSegmentation, RobustFitIgnoresOutlierCells) {
  // A 20 x 20 level patch at 0.2 m with a 3 x 3 block of cells 1.8 cm high in
  // one corner (a small stone the map did not flag): the least-squares (PCA)
  // plane tilts toward it, the Cauchy fit stays on the ground.
  const int n = 20;
  Synthetic s = synthetic(n, {0.0, 0.0}, 0.2, 0.0, 0.0, [](int, int) { return false; });
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s.map.height[static_cast<std::size_t>(r) * n + c] += 0.018f;
  PlaneConfig pca;
  pca.robust_scale = 0.0;
  const PlaneSegmentation ls = segmentPlanes(s.layers, s.map, pca);
  const PlaneSegmentation robust = segmentPlanes(s.layers, s.map);
  ASSERT_EQ(ls.planes.size(), 1u);
  ASSERT_EQ(robust.planes.size(), 1u);
  const auto tilt = [](const PlaneSegment& p) { return std::acos(std::min(1.0, p.normal.z())) * 180.0 / M_PI; };
  // Height of the plane at the patch centre.
  const auto heightAt = [](const PlaneSegment& p, const Eigen::Vector2d& xy) {
    return (p.offset - p.normal.x() * xy.x() - p.normal.y() * xy.y()) / p.normal.z();
  };
  const Eigen::Vector2d centre = s.grid.cellCenter(n / 2, n / 2);
  EXPECT_GT(tilt(ls.planes[0]), 0.2);  // the stone pulls least squares off
  EXPECT_LT(tilt(robust.planes[0]), 0.5 * tilt(ls.planes[0]));
  EXPECT_LT(std::fabs(heightAt(robust.planes[0], centre) - 0.2), std::fabs(heightAt(ls.planes[0], centre) - 0.2));
  EXPECT_NEAR(heightAt(robust.planes[0], centre), 0.2, 1e-3);
  EXPECT_DOUBLE_EQ(robust.planes[0].rms, ls.planes[0].rms);  // the roughness test is PCA's either way
}
