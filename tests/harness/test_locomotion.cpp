// The blind locomotion stack closed loop: trotting at 0.5 m/s tracks the
// command (issue 3's targets) and a lateral push does not tip it over.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/harness/simulation.hpp"

using namespace terrace;

namespace {

RunMonitor run(const char* name) {
  const Scenario s = loadScenario(std::string(TERRACE_SOURCE_DIR) + "/scenarios/" + name);
  const RobotModel model = loadRobotModel(s.robot);
  Simulation sim(s, model);
  sim.runUntil(s.duration);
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
