#pragma once
// Terrain analysis on top of the elevation map (seed §67.3 step 1, §67.4):
// per-cell steppability layers, a signed 2-D distance field of the steppable
// region, and plane segmentation of the steppable cells.
//
// Grid convention: identical to ElevationMap — square size x size grid,
// row-major (index row·size + col), row = y, col = x, cell side `resolution`.
// The world (x, y) of cell (row, col)'s centre is
//   origin + ((col − size/2)·res, (row − size/2)·res)
// where `origin` is the centre of cell (size/2, size/2) (ElevationMapState::origin),
// so ElevationMap::cellCenter and SignedDistanceField agree.
//
// Determinism: the analysis is plain sequential loops in a fixed (row, col)
// order. signedDistance() calls cv::setNumThreads(0) once per process (under a
// std::once_flag) before its first OpenCV call, so OpenCV runs its
// distanceTransform on the calling thread. NOTE: this is a process-wide OpenCV
// setting; it also affects any other OpenCV user in the same process.
// No wall clock, no randomness, fixed iteration counts.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/perception/elevation_map.hpp"

namespace terrace {

// Documented defaults after ANYmal-style foothold criteria: local patch
// inclination ≤ 30°, plane-fit RMS ≤ 2 cm, height spread in the patch ≤ 5 cm.
struct SteppabilityConfig {
  double max_slope_deg = 30.0;  // [deg] angle of the fitted plane's normal to vertical
  double max_roughness = 0.02;  // [m] RMS vertical residual of the plane fit
  double max_step = 0.05;       // [m] max − min height in the window
  int window = 3;               // [cells] side of the square window; odd, ≥ 3
};

struct TerrainLayers {
  int size = 0;
  double resolution = 0.0;
  // Row-major size x size. NaN where unknown (see analyseTerrain).
  std::vector<float> slope_deg, roughness, step_height;
  std::vector<std::uint8_t> steppable;  // 0 / 1
};

// For every cell whose own height is observed (non-NaN), over the observed cells
// of the window x window block centred on it (clipped at the map border):
//  - fits z = a·x + b·y + c by least squares (Eigen, coordinates relative to the
//    cell centre, heights relative to the window mean);
//    slope_deg = atan(√(a² + b²)) in degrees (normal (−a, −b, 1) vs vertical),
//    roughness = √(mean squared vertical residual);
//    if the window holds fewer than 3 observed cells or they are collinear the
//    plane is undetermined and slope_deg = roughness = NaN;
//  - step_height = max − min observed height in the window (defined whenever
//    the cell itself is observed).
// Unobserved cells get NaN in all three layers. steppable = 1 iff the cell is
// observed and slope ≤ max_slope_deg, roughness ≤ max_roughness and
// step_height ≤ max_step (all finite); otherwise 0.
// `map.height.size()` must be a perfect square (the map size); throws
// std::invalid_argument otherwise, or when c.window is even or < 3, or
// resolution ≤ 0.
TerrainLayers analyseTerrain(const ElevationMapState& map, double resolution, const SteppabilityConfig& c = {});

// Signed distance field (metres) of the steppable region.
struct SignedDistanceField {
  int size = 0;
  double resolution = 0.0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // world centre of cell (size/2, size/2)
  std::vector<float> value;  // row-major size x size [m]; > 0 free, < 0 obstacle

  // Bilinear interpolation of `value` between cell centres at world (x, y) and,
  // if `gradient` is given, the gradient (d/dx, d/dy) [m/m] of that bilinear
  // patch. The query point is clamped to the rectangle spanned by the border
  // cell centres (NaN coordinates clamp to the low border), so it never reads
  // outside the grid; outside, the gradient is that of the border patch at the
  // clamped point (not zero), pointing the way the field grows at the border.
  // Always finite for a non-empty field; a 0-size field returns 0.
  double query(double x, double y, Eigen::Vector2d* gradient = nullptr) const;

  bool any_free = false;  // at least one steppable cell
};

// Obstacles = cells with steppable == 0 (which includes every unobserved cell).
// cv::distanceTransform(DIST_L2, DIST_MASK_PRECISE, exact Euclidean) is run on
// both the free set and the obstacle set; value = (distance to the nearest
// obstacle cell − distance to the nearest free cell)·resolution. Distances are
// between CELL CENTRES: a free cell next to an obstacle has +1 cell, the
// obstacle cell −1 cell, so the zero level set of the bilinear interpolant is
// the cell boundary between them.
// Degenerate layouts: with no obstacle cell every value is +size·√2·res, with
// no free cell every value is −size·√2·res (a bound larger in magnitude than any
// in-grid distance; constant, so the gradient is zero) and any_free = false.
// `map_origin` is ElevationMapState::origin of the map the layers came from.
SignedDistanceField signedDistance(const TerrainLayers& layers, const Eigen::Vector2d& map_origin);

// Plane segmentation of the steppable region (seed §67.3).
struct PlaneSegment {
  int label = 0;             // OpenCV component label (scan order of the first cell)
  int cell_count = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // world mean of the cell centres (x, y, height)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // unit, normal.z() ≥ 0
  double rms = 0.0;          // [m] RMS distance of the cells to the plane (√ smallest eigenvalue)
  bool degenerate = false;   // cells collinear: normal is the most upward plane through the line
  std::vector<int> cells;    // row-major indices, ascending
};
struct PlaneSegmentation {
  int size = 0;
  std::vector<std::int32_t> segment;  // row-major; index into `planes`, −1 = none
  std::vector<PlaneSegment> planes;   // in ascending label order
};
// 4-connected components of the steppable cells (cv::connectedComponentsWithStats,
// 8-bit mask, CV_32S labels), visited in label order; components with fewer than
// `min_cells` cells are dropped. Each kept component gets the plane through the
// centroid of its cells' (x, y, height) whose normal is the eigenvector of the
// smallest eigenvalue of their covariance (Eigen::SelfAdjointEigenSolver),
// flipped to point up. `map` supplies heights and the origin (same grid as the
// layers); every steppable cell is observed, so all heights used are finite.
// Throws std::invalid_argument when the sizes disagree.
PlaneSegmentation segmentPlanes(const TerrainLayers& layers, const ElevationMapState& map, int min_cells = 4);

}  // namespace terrace
