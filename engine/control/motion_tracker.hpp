#pragma once
// MRT + whole-body control (400 Hz): the newest MPC policy, interpolated at the
// current time, becomes the whole-body controller's reference; its torques go
// to the drives as feed-forward with a low-gain PD on the planned joints.
#include "engine/core/time.hpp"
#include "engine/dynamics/rigid_body.hpp"
#include "engine/mpc/planner.hpp"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/wbc/whole_body_controller.hpp"

namespace terrace {

// The stack's view of the robot from the estimator and the encoders.
RobotState robotState(const EstimatedState& est, const JointState& joints);

class MotionTracker {
 public:
  MotionTracker(const RobotModel& model, const ControllerConfig& config, const ModelParams& params);
  JointCommand track(Time t, const MpcPolicy& policy, const EstimatedState& est, const JointState& joints, WbcDiagnostics& status);

 private:
  ControllerConfig config_;
  ModelParams params_;
  Gait gait_;
  WholeBodyController wbc_;
};

}  // namespace terrace
