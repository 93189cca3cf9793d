#pragma once
// Forward kinematics, Jacobians and leg inverse kinematics in the base frame,
// straight from the URDF tree (no hand-copied numbers).
#include <vector>

#include "engine/robot/robot_model.hpp"

namespace terrace {

using LegJoints = Eigen::Vector3d;  // HAA, HFE, KFE of one leg

// Base-frame pose of every link for joint angles q (canonical order).
void linkPoses(const RobotModel& m, const JointVector& q, std::vector<Eigen::Isometry3d>& out);

Vec3 footPosition(const RobotModel& m, const JointVector& q, int leg);
// d(foot position)/d(leg joints), base frame, 3 x 3.
Mat3 footJacobian(const RobotModel& m, const JointVector& q, int leg);

// Joint torques that hold the legs' own weight against gravity g_base (base
// frame) with the base held still, plus J_foot^T f for a force f each foot
// exerts on the ground (base frame).
JointVector staticTorques(const RobotModel& m, const JointVector& q, const Vec3& g_base,
                          const std::array<Vec3, kNumLegs>& foot_push);

// Damped Newton on one leg: joint angles that put the foot at `target` (base
// frame), starting from `guess` in q, a fixed number of iterations so the result
// is a deterministic function of its inputs. Returns the leg's angles, clamped
// to the joint limits.
LegJoints legInverseKinematics(const RobotModel& m, const JointVector& guess, int leg, const Vec3& target);

// Joint angles that hold the trunk level at `trunk_height` above flat ground
// with each foot straight below its HFE joint (the nominal stance).
JointVector standingJoints(const RobotModel& m, double trunk_height);
// Radius of a foot's collision sphere (0 if it has none).
double footRadius(const RobotModel& m, int leg);

// The canonical-order slice of one leg.
inline LegJoints legOf(const JointVector& q, int leg) { return q.segment<3>(leg * kJointsPerLeg); }

}  // namespace terrace
