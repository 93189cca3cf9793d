// The MPC's terrain view and its perceptive terms (engine/mpc/perceived_terrain, sqp): queries on a
// synthetic step, weight 0 = the blind problem bit for bit, footholds chosen inside regions, swings
// over the step edge, the body following the terrain, and a singular leg that gives no NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/mpc/sqp.hpp"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/robot/kinematics.hpp"
#include "tests/mpc/mpc_fixtures.hpp"

using namespace terrace;
using namespace terrace::fixtures;

namespace {


// A 4 m map (4 cm cells) centred at the origin: ground z = 0 for x < edge, z = rise beyond (a step
// down for rise < 0); the two cells around the edge are obstacles 2 cm above the higher level; one
// region per level, inset 4 cm from them.
TerrainMap stepMap(double edge, double rise) {
  TerrainMap m;
  const int n = 100;
  const double res = 0.04;
  m.set_stamp_ns(1);
  m.set_size(n);
  m.set_resolution(res);
  m.add_origin(0.0);
  m.add_origin(0.0);
  m.set_nominal_height(0.48);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double x = (c - n / 2) * res;
      const bool top = x >= edge;
      const double d = std::fabs(x - edge);  // distance to the edge line
      const bool obstacle = d < res;
      m.add_height(static_cast<float>(top ? rise : 0.0));
      m.add_obstacle_height(static_cast<float>(obstacle ? std::max(rise, 0.0) + 0.02 : top ? rise : 0.0));
      m.add_sdf(static_cast<float>(obstacle ? -res : d - res));
    }
  const auto region = [&](double x0, double x1, double z, int plane) {
    TerrainRegion* r = m.add_regions();
    r->set_plane(plane);
    r->add_normal(0), r->add_normal(0), r->add_normal(1);
    r->set_offset(z);
    for (const auto& v : {std::array<double, 2>{x0, -1.5}, {x1, -1.5}, {x1, 1.5}, {x0, 1.5}}) r->add_vertices(v[0]), r->add_vertices(v[1]);
  };
  region(-1.9, edge - res - 0.04, 0.0, 0);
  region(edge + res + 0.04, 1.9, rise, 1);
  return m;
}

}  // namespace

TEST(PerceivedTerrain, QueriesOnAStep) {
  const auto t = PerceivedTerrain::fromMessage(stepMap(0.5, 0.15));
  ASSERT_EQ(t->regions.size(), 2u);
  EXPECT_NEAR(t->groundHeight({0.0, 0.0}), 0.0, 1e-9);
  EXPECT_NEAR(t->groundHeight({1.0, 0.3}), 0.15, 1e-6);
  // Clearance: a point over the lower level far from the edge is clear by its horizontal distance; one
  // above the edge by its height over the raised edge.
  Eigen::Vector3d g;
  EXPECT_NEAR(t->clearance({-0.5, 0.0, 0.03}, &g), 0.96, 0.02);
  EXPECT_NEAR(g.x(), -1.0, 1e-6);  // more clearance away from the edge
  EXPECT_EQ(g.z(), 0.0);
  const double above = t->clearance({0.5, 0.0, 0.30}, &g);
  EXPECT_NEAR(above, 0.30 - 0.17, 1e-6);
  EXPECT_EQ(g.z(), 1.0);
  EXPECT_NEAR(t->maxHeightAlong({0.0, 0.0}, {1.0, 0.0}), 0.17, 1e-6);
  // Foothold choice: a target just before the edge goes to the lower region, one just after to the upper.
  FootholdSelection sel;
  const FootholdChoice lo = t->chooseFoothold({0.45, 0.0}, {0.3, 0.0, 0.5}, sel);
  EXPECT_EQ(lo.region, 0);
  EXPECT_LE(lo.point.x(), 0.5 - 0.08 + 1e-9);
  const FootholdChoice hi = t->chooseFoothold({0.58, 0.0}, {0.4, 0.0, 0.5}, sel);
  EXPECT_EQ(hi.region, 1);
  EXPECT_NEAR(hi.point.z(), 0.15, 1e-9);
  // A malformed message is refused.
  TerrainMap bad = stepMap(0.5, 0.15);
  bad.mutable_sdf()->RemoveLast();
  EXPECT_THROW(PerceivedTerrain::fromMessage(bad), std::invalid_argument);
}

// The shank check of the foothold choice: a foot put 27 cm ahead of a hip only 30 cm above the upper
// tread (knees pointing backward) has its knee below the foot and the shank 2 cm over the edge behind
// it: the lower tread wins though the target is on the upper one; with the hip 42 cm above the tread the
// knee stands higher, the shank clears the edge and the upper tread wins again.
TEST(PerceivedTerrain, FootholdChoiceKeepsTheShankOffTheEdgeBehind) {
  const double rise = 0.185;
  const auto t = PerceivedTerrain::fromMessage(stepMap(0.5, rise));
  const FootholdSelection sel;
  ShankCheck check;  // heading +x, 0.3 m links, 3 cm foot, 3.5 cm clearance
  const Eigen::Vector2d target(0.62, 0.0);
  const Eigen::Vector3d low_hip(0.35, 0.0, rise + 0.30), high_hip(0.35, 0.0, rise + 0.42);
  check.start_z = check.foot_radius;  // the swing starts on the lower tread
  EXPECT_EQ(t->chooseFoothold(target, low_hip, sel).region, 1);
  const Eigen::Vector3d on_upper(0.62, 0.0, rise + check.foot_radius);
  EXPECT_GT(t->shankCost(low_hip, on_upper, check), 0.05);
  check.hip = low_hip;
  EXPECT_EQ(t->chooseFoothold(target, low_hip, sel, &check).region, 0);
  EXPECT_EQ(t->shankCost(high_hip, on_upper, check), 0.0);
  check.hip = high_hip;
  EXPECT_EQ(t->chooseFoothold(target, high_hip, sel, &check).region, 1);
  // Stepping down (a swing starting on the upper tread) is the descent rule's, not the check's.
  check.hip = low_hip;
  check.start_z = rise + 0.2;
  EXPECT_EQ(t->chooseFoothold(target, low_hip, sel, &check).region, 1);
}

TEST(PerceptiveMpc, WeightZeroIsTheBlindProblemExactly) {
  const JointVector q0 = standingJoints(model(), 0.48);
  const ModelParams p = modelParams(model(), q0);
  const auto terrain = PerceivedTerrain::fromMessage(stepMap(0.3, 0.15));
  SqpSolver blind(p, MpcSettings{}, q0), zero(p, MpcSettings{}, q0);
  const StateVector x = standingState(p, q0, 0.48);
  MpcCommand cmd;
  cmd.vx = 0.5;
  for (int it = 0; it < 5; ++it) {
    const SqpStatus a = blind.iterate(0.01 * it, x, cmd, ContactSchedule(Gait::trot()));
    const SqpStatus b = zero.iterate(0.01 * it, x, cmd, ContactSchedule(Gait::trot()), terrain.get(), 0.0);
    EXPECT_EQ(a.merit, b.merit) << "iteration " << it;
  }
  for (int k = 0; k <= blind.nodes(); ++k) ASSERT_EQ(blind.solution().x[k], zero.solution().x[k]) << "node " << k;
}

TEST(PerceptiveMpc, NodeLoopsOverTwoThreadsGiveTheSameBits) {
  // Walking onto a step with every perceptive term on: the linearisation and
  // the line search split over two threads plan what one thread plans.
  const JointVector q0 = standingJoints(model(), 0.48);
  const ModelParams p = modelParams(model(), q0);
  const auto terrain = PerceivedTerrain::fromMessage(stepMap(0.3, 0.15));
  SqpSolver one(p, MpcSettings{}, q0), two(p, MpcSettings{}, q0);
  two.setSplitNodes(true);
  StateVector x = standingState(p, q0, 0.48);
  MpcCommand cmd;
  cmd.vx = 0.5;
  const ContactSchedule schedule(Gait::trot());
  for (int it = 0; it < 20; ++it) {
    const SqpStatus a = one.iterate(0.01 * it, x, cmd, schedule, terrain.get(), 1.0);
    const SqpStatus b = two.iterate(0.01 * it, x, cmd, schedule, terrain.get(), 1.0);
    ASSERT_TRUE(a.qp_ok);
    EXPECT_EQ(a.merit, b.merit) << "iteration " << it;
    EXPECT_EQ(a.alpha, b.alpha) << "iteration " << it;
    x = one.solution().x[1];  // the plan's next node: the state moves as the plan does
  }
  for (int k = 0; k <= one.nodes(); ++k) {
    ASSERT_EQ(one.solution().x[k], two.solution().x[k]) << "node " << k;
    if (k < one.nodes()) ASSERT_EQ(one.solution().u[k], two.solution().u[k]) << "node " << k;
  }
}

TEST(PerceptiveMpc, StepsOntoAStepWithFootholdsInRegionsAndSwingsOverTheEdge) {
  // The robot stands 0.1 m before a 15 cm step and trots forward: the front feet's next touch-downs go
  // into a region (not onto the edge), the swing that crosses the edge clears it, and the body rises.
  const JointVector q0 = standingJoints(model(), 0.48);
  const ModelParams p = modelParams(model(), q0);
  MpcSettings settings;
  SqpSolver sqp(p, settings, q0);
  const double edge = 0.45, rise = 0.15;
  const auto terrain = PerceivedTerrain::fromMessage(stepMap(edge, rise));
  const StateVector x = standingState(p, q0, 0.48);
  MpcCommand cmd;
  cmd.vx = 0.5;
  SqpStatus st;
  for (int it = 0; it < 30; ++it) {
    st = sqp.iterate(0.0, x, cmd, ContactSchedule(Gait::trot()), terrain.get(), 1.0);
    ASSERT_TRUE(st.qp_ok) << "iteration " << it;
  }
  const Trajectory& tr = sqp.solution();
  for (const StateVector& xk : tr.x) ASSERT_TRUE(xk.allFinite());
  // Every planned touch-down lies in a region (inset from the edge), at that region's height: the
  // swinging legs' held ones (chosen at the first iteration), the others' chosen now.
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const PlannedFoothold& f = sqp.footholds()[leg];
    EXPECT_EQ(f.held, leg == 0 || leg == 3) << "leg " << leg;  // LF and RH swing first
    // Held or chosen now, the foothold names its region (the terrain is the same snapshot throughout).
    ASSERT_GE(f.region, 0) << "leg " << leg;
    ASSERT_LT(f.region, static_cast<int>(terrain->regions.size())) << "leg " << leg;
    const FootholdRegion& in = terrain->regions[static_cast<std::size_t>(f.region)];
    EXPECT_TRUE(in.polygon.contains(f.target.head<2>())) << "leg " << leg;
    EXPECT_NEAR(f.target.z(), in.heightAt(f.target.head<2>()) + 0.03, 1e-9);
    EXPECT_GT(std::fabs(f.target.x() - edge), 0.07) << "leg " << leg;
  }
  // LF (swinging first, from x ≈ 0.28) steps up onto the top: its plan clears the edge by the foot
  // radius and stands on the top at touch-down.
  double min_clear = 1e9;
  bool crossed = false;
  for (int k = 0; k * settings.dt < 0.4; ++k) {
    const Eigen::Vector3d foot = footPositionWorld(p, tr.x[k], 0);
    min_clear = std::min(min_clear, terrain->clearance(foot) - 0.03);
    crossed |= foot.x() > edge;
  }
  const Eigen::Vector3d td = footPositionWorld(p, tr.x[static_cast<int>(0.4 / settings.dt) + 1], 0);
  std::printf("[perceptive] LF swing over a 15 cm edge: min clearance %.3f m, touch-down at x %.3f z %.3f; alpha %.3f\n",
              min_clear, td.x(), td.z(), st.alpha);
  if (crossed) {
    EXPECT_NEAR(td.z(), rise + 0.03, 0.02);
  }
  EXPECT_GT(min_clear, -0.005);
  // The body reference climbs with the terrain: the plan's end is higher than its start.
  EXPECT_GT(tr.x.back()(sx::p + 2), tr.x.front()(sx::p + 2) + 0.02);
}

TEST(PerceptiveMpc, ClimbingARiserCloseAheadTheFootRisesBeforeItMovesOn) {
  // Trotting at 0.5 m/s, LF (in stance until 0.8 s) stands 0.12 m (9 cm from the sphere's front)
  // before an 18.5 cm riser, as on stairs_18 where a foot came to the riser still below its nosing
  // and caught on it: its next swing's x-y path waits until the height profile is over the top, so
  // the planned foot passes the riser's face above the nosing. Without the wait (max_path_delay 0)
  // the plan runs into the face.
  const JointVector q0 = standingJoints(model(), 0.48);
  const ModelParams p = modelParams(model(), q0);
  StateVector x = standingState(p, q0, 0.48);
  x(sx::v) = 0.5;
  const double rise = 0.185, edge = footPositionWorld(p, x, 0).x() + 0.12, t0 = 0.4;
  const auto terrain = PerceivedTerrain::fromMessage(stepMap(edge, rise));
  MpcCommand cmd;
  cmd.vx = 0.5;
  const auto lowest_at_face = [&](double max_delay, double& touch_down_z) {
    MpcSettings settings;
    settings.perceptive.max_path_delay = max_delay;
    SqpSolver sqp(p, settings, q0);
    for (int it = 0; it < 20; ++it) EXPECT_TRUE(sqp.iterate(t0, x, cmd, ContactSchedule(Gait::trot()), terrain.get(), 1.0).qp_ok);
    // LF's swing 0.8 .. 1.2 s: the foot sphere's lowest centre while its front is within 2 cm of the face or past it.
    double lowest = 1e9;
    for (int k = 0; t0 + k * settings.dt < 1.2; ++k) {
      const Eigen::Vector3d foot = footPositionWorld(p, sqp.solution().x[k], 0);
      if (t0 + k * settings.dt > 0.8 && foot.x() + 0.03 > edge - 0.02) lowest = std::min(lowest, foot.z());
    }
    touch_down_z = sqp.footholds()[0].target.z();
    return lowest;
  };
  double td_with = 0, td_without = 0;
  const double with = lowest_at_face(MpcSettings{}.perceptive.max_path_delay, td_with), without = lowest_at_face(0.0, td_without);
  std::printf("[perceptive] LF at an 18.5 cm riser 12 cm ahead: foot centre %.3f m over the nosing at the face (%.3f without the wait)\n",
              with - rise, without - rise);
  EXPECT_NEAR(td_with, rise + 0.03, 1e-9);  // it steps up
  EXPECT_NEAR(td_without, rise + 0.03, 1e-9);
  EXPECT_GT(with, rise + 0.03);     // the sphere clears the nosing
  EXPECT_LT(without, rise + 0.03);  // the rule had work to do
}

TEST(PerceptiveMpc, StepsDownFarEnoughPastTheEdgeForTheShankToClearIt) {
  // The robot trots toward a 15 cm step down 0.12 m ahead of its front feet. The knees point
  // backward, so the shank trails over the edge just left: the front feet's next footholds land at
  // least drop + 5 cm past it; without the rule (min drop 1 m) LF's, the first, landed 9 cm past it.
  const JointVector q0 = standingJoints(model(), 0.48);
  const ModelParams p = modelParams(model(), q0);
  const double edge = 0.40, drop = 0.15 + 0.02;  // the edge cells stand 2 cm above the upper level
  const auto terrain = PerceivedTerrain::fromMessage(stepMap(edge, -0.15));
  const StateVector x = standingState(p, q0, 0.48);
  MpcCommand cmd;
  cmd.vx = 0.5;
  const auto plan = [&](double min_drop) {
    MpcSettings settings;
    settings.perceptive.descent_min_drop = min_drop;
    SqpSolver sqp(p, settings, q0);
    for (int it = 0; it < 10; ++it) EXPECT_TRUE(sqp.iterate(0.0, x, cmd, ContactSchedule(Gait::trot()), terrain.get(), 1.0).qp_ok);
    return sqp.footholds();
  };
  const auto with = plan(MpcSettings{}.perceptive.descent_min_drop), without = plan(1.0);
  const double need = drop + MpcSettings{}.perceptive.descent_edge_margin;
  for (const int leg : {0, 1}) {  // LF, RF
    std::printf("[perceptive] leg %d steps down: %.3f m past the edge (%.3f without the rule; needs %.3f)\n", leg,
                with[leg].target.x() - edge, without[leg].target.x() - edge, need);
    ASSERT_EQ(with[leg].region, 1) << "leg " << leg;  // the lower level
    if (leg == 0) {  // LF swings first: the rule had work to do
      EXPECT_LT(without[leg].target.x() - edge, need - 0.02);
    }
    // The edge is found to half a cell: where the ground behind first rises above the landing.
    EXPECT_GE(with[leg].target.x() - edge, need - 0.5 * 0.04 - 1e-9) << "leg " << leg;
    EXPECT_TRUE(terrain->regions[1].polygon.contains(with[leg].target.head<2>())) << "leg " << leg;
    EXPECT_NEAR(with[leg].target.z(), -0.15 + 0.03, 1e-9);
  }
}

TEST(PerceptiveMpc, StraightLegsGiveNoNaN) {
  // Knees straight (the leg Jacobian loses rank along the leg): the rank-revealing projection keeps
  // the plan finite.
  const JointVector q0 = standingJoints(model(), 0.48);
  const ModelParams p = modelParams(model(), q0);
  SqpSolver sqp(p, MpcSettings{}, q0);
  JointVector straight = JointVector::Zero();
  StateVector x = standingState(p, straight, 0.59);
  for (int it = 0; it < 3; ++it) {
    const SqpStatus st = sqp.iterate(0.0, x, MpcCommand{}, ContactSchedule(Gait::trot()));
    for (const StateVector& xk : sqp.solution().x) ASSERT_TRUE(xk.allFinite()) << "iteration " << it;
    for (const InputVector& uk : sqp.solution().u) ASSERT_TRUE(uk.allFinite()) << "iteration " << it;
    EXPECT_TRUE(std::isfinite(st.merit));
  }
}
