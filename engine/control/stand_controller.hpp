#pragma once
// The first system under test: a joint-space standing controller. It stands
// the robot up from wherever its joints are to the nominal stance for the
// commanded trunk height along a quintic blend, and holds it with the drives'
// impedance (kp, kd) plus a gravity-compensating feed-forward: the legs' own
// weight and each loaded foot's share of the robot's weight, mapped through the
// foot Jacobians with gravity taken from the IMU's orientation.
//
// Inputs only through messages, state only in StandControllerState.
#include "engine/core/time.hpp"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/robot/robot_model.hpp"
#include "engine/scenario/scenario.hpp"

namespace terrace {

class ArchiveWriter;
class ArchiveReader;

struct StandControllerState {
  bool started = false;
  double target_height = 0.0;
  Time blend_start = 0;
  JointVector blend_from = JointVector::Zero();
  JointVector blend_to = JointVector::Zero();
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.started, s.target_height, s.blend_start, s.blend_from, s.blend_to);
  }
};

class StandController {
 public:
  StandController(const RobotModel& model, const ControllerConfig& config);

  // One control cycle. Any input may be missing (nullptr) before its first
  // message: without joint state the command is all-zero (drives limp).
  JointCommand step(Time t, const ImuReading* imu, const JointState* joints, const FootContact* contact,
                    const BaseCommand* command);

  const StandControllerState& state() const { return state_; }
  // The next step blends again from the joints where they are (taking over from another controller).
  void restart() { state_.started = false; }
  // Snapshot state (engine/core/archive.hpp).
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("stand_controller");
    a(s.state_);
  }

 private:
  JointVector reference(Time t) const;

  const RobotModel& model_;
  ControllerConfig config_;
  StandControllerState state_;
};

}  // namespace terrace
