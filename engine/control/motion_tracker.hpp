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
  // `contact`: the newest foot contact reading; the WBC's stance legs follow
  // the gait adapted to it (touch-down from measurement, ContactSchedule).
  JointCommand track(Time t, const MpcPolicy& policy, const EstimatedState& est, const JointState& joints, const FootContact* contact,
                     WbcDiagnostics& status);

  // Snapshot state (engine/core/archive.hpp).
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("motion_tracker");
    a(s.schedule_);
  }

 private:
  ControllerConfig config_;
  ModelParams params_;
  ContactSchedule schedule_;
  WholeBodyController wbc_;
};

}  // namespace terrace
