// Requirement verdicts and their robustness on synthetic logs whose answer is
// known: each clause's margin in its own unit, its sign the verdict's, a
// trigger that does not answer the fault, a false alarm in a nominal log.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>

#include "check/requirements.hpp"
#include "engine/scenario/scenario.hpp"
#include "fault_injection/fault_types.hpp"
#include "engine/msgs/foxglove/RawImage.pb.h"
#include "engine/msgs/terrace_msgs.pb.h"
#include "logs/log_file.hpp"
#include "logs/recorder.hpp"

using namespace terrace;

namespace {

// A log written message by message: the topics the checker reads.
class SyntheticLog {
 public:
  void fault(const std::string& type, const std::string& target, double start, double end, unsigned index = 0) {
    for (const auto& [phase, t] : {std::pair<std::string, double>{"start", start}, {"end", end}}) {
      if (t < 0) continue;
      FaultEvent e;
      e.set_index(index);
      e.set_type(type);
      e.set_target(target);
      e.set_phase(phase);
      e.set_time_ns(fromSeconds(t));
      add("/faults/events", fromSeconds(t), e);
    }
  }
  // A report every 50 ms on [from, to): `state` with `trigger` and `conditions` active.
  void states(double from, double to, const std::string& state, const std::string& trigger = "",
              const std::vector<std::string>& conditions = {}) {
    for (Time t = fromSeconds(from); t < fromSeconds(to); t += 50 * kMillisecond) {
      SupervisorState s;
      s.set_stamp_ns(t);
      s.set_state(state);
      s.set_trigger(trigger);
      for (const std::string& c : conditions) s.add_conditions(c);
      add("/supervisor/state", t, s);
    }
  }
  // Ground truth every 10 ms on [from, to): forward speed v(t), height h(t).
  void truth(double from, double to, const std::function<double(double)>& v, const std::function<double(double)>& h) {
    for (Time t = fromSeconds(from); t < fromSeconds(to); t += 10 * kMillisecond) {
      GroundTruth g;
      for (double x : {0.0, 0.0, h(toSeconds(t))}) g.add_base_position(x);
      for (double x : {1.0, 0.0, 0.0, 0.0}) g.add_base_orientation(x);
      for (double x : {v(toSeconds(t)), 0.0, 0.0}) g.add_base_linear_velocity(x);
      g.set_base_height_above_terrain(h(toSeconds(t)));
      add("/sim/ground_truth", t, g);
    }
  }
  // A depth image captured at `capture`, visible at `visible`.
  void image(double capture, double visible) {
    foxglove::RawImage m;
    m.mutable_timestamp()->set_seconds(fromSeconds(capture) / kSecond);
    m.mutable_timestamp()->set_nanos(static_cast<std::int32_t>(fromSeconds(capture) % kSecond));
    add("/sensors/depth/front", fromSeconds(visible), m);
  }
  // A perception update released at `stamp` (fusing `images` new images), published at `visible`.
  void snapshot(double stamp, double visible, unsigned images) {
    PerceptionOutput p;
    p.set_stamp_ns(fromSeconds(stamp));
    p.set_images_used(images);
    add("/perception/snapshot", fromSeconds(visible), p);
  }
  // An MPC solve on the update of `terrain_stamp` (< 0: blind), its policy visible at `visible`.
  void policy(double terrain_stamp, double visible) {
    MpcStatus m;
    m.set_terrain_stamp_ns(terrain_stamp < 0 ? -1 : fromSeconds(terrain_stamp));
    m.set_perceptive_weight(terrain_stamp < 0 ? 0.0 : 1.0);
    add("/mpc/status", fromSeconds(visible), m);
  }
  void commands(double from, double to) {
    for (Time t = fromSeconds(from); t < fromSeconds(to); t += 2500 * kMicrosecond) add("/control/joint_command", t, JointCommand());
  }
  void release(const std::string& task, double t, double latency_ms) {
    TaskEvent e;
    e.set_task(task);
    e.set_start_ns(fromSeconds(t));
    e.set_latency_ns(static_cast<Time>(latency_ms * 1e6));
    add("/engine/task_events", fromSeconds(t), e);
  }
  std::string scenario_text;  // the log's scenario.yaml attachment (the plan the checker reads parameters from)
  std::unique_ptr<LogFile> write(const std::string& path, double end, bool fell = false, double fell_at = -1) {
    std::stable_sort(messages_.begin(), messages_.end(), [](const Message& a, const Message& b) { return a.t < b.t; });
    Recorder rec(path, RecorderOptions{}, RunInfo{"synthetic", "synthetic.yaml", scenario_text, "", "", 1, fromSeconds(end), 0, "run", "{}", ""}, buildFingerprint());
    std::map<std::string, TopicId> ids;
    for (const Message& m : messages_) {
      if (!ids.count(m.topic)) {
        const TopicId id = static_cast<TopicId>(ids.size());
        ids[m.topic] = id;
        rec.declare(id, Topic{m.topic, m.type, true});
      }
      rec.beginInstant(m.t);
      rec.record(ids[m.topic], m.t, m.t, m.bytes);
    }
    KeyValues verdict = {{"fell", fell ? "true" : "false"}};
    if (fell) verdict.emplace_back("fell_at_ns", std::to_string(fromSeconds(fell_at)));
    rec.finish(fromSeconds(end), verdict);
    return LogFile::load(path);
  }

 private:
  struct Message {
    Time t;
    std::string topic;
    const google::protobuf::Descriptor* type;
    std::string bytes;
  };
  void add(const std::string& topic, Time t, const google::protobuf::Message& m) {
    messages_.push_back({t, topic, m.GetDescriptor(), m.SerializeAsString()});
  }
  std::vector<Message> messages_;
};

std::vector<Requirement> requirements(const std::string& yaml) {
  const std::string path = ::testing::TempDir() + "requirements.yaml";
  std::ofstream(path) << "requirements:\n" << yaml;
  return loadRequirements(path);
}

RequirementResult checked(const LogFile& log, const std::string& yaml) {
  const auto results = checkRequirements(log, requirements(yaml));
  EXPECT_EQ(results.size(), 1u);
  const RequirementResult& r = results.at(0);
  // The invariant of every kind: a verdict's sign is its robustness's.
  if (r.verdict == Verdict::kPass) {
    EXPECT_GE(r.robustness, 0.0) << r.id << ": " << r.detail;
    for (const ClauseResult& c : r.clauses) EXPECT_GE(c.robustness, 0.0) << r.id << " clause " << c.clause;
  }
  if (r.verdict == Verdict::kFail) {
    EXPECT_LE(r.robustness, 0.0) << r.id << ": " << r.detail;
  }
  if (r.verdict != Verdict::kNotExercised) {
    EXPECT_TRUE(r.has_robustness) << r.id;
  }
  return r;
}

std::string tmp(const std::string& name) { return ::testing::TempDir() + name; }

// Camera loss at 1 s for 1.5 s: MAP_FROZEN (camera_lost) from 1.45 s, back to NOMINAL at 2.9 s.
std::unique_ptr<LogFile> cameraLossLog(const std::string& trigger = "camera_lost") {
  SyntheticLog l;
  l.fault("camera_dropout", "all", 1.0, 2.5);
  l.states(0.0, 1.45, "NOMINAL");
  l.states(1.45, 2.9, "MAP_FROZEN", trigger, {trigger});
  l.states(2.9, 4.0, "NOMINAL");
  // 0.5 m/s, slowing to 0.25 m/s from 1.6 s; standing height 0.45 m.
  l.truth(0.0, 4.0, [](double t) { return t < 1.6 ? 0.5 : 0.25; }, [](double) { return 0.45; });
  return l.write(tmp("camera_loss_" + trigger + ".mcap"), 4.0);
}

// A stored scenario of the mpc stack with these fault plan lines (YAML).
std::string syntheticScenario(const std::string& faults) {
  return "name: synthetic\nrobot: robot.urdf\nduration: 4\nterrain: {features: [{type: plane}]}\ncontroller: {type: mpc}\nfaults:\n" + faults;
}

}  // namespace

TEST(Requirements, DetectionRobustnessIsTheTimeLeftBeforeTheBound) {
  const auto log = cameraLossLog();
  const RequirementResult pass = checked(*log, "  - {id: A, when: {fault: camera_dropout}, states: [MAP_FROZEN], within: 0.6}\n");
  EXPECT_EQ(pass.verdict, Verdict::kPass);
  EXPECT_EQ(pass.clause, "detection");
  EXPECT_EQ(pass.unit, "s");
  EXPECT_NEAR(pass.robustness, 0.6 - 0.45, 1e-9);
  ASSERT_EQ(pass.latencies.size(), 1u);  // the window's latency, for the campaign's distribution
  EXPECT_NEAR(pass.latencies[0], 0.45, 1e-9);
  EXPECT_EQ(pass.undetected, 0);
  const RequirementResult fail = checked(*log, "  - {id: B, when: {fault: camera_dropout}, states: [MAP_FROZEN], within: 0.4}\n");
  EXPECT_EQ(fail.verdict, Verdict::kFail);
  EXPECT_NEAR(fail.robustness, 0.4 - 0.45, 1e-9);
}

TEST(Requirements, ATargetListMatchesAnyOfItsTargets) {
  const auto log = cameraLossLog();  // camera_dropout on "all"
  EXPECT_EQ(checked(*log, "  - {id: A, when: {fault: camera_dropout, target: [front, rear]}, states: [MAP_FROZEN], within: 0.6}\n").verdict,
            Verdict::kNotExercised);
  EXPECT_EQ(checked(*log, "  - {id: B, when: {fault: camera_dropout, target: [front, all]}, states: [MAP_FROZEN], within: 0.6}\n").verdict,
            Verdict::kPass);
  EXPECT_EQ(checked(*log, "  - {id: C, when: {fault: camera_dropout, target: all}, states: [MAP_FROZEN], within: 0.6}\n").verdict, Verdict::kPass);
}

TEST(Requirements, AStateCountsOnlyWithTheConditionThatAnswersTheFault) {
  // MAP_FROZEN reported, but for policy_late: that does not answer a camera loss.
  const auto log = cameraLossLog("policy_late");
  const RequirementResult r = checked(*log, "  - {id: A, when: {fault: camera_dropout}, states: [MAP_FROZEN, BLIND], within: 0.6}\n");
  EXPECT_EQ(r.verdict, Verdict::kFail);
  EXPECT_NE(r.detail.find("never detected (by its trigger)"), std::string::npos) << r.detail;
  EXPECT_LT(r.robustness, 0.0);
  EXPECT_TRUE(r.latencies.empty());  // counted apart, never as a latency
  EXPECT_EQ(r.undetected, 1);
  EXPECT_LT(r.measured, 0.0);
  // Naming that condition as the trigger makes it count.
  EXPECT_EQ(checked(*log, "  - {id: B, when: {fault: camera_dropout}, states: [MAP_FROZEN], trigger: [policy_late], within: 0.6}\n").verdict,
            Verdict::kPass);
}

TEST(Requirements, SpeedIsTheTrunksMeasuredSpeedOverTheWholeWindow) {
  const auto log = cameraLossLog();
  // 0.25 m/s from 1.6 s; the 0.2 s average reaches it by 1.8 s.
  const RequirementResult pass = checked(*log, "  - {id: A, when: {fault: camera_dropout}, speed: {max: 0.3, within: 0.8, average: 0.2}}\n");
  EXPECT_EQ(pass.verdict, Verdict::kPass);
  EXPECT_EQ(pass.unit, "m/s");
  EXPECT_NEAR(pass.robustness, 0.05, 1e-9);
  // Judged from 0.5 s after the onset: the robot still at 0.5 m/s.
  const RequirementResult fail = checked(*log, "  - {id: B, when: {fault: camera_dropout}, speed: {max: 0.3, within: 0.5, average: 0.2}}\n");
  EXPECT_EQ(fail.verdict, Verdict::kFail);
  EXPECT_NEAR(fail.robustness, 0.3 - 0.5, 1e-9);
}

TEST(Requirements, RecoveryIsTheTimeLeftToNominalAfterTheFault) {
  const auto log = cameraLossLog();
  const RequirementResult pass = checked(*log, "  - {id: A, when: {fault: camera_dropout}, recovery: {within: 1.0}}\n");
  EXPECT_EQ(pass.verdict, Verdict::kPass);
  EXPECT_NEAR(pass.robustness, 1.0 - 0.4, 1e-9);
  const RequirementResult fail = checked(*log, "  - {id: B, when: {fault: camera_dropout}, recovery: {within: 0.3}}\n");
  EXPECT_EQ(fail.verdict, Verdict::kFail);
  EXPECT_NEAR(fail.robustness, 0.3 - 0.4, 1e-9);
  // SAFE_STOP latches: no recovery is owed.
  SyntheticLog l;
  l.fault("camera_dropout", "all", 1.0, 2.0);
  l.states(0.0, 1.5, "NOMINAL");
  l.states(1.5, 4.0, "SAFE_STOP", "perception_lost", {"perception_lost"});
  EXPECT_EQ(checked(*l.write(tmp("safe_stop.mcap"), 4.0), "  - {id: C, when: {fault: camera_dropout}, recovery: {within: 0.3}}\n").verdict,
            Verdict::kNotExercised);
}

TEST(Requirements, NoFallRobustnessIsTheLeastClearanceAboveTheThreshold) {
  const auto ok = cameraLossLog();
  const RequirementResult pass = checked(*ok, "  - {id: A, when: {fault: camera_dropout}, no_fall: true}\n");
  EXPECT_EQ(pass.verdict, Verdict::kPass);
  EXPECT_EQ(pass.unit, "m");
  EXPECT_NEAR(pass.robustness, 0.45 - 0.18, 1e-9);  // the default min_base_height
  SyntheticLog l;
  l.fault("push", "base", 1.0, 1.2);
  l.truth(0.0, 3.0, [](double) { return 0.0; }, [](double t) { return t < 1.5 ? 0.45 : 0.15; });
  const RequirementResult fail = checked(*l.write(tmp("fell.mcap"), 3.0, true, 1.5), "  - {id: B, when: {fault: push}, no_fall: true}\n");
  EXPECT_EQ(fail.verdict, Verdict::kFail);
  EXPECT_NEAR(fail.robustness, 0.15 - 0.18, 1e-9);
}

TEST(Requirements, AFalseAlarmInANominalLogFails) {
  SyntheticLog l;
  l.states(0.0, 0.7, "NOMINAL");
  l.states(0.7, 0.9, "NOMINAL", "", {"contact_implausible"});
  l.states(0.9, 3.0, "NOMINAL");
  const auto log = l.write(tmp("nominal.mcap"), 3.0);
  const RequirementResult fail = checked(*log, "  - {id: A, no_false_alarm: true}\n");
  EXPECT_EQ(fail.verdict, Verdict::kFail);
  EXPECT_NE(fail.detail.find("false alarm at 0.7 s: contact_implausible"), std::string::npos) << fail.detail;
  EXPECT_NEAR(fail.robustness, -0.2, 1e-9);  // four 50 ms reports
  const RequirementResult pass = checked(*log, "  - {id: B, no_false_alarm: {ignore: [contact_implausible]}}\n");
  EXPECT_EQ(pass.verdict, Verdict::kPass);
  EXPECT_NEAR(pass.robustness, 3.0, 1e-9);
  // In a faulted log only the time before the first onset is judged.
  const auto faulted = cameraLossLog();
  const RequirementResult before = checked(*faulted, "  - {id: C, no_false_alarm: {after: 0.5}}\n");
  EXPECT_EQ(before.verdict, Verdict::kPass);
  EXPECT_NEAR(before.robustness, 0.5, 1e-9);
}

TEST(Requirements, ATimingFaultExcusesOnlyItsOwnTasksBudget) {
  SyntheticLog l;
  l.fault("cpu_load", "perception", 1.0, 2.0);
  for (int i = 0; i < 30; ++i) {
    l.release("mpc", 0.1 * i, i >= 10 && i < 20 ? 12.0 : 8.0);  // the MPC slow while perception is loaded
    l.release("perception", 0.1 * i, i >= 10 && i < 20 ? 40.0 : 20.0);
  }
  const auto log = l.write(tmp("budget.mcap"), 3.0);
  const RequirementResult mpc = checked(*log, "  - {id: A, latency: {task: mpc, max_ms: 10}}\n");
  EXPECT_EQ(mpc.verdict, Verdict::kFail);
  EXPECT_NEAR(mpc.robustness, -2.0, 1e-6);
  const RequirementResult perception = checked(*log, "  - {id: B, latency: {task: perception, max_ms: 25}}\n");
  EXPECT_EQ(perception.verdict, Verdict::kPass);
  EXPECT_NEAR(perception.robustness, 5.0, 1e-6);
  EXPECT_NE(perception.detail.find("10 under a timing fault on perception not judged"), std::string::npos) << perception.detail;
}

TEST(Requirements, AStateAnswersAFaultOnlyWithTheConditionsThatDetectIt) {
  // Every fault type has a detector (fault_types.hpp): a state named for it is
  // judged on the reports whose trigger is one of them, and a requirement can
  // name others explicitly.
  for (const FaultTypeSpec& t : faultTypes()) {
    const std::vector<Requirement> r =
        requirements(std::string("  - {id: A, when: {fault: ") + t.type + "}, states: [MPC_FALLBACK], within: 1}\n");
    ASSERT_EQ(r.size(), 1u);
    ASSERT_FALSE(t.detected_by.empty()) << t.type << " has no detector";
    EXPECT_EQ(r[0].triggers, std::vector<std::string>(t.detected_by.begin(), t.detected_by.end())) << t.type;
  }
  const std::vector<Requirement> named =
      requirements("  - {id: A, when: {fault: friction_change}, states: [MPC_FALLBACK], trigger: [policy_late], within: 1}\n");
  EXPECT_EQ(named[0].triggers, std::vector<std::string>{"policy_late"});
}

TEST(Requirements, WhenParametersJudgeOnlyTheFaultsInTheirRange) {
  SyntheticLog l;
  l.scenario_text = syntheticScenario(R"(  - {type: mpc_overrun, start: 1, duration: 0.5, parameters: {latency_ms: 12}}
  - {type: mpc_overrun, start: 2, duration: 0.5, parameters: {latency_ms: 30}}
)");
  l.fault("mpc_overrun", "mpc", 1.0, 1.5, 0);
  l.fault("mpc_overrun", "mpc", 2.0, 2.5, 1);
  l.states(0.0, 2.02, "NOMINAL");  // the 12 ms overrun is never late: nothing to detect
  l.states(2.02, 2.6, "MPC_FALLBACK", "policy_late", {"policy_late"});
  l.states(2.6, 4.0, "NOMINAL");
  const auto log = l.write(tmp("parameters.mcap"), 4.0);
  const std::string req = "  - {id: A, when: {fault: mpc_overrun, parameters: {latency_ms: {above: 17.5}}}, states: [MPC_FALLBACK], within: 0.05}\n";
  const RequirementResult r = checked(*log, req);
  EXPECT_EQ(r.verdict, Verdict::kPass) << r.detail;
  EXPECT_NE(r.detail.find("1 fault window(s)"), std::string::npos) << r.detail;
  EXPECT_NEAR(r.robustness, 0.05 - 0.02, 1e-9);
  // Without the range, the 12 ms window is judged too, and never detected.
  EXPECT_EQ(checked(*log, "  - {id: B, when: {fault: mpc_overrun}, states: [MPC_FALLBACK], within: 0.05}\n").verdict, Verdict::kFail);
  EXPECT_EQ(checked(*log, "  - {id: C, when: {fault: mpc_overrun, parameters: {latency_ms: {min: 40}}}, states: [MPC_FALLBACK], within: 0.05}\n").detail,
            "no mpc_overrun fault with latency_ms ≥ 40 in the log");
  try {
    requirements("  - {id: D, when: {fault: mpc_skip, parameters: {latency_ms: {min: 1}}}, states: [MPC_FALLBACK], within: 0.05}\n");
    ADD_FAILURE() << "accepted a parameter the fault does not have";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("requirements[0].when.parameters.latency_ms: fault mpc_skip has no parameter latency_ms"), std::string::npos) << e.what();
  }
}

TEST(Requirements, AVectorParametersNormJudgesItsMagnitude) {
  SyntheticLog l;
  l.scenario_text = syntheticScenario(R"(  - {type: push, start: 1, duration: 0.3, parameters: {force: [-60, 50, 0]}}
  - {type: push, start: 2, duration: 0.3, parameters: {force: [-80, -90, 0]}}
)");
  l.fault("push", "base", 1.0, 1.3, 0);
  l.fault("push", "base", 2.0, 2.3, 1);
  l.states(0.0, 2.1, "NOMINAL");  // the 78 N push is never seen
  l.states(2.1, 2.4, "NOMINAL", "", {"pushed"});
  l.states(2.4, 4.0, "NOMINAL");
  const auto log = l.write(tmp("norm.mcap"), 4.0);
  // |force| of the second is 120.4 N: judged alone (-80 and -90 would each fail a min of 100 on an element).
  const RequirementResult r = checked(*log, "  - {id: A, when: {fault: push, parameters: {'|force|': {min: 100}}}, conditions: [pushed], within: 0.25}\n");
  EXPECT_EQ(r.verdict, Verdict::kPass) << r.detail;
  EXPECT_NE(r.detail.find("1 fault window(s)"), std::string::npos) << r.detail;
  EXPECT_EQ(checked(*log, "  - {id: B, when: {fault: push, parameters: {'|force|': {min: 130}}}, conditions: [pushed], within: 0.25}\n").detail,
            "no push fault with |force| ≥ 130 in the log");
}

TEST(Requirements, EndToEndTracesAnImageToTheFirstJointCommandOnIt) {
  SyntheticLog l;
  // Images every 50 ms, visible 6.5 ms after capture; perception at 50 ms
  // ticks fuses what is visible (not the image of its own instant), published
  // 19 ms later; the MPC's next 10 ms release solves on it, its policy 7.5 ms later.
  for (int k = 0; k < 6; ++k) {
    const double t = 0.05 * k;
    l.image(t, t + 0.0065);
    if (k > 0) {
      l.snapshot(t, t + 0.019, 1);
      l.policy(t, t + 0.02 + 0.0075);  // the release at t + 20 ms is the first after the snapshot is visible
    }
  }
  l.policy(-1, 0.0075);  // blind before the first update: uses no image
  l.commands(0.0, 0.3);
  const auto log = l.write(tmp("e2e.mcap"), 0.3);
  // The image of t = 0 is fused at 50 ms, solved on at 70 ms, commanded from 77.5 ms. The
  // images taken before that first perceptive solve (0 and 50 ms) are the warm-up: not judged.
  const RequirementResult fail = checked(*log, "  - {id: A, end_to_end: {max_ms: 50}}\n");
  EXPECT_EQ(fail.verdict, Verdict::kFail) << fail.detail;
  EXPECT_NEAR(fail.measured, 77.5, 1e-6);
  EXPECT_NEAR(fail.robustness, 50 - 77.5, 1e-6);
  EXPECT_NE(fail.detail.find("3 images to the joint command, worst 77.5 ms"), std::string::npos) << fail.detail;
  EXPECT_EQ(checked(*log, "  - {id: B, end_to_end: {max_ms: 80}}\n").verdict, Verdict::kPass);
  // Under a camera fault the chain is the fault's reaction requirement's.
  SyntheticLog f = l;
  f.fault("camera_dropout", "all", 0.0, 0.3);
  EXPECT_EQ(checked(*f.write(tmp("e2e_fault.mcap"), 0.3), "  - {id: C, end_to_end: {max_ms: 50}}\n").verdict, Verdict::kNotExercised);
}
