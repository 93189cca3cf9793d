// Pass/fail criteria: each type on samples whose answer is known, a snapshot
// of their state, and closed-loop runs where they must fail (a limp robot's
// thighs and knees on the ground, a goal out of reach).
#include <gtest/gtest.h>

#include "engine/core/archive.hpp"
#include "engine/harness/criteria.hpp"
#include "engine/harness/simulation.hpp"
#include "engine/robot/robot_model.hpp"

using namespace terrace;

namespace {

const std::string kBase = R"(name: c
robot: robots/quadruped.urdf
duration: 10.0
terrain:
  features: [{type: plane}]
controller: {type: mpc, gait_cycle: 0.8}
)";

Scenario withCriteria(const std::string& criteria,
                      const std::string& commands = "[{t: 0.0, base_height: 0.48}, {t: 4.0, base_height: 0.48, vx: 0.5}]") {
  return parseScenario(std::string(TERRACE_SOURCE_DIR) + "/scenarios/c.yaml",
                       kBase + "commands: " + commands + "\ncriteria:\n" + criteria);
}

// 100 Hz samples from t0 to t1 with the signal f(t) filling a sample.
void feed(CriteriaMonitor& m, const Scenario& s, double t0, double t1, const std::function<void(CriteriaSample&)>& f) {
  for (Time t = fromSeconds(t0); t < fromSeconds(t1); t += 10 * kMillisecond) {
    CriteriaSample x;
    x.t = t;
    for (const CommandPoint& c : s.commands)
      if (c.t <= t) x.command = &c;
    x.height_above_terrain = 0.48;
    f(x);
    m.sample(x);
  }
}

const CriterionResult& named(const std::vector<CriterionResult>& rs, const std::string& name) {
  for (const CriterionResult& r : rs)
    if (r.name == name) return r;
  throw std::runtime_error("no criterion " + name);
}

}  // namespace

TEST(Criteria, EveryTypeTheParserKnowsHasAnImplementation) {
  for (const CriterionType& t : kCriterionTypes) {
    std::string entry = std::string("  - {type: ") + t.type;
    if (t.limit_required) entry += ", limit: 1";
    if (std::string(t.type) == "goal") entry += ", x_min: 1";
    const Scenario s = withCriteria(entry + "}\n");
    CriteriaMonitor m(s, {});
    EXPECT_EQ(m.evaluate({}, s.duration).size(), s.criteria.size()) << t.type;
  }
}

TEST(Criteria, GoalInBoundsOrPolygonBeforeMaxTime) {
  const Scenario s = withCriteria(R"(  - {type: goal, name: far, x_min: 2.0, max_time: 8.0}
  - {type: goal, name: late, x_min: 2.0, max_time: 5.0}
  - {type: goal, name: box, polygon: [[1, -1], [3, -1], [3, 1], [1, 1]]}
  - {type: goal, name: never, y_min: 5.0}
)");
  CriteriaMonitor m(s, {});
  feed(m, s, 0, 10, [](CriteriaSample& x) { x.x = 0.3 * toSeconds(x.t); });  // x = 2 at t = 6.67 s
  const auto rs = m.evaluate({}, s.duration);
  EXPECT_TRUE(named(rs, "far").passed);
  EXPECT_NEAR(*named(rs, "far").value, 6.67, 0.011);
  EXPECT_FALSE(named(rs, "late").passed);
  EXPECT_TRUE(named(rs, "box").passed);
  EXPECT_NEAR(*named(rs, "box").value, 3.34, 0.011);
  EXPECT_FALSE(named(rs, "never").passed);
  EXPECT_FALSE(named(rs, "never").value.has_value());
  EXPECT_NE(named(rs, "never").detail.find("closest 5.000 m"), std::string::npos) << named(rs, "never").detail;
  // A run that ends before max_time cannot judge an unreached goal.
  CriteriaMonitor shortened(s, {});
  feed(shortened, s, 0, 3, [](CriteriaSample& x) { x.x = 0.0; });
  const auto early = shortened.evaluate({}, fromSeconds(3.0));
  const CriterionResult& far = named(early, "far");
  EXPECT_TRUE(far.passed);
  EXPECT_FALSE(far.judged);
}

TEST(Criteria, TrackingErrorsSettleAverageAndWindow) {
  const Scenario s = withCriteria(R"(  - {type: max_velocity_error, name: averaged, limit: 0.05}
  - {type: max_velocity_error, name: instant, limit: 0.05, average: 0}
  - {type: max_velocity_rms_error, name: rms, limit: 0.15}
  - {type: max_yaw_rate_error, name: yaw, limit: 0.1, from: 7.0}
  - {type: max_base_height_error, name: height, limit: 0.01}
)");
  CriteriaMonitor m(s, {});
  // Forward velocity: the command plus a 0.2 m/s swing at the gait frequency
  // (averages to zero over a cycle), and a 0.04 m/s offset after 8 s; before
  // the settle time (2 s after each command) a large error that must not count.
  feed(m, s, 0, 10, [](CriteriaSample& x) {
    const double t = toSeconds(x.t);
    const double cmd = t >= 4.0 ? 0.5 : 0.0;
    const bool settling = (t >= 4.0 && t < 6.0) || t < 2.0;
    x.forward_velocity = cmd + (settling ? 1.0 : 0.2 * std::sin(2 * M_PI * t / 0.8) + (t >= 8.0 ? 0.04 : 0.0));
    x.yaw_rate = t >= 7.0 ? 0.05 : 3.0;
    x.height_above_terrain = 0.48 + (t >= 9.0 ? 0.005 : 0.0);
  });
  const auto rs = m.evaluate({}, s.duration);
  EXPECT_TRUE(named(rs, "averaged").passed) << named(rs, "averaged").detail;
  EXPECT_NEAR(*named(rs, "averaged").value, 0.04, 1e-9);  // the offset; the swing averages out
  EXPECT_FALSE(named(rs, "instant").passed);
  EXPECT_NEAR(*named(rs, "instant").value, 0.24, 1e-3);
  EXPECT_TRUE(named(rs, "rms").passed);
  // Over the 6 settled seconds: the swing's mean square 0.2²/2, the offset's 0.04² for 2 of
  // them, and their cross term over the half swing cycle left in [8, 10) s.
  double sq = 0.0;
  int n = 0;
  for (double t = 2.0; t < 10.0 - 1e-9; t += 0.01) {
    if (t >= 4.0 && t < 6.0) continue;
    const double e = 0.2 * std::sin(2 * M_PI * t / 0.8) + (t >= 8.0 ? 0.04 : 0.0);
    sq += e * e;
    ++n;
  }
  EXPECT_NEAR(*named(rs, "rms").value, std::sqrt(sq / n), 1e-3);
  EXPECT_TRUE(named(rs, "yaw").passed);
  EXPECT_NEAR(*named(rs, "yaw").value, 0.05, 1e-9);
  EXPECT_TRUE(named(rs, "height").passed);
  EXPECT_NEAR(*named(rs, "height").value, 0.005, 1e-9);
}

TEST(Criteria, RelativeTrackingJudgesEachCommandedComponentOnItsOwn) {
  const Scenario s =
      withCriteria("  - {type: max_relative_tracking_error, name: tracking, settle: 2.0, average: 4.0, limit: 0.05}\n",
                   "[{t: 0.0, base_height: 0.48}, {t: 1.0, base_height: 0.48, vx: 0.4, vy: 0.1, yaw_rate: 0.3}]");
  // Forward 2 % under, lateral 4 % over, yaw rate 6 % over its command — each
  // with a swing at the gait frequency that averages out — and the settling
  // second after the command with a huge error that must not count. The
  // Euclidean norm of the fractions (7.5 %) is not what is judged: the worst
  // component (6 %) is, so lowering the yaw error to 3 % passes.
  const auto run = [&](double yaw_fraction) {
    CriteriaMonitor m(s, {});
    feed(m, s, 0, 10, [&](CriteriaSample& x) {
      const double t = toSeconds(x.t), swing = std::sin(2 * M_PI * t / 0.8);
      const bool settling = t < 3.0;
      x.forward_velocity = settling ? 2.0 : 0.4 * 0.98 + 0.1 * swing;
      x.lateral_velocity = settling ? 2.0 : 0.1 * 1.04 + 0.05 * swing;
      x.yaw_rate = settling ? 2.0 : 0.3 * (1.0 + yaw_fraction) - 0.1 * swing;
    });
    return named(m.evaluate({}, s.duration), "tracking");
  };
  const CriterionResult over = run(0.06);
  EXPECT_FALSE(over.passed);
  EXPECT_NEAR(*over.value, 0.06, 1e-9);
  const CriterionResult fine = run(0.03);
  EXPECT_TRUE(fine.passed);
  EXPECT_NEAR(*fine.value, 0.04, 1e-9);  // now the lateral component is the worst
}

TEST(Criteria, ContactOnsetsAreCountedAndStateSurvivesASnapshot) {
  const Scenario s = withCriteria("  - {type: no_trunk_contact, max_count: 1}\n  - {type: max_velocity_error, limit: 0.05}\n");
  CriteriaMonitor m(s, {"base", "LF_THIGH"});
  m.contacts(1, {false, true}, {Eigen::Vector3d::Zero(), Eigen::Vector3d(2.1, -0.115, 0.45)});  // located: in the snapshot
  m.contacts(2, {false, true});  // still touching: one contact
  m.contacts(3, {false, false});
  feed(m, s, 0, 7, [](CriteriaSample& x) { x.forward_velocity = toSeconds(x.t) * 0.01; });
  ArchiveWriter w;
  w(m);
  CriteriaMonitor copy(s, {"base", "LF_THIGH"});
  ArchiveReader r(w.bytes());
  r(copy);
  for (CriteriaMonitor* x : {&m, &copy}) {
    x->contacts(4, {true, false}, {Eigen::Vector3d(2.1, -0.115, 0.45), Eigen::Vector3d::Zero()});
    feed(*x, s, 7, 10, [](CriteriaSample& v) { v.forward_velocity = 0.5 + toSeconds(v.t) * 0.01; });
  }
  const auto a = m.evaluate({}, s.duration), b = copy.evaluate({}, s.duration);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].value, b[i].value) << a[i].name;
    EXPECT_EQ(a[i].detail, b[i].detail) << a[i].name;
  }
  const CriterionResult& c = named(a, "no_trunk_contact");
  EXPECT_EQ(*c.value, 2.0);
  EXPECT_FALSE(c.passed);
  // Where it touched, as the simulator said, through the snapshot too.
  EXPECT_NE(c.detail.find("the first of LF_THIGH at 0.000 s, at (2.100, -0.115, 0.450) m"), std::string::npos) << c.detail;
  CriteriaMonitor unlocated(s, {"base", "LF_THIGH"});
  unlocated.contacts(5, {false, true});
  const std::string d = named(unlocated.evaluate({}, s.duration), "no_trunk_contact").detail;
  EXPECT_EQ(d.find(", at ("), std::string::npos) << d;
}

// A limp robot (no joint stiffness) folds: thighs and knees reach the ground.
TEST(Criteria, ALimpRobotTouchesTheGroundWithItsLegsAndTrunk) {
  Scenario s = loadScenario(std::string(TERRACE_SOURCE_DIR) + "/scenarios/stand.yaml",
                            LoadOptions{std::nullopt,
                                        {{"controller.kp", "0", false, "", 0},
                                         {"controller.kd", "0", false, "", 0},
                                         {"initial.base_position", "[0, 0, 0.45]", false, "", 0},
                                         {"initial.posture", "stand", false, "", 0},
                                         {"duration", "2.0", false, "", 0}}});
  const RobotModel model = loadRobotModel(s.robot);
  Simulation sim(s, model);
  sim.runUntil(s.duration);
  const auto rs = sim.criteria();
  const CriterionResult& c = named(rs, "no_trunk_contact");
  EXPECT_FALSE(c.passed) << c.detail << " (reproduce with seed=" << s.seed << ")";
  EXPECT_GE(*c.value, 2.0) << c.detail;
  EXPECT_FALSE(named(rs, "no_fall").passed);
  EXPECT_FALSE(allPassed(rs));
}
