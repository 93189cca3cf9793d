#pragma once
// Convex polygons in the world x-y plane — the foothold regions perception
// hands to the MPC (seed §67.3 step 3) — and the region growing that builds
// them inside a free-space test (Grandia et al. 2023; OCS2's convex region
// growing, re-derived here).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace terrace {

// A convex polygon as vertices and as half-planes.
struct ConvexPolygon {
  std::vector<Eigen::Vector2d> vertices;       // counter-clockwise (x right, y up)
  Eigen::Matrix<double, Eigen::Dynamic, 2> A;  // row i: inward unit normal of edge (v_i, v_i+1)
  Eigen::VectorXd b;                           // p inside  ⇔  A·p + b ≥ 0 (every row); row value = distance to the edge's line

  // From counter-clockwise vertices (at least 3, convex; not checked).
  static ConvexPolygon fromVertices(std::vector<Eigen::Vector2d> ccw);
  bool contains(const Eigen::Vector2d& p) const;
  // The nearest point of the polygon (p itself when inside).
  Eigen::Vector2d project(const Eigen::Vector2d& p) const;
  double area() const;

  // Snapshot state (engine/core/archive.hpp): the vertices; a load rebuilds
  // the half-planes (fewer than 3 vertices: the empty polygon).
  template <class A, class S>
  static void fields(A& a, S& s) {
    if constexpr (A::kLoading) {
      std::vector<Eigen::Vector2d> v;
      a(v);
      s = v.size() >= 3 ? fromVertices(std::move(v)) : ConvexPolygon{};
    } else {
      a(s.vertices);
    }
  }
};

// Signed area of a closed polygon (> 0 counter-clockwise).
double signedArea(const std::vector<Eigen::Vector2d>& v);

struct RegionGrowing {
  int vertices = 16;       // of the polygon (OCS2: 16)
  double growth = 1.05;    // each sweep moves a free vertex this factor further from the centroid
  int max_sweeps = 200;    // a bound on the work; growth from 1 cm to 1 m takes ≈ 95 sweeps
  double sample_step = 0.02;  // [m] edges are tested at points this far apart (and at their ends): half a 4 cm map cell
};

// Grows a convex polygon from `seed` (OCS2's scheme): an n-gon inscribed in the
// ellipse seed + radius·S·(cos a, sin a) — S = `shape` scaled to a largest
// singular value of 1, so the start lies within `radius` of the seed; the
// identity gives a regular n-gon, an elongated S suits an elongated region,
// since the growth below keeps the start's angular spread — then, sweep by sweep, every vertex not yet blocked
// moves `growth` times further from the polygon's centroid; the move is
// refused — and the vertex blocked for good — if the polygon stops being
// convex at that vertex or its two neighbours, or if a test point of either of
// the vertex's edges is not free (`free(p)` false), or if an `obstacles` point
// falls inside the new polygon (holes smaller than the edge spacing). Stops
// when every vertex is blocked or after max_sweeps. Deterministic: vertices in
// index order, no randomness. `free(seed)` and the initial n-gon are the
// caller's to ensure (it is returned unchanged if any of its edges is not free).
// `free` is any callable bool(const Eigen::Vector2d&): a template, so that the
// edge samples (most of the work) call it inline. `segment_free(a, b)`, if
// given, only saves work: true promises that every point of the segment a–b
// (to far better than rounding) is free, and the edge's samples are skipped.
struct NoSegmentTest {
  bool operator()(const Eigen::Vector2d&, const Eigen::Vector2d&) const { return false; }
};
template <class Free, class SegmentFree = NoSegmentTest>
ConvexPolygon growConvexRegion(const Eigen::Vector2d& seed, double radius, const Free& free, const std::vector<Eigen::Vector2d>& obstacles,
                               const RegionGrowing& c = {}, const Eigen::Matrix2d& shape = Eigen::Matrix2d::Identity(),
                               const SegmentFree& segment_free = {});

namespace detail {
// The initial n-gon of growConvexRegion, counter-clockwise.
std::vector<Eigen::Vector2d> startPolygon(const Eigen::Vector2d& seed, double radius, int n, const Eigen::Matrix2d& shape);
// The obstacles sorted by x, without those with a NaN coordinate (they are never inside anything).
std::vector<Eigen::Vector2d> obstaclesByX(const std::vector<Eigen::Vector2d>& obstacles);
// Whether one of them lies in the triangle (a, b, c) (counter-clockwise): only
// those in its bounding box are tested, the triangle is built only for them.
bool obstacleIn(const std::vector<Eigen::Vector2d>& by_x, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

// Whether the samples a + (b − a)·k/n, k = first..n, n = ⌈|b − a|/step⌉, are all free.
template <class Free, class SegmentFree>
bool edgeFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Free& free, const SegmentFree& segment_free, double step,
              int first = 0) {
  if (segment_free(a, b)) return true;
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  for (int k = first; k <= n; ++k)
    if (!free(Eigen::Vector2d(a + (b - a) * (static_cast<double>(k) / n)))) return false;
  return true;
}
}  // namespace detail

template <class Free, class SegmentFree>
ConvexPolygon growConvexRegion(const Eigen::Vector2d& seed, double radius, const Free& free, const std::vector<Eigen::Vector2d>& obstacles,
                               const RegionGrowing& c, const Eigen::Matrix2d& shape, const SegmentFree& segment_free) {
  const int n = std::max(3, c.vertices);
  std::vector<Eigen::Vector2d> v = detail::startPolygon(seed, radius, n, shape);
  // Vertex i cyclically, i in [−n, 2n) (the callers need [−1, n]; no division).
  const auto at = [&](int i) -> Eigen::Vector2d& { return v[static_cast<std::size_t>(i < 0 ? i + n : i >= n ? i - n : i)]; };
  for (int i = 0; i < n; ++i)
    if (!detail::edgeFree(at(i), at(i + 1), free, segment_free, c.sample_step)) return ConvexPolygon::fromVertices(v);
  const auto convexAt = [&](int i) {
    const Eigen::Vector2d a = at(i) - at(i - 1), b = at(i + 1) - at(i);
    return a.x() * b.y() - a.y() * b.x() > 0.0;
  };
  // By x, so that a move looks only at the obstacles in its triangle's x range
  // (the test is a yes/no over all of them: their order does not matter).
  const std::vector<Eigen::Vector2d> by_x = detail::obstaclesByX(obstacles);
  std::vector<bool> blocked(static_cast<std::size_t>(n), false);
  Eigen::Vector2d centroid = seed;
  for (int sweep = 0; sweep < c.max_sweeps; ++sweep) {
    bool moved = false;
    for (int i = 0; i < n; ++i) {
      if (blocked[static_cast<std::size_t>(i)]) continue;
      const Eigen::Vector2d old = at(i);
      at(i) = centroid + c.growth * (old - centroid);
      // Sample 0 of either edge is its first vertex, known to be free (every
      // vertex passed free() when placed, at(i) just before): start at sample 1.
      // The polygon held no obstacle before the move and the new one is the
      // old one's other vertices' hull plus the triangle the move spans: only
      // that triangle can have taken one in.
      const bool ok = convexAt(i - 1) && convexAt(i) && convexAt(i + 1) && free(at(i)) &&
                      detail::edgeFree(at(i - 1), at(i), free, segment_free, c.sample_step, 1) &&
                      detail::edgeFree(at(i), at(i + 1), free, segment_free, c.sample_step, 1) &&
                      !detail::obstacleIn(by_x, at(i - 1), at(i), at(i + 1));
      if (!ok) {
        at(i) = old;
        blocked[static_cast<std::size_t>(i)] = true;
        continue;
      }
      centroid += (at(i) - old) / n;  // the vertex mean, updated incrementally
      moved = true;
    }
    if (!moved) break;
  }
  return ConvexPolygon::fromVertices(v);
}

}  // namespace terrace
