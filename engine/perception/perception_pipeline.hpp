#pragma once
// The perception layer as one call per update (seed §67.2–67.5; issue 4): depth
// point clouds in, one immutable PerceptionSnapshot out.
//
// update(t, robot_xy, clouds):
//   1. map.predict(t); map.recenter(robot_xy); on the first update the footprint;
//      map.fuse(t, ...) for each cloud in order;
//   2. analyseTerrain (steppability, filled heights);
//   3. segmentPlanes (refined steppable, planes, boundary and convex polygons);
//   4. signedDistance on the refined steppable cells, obstacleHeights;
//   5. counters and status flags -> a new snapshot.
// The pipeline's only state is the elevation map (the rest is recomputed from
// it every update), so a snapshot of the map makes a resumed run bit-identical.
// Deterministic: no clock, no randomness; the loops split over two threads
// (SplitLoop) give the same snapshot as one thread (see the stages' headers).
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/core/time.hpp"
#include "engine/perception/elevation_map.hpp"
#include "engine/geometry/grid.hpp"
#include "engine/perception/plane_segmentation.hpp"
#include "engine/perception/terrain_analysis.hpp"

namespace terrace {

struct PerceptionConfig {
  ElevationMapConfig map;
  SteppabilityConfig steppability;
  PlaneConfig planes;
  SdfConfig sdf;
  double nominal_height = 0.48;            // [m] torso above the foot planes (§67.5, ANYmal)
  Time stale_after = kSecond;  // MAP_STALE when no cell was updated for longer (DESIGN.md: map stale after 1 s)
  // The cameras do not see the ground under the robot: the first update fills
  // the unobserved cells of the robot's footprint at the feet's height
  // (ElevationMap::initialiseFootprint), 1.0 m x 0.6 m, σ = 2 cm.
  double footprint_half_length = 0.5, footprint_half_width = 0.3;  // [m]
  double footprint_variance = 4e-4;                                 // [m²]
};

// Where the robot stands, for the footprint initialisation.
struct Footprint {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  double ground = 0.0;  // [m] height of the ground under the feet
};

// One camera's points of this update. A null `points_camera` is an empty cloud.
struct CloudView {
  Eigen::Isometry3d world_T_camera = Eigen::Isometry3d::Identity();
  const std::vector<Eigen::Vector3f>* points_camera = nullptr;
};

// Status bits of a snapshot (recorded as /perception/snapshot's flags); 0 = all well.
struct PerceptionStatus {
  static constexpr std::uint32_t NO_POINTS = 1u << 0;           // no finite point in any cloud (empty, or only sky)
  static constexpr std::uint32_t INVALID_POINTS = 1u << 1;      // some points NaN/inf (or made so by the pose)
  static constexpr std::uint32_t POINTS_OUTSIDE_MAP = 1u << 2;  // some finite points fell outside the map
  static constexpr std::uint32_t MAP_STALE = 1u << 3;     // no cell updated within stale_after of the stamp (or never)
  static constexpr std::uint32_t NO_STEPPABLE = 1u << 4;  // no free cell after refinement and inflation (!sdf.any_free)
  static constexpr std::uint32_t NO_PLANES = 1u << 5;     // no plane kept
  static constexpr std::uint32_t MAP_EMPTY = 1u << 6;     // no observed cell (heights are then the 0 fill)
};

struct PerceptionCounters {
  int points_in = 0;        // all points of all clouds
  int points_fused = 0;     // changed a cell
  int points_invalid = 0;   // NaN/inf
  int points_outside = 0;   // outside the map
  int points_rejected = 0;  // inside, rejected by the map's outlier gate
};

// Immutable once built (the pipeline hands it out as shared_ptr<const ...>).
struct PerceptionSnapshot {
  Time stamp = -1;                // logical time of the data (the update's t)
  GridGeometry grid;              // of every layer below
  ElevationMapState map;          // heights, variances, centroid offsets, update times
  TerrainLayers terrain;          // slope, roughness, step height, steppable, filled heights
  PlaneSegmentation planes;       // refined steppable, planes with boundary and convex polygons
  SignedDistanceField sdf;        // of the refined steppable cells, inflated
  std::vector<float> obstacle_height;  // [m] obstacleHeights(): inflated obstacles raised (swing clearance)
  PerceptionCounters counters;
  std::uint32_t status = 0;  // PerceptionStatus bits
  double nominal_height = 0.48;

  bool has(std::uint32_t flag) const { return (status & flag) != 0; }
  const std::vector<std::uint8_t>& refinedSteppable() const { return planes.refined_steppable; }

  // Bilinear interpolation of terrain.centre_height (clamped at the border; never
  // NaN) with its gradient; `observed` tells whether the cell containing (x, y)
  // holds a measurement (false outside the map).
  double terrainHeight(double x, double y, Eigen::Vector2d* gradient = nullptr, bool* observed = nullptr) const;
  double sdfValue(double x, double y, Eigen::Vector2d* gradient = nullptr) const { return sdf.query(x, y, gradient); }
  int planeAt(double x, double y) const { return planes.planeAt(x, y); }
  Foothold foothold(const Eigen::Vector2d& p) const { return planes.foothold(p); }
  // Height of the ground under one foot: the plane of the foot's cell evaluated
  // at the foot (PlaneSegment::heightAt), or terrainHeight where the cell has no
  // plane (or the plane is vertical).
  double groundHeightUnder(const Eigen::Vector2d& foot) const;
  // §67.5: mean of groundHeightUnder over the four feet + nominal_height.
  double torsoReferenceHeight(const std::array<Eigen::Vector2d, 4>& feet) const;
};

class PerceptionPipeline {
 public:
  // Throws std::invalid_argument on an invalid configuration (map size/resolution,
  // steppability window, plane or SDF parameters, stale_after < 0).
  explicit PerceptionPipeline(const PerceptionConfig& c = {});

  // `footprint`: given, and the map never observed anything yet, the footprint
  // is initialised before the clouds are fused.
  std::shared_ptr<const PerceptionSnapshot> update(Time t, const Eigen::Vector2d& robot_xy,
                                                   const std::vector<CloudView>& clouds, const Footprint* footprint = nullptr);

  const PerceptionConfig& config() const { return c_; }
  // The analysis's cell loops over two threads (the same snapshot; SplitLoop).
  void setSplit(bool split) { split_.setSplit(split); }
  const ElevationMap& map() const { return map_; }

  // Snapshot state (engine/core/archive.hpp): the map's.
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("perception_pipeline");
    a(s.map_);
  }

 private:
  PerceptionConfig c_;
  ElevationMap map_;
  SplitLoop split_;
};

}  // namespace terrace
