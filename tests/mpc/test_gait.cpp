// The gait's schedule adapted to measured contact (ContactSchedule) and the
// swing profile past its end.
#include <gtest/gtest.h>

#include "engine/core/archive.hpp"
#include "engine/mpc/gait.hpp"

using namespace terrace;

namespace {

// Trot, 0.8 s cycle: LF (0) and RH (3) swing in [0, 0.4), RF and LH in [0.4, 0.8).
TouchDownSettings measured() {
  TouchDownSettings s;
  s.measured = true;
  return s;
}

// Every leg measures what the gait says, except `leg`, which measures `contact`.
std::array<bool, kNumLegs> readings(const Gait& g, double t, int leg, bool contact) {
  std::array<bool, kNumLegs> m;
  for (int l = 0; l < kNumLegs; ++l) m[l] = l == leg ? contact : g.inContact(l, t);
  return m;
}

}  // namespace

TEST(ContactSchedule, ScheduledIgnoresMeasurements) {
  const Gait g = Gait::trot();
  ContactSchedule s(g);  // touch-down as scheduled
  for (double t = 0.0; t < 0.8; t += 0.01) s.update(t, readings(g, t, 0, t > 0.25));
  for (double t = 0.0; t < 1.6; t += 0.005)
    for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(s.inContact(leg, t), g.inContact(leg, t)) << "t " << t;
}

TEST(ContactSchedule, EarlyContactEndsTheSwing) {
  const Gait g = Gait::trot();
  ContactSchedule s(g, measured());
  // A scuff at 20 % of the swing is not a touch-down.
  for (double t = 0.0; t <= 0.08; t += 0.01) s.update(t, readings(g, t, 0, true));
  EXPECT_FALSE(s.inContact(0, 0.08));
  EXPECT_FALSE(s.early(0));
  // Contact at 75 %: stance from there to the scheduled lift-off, predicted ahead too.
  for (double t = 0.09; t < 0.3; t += 0.01) s.update(t, readings(g, t, 0, false));
  s.update(0.3, readings(g, 0.3, 0, true));
  EXPECT_TRUE(s.early(0));
  EXPECT_TRUE(s.inContact(0, 0.3));
  EXPECT_TRUE(s.inContact(0, 0.39));
  EXPECT_LT(s.swingProgress(0, 0.35), 0.0);
  EXPECT_FALSE(s.inContact(3, 0.35));  // the diagonal partner keeps its schedule
  // The swing list no longer has it; the next swing is on the gait's clock.
  const std::vector<Gait::Window> w = s.swings(0, 0.31, 1.2);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_DOUBLE_EQ(w[0].lift_off, 0.8);
  EXPECT_DOUBLE_EQ(w[0].touch_down, 1.2);
  EXPECT_FALSE(s.inContact(0, 0.85));
}

TEST(ContactSchedule, LateFootKeepsReachingDownForABoundedTime) {
  const Gait g = Gait::trot();
  ContactSchedule s(g, measured());
  for (double t = 0.0; t < 0.4; t += 0.01) s.update(t, readings(g, t, 0, false));
  // No contact at the scheduled touch-down (0.4): still swinging, progress past 1.
  s.update(0.43, readings(g, 0.43, 0, false));
  EXPECT_TRUE(s.late(0));
  EXPECT_FALSE(s.inContact(0, 0.43));
  EXPECT_GT(s.swingProgress(0, 0.43), 1.0);
  // The touch-down is predicted one look-ahead after the last update.
  EXPECT_TRUE(s.inContact(0, 0.43 + measured().late_lookahead + 1e-9));
  const std::vector<Gait::Window> w = s.swings(0, 0.43, 1.0);
  ASSERT_FALSE(w.empty());
  EXPECT_DOUBLE_EQ(w[0].lift_off, 0.0);
  EXPECT_NEAR(w[0].touch_down, 0.43 + measured().late_lookahead, 1e-12);
  // Contact at 0.46 ends it there.
  s.update(0.46, readings(g, 0.46, 0, true));
  EXPECT_FALSE(s.late(0));
  EXPECT_TRUE(s.inContact(0, 0.46));
  EXPECT_FALSE(s.inContact(0, 0.455));

  // Never any contact: stance at the cap (scheduled touch-down + max_late) whatever it measures.
  ContactSchedule never(g, measured());
  for (double t = 0.0; t < 0.7; t += 0.01) never.update(t, readings(g, t, 3, false));
  EXPECT_FALSE(never.late(3));
  EXPECT_TRUE(never.inContact(3, 0.6));
  EXPECT_FALSE(never.inContact(3, 0.4 + measured().max_late - 1e-6));
}

TEST(ContactSchedule, StateRoundTripsThroughSnapshots) {
  const Gait g = Gait::trot();
  ContactSchedule a(g, measured());
  for (double t = 0.0; t < 0.42; t += 0.01) a.update(t, readings(g, t, 0, false));
  ASSERT_TRUE(a.late(0));
  ArchiveWriter out;
  out(a);
  ContactSchedule b(g, measured());
  ArchiveReader in(out.bytes());
  in(b);
  for (double t = 0.0; t < 0.6; t += 0.005)
    for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(a.inContact(leg, t), b.inContact(leg, t));
  EXPECT_TRUE(b.late(0));
}

TEST(SwingProfile, DescendsPastItsEndAtTheTouchDownVelocity) {
  SwingProfile p;
  p.touch_down_depth = 0.01;
  const SwingHeights h{0.03, 0.11, 0.18};
  EXPECT_NEAR(p.z(0.0, 0.4, h), 0.03, 1e-12);
  EXPECT_NEAR(p.z(0.5, 0.4, h), 0.11, 1e-12);
  EXPECT_NEAR(p.z(1.0 - 1e-9, 0.4, h), 0.17, 1e-9);  // aims touch_down_depth below the touch-down height
  EXPECT_NEAR(p.z(1.25, 0.4, h), 0.17 + p.touch_down_velocity * 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(p.zdot(1.25, 0.4, h), p.touch_down_velocity);
  EXPECT_NEAR(p.zdot(1.0 - 1e-9, 0.4, h), p.touch_down_velocity, 1e-6);  // continuous through s = 1
}
