#include "engine/geometry/convex_polygon.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <iterator>

namespace terrace {

ConvexPolygon ConvexPolygon::fromVertices(std::vector<Eigen::Vector2d> ccw) {
  ConvexPolygon p;
  const int m = static_cast<int>(ccw.size());
  p.A.resize(m, 2);
  p.b.resize(m);
  for (int i = 0; i < m; ++i) {
    const Eigen::Vector2d d = ccw[static_cast<std::size_t>((i + 1) % m)] - ccw[static_cast<std::size_t>(i)];
    const Eigen::Vector2d inward = Eigen::Vector2d(-d.y(), d.x()).normalized();  // left of the edge
    p.A.row(i) = inward.transpose();
    p.b(i) = -inward.dot(ccw[static_cast<std::size_t>(i)]);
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

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Whether the samples a + (b − a)·k/n, k = first..n, n = ⌈|b − a|/step⌉, are all free.
bool edgeFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::function<bool(const Eigen::Vector2d&)>& free,
              double step, int first = 0) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  for (int k = first; k <= n; ++k)
    if (!free(a + (b - a) * (static_cast<double>(k) / n))) return false;
  return true;
}

}  // namespace

ConvexPolygon growConvexRegion(const Eigen::Vector2d& seed, double radius, const std::function<bool(const Eigen::Vector2d&)>& free,
                               const std::vector<Eigen::Vector2d>& obstacles, const RegionGrowing& c, const Eigen::Matrix2d& shape) {
  const int n = std::max(3, c.vertices);
  const double norm = shape.jacobiSvd().singularValues()(0);
  const Eigen::Matrix2d S = norm > 0.0 && std::isfinite(norm) ? Eigen::Matrix2d(shape / norm) : Eigen::Matrix2d::Identity();
  std::vector<Eigen::Vector2d> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    v[static_cast<std::size_t>(i)] = seed + radius * (S * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  // A mirroring shape would turn the polygon clockwise.
  if (S.determinant() < 0.0) std::reverse(v.begin(), v.end());
  // Vertex i cyclically, i in [−n, 2n) (the callers need [−1, n]; no division).
  const auto at = [&](int i) -> Eigen::Vector2d& { return v[static_cast<std::size_t>(i < 0 ? i + n : i >= n ? i - n : i)]; };
  for (int i = 0; i < n; ++i)
    if (!edgeFree(at(i), at(i + 1), free, c.sample_step)) return ConvexPolygon::fromVertices(v);
  const auto convexAt = [&](int i) { return cross(at(i) - at(i - 1), at(i + 1) - at(i)) > 0.0; };
  // The obstacles by x, so that a move looks only at those in its triangle's x
  // range (the test is a yes/no over all of them: their order does not matter).
  // A NaN coordinate fails every comparison below, so such an obstacle never counted.
  std::vector<Eigen::Vector2d> by_x;
  std::copy_if(obstacles.begin(), obstacles.end(), std::back_inserter(by_x),
               [](const Eigen::Vector2d& o) { return !std::isnan(o.x()) && !std::isnan(o.y()); });
  std::sort(by_x.begin(), by_x.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x(); });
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
      bool ok = convexAt(i - 1) && convexAt(i) && convexAt(i + 1) && free(at(i)) &&
                edgeFree(at(i - 1), at(i), free, c.sample_step, 1) && edgeFree(at(i), at(i + 1), free, c.sample_step, 1);
      if (ok && !by_x.empty()) {
        // The polygon held no obstacle before the move and the new one is the
        // old one's other vertices' hull plus the triangle the move spans:
        // only that triangle can have taken one in.
        const Eigen::Vector2d lo = at(i - 1).cwiseMin(at(i)).cwiseMin(at(i + 1)), hi = at(i - 1).cwiseMax(at(i)).cwiseMax(at(i + 1));
        const auto first = std::lower_bound(by_x.begin(), by_x.end(), lo.x(), [](const Eigen::Vector2d& o, double x) { return o.x() < x; });
        const auto last = std::upper_bound(first, by_x.end(), hi.x(), [](double x, const Eigen::Vector2d& o) { return x < o.x(); });
        if (first != last) {
          const ConvexPolygon gained = ConvexPolygon::fromVertices({at(i - 1), at(i), at(i + 1)});
          ok = std::none_of(first, last, [&](const Eigen::Vector2d& o) { return o.y() >= lo.y() && o.y() <= hi.y() && gained.contains(o); });
        }
      }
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
