// Degraded modes on the terrain the robot is on (issue 29): every camera lost
// while it climbs stairs or crosses stepping stones. The map stays valid in
// the odometry frame, so the robot does not go blind there: it slows, stops
// in a four-foot stance on the frozen map and SAFE_STOP keeps it standing on
// its footholds. Judged from the simulator's ground truth — no fall, every
// foot down and wholly on one face of the true terrain — not from a hash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/robot/kinematics.hpp"
#include "tests/supervisor/closed_loop.hpp"

using namespace terrace;
using namespace terrace::testing;

namespace {

constexpr double kFootRadius = 0.03;  // the URDF's foot spheres
// A foot is on one face when the true ground is level under a disc of this
// radius about its centre (most of the sphere's footprint on the face).
constexpr double kFaceMargin = 0.02;

void expectStoppedOnFootholds(const std::string& course, double onset) {
  const std::string repro = course + " with camera_dropout from " + std::to_string(onset) + " s";
  Closed r(courseWithFaults(course, "[{type: camera_dropout, target: all, start: " + std::to_string(onset) + ", duration: 6.0}]"),
           fromSeconds(onset + 4.5));
  const RunMonitor& m = r.sim->monitor();
  ASSERT_FALSE(m.fell) << repro << ": " << m.fell_reason;
  ASSERT_FALSE(r.states.trace.empty()) << repro;
  const SupervisorState& s = r.states.trace.back();
  const bool stood_down = std::any_of(r.states.trace.begin(), r.states.trace.end(), [](const SupervisorState& x) { return x.stand(); });
  EXPECT_EQ(s.state(), "SAFE_STOP") << repro;
  EXPECT_EQ(s.speed_limit(), 0.0) << repro;
  EXPECT_EQ(s.perceptive_weight(), 1.0) << repro << ": the frozen map is kept on steps";
  EXPECT_GT(s.terrain_relief_m(), 0.03) << repro << ": the known terrain is not flat";
  EXPECT_FALSE(stood_down) << repro << ": the MPC holds the stance on steps, not the standing controller";

  const World& w = r.sim->world();
  const BaseState base = w.base();
  EXPECT_LT(base.linear_velocity.head<2>().norm(), 0.05) << repro << ": stopped";
  const JointVector q = w.jointPositions();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_TRUE(w.footContact()[leg]) << repro << ": leg " << leg << " is not down";
    const Eigen::Vector3d foot = base.position + base.orientation * footPosition(r.model, q, leg);
    const double ground = w.terrain().heightAt(foot.x(), foot.y());
    EXPECT_NEAR(foot.z() - kFootRadius, ground, 0.02) << repro << ": leg " << leg << " at " << foot.transpose();
    for (int k = 0; k < 8; ++k) {
      const double a = k * M_PI / 4;
      const double around = w.terrain().heightAt(foot.x() + kFaceMargin * std::cos(a), foot.y() + kFaceMargin * std::sin(a));
      EXPECT_NEAR(around, ground, 1e-3) << repro << ": leg " << leg << " at " << foot.transpose() << " overhangs an edge";
    }
  }
}

}  // namespace

// Lost mid-flight: on the second and the fourth step of the 15 cm stairs.
TEST(DegradedOnSteps, ACameraLossOnTheStairsStopsOnTheTreads) {
  expectStoppedOnFootholds("stairs_15", 4.5);
  expectStoppedOnFootholds("stairs_15", 6.0);
}

TEST(DegradedOnSteps, ACameraLossOnTheSteppingStonesStopsOnTheStones) { expectStoppedOnFootholds("stepping_stones", 5.0); }
