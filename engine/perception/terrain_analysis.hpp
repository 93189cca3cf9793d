#pragma once
// Terrain analysis on top of the elevation map (seed §67.3 step 1, §67.4):
// per-cell steppability layers, a gap-free height layer for queries, and the
// signed 2-D distance field of the steppable region with its obstacle heights.
// Plane segmentation (§67.3 step 2) is in plane_segmentation.hpp.
//
// Grid convention: GridGeometry (grid.hpp), identical to ElevationMap.
//
// Determinism: plain sequential loops in a fixed (row, col) order. Every
// function that calls OpenCV first calls cv::setNumThreads(0) once per process
// (under a std::once_flag), so OpenCV runs on the calling thread. NOTE: this is
// a process-wide OpenCV setting; it also affects any other OpenCV user in the
// same process. No wall clock, no randomness, fixed iteration counts.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/core/worker.hpp"
#include "engine/perception/elevation_map.hpp"
#include "engine/geometry/grid.hpp"

namespace terrace {

// Thresholds: the seed's typical ANYmal values (§67.3 table): slope ≤ 30°,
// roughness ≤ 5 cm, step height ≤ 15 cm.
//
// Window. One window serves slope, roughness and step height, and it defaults
// to 3 x 3 on purpose: with a 15 cm step limit, the only test that stops a foot
// on the edge of a 10 cm step is the slope, and the plane of a 3 x 3 window
// that straddles the edge tilts by ≈ 45–51°, while that of a 7 x 7 window never
// exceeds ≈ 28° (least squares over columns at 0 and 0.1 m) — the edge would
// pass. A small window is noisy only if the fit uses the wrong x-y: a cell's
// height is the mean of its points, which a camera spreads unevenly over the
// cell, so the fit places every cell's height at its point centroid
// (ElevationMapState::offset_x/offset_y), not at the cell centre. That is exact
// for points on a plane, so the 3 x 3 slope of a rendered 15° ramp is within
// 1° in every interior cell (tests/perception/test_terrain_analysis.cpp prints
// the worst cell) while the step stays local (edge cells ±1).
struct SteppabilityConfig {
  double max_slope_deg = 30.0;  // [deg] angle of the fitted plane's normal to vertical
  double max_roughness = 0.05;  // [m] RMS vertical residual of the plane fit
  double max_step = 0.15;       // [m] max − min height in the window
  int window = 3;               // [cells] side of the square window; odd, ≥ 3
};

struct TerrainLayers {
  int size = 0;
  double resolution = 0.0;
  // Row-major size x size. NaN where unknown (see analyseTerrain).
  std::vector<float> slope_deg, roughness, step_height;
  // Gradient (dz/dx, dz/dy) of the fitted plane; NaN where the plane is undetermined.
  std::vector<float> gradient_x, gradient_y;
  std::vector<std::uint8_t> steppable;  // 0 / 1
  // The height layer for queries: heights at the cell CENTRES, without holes.
  // A steppable cell's height is moved from its point centroid to its centre
  // along its local plane, h − (a, b)·offset (the plane passed all three tests,
  // so it describes the cell; on a 15° ramp this removes the up to ±5 mm of the
  // raw layer); other observed cells keep their height; an unobserved cell
  // takes the value of the nearest observed cell (cv::distanceTransform with
  // DIST_LABEL_PIXEL labels, DIST_L2 with the 5 x 5 chamfer mask — the precise
  // mask does not label; ties as OpenCV breaks them, deterministically).
  // 0 everywhere when no cell is observed.
  std::vector<float> centre_height;
};

// For every cell whose own height is observed (non-NaN), over the observed cells
// of the window x window block centred on it (clipped at the map border), with
// each cell at its point centroid p_j = (x_j, y_j) = cell centre + offset
// (cell centre where the state has no offsets) and height z_j:
//  - fits z = a·x + b·y + c by least squares: with x, y, z centred on their
//    window means, (a, b) solves [Σxx Σxy; Σxy Σyy](a, b) = (Σxz, Σyz);
//    gradient = (a, b), slope_deg = atan(√(a² + b²)) in degrees (normal (−a, −b, 1) vs vertical),
//    roughness = √(mean squared vertical residual);
//    the plane is undetermined (slope_deg = roughness = NaN) if fewer than 3
//    cells are observed or their x-y spread is below a quarter cell in some
//    direction: smallest eigenvalue of the 2 x 2 covariance of the p_j < (res/4)²
//    (a full 3 x 3 window has (2/3)·res², three cells in an L 1/9·res²);
//  - step_height = max − min observed height in the window (defined whenever
//    the cell itself is observed).
// Unobserved cells get NaN in all five layers. steppable = 1 iff the cell is
// observed and slope ≤ max_slope_deg, roughness ≤ max_roughness and
// step_height ≤ max_step (all finite); otherwise 0. centre_height as above.
// `map.height.size()` must be a perfect square (the map size) and the offset
// layers that size or empty; throws std::invalid_argument otherwise, or when
// c.window is even or < 3, or resolution ≤ 0. `rows`: the cells' loop split
// over two threads row by row (the same layers; null: one thread).
TerrainLayers analyseTerrain(const ElevationMapState& map, double resolution, const SteppabilityConfig& c = {},
                             SplitLoop* rows = nullptr);

// Seed §67.4 step 1: the obstacle set is inflated and raised before the
// distance transform.
struct SdfConfig {
  int dilation_cells = 1;         // obstacle cells grow by every cell whose centre is within this many cells
  double vertical_margin = 0.02;  // [m] added to obstacle heights (swing clearance)
  double smoothing_sigma_cells = 0.0;  // Gaussian smoothing of the field [cells]; 0 = off
};

// Signed distance field (metres) of the free (steppable, not inflated-away) region.
struct SignedDistanceField {
  GridGeometry grid;
  std::vector<float> value;  // row-major [m]; > 0 free, < 0 obstacle (before smoothing)
  std::vector<std::uint8_t> obstacle;  // the inflated obstacle set: 1 = obstacle
  bool any_free = false;  // at least one free cell after inflation

  // grid.interpolate(value, ...): bilinear with gradient, clamped at the border,
  // never reading outside the grid; always finite (a 0-size field returns 0).
  double query(double x, double y, Eigen::Vector2d* gradient = nullptr) const {
    return grid.interpolate(value, x, y, gradient);
  }
};

// Obstacles O = cells with steppable == 0 (which includes every unobserved
// cell), inflated: O' = {cells whose centre is within dilation_cells·res of the
// centre of a cell of O} (cv::dilate with that disc as the kernel; the 4-cross
// for 1 cell). cv::distanceTransform(DIST_L2, DIST_MASK_PRECISE, exact
// Euclidean) runs on both sets; value = (distance to the nearest cell of O' −
// distance to the nearest free cell)·res. Distances are between CELL CENTRES: a
// free cell next to an obstacle has +1 cell, the obstacle cell −1 cell, so the
// zero level set of the bilinear interpolant is the cell boundary between them.
// Then, if smoothing_sigma_cells > 0, cv::GaussianBlur with that sigma (kernel
// size from OpenCV's rule for float images, BORDER_REPLICATE).
// Degenerate layouts: with no obstacle every value is +size·√2·res, with no
// free cell every value is −size·√2·res (a bound larger in magnitude than any
// in-grid distance; constant, so the gradient is zero) and any_free = false.
// Throws std::invalid_argument when the mask is not grid-sized or the grid is
// empty, or dilation_cells < 0, or the sigma is negative / not finite.
// `split`: the two distance transforms on two threads (the same field).
SignedDistanceField signedDistance(const GridGeometry& grid, const std::vector<std::uint8_t>& steppable,
                                   const SdfConfig& c = {}, SplitLoop* split = nullptr);

// The obstacle-height layer for swing clearance (seed §67.4: non-steppable
// cells raised by the vertical margin and inflated): a cell of the inflated
// obstacle set O' (sdf.obstacle) gets the highest centre_height within the
// inflation disc around it plus vertical_margin, every other cell its own
// centre_height. So the cells around a step edge all stand at least the margin
// above the top of the step (the edge cell's own height is often a mix of both
// levels), and with dilation_cells = 0 an obstacle cell is just raised by the
// margin. Throws std::invalid_argument when the layer sizes disagree.
std::vector<float> obstacleHeights(const SignedDistanceField& sdf, const std::vector<float>& centre_height,
                                   const SdfConfig& c = {});

}  // namespace terrace
