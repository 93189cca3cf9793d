// Fault injection: every type of the table parses and is implemented; bad
// plans name file, line and key; each kind of fault changes what it should —
// messages (drop, delay, corrupt, freeze), task timing (latency, skip, load)
// and the drives — measured on the bus and in the world, against the same run
// without the fault.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "engine/harness/simulation.hpp"
#include "engine/msgs/foxglove/RawImage.pb.h"
#include "fault_injection/fault_injector.hpp"
#include "fault_injection/fault_types.hpp"

using namespace terrace;

namespace {

const std::string kRobot = std::string(TERRACE_SOURCE_DIR) + "/scenarios/robots/quadruped.urdf";

// Every recorded message: topic name, log time (visible), publish time, bytes.
struct Capture : RecordSink {
  struct Rec {
    std::string topic;
    Time log_time, publish_time;
    std::string bytes;
  };
  std::map<TopicId, std::string> names;
  std::vector<Rec> recs;
  void declare(TopicId id, const Topic& t) override { names[id] = t.name; }
  void record(TopicId id, Time log_time, Time publish_time, const std::string& bytes) override {
    recs.push_back({names[id], log_time, publish_time, bytes});
  }
  template <class T>
  std::vector<std::pair<const Rec*, T>> on(const std::string& topic) const {
    std::vector<std::pair<const Rec*, T>> out;
    for (const Rec& r : recs)
      if (r.topic == topic) {
        T m;
        m.ParseFromString(r.bytes);
        out.emplace_back(&r, m);
      }
    return out;
  }
};

// The standing robot (stand controller), optionally with two cameras; `faults` a YAML list.
std::string standScenario(const std::string& faults, bool cameras = false, const std::string& controller = "{stand_up_duration: 0.3}") {
  std::ostringstream s;
  s << "name: t\nrobot: " << kRobot << "\nduration: 2\nseed: 3\nterrain:\n  features:\n    - {type: plane, height: 0}\n"
    << "    - {type: box, center: [1.0, 0, 0.05], size: [0.4, 2, 0.1]}\n"
    << "initial: {base_position: [0, 0, 0.48], posture: stand}\ncommands: [{t: 0, base_height: 0.48}]\ncontroller: " << controller
    << "\n";
  if (cameras)
    s << "perception:\n  cameras:\n    - {name: front, position: [0.32, 0, 0], rpy_deg: [0, 30, 0], width: 64, height: 48}\n"
      << "    - {name: rear, position: [-0.32, 0, 0], rpy_deg: [0, 30, 180], width: 64, height: 48}\n";
  s << "faults: " << faults << "\n";
  return s.str();
}

struct FaultRun {
  Scenario scenario;
  RobotModel model;
  Capture capture;
  std::unique_ptr<Simulation> sim;
  FaultRun(const std::string& text, Time until) : scenario(parseScenario("inline.yaml", text)), model(loadRobotModel(scenario.robot)) {
    sim = std::make_unique<Simulation>(scenario, model);
    sim->bus().setSink(&capture);
    sim->runUntil(until);
  }
};

std::string errorOf(const std::string& text) {
  try {
    parseScenario("inline.yaml", text);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::uint16_t> pixels(const foxglove::RawImage& img) {
  std::vector<std::uint16_t> v(img.data().size() / 2);
  std::memcpy(v.data(), img.data().data(), v.size() * 2);
  return v;
}

}  // namespace

TEST(FaultTypes, EveryTypeParsesWithItsDefaultsAndIsImplemented) {
  for (const FaultTypeSpec& t : faultTypes()) {
    EXPECT_TRUE(faultTypeImplemented(t.type)) << t.type;
    const std::string text = standScenario(std::string("[{type: ") + t.type + ", start: 0.5, duration: 0.2}]", true);
    const Scenario s = parseScenario("inline.yaml", text);
    ASSERT_EQ(s.faults.size(), 1u);
    EXPECT_EQ(s.faults[0].target, t.default_target) << t.type;
    EXPECT_EQ(s.faults[0].params.size(), t.params.size()) << t.type;
  }
}

TEST(FaultTypes, BadPlansNameFileLineAndKey) {
  const auto plan = [](const std::string& f) { return standScenario("\n  - " + f, true); };
  EXPECT_NE(errorOf(plan("{type: meteor, start: 1, duration: 1}")).find("inline.yaml:17: faults[0].type: unknown fault type 'meteor' (push, "),
            std::string::npos)
      << errorOf(plan("{type: meteor, start: 1, duration: 1}"));
  EXPECT_NE(errorOf(plan("{type: camera_dropout, target: left, start: 1, duration: 1}"))
                .find("faults[0].target: fault camera_dropout cannot target 'left' (front, rear, all)"),
            std::string::npos);
  EXPECT_NE(errorOf(plan("{type: weak_joint, target: LF_KFE, start: 1, duration: 1, parameters: {gain: 2}}"))
                .find("faults[0].parameters.gain: value 2 out of range [0, 1]"),
            std::string::npos);
  EXPECT_NE(errorOf(plan("{type: imu_bias, start: 1, duration: 1, parameters: {bais: [0, 0, 1]}}"))
                .find("faults[0].parameters.bais: unknown key"),
            std::string::npos);
  // Camera targets need cameras.
  EXPECT_NE(errorOf(standScenario("[{type: stale_image, target: front, start: 1, duration: 1}]"))
                .find("cannot target 'front' (all; the scenario has no cameras)"),
            std::string::npos);
}

TEST(Faults, SensorDelayDeliversLateWithHonestStamps) {
  FaultRun r(standScenario("[{type: sensor_delay, target: imu, start: 0.5, duration: 0.3, parameters: {delay_ms: 20}}]"), 1000 * kMillisecond);
  int delayed = 0, prompt = 0;
  for (const auto& [rec, imu] : r.capture.on<ImuReading>("/sensors/imu")) {
    const Time lag = rec->log_time - rec->publish_time;
    EXPECT_EQ(imu.stamp_ns(), rec->publish_time);  // the stamp is the sample's time
    const bool in = rec->publish_time >= 500 * kMillisecond && rec->publish_time < 800 * kMillisecond;
    EXPECT_EQ(lag, in ? 20 * kMillisecond : 0) << rec->publish_time;
    (in ? delayed : prompt) += 1;
  }
  EXPECT_EQ(delayed, 120);  // 400 Hz x 0.3 s
  EXPECT_GT(prompt, 0);
}

TEST(Faults, StuckEncoderFreezesAndContactReadsAreForced) {
  FaultRun r(standScenario("[{type: encoder_stuck, target: LF_KFE, start: 0.5, duration: 0.3},"
                      " {type: contact_missing, target: RH, start: 0.5, duration: 0.3}]"),
        1000 * kMillisecond);
  float held = NAN;
  int frozen = 0, moving = 0;
  float last = NAN;
  for (const auto& [rec, js] : r.capture.on<JointState>("/sensors/joint_state")) {
    const bool in = rec->publish_time >= 500 * kMillisecond && rec->publish_time < 800 * kMillisecond;
    const float q = js.position(2);  // LF_KFE
    if (in) {
      if (std::isnan(held)) held = q;
      EXPECT_EQ(q, held);
      EXPECT_EQ(js.velocity(2), 0.0f);
      ++frozen;
    } else if (!std::isnan(last) && q != last) {
      ++moving;  // encoder noise: the live reading changes from sample to sample
    }
    last = q;
  }
  EXPECT_EQ(frozen, 120);
  EXPECT_GT(moving, 100);
  for (const auto& [rec, fc] : r.capture.on<FootContact>("/sensors/foot_contact")) {
    const bool in = rec->publish_time >= 500 * kMillisecond && rec->publish_time < 800 * kMillisecond;
    if (rec->publish_time > 400 * kMillisecond) {
      EXPECT_EQ(fc.contact(3), !in) << rec->publish_time;  // standing: RH is down
    }
  }
}

TEST(Faults, CameraFaultsDropRepeatAndCorruptImages) {
  const std::string window = "start: 0.5, duration: 0.3";
  FaultRun clean(standScenario("[]", true), 1000 * kMillisecond);
  FaultRun r(standScenario("[{type: camera_dropout, target: rear, " + window + "}, {type: stale_image, target: front, " + window +
                          "}]",
                      true),
        1000 * kMillisecond);
  int rear_in = 0, front_in = 0;
  for (const auto& [rec, img] : r.capture.on<foxglove::RawImage>("/sensors/depth/rear"))
    rear_in += rec->publish_time >= 500 * kMillisecond && rec->publish_time < 800 * kMillisecond;
  for (const auto& [rec, img] : r.capture.on<foxglove::RawImage>("/sensors/depth/front")) {
    const bool in = rec->publish_time >= 500 * kMillisecond && rec->publish_time < 800 * kMillisecond;
    const Time stamp = img.timestamp().seconds() * kSecond + img.timestamp().nanos();
    EXPECT_EQ(stamp, in ? 450 * kMillisecond : rec->publish_time);  // the frame before the onset, its old stamp
    front_in += in;
  }
  EXPECT_EQ(rear_in, 0);
  EXPECT_EQ(front_in, 6);  // 20 Hz x 0.3 s

  // Noise and holes against the clean images of the same instants.
  FaultRun f(standScenario("[{type: depth_noise, target: front, " + window + ", parameters: {stddev_per_m2: 0.02}}, " +
                          "{type: sunlight_holes, target: rear, " + window + ", parameters: {patches: 4, radius_px: 5}}]",
                      true),
        1000 * kMillisecond);
  const auto a = clean.capture.on<foxglove::RawImage>("/sensors/depth/front"), b = f.capture.on<foxglove::RawImage>("/sensors/depth/front");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool in = a[i].first->publish_time >= 500 * kMillisecond && a[i].first->publish_time < 800 * kMillisecond;
    const auto pa = pixels(a[i].second), pb = pixels(b[i].second);
    double sq = 0, expected = 0;
    int n = 0;
    for (std::size_t k = 0; k < pa.size(); ++k)
      if (pa[k] && pb[k]) {
        const double z = pa[k] * 1e-3, d = (pb[k] - pa[k]) * 1e-3;
        sq += d * d, expected += std::pow(0.02 * z * z, 2), ++n;
      }
    ASSERT_GT(n, 1000);
    if (in) EXPECT_NEAR(std::sqrt(sq / n), std::sqrt(expected / n), 0.25 * std::sqrt(expected / n));  // σ = k z², 1 mm steps
    else EXPECT_EQ(sq, 0.0);
  }
  const auto c = clean.capture.on<foxglove::RawImage>("/sensors/depth/rear"), h = f.capture.on<foxglove::RawImage>("/sensors/depth/rear");
  ASSERT_EQ(c.size(), h.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    const bool in = c[i].first->publish_time >= 500 * kMillisecond && c[i].first->publish_time < 800 * kMillisecond;
    const auto pc = pixels(c[i].second), ph = pixels(h[i].second);
    int holes = 0, other = 0;
    for (std::size_t k = 0; k < pc.size(); ++k) {
      holes += pc[k] != 0 && ph[k] == 0;
      other += ph[k] != 0 && ph[k] != pc[k];
    }
    EXPECT_EQ(other, 0);  // holes only
    if (in) EXPECT_GT(holes, 40);  // four discs of 5 px (78 px each, some overlapping or off the image)
    else EXPECT_EQ(holes, 0);
  }
}

TEST(Faults, TimingFaultsChangeTheMpcReleasesInTheTaskEvents) {
  const std::string mpc = "{type: mpc, gait: trot, gait_cycle: 0.8, kp: 20, kd: 1.5}";
  FaultRun r(standScenario("[{type: mpc_overrun, start: 0.3, duration: 0.1, parameters: {latency_ms: 30}},"
                      " {type: mpc_skip, start: 0.5, duration: 0.1}, {type: cpu_load, target: mpc, start: 0.7, duration: 0.2, parameters: {factor: 2}}]",
                      false, mpc),
        1000 * kMillisecond);
  std::vector<Time> starts;
  std::uint64_t skipped = 0;
  for (const auto& [rec, ev] : r.capture.on<TaskEvent>("/engine/task_events")) {
    if (ev.task() != "mpc") continue;
    const Time t = ev.start_ns();
    starts.push_back(t);
    skipped += ev.overrun_skips();
    if (t >= 300 * kMillisecond && t < 400 * kMillisecond) {
      EXPECT_EQ(ev.latency_ns(), 30 * kMillisecond) << t;
    } else {
      // The nominal draw from 5-10 ms; doubled under the load.
      const Time k = t >= 700 * kMillisecond && t < 900 * kMillisecond ? 2 : 1;
      EXPECT_GE(ev.latency_ns(), k * 5 * kMillisecond) << t;
      EXPECT_LE(ev.latency_ns(), k * 10 * kMillisecond) << t;
    }
    EXPECT_FALSE(t >= 500 * kMillisecond && t < 600 * kMillisecond) << "skipped release ran at " << t;
  }
  // 100 Hz at phase 2 ms. The 30 ms overruns run at 302, 332, 362 and 392 ms and drop
  // the 8 releases that come while one is in flight (the last until 422 ms); ten
  // skipped by mpc_skip; the loaded 0.2 s at 50 Hz: 100 - 8 - 10 - 10 in the first second.
  EXPECT_EQ(skipped, 8u);
  EXPECT_EQ(starts.size(), 72u);
  // Late policies are visible 30 ms after their start.
  for (const auto& [rec, p] : r.capture.on<MpcPolicy>("/mpc/policy"))
    if (rec->publish_time >= 300 * kMillisecond && rec->publish_time < 400 * kMillisecond) {
      EXPECT_EQ(rec->log_time - rec->publish_time, 30 * kMillisecond);
    }
}

TEST(Faults, ADeadKneeGivesNoTorqueAndTheLegGivesWay) {
  FaultRun clean(standScenario("[]"), 1500 * kMillisecond);
  FaultRun r(standScenario("[{type: dead_joint, target: LF_KFE, start: 0.8, duration: 5}, {type: torque_limit, target: RF_KFE, start: 0.8, duration: 5, parameters: {limit: 3}}]"),
        1500 * kMillisecond);
  const JointVector& tau = r.sim->world().appliedTorques();
  EXPECT_EQ(tau[2], 0.0);
  EXPECT_LE(std::fabs(tau[5]), 3.0);
  EXPECT_GT(std::fabs(clean.sim->world().appliedTorques()[5]), 3.0);  // the standing knee needs more
  // Without its knees in front the trunk sinks and pitches forward.
  EXPECT_LT(r.sim->world().base().position.z(), clean.sim->world().base().position.z() - 0.05);
}

TEST(Faults, APushAltersTheWorldAndTheInjectorCountsIt) {
  Scenario s = parseScenario("inline.yaml", standScenario("[{type: push, start: 0.5, duration: 0.2, parameters: {force: [0, 100, 0]}}]"));
  FaultInjector inj(s.faults, s.seed);
  std::vector<FaultEvent> events;
  for (Time t = 0; t < kSecond; t += kMillisecond) inj.update(t, events);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].phase(), "start");
  EXPECT_EQ(events[0].time_ns(), 500 * kMillisecond);
  EXPECT_EQ(events[1].phase(), "end");
  EXPECT_EQ(events[1].time_ns(), 700 * kMillisecond);
  EXPECT_EQ(inj.activity()[0].altered, 200u);
  EXPECT_EQ(inj.activity()[0].first_altered, 500 * kMillisecond);
}

TEST(Faults, MotionBlurSmearsDepthAndInvalidatesMixedSurfaces) {
  const std::string window = "start: 0.5, duration: 0.3";
  FaultRun clean(standScenario("[]", true), 1000 * kMillisecond);
  FaultRun r(standScenario("[{type: motion_blur, target: front, " + window + ", parameters: {length_px: 7, angle_deg: 90}}]", true),
             1000 * kMillisecond);
  const auto a = clean.capture.on<foxglove::RawImage>("/sensors/depth/front"), b = r.capture.on<foxglove::RawImage>("/sensors/depth/front");
  ASSERT_EQ(a.size(), b.size());
  int blurred = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool in = a[i].first->publish_time >= 500 * kMillisecond && a[i].first->publish_time < 800 * kMillisecond;
    const auto pa = pixels(a[i].second), pb = pixels(b[i].second);
    const int W = static_cast<int>(a[i].second.width()), H = static_cast<int>(a[i].second.height());
    int changed = 0, invalidated = 0, means = 0, valid = 0;
    for (int y = 3; y < H - 3; ++y)
      for (int x = 0; x < W; ++x) {
        const std::size_t k = static_cast<std::size_t>(y * W + x);
        changed += pa[k] != pb[k];
        valid += pa[k] != 0;
        invalidated += pa[k] != 0 && pb[k] == 0;
        if (!in || pb[k] == 0) continue;
        // A valid blurred pixel is the mean of the clean column segment's valid depths.
        double sum = 0;
        int n = 0;
        std::uint16_t prev = 0;
        for (int d = -3; d <= 3; ++d)
          if (const std::uint16_t v = pa[static_cast<std::size_t>((y + d) * W + x)]) {
            EXPECT_LE(std::abs(v - prev) * (prev != 0), 0.1 * std::min(v, prev)) << "a valid pixel across an edge";
            sum += v, ++n, prev = v;
          }
        ASSERT_GT(n, 0);
        EXPECT_EQ(pb[k], static_cast<std::uint16_t>(std::lround(sum / n))) << "pixel " << x << "," << y;
        ++means;
      }
    if (!in) {
      EXPECT_EQ(changed, 0);
      continue;
    }
    ++blurred;
    EXPECT_GT(changed, 100);      // the ground's depth varies down the image
    EXPECT_GT(invalidated, 10);   // the box's front edge against the ground behind it
    EXPECT_GT(means, valid / 2);  // most of the ground stays measured
  }
  EXPECT_EQ(blurred, 6);
}

TEST(Faults, ReleaseJitterDelaysEachReleaseBySeededAmountsWithinItsBound) {
  const std::string mpc = "{type: mpc, gait: trot, gait_cycle: 0.8, kp: 20, kd: 1.5}";
  // A constant nominal 5 ms, so the fault's delay reads off each release (and 5 + 4 ms stays inside the period).
  const std::string plan = "[{type: release_jitter, target: mpc, start: 0.3, duration: 0.5, parameters: {max_ms: 4}}]\ntiming: {mpc: {latency_ms: 5}}";
  FaultRun r(standScenario(plan, false, mpc), 1000 * kMillisecond), again(standScenario(plan, false, mpc), 1000 * kMillisecond);
  std::vector<Time> extra;
  for (const auto& [rec, ev] : r.capture.on<TaskEvent>("/engine/task_events"))
    if (ev.task() == "mpc" && ev.start_ns() >= 300 * kMillisecond && ev.start_ns() < 800 * kMillisecond) {
      extra.push_back(ev.latency_ns() - 5 * kMillisecond);
    } else if (ev.task() == "mpc") {
      EXPECT_EQ(ev.latency_ns(), 5 * kMillisecond);
    }
  ASSERT_EQ(extra.size(), 50u);
  Time lo = extra[0], hi = extra[0];
  for (Time e : extra) lo = std::min(lo, e), hi = std::max(hi, e);
  EXPECT_GE(lo, 0);
  EXPECT_LT(hi, 4 * kMillisecond);
  EXPECT_GT(hi - lo, 2 * kMillisecond);  // spread over the bound, not a constant offset
  // Seeded: the same plan and seed, the same delays.
  std::size_t i = 0;
  for (const auto& [rec, ev] : again.capture.on<TaskEvent>("/engine/task_events"))
    if (ev.task() == "mpc" && ev.start_ns() >= 300 * kMillisecond && ev.start_ns() < 800 * kMillisecond) {
      ASSERT_LT(i, extra.size());
      EXPECT_EQ(ev.latency_ns() - 5 * kMillisecond, extra[i++]);
    }
}

TEST(Faults, EstimatorDriftTurnsTheImuHeadingAtItsRate) {
  FaultRun clean(standScenario("[]"), 1500 * kMillisecond);
  FaultRun r(standScenario("[{type: estimator_drift, start: 0.5, duration: 5, parameters: {yaw_rate_deg_s: 10}}]"), 1500 * kMillisecond);
  const auto a = clean.capture.on<ImuReading>("/sensors/imu"), b = r.capture.on<ImuReading>("/sensors/imu");
  ASSERT_EQ(a.size(), b.size());
  const auto yaw = [](const ImuReading& m) {
    const Eigen::Quaterniond q(m.orientation(0), m.orientation(1), m.orientation(2), m.orientation(3));
    return std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
  };
  const std::size_t last = a.size() - 1;
  const double t = toSeconds(a[last].first->publish_time) - 0.5;
  EXPECT_NEAR(yaw(b[last].second) - yaw(a[last].second), t * 10 * M_PI / 180, 1e-5);
  EXPECT_EQ(a[10].second.SerializeAsString(), b[10].second.SerializeAsString());  // before the onset
}

TEST(Faults, LowFrictionAndAPayloadChangeTheWorld) {
  // A payload's weight reaches the ground, on the front feet the more for a load ahead of the centre.
  FaultRun clean(standScenario("[]"), 2000 * kMillisecond);
  FaultRun p(standScenario("[{type: payload, start: 1.0, duration: 5, parameters: {mass: 15, offset: [0.2, 0, 0]}}]"), 2000 * kMillisecond);
  const auto& fc = clean.sim->world().footNormalForce();
  const auto& fp = p.sim->world().footNormalForce();
  const double total_c = fc[0] + fc[1] + fc[2] + fc[3], total_p = fp[0] + fp[1] + fp[2] + fp[3];
  EXPECT_NEAR(total_p - total_c, 15 * 9.81, 0.05 * 15 * 9.81);
  EXPECT_GT((fp[0] + fp[1]) / total_p, (fc[0] + fc[1]) / total_c + 0.05);  // LF, RF
  // On ice (μ = 0.05) a side push the standing robot resists on dry ground slides it.
  const std::string push = "{type: push, start: 1.0, duration: 0.5, parameters: {force: [0, 60, 0]}}";
  FaultRun dry(standScenario("[" + push + "]"), 2000 * kMillisecond);
  FaultRun ice(standScenario("[" + push + ", {type: friction_change, start: 0.9, duration: 5, parameters: {mu: 0.05}}]"), 2000 * kMillisecond);
  EXPECT_LT(std::fabs(dry.sim->world().base().position.y()), 0.03);
  EXPECT_GT(ice.sim->world().base().position.y(), dry.sim->world().base().position.y() + 0.05);
}

namespace {

// The largest change from one MPC cycle to the next of a leg's next foothold
// while it is the same touch-down on the same region and not yet held, within
// [from, to) — how far the terrain the MPC sees moves under a foothold.
double largestFootholdStep(const Capture& c, Time from, Time to) {
  struct Last {
    double time = -1;
    int region = -2;
    bool held = true;
    Eigen::Vector3d p;
  };
  std::array<Last, kNumLegs> last;
  double worst = 0;
  for (const auto& [rec, st] : c.on<MpcStatus>("/mpc/status")) {
    for (const MpcFoothold& f : st.footholds()) {
      if (f.target_size() != 3 || f.leg() >= kNumLegs) continue;
      Last& l = last[f.leg()];
      const Eigen::Vector3d p(f.target(0), f.target(1), f.target(2));
      if (rec->publish_time >= from && rec->publish_time < to && l.time == f.time() && l.region == f.region() && !l.held && !f.held())
        worst = std::max(worst, (p - l.p).norm());
      l = {f.time(), f.region(), f.held(), p};
    }
  }
  return worst;
}

}  // namespace

TEST(Faults, AfterAMapFrameJumpTheFootholdsMoveContinuouslyWhereTheBlendIsOn) {
  // The localization's map frame jumps 5 cm forward, 5 cm up and 2° at 1.5 s on the perceptive trot.
  const std::string path = std::string(TERRACE_SOURCE_DIR) + "/scenarios/faults/map_frame_jump.yaml";
  const auto measure = [&](const std::string& blend, double& before, double& after, bool& fell) {
    LoadOptions lo;
    ScenarioOverride o;
    o.key = "controller.map_frame_blend_s";
    o.value = blend;
    lo.overrides.push_back(o);
    const Scenario s = loadScenario(path, lo);
    const RobotModel model = loadRobotModel(s.robot);
    Simulation sim(s, model);
    Capture cap;
    sim.bus().setSink(&cap);
    sim.runUntil(2500 * kMillisecond);
    before = largestFootholdStep(cap, 600 * kMillisecond, 1500 * kMillisecond);
    after = largestFootholdStep(cap, 1500 * kMillisecond, 2500 * kMillisecond);
    fell = sim.monitor().fell;
  };
  double b0, a0, b1, a1;
  bool f0, f1;
  measure("0", b0, a0, f0);
  measure("0.5", b1, a1, f1);
  std::printf("[faults] map frame jump: largest foothold step per cycle %.4f m before, %.4f after taken at once, %.4f after blended\n",
              b0, a0, a1);
  EXPECT_EQ(b0, b1);  // the same run until the jump
  ASSERT_GT(b0, 0.0);
  // Taken at once, the jump moves a foothold by about its size in one cycle
  // (over twice what they move on their own: 2.2 cm); blended (τ 0.5 s), a
  // policy 10 ms later moves the frame by at most (1 - e^(-0.01/0.5)) of the
  // jump: 1 mm of the 5 cm, and 0.3 mm of the 2° at a foot 0.4 m out, on top
  // of what the footholds move on their own.
  EXPECT_GT(a0, 0.05);
  EXPECT_GT(a0, 2.0 * b0);
  const double per_policy = (1.0 - std::exp(-0.01 / 0.5)) * (0.05 + 0.4 * 2.0 * M_PI / 180.0);
  EXPECT_LE(a1, b1 + per_policy);
  EXPECT_FALSE(f1);
}
