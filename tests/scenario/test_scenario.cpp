// Scenario validation: good files parse to what they say; bad ones are
// rejected with the file, line and key named.
#include <gtest/gtest.h>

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
  EXPECT_DOUBLE_EQ(s.faults[0].force[1], 100.0);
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
}
