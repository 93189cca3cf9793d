// The integral action on the commanded twist (TrackingIntegral): a plant that
// runs a fixed fraction off its command is brought onto it, the correction is
// bounded, held where the terrain is not level, reset at a stop, and its state
// survives a snapshot.
#include <gtest/gtest.h>

#include "engine/core/archive.hpp"
#include "engine/mpc/planner.hpp"

using namespace terrace;

namespace {

MpcCommand command(double vx, double vy, double yaw_rate) {
  MpcCommand c;
  c.vx = vx;
  c.vy = vy;
  c.yaw_rate = yaw_rate;
  return c;
}

// 100 Hz updates for `seconds` of a plant that follows the MPC's command with
// a first-order lag (0.2 s) and a gain: forward × 0.93, lateral × 0.9, yaw
// rate × 1.12 (the trot's measured biases, exaggerated). Returns the plant's
// mean twist over the last `mean_over` seconds.
std::array<double, 3> run(TrackingIntegral& ti, const MpcCommand& nominal, double seconds, double mean_over,
                          bool hold = false, double t0 = 0.0) {
  std::array<double, 3> v{0, 0, 0}, mean{0, 0, 0};
  const std::array<double, 3> gain{0.93, 0.9, 1.12};
  const int n = static_cast<int>(std::lround(seconds * 100)), tail = static_cast<int>(std::lround(mean_over * 100));
  for (int i = 0; i < n; ++i) {
    MpcCommand c = nominal;
    ti.apply(t0 + i * 0.01, v[0], v[1], v[2], hold, c);
    const std::array<double, 3> target{gain[0] * c.vx, gain[1] * c.vy, gain[2] * c.yaw_rate};
    for (int k = 0; k < 3; ++k) {
      v[k] += 0.01 / 0.2 * (target[k] - v[k]);
      if (i >= n - tail) mean[k] += v[k] / tail;
    }
  }
  return mean;
}

}  // namespace

TEST(TrackingIntegral, BiasedPlantSettlesOnItsCommand) {
  TrackingIntegral ti;
  const MpcCommand nominal = command(0.4, 0.1, 0.3);
  const std::array<double, 3> mean = run(ti, nominal, 20.0, 4.0);
  EXPECT_NEAR(mean[0], 0.4, 0.4 * 0.005);
  EXPECT_NEAR(mean[1], 0.1, 0.1 * 0.005);
  EXPECT_NEAR(mean[2], 0.3, 0.3 * 0.005);
  // Without it, the biases remain.
  TrackingIntegral off;
  off.k_i = 0.0;
  const std::array<double, 3> open = run(off, nominal, 20.0, 4.0);
  EXPECT_NEAR(open[0], 0.4 * 0.93, 1e-3);
  EXPECT_NEAR(open[2], 0.3 * 1.12, 1e-3);
}

TEST(TrackingIntegral, CorrectionIsBoundedAndResetAtAStop) {
  TrackingIntegral ti;
  // A plant that cannot move at all (a robot held in place): the lead stops at
  // its bound, the correction at authority × command + floor.
  MpcCommand c = command(0.5, 0.0, 0.0);
  for (int i = 0; i < 1000; ++i) {
    c = command(0.5, 0.0, 0.0);
    ti.apply(i * 0.01, 0.0, 0.0, 0.0, false, c);
  }
  EXPECT_NEAR(c.vx, 0.5 + ti.authority * 0.5 + ti.authority_floor, 1e-12);
  EXPECT_NEAR(c.vy, 0.0, 1e-12);  // a component commanded at zero and tracked: nothing
  // Stop: the lead is gone and the command passes through.
  MpcCommand stop = command(0.0, 0.0, 0.0);
  ti.apply(10.0, 0.0, 0.0, 0.0, false, stop);
  EXPECT_EQ(ti.forward, 0.0);
  EXPECT_EQ(stop.vx, 0.0);
}

TEST(TrackingIntegral, HeldWhereTheTerrainIsNotLevel) {
  TrackingIntegral ti;
  const MpcCommand nominal = command(0.4, 0.0, 0.0);
  run(ti, nominal, 10.0, 1.0);
  const double learnt = ti.forward;
  EXPECT_GT(learnt, 0.0);
  // On stairs the trot slows to half its command: held, the lead neither grows
  // nor is lost, and the correction keeps compensating the bias.
  for (int i = 0; i < 300; ++i) {
    MpcCommand c = nominal;
    ti.apply(10.0 + i * 0.01, 0.2, 0.0, 0.0, true, c);
    EXPECT_DOUBLE_EQ(c.vx, 0.4 + ti.k_i * learnt);
  }
  EXPECT_EQ(ti.forward, learnt);
}

TEST(TrackingIntegral, StateRoundTripsThroughSnapshots) {
  TrackingIntegral a;
  run(a, command(0.4, 0.1, 0.3), 3.0, 1.0);
  ArchiveWriter w;
  w(a);
  TrackingIntegral b;
  ArchiveReader r(w.bytes());
  r(b);
  EXPECT_TRUE(r.atEnd());
  // The same next correction, bit for bit.
  MpcCommand ca = command(0.4, 0.1, 0.3), cb = ca;
  a.apply(3.01, 0.35, 0.08, 0.33, false, ca);
  b.apply(3.01, 0.35, 0.08, 0.33, false, cb);
  EXPECT_EQ(ca.vx, cb.vx);
  EXPECT_EQ(ca.vy, cb.vy);
  EXPECT_EQ(ca.yaw_rate, cb.yaw_rate);
}

// HeadingHold (scenario controller.heading_hold, off by default): the command's
// yaw rate integrated from the yaw at which motion began, the MPC's reference
// heading leading the measured yaw by at most `reach`.
TEST(HeadingHold, LeadsTheMeasuredYawBackToTheCommandedHeading) {
  HeadingHold h;
  h.reach = 0.1;
  MpcCommand c = command(0.4, 0.0, 0.0);
  h.apply(0.0, 0.3, c);  // motion begins at yaw 0.3: that is the heading
  EXPECT_EQ(c.heading_offset, 0.0);
  // The trunk turned by 0.05: the reference points back by 0.05.
  c = command(0.4, 0.0, 0.0);
  h.apply(0.01, 0.35, c);
  EXPECT_NEAR(c.heading_offset, -0.05, 1e-12);
  // Turned by 0.3: the reference leads by its reach, and the held heading follows (0.25).
  c = command(0.4, 0.0, 0.0);
  h.apply(0.02, 0.6, c);
  EXPECT_NEAR(c.heading_offset, -0.1, 1e-12);
  EXPECT_NEAR(h.heading, 0.5, 1e-12);
  // A commanded turn moves the heading with it: 1 s at 0.2 rad/s.
  for (int i = 1; i <= 100; ++i) {
    c = command(0.4, 0.0, 0.2);
    h.apply(0.02 + 0.01 * i, 0.5 + 0.002 * i, c);  // the trunk turning exactly as commanded
  }
  EXPECT_NEAR(c.heading_offset, 0.0, 1e-9);
  EXPECT_NEAR(h.heading, 0.7, 1e-9);
  // Across ±π the lead is the short way round.
  HeadingHold w;
  w.reach = 0.1;
  c = command(0.4, 0.0, 0.0);
  w.apply(0.0, M_PI - 0.01, c);
  c = command(0.4, 0.0, 0.0);
  w.apply(0.01, -M_PI + 0.01, c);
  EXPECT_NEAR(c.heading_offset, -0.02, 1e-9);
  // A stop forgets it; reach 0 never leads.
  c = command(0.0, 0.0, 0.0);
  h.apply(2.0, 0.0, c);
  EXPECT_LT(h.t, 0.0);
  HeadingHold off;
  c = command(0.4, 0.0, 0.0);
  off.apply(0.0, 0.3, c);
  c = command(0.4, 0.0, 0.0);
  off.apply(0.01, 0.5, c);
  EXPECT_EQ(c.heading_offset, 0.0);
}

TEST(HeadingHold, StateRoundTripsThroughSnapshots) {
  HeadingHold a;
  a.reach = 0.1;
  MpcCommand c = command(0.4, 0.0, 0.1);
  a.apply(0.0, 0.2, c);
  c = command(0.4, 0.0, 0.1);
  a.apply(0.5, 0.22, c);
  ArchiveWriter w;
  w(a);
  HeadingHold b;
  b.reach = 0.1;
  ArchiveReader r(w.bytes());
  r(b);
  EXPECT_TRUE(r.atEnd());
  MpcCommand ca = command(0.4, 0.0, 0.1), cb = ca;
  a.apply(0.51, 0.26, ca);
  b.apply(0.51, 0.26, cb);
  EXPECT_EQ(ca.heading_offset, cb.heading_offset);
}
