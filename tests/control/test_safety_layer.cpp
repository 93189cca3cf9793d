// The reactive safety layer: position targets into the limits less the margin,
// velocity targets to the limit, a feed-forward cut exactly to the effort at the
// measured joints (never the impedance part, never past zero), a nominal command
// untouched and unreported.
#include <gtest/gtest.h>

#include "engine/control/safety_layer.hpp"

using namespace terrace;

namespace {

const RobotModel& model() {
  static const RobotModel m = loadRobotModel(std::string(TERRACE_SOURCE_DIR) + "/scenarios/robots/quadruped.urdf");
  return m;
}

JointCommand standing(const JointState& js) {
  JointCommand c;
  for (int i = 0; i < kNumJoints; ++i) {
    c.add_position_target(js.position(i));
    c.add_velocity_target(0.0);
    c.add_torque_feedforward(5.0);
    c.add_kp(20.0);
    c.add_kd(1.5);
  }
  return c;
}

JointState midRange() {
  JointState js;
  for (int i = 0; i < kNumJoints; ++i) {
    const RobotJoint& j = model().actuated(i);
    js.add_position(static_cast<float>(0.5 * (j.lower + j.upper)));
    js.add_velocity(0.0f);
  }
  return js;
}

}  // namespace

TEST(SafetyLayer, ANominalCommandPassesUntouchedAndUnreported) {
  const SafetyLayer s(model());
  const JointState js = midRange();
  JointCommand c = standing(js);
  const std::string before = c.SerializeAsString();
  SafetyEvent ev;
  EXPECT_FALSE(s.apply(0, &js, 0, c, ev));
  EXPECT_EQ(c.SerializeAsString(), before);
}

TEST(SafetyLayer, ClampsTargetsAndCutsTheFeedForwardToTheEffort) {
  const SafetyConfig cfg;
  const SafetyLayer s(model(), cfg);
  const JointState js = midRange();
  JointCommand c = standing(js);
  const RobotJoint& knee = model().actuated(2), &hip = model().actuated(1), &haa = model().actuated(0);
  c.set_position_target(2, knee.upper + 0.3);                  // beyond the limit
  c.set_velocity_target(1, -2 * hip.velocity);                 // beyond the velocity limit
  c.set_torque_feedforward(0, haa.effort + 30.0);              // alone beyond the effort
  c.set_torque_feedforward(3, -(model().actuated(3).effort + 10.0));
  c.set_torque_feedforward(4, 10.0);
  SafetyEvent ev;
  ASSERT_TRUE(s.apply(7, &js, 0b0100, c, ev));
  EXPECT_EQ(ev.stamp_ns(), 7);
  EXPECT_DOUBLE_EQ(c.position_target(2), knee.upper - cfg.joint_margin);
  EXPECT_NEAR(ev.max_position_excess(), 0.3 + cfg.joint_margin, 1e-12);
  EXPECT_DOUBLE_EQ(c.velocity_target(1), -hip.velocity);
  EXPECT_EQ(ev.position_clipped(), 1u << 2);
  EXPECT_EQ(ev.velocity_clipped(), 1u << 1);
  EXPECT_EQ(ev.force_limited(), 0b0100u);
  // Joint 0 at its measured position with zero velocity: the drive torque is the
  // feed-forward alone, cut to the effort. Joint 1's clamped velocity target now
  // brakes (kd · hip.velocity), and joint 2's target pulls: their sum decides.
  EXPECT_DOUBLE_EQ(c.torque_feedforward(0), haa.effort);
  EXPECT_DOUBLE_EQ(c.torque_feedforward(3), -model().actuated(3).effort);
  EXPECT_DOUBLE_EQ(c.torque_feedforward(4), 10.0);
  EXPECT_TRUE(ev.torque_clipped() & 1u);
  EXPECT_TRUE(ev.torque_clipped() & (1u << 3));
  EXPECT_NEAR(ev.max_torque_excess(), 30.0, 1e-9);
  for (int i = 0; i < kNumJoints; ++i) {
    const double tau = c.torque_feedforward(i) + c.kp(i) * (c.position_target(i) - js.position(i)) + c.kd(i) * (c.velocity_target(i) - js.velocity(i));
    const bool ff_cut = ev.torque_clipped() & (1u << i);
    // Where the feed-forward was cut the drive torque is at the effort; the impedance part alone may exceed it.
    if (ff_cut) {
      EXPECT_LE(std::fabs(tau), model().actuated(i).effort + 1e-9) << i;
    }
  }
}

TEST(SafetyLayer, TheImpedancePartIsNeverCutAndTheFeedForwardNeverFlips) {
  const SafetyLayer s(model());
  const JointState js = midRange();
  JointCommand c = standing(js);
  const RobotJoint& j = model().actuated(5);
  // A large pull from the position error, with a small feed-forward along it.
  c.set_kp(5, 400.0);
  c.set_position_target(5, js.position(5) + 0.5 * (j.upper - js.position(5)));
  c.set_torque_feedforward(5, 3.0);
  SafetyEvent ev;
  ASSERT_TRUE(s.apply(0, &js, 0, c, ev));
  EXPECT_EQ(c.torque_feedforward(5), 0.0);  // cut to zero, not below
  EXPECT_DOUBLE_EQ(c.kp(5), 400.0);
}
