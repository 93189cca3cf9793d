#pragma once
// Terrains and camera poses shared by the camera and perception tests and
// benches (no test framework here: the benches include it too).
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <vector>

#include "engine/scenario/scenario.hpp"

namespace terrace::fixtures {

constexpr double kDeg = M_PI / 180.0;

// Camera pose from its position, optical axis (+z) and a hint for its +x (right).
inline Eigen::Isometry3d cameraPose(const Eigen::Vector3d& pos, const Eigen::Vector3d& forward, const Eigen::Vector3d& right_hint) {
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x = (right_hint - right_hint.dot(z) * z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = pos;
  return T;
}

// Looking along the heading `yaw_deg` (0: +x), pitched `pitch_deg` below the horizon.
inline Eigen::Isometry3d tilted(const Eigen::Vector3d& pos, double pitch_deg, double yaw_deg = 0.0) {
  const double cy = std::cos(yaw_deg * kDeg), sy = std::sin(yaw_deg * kDeg), cp = std::cos(pitch_deg * kDeg);
  return cameraPose(pos, {cy * cp, sy * cp, -std::sin(pitch_deg * kDeg)}, {sy, -cy, 0});
}

inline TerrainFeature plane(double h) {
  TerrainFeature f;
  f.type = TerrainFeature::Type::Plane;
  f.height = h;
  return f;
}

// A ramp rising along +x whose top face passes through `origin`; square footprint.
inline TerrainFeature ramp(double slope_deg, double side = 4.0, std::array<double, 3> origin = {0.0, 0.0, 0.0}) {
  TerrainFeature f;
  f.type = TerrainFeature::Type::Ramp;
  f.origin = origin;
  f.slope_deg = slope_deg;
  f.length = side;
  f.width = side;
  return f;
}

inline TerrainFeature box(std::array<double, 3> center, std::array<double, 3> size) {
  TerrainFeature f;
  f.type = TerrainFeature::Type::Box;
  f.center = center;
  f.size = size;
  return f;
}

inline Terrain terrainOf(std::vector<TerrainFeature> features) {
  Terrain t;
  t.features = std::move(features);
  return t;
}

// The ramp-and-step scene of the benches: a 15° ramp from x = 2 m and a 10 cm
// box step (x 0.5 .. 1.1 m) on flat ground.
inline Terrain rampAndStep() {
  return terrainOf({plane(0.0), ramp(15.0, 4.0, {2.0, 0.0, 0.0}), box({0.8, 0.0, 0.05}, {0.6, 2.0, 0.1})});
}

// The step scene of the accuracy tests: a 10 cm box over x 0.7 .. 1.3 m, |y| < 1 m,
// seen by three trunk-like cameras 0.5 m up, pitched 30° down.
inline Terrain stepTerrain() { return terrainOf({plane(0.0), box({1.0, 0.0, 0.05}, {0.6, 2.0, 0.1})}); }
inline std::vector<Eigen::Isometry3d> stepViews() {
  return {tilted({0.0, 0.0, 0.5}, 30.0), tilted({0.05, 0.02, 0.5}, 30.0), tilted({0.1, 0.0, 0.5}, 30.0)};
}
// Within `margin` of one of the step's edges (in x-y).
inline bool nearStepEdge(const Eigen::Vector2d& p, double margin) {
  const bool in_y = std::fabs(p.y()) < 1.0 + margin, in_x = p.x() > 0.7 - margin && p.x() < 1.3 + margin;
  return (in_y && (std::fabs(p.x() - 0.7) < margin || std::fabs(p.x() - 1.3) < margin)) ||
         (in_x && std::fabs(std::fabs(p.y()) - 1.0) < margin);
}

}  // namespace terrace::fixtures
