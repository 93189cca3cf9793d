#pragma once
// Mode schedule and swing-height profile. A gait is a cycle in which each leg
// swings during one window [lift_off, touch_down) of the phase (in [0, 1)).
#include <array>
#include <string>
#include <vector>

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
  double stanceDuration(int leg) const { return cycle - swingDuration(leg); }
  // The swings of `leg` that end after `from` and start before `to`, in time order
  // (lift-off and touch-down times [s]).
  struct Window {
    double lift_off, touch_down;
  };
  std::vector<Window> swings(int leg, double from, double to) const;
};

// Heights of one swing: where it starts, its apex (at mid-swing) and where it ends [m].
struct SwingHeights {
  double lift_off = 0.0, apex = 0.0, touch_down = 0.0;
};

// Swing foot height and its rate over progress s in [0, 1): cubic Hermite from
// the lift-off height up to the apex at s = 0.5 and down to the touch-down
// height, leaving with lift_off_velocity and arriving with touch_down_velocity
// (both vertical). Blind, the heights are relative to the lift-off ground:
// {0, height, 0}.
struct SwingProfile {
  double height = 0.08;               // [m]
  double lift_off_velocity = 0.2;     // [m/s]
  double touch_down_velocity = -0.4;  // [m/s]
  SwingHeights blind() const { return {0.0, height, 0.0}; }
  double z(double s, double duration, const SwingHeights& h) const;
  double zdot(double s, double duration, const SwingHeights& h) const;
  double z(double s, double duration) const { return z(s, duration, blind()); }
  double zdot(double s, double duration) const { return zdot(s, duration, blind()); }
};

}  // namespace terrace
