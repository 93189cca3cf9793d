#pragma once
// Mode schedule and swing-height profile. A gait is a cycle in which each leg
// swings during one window [lift_off, touch_down) of the phase (in [0, 1)).
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "engine/robot/robot_model.hpp"

namespace terrace {

struct Gait {
  std::string name = "stance";
  double cycle = 0.8;  // [s]
  std::array<double, kNumLegs> lift_off{0, 0, 0, 0};    // phase at which the leg leaves the ground
  std::array<double, kNumLegs> touch_down{0, 0, 0, 0};  // equal to lift_off: never swings
  // A stop (MpcPolicy.stance_from/until): no swing lifts off in [stance_from,
  // stance_until) — every leg stays down. Infinite: none.
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  double stance_from = kNever, stance_until = kNever;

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
  // The swing lifting off at `lift_off` [s] falls in the stop (to 1 ns: the
  // window's times and the stop's come from different sums).
  bool cancelled(double lift_off) const { return lift_off >= stance_from - 1e-9 && lift_off < stance_until - 1e-9; }
};

// Touch-down from measurement (seed §67.5).
struct TouchDownSettings {
  bool measured = false;  // false: the gait's schedule as it is (nothing adapted)
  // A measured contact after this much of a swing ends it (earlier: the foot
  // scuffing at lift-off or stubbing an edge, not a touch-down).
  double early_min_progress = 0.5;
  // A foot that has not touched down at its scheduled time keeps reaching down
  // for at most this long [s]; then the leg is in stance whatever it measures.
  double max_late = 0.1;
  // While late, the touch-down is predicted this long after the last update [s]
  // (one MPC node: the plan extends the swing node by node).
  double late_lookahead = 0.015;
  // The swing profile's descent aims this far below the touch-down height [m]
  // (SwingProfile::touch_down_depth), so that a foot lagging its reference
  // still meets the ground on time and its measured contact ends the swing.
  double touch_down_depth = 0.01;
};

// The gait's schedule adapted to measured contact: a swing that meets the
// ground after early_min_progress ends there (the rest of its window is
// stance); a foot that has not touched down by its scheduled time keeps
// swinging, its progress running past 1, until it measures contact or
// max_late has passed. Lift-offs stay on the gait's clock. Queries after the
// last update are predictions. Each task that needs contact keeps its own
// (updated at its own rate from the same measurements); the state is the one
// adjusted swing window per leg, saved in snapshots.
class ContactSchedule {
 public:
  explicit ContactSchedule(const Gait& gait, const TouchDownSettings& settings = {});
  const Gait& gait() const { return gait_; }

  // The measured contact of each leg at gait time t (non-decreasing).
  void update(double t, const std::array<bool, kNumLegs>& measured);

  bool inContact(int leg, double t) const { return swingProgress(leg, t) < 0; }
  // Progress through the swing at t (beyond 1 while late), or -1 in stance.
  double swingProgress(int leg, double t) const;
  double swingDuration(int leg) const { return gait_.swingDuration(leg); }  // as scheduled
  double stanceDuration(int leg) const { return gait_.stanceDuration(leg); }
  // The gait's swing windows with the adjusted one in place.
  std::vector<Gait::Window> swings(int leg, double from, double to) const;
  // The leg's current swing ended early / is running late (at the last update).
  bool early(int leg) const;
  bool late(int leg) const;
  // A stop in stance (Gait::stance_from/until); both infinite: none.
  void setStance(double from, double until) { gait_.stance_from = from, gait_.stance_until = until; }

  // Snapshot state (engine/core/archive.hpp).
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("contact_schedule");
    a(s.legs_, s.gait_.stance_from, s.gait_.stance_until);
  }

 private:
  struct Adjusted {
    bool active = false;
    Gait::Window window{0.0, 0.0};  // lift-off as scheduled; touch-down as measured or predicted
    bool final = false;             // the touch-down is measured (or the lateness cap reached)
    template <class A, class S>
    static void fields(A& a, S& s) {
      a(s.active, s.window.lift_off, s.window.touch_down, s.final);
    }
  };
  // The adjusted window when it covers t (from its lift-off to the later of its
  // scheduled and adjusted touch-downs), else null.
  const Adjusted* covering(int leg, double t) const;
  double scheduledTouchDown(const Adjusted& a, int leg) const { return a.window.lift_off + gait_.swingDuration(leg); }

  Gait gait_;
  TouchDownSettings s_;
  std::array<Adjusted, kNumLegs> legs_;
};

// Bit l set for each leg l where `of(l)` holds (the logged contact masks).
template <class Pred>
std::uint32_t legMask(Pred of) {
  std::uint32_t mask = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) mask |= of(leg) ? 1u << leg : 0u;
  return mask;
}

// Heights of one swing: where it starts, its apex (at mid-swing) and where it ends [m].
struct SwingHeights {
  double lift_off = 0.0, apex = 0.0, touch_down = 0.0;
};

// Swing foot height and its rate over progress s in [0, 1): cubic Hermite from
// the lift-off height up to the apex at s = 0.5 and down to the touch-down
// height, leaving with lift_off_velocity and arriving with touch_down_velocity
// (both vertical). Blind, the heights are relative to the lift-off ground:
// {0, height, 0}. The descent aims touch_down_depth below the touch-down
// height; past s = 1 (a late touch-down) the foot keeps descending at
// touch_down_velocity.
struct SwingProfile {
  double height = 0.08;               // [m]
  double lift_off_velocity = 0.2;     // [m/s]
  double touch_down_velocity = -0.4;  // [m/s]
  // Perceptive, the MPC tracks z as v_z = ż(s) + position_gain (z(s) − z_foot) [1/s] (OCS2's normal-direction gain).
  double position_gain = 20.0;
  // The profile ends this far below the touch-down height [m] (with touch-down
  // from measurement: TouchDownSettings).
  double touch_down_depth = 0.0;
  SwingHeights blind() const { return {0.0, height, 0.0}; }
  double z(double s, double duration, const SwingHeights& h) const;
  double zdot(double s, double duration, const SwingHeights& h) const;
  double z(double s, double duration) const { return z(s, duration, blind()); }
  double zdot(double s, double duration) const { return zdot(s, duration, blind()); }
};

}  // namespace terrace
