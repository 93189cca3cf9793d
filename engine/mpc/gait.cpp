#include "engine/mpc/gait.hpp"

#include <cmath>
#include <algorithm>

namespace terrace {
namespace {

// Cubic Hermite on [0, 1] from (p0, m0) to (p1, m1), slopes per unit of s.
double hermite(double s, double p0, double m0, double p1, double m1) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * m1;
}
double hermiteRate(double s, double p0, double m0, double p1, double m1) {
  const double s2 = s * s;
  return (6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * p1 + (3 * s2 - 2 * s) * m1;
}

}  // namespace

Gait Gait::stance() { return Gait{}; }

Gait Gait::trot(double cycle) {
  Gait g;
  g.name = "trot";
  g.cycle = cycle;
  g.lift_off = {0.0, 0.5, 0.5, 0.0};
  g.touch_down = {0.5, 1.0, 1.0, 0.5};
  return g;
}

double Gait::phase(double t) const {
  const double p = std::fmod(t / cycle, 1.0);
  return p < 0 ? p + 1.0 : p;
}

double Gait::swingProgress(int leg, double t) const {
  if (touch_down[leg] <= lift_off[leg]) return -1.0;
  const double p = phase(t);
  if (p < lift_off[leg] || p >= touch_down[leg]) return -1.0;
  if (cancelled((std::floor(t / cycle) + lift_off[leg]) * cycle)) return -1.0;
  return (p - lift_off[leg]) / (touch_down[leg] - lift_off[leg]);
}

std::vector<Gait::Window> Gait::swings(int leg, double from, double to) const {
  std::vector<Window> out;
  if (touch_down[leg] <= lift_off[leg]) return out;
  for (double k = std::floor(from / cycle) - 1; k * cycle < to + cycle; ++k) {
    const Window w{(k + lift_off[leg]) * cycle, (k + touch_down[leg]) * cycle};
    if (w.touch_down > from && w.lift_off < to && !cancelled(w.lift_off)) out.push_back(w);
  }
  return out;
}

bool Gait::inContact(int leg, double t) const { return swingProgress(leg, t) < 0; }

double SwingProfile::z(double s, double T, const SwingHeights& h) const {
  const double end = h.touch_down - touch_down_depth;
  if (s >= 1.0) return end + touch_down_velocity * (s - 1.0) * T;
  const double half = 0.5 * T;  // slopes below are per unit of the half-swing
  if (s < 0.5) return hermite(2 * s, h.lift_off, lift_off_velocity * half, h.apex, 0.0);
  return hermite(2 * s - 1, h.apex, 0.0, end, touch_down_velocity * half);
}

double SwingProfile::zdot(double s, double T, const SwingHeights& h) const {
  if (s >= 1.0) return touch_down_velocity;
  const double half = 0.5 * T;
  if (s < 0.5) return hermiteRate(2 * s, h.lift_off, lift_off_velocity * half, h.apex, 0.0) / half;
  return hermiteRate(2 * s - 1, h.apex, 0.0, h.touch_down - touch_down_depth, touch_down_velocity * half) / half;
}

ContactSchedule::ContactSchedule(const Gait& gait, const TouchDownSettings& settings) : gait_(gait), s_(settings) {}

void ContactSchedule::update(double t, const std::array<bool, kNumLegs>& measured) {
  if (!s_.measured) return;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Adjusted& a = legs_[leg];
    const double p = gait_.swingProgress(leg, t);
    if (p >= 0.0) {  // inside a scheduled swing
      const double lift_off = t - p * gait_.swingDuration(leg);
      if (!a.active || std::fabs(a.window.lift_off - lift_off) > 1e-9) a = Adjusted{true, {lift_off, lift_off + gait_.swingDuration(leg)}, false};
      if (!a.final && measured[leg] && p >= s_.early_min_progress) {
        a.window.touch_down = t;  // early: the swing ends here
        a.final = true;
      }
      continue;
    }
    if (!a.active || a.final) continue;
    const double scheduled = scheduledTouchDown(a, leg);
    if (t < scheduled) continue;
    const double cap = scheduled + s_.max_late;
    if (measured[leg] || t >= cap) {
      // Touched down: on time if it was never extended, else now (or at the cap).
      a.window.touch_down = a.window.touch_down > scheduled ? std::min(t, cap) : scheduled;
      a.final = true;
    } else {
      a.window.touch_down = std::min(t + s_.late_lookahead, cap);  // late: keep reaching down
    }
  }
}

const ContactSchedule::Adjusted* ContactSchedule::covering(int leg, double t) const {
  const Adjusted& a = legs_[leg];
  if (!a.active) return nullptr;
  const double end = std::max(a.window.touch_down, scheduledTouchDown(a, leg));
  return t >= a.window.lift_off && t < end ? &a : nullptr;
}

double ContactSchedule::swingProgress(int leg, double t) const {
  const Adjusted* a = covering(leg, t);
  if (!a) return gait_.swingProgress(leg, t);
  return t < a->window.touch_down ? (t - a->window.lift_off) / gait_.swingDuration(leg) : -1.0;
}

std::vector<Gait::Window> ContactSchedule::swings(int leg, double from, double to) const {
  std::vector<Gait::Window> out;
  const Adjusted& a = legs_[leg];
  for (const Gait::Window& w : gait_.swings(leg, from, to)) {
    if (!a.active || std::fabs(w.lift_off - a.window.lift_off) > 1e-9) {
      out.push_back(w);
    } else if (a.window.touch_down > from) {
      out.push_back(a.window);
    }
  }
  // A late swing past the end of its scheduled window (which the gait no longer lists) is still in progress.
  if (a.active && scheduledTouchDown(a, leg) <= from && a.window.touch_down > from && a.window.lift_off < to)
    out.insert(out.begin(), a.window);
  return out;
}

bool ContactSchedule::early(int leg) const {
  const Adjusted& a = legs_[leg];
  return a.active && a.window.touch_down < scheduledTouchDown(a, leg);
}

bool ContactSchedule::late(int leg) const {
  const Adjusted& a = legs_[leg];
  return a.active && !a.final && a.window.touch_down > scheduledTouchDown(a, leg);
}

}  // namespace terrace
