#pragma once
// The map frame in the odometry frame, shared by the MPC (which queries the
// map through it) and the supervisor (which reads the map's relief).
#include <Eigen/Core>

namespace terrace {

// The map's frame seen from the MPC's (odometry) frame: a yaw about the
// vertical and a translation — the localization's map-to-odom transform,
// identity until a loop closure moves it (seed §67.9). Queries go
// through it: p_map = Rᵀ (p_odom − t).
struct MapFrame {
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
  bool identity() const { return x == 0.0 && y == 0.0 && z == 0.0 && yaw == 0.0; }
  Eigen::Vector2d toMap(const Eigen::Vector2d& odom) const;
  Eigen::Vector2d toOdom(const Eigen::Vector2d& map) const;
  Eigen::Vector2d rotate(const Eigen::Vector2d& v) const;  // a map-frame direction in odom
  // Exponential smoothing toward `target` by the fraction k (the yaw the short way).
  MapFrame blendedToward(const MapFrame& target, double k) const;
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.x, s.y, s.z, s.yaw);
  }
};

}  // namespace terrace
