#pragma once
// What the supervisor's closed-loop tests share: its reports as recorded, the
// scenario run to a time, a course with faults, a detector's verdict.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/harness/simulation.hpp"

namespace terrace::testing {

inline const std::string kRobot = std::string(TERRACE_SOURCE_DIR) + "/scenarios/robots/quadruped.urdf";

struct States : RecordSink {
  TopicId id = 0;
  std::vector<SupervisorState> trace;
  void declare(TopicId i, const Topic& t) override {
    if (t.name == "/supervisor/state") id = i;
  }
  void record(TopicId i, Time, Time, const std::string& bytes) override {
    if (i != id) return;
    trace.emplace_back();
    trace.back().ParseFromString(bytes);
  }
  // The first report in `state` at or after `from`, or null.
  const SupervisorState* first(const std::string& state, Time from = 0) const {
    for (const SupervisorState& s : trace)
      if (s.state() == state && s.stamp_ns() >= from) return &s;
    return nullptr;
  }
  // The first report with `condition` active at or after `from`, or null.
  const SupervisorState* firstWith(const std::string& condition, Time from = 0) const;
};

inline bool has(const SupervisorState& s, const std::string& condition) {
  return std::find(s.conditions().begin(), s.conditions().end(), condition) != s.conditions().end();
}

inline const SupervisorState* States::firstWith(const std::string& condition, Time from) const {
  for (const SupervisorState& s : trace)
    if (s.stamp_ns() >= from && has(s, condition)) return &s;
  return nullptr;
}

// A scenario run closed-loop to `until`, the supervisor's reports recorded.
struct Closed {
  Scenario scenario;
  RobotModel model;
  States states;
  std::unique_ptr<Simulation> sim;
  Closed(const std::string& text, Time until) : Closed(parseScenario("inline.yaml", text), until) {}
  Closed(Scenario s, Time until) : scenario(std::move(s)), model(loadRobotModel(scenario.robot)) {
    sim = std::make_unique<Simulation>(scenario, model);
    sim->bus().setSink(&states);
    sim->runUntil(until);
  }
};

inline std::string where(const States& s) {
  std::string out;
  std::string last;
  for (const SupervisorState& x : s.trace)
    if (x.state() != last) out += " " + std::to_string(x.stamp_ns() * 1e-9) + " " + (last = x.state());
  return "trace:" + out;
}

// A detector's verdict on one run: no report names `condition` before the
// fault's onset, and the first one at or after it comes within `bound`.
inline void expectDetected(const States& states, const char* condition, Time onset, Time bound, const std::string& fault) {
  const SupervisorState* early = states.firstWith(condition);
  EXPECT_TRUE(!early || early->stamp_ns() >= onset) << fault << ": a false alarm before the onset";
  const SupervisorState* first = states.firstWith(condition, onset);
  ASSERT_TRUE(first) << fault << ": no " << condition << " " << where(states);
  EXPECT_LE(first->stamp_ns() - onset, bound) << fault;
}


// A course of scenarios/courses with its `faults: []` replaced by `faults`
// (YAML), parsed where the file lives (its robot path is relative to it).
inline Scenario courseWithFaults(const std::string& course, const std::string& faults) {
  const std::string path = std::string(TERRACE_SOURCE_DIR) + "/scenarios/courses/" + course + ".yaml";
  std::ifstream in(path);
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  const std::string none = "faults: []";
  const std::size_t at = text.find(none);
  if (at == std::string::npos) throw std::runtime_error(path + ": no 'faults: []' to replace");
  text.replace(at, none.size(), "faults: " + faults);
  return parseScenario(path, text);
}

}  // namespace terrace::testing
