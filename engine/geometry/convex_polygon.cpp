#include "engine/geometry/convex_polygon.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <iterator>

namespace terrace {

namespace {
// The line of the edge from u to v: its inward (left) unit normal and offset, p inside ⇔ normal·p + offset ≥ 0.
void edgeLine(const Eigen::Vector2d& u, const Eigen::Vector2d& v, Eigen::Vector2d& normal, double& offset) {
  const Eigen::Vector2d d = v - u;
  normal = Eigen::Vector2d(-d.y(), d.x()).normalized();
  offset = -normal.dot(u);
}
}  // namespace

ConvexPolygon ConvexPolygon::fromVertices(std::vector<Eigen::Vector2d> ccw) {
  ConvexPolygon p;
  const int m = static_cast<int>(ccw.size());
  p.A.resize(m, 2);
  p.b.resize(m);
  for (int i = 0; i < m; ++i) {
    Eigen::Vector2d inward;
    edgeLine(ccw[static_cast<std::size_t>(i)], ccw[static_cast<std::size_t>((i + 1) % m)], inward, p.b(i));
    p.A.row(i) = inward.transpose();
  }
  p.vertices = std::move(ccw);
  return p;
}

bool ConvexPolygon::contains(const Eigen::Vector2d& p) const {
  if (vertices.size() < 3) return false;
  for (Eigen::Index i = 0; i < A.rows(); ++i)  // row by row: no temporary on the heap
    if (!(A(i, 0) * p.x() + A(i, 1) * p.y() + b(i) >= 0.0)) return false;
  return true;
}

Eigen::Vector2d ConvexPolygon::project(const Eigen::Vector2d& p) const {
  if (contains(p) || vertices.empty()) return p;
  // Outside a convex polygon the nearest point lies on its boundary: the nearest over the edges.
  Eigen::Vector2d best = vertices.front();
  double best_d2 = (p - best).squaredNorm();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d e = vertices[(i + 1) % vertices.size()] - a;
    const double t = std::clamp(e.dot(p - a) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
    const Eigen::Vector2d q = a + t * e;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = q;
    }
  }
  return best;
}

double ConvexPolygon::area() const { return signedArea(vertices); }

double signedArea(const std::vector<Eigen::Vector2d>& v) {
  double a = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector2d& p = v[i];
    const Eigen::Vector2d& q = v[(i + 1) % v.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

namespace detail {

std::vector<Eigen::Vector2d> startPolygon(const Eigen::Vector2d& seed, double radius, int n, const Eigen::Matrix2d& shape) {
  const double norm = shape.jacobiSvd().singularValues()(0);
  const Eigen::Matrix2d S = norm > 0.0 && std::isfinite(norm) ? Eigen::Matrix2d(shape / norm) : Eigen::Matrix2d::Identity();
  std::vector<Eigen::Vector2d> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    v[static_cast<std::size_t>(i)] = seed + radius * (S * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  // A mirroring shape would turn the polygon clockwise.
  if (S.determinant() < 0.0) std::reverse(v.begin(), v.end());
  return v;
}

std::vector<Eigen::Vector2d> obstaclesByX(const std::vector<Eigen::Vector2d>& obstacles) {
  // A NaN coordinate fails every comparison of obstacleIn, so such an obstacle never counts.
  std::vector<Eigen::Vector2d> by_x;
  by_x.reserve(obstacles.size());
  std::copy_if(obstacles.begin(), obstacles.end(), std::back_inserter(by_x),
               [](const Eigen::Vector2d& o) { return !std::isnan(o.x()) && !std::isnan(o.y()); });
  // Only the x order counts (obstacleIn asks whether any lies in a box), so input sorted by x is kept as it is.
  const auto by_x_less = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x(); };
  if (!std::is_sorted(by_x.begin(), by_x.end(), by_x_less)) std::sort(by_x.begin(), by_x.end(), by_x_less);
  return by_x;
}

bool obstacleIn(const std::vector<Eigen::Vector2d>& by_x, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
  const auto first = std::lower_bound(by_x.begin(), by_x.end(), lo.x(), [](const Eigen::Vector2d& o, double x) { return o.x() < x; });
  const auto last = std::upper_bound(first, by_x.end(), hi.x(), [](double x, const Eigen::Vector2d& o) { return x < o.x(); });
  if (first == last) return false;
  // ConvexPolygon::fromVertices({a, b, c}).contains(o), without the polygon's heap storage.
  Eigen::Vector2d normal[3];
  double offset[3];
  edgeLine(a, b, normal[0], offset[0]);
  edgeLine(b, c, normal[1], offset[1]);
  edgeLine(c, a, normal[2], offset[2]);
  const auto inside = [&](const Eigen::Vector2d& o) {
    for (int i = 0; i < 3; ++i)
      if (!(normal[i].x() * o.x() + normal[i].y() * o.y() + offset[i] >= 0.0)) return false;
    return true;
  };
  return std::any_of(first, last, [&](const Eigen::Vector2d& o) { return o.y() >= lo.y() && o.y() <= hi.y() && inside(o); });
}

}  // namespace detail

}  // namespace terrace
