// Per-step cost of the state estimator on recorded stand.yaml inputs (the
// first 4 s: stand-up and hold). Built, not registered with ctest: it measures
// wall time, which is never part of a result.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "engine/estimation/state_estimator.hpp"
#include "engine/harness/simulation.hpp"
#include "engine/robot/robot_model.hpp"

using namespace terrace;

int main() {
  const Scenario s = loadScenario(std::string(TERRACE_SOURCE_DIR) + "/scenarios/stand.yaml");
  const RobotModel model = loadRobotModel(s.robot);
  Simulation sim(s, model);
  const TopicId imu = sim.bus().find("/sensors/imu"), js = sim.bus().find("/sensors/joint_state"),
                fc = sim.bus().find("/sensors/foot_contact");
  struct In {
    Time t;
    ImuReading imu;
    JointState js;
    FootContact fc;
  };
  std::vector<In> inputs;
  const Time tick = 2500 * kMicrosecond;
  for (Time t = 0; t <= 4 * kSecond; t += tick) {
    sim.runUntil(t + 1);
    inputs.push_back({t, *sim.bus().latest<ImuReading>(imu), *sim.bus().latest<JointState>(js), *sim.bus().latest<FootContact>(fc)});
  }
  std::vector<double> us;
  double sink = 0;
  constexpr int kPasses = 5;
  for (int pass = 0; pass < kPasses; ++pass) {
    StateEstimator est(model);
    for (const In& in : inputs) {
      const auto t0 = std::chrono::steady_clock::now();
      const EstimatedState e = est.step(in.t, &in.imu, &in.js, &in.fc);
      const auto t1 = std::chrono::steady_clock::now();
      sink += e.base_position(2);
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  std::sort(us.begin(), us.end());
  std::printf("bench_estimation: %zu steps, median %.2f us, p90 %.2f us, p99 %.2f us, max %.2f us (checksum %.6f)\n", us.size(),
              us[us.size() / 2], us[us.size() * 9 / 10], us[us.size() * 99 / 100], us.back(), sink);
  return 0;
}
