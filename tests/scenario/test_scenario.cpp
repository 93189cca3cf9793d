// Scenario validation: good files parse to what they say; bad ones are
// rejected with the file, line and key named.
#include <gtest/gtest.h>

#include <set>

#include "engine/scenario/scenario.hpp"

using namespace terrace;

namespace {

const std::string kGood = R"(name: t
robot: robots/quadruped.urdf
duration: 2.5
seed: 7
terrain:
  features:
    - {type: plane, height: 0.0}
    - {type: ramp, origin: [1, 0, 0], slope_deg: 15}
commands:
  - {t: 0.0, base_height: 0.45}
  - {t: 1.0, base_height: 0.5}
faults:
  - {type: push, start: 1.0, duration: 0.2, parameters: {force: [0, 100, 0]}}
)";

std::string errorOf(const std::string& text) {
  try {
    parseScenario("dir/s.yaml", text);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

}  // namespace

TEST(Scenario, ParsesWhatTheFileSays) {
  const Scenario s = parseScenario("dir/s.yaml", kGood);
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.robot, "dir/robots/quadruped.urdf");
  EXPECT_EQ(s.duration, 2500 * kMillisecond);
  EXPECT_EQ(s.seed, 7u);
  ASSERT_EQ(s.terrain.features.size(), 2u);
  EXPECT_EQ(s.terrain.features[1].type, TerrainFeature::Type::Ramp);
  EXPECT_DOUBLE_EQ(s.terrain.features[1].slope_deg, 15.0);
  ASSERT_EQ(s.commands.size(), 2u);
  EXPECT_EQ(s.commands[1].t, kSecond);
  ASSERT_EQ(s.faults.size(), 1u);
  EXPECT_DOUBLE_EQ(s.faults[0].param("force", 1), 100.0);
  EXPECT_EQ(s.faults[0].duration, 200 * kMillisecond);
}

TEST(Scenario, UnknownKeyNamesFileLineAndKey) {
  EXPECT_EQ(errorOf(replaced("seed: 7", "seed: 7\nsped: 3")), "dir/s.yaml:5: sped: unknown key");
  EXPECT_EQ(errorOf(replaced("{type: plane, height: 0.0}", "{type: plane, hieght: 0.0}")),
            "dir/s.yaml:7: terrain.features[0].hieght: unknown key");
}

TEST(Scenario, WrongTypeAndRangeAreRejected) {
  EXPECT_NE(errorOf(replaced("duration: 2.5", "duration: long")).find("dir/s.yaml:3: duration: expected a number"), std::string::npos);
  EXPECT_NE(errorOf(replaced("base_height: 0.45", "base_height: 3")).find("commands[0].base_height: value 3 out of range"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced("slope_deg: 15", "slope_deg: [1]")).find("slope_deg: expected a number"), std::string::npos);
  EXPECT_NE(errorOf(replaced("{t: 1.0,", "{t: 0.0,")).find("command times must increase"), std::string::npos);
  EXPECT_NE(errorOf(replaced("type: push", "type: meteor")).find("faults[0].type: unknown fault type 'meteor'"), std::string::npos);
}

TEST(Scenario, MissingRequiredAndSyntaxErrors) {
  EXPECT_NE(errorOf(replaced("robot: robots/quadruped.urdf\n", "")).find("robot: required key is missing"), std::string::npos);
  EXPECT_NE(errorOf("name: [unclosed").find("dir/s.yaml:1: YAML syntax error"), std::string::npos);
  EXPECT_NE(errorOf("").find("empty scenario file"), std::string::npos);
  EXPECT_NE(errorOf("- a\n- b\n").find("expected a mapping"), std::string::npos);
}

TEST(Scenario, MissingFileIsAnError) {
  try {
    loadScenario("/nonexistent/x.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.yaml: cannot open scenario file");
  }
}

TEST(Scenario, PerceptionSectionParsesAndRejectsBadCameras) {
  const std::string cams = "perception:\n  max_step_height: 0.12\n  map_every: 2\n  cameras:\n"
                           "    - {name: front, position: [0.3, 0, 0.05], rpy_deg: [0, 35, 0], width: 80}\n"
                           "    - {name: rear, rpy_deg: [0, 35, 180], dropout: 0.02}\n";
  const Scenario s = parseScenario("dir/s.yaml", kGood + cams);
  ASSERT_TRUE(s.perception.enabled);
  ASSERT_EQ(s.perception.cameras.size(), 2u);
  EXPECT_EQ(s.perception.cameras[0].width, 80);
  EXPECT_EQ(s.perception.cameras[1].rpy_deg[2], 180);
  EXPECT_EQ(s.perception.cameras[1].dropout, 0.02);
  EXPECT_EQ(s.perception.max_step_height, 0.12);
  EXPECT_EQ(s.perception.max_slope_deg, 30.0);  // the seed's default
  EXPECT_EQ(s.perception.map_every, 2);
  EXPECT_FALSE(parseScenario("dir/s.yaml", kGood).perception.enabled);

  EXPECT_EQ(errorOf(kGood + "perception:\n  cameras: []\n"),
            "dir/s.yaml:15: perception.cameras: expected a list of at least one camera");
  EXPECT_EQ(errorOf(kGood + "perception:\n  cameras:\n    - {name: a}\n    - {name: a}\n"),
            "dir/s.yaml:17: perception.cameras[1].name: duplicate camera name");
  EXPECT_EQ(errorOf(kGood + "perception:\n  cameras:\n    - {name: Front}\n"),
            "dir/s.yaml:16: perception.cameras[0].name: expected lower-case letters, digits and '_' (it names a topic)");
  EXPECT_EQ(errorOf(kGood + "perception:\n  cameras:\n    - {name: a, near: 2, far: 1}\n"),
            "dir/s.yaml:16: perception.cameras[0].far: must be greater than near");
  EXPECT_EQ(errorOf(kGood + "perception:\n  cameras:\n    - {name: a, fov: 3}\n"),
            "dir/s.yaml:16: perception.cameras[0].fov: unknown key");
}

TEST(Scenario, GroundTruthStateSourceRaisesTheGroundTruthRate) {
  const std::string mpc = "controller: {type: mpc, state_source: ground_truth}\n";
  EXPECT_EQ(parseScenario("dir/s.yaml", kGood + mpc).ground_truth_rate_hz, 400.0);
  EXPECT_EQ(errorOf(kGood + mpc + "recording: {ground_truth_rate_hz: 100}\n"),
            "dir/s.yaml:15: recording.ground_truth_rate_hz: controller.state_source ground_truth needs at least the "
            "estimator's rate (400 Hz)");
  EXPECT_EQ(errorOf(kGood + "controller: {type: mpc, state_source: oracle}\n"),
            "dir/s.yaml:14: controller.state_source: expected estimate or ground_truth, found 'oracle'");
  EXPECT_EQ(errorOf(kGood + "controller: {type: mpc, touch_down: sometimes}\n"),
            "dir/s.yaml:14: controller.touch_down: expected scheduled or measured, found 'sometimes'");
}

// --- criteria, variations, overrides (campaigns) -----------------------------

namespace {

std::string errorOf(const std::string& text, const LoadOptions& lo) {
  try {
    parseScenario("dir/s.yaml", text, lo);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Scenario, CriteriaParseWithDefaultsAndNoFallAlwaysFirst) {
  const Scenario s = parseScenario("dir/s.yaml", kGood + R"(criteria:
  - {type: goal, x_min: 4.0, max_time: 2.0}
  - {type: max_velocity_error, name: recovered, from: 1.5, limit: 0.05}
  - {type: max_base_height_error, limit: 0.02}
  - {type: no_trunk_contact, max_count: 2}
)");
  ASSERT_EQ(s.criteria.size(), 5u);
  EXPECT_EQ(s.criteria[0].type, "no_fall");
  EXPECT_EQ(s.criteria[1].type, "goal");
  EXPECT_EQ(s.criteria[1].limit, 2.0);
  EXPECT_EQ(s.criteria[1].x_min, 4.0);
  EXPECT_EQ(s.criteria[2].name, "recovered");
  EXPECT_EQ(s.criteria[2].from, fromSeconds(1.5));
  EXPECT_EQ(s.criteria[2].settle, 2.0);
  EXPECT_EQ(s.criteria[2].average, s.controller.gait_cycle);  // gait-averaged by default
  EXPECT_EQ(s.criteria[3].settle, s.controller.stand_up_duration);
  EXPECT_EQ(s.criteria[3].average, 0.0);
  EXPECT_EQ(s.criteria[4].limit, 2.0);
  // Without a criteria section: not falling is the only criterion.
  const Scenario plain = parseScenario("dir/s.yaml", kGood);
  ASSERT_EQ(plain.criteria.size(), 1u);
  EXPECT_EQ(plain.criteria[0].type, "no_fall");
}

TEST(Scenario, BadCriteriaNameFileLineAndKey) {
  const std::string head = kGood + "criteria:\n";  // kGood has 13 lines
  EXPECT_NE(errorOf(head + "  - {type: fastest}\n").find("dir/s.yaml:15: criteria[0].type: unknown criterion type 'fastest'"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "  - {type: max_velocity_rms_error}\n").find("dir/s.yaml:15: criteria[0].limit: required key is missing"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "  - {type: no_fall, limit: 3}\n").find("criteria[0].limit: unknown key"), std::string::npos);
  EXPECT_NE(errorOf(head + "  - {type: goal, max_time: 3}\n").find("a goal needs a region"), std::string::npos);
  EXPECT_NE(errorOf(head + "  - {type: goal, polygon: [[0, 0], [1, 0]]}\n").find("at least 3"), std::string::npos);
  EXPECT_NE(errorOf(head + "  - {type: no_trunk_contact}\n  - {type: no_trunk_contact}\n").find("dir/s.yaml:16: criteria[1].name: duplicate"),
            std::string::npos);
}

namespace {
const std::string kVaried = kGood + R"(variations:
  - {key: 'terrain.features[1].slope_deg', uniform: [10, 20]}
  - key: commands[1].base_height
    choice: [0.45, 0.5, 0.55]
)";
}  // namespace

TEST(Scenario, VariationsAreDrawnFromTheSeedAndWrittenIntoTheScenario) {
  LoadOptions a;
  a.seed = 3;
  const Scenario s = parseScenario("dir/s.yaml", kVaried, a);
  ASSERT_EQ(s.variations.size(), 2u);
  EXPECT_EQ(s.variations[0].key, "terrain.features[1].slope_deg");
  const double slope = std::stod(s.variations[0].value);
  EXPECT_GE(slope, 10.0);
  EXPECT_LT(slope, 20.0);
  EXPECT_EQ(s.terrain.features[1].slope_deg, slope);  // the drawn value is the one the run uses, bit for bit
  EXPECT_EQ(s.commands[1].base_height, std::stod(s.variations[1].value));
  EXPECT_EQ(s.text, kVaried);  // the stored text is the file: the seed redraws the same values
  // The same seed draws the same values; other seeds draw others.
  EXPECT_EQ(parseScenario("dir/s.yaml", kVaried, a).variations[0].value, s.variations[0].value);
  std::set<std::string> slopes;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    LoadOptions o;
    o.seed = seed;
    slopes.insert(parseScenario("dir/s.yaml", kVaried, o).variations[0].value);
  }
  EXPECT_EQ(slopes.size(), 8u);
  // Without a seed override, the file's seed (7) draws.
  LoadOptions seven;
  seven.seed = 7;
  EXPECT_EQ(parseScenario("dir/s.yaml", kVaried).variations[0].value, parseScenario("dir/s.yaml", kVaried, seven).variations[0].value);
}

TEST(Scenario, OneVariationCanBePinnedByAnOverride) {
  LoadOptions o;
  o.seed = 3;
  o.overrides = {{"variations[0]", "{key: 'terrain.features[1].slope_deg', choice: [12.5]}", false, "", 0}};
  const Scenario pinned = parseScenario("dir/s.yaml", kVaried, o);
  EXPECT_EQ(pinned.terrain.features[1].slope_deg, 12.5);
  // Its draw is still taken, so the next variation draws what it drew before.
  LoadOptions plain;
  plain.seed = 3;
  EXPECT_EQ(pinned.variations[1].value, parseScenario("dir/s.yaml", kVaried, plain).variations[1].value);
  LoadOptions whole;
  whole.overrides = {{"variations", "[]", false, "", 0}};
  try {
    parseScenario("dir/s.yaml", kVaried, whole);
    ADD_FAILURE() << "the whole variations list was overridden";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("'variations' cannot be overridden (one entry can: variations[i]={key: K, choice: [V]})"), std::string::npos)
        << e.what();
  }
}

TEST(Scenario, BadVariationsNameFileLineAndKey) {
  const std::string head = kGood + "variations:\n";
  // A range the parser rejects at one end fails on every seed, naming the variation's line.
  EXPECT_NE(errorOf(head + "  - {key: 'commands[1].base_height', uniform: [0.4, 0.9]}\n")
                .find("dir/s.yaml:15: variations[0].key: commands[1].base_height = 0.9: value 0.9 out of range [0.2, 0.7]"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "  - {key: 'commands[5].vx', uniform: [0, 1]}\n").find("dir/s.yaml:15: variations[0].key: 'commands' has no element [5]"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "  - {key: controller.kpp, uniform: [0, 1]}\n").find("dir/s.yaml:15: variations[0].key: controller.kpp = 0: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "  - {key: controller.type, choice: [stand, walk]}\n").find("controller.type = walk: unknown controller 'walk'"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "  - {key: 'a..b', uniform: [0, 1]}\n").find("malformed key"), std::string::npos);
  EXPECT_NE(errorOf(head + "  - {key: seed, uniform: [0, 1]}\n").find("'seed' cannot vary"), std::string::npos);
  EXPECT_NE(errorOf(head + "  - {key: duration, uniform: [2, 1]}\n").find("lo <= hi"), std::string::npos);
  EXPECT_NE(errorOf(head + "  - {key: duration, uniform: [1, 2], choice: [1]}\n").find("exactly one of"), std::string::npos);
}

// --- fault plans drawn per run, intermittent and overlapping faults --------

namespace {
const std::string kDrawn = kGood + R"(  - type: imu_bias
    target: {choice: [gyro, accel]}
    start: {uniform: [0.5, 1.5]}
    duration: {log_uniform: [0.1, 0.4]}
    parameters: {bias: [0, 0, {uniform: [-0.2, 0.2]}]}
)";
Scenario drawnWith(const std::string& text, std::uint64_t seed) {
  LoadOptions o;
  o.seed = seed;
  return parseScenario("dir/s.yaml", text, o);
}
}  // namespace

TEST(Scenario, FaultFieldsAreDrawnFromTheSeedInDocumentOrder) {
  const Scenario s = drawnWith(kDrawn, 11);
  ASSERT_EQ(s.faults.size(), 2u);
  ASSERT_EQ(s.variations.size(), 4u);  // target, start, duration, bias[2]: in the order written
  EXPECT_EQ(s.variations[0].key, "faults[1].target");
  EXPECT_EQ(s.variations[1].key, "faults[1].start");
  EXPECT_EQ(s.variations[2].key, "faults[1].duration");
  EXPECT_EQ(s.variations[3].key, "faults[1].parameters.bias[2]");
  const FaultSpec& f = s.faults[1];
  EXPECT_EQ(f.target, s.variations[0].value);
  EXPECT_EQ(f.start, fromSeconds(std::stod(s.variations[1].value)));  // the run uses the value recorded
  EXPECT_GE(toSeconds(f.start), 0.5);
  EXPECT_LT(toSeconds(f.start), 1.5);
  EXPECT_GE(toSeconds(f.duration), 0.1 - 1e-9);
  EXPECT_LE(toSeconds(f.duration), 0.4 + 1e-9);
  EXPECT_EQ(f.param("bias", 2), std::stod(s.variations[3].value));
  EXPECT_EQ(f.param("bias", 0), 0.0);
  EXPECT_EQ(s.text, kDrawn);  // stored undrawn: the seed draws the same plan on replay
  // The same seed draws the same plan; two seeds draw different onsets.
  const Scenario again = drawnWith(kDrawn, 11);
  EXPECT_EQ(again.faults[1].start, f.start);
  EXPECT_EQ(again.faults[1].param("bias", 2), f.param("bias", 2));
  std::set<Time> onsets;
  std::set<std::string> targets;
  for (std::uint64_t seed = 101; seed <= 110; ++seed) {
    const Scenario d = drawnWith(kDrawn, seed);
    onsets.insert(d.faults[1].start);
    targets.insert(d.faults[1].target);
  }
  EXPECT_EQ(onsets.size(), 10u);
  EXPECT_EQ(targets, (std::set<std::string>{"gyro", "accel"}));
}

TEST(Scenario, DrawnFaultFieldsFollowTheVariationsOnOneStream) {
  // The `variations:` list draws first, so adding a fault distribution leaves its values as they were.
  const std::string varied = kVaried;
  const std::string both = kDrawn + varied.substr(kGood.size());
  const Scenario a = drawnWith(varied, 5), b = drawnWith(both, 5);
  ASSERT_EQ(b.variations.size(), 6u);
  EXPECT_EQ(b.variations[0].value, a.variations[0].value);
  EXPECT_EQ(b.variations[1].value, a.variations[1].value);
  EXPECT_EQ(b.variations[2].key, "faults[1].target");
  EXPECT_TRUE(b.variation_specs.size() == 2u);  // the scenario's own list, not the fault plan's
}

TEST(Scenario, RepeatMakesOneFaultPerWindow) {
  const Scenario s = parseScenario("dir/s.yaml", kGood + "  - {type: mpc_skip, start: 0.5, duration: 0.1, repeat: {every: 0.4, count: 3}}\n");
  ASSERT_EQ(s.faults.size(), 4u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(s.faults[1 + k].type, "mpc_skip");
    EXPECT_EQ(s.faults[1 + k].start, fromSeconds(0.5) + k * fromSeconds(0.4));
    EXPECT_EQ(s.faults[1 + k].duration, fromSeconds(0.1));
  }
}

TEST(Scenario, OverlappingStartsFollowTheEarlierFault) {
  const std::string text = kGood + "  - {type: mpc_skip, start: {overlap: 0.25, with: 0}, duration: 0.1}\n";
  const Scenario s = parseScenario("dir/s.yaml", text);
  // faults[0] is the push at 1.0 s for 0.2 s: a quarter of its window still ahead.
  EXPECT_EQ(s.faults[1].start, fromSeconds(1.15));
  EXPECT_EQ(parseScenario("dir/s.yaml", kGood + "  - {type: mpc_skip, start: {overlap: 0.25, with: -1}, duration: 0.1}\n").faults[1].start,
            fromSeconds(1.15));  // counted back: the fault before
  const Scenario d = drawnWith(kGood + "  - {type: mpc_skip, start: {overlap: {uniform: [0, 1]}, with: 0}, duration: 0.1}\n", 3);
  ASSERT_EQ(d.variations.size(), 2u);
  EXPECT_EQ(d.variations[0].key, "faults[1].start.overlap");
  EXPECT_EQ(d.variations[1].key, "faults[1].start");
  EXPECT_GE(d.faults[1].start, fromSeconds(1.0));
  EXPECT_LE(d.faults[1].start, fromSeconds(1.2));
  EXPECT_EQ(d.faults[1].start, fromSeconds(1.0 + (1.0 - std::stod(d.variations[0].value)) * 0.2));
}

TEST(Scenario, BadFaultDistributionsNameFileLineAndKey) {
  const auto fault = [](const std::string& line) { return errorOf(kGood + "  - " + line + "\n"); };
  EXPECT_NE(fault("{type: mpc_skip, start: {uniform: [3, 1]}, duration: 0.1}").find("dir/s.yaml:14: faults[1].start.uniform: expected [lo, hi] with lo <= hi, found [3, 1]"),
            std::string::npos);
  EXPECT_NE(fault("{type: mpc_skip, start: {log_uniform: [0, 1]}, duration: 0.1}").find("log-uniform range must be positive"), std::string::npos);
  EXPECT_NE(fault("{type: {choice: [mpc_skip, push]}, start: 1, duration: 0.1}").find("dir/s.yaml:14: faults[1].type: cannot be drawn"),
            std::string::npos);
  EXPECT_NE(fault("{type: imu_bias, target: {uniform: [0, 1]}, start: 1, duration: 0.1}").find("faults[1].target: a target is drawn with choice"),
            std::string::npos);
  // Every value a distribution can take must be valid, whichever the seed draws.
  EXPECT_NE(fault("{type: mpc_overrun, start: 1, duration: 0.1, parameters: {latency_ms: {uniform: [10, 9000]}}}")
                .find("dir/s.yaml:14: faults[1].parameters.latency_ms: value 9000 of {uniform: [10, 9000]}: value 9000 out of range [0, 5000]"),
            std::string::npos);
  EXPECT_NE(fault("{type: imu_bias, target: {choice: [gyro, wheel]}, start: 1, duration: 0.1}")
                .find("faults[1].target: value wheel of {choice}: fault imu_bias cannot target 'wheel'"),
            std::string::npos);
  EXPECT_NE(fault("{type: mpc_skip, start: 1, duration: 0.1, repeat: {every: 0.05, count: 3}}")
                .find("dir/s.yaml:14: faults[1].repeat.every: the fault repeats before it ends (every 0.05 s, duration 0.1 s)"),
            std::string::npos);
  EXPECT_NE(fault("{type: mpc_skip, start: 1, duration: {uniform: [0.1, 0.6]}, repeat: {every: 0.5, count: 3}}")
                .find("faults[1].duration: value 0.6 of {uniform: [0.1, 0.6]}: faults[1].repeat.every: the fault repeats before it ends"),
            std::string::npos);
  EXPECT_NE(fault("{type: mpc_skip, start: 1, duration: 0.1, repeat: {every: {uniform: [1, 2]}, count: 3}}").find("faults[1].repeat.every: cannot be drawn"),
            std::string::npos);
  EXPECT_NE(fault("{type: mpc_skip, start: 1, duration: 0.1, repeat: {every: 1, count: 2.5}}").find("whole number"), std::string::npos);
  EXPECT_NE(fault("{type: mpc_skip, start: {overlap: 0.5, with: 1}, duration: 0.1}").find("faults[1].start.with: value 1 out of range [-1, 0]"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kGood).replace(kGood.find("start: 1.0"), 10, "start: {overlap: 1, with: 0}")).find("the first fault has no earlier fault"),
            std::string::npos);
  // A distribution a campaign's fault plan wrote is named at the campaign's line.
  LoadOptions o;
  o.overrides = {{"faults", "[{type: mpc_skip, start: {uniform: [2, 1]}, duration: 0.1}]", true, "c.yaml", 9}};
  try {
    parseScenario("dir/s.yaml", kGood, o);
    ADD_FAILURE() << "accepted a range with lo > hi";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("c.yaml:9: faults[1].start.uniform: expected [lo, hi]"), std::string::npos) << e.what();
  }
}

TEST(Scenario, OverridesSetKeysAppendFaultsAndNameTheirOrigin) {
  LoadOptions o;
  o.overrides = {{"controller.kp", "25", false, "", 0},
                 {"commands[1].vx", "0.3", false, "", 0},
                 {"faults", "[{type: push, start: 2.0, duration: 0.1, parameters: {force: [10, 0, 0]}}]", true, "", 0}};
  const Scenario s = parseScenario("dir/s.yaml", kGood, o);
  EXPECT_EQ(s.controller.kp, 25.0);
  EXPECT_EQ(s.commands[1].vx, 0.3);
  ASSERT_EQ(s.faults.size(), 2u);
  EXPECT_EQ(s.faults[1].param("force", 0), 10.0);
  // The stored text is the overridden document: it parses to the same scenario without the overrides.
  const Scenario again = parseScenario("dir/s.yaml", s.text);
  EXPECT_EQ(again.controller.kp, 25.0);
  EXPECT_EQ(again.faults.size(), 2u);
  // Errors in what an override wrote name where the override came from.
  LoadOptions bad;
  bad.overrides = {{"controller.kp", "-3", false, "camp.yaml", 12}};
  EXPECT_NE(errorOf(kGood, bad).find("camp.yaml:12: controller.kp: value -3 out of range"), std::string::npos) << errorOf(kGood, bad);
  bad.overrides = {{"controller.kpp", "3", false, "camp.yaml", 4}};
  EXPECT_NE(errorOf(kGood, bad).find("camp.yaml:4: controller.kpp: unknown key"), std::string::npos) << errorOf(kGood, bad);
  bad.overrides = {{"commands[9].vx", "3", false, "", 0}};
  EXPECT_NE(errorOf(kGood, bad).find("'commands' has no element [9]"), std::string::npos);
  bad.overrides = {{"seed", "3", false, "", 0}};
  EXPECT_NE(errorOf(kGood, bad).find("'seed' cannot be overridden"), std::string::npos);
  bad.overrides = {{"faults", "{type: push}", true, "", 0}};
  EXPECT_NE(errorOf(kGood, bad).find("expected a list to append"), std::string::npos);
  bad.overrides = {{"controller.kp", "[1, 2", false, "", 0}};
  EXPECT_NE(errorOf(kGood, bad).find("YAML syntax error"), std::string::npos);
}

TEST(Scenario, BehaviourIgnoresCriteriaAndDescriptionOnly) {
  const std::string judged = kGood + "description: other words\ncriteria:\n  - {type: no_trunk_contact}\n";
  EXPECT_EQ(behaviourOfScenario(kGood), behaviourOfScenario(judged));
  EXPECT_NE(behaviourOfScenario(kGood), behaviourOfScenario(replaced("seed: 7", "seed: 8")));
  EXPECT_NE(behaviourOfScenario(kGood), behaviourOfScenario(replaced("base_height: 0.5", "base_height: 0.51")));
}

TEST(Scenario, KeyPaths) {
  const auto k = splitKeyPath("terrain.features[1].size[2]");
  ASSERT_EQ(k.size(), 5u);
  EXPECT_EQ(k[0].name, "terrain");
  EXPECT_EQ(k[2].index, 1);
  EXPECT_EQ(k[4].index, 2);
  for (const char* bad : {"", ".a", "a.", "a..b", "[1]", "a[x]", "a[]", "a b", "a[1"}) EXPECT_TRUE(splitKeyPath(bad).empty()) << bad;
}

TEST(Scenario, TimingLatenciesArePlainRangesOrQuantilesWithPhases) {
  const Scenario d = parseScenario("dir/s.yaml", kGood);
  EXPECT_EQ(d.timing.mpc.latency.min(), 5 * kMillisecond);  // the seed's measured ranges
  EXPECT_EQ(d.timing.mpc.latency.max(), 10 * kMillisecond);
  EXPECT_DOUBLE_EQ(d.timing.perception.phase_ms, 8.0);
  const Scenario s = parseScenario("dir/s.yaml", kGood + R"(timing:
  mpc: {rate_hz: 50, phase_ms: 3, latency_ms: 12}
  perception: {latency_ms: [10, 30]}
  controller: {latency_quantiles_ms: [[0, 0.5], [0.9, 1], [1, 4]]}
)");
  EXPECT_DOUBLE_EQ(s.timing.mpc.rate_hz, 50.0);
  EXPECT_DOUBLE_EQ(s.timing.mpc.phase_ms, 3.0);
  EXPECT_TRUE(s.timing.mpc.latency.isConstant());
  EXPECT_EQ(s.timing.mpc.latency.max(), 12 * kMillisecond);
  EXPECT_EQ(s.timing.perception.latency.min(), 10 * kMillisecond);
  EXPECT_EQ(s.timing.perception.latency.max(), 30 * kMillisecond);
  EXPECT_DOUBLE_EQ(s.timing.perception.phase_ms, 8.0);  // kept where not given
  EXPECT_EQ(s.timing.controller.latency.at(0.9), kMillisecond);
  EXPECT_EQ(s.timing.controller.latency.max(), 4 * kMillisecond);
  const auto bad = [](const std::string& timing) { return errorOf(kGood + "timing:\n" + timing); };
  EXPECT_NE(bad("  mpc: {phase_ms: 10}\n").find("timing.mpc.phase_ms: the phase must be shorter than the period"), std::string::npos);
  EXPECT_NE(bad("  mpc: {latency_ms: [8, 5]}\n").find("timing.mpc.latency_ms: expected [lo, hi] with lo <= hi"), std::string::npos);
  EXPECT_NE(bad("  mpc: {latency_ms: [1, 2, 3]}\n").find("expected a number or [lo, hi]"), std::string::npos);
  EXPECT_NE(bad("  mpc: {latency_ms: 5, latency_quantiles_ms: [[0, 5], [1, 6]]}\n").find("not both"), std::string::npos);
  EXPECT_NE(bad("  mpc: {latency_quantiles_ms: [[0, 5], [1, 4]]}\n").find("timing.mpc.latency_quantiles_ms: latency quantile 2 of 2: latencies must not fall"),
            std::string::npos);
  EXPECT_NE(bad("  mpc: {latency_quantiles_ms: [[0.2, 5], [1, 6]]}\n").find("first quantile's p must be 0"), std::string::npos);
}

TEST(Scenario, ATimingFileGivesLatenciesTheScenarioCanOverride) {
  const std::string file = R"(calibrated_from: [{log: a.mcap}]
scale: 1.8
tasks:
  mpc: {samples: 100, latency_quantiles_ms: [[0, 2], [0.5, 3], [1, 9]]}
  perception: {samples: 20, latency_quantiles_ms: [[0, 4], [1, 8]]}
)";
  LoadOptions lo;
  lo.timing_file_text = file;
  const Scenario s = parseScenario("dir/s.yaml", kGood + "timing:\n  file: timing.yaml\n  perception: {latency_ms: 20}\n", lo);
  EXPECT_EQ(s.timing.file, "dir/timing.yaml");
  EXPECT_EQ(s.timing.file_text, file);
  EXPECT_EQ(s.timing.mpc.latency.at(0.5), 3 * kMillisecond);
  EXPECT_EQ(s.timing.mpc.latency.max(), 9 * kMillisecond);
  EXPECT_EQ(s.timing.perception.latency.max(), 20 * kMillisecond);  // the scenario's own entry wins
  EXPECT_EQ(s.timing.controller.latency.max(), 2 * kMillisecond);   // untouched: the default
  lo.timing_file_text = "tasks:\n  gpu: {latency_ms: 3}\n";
  EXPECT_NE(errorOf(kGood + "timing: {file: t.yaml}\n", lo).find("dir/t.yaml:2: tasks.gpu: unknown task"), std::string::npos);
  lo.timing_file_text = "tasks:\n  mpc: {latency_quantiles_ms: [[0, 3], [1, 2]]}\n";
  EXPECT_NE(errorOf(kGood + "timing: {file: t.yaml}\n", lo).find("dir/t.yaml:2: tasks.mpc.latency_quantiles_ms"), std::string::npos);
  EXPECT_NE(errorOf(kGood + "timing: {file: missing.yaml}\n").find("timing.file: cannot open dir/missing.yaml"), std::string::npos);
}
