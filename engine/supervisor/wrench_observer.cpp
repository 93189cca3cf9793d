#include "engine/supervisor/wrench_observer.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>

#include "engine/robot/kinematics.hpp"

namespace terrace {

bool externalForce(const RobotModel& model, const ImuReading& imu, const JointState& joints, Eigen::Vector3d& force) {
  if (imu.orientation_size() != 4 || imu.linear_acceleration_size() != 3 || joints.position_size() != kNumJoints ||
      joints.torque_size() != kNumJoints)
    return false;
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(imu.orientation(0), imu.orientation(1), imu.orientation(2), imu.orientation(3)).normalized().toRotationMatrix();
  JointVector q, tau;
  for (int j = 0; j < kNumJoints; ++j) q[j] = joints.position(j), tau[j] = joints.torque(j);
  const Vec3 g_base = R.transpose() * Vec3(0.0, 0.0, -9.81);
  const std::array<Vec3, kNumLegs> none{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  const JointVector residual = tau - staticTorques(model, q, g_base, none);
  Vec3 f = model.total_mass * Vec3(imu.linear_acceleration(0), imu.linear_acceleration(1), imu.linear_acceleration(2));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Mat3 J = footJacobian(model, q, leg);
    f += J.transpose().fullPivLu().solve(Vec3(residual.segment<3>(kJointsPerLeg * leg)));
  }
  force = R * f;
  return true;
}

}  // namespace terrace
