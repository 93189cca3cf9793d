#pragma once
// Convex polygons in the world x-y plane — the foothold regions perception
// hands to the MPC (seed §67.3 step 3) — and the region growing that builds
// them inside a free-space test (Grandia et al. 2023; OCS2's convex region
// growing, re-derived here).
#include <Eigen/Core>
#include <functional>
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
ConvexPolygon growConvexRegion(const Eigen::Vector2d& seed, double radius, const std::function<bool(const Eigen::Vector2d&)>& free,
                               const std::vector<Eigen::Vector2d>& obstacles, const RegionGrowing& c = {},
                               const Eigen::Matrix2d& shape = Eigen::Matrix2d::Identity());

}  // namespace terrace
