#pragma once
// Plane segmentation of the steppable region and foothold constraints (seed
// §67.3 steps 2–3; Grandia et al. 2023).
//
//  1. 4-connected components of the steppable cells (cv::connectedComponents, CV_32S labels).
//  2. Per component, the plane through the centroid of its cells' points
//     (x, y, height) — each cell at its point centroid, as in analyseTerrain —
//     with the normal = eigenvector of the smallest eigenvalue λ_min of their
//     covariance (Eigen::SelfAdjointEigenSolver), forced up (n_z ≥ 0).
//  3. Refinement (seed: a region whose λ_min is too large is "further
//     subdivided or rejected"). A component with fewer than min_cells cells is
//     rejected. One with √λ_min > max_plane_rms (not flat enough to be one
//     plane — e.g. level ground running into a ramp) is split once by local
//     normals: its cells, as seeds in ascending order of (roughness, index),
//     each grow a region of not yet assigned 4-neighbours of the component
//     whose local normal (−a, −b, 1) (TerrainLayers::gradient) is within
//     max_normal_deviation_deg of the SEED's (so a curve cannot drift);
//     smooth interior cells seed first, so kink cells join a side or form a
//     thin region of their own. Every region is fitted again and kept only if
//     it has ≥ min_cells cells and √λ_min ≤ max_plane_rms. Rejected cells are
//     non-steppable in `refined_steppable`.
//  4. Per kept plane: the boundary polygon and convex pieces usable as foothold
//     constraints A·p + b ≥ 0 on the foot's world x-y (see PlaneSegment).
// Grid: GridGeometry (grid.hpp). Deterministic: fixed scan orders, ties broken
// by the first candidate in that order; OpenCV single-threaded (terrain_analysis.hpp).
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/perception/elevation_map.hpp"
#include "engine/geometry/convex_polygon.hpp"
#include "engine/geometry/grid.hpp"
#include "engine/perception/terrain_analysis.hpp"

namespace terrace {

struct PlaneConfig {
  int min_cells = 4;            // smaller components are rejected
  double max_plane_rms = 0.02;  // [m] √λ_min above this: split by normals, then rejected (a curved or stepped region)
  double max_normal_deviation_deg = 5.0;  // [deg] local normal vs the region seed's, when splitting
  // Robust refinement of each kept plane (Ceres): n·p = d minimising
  // Σ ρ(n·p_i − d), ρ Cauchy's loss of scale robust_scale, over at most
  // robust_max_cells of its cells (evenly strided), n on the unit sphere,
  // from the PCA fit. Cells straddling an edge or a stone the map did not
  // flag pull a least-squares plane off; Cauchy's loss all but ignores
  // residuals a few scales out. robust_scale ≤ 0: the PCA plane as it is.
  double robust_scale = 0.005;  // [m] about the fused map's height noise
  int robust_max_cells = 256;
  // Foothold regions: inset from the region's edge by the foot radius (0.03 m)
  // plus a margin, at most max_polygons per plane, none smaller than min_polygon_area.
  double foothold_inset = 0.04;       // [m]
  // Seeds (see PlaneSegment::polygons): room beyond the inset past which
  // cells count as equally deep, so that one near the robot seeds — the
  // deepest in the nearest band of seed_band of distance from it.
  double seed_room = 0.02;            // [m]
  double seed_band = 0.5;             // [m]
  int max_polygons = 3;
  double min_polygon_area = 0.0025;   // [m²] (5 cm x 5 cm)
  RegionGrowing growing;
};

struct PlaneSegment {
  int label = 0;             // OpenCV component label (scan order of the first cell); shared by split regions
  int cell_count = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // world mean of the cell points (x, y, height)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // unit, normal.z() ≥ 0
  double offset = 0.0;       // the plane is normal·p = d (PCA: d = normal·centroid; then refined robustly)
  double rms = 0.0;          // [m] RMS distance of the cells to the PCA plane (√ smallest eigenvalue): the roughness test
  bool degenerate = false;   // cells collinear: normal is the most upward plane through the line
  std::vector<int> cells;    // row-major indices, ascending
  // The region's outer boundary: cv::findContours (RETR_EXTERNAL,
  // CHAIN_APPROX_SIMPLE) on the component's mask, as the world x-y of the
  // CENTRES of the boundary cells (so it runs half a cell inside the region's
  // edge), counter-clockwise; the trace is 8-connected, so inner (concave)
  // corners are cut diagonally between the two cells next to them. Holes are
  // not part of it (the convex pieces avoid them).
  std::vector<Eigen::Vector2d> boundary;
  // Convex foothold regions (seed §67.3 step 3; OCS2's region growing): the
  // free space is the region inset by foothold_inset — the bilinear
  // interpolant of each member cell's distance to the nearest non-member cell
  // (cv::distanceTransform, exact Euclidean, between centres) minus half a
  // cell, ≥ the inset — with the region's holes as obstacle points. Repeatedly:
  // the member cell deepest inside the region (distance capped at the inset +
  // seed_room; on ties the nearest band of seed_band from the map centre —
  // the robot —, the deepest in it, then first in scan order) whose centre
  // no earlier polygon covers seeds growConvexRegion with
  // half its free distance as the start radius, the start elongated along the
  // principal axes of the free, uncovered cells 4-connected to the seed
  // (aspect √(λ_min/λ_max));
  // stops when no cell has a quarter cell of room beyond the inset, a polygon
  // comes out smaller than min_polygon_area, or max_polygons are taken.
  // Largest first (stable sort); pieces may overlap.
  std::vector<ConvexPolygon> polygons;

  // z of the plane at (x, y); NaN if the plane is (near) vertical, n_z < 1e-6.
  double heightAt(double x, double y) const;
};

// Where a foot should go: the plane under the query point (if it has convex
// pieces) or else the plane with the nearest piece, that piece, and the
// projection of the point onto it.
struct Foothold {
  int plane = -1, polygon = -1;  // indices into planes / planes[plane].polygons; −1 when no piece exists
  bool under = false;            // the query point's cell belongs to `plane`
  Eigen::Vector2d projection = Eigen::Vector2d::Zero();  // nearest point of the piece (query point if inside)
  double distance = std::numeric_limits<double>::infinity();  // |query − projection|, 0 inside
};

struct PlaneSegmentation {
  GridGeometry grid;
  std::vector<std::int32_t> segment;            // row-major; index into `planes`, −1 = none
  std::vector<std::uint8_t> refined_steppable;  // 1 iff segment ≥ 0
  std::vector<PlaneSegment> planes;             // kept planes, ascending (label, first cell)
  int split = 0;                                // components split by normals
  int rejected_small = 0, rejected_rough = 0;   // components / split regions rejected by min_cells / max_plane_rms

  // Index of the plane whose cell contains (x, y); −1 for none or outside the grid.
  int planeAt(double x, double y) const;
  // If the query point's cell belongs to a plane with pieces: the nearest of that
  // plane's pieces (under = true). Otherwise the nearest piece of all planes.
  // Ties go to the lowest (plane, polygon) index. No piece at all: plane = −1.
  Foothold foothold(const Eigen::Vector2d& p) const;
};

// `layers` supplies the steppable mask and the resolution, `map` the heights,
// offsets and origin (same grid). Every steppable cell is observed, so all
// heights used are finite. Throws std::invalid_argument when the sizes
// disagree or the config is invalid (min_cells < 1, max_polygons < 0,
// foothold_inset < 0, min_polygon_area ≤ 0, a bad RegionGrowing, max_plane_rms
// or max_normal_deviation_deg not ≥ 0). `split`: each plane's robust refit and
// its outline + foothold polygons as jobs over two threads (the same
// segmentation; null: one thread).
PlaneSegmentation segmentPlanes(const TerrainLayers& layers, const ElevationMapState& map, const PlaneConfig& c = {},
                                SplitLoop* split = nullptr);

}  // namespace terrace
