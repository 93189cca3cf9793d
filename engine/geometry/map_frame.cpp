#include "engine/geometry/map_frame.hpp"

#include <cmath>

namespace terrace {

Eigen::Vector2d MapFrame::toMap(const Eigen::Vector2d& odom) const {
  const double c = std::cos(yaw), s = std::sin(yaw), dx = odom.x() - x, dy = odom.y() - y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

Eigen::Vector2d MapFrame::toOdom(const Eigen::Vector2d& map) const { return rotate(map) + Eigen::Vector2d(x, y); }

Eigen::Vector2d MapFrame::rotate(const Eigen::Vector2d& v) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

MapFrame MapFrame::blendedToward(const MapFrame& target, double k) const {
  MapFrame b;
  b.x = x + k * (target.x - x);
  b.y = y + k * (target.y - y);
  b.z = z + k * (target.z - z);
  b.yaw = yaw + k * std::remainder(target.yaw - yaw, 2 * M_PI);
  return b;
}

}  // namespace terrace
