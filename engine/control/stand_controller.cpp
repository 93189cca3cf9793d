#include "engine/control/stand_controller.hpp"

#include "engine/core/archive.hpp"
#include "engine/robot/kinematics.hpp"

namespace terrace {
namespace {

// Quintic 0 -> 1 with zero velocity and acceleration at both ends.
double smoothStep(double s) {
  if (s <= 0) return 0;
  if (s >= 1) return 1;
  return s * s * s * (10 - 15 * s + 6 * s * s);
}

}  // namespace

StandController::StandController(const RobotModel& model, const ControllerConfig& config) : model_(model), config_(config) {}

JointVector StandController::reference(Time t) const {
  const double s = smoothStep(toSeconds(t - state_.blend_start) / config_.stand_up_duration);
  return state_.blend_from + s * (state_.blend_to - state_.blend_from);
}

JointCommand StandController::step(Time t, const ImuReading* imu, const JointState* joints, const FootContact* contact,
                                   const BaseCommand* command) {
  JointCommand out;
  if (!joints || joints->position_size() != kNumJoints) {
    for (int i = 0; i < kNumJoints; ++i) {
      out.add_position_target(0);
      out.add_velocity_target(0);
      out.add_torque_feedforward(0);
      out.add_kp(0);
      out.add_kd(0);
    }
    return out;
  }
  JointVector q;
  for (int i = 0; i < kNumJoints; ++i) q[i] = joints->position(i);
  const double height = command ? command->base_height() : 0.48;
  if (!state_.started || height != state_.target_height) {
    state_.blend_from = state_.started ? reference(t) : q;
    state_.blend_to = standingJoints(model_, height);
    state_.blend_start = t;
    state_.target_height = height;
    state_.started = true;
  }
  const JointVector q_ref = reference(t);

  // Gravity in the base frame from the IMU orientation (level if none yet).
  Eigen::Quaterniond R = Eigen::Quaterniond::Identity();
  if (imu && imu->orientation_size() == 4)
    R = Eigen::Quaterniond(imu->orientation(0), imu->orientation(1), imu->orientation(2), imu->orientation(3)).normalized();
  const Vec3 g_base = R.toRotationMatrix().transpose() * Vec3(0, 0, -9.81);
  int loaded = 0;
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (contact && contact->contact_size() == kNumLegs && contact->contact(leg)) ++loaded;
  std::array<Vec3, kNumLegs> push{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const bool on = loaded > 0 && contact->contact(leg);
    push[leg] = on ? Vec3(model_.total_mass / loaded * g_base) : Vec3::Zero();
  }
  const JointVector tau = staticTorques(model_, q, g_base, push);

  for (int i = 0; i < kNumJoints; ++i) {
    out.add_position_target(q_ref[i]);
    out.add_velocity_target(0);
    out.add_torque_feedforward(tau[i]);
    out.add_kp(config_.kp);
    out.add_kd(config_.kd);
  }
  return out;
}


}  // namespace terrace
