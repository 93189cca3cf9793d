// The state estimator against the simulator's ground truth on the standard
// scenarios, its snapshots, and its behaviour on bad input. The estimator is
// not wired into the stack yet: each test runs the Simulation in 2.5 ms steps
// and calls it after every sensors tick with the bus's latest messages.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>

#include "engine/core/archive.hpp"
#include "engine/core/bus.hpp"
#include "engine/estimation/state_estimator.hpp"
#include "engine/harness/simulation.hpp"
#include "engine/robot/kinematics.hpp"
#include "engine/robot/robot_model.hpp"

using namespace terrace;

namespace {

constexpr Time kTick = 2500 * kMicrosecond;  // the sensors' period (400 Hz)

std::string scenarioPath(const char* name) { return std::string(TERRACE_SOURCE_DIR) + "/scenarios/" + name; }

struct Sample {
  Time t = 0;
  BaseState truth;          // the world state the sensors sampled at t
  JointVector q_true;
  std::array<bool, kNumLegs> contact_true{};
  EstimatedState est;
};

using StepFn = std::function<EstimatedState(int k, Time t, const ImuReading*, const JointState*, const FootContact*)>;

// Runs `s` to its end (or `until`), calling `step` once per sensors tick.
std::vector<Sample> run(const Scenario& s, const RobotModel& model, const StepFn& step, Time until = -1) {
  Simulation sim(s, model);
  const TopicId imu = sim.bus().find("/sensors/imu"), js = sim.bus().find("/sensors/joint_state"),
                fc = sim.bus().find("/sensors/foot_contact");
  const Time end = until >= 0 ? until : s.duration;
  std::vector<Sample> out;
  for (int k = 0; k * kTick <= end; ++k) {
    const Time t = k * kTick;
    sim.runUntil(t);  // every instant before t: the world is now the state sampled at t
    Sample smp;
    smp.t = t;
    smp.truth = sim.world().base();
    smp.q_true = sim.world().jointPositions();
    smp.contact_true = sim.world().footContact();
    sim.runUntil(t + 1);  // instant t: sensors publish (zero latency)
    smp.est = step(k, t, sim.bus().latest<ImuReading>(imu), sim.bus().latest<JointState>(js), sim.bus().latest<FootContact>(fc));
    out.push_back(std::move(smp));
  }
  return out;
}

StepFn plain(StateEstimator& e) {
  return [&e](int, Time t, const ImuReading* i, const JointState* j, const FootContact* c) { return e.step(t, i, j, c); };
}

Eigen::Vector3d vec3(const google::protobuf::RepeatedField<double>& f, int off = 0) {
  return Eigen::Vector3d(f.Get(off), f.Get(off + 1), f.Get(off + 2));
}

bool allFinite(const EstimatedState& e) {
  auto ok = [](const google::protobuf::RepeatedField<double>& f) {
    for (double v : f)
      if (!std::isfinite(v)) return false;
    return true;
  };
  return ok(e.base_position()) && ok(e.base_orientation()) && ok(e.base_linear_velocity()) && ok(e.base_angular_velocity()) &&
         ok(e.foot_position()) && ok(e.position_stddev());
}

bool wellFormed(const EstimatedState& e) {
  return e.base_position_size() == 3 && e.base_orientation_size() == 4 && e.base_linear_velocity_size() == 3 &&
         e.base_angular_velocity_size() == 3 &&
         e.foot_position_size() == 3 * kNumLegs && e.foot_contact_size() == kNumLegs && e.position_stddev_size() == 3;
}

Eigen::Vector3d posError(const Sample& s) { return vec3(s.est.base_position()) - s.truth.position; }
Eigen::Vector3d velError(const Sample& s) { return vec3(s.est.base_linear_velocity()) - s.truth.linear_velocity; }

Eigen::Vector3d trueFoot(const RobotModel& m, const Sample& s, int leg) {
  return s.truth.position + s.truth.orientation.toRotationMatrix() * footPosition(m, s.q_true, leg);
}

struct Stats {
  double pos_rms = 0, vel_rms = 0, z_rms = 0;
  std::size_t n = 0;
};

// RMS of |error| over samples [from, to), position error taken relative to `offset`.
Stats stats(const std::vector<Sample>& v, std::size_t from = 0, std::size_t to = SIZE_MAX,
            const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  Stats s;
  to = std::min(to, v.size());
  for (std::size_t i = from; i < to; ++i) {
    const Eigen::Vector3d ep = posError(v[i]) - offset, ev = velError(v[i]);
    s.pos_rms += ep.squaredNorm();
    s.z_rms += ep.z() * ep.z();
    s.vel_rms += ev.squaredNorm();
    ++s.n;
  }
  if (s.n) {
    s.pos_rms = std::sqrt(s.pos_rms / s.n);
    s.z_rms = std::sqrt(s.z_rms / s.n);
    s.vel_rms = std::sqrt(s.vel_rms / s.n);
  }
  return s;
}

class Estimation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = new RobotModel(loadRobotModel(std::string(TERRACE_SOURCE_DIR) + "/scenarios/robots/quadruped.urdf")); }
  static void TearDownTestSuite() {
    delete model_;
    model_ = nullptr;
  }
  static RobotModel* model_;
};
RobotModel* Estimation::model_ = nullptr;

}  // namespace

TEST_F(Estimation, NoInputsOutputsUnknownWithoutNaN) {
  StateEstimator est(*model_);
  const EstimatedState e = est.step(0, nullptr, nullptr, nullptr);
  ASSERT_TRUE(wellFormed(e));
  EXPECT_TRUE(allFinite(e));
  for (double sd : e.position_stddev()) EXPECT_GE(sd, 100.0);
  EXPECT_FALSE(est.state().initialised);
  // An IMU alone gives orientation but no position.
  ImuReading imu;
  imu.set_stamp_ns(kTick);
  for (float v : {1.f, 0.f, 0.f, 0.f}) imu.add_orientation(v);
  for (int i = 0; i < 3; ++i) imu.add_angular_velocity(0.1f * i);
  for (float v : {0.f, 0.f, 9.81f}) imu.add_linear_acceleration(v);
  const EstimatedState e2 = est.step(kTick, &imu, nullptr, nullptr);
  EXPECT_TRUE(allFinite(e2));
  EXPECT_FALSE(est.state().initialised);
  EXPECT_EQ(e2.base_angular_velocity(2), static_cast<double>(0.2f));
  for (double sd : e2.position_stddev()) EXPECT_GE(sd, 100.0);
}

TEST_F(Estimation, StandTracksGroundTruth) {
  const Scenario s = loadScenario(scenarioPath("stand.yaml"));
  StateEstimator est(*model_);
  const std::vector<Sample> v = run(s, *model_, plain(est));
  ASSERT_EQ(v.size(), 4801u);  // 12 s at 400 Hz, both ends
  for (const Sample& x : v) {
    ASSERT_TRUE(wellFormed(x.est)) << "t=" << x.t;
    ASSERT_TRUE(allFinite(x.est)) << "NaN in the output at t=" << x.t;
  }
  EXPECT_TRUE(est.state().anchored);
  const Stats st = stats(v);
  const Eigen::Vector3d final_err = posError(v.back());
  std::printf("[stand] position RMS %.4f m (z %.4f m), velocity RMS %.4f m/s, final error (%.4f, %.4f, %.4f) m, final stddev z %.4f m\n",
              st.pos_rms, st.z_rms, st.vel_rms, final_err.x(), final_err.y(), final_err.z(), v.back().est.position_stddev(2));
  EXPECT_LT(st.pos_rms, 0.02);
  EXPECT_LT(std::fabs(final_err.z()), 0.01);
  EXPECT_LT(st.vel_rms, 0.05);
  // The run did something: the trunk rose from 0.25 m to 0.48 m, and the estimate followed.
  EXPECT_NEAR(v.back().est.base_position(2) - v.front().est.base_position(2), v.back().truth.position.z() - v.front().truth.position.z(), 0.01);
  EXPECT_GT(v.back().truth.position.z() - v.front().truth.position.z(), 0.2);
  // The reported 1-sigma is meaningful once anchored (neither "unknown" nor zero).
  EXPECT_LT(v.back().est.position_stddev(2), 0.1);
  EXPECT_GT(v.back().est.position_stddev(2), 0.0);
}

// Negative control: the same harness and metric with the leg kinematics switched
// off (IMU dead reckoning) must break the stand bound, so the bound measures the
// filter and not the scenario.
TEST_F(Estimation, ImuOnlyDriftsBeyondTheBound) {
  Scenario s = loadScenario(scenarioPath("stand.yaml"));
  EstimatorConfig cfg;
  cfg.stance_kinematics_stddev = cfg.swing_kinematics_stddev = 1e4;
  cfg.use_leg_odometry = false;
  StateEstimator est(*model_, cfg);
  const std::vector<Sample> v = run(s, *model_, plain(est));
  const Stats st = stats(v);
  std::printf("[imu-only] position RMS %.4f m, velocity RMS %.4f m/s\n", st.pos_rms, st.vel_rms);
  EXPECT_GT(st.pos_rms, 0.02);
  for (const Sample& x : v) ASSERT_TRUE(allFinite(x.est));
}

TEST_F(Estimation, DropIntegratesImuThenSettles) {
  const Scenario s = loadScenario(scenarioPath("drop_settle.yaml"));
  StateEstimator est(*model_);
  const std::vector<Sample> v = run(s, *model_, plain(est));
  std::size_t touch = 0;
  while (touch < v.size() && !(v[touch].contact_true[0] || v[touch].contact_true[1] || v[touch].contact_true[2] || v[touch].contact_true[3]))
    ++touch;
  ASSERT_GT(touch, 20u) << "expected a free fall of some 140 ms before touch-down";
  ASSERT_LT(touch, v.size() / 2);
  // In the air: height unknown (flagged), but the IMU integration tracks the fall.
  double max_vel_err = 0, max_disp_err = 0;
  for (std::size_t i = 1; i < touch; ++i) {
    EXPECT_GE(v[i].est.position_stddev(2), 100.0) << "z reported as known in the air at t=" << v[i].t;
    max_vel_err = std::max(max_vel_err, velError(v[i]).norm());
    const double de = (v[i].est.base_position(2) - v[0].est.base_position(2)) - (v[i].truth.position.z() - v[0].truth.position.z());
    max_disp_err = std::max(max_disp_err, std::fabs(de));
  }
  const double fall_speed = -v[touch - 1].truth.linear_velocity.z();
  EXPECT_GT(fall_speed, 1.0);  // ~1.4 m/s after 10 cm
  EXPECT_LT(max_vel_err, 0.05) << "fall speed " << fall_speed;
  EXPECT_LT(max_disp_err, 0.005);
  // z is anchored once a foot has been in contact for anchor_delay (impact transient), then known.
  const std::size_t anchored = touch + static_cast<std::size_t>(std::ceil(est.config().anchor_delay / toSeconds(kTick))) + 2;
  for (std::size_t i = touch + 1; i < v.size(); ++i) {
    ASSERT_TRUE(allFinite(v[i].est)) << "t=" << v[i].t;
    if (i >= anchored) {
      EXPECT_LT(v[i].est.position_stddev(2), 1.0) << "z still unknown after touch-down at t=" << v[i].t;
    }
  }
  const Stats after = stats(v, anchored);
  const Eigen::Vector3d final_err = posError(v.back());
  std::printf("[drop] touch-down at %.4f s; in the air: max |v err| %.4f m/s, max displacement err %.5f m; after: position RMS %.4f m, "
              "velocity RMS %.4f m/s (from %.4f s), final error (%.4f, %.4f, %.4f) m\n",
              toSeconds(v[touch].t), max_vel_err, max_disp_err, after.pos_rms, after.vel_rms, toSeconds(v[anchored].t), final_err.x(), final_err.y(), final_err.z());
  EXPECT_LT(std::fabs(final_err.z()), 0.015);
  EXPECT_LT(after.vel_rms, 0.05);
}

// On a ramp the absolute height is not observable with the flat-ground anchoring
// convention (the lowest stance foot at ground_height + r): the estimate is off by
// the terrain height under the lowest foot at anchoring, a constant the test checks
// and then removes; drift and foot estimates are judged relative to it.
TEST_F(Estimation, SlopeTracksFeetAndDrift) {
  const Scenario s = loadScenario(scenarioPath("stand_slope15.yaml"));
  StateEstimator est(*model_);
  std::optional<std::size_t> anchored_at;
  StepFn step = [&](int k, Time t, const ImuReading* i, const JointState* j, const FootContact* c) {
    EstimatedState e = est.step(t, i, j, c);
    if (!anchored_at && est.state().anchored) anchored_at = static_cast<std::size_t>(k);
    return e;
  };
  const std::vector<Sample> v = run(s, *model_, step);
  ASSERT_TRUE(anchored_at.has_value());
  const Sample& a = v[*anchored_at];
  // The offset predicted by the convention: the true height of the lowest stance foot above r.
  const CollisionShape& foot_sphere = model_->links[model_->foot_link[0]].collisions.at(0);
  const double r = foot_sphere.size.x();
  double lowest = INFINITY;
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (a.est.foot_contact(leg)) lowest = std::min(lowest, trueFoot(*model_, a, leg).z());
  ASSERT_TRUE(std::isfinite(lowest));
  const Eigen::Vector3d offset = posError(a);
  EXPECT_NEAR(offset.z(), r - lowest, 0.01);
  EXPECT_LT(offset.head<2>().norm(), 0.01);

  const Stats raw = stats(v), drift = stats(v, 0, SIZE_MAX, offset);
  double max_foot_err = 0, max_stance_foot_err = 0;
  for (std::size_t i = *anchored_at; i < v.size(); ++i) {
    ASSERT_TRUE(allFinite(v[i].est)) << "t=" << v[i].t;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double err = (vec3(v[i].est.foot_position(), 3 * leg) - offset - trueFoot(*model_, v[i], leg)).norm();
      max_foot_err = std::max(max_foot_err, err);
      if (v[i].est.foot_contact(leg)) max_stance_foot_err = std::max(max_stance_foot_err, err);
    }
  }
  std::printf("[slope] anchoring offset (%.4f, %.4f, %.4f) m (predicted z %.4f); absolute position RMS %.4f m; relative to the offset: "
              "position RMS %.4f m, velocity RMS %.4f m/s; max foot error %.4f m (stance %.4f m)\n",
              offset.x(), offset.y(), offset.z(), r - lowest, raw.pos_rms, drift.pos_rms, drift.vel_rms, max_foot_err, max_stance_foot_err);
  EXPECT_LT(drift.pos_rms, 0.03);
  EXPECT_LT(drift.vel_rms, 0.05);
  EXPECT_LT(max_foot_err, 0.02);
}

TEST_F(Estimation, SnapshotResumesBitExactly) {
  Scenario s = loadScenario(scenarioPath("stand.yaml"));
  StateEstimator a(*model_);
  std::optional<StateEstimator> b;
  const int snap_k = 1200;  // 3 s: mid stand-up
  std::string snapshot;
  std::size_t compared = 0, differing = 0;
  std::string first_out, last_out;
  StepFn step = [&](int k, Time t, const ImuReading* i, const JointState* j, const FootContact* c) {
    if (k == snap_k) {
      ArchiveWriter w;
      w(a);
      snapshot = w.bytes();
      b.emplace(*model_);
      ArchiveReader rd(snapshot);
      rd(*b);
      EXPECT_TRUE(rd.atEnd());
    }
    EstimatedState ea = a.step(t, i, j, c);
    if (b) {
      const EstimatedState eb = b->step(t, i, j, c);
      const std::string sa = serializeDeterministic(ea), sb = serializeDeterministic(eb);
      ++compared;
      if (sa != sb) ++differing;
      if (first_out.empty()) first_out = sa;
      last_out = sa;
    }
    return ea;
  };
  run(s, *model_, step, 5 * kSecond);
  ASSERT_FALSE(snapshot.empty());
  EXPECT_EQ(compared, 801u);
  EXPECT_EQ(differing, 0u);
  EXPECT_NE(first_out, last_out);  // the compared outputs were not constant
  ArchiveWriter wa, wb;
  wa(a);
  wb(*b);
  EXPECT_EQ(wa.bytes(), wb.bytes());
  // A truncated snapshot is an error, and does not change the estimator.
  StateEstimator c(*model_);
  ArchiveReader trunc(std::string_view(snapshot).substr(0, snapshot.size() / 2));
  EXPECT_THROW(trunc(c), ArchiveError);
  EXPECT_FALSE(c.state().initialised);
}

TEST_F(Estimation, SurvivesBadInputsAndRecovers) {
  const Scenario s = loadScenario(scenarioPath("stand.yaml"));
  StateEstimator est(*model_);
  const int k_nan_imu = 1600, k_no_joints = 1700, k_same_stamp = 1800, k_older = 1900, k_nan_joint = 2000, k_last_fault = 2000;
  ImuReading prev_imu;
  JointState prev_js;
  FootContact prev_fc;
  bool have_prev = false;
  std::vector<EstimatedState> extra;  // outputs of the repeated calls
  StepFn step = [&](int k, Time t, const ImuReading* i, const JointState* j, const FootContact* c) {
    EstimatedState e;
    if (k == k_nan_imu) {
      ImuReading bad = *i;
      bad.set_orientation(1, NAN);
      bad.set_angular_velocity(0, NAN);
      bad.set_linear_acceleration(2, NAN);
      e = est.step(t, &bad, j, c);
    } else if (k == k_no_joints) {
      e = est.step(t, i, nullptr, c);
    } else if (k == k_same_stamp) {
      e = est.step(t, i, j, c);
      extra.push_back(est.step(t, i, j, c));  // zero time step
    } else if (k == k_older && have_prev) {
      e = est.step(t, i, j, c);
      extra.push_back(est.step(t, &prev_imu, &prev_js, &prev_fc));  // negative time step
    } else if (k == k_nan_joint) {
      JointState bad = *j;
      bad.set_position(4, NAN);
      bad.set_velocity(7, INFINITY);
      e = est.step(t, i, &bad, c);
    } else {
      e = est.step(t, i, j, c);
    }
    if (i && j && c) {
      prev_imu = *i, prev_js = *j, prev_fc = *c;
      have_prev = true;
    }
    return e;
  };
  const std::vector<Sample> v = run(s, *model_, step, 7 * kSecond);
  ASSERT_EQ(extra.size(), 2u);
  for (const EstimatedState& e : extra) EXPECT_TRUE(allFinite(e));
  // Zero time step: nothing new to integrate or apply, so the same estimate.
  EXPECT_EQ(serializeDeterministic(extra[0]), serializeDeterministic(v[k_same_stamp].est));
  EXPECT_GE(est.state().rejected_inputs, 5u);  // 3 IMU parts + 2 joint values
  double worst_pos = 0, worst_vel = 0, worst_during = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    ASSERT_TRUE(allFinite(v[k].est)) << "t=" << v[k].t;
    if (static_cast<int>(k) >= k_nan_imu && static_cast<int>(k) < k_last_fault + 400)
      worst_during = std::max(worst_during, posError(v[k]).norm());
    if (static_cast<int>(k) >= k_last_fault + 400) {  // 1 s after the last fault
      worst_pos = std::max(worst_pos, posError(v[k]).norm());
      worst_vel = std::max(worst_vel, velError(v[k]).norm());
    }
  }
  std::printf("[robustness] max |position error| during the faults %.4f m, from 1 s after: %.4f m, max |velocity error| %.4f m/s; "
              "rejected inputs %llu, rolled back %llu\n",
              worst_during, worst_pos, worst_vel, static_cast<unsigned long long>(est.state().rejected_inputs),
              static_cast<unsigned long long>(est.state().rolled_back));
  EXPECT_LT(worst_pos, 0.02);
  EXPECT_LT(worst_vel, 0.05);
  EXPECT_LT(worst_during, 0.05);
}

// A stance foot whose leg odometry says it moves: with its load cell reading
// weight it slides (slipping, the switch trusted), with the load cell reading
// nothing its switch is wrong (stuck on); a slide that stops stands again.
TEST_F(Estimation, AMovingLoadedFootSlipsAnUnloadedOneHasAStuckSwitch) {
  const Scenario s = loadScenario(scenarioPath("stand.yaml"));
  const int k_from = 1200, k_to = 1280;  // 3 s to 3.2 s: 0.2 s of motion
  for (const bool loaded : {true, false}) {
    StateEstimator est(*model_);
    StepFn step = [&](int k, Time t, const ImuReading* i, const JointState* j, const FootContact* c) {
      if (k < k_from || k >= k_to || !j || !c) return est.step(t, i, j, c);
      JointState moving = *j;
      moving.set_velocity(1, moving.velocity(1) + 1.5f);  // LF_HFE: the foot 0.4 m/s along the ground
      FootContact reads = *c;
      if (!loaded) reads.set_normal_force(0, 0.0f);
      return est.step(t, i, &moving, &reads);
    };
    const std::vector<Sample> v = run(s, *model_, step, 4 * kSecond);
    ASSERT_TRUE(v[k_from - 1].est.contact_distrusted() == 0 && v[k_from - 1].est.feet_slipping() == 0);
    const EstimatedState& during = v[k_to - 1].est;
    const Time onset = k_from * kTick;
    if (loaded) {
      EXPECT_EQ(during.feet_slipping(), 1u) << "LF slides";
      EXPECT_EQ(during.contact_distrusted(), 0u) << "its switch is right";
      EXPECT_NEAR(static_cast<double>(during.slipping_since_ns()), static_cast<double>(onset), 2.0 * kTick);
      // Reported once the slide lasted slip_samples (0.1 s), not at the first sample.
      EXPECT_EQ(v[k_from + est.config().slip_samples - 3].est.feet_slipping(), 0u);
      EXPECT_EQ(v[k_to + 20].est.feet_slipping(), 0u) << "at rest again 50 ms after the slide";
      EXPECT_TRUE(v[k_to + 20].est.foot_contact(0));
    } else {
      EXPECT_EQ(during.contact_distrusted(), 1u) << "a moving foot that bears nothing: the switch is stuck on";
      EXPECT_EQ(during.feet_slipping(), 0u);
    }
    // The other legs still carry the estimate.
    for (const Sample& smp : v) ASSERT_LT(velError(smp).norm(), 0.1) << "t=" << toSeconds(smp.t) << " loaded=" << loaded;
  }
}
