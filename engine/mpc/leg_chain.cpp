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

LegKinematics legKinematics(const LegChain& c, const double* q, const double* qd) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, kJointsPerLeg> axes, origins;
  for (int k = 0; k < kJointsPerLeg; ++k) {
    o += R * c.origin_translation[k];
    R = R * c.origin_rotation[k];
    axes[k] = R * c.axis[k];
    origins[k] = o;
    R = R * detail::axisRotation<double>(c.axis[k], q[k]);
  }
  LegKinematics t;
  t.p = o + R * c.foot;
  for (int k = 0; k < kJointsPerLeg; ++k) t.J.col(k) = axes[k].cross(t.p - origins[k]);
  t.Jqd = t.J * Eigen::Map<const Eigen::Vector3d>(qd);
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
