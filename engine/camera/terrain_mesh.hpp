#pragma once
// Triangles of the terrain the simulator collides with (TerrainModel), for
// rendering. The camera sees the same geometry ODE simulates, with one
// documented approximation: ODE's plane is infinite, the mesh's is a square.
#include <Eigen/Core>
#include <vector>

#include "engine/sim/terrain.hpp"

namespace terrace {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices, counter-clockwise seen from outside/above
};

// Half the side of the square that stands in for an infinite plane: a plane
// becomes a 40 m x 40 m square centred at the world origin at its height.
constexpr double kTerrainPlaneHalfExtent = 20.0;

// Triangles of every terrain primitive:
//  - plane: one square (2 triangles), kTerrainPlaneHalfExtent around the origin;
//  - box / ramp (a rotated box): the 8 corners of the oriented box, 12 triangles;
//  - heightfield: a (rows x cols) vertex grid, vertex (r, c) at
//    (hf_origin.x + c·res, hf_origin.y + r·res, heights[r·cols + c]), two
//    triangles per cell split along the diagonal from (r, c+1) to (r+1, c):
//    {(r,c), (r,c+1), (r+1,c)} and {(r+1,c+1), (r+1,c), (r,c+1)}.
//    Note TerrainModel::heightAt interpolates a cell bilinearly, so inside a
//    non-planar cell the mesh and heightAt differ (by at most the cell's twist).
TriangleMesh terrainMesh(const TerrainModel& terrain);

// Appends `b` to `a` (indices offset).
void appendMesh(TriangleMesh& a, const TriangleMesh& b);

}  // namespace terrace
