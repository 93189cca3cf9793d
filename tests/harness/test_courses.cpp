// The perceptive stack closed loop on terrain courses (scenarios/courses/):
// perception buys the stairs — the perceptive MPC climbs four 10 cm steps up
// and down where the blind one falls — and on flat ground it tracks as well as
// the blind one (issue 10's target: velocity RMS < 0.1 m/s, height RMS < 3 cm)
// and holds combined commands on their mean.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/harness/simulation.hpp"

using namespace terrace;

namespace {

Scenario course(const char* name) {
  return loadScenario(std::string(TERRACE_SOURCE_DIR) + "/scenarios/courses/" + name);
}

// Runs to the end (or to a fall), then checks every criterion of the scenario when asked.
RunMonitor run(const Scenario& s, bool expect_criteria) {
  const RobotModel model = loadRobotModel(s.robot);
  Simulation sim(s, model);
  for (Time t = kSecond; t - kSecond < s.duration && !sim.monitor().fell; t += kSecond) sim.runUntil(std::min<Time>(s.duration, t));
  if (expect_criteria) {
    for (const CriterionResult& c : sim.criteria())
      EXPECT_TRUE(c.passed && c.judged) << s.name << ": criterion " << c.name << " " << c.detail
                                        << " (reproduce with seed=" << s.seed << ")";
  }
  return sim.monitor();
}

}  // namespace

TEST(Courses, PerceptiveStairsUpAndDownWhereBlindFalls) {
  const Scenario s = course("stairs_10.yaml");
  const RunMonitor m = run(s, true);
  EXPECT_FALSE(m.fell) << m.fell_reason << " (reproduce with seed=" << s.seed << ")";
  Scenario blind = s;
  blind.perception.use_in_mpc = false;
  const RunMonitor b = run(blind, false);
  std::printf("[ courses ] stairs_10 seed %llu: perceptive %s, blind %s at %.2f s\n",
              static_cast<unsigned long long>(s.seed), m.fell ? "fell" : "passed", b.fell ? "fell" : "did not fall",
              static_cast<double>(b.fell_at) * 1e-9);
  EXPECT_TRUE(b.fell) << "the blind MPC climbed the stairs: the course no longer shows what perception buys";
}

TEST(Courses, PerceptiveFlatTracksLikeBlind) {
  const Scenario s = course("flat.yaml");
  const RunMonitor m = run(s, true);
  ASSERT_FALSE(m.fell) << m.fell_reason << " (reproduce with seed=" << s.seed << ")";
  const double rms = std::sqrt(m.velocity_sq_error_sum / m.velocity_samples);
  const double height_rms = std::sqrt(m.height_sq_error_sum / m.height_samples);
  std::printf("[ courses ] flat perceptive: velocity rms %.3f m/s, height rms %.4f m\n", rms, height_rms);
  EXPECT_LT(rms, 0.1);
  EXPECT_LT(height_rms, 0.03);
}

// Issue 10: combined forward, lateral and yaw-rate commands tracked within 5 %
// of each (the mean over every 4 s of a settled segment: the scenario's
// `tracking` criterion), with the perceptive terms on and off.
TEST(Courses, CombinedCommandsTrackedWithinFivePercentPerceptiveOrBlind) {
  Scenario s = course("flat_combined.yaml");
  for (const bool perceptive : {true, false}) {
    s.perception.use_in_mpc = perceptive;
    const RunMonitor m = run(s, true);
    EXPECT_FALSE(m.fell) << (perceptive ? "perceptive: " : "blind: ") << m.fell_reason
                         << " (reproduce with seed=" << s.seed << ")";
  }
}
