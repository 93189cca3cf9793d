#pragma once
// Shared by the MPC tests: the project's quadruped and a standing state.
#include <string>

#include "engine/mpc/kinodynamic_model.hpp"
#include "engine/robot/robot_model.hpp"

namespace terrace::fixtures {

inline const RobotModel& model() {
  static const RobotModel m = loadRobotModel(std::string(TERRACE_SOURCE_DIR) + "/scenarios/robots/quadruped.urdf");
  return m;
}

// Standing still with joints q, the trunk `height` above the ground (COM above it by the model's offset).
inline StateVector standingState(const ModelParams& p, const JointVector& q, double height) {
  StateVector x = StateVector::Zero();
  x.segment<12>(sx::q) = q;
  x(sx::p + 2) = height + p.com.z();
  return x;
}

}  // namespace terrace::fixtures
