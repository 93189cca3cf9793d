#pragma once
// The reactive safety layer (DESIGN.md, seed §67.9): under every supervisor
// state, between the stack's joint command and the drives. It clamps each
// position target into the joint's limits less a margin and each velocity
// target to the joint's velocity limit, and cuts a feed-forward torque so
// that the drive's impedance law, evaluated at the measured joints, stays
// within the effort limit. The contact-force limit acts inside the whole-body
// QP (WbcConfig::max_normal_force, set from SafetyConfig). What it changed is
// reported (/control/safety) only in a cycle where it acted. No state.
#include <cstdint>

#include "engine/core/time.hpp"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/robot/robot_model.hpp"

namespace terrace {

struct SafetyConfig {
  double joint_margin = 0.02;       // [rad] kept from each position limit
  double max_normal_force_g = 1.5;  // per foot, in units of the robot's weight
};

// The robot's weight times SafetyConfig::max_normal_force_g [N].
double maxNormalForce(const RobotModel& model, const SafetyConfig& config, double gravity = 9.81);

class SafetyLayer {
 public:
  SafetyLayer(const RobotModel& model, const SafetyConfig& config = {});
  // Clamps `cmd` (complete: every array, the gains included) in place. True
  // when anything changed; `ev` then says what (force_limited: the WBC's mask).
  bool apply(Time t, const JointState* measured, std::uint32_t force_limited, JointCommand& cmd, SafetyEvent& ev) const;

 private:
  const RobotModel& model_;
  SafetyConfig config_;
};

}  // namespace terrace
