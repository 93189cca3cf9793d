#include "engine/mpc/gait.hpp"

#include <cmath>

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
  return (p - lift_off[leg]) / (touch_down[leg] - lift_off[leg]);
}

std::vector<Gait::Window> Gait::swings(int leg, double from, double to) const {
  std::vector<Window> out;
  if (touch_down[leg] <= lift_off[leg]) return out;
  for (double k = std::floor(from / cycle) - 1; k * cycle < to + cycle; ++k) {
    const Window w{(k + lift_off[leg]) * cycle, (k + touch_down[leg]) * cycle};
    if (w.touch_down > from && w.lift_off < to) out.push_back(w);
  }
  return out;
}

bool Gait::inContact(int leg, double t) const { return swingProgress(leg, t) < 0; }

double SwingProfile::z(double s, double T, const SwingHeights& h) const {
  const double half = 0.5 * T;  // slopes below are per unit of the half-swing
  if (s < 0.5) return hermite(2 * s, h.lift_off, lift_off_velocity * half, h.apex, 0.0);
  return hermite(2 * s - 1, h.apex, 0.0, h.touch_down, touch_down_velocity * half);
}

double SwingProfile::zdot(double s, double T, const SwingHeights& h) const {
  const double half = 0.5 * T;
  if (s < 0.5) return hermiteRate(2 * s, h.lift_off, lift_off_velocity * half, h.apex, 0.0) / half;
  return hermiteRate(2 * s - 1, h.apex, 0.0, h.touch_down, touch_down_velocity * half) / half;
}

}  // namespace terrace
