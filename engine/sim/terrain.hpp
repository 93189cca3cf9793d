#pragma once
// The terrain as geometry: the primitives ODE collides with, and the analytic
// surface height the harness uses for "height above terrain" and fall checks.
// Perception never reads this; it sees the terrain only through rendered depth.
#include <Eigen/Geometry>
#include <vector>

#include "engine/scenario/scenario.hpp"

namespace terrace {

struct TerrainPrimitive {
  TerrainFeature::Type type;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // box/ramp: centre and orientation
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          // box/ramp extents
  double plane_height = 0.0;
  const TerrainFeature* feature = nullptr;                 // heightfield samples
};

class TerrainModel {
 public:
  explicit TerrainModel(const Terrain& terrain);
  const std::vector<TerrainPrimitive>& primitives() const { return prims_; }
  // Highest surface point under (x, y); -infinity where there is no ground.
  double heightAt(double x, double y) const;

 private:
  std::vector<TerrainPrimitive> prims_;
};

}  // namespace terrace
