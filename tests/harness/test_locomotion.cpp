// The blind locomotion stack closed loop: trotting at 0.5 m/s tracks the
// command (issue 3's targets) and a lateral push does not tip it over.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/harness/simulation.hpp"

using namespace terrace;

namespace {

// Runs a standard scenario to its end; it must meet its own criteria.
RunMonitor run(const char* name) {
  const Scenario s = loadScenario(std::string(TERRACE_SOURCE_DIR) + "/scenarios/" + name);
  const RobotModel model = loadRobotModel(s.robot);
  Simulation sim(s, model);
  sim.runUntil(s.duration);
  for (const CriterionResult& c : sim.criteria())
    EXPECT_TRUE(c.passed && c.judged) << name << ": criterion " << c.name << " " << c.detail << " (reproduce with seed=" << s.seed << ")";
  return sim.monitor();
}

}  // namespace

TEST(Locomotion, TrotFlatTracksHalfAMetrePerSecond) {
  const RunMonitor m = run("trot_flat.yaml");
  ASSERT_FALSE(m.fell) << m.fell_reason << " at " << m.fell_at << " ns (reproduce with seed=12)";
  ASSERT_GT(m.velocity_samples, 1000u);
  const double mean = m.forward_velocity_sum / m.velocity_samples;
  const double rms = std::sqrt(m.velocity_sq_error_sum / m.velocity_samples);
  const double height_rms = std::sqrt(m.height_sq_error_sum / m.height_samples);
  EXPECT_NEAR(mean, 0.5, 0.05) << "reproduce with seed=12";
  EXPECT_LT(rms, 0.1);
  EXPECT_LT(height_rms, 0.03);
}

TEST(Locomotion, PushRecoveryDoesNotFall) {
  const RunMonitor m = run("push_recovery.yaml");
  EXPECT_FALSE(m.fell) << m.fell_reason << " at " << m.fell_at << " ns (reproduce with seed=15)";
}

TEST(Locomotion, GroundTruthStateSourceFeedsTheSimulatorsState) {
  // controller.state_source ground_truth (debugging): /estimation/state is the
  // simulator's state at the estimator's rate, and the trot still stands.
  Scenario s = loadScenario(std::string(TERRACE_SOURCE_DIR) + "/scenarios/trot_in_place.yaml");
  s.controller.state_source = "ground_truth";
  s.ground_truth_rate_hz = s.timing.estimator.rate_hz;
  const RobotModel model = loadRobotModel(s.robot);
  Simulation sim(s, model);
  sim.runUntil(2 * kSecond);
  EXPECT_FALSE(sim.monitor().fell) << sim.monitor().fell_reason << " (reproduce with seed=" << s.seed << ")";
  const TopicId est = sim.bus().find("/estimation/state"), gt = sim.bus().find("/sim/ground_truth");
  ASSERT_NE(est, 0);
  ASSERT_NE(gt, 0);
  const EstimatedState* e = sim.bus().latest<EstimatedState>(est);
  const GroundTruth* g = sim.bus().latest<GroundTruth>(gt);
  ASSERT_TRUE(e && g);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(e->base_position(i), g->base_position(i));
    EXPECT_EQ(e->base_linear_velocity(i), g->base_linear_velocity(i));
  }
  EXPECT_EQ(e->position_stddev(0), 0.0);
}
