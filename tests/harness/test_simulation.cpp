// Closed-loop behaviour of the standing controller on the standard scenarios,
// and run-to-run determinism of everything the bus carries.
#include <gtest/gtest.h>
#include <xxhash.h>

#include <cmath>

#include "engine/harness/simulation.hpp"
#include "engine/robot/robot_model.hpp"

using namespace terrace;

namespace {

struct HashSink : RecordSink {
  XXH64_hash_t h = 0;
  std::uint64_t count = 0;
  void declare(TopicId, const Topic&) override {}
  void record(TopicId id, Time log_time, Time, const std::string& bytes) override {
    h = XXH64(bytes.data(), bytes.size(), h ^ (static_cast<std::uint64_t>(log_time) * 31 + id));
    ++count;
  }
};

std::string scenarioPath(const char* name) { return std::string(TERRACE_SOURCE_DIR) + "/scenarios/" + name; }

struct Outcome {
  RunMonitor monitor;
  Eigen::Vector3d final_position;
  XXH64_hash_t hash;
  std::uint64_t messages;
};

Outcome run(const Scenario& s) {
  const RobotModel model = loadRobotModel(s.robot);
  Simulation sim(s, model);
  HashSink sink;
  sim.bus().setSink(&sink);
  sim.runUntil(s.duration);
  return {sim.monitor(), sim.world().base().position, sink.h, sink.count};
}

}  // namespace

TEST(Simulation, StandsUpFromCrouchAndHoldsHeight) {
  const Scenario s = loadScenario(scenarioPath("stand.yaml"));
  const Outcome o = run(s);
  EXPECT_FALSE(o.monitor.fell) << o.monitor.fell_reason << " at " << o.monitor.fell_at << " ns (seed=" << s.seed << ")";
  ASSERT_GT(o.monitor.height_samples, 450u);  // 10 s hold at the ground-truth rate (50 Hz)
  EXPECT_LT(o.monitor.max_height_error, 0.02) << "seed=" << s.seed;
  EXPECT_NEAR(o.final_position.z(), 0.48, 0.02);
}

TEST(Simulation, StaysUpOnFifteenDegreeRamp) {
  const Scenario s = loadScenario(scenarioPath("stand_slope15.yaml"));
  const Outcome o = run(s);
  EXPECT_FALSE(o.monitor.fell) << o.monitor.fell_reason << " (seed=" << s.seed << ")";
  // It neither slid down the ramp nor sank.
  EXPECT_LT(std::fabs(o.final_position.x()), 0.05);
  EXPECT_LT(o.monitor.max_height_error, 0.05);
}

TEST(Simulation, DropSettles) {
  const Scenario s = loadScenario(scenarioPath("drop_settle.yaml"));
  const Outcome o = run(s);
  EXPECT_FALSE(o.monitor.fell) << o.monitor.fell_reason << " (seed=" << s.seed << ")";
  EXPECT_NEAR(o.final_position.z(), 0.48, 0.02);
}

TEST(Simulation, TwoRunsAreBitIdentical) {
  Scenario s = loadScenario(scenarioPath("drop_settle.yaml"));
  s.duration = 2 * kSecond;
  const Outcome a = run(s), b = run(s);
  EXPECT_GT(a.messages, 1000u);
  EXPECT_EQ(a.messages, b.messages);
  EXPECT_EQ(a.hash, b.hash) << "reproduce with seed=" << s.seed;
}

TEST(Simulation, SeedChangesSensorNoise) {
  Scenario s = loadScenario(scenarioPath("drop_settle.yaml"));
  s.duration = kSecond / 10;
  const Outcome a = run(s);
  s.seed += 1;
  const Outcome b = run(s);
  EXPECT_NE(a.hash, b.hash);
}
