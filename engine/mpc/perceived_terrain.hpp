#pragma once
// The terrain as the MPC sees it: one immutable perception snapshot (the
// newest complete one, /perception/terrain), with the queries the perceptive
// terms make — ground height, 3-D clearance, the highest obstacle along a
// swing, foothold regions and the choice among them. The MPC's own view: it
// never includes perception (the harness converts the snapshot).
#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "engine/core/time.hpp"
#include "engine/geometry/convex_polygon.hpp"
#include "engine/geometry/grid.hpp"
#include "engine/geometry/map_frame.hpp"

namespace terrace {

class TerrainMap;

struct FootholdRegion {
  ConvexPolygon polygon;  // world x-y, already inset by the foot radius and margin
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // of the plane, unit, z ≥ 0
  double offset = 0.0;                                // plane: normal·p = offset
  int plane = -1;
  int index = -1;  // in the regions of the snapshot it came from (a held region outlives its snapshot)
  double heightAt(const Eigen::Vector2d& xy) const { return (offset - normal.head<2>().dot(xy)) / normal.z(); }
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.polygon, s.normal, s.offset, s.plane, s.index);
  }
};

// How a foothold is chosen (OCS2's region scoring, re-derived): the heuristic
// target is projected (along gravity) onto every region; the cost of a region
// is ‖target − projection‖² + w_reach·max(0, ‖projection − hip‖ − max_reach)²
// + w_tilt·(1 − n_z). The cheapest wins; ties go to the lower index.
struct FootholdSelection {
  double max_reach = 0.55;  // [m] hip to foot beyond which the leg is over-extended
  double w_reach = 5.0;
  double w_tilt = 0.05;     // [m²] per unit of (1 − n_z): a 15° plane costs 0.0017 m², as (4 cm)² of distance
};

// The shank at touch-down, for the choice: the knees point backward, so a
// foot put far ahead of a low hip has the knee level with it or below, and
// the shank lies across the edge behind the foot (the 18.5 cm stairs). With
// the hip where the previous plan has it at the touch-down, the knee is the
// two-link solution in the vertical plane of the heading (knee behind the
// hip-foot line); the shank's points at `points` of the way from the knee to
// the foot must stand `clearance` above the ground, w_shank·(missing)² each
// added to the region's cost. Only for a foothold above the swing's start
// by more than min_rise: stepping down, the shank trails over the edge left
// behind, and the descent rule (SqpSolver::clearOfEdgeBehind) moves the
// foothold on past it after the choice.
struct ShankCheck {
  Eigen::Vector3d hip = Eigen::Vector3d::Zero();       // the HFE joint at the touch-down, world
  Eigen::Vector2d heading = Eigen::Vector2d::UnitX();  // unit, world x-y
  double thigh = 0.3, shank = 0.3;                     // [m] HFE → knee → foot point
  double foot_radius = 0.03;                           // [m] the foot point is the sphere's centre
  double clearance = 0.035;                            // [m] the shank's radius + 1 cm
  double w_shank = 500.0;                              // [1/m²]: 2 cm missing at a point cost as 45 cm of distance
  std::array<double, 3> points{0.5, 0.75, 0.9};
  double start_z = 0.0;    // [m] the swing's start (foot sphere centre)
  double min_rise = 0.04;  // [m]
};

struct FootholdChoice {
  int region = -1;  // -1: no region
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // projection, on the plane
  double cost = 0.0;
};

class PerceivedTerrain {
 public:
  // Throws std::invalid_argument when the message's layers do not match its grid.
  static std::shared_ptr<const PerceivedTerrain> fromMessage(const TerrainMap& m);

  Time stamp = -1;
  std::uint32_t status = 0;
  // The layers and regions are in the map frame of the message; the queries
  // take and give odometry coordinates through `frame` (identity: the same).
  // target_frame: the localization's transform the message was fused with.
  MapFrame frame, target_frame;
  GridGeometry grid;
  std::vector<float> height, obstacle_height, sdf;
  std::vector<FootholdRegion> regions;
  double nominal_height = 0.48;

  // Ground height (bilinear, clamped at the border) and its gradient.
  double groundHeight(const Eigen::Vector2d& xy, Eigen::Vector2d* gradient = nullptr) const;
  // Clearance of a point from the terrain's obstacles, the 2-D SDF read as
  // columns standing on the non-steppable cells up to obstacle_height:
  // max(sdf(xy), z − obstacle_height(xy)) — a point is clear by its horizontal
  // distance to the columns or by its height above them, whichever is larger
  // (a lower bound of the Euclidean distance to the columns). The gradient is
  // that of the larger term.
  double clearance(const Eigen::Vector3d& p, Eigen::Vector3d* gradient = nullptr) const;
  // Highest obstacle_height on the segment a → b (samples half a cell apart, both ends included).
  double maxHeightAlong(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // Distance from `from` along the unit `dir` to the first point (samples half a cell apart, from 0
  // to below `length`) whose ground height exceeds `level`; `length` if none does (an edge's foot).
  double firstRise(const Eigen::Vector2d& from, const Eigen::Vector2d& dir, double length, double level) const;
  // The ShankCheck cost of a foot sphere centre `foot` with the HFE joint at `hip`.
  double shankCost(const Eigen::Vector3d& hip, const Eigen::Vector3d& foot, const ShankCheck& c) const;
  // The same map seen through `f` (its regions moved into odometry coordinates).
  std::shared_ptr<const PerceivedTerrain> seenThrough(const MapFrame& f) const;
  FootholdChoice chooseFoothold(const Eigen::Vector2d& target, const Eigen::Vector3d& hip, const FootholdSelection& s,
                                const ShankCheck* shank = nullptr) const;
};

}  // namespace terrace
