#include "engine/control/motion_tracker.hpp"

#include "engine/control/safety_layer.hpp"
#include "engine/core/archive.hpp"

namespace terrace {

RobotState robotState(const EstimatedState& est, const JointState& joints) {
  RobotState s;
  s.position = Eigen::Vector3d(est.base_position(0), est.base_position(1), est.base_position(2));
  s.orientation = Eigen::Quaterniond(est.base_orientation(0), est.base_orientation(1), est.base_orientation(2), est.base_orientation(3))
                      .normalized();
  const Eigen::Matrix3d Rt = s.orientation.toRotationMatrix().transpose();
  const Eigen::Vector3d v(est.base_linear_velocity(0), est.base_linear_velocity(1), est.base_linear_velocity(2));
  s.v.segment<3>(0) = Rt * v;
  for (int i = 0; i < 3; ++i) s.v(3 + i) = est.base_angular_velocity(i);
  for (int i = 0; i < kNumJoints; ++i) {
    s.q[i] = joints.position(i);
    s.v(6 + i) = joints.velocity(i);
  }
  return s;
}

MotionTracker::MotionTracker(const RobotModel& model, const ControllerConfig& config, const ModelParams& params)
    : config_(config), params_(params), schedule_(gaitOf(config), touchDownOf(config)), wbc_(model, [&] {
        WbcConfig w;
        w.friction = config.friction;
        w.max_normal_force = maxNormalForce(model, SafetyConfig{});
        return w;
      }()) {}

JointCommand MotionTracker::track(Time t, const MpcPolicy& policy, const EstimatedState& est, const JointState& joints,
                                  const FootContact* contact, WbcDiagnostics& status) {
  const double tg = toSeconds(t);
  // The policy's stop, if it plans one: the MRT's contacts are the MPC's.
  schedule_.setStance(policy.has_stance_from() ? policy.stance_from() : Gait::kNever,
                      policy.has_stance_until() ? policy.stance_until() : Gait::kNever);
  schedule_.update(tg, measuredContact(contact, est, schedule_, tg));
  StateVector x;
  InputVector u;
  rolloutPolicy(params_, policy, tg, x, u);
  StateVector xdot;
  flowMap(params_, x, u, xdot);
  const Eigen::Matrix3d R = rotationZyx(x.segment<3>(sx::theta));
  const Eigen::Vector3d w = x.segment<3>(sx::w);

  WbcReference ref;
  ref.base_position = x.segment<3>(sx::p) - R * params_.com;
  ref.base_velocity = x.segment<3>(sx::v) - R * w.cross(params_.com);
  ref.base_acceleration = xdot.segment<3>(sx::v);
  ref.base_orientation = Eigen::Quaterniond(R);
  ref.base_angular_velocity = R * w;
  ref.base_angular_acceleration = R * xdot.segment<3>(sx::w);
  NodePoints points;
  legPoints(params_, x, u, false, points);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    ref.contact[leg] = schedule_.inContact(leg, tg);
    ref.foot_position[leg] = points[leg].foot;
    ref.foot_velocity[leg] = points[leg].foot_velocity;
    ref.foot_acceleration[leg].setZero();
    ref.contact_force[leg] = u.segment<3>(su::f + 3 * leg);
    if (policy.contact_normal_size() == 3 * kNumLegs)
      ref.contact_normal[leg] = Eigen::Vector3d(policy.contact_normal(3 * leg), policy.contact_normal(3 * leg + 1),
                                                policy.contact_normal(3 * leg + 2)).normalized();
  }
  ref.joint_position = x.segment<12>(sx::q);
  ref.joint_velocity = u.segment<12>(su::qd);
  if (policy.has_friction_scale()) ref.friction_scale = policy.friction_scale();

  const WbcOutput out = wbc_.compute(robotState(est, joints), ref);
  status.Clear();
  status.set_fallback(out.status == WbcStatus::Fallback);
  status.set_qp_status(toString(out.qp_status));
  status.set_iterations(static_cast<std::uint32_t>(out.qp_iterations));
  status.set_contact(legMask([&](int leg) { return ref.contact[leg]; }));
  status.set_force_limited(out.force_limited);

  JointCommand cmd;
  for (int i = 0; i < kNumJoints; ++i) {
    cmd.add_position_target(ref.joint_position[i]);
    cmd.add_velocity_target(ref.joint_velocity[i]);
    cmd.add_torque_feedforward(out.torque[i]);
    cmd.add_kp(config_.kp);
    cmd.add_kd(config_.kd);
  }
  return cmd;
}


}  // namespace terrace
