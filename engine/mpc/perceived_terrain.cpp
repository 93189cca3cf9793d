#include "engine/mpc/perceived_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/msgs/terrace_msgs.pb.h"

namespace terrace {

std::shared_ptr<const PerceivedTerrain> PerceivedTerrain::seenThrough(const MapFrame& f) const {
  auto t = std::make_shared<PerceivedTerrain>(*this);
  t->frame = f;
  for (FootholdRegion& r : t->regions) {
    std::vector<Eigen::Vector2d> v;
    for (const Eigen::Vector2d& p : r.polygon.vertices) v.push_back(f.toOdom(p));
    r.polygon = ConvexPolygon::fromVertices(std::move(v));
    // n·Rᵀ(p − t) = d  ⇔  (R n)·p = d + (R n)·t.
    const Eigen::Vector2d nxy = f.rotate(r.normal.head<2>());
    r.normal = Eigen::Vector3d(nxy.x(), nxy.y(), r.normal.z());
    r.offset += r.normal.dot(Eigen::Vector3d(f.x, f.y, f.z));
  }
  return t;
}

std::shared_ptr<const PerceivedTerrain> PerceivedTerrain::fromMessage(const TerrainMap& m) {
  auto t = std::make_shared<PerceivedTerrain>();
  t->stamp = m.stamp_ns();
  t->status = m.status();
  if (m.size() < 2 || !(m.resolution() > 0) || m.origin_size() != 2)
    throw std::invalid_argument("terrain map: bad grid");
  t->grid = GridGeometry{m.size(), m.resolution(), Eigen::Vector2d(m.origin(0), m.origin(1))};
  const std::size_t n = t->grid.cells();
  if (static_cast<std::size_t>(m.height_size()) != n || static_cast<std::size_t>(m.obstacle_height_size()) != n ||
      static_cast<std::size_t>(m.sdf_size()) != n)
    throw std::invalid_argument("terrain map: layer sizes differ from the grid");
  t->height.assign(m.height().begin(), m.height().end());
  t->obstacle_height.assign(m.obstacle_height().begin(), m.obstacle_height().end());
  t->sdf.assign(m.sdf().begin(), m.sdf().end());
  for (const TerrainRegion& r : m.regions()) {
    if (r.normal_size() != 3 || r.vertices_size() < 6 || r.vertices_size() % 2 != 0 || !(r.normal(2) > 1e-3))
      throw std::invalid_argument("terrain map: bad region");
    FootholdRegion f;
    std::vector<Eigen::Vector2d> v;
    for (int i = 0; i < r.vertices_size(); i += 2) v.emplace_back(r.vertices(i), r.vertices(i + 1));
    f.polygon = ConvexPolygon::fromVertices(std::move(v));
    f.normal = Eigen::Vector3d(r.normal(0), r.normal(1), r.normal(2));
    f.offset = r.offset();
    f.plane = r.plane();
    f.index = static_cast<int>(t->regions.size());
    t->regions.push_back(std::move(f));
  }
  t->nominal_height = m.nominal_height();
  if (m.map_frame_size() == 4) {
    t->target_frame = MapFrame{m.map_frame(0), m.map_frame(1), m.map_frame(2), m.map_frame(3)};
    if (!std::isfinite(t->target_frame.x + t->target_frame.y + t->target_frame.z + t->target_frame.yaw))
      throw std::invalid_argument("terrain map: bad map frame");
  }
  return t;
}

double PerceivedTerrain::groundHeight(const Eigen::Vector2d& xy, Eigen::Vector2d* gradient) const {
  if (frame.identity()) return grid.interpolate(height, xy.x(), xy.y(), gradient);
  const Eigen::Vector2d m = frame.toMap(xy);
  const double h = grid.interpolate(height, m.x(), m.y(), gradient) + frame.z;
  if (gradient) *gradient = frame.rotate(*gradient);
  return h;
}

double PerceivedTerrain::clearance(const Eigen::Vector3d& p_odom, Eigen::Vector3d* gradient) const {
  Eigen::Vector3d p = p_odom;
  if (!frame.identity()) p << frame.toMap(p_odom.head<2>()), p_odom.z() - frame.z;
  Eigen::Vector2d gs, gh;
  const double horizontal = grid.interpolate(sdf, p.x(), p.y(), gradient ? &gs : nullptr);
  const double vertical = p.z() - grid.interpolate(obstacle_height, p.x(), p.y(), gradient ? &gh : nullptr);
  if (gradient && !frame.identity()) gs = frame.rotate(gs), gh = frame.rotate(gh);
  if (horizontal >= vertical) {
    if (gradient) *gradient << gs, 0.0;
    return horizontal;
  }
  if (gradient) *gradient << -gh, 1.0;
  return vertical;
}

double PerceivedTerrain::maxHeightAlong(const Eigen::Vector2d& a_odom, const Eigen::Vector2d& b_odom) const {
  const bool moved = !frame.identity();
  const Eigen::Vector2d a = moved ? frame.toMap(a_odom) : a_odom, b = moved ? frame.toMap(b_odom) : b_odom;
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * grid.resolution))));
  double top = -std::numeric_limits<double>::infinity();
  for (int k = 0; k <= n; ++k) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
    top = std::max(top, grid.interpolate(obstacle_height, p.x(), p.y()));
  }
  return moved ? top + frame.z : top;
}

double PerceivedTerrain::firstRise(const Eigen::Vector2d& from, const Eigen::Vector2d& dir, double length, double level) const {
  const double ds = 0.5 * grid.resolution;
  for (double d = 0.0; d < length; d += ds)
    if (groundHeight(from + d * dir) > level) return d;
  return length;
}

double PerceivedTerrain::shankCost(const Eigen::Vector3d& hip, const Eigen::Vector3d& foot, const ShankCheck& c) const {
  // In the plane of the heading: u forward, w up from the hip; the thigh
  // turns by the knee angle a from the hip-foot line, away from the foot's side.
  const double u = (foot - hip).head<2>().dot(c.heading), w = foot.z() - hip.z();
  const double d = std::min(std::hypot(u, w), (c.thigh + c.shank) * (1.0 - 1e-3));
  const double beta = std::atan2(-w, u);
  const double a = std::acos((c.thigh * c.thigh + d * d - c.shank * c.shank) / (2.0 * c.thigh * d));
  const Eigen::Vector3d knee =
      hip + c.thigh * Eigen::Vector3d(std::cos(beta + a) * c.heading.x(), std::cos(beta + a) * c.heading.y(), -std::sin(beta + a));
  double cost = 0;
  for (const double lambda : c.points) {
    const Eigen::Vector3d y = (1 - lambda) * knee + lambda * foot;
    const double missing = c.clearance - (y.z() - groundHeight(y.head<2>()));
    if (missing > 0) cost += c.w_shank * missing * missing;
  }
  return cost;
}

FootholdChoice PerceivedTerrain::chooseFoothold(const Eigen::Vector2d& target, const Eigen::Vector3d& hip,
                                                const FootholdSelection& s, const ShankCheck* shank) const {
  FootholdChoice best;
  best.cost = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const FootholdRegion& r = regions[i];
    const Eigen::Vector2d q = r.polygon.project(target);
    const double d2 = (q - target).squaredNorm();
    if (!(d2 < best.cost)) continue;  // the other terms are ≥ 0
    const Eigen::Vector3d p(q.x(), q.y(), r.heightAt(q));
    const double over = std::max(0.0, (p - hip).norm() - s.max_reach);
    double cost = d2 + s.w_reach * over * over + s.w_tilt * (1.0 - r.normal.z());
    if (shank) {
      const Eigen::Vector3d foot(p.x(), p.y(), p.z() + shank->foot_radius);
      if (foot.z() > shank->start_z + shank->min_rise) cost += shankCost(shank->hip, foot, *shank);
    }
    if (cost < best.cost) best = {static_cast<int>(i), p, cost};
  }
  if (best.region < 0) best.cost = 0.0;
  return best;
}

}  // namespace terrace
