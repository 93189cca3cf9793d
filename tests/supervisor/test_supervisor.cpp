// The degradation state machine in closed loop: no false alarm while trotting,
// each fault detected within its bound and handled (speed limited, perceptive
// weight ramped, policy held, standing controller), automatic recovery, and
// SAFE_STOP left only on a reset command — the robot never falls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tests/supervisor/closed_loop.hpp"

using namespace terrace;
using namespace terrace::testing;

namespace {

// Trot at 0.5 m/s on flat ground, the MPC stack; `perceptive`: two small cameras feeding it.
std::string trot(const std::string& faults, bool perceptive, const std::string& extra_commands = "") {
  std::ostringstream s;
  s << "name: t\nrobot: " << kRobot << "\nduration: 10\nseed: 5\nterrain:\n  friction: 0.8\n  features:\n    - {type: plane, height: 0}\n"
    << "initial: {base_position: [0, 0, 0.48], posture: stand}\n"
    << "commands:\n  - {t: 0, base_height: 0.48}\n  - {t: 1, base_height: 0.48, vx: 0.5}\n" << extra_commands
    << "controller: {type: mpc, gait: trot, gait_cycle: 0.8, kp: 20, kd: 1.5, friction: 0.6}\n";
  if (perceptive)
    s << "perception:\n  cameras:\n    - {name: front, position: [0.32, 0, 0], rpy_deg: [0, 30, 0], width: 64, height: 48}\n"
      << "    - {name: rear, position: [-0.32, 0, 0], rpy_deg: [0, 30, 180], width: 64, height: 48}\n";
  s << "faults: " << faults << "\n";
  return s.str();
}

}  // namespace

TEST(Supervisor, NoFalseAlarmWhileTrotting) {
  Closed r(trot("[]", true), 4 * kSecond);
  ASSERT_GT(r.states.trace.size(), 70u);  // every 50 ms
  for (const SupervisorState& s : r.states.trace) {
    EXPECT_EQ(s.state(), "NOMINAL") << where(r.states);
    EXPECT_EQ(s.conditions_size(), 0) << s.stamp_ns();
    EXPECT_EQ(s.perceptive_weight(), 1.0);
    EXPECT_LT(s.policy_age_s(), 0.0185);  // 10 ms period + 7.5 ms latency + a tick's rounding
  }
  EXPECT_FALSE(r.sim->monitor().fell);
}

TEST(Supervisor, AllCamerasLostFreezesTheMapThenGoesBlindSlowsAndRecovers) {
  // REQ-CAM-LOSS: all cameras lost > 0.5 s → MAP_FROZEN within 0.6 s, speed ≤ 0.3 m/s within 1.5 s, no fall.
  const Time onset = 3 * kSecond;
  Closed r(trot("[{type: camera_dropout, target: all, start: 3, duration: 2}]", true), 7 * kSecond);
  const SupervisorState* frozen = r.states.first("MAP_FROZEN");
  ASSERT_TRUE(frozen) << where(r.states);
  EXPECT_EQ(frozen->trigger(), "camera_lost");
  EXPECT_LE(frozen->since_ns() - onset, 600 * kMillisecond);
  EXPECT_EQ(frozen->detection_latency_ns(), frozen->since_ns() - frozen->onset_ns());
  EXPECT_LT(frozen->onset_ns(), onset);  // the last image before the dropout
  const SupervisorState* blind = r.states.first("BLIND");
  ASSERT_TRUE(blind) << where(r.states);
  EXPECT_LE(blind->since_ns() - onset, 1100 * kMillisecond);
  bool slow = false;
  double last_weight = 1.0;
  for (const SupervisorState& s : r.states.trace) {
    if (s.stamp_ns() >= onset + 1500 * kMillisecond && s.stamp_ns() < onset + 2 * kSecond) {
      EXPECT_GE(s.speed_limit(), 0.0);
      EXPECT_LE(s.speed_limit(), 0.3 + 1e-9);
      slow = true;
    }
    EXPECT_LE(std::fabs(s.perceptive_weight() - last_weight), 2.0 * 0.05 + 1e-9) << "a step in the weight at " << s.stamp_ns();
    last_weight = s.perceptive_weight();
  }
  EXPECT_TRUE(slow);
  // Cameras back at 5 s: NOMINAL again, weight back to 1.
  const SupervisorState* back = r.states.first("NOMINAL", onset + 2 * kSecond);
  ASSERT_TRUE(back) << where(r.states);
  EXPECT_LT(back->since_ns(), onset + 2500 * kMillisecond);
  EXPECT_EQ(r.states.trace.back().perceptive_weight(), 1.0);
  EXPECT_FALSE(r.sim->monitor().fell) << r.sim->monitor().fell_reason;
}

TEST(Supervisor, OneCameraLostSlowsWhileTheOtherStillFeedsTheMap) {
  // REQ-CAM-PARTIAL: the front camera lost > 0.5 s → camera_degraded within 0.6 s, speed ≤ 0.3 m/s
  // within 1.5 s; the state stays NOMINAL (the rear camera still feeds the map), then recovers.
  const Time onset = 3 * kSecond;
  Closed r(trot("[{type: camera_dropout, target: front, start: 3, duration: 2}]", true), 7 * kSecond);
  const SupervisorState* first = nullptr;
  for (const SupervisorState& s : r.states.trace) {
    const bool degraded = has(s, "camera_degraded");
    if (s.stamp_ns() < onset) EXPECT_FALSE(degraded) << "a false alarm at " << s.stamp_ns();
    if (degraded && !first) first = &s;
    EXPECT_EQ(s.state(), "NOMINAL") << s.stamp_ns() << " " << s.trigger();
    if (s.stamp_ns() >= onset + 1500 * kMillisecond && s.stamp_ns() < onset + 2 * kSecond) {
      EXPECT_TRUE(degraded) << s.stamp_ns();
      EXPECT_GE(s.speed_limit(), 0.0);
      EXPECT_LE(s.speed_limit(), 0.3 + 1e-9);
      EXPECT_LT(s.map_age_s(), 0.5) << "the rear camera's images still reach the map";
    }
    if (s.stamp_ns() > onset + 2500 * kMillisecond) EXPECT_FALSE(degraded) << "not recovered at " << s.stamp_ns();
  }
  ASSERT_TRUE(first) << where(r.states);
  EXPECT_GT(first->stamp_ns() - onset, 400 * kMillisecond);  // the timeout (0.5 s) after the last image
  EXPECT_LE(first->stamp_ns() - onset, 600 * kMillisecond);
  EXPECT_FALSE(r.sim->monitor().fell) << r.sim->monitor().fell_reason;
}

TEST(Supervisor, AFrozenEncoderIsReportedWithinItsWindow) {
  // REQ-ENCODER-STUCK: LF_KFE's readings frozen from 3 s for 1 s → encoder_frozen within 0.1 s (8 samples
  // at 400 Hz, reported within 50 ms), never before the onset nor after the readings move again.
  const Time onset = 3 * kSecond;
  Closed r(trot("[{type: encoder_stuck, target: LF_KFE, start: 3, duration: 1}]", false), 5 * kSecond);
  const SupervisorState* first = nullptr;
  for (const SupervisorState& s : r.states.trace) {
    const bool frozen = has(s, "encoder_frozen");
    if (s.stamp_ns() < onset || s.stamp_ns() > onset + 1100 * kMillisecond) EXPECT_FALSE(frozen) << "at " << s.stamp_ns();
    if (frozen && !first) first = &s;
    if (s.stamp_ns() >= onset + 100 * kMillisecond && s.stamp_ns() < onset + kSecond) EXPECT_TRUE(frozen) << s.stamp_ns();
  }
  ASSERT_TRUE(first) << where(r.states);
  EXPECT_LE(first->stamp_ns() - onset, 100 * kMillisecond);
  EXPECT_FALSE(r.sim->monitor().fell) << r.sim->monitor().fell_reason;
}

TEST(Supervisor, ADriveOffItsImpedanceLawIsReported) {
  // REQ-DRIVE-DEAD and REQ-DRIVE-WEAK: the drive's measured torque against the law it was sent.
  const Time onset = 3 * kSecond;
  const std::pair<const char*, Time> cases[] = {
      {"{type: dead_joint, target: LF_KFE, start: 3, duration: 0.3}", 100 * kMillisecond},                       // REQ-DRIVE-DEAD's bound
      {"{type: weak_joint, target: LF_KFE, start: 3, duration: 1, parameters: {gain: 0.5}}", 500 * kMillisecond}};  // REQ-DRIVE-WEAK's
  for (const auto& [fault, bound] : cases) {
    Closed r(trot(std::string("[") + fault + "]", false), 4500 * kMillisecond);
    expectDetected(r.states, "actuator_fault", onset, bound, fault);
  }
}

TEST(Supervisor, NonConvergedSolvesHoldThePreviousPolicy) {
  Closed r(trot("[{type: mpc_nonconvergence, start: 3, duration: 0.5}]", false), 5 * kSecond);
  const SupervisorState* fb = r.states.first("MPC_FALLBACK");
  ASSERT_TRUE(fb) << where(r.states);
  EXPECT_EQ(fb->trigger(), "mpc_nonconverged");
  // The third solve in a row: released 22 ms after the onset (100 Hz, phase 2 ms), its
  // status at most 10 ms later (the modelled latency's maximum), seen at the next 2.5 ms tick.
  EXPECT_LE(fb->since_ns() - 3 * kSecond, 34500 * kMicrosecond);
  EXPECT_TRUE(fb->hold_policy());
  ASSERT_TRUE(r.states.first("NOMINAL", 3500 * kMillisecond)) << where(r.states);
  EXPECT_FALSE(r.sim->monitor().fell) << r.sim->monitor().fell_reason;
}

TEST(Supervisor, ANonConvergenceLongerThanTheHorizonStandsOnTheHeldPolicysAge) {
  // Unconverged solves for 2.5 s: fresh policies keep coming (the solver's
  // shifted plans), so only the age of the one the MRT holds says it ran out.
  Closed r(trot("[{type: mpc_nonconvergence, start: 3, duration: 2.5}]", false), 6 * kSecond);
  const SupervisorState* fb = r.states.first("MPC_FALLBACK");
  ASSERT_TRUE(fb) << where(r.states);
  EXPECT_EQ(fb->trigger(), "mpc_nonconverged");
  const SupervisorState* stood = nullptr;
  for (const SupervisorState& s : r.states.trace) {
    if (s.stamp_ns() < 3 * kSecond || s.stamp_ns() > 5500 * kMillisecond) continue;
    EXPECT_LT(s.policy_age_s(), 0.025) << "the newest policy stays fresh at " << s.stamp_ns();
    if (!s.stand()) EXPECT_LE(s.tracked_policy_age_s(), 1.0 + 0.01) << "an expired policy tracked at " << s.stamp_ns();
    if (s.stand() && !stood) stood = &s;
  }
  ASSERT_TRUE(stood) << where(r.states);
  EXPECT_GT(stood->tracked_policy_age_s(), 1.0);  // it stood because the held policy ran out, at the horizon
  EXPECT_LT(stood->stamp_ns(), 4100 * kMillisecond);
  EXPECT_FALSE(r.sim->monitor().fell) << r.sim->monitor().fell_reason;
}

TEST(Supervisor, RepeatedMpcFailureStopsStandsAndWaitsForAReset) {
  // No policy for 1.5 s: late (MPC_FALLBACK), failing for 1 s (SAFE_STOP), past its horizon (stand).
  Closed r(trot("[{type: mpc_skip, start: 3, duration: 1.5}]", false, "  - {t: 7, base_height: 0.48, vx: 0.5, reset: true}\n"),
           8 * kSecond);
  const SupervisorState* fb = r.states.first("MPC_FALLBACK");
  ASSERT_TRUE(fb) << where(r.states);
  EXPECT_EQ(fb->trigger(), "policy_late");
  EXPECT_LE(fb->since_ns() - 3 * kSecond, 30 * kMillisecond);
  const SupervisorState* stop = r.states.first("SAFE_STOP");
  ASSERT_TRUE(stop) << where(r.states);
  EXPECT_EQ(stop->trigger(), "mpc_failing");
  bool stood = false;
  for (const SupervisorState& s : r.states.trace) {
    if (s.stamp_ns() >= stop->since_ns() && s.stamp_ns() < 7 * kSecond) {
      EXPECT_EQ(s.state(), "SAFE_STOP") << s.stamp_ns();
    }
    stood = stood || (s.stand() && s.stamp_ns() > 4 * kSecond);
  }
  EXPECT_TRUE(stood);
  const SupervisorState* reset = r.states.first("NOMINAL", 7 * kSecond);
  ASSERT_TRUE(reset) << where(r.states);
  EXPECT_EQ(reset->trigger(), "reset");
  EXPECT_EQ(reset->since_ns(), 7 * kSecond);
  EXPECT_FALSE(r.sim->monitor().fell) << r.sim->monitor().fell_reason;
}

TEST(Supervisor, SlowComputeIsReportedFromTheOutputsTimesBeforeAPolicyIsLate) {
  // REQ-COMPUTE-LOAD and REQ-COMPUTE-JITTER: a task's outputs against the deployed schedule,
  // read off their publish and delivery times. 0.5 s: half the map timeout.
  const Time onset = 3 * kSecond, bound = 500 * kMillisecond;
  const char* cases[] = {"{type: cpu_load, target: perception, start: 3, duration: 1, parameters: {factor: 1.6}}",
                         "{type: cpu_load, target: estimator, start: 3, duration: 1, parameters: {factor: 2}}",
                         "{type: release_jitter, target: perception, start: 3, duration: 1, parameters: {max_ms: 10}}",
                         "{type: release_jitter, target: controller, start: 3, duration: 1, parameters: {max_ms: 10}}"};
  for (const char* fault : cases) {
    Closed r(trot(std::string("[") + fault + "]", true), 4500 * kMillisecond);
    expectDetected(r.states, "compute_slow", onset, bound, fault);
    EXPECT_FALSE(r.states.first("MPC_FALLBACK", onset)) << fault << ": slow, not yet late";
    EXPECT_FALSE(r.sim->monitor().fell) << fault << ": " << r.sim->monitor().fell_reason;
  }
}

TEST(Supervisor, APayloadIsWeighedFromTheFeetsNormalForces) {
  // REQ-PAYLOAD: 10 kg from 3 s on the blind trot, flagged within 1 s; none before it.
  const Time onset = 3 * kSecond;
  Closed r(trot("[{type: payload, start: 3, duration: 2, parameters: {mass: 10, offset: [0.1, 0, 0]}}]", false), 5 * kSecond);
  expectDetected(r.states, "payload", onset, kSecond, "a 10 kg payload");
  ASSERT_FALSE(r.states.trace.empty());
  EXPECT_LE(r.states.trace.back().speed_limit(), 0.3 + 1e-9);  // at 5 s, with the payload still on
  EXPECT_FALSE(r.sim->monitor().fell) << r.sim->monitor().fell_reason;
}

TEST(Supervisor, SensorsThatDisagreeWithTheOthersAreReportedFromTheEstimatorsInnovations) {
  // REQ-ENCODER-NOISE, REQ-GYRO-NOISE, REQ-IMU-DELAY: the estimator's averaged normalized
  // innovations above their limit, within 1 s (the MPC's horizon); none before the onset.
  const Time onset = 3 * kSecond;
  const char* cases[] = {"{type: encoder_noise, start: 3, duration: 1.5, parameters: {stddev: 0.01}}",
                         "{type: imu_noise, target: gyro, start: 3, duration: 1.5, parameters: {stddev: 0.1}}",
                         "{type: sensor_delay, target: imu, start: 3, duration: 1.5, parameters: {delay_ms: 50}}"};
  for (const char* fault : cases) {
    Closed r(trot(std::string("[") + fault + "]", false), 4500 * kMillisecond);
    expectDetected(r.states, "sensors_inconsistent", onset, kSecond, fault);
    EXPECT_FALSE(r.sim->monitor().fell) << fault << ": " << r.sim->monitor().fell_reason;
  }
}

TEST(Supervisor, AJumpOfTheLocalizationsMapFrameIsReportedAndHeld) {
  // REQ-MAP-JUMP: the map frame jumps 5 cm and 2° at 3 s → map_relocalized within 0.2 s, held 1.5 s
  // after the jump (the MPC's blend), speed ≤ 0.3 m/s; a localization that never moves raises nothing.
  Closed r(trot("[{type: map_frame_jump, start: 3, duration: 5, parameters: {offset: [0.05, 0, 0], yaw_deg: 2}}]", true), 5 * kSecond);
  expectDetected(r.states, "map_relocalized", 3 * kSecond, 200 * kMillisecond, "map_frame_jump on flat ground");
  const SupervisorState* cleared = nullptr;
  for (const SupervisorState& s : r.states.trace)
    if (s.stamp_ns() > 3 * kSecond && !has(s, "map_relocalized") && !cleared) cleared = &s;
  ASSERT_TRUE(cleared) << where(r.states);
  EXPECT_GE(cleared->stamp_ns() - 3 * kSecond, 1500 * kMillisecond);
  EXPECT_LE(cleared->stamp_ns() - 3 * kSecond, 1600 * kMillisecond);
  EXPECT_FALSE(r.sim->monitor().fell) << r.sim->monitor().fell_reason;

  Closed still(trot("[{type: map_frame_jump, start: 3, duration: 5, parameters: {offset: [0, 0, 0], yaw_deg: 0}}]", true), 5 * kSecond);
  EXPECT_FALSE(still.states.firstWith("map_relocalized")) << "a localization that does not move";

  Closed stairs(courseWithFaults("stairs_10", "[{type: map_frame_jump, start: 4, duration: 3, parameters: {offset: [0.03, 0.02, 0], yaw_deg: 1}}]"),
                5 * kSecond);
  expectDetected(stairs.states, "map_relocalized", 4 * kSecond, 200 * kMillisecond, "map_frame_jump on stairs_10");
  EXPECT_FALSE(stairs.sim->monitor().fell) << stairs.sim->monitor().fell_reason;
}

TEST(Supervisor, APushIsSeenFromTheIMUAgainstTheLegsTorques) {
  // REQ-PUSH: 120 N sideways for 0.3 s at 3 s → pushed within 0.25 s, cleared after, never before; on
  // flat ground and on the 10 cm stairs (the observer's nominal residual there is the largest but one).
  Closed r(trot("[{type: push, start: 3, duration: 0.3, parameters: {force: [0, 120, 0]}}]", false), 4500 * kMillisecond);
  expectDetected(r.states, "pushed", 3 * kSecond, 250 * kMillisecond, "push on flat ground");
  EXPECT_FALSE(has(r.states.trace.back(), "pushed")) << "still pushed 1.2 s after the push ended";
  EXPECT_FALSE(r.sim->monitor().fell) << r.sim->monitor().fell_reason;

  Closed stairs(courseWithFaults("stairs_10", "[{type: push, start: 4.5, duration: 0.3, parameters: {force: [-70, 90, 0]}}]"),
                5500 * kMillisecond);
  expectDetected(stairs.states, "pushed", 4500 * kMillisecond, 250 * kMillisecond, "push on stairs_10");
  EXPECT_FALSE(stairs.sim->monitor().fell) << stairs.sim->monitor().fell_reason;
}

TEST(Supervisor, AScuffAtAnEarlyTouchDownIsNoFault) {
  // The seed course (reporting seed 123): at 1.58 s the right front foot meets the first step's
  // edge 30 ms before its touch-down and slides along it, loaded with 20-29 N. A foot that bears
  // weight has a switch that is right: no contact_implausible, and too short for slipping.
  Scenario s = courseWithFaults("seed_course", "[]");
  s.seed = 123;
  Closed r(std::move(s), 2200 * kMillisecond);
  for (const SupervisorState& st : r.states.trace) {
    ASSERT_EQ(st.state(), "NOMINAL") << where(r.states);
    ASSERT_EQ(st.conditions_size(), 0) << "t=" << st.stamp_ns() * 1e-9 << ": " << st.conditions(0);
  }
}

TEST(Supervisor, AFootSlidingOnIceIsReportedAndTheFrictionLowered) {
  // REQ-SLIP: the ground's friction drops to 0.05 at 3 s → slipping within 0.6 s (the next stance
  // slides), the MPC and the WBC plan with a fifth of their friction coefficient until 3 s after the
  // last slide, speed ≤ 0.3 m/s; on the ground's own 0.8 nothing slides.
  Closed r(trot("[{type: friction_change, start: 3, duration: 2, parameters: {mu: 0.05}}]", false), 9 * kSecond);
  expectDetected(r.states, "slipping", 3 * kSecond, 600 * kMillisecond, "friction 0.05 on flat ground");
  const SupervisorState* lowered = nullptr;
  const SupervisorState* restored = nullptr;
  for (const SupervisorState& s : r.states.trace) {
    if (s.has_friction_scale() && !lowered) lowered = &s;
    if (lowered && !s.has_friction_scale() && !restored) restored = &s;
  }
  ASSERT_TRUE(lowered) << where(r.states);
  EXPECT_EQ(lowered->friction_scale(), 0.2);
  EXPECT_FALSE(r.states.firstWith("slipping", 5500 * kMillisecond)) << "back on 0.8: nothing slides";
  ASSERT_TRUE(restored) << "the friction coefficient restored 3 s after the last slide";
  EXPECT_FALSE(r.sim->monitor().fell) << r.sim->monitor().fell_reason << " (reproduce: seed 5)";

  Closed dry(trot("[{type: friction_change, start: 3, duration: 2, parameters: {mu: 0.8}}]", false), 5 * kSecond);
  EXPECT_FALSE(dry.states.firstWith("slipping")) << where(dry.states);
}

TEST(Supervisor, AGyroThatDriftsIsSeenBeforeItsBiasIsAHazard) {
  // REQ-GYRO-DRIFT: the roll rate drifts at 0.1 rad/s² from 3 s → sensors_inconsistent within 3 s
  // (the bias then 0.3 rad/s, half of what the trot survives), never before.
  Closed r(trot("[{type: imu_drift, target: gyro, start: 3, duration: 4, parameters: {rate: [0.1, 0, 0]}}]", false), 6500 * kMillisecond);
  expectDetected(r.states, "sensors_inconsistent", 3 * kSecond, 3 * kSecond, "gyro drift 0.1 rad/s² (roll)");
  EXPECT_FALSE(r.sim->monitor().fell) << r.sim->monitor().fell_reason;
}
