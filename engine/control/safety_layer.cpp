#include "engine/control/safety_layer.hpp"

#include <algorithm>
#include <cmath>

namespace terrace {

double maxNormalForce(const RobotModel& model, const SafetyConfig& config, double gravity) {
  double mass = 0.0;
  for (const RobotLink& l : model.links) mass += std::max(0.0, l.mass);
  return config.max_normal_force_g * mass * gravity;
}

SafetyLayer::SafetyLayer(const RobotModel& model, const SafetyConfig& config) : model_(model), config_(config) {}

bool SafetyLayer::apply(Time t, const JointState* measured, std::uint32_t force_limited, JointCommand& cmd, SafetyEvent& ev) const {
  if (cmd.position_target_size() != kNumJoints || cmd.velocity_target_size() != kNumJoints ||
      cmd.torque_feedforward_size() != kNumJoints || cmd.kp_size() != kNumJoints || cmd.kd_size() != kNumJoints)
    return false;  // malformed: the drives refuse it anyway
  const bool have_q = measured && measured->position_size() == kNumJoints && measured->velocity_size() == kNumJoints;
  ev.Clear();
  for (int i = 0; i < kNumJoints; ++i) {
    const RobotJoint& j = model_.actuated(i);
    const std::uint32_t bit = 1u << i;
    if (j.upper - j.lower > 2 * config_.joint_margin) {
      const double q = cmd.position_target(i), c = std::clamp(q, j.lower + config_.joint_margin, j.upper - config_.joint_margin);
      if (c != q) {
        cmd.set_position_target(i, c);
        ev.set_position_clipped(ev.position_clipped() | bit);
        ev.set_max_position_excess(std::max(ev.max_position_excess(), std::fabs(q - c)));
      }
    }
    if (j.velocity > 0) {
      const double v = cmd.velocity_target(i), c = std::clamp(v, -j.velocity, j.velocity);
      if (c != v) cmd.set_velocity_target(i, c), ev.set_velocity_clipped(ev.velocity_clipped() | bit);
    }
    if (have_q && j.effort > 0) {
      const double pd = cmd.kp(i) * (cmd.position_target(i) - measured->position(i)) + cmd.kd(i) * (cmd.velocity_target(i) - measured->velocity(i));
      const double ff = cmd.torque_feedforward(i), tau = ff + pd, excess = tau - std::clamp(tau, -j.effort, j.effort);
      // Only a feed-forward pushing into the excess is cut, never past zero: the impedance part is the drive's own.
      if (excess * ff > 0) {
        const double cut = ff > 0 ? std::max(0.0, ff - excess) : std::min(0.0, ff - excess);
        {
          cmd.set_torque_feedforward(i, cut);
          ev.set_torque_clipped(ev.torque_clipped() | bit);
          ev.set_max_torque_excess(std::max(ev.max_torque_excess(), std::fabs(ff - cut)));
        }
      }
    }
  }
  ev.set_force_limited(force_limited);
  const bool acted = ev.position_clipped() || ev.velocity_clipped() || ev.torque_clipped() || force_limited;
  if (acted) ev.set_stamp_ns(t);
  return acted;
}

}  // namespace terrace
