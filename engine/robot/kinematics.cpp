#include "engine/robot/kinematics.hpp"

#include <Eigen/LU>
#include <algorithm>

namespace terrace {
namespace {

Eigen::Isometry3d jointMotion(const RobotJoint& j, const JointVector& q) {
  Eigen::Isometry3d T = j.origin;
  if (j.type == RobotJoint::Type::Revolute) T.rotate(Eigen::AngleAxisd(q[j.actuated], j.axis));
  return T;
}

// Jacobian columns of a base-frame point on `link` for the joints on its chain.
Eigen::Matrix<double, 3, kNumJoints> pointJacobian(const RobotModel& m, const std::vector<Eigen::Isometry3d>& T,
                                                   int link, const Vec3& p) {
  Eigen::Matrix<double, 3, kNumJoints> J = Eigen::Matrix<double, 3, kNumJoints>::Zero();
  for (int l = link; l > 0; l = m.links[l].parent) {
    const RobotJoint& j = m.joints[m.links[l].joint];
    if (j.actuated < 0) continue;
    const Vec3 axis = T[l].linear() * j.axis;  // joint frame = child link frame
    J.col(j.actuated) = axis.cross(p - T[l].translation());
  }
  return J;
}

}  // namespace

void linkPoses(const RobotModel& m, const JointVector& q, std::vector<Eigen::Isometry3d>& out) {
  out.resize(m.links.size());
  out[0] = Eigen::Isometry3d::Identity();
  for (std::size_t l = 1; l < m.links.size(); ++l) {
    const RobotLink& L = m.links[l];
    out[l] = out[L.parent] * jointMotion(m.joints[L.joint], q);
  }
}

Vec3 footPosition(const RobotModel& m, const JointVector& q, int leg) {
  std::vector<Eigen::Isometry3d> T;
  linkPoses(m, q, T);
  return T[m.foot_link[leg]].translation();
}

Mat3 footJacobian(const RobotModel& m, const JointVector& q, int leg) {
  std::vector<Eigen::Isometry3d> T;
  linkPoses(m, q, T);
  const int foot = m.foot_link[leg];
  return pointJacobian(m, T, foot, T[foot].translation()).block<3, 3>(0, leg * kJointsPerLeg);
}

JointVector staticTorques(const RobotModel& m, const JointVector& q, const Vec3& g_base,
                          const std::array<Vec3, kNumLegs>& foot_push) {
  std::vector<Eigen::Isometry3d> T;
  linkPoses(m, q, T);
  JointVector tau = JointVector::Zero();
  // Holding a link of mass m against gravity takes tau = -J_com^T (m g).
  for (std::size_t l = 1; l < m.links.size(); ++l) {
    const RobotLink& L = m.links[l];
    if (L.mass <= 0.0) continue;
    const Vec3 c = T[l] * L.com;
    tau -= pointJacobian(m, T, static_cast<int>(l), c).transpose() * (L.mass * g_base);
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int foot = m.foot_link[leg];
    tau += pointJacobian(m, T, foot, T[foot].translation()).transpose() * foot_push[leg];
  }
  return tau;
}

LegJoints legInverseKinematics(const RobotModel& m, const JointVector& guess, int leg, const Vec3& target) {
  JointVector q = guess;
  constexpr int kIterations = 30;
  constexpr double kDamping = 1e-6;
  for (int it = 0; it < kIterations; ++it) {
    const Vec3 err = target - footPosition(m, q, leg);
    const Mat3 J = footJacobian(m, q, leg);
    const Mat3 A = J.transpose() * J + kDamping * Mat3::Identity();
    const Vec3 dq = A.lu().solve(J.transpose() * err);
    for (int k = 0; k < kJointsPerLeg; ++k) {
      const int i = leg * kJointsPerLeg + k;
      const RobotJoint& j = m.actuated(i);
      q[i] = std::clamp(q[i] + dq[k], j.lower, j.upper);
    }
  }
  return legOf(q, leg);
}

double footRadius(const RobotModel& m, int leg) {
  for (const CollisionShape& c : m.links[m.foot_link[leg]].collisions)
    if (c.type == CollisionShape::Type::Sphere) return c.size.x();
  return 0.0;
}

JointVector standingJoints(const RobotModel& m, double trunk_height) {
  // Start from a bent knee so Newton converges to the knee-back branch.
  JointVector q = JointVector::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    q[leg * kJointsPerLeg + 1] = 0.8;
    q[leg * kJointsPerLeg + 2] = -1.6;
  }
  std::vector<Eigen::Isometry3d> T;
  linkPoses(m, JointVector::Zero(), T);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int hfe_link = m.actuated(leg * kJointsPerLeg + 1).child_link;
    const Vec3 hfe = T[hfe_link].translation();
    const Vec3 target(hfe.x(), hfe.y(), -(trunk_height - footRadius(m, leg)));
    q.segment<3>(leg * kJointsPerLeg) = legInverseKinematics(m, q, leg, target);
  }
  return q;
}

}  // namespace terrace
