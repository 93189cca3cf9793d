#pragma once
// A robot-centric 2.5-D elevation map (seed §67.3; P. Fankhauser et al., "Robot-
// Centric Elevation Mapping with Uncertainty Estimates", CLAWAR 2014).
//
// Grid. Cells are squares of side `resolution` on a fixed WORLD lattice: the cell
// with global index (ix, iy) covers x ∈ [ix·res, (ix+1)·res), y ∈ [iy·res, (iy+1)·res).
// The map is the size x size block of that lattice whose centre cell, at local
// (row, col) = (size/2, size/2), has global index (center_ix, center_iy); local
// col = ix − center_ix + size/2 (x), row = iy − center_iy + size/2 (y). Storage is
// row-major, index row·size + col. `origin` is the world (x, y) of the centre
// cell's centre, ((center_ix + ½)·res, (center_iy + ½)·res). Recentring moves the
// block by whole cells, so a cell that stays inside keeps its world footprint and
// its stored values bit-for-bit. A new map is centred on the cell containing (0, 0).
//
// Measurement model. A point at range r from the camera (Euclidean norm of the
// camera-frame point) has height variance σ_p² = point_variance_per_m2 · r²
// (depth noise grows with range; the default, 1e-4 m⁻², is σ_p = 1 cm at 1 m).
// Height is world z of the point; x/y noise is ignored (as in the paper's
// simplified model without the pose covariance).
//
// Update rule for a point z falling in a cell with estimate (h, σ²):
//  - unobserved cell: h ← z, σ² ← σ_p² (clamped to [min_variance, max_variance]);
//  - |z − h| ≤ 3·sqrt(σ² + σ_p²): the 1-D Kalman update
//      h ← (σ_p² h + σ² z)/(σ² + σ_p²),  σ² ← σ² σ_p²/(σ² + σ_p²), clamped;
//  - z − h > 3·sqrt(σ² + σ_p²) (far ABOVE): if the cell is no more certain than
//    the point (σ² ≥ σ_p², "large" variance, e.g. after the cell went stale under
//    predict()), the point replaces the estimate: h ← z, σ² ← σ_p²; otherwise the
//    point is rejected as an outlier (not fused);
//  - z − h < −3·sqrt(σ² + σ_p²) (far BELOW): rejected (in Fankhauser's map such
//    points come from seeing past an edge / into occluded ground; process noise
//    eventually widens the gate so a lowered surface is re-learned).
// Points are processed in the given order, so the result is deterministic.
//
// Point centroid. Besides the height, every cell keeps the x-y position its
// height belongs to: the same Kalman-weighted mean over the fused points' x and
// y, stored as an offset from the cell centre (offset ← (σ_p² o + σ² o_p)/(σ² +
// σ_p²) with the weights of the height update; set to the point's offset when a
// point initialises or replaces the cell). A camera sees a cell's footprint
// unevenly (oblique rays bunch the points on one side), so the height is that of
// the points' centroid, not of the cell centre: on a 15° ramp up to ±tan 15° ·
// 2 cm ≈ ±5 mm. The plane fits of terrain_analysis use (centre + offset, height),
// which is exact for points on a plane; see SteppabilityConfig.
//
// Time. predict(t) adds process_variance_per_s · (t − stamp) to every observed
// cell's variance (clamped to max_variance) and sets stamp = t; the first call
// only sets the stamp, and a t ≤ stamp changes nothing. fuse() does NOT add
// process noise (call predict first); it records update_time = t in every cell
// it changes. No threads, no wall clock, no randomness.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "engine/core/time.hpp"

namespace terrace {

struct ElevationMapConfig {
  double resolution = 0.04;  // [m] cell side
  int size = 100;            // cells per side: 4 m x 4 m
  double min_variance = 1e-6, max_variance = 0.09;  // [m²] clamp of every cell variance
  double point_variance_per_m2 = 1e-4;  // σ_point² = this · range² [m² per m² of range²]
  double process_variance_per_s = 1e-4;  // [m²/s] added by predict(): the map forgets slowly
};

struct ElevationMapState {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // world x, y of the centre cell's centre
  std::int64_t center_ix = 0, center_iy = 0;          // global lattice index of the centre cell
  std::vector<float> height, variance;  // row-major size x size; NaN = unobserved (both)
  // Row-major size x size [m]: x / y of the cell's point centroid minus the cell
  // centre's, in [−res/2, res/2]; NaN = unobserved. May be empty in hand-built
  // states (the analysis then uses the cell centres).
  std::vector<float> offset_x, offset_y;

  // The point centroid's offset from the centre of cell i; zero without offset layers.
  Eigen::Vector2d centroidOffset(std::size_t i) const {
    return offset_x.empty() ? Eigen::Vector2d::Zero() : Eigen::Vector2d(offset_x[i], offset_y[i]);
  }
  std::vector<std::int64_t> update_time;  // per-cell logical time [ns] of the last update, -1 = never
  Time stamp = -1;                        // time of the last predict()

  // Snapshot state (engine/core/archive.hpp); float -> double -> float is exact
  // (NaN payloads included on x86-64/IEEE).
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.origin, s.center_ix, s.center_iy, s.height, s.variance, s.offset_x, s.offset_y, s.update_time, s.stamp);
  }
};

// What fuse() did with the points of one cloud.
struct FuseCounts {
  int fused = 0;    // initialised, Kalman-updated or replaced a cell
  int invalid = 0;  // NaN/inf in the camera frame, or non-finite after the transform
  int outside = 0;  // finite, but outside the map
  int rejected = 0;  // inside, rejected by the outlier gate
};

class ElevationMap {
 public:
  explicit ElevationMap(const ElevationMapConfig& c = {});

  // Moves the map so its centre is the cell containing (x, y); cells that leave
  // the map are dropped, new ones unobserved.
  void recenter(double x, double y);

  // Fuses points given in the CAMERA frame with the camera pose (world <- camera)
  // by the rule above. Skips NaN/inf points and points outside the map. Returns
  // how many points were fused (initialised, Kalman-updated or replaced a cell);
  // `counts`, if given, is overwritten with the break-down of all points.
  int fuse(Time t, const Eigen::Isometry3d& world_T_camera, const std::vector<Eigen::Vector3f>& points_camera,
           FuseCounts* counts = nullptr);

  // Adds process noise for the time since the last predict (see above).
  void predict(Time t);
  // Footprint initialisation (as ANYmal's elevation mapping does at start-up):
  // every UNOBSERVED cell whose centre lies in the rectangle centre ± (half_length,
  // half_width) along (cos yaw, sin yaw) and its normal gets h = height, σ² =
  // variance (clamped), zero offset, update_time = t. Returns the cells set.
  int initialiseFootprint(Time t, const Eigen::Vector2d& centre, double yaw, double half_length, double half_width,
                          double height, double variance);

  // Height of the cell containing (x, y); NaN when unobserved or outside.
  double heightAt(double x, double y) const;
  // Variance of that cell; NaN when unobserved or outside.
  double varianceAt(double x, double y) const;

  const ElevationMapState& state() const { return s_; }
  const ElevationMapConfig& config() const { return c_; }

  // Local (row, col) of the cell containing (x, y); false outside the map.
  bool cellOf(double x, double y, int& row, int& col) const;
  // World (x, y) of a local cell's centre.
  Eigen::Vector2d cellCenter(int row, int col) const;

  // Snapshot state (engine/core/archive.hpp): the configured size and
  // resolution, then the state. Defined in elevation_map.cpp: a load checks
  // them and every layer's size, and replaces the state only when all match.
  template <class A, class S>
  static void fields(A& a, S& map);

 private:
  // Local (row, col) of the cell with global lattice index (ix, iy); false outside the map.
  bool localCell(std::int64_t ix, std::int64_t iy, int& row, int& col) const;

  ElevationMapConfig c_;
  ElevationMapState s_;
};

}  // namespace terrace
