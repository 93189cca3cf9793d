#include "engine/mpc/leg_chain.hpp"

namespace terrace {

LegChain legChain(const RobotModel& m, int leg) {
  LegChain c;
  int parent = 0;
  for (int k = 0; k < kJointsPerLeg; ++k) {
    const RobotJoint& j = m.actuated(leg * kJointsPerLeg + k);
    if (j.parent_link != parent)
      throw RobotModelError(m.source + ": joint '" + j.name + "' does not follow '" + m.links[parent].name +
                            "' directly; the MPC's leg model needs base-HAA-HFE-KFE-foot chains");
    c.origin_rotation[k] = j.origin.linear();
    c.origin_translation[k] = j.origin.translation();
    c.axis[k] = j.axis;
    parent = j.child_link;
  }
  const RobotLink& foot = m.links[m.foot_link[leg]];
  if (foot.parent != parent)
    throw RobotModelError(m.source + ": '" + foot.name + "' must be attached to '" + m.links[parent].name + "'");
  const RobotJoint& fj = m.joints[foot.joint];
  if (!fj.origin.linear().isIdentity(1e-12))
    throw RobotModelError(m.source + ": '" + fj.name + "' must not rotate the foot frame");
  c.foot = fj.origin.translation();
  return c;
}

namespace {

// Joint axes and origins (base frame) and the last joint's frame after its rotation.
struct ChainFrames {
  std::array<Eigen::Vector3d, kJointsPerLeg> axes, origins;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
};
ChainFrames chainFrames(const LegChain& c, const double* q) {
  ChainFrames f;
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (int k = 0; k < kJointsPerLeg; ++k) {
    o += f.R * c.origin_translation[k];
    f.R = f.R * c.origin_rotation[k];
    f.axes[k] = f.R * c.axis[k];
    f.origins[k] = o;
    f.R = f.R * detail::axisRotation<double>(c.axis[k], q[k]);
  }
  return f;
}

}  // namespace

LegKinematics legKinematics(const LegChain& c, const double* q, const double* qd, bool velocity_derivative) {
  const ChainFrames f = chainFrames(c, q);
  const auto& axes = f.axes;
  const auto& origins = f.origins;
  LegKinematics t;
  t.p = origins[kJointsPerLeg - 1] + f.R * c.foot;
  t.knee = origins[kJointsPerLeg - 1];
  for (int k = 0; k < kJointsPerLeg; ++k) {
    t.J.col(k) = axes[k].cross(t.p - origins[k]);
    t.J_knee.col(k) = k + 1 < kJointsPerLeg ? axes[k].cross(t.knee - origins[k]) : Eigen::Vector3d::Zero();
  }
  t.Jqd = t.J * Eigen::Map<const Eigen::Vector3d>(qd);
  t.dJqd.setZero();
  if (!velocity_derivative) return t;
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  // Σ_{k≤i} q̇_k a_k
  for (int i = 0; i < kJointsPerLeg; ++i) {
    omega += qd[i] * axes[i];
    Eigen::Vector3d after = Eigen::Vector3d::Zero();  // Σ_{k>i} q̇_k J_k
    for (int k = i + 1; k < kJointsPerLeg; ++k) after += qd[k] * t.J.col(k);
    t.dJqd.col(i) = omega.cross(t.J.col(i)) + axes[i].cross(after);
  }
  return t;
}

}  // namespace terrace
