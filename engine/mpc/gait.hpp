#pragma once
// Mode schedule and swing-height profile. A gait is a cycle in which each leg
// swings during one window [lift_off, touch_down) of the phase (in [0, 1)).
#include <array>
#include <string>

#include "engine/robot/robot_model.hpp"

namespace terrace {

struct Gait {
  std::string name = "stance";
  double cycle = 0.8;  // [s]
  std::array<double, kNumLegs> lift_off{0, 0, 0, 0};    // phase at which the leg leaves the ground
  std::array<double, kNumLegs> touch_down{0, 0, 0, 0};  // equal to lift_off: never swings

  static Gait stance();
  static Gait trot(double cycle = 0.8);  // LF+RH swing in the first half, RF+LH in the second

  // Phase of the cycle at time t (seconds since the gait started).
  double phase(double t) const;
  bool inContact(int leg, double t) const;
  // Progress through the current swing in [0, 1), or -1 in stance.
  double swingProgress(int leg, double t) const;
  double swingDuration(int leg) const { return (touch_down[leg] - lift_off[leg]) * cycle; }
};

// Swing foot height above the lift-off ground and its rate, over progress s in
// [0, 1): cubic Hermite up to the apex at s = 0.5 and back down, leaving with
// lift_off_velocity and arriving with touch_down_velocity (both vertical).
struct SwingProfile {
  double height = 0.08;               // [m]
  double lift_off_velocity = 0.2;     // [m/s]
  double touch_down_velocity = -0.4;  // [m/s]
  double z(double s, double duration) const;
  double zdot(double s, double duration) const;
};

}  // namespace terrace
