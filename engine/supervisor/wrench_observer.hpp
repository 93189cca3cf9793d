#pragma once
// The external force on the trunk from what the robot measures (the
// supervisor's pushed): Newton for the whole robot, m a = Σ f_feet + m g + F,
// with the IMU's specific force s = Rᵀ(a − g) and each foot's push on the
// ground from its leg's measured torques, J⁻ᵀ (τ − τ_gravity(q)):
//   F (base frame) = m s + Σ_legs J_i⁻ᵀ (τ_i − τ_gravity,i).
// Every leg counts, not only those the contact switches call loaded: a foot
// that carries load before its switch closes (a touch-down) would otherwise
// read as a push of its whole load; a swing leg adds only its own inertia.
// The legs' inertia and the IMU's noise are the nominal residual: filtered over
// 0.1 s, ≤ 9 N on flat ground, ≤ 33 N on the courses but stairs_18's descent (54 N).
#include <Eigen/Core>

#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/robot/robot_model.hpp"

namespace terrace {

// The external force in the world frame [N]; false when a message is short.
bool externalForce(const RobotModel& model, const ImuReading& imu, const JointState& joints, Eigen::Vector3d& force);

}  // namespace terrace
