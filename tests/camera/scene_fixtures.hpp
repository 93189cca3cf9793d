#pragma once
// Shared by the camera and perception tests: camera poses, small terrains,
// rendering a few frames into an elevation map, and bitwise comparison.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstring>
#include <vector>

#include "engine/camera/depth_camera.hpp"
#include "engine/camera/terrain_mesh.hpp"
#include "engine/core/archive.hpp"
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

// Looking along +x, pitched `pitch_deg` below the horizon.
inline Eigen::Isometry3d tilted(const Eigen::Vector3d& pos, double pitch_deg) {
  return cameraPose(pos, {std::cos(pitch_deg * kDeg), 0, -std::sin(pitch_deg * kDeg)}, {0, -1, 0});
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

// b.load(a.save()), and the archive is consumed exactly.
template <class T>
void archiveRoundTrip(const T& a, T& b) {
  ArchiveWriter w;
  a.save(w);
  ArchiveReader rd(w.bytes());
  b.load(rd);
  EXPECT_TRUE(rd.atEnd());
}

template <class T>
bool bitIdentical(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace terrace::fixtures
