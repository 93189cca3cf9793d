#include "engine/supervisor/supervisor.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include "engine/core/archive.hpp"
#include "engine/geometry/grid.hpp"
#include "engine/geometry/map_frame.hpp"
#include "engine/msgs/foxglove/RawImage.pb.h"
#include "engine/supervisor/image_quality.hpp"
#include "engine/supervisor/wrench_observer.hpp"

namespace terrace {

namespace {

constexpr Time kReportEvery = 50 * kMillisecond;
constexpr double kGravityAccel = 9.81;  // [m/s²] the simulator's (engine/sim)

// A condition and its effects: the speed limit it sets (infinite: none) and
// whether it takes the perceptive terms away.
struct Condition {
  const char* name;
  Degraded state;
  Time onset;
  double speed_limit = std::numeric_limits<double>::infinity();
  bool blind = false;
};

double ageOf(Time now, Time newest) { return toSeconds(now - std::max<Time>(newest, 0)); }

// The earliest of the onsets seen so far: a condition over several sensors
// starts with the first of them to go wrong.
void keepEarliest(std::optional<Time>& onset, Time t) {
  if (!onset || t < *onset) onset = t;
}

// The newest image of the longest-silent camera, when one has been silent for
// more than `timeout` (the others not: that is camera_lost).
std::optional<Time> silentCamera(Time now, const std::vector<Time>& newest, double timeout) {
  std::optional<Time> oldest;
  for (Time t : newest)
    if (ageOf(now, t) > timeout) keepEarliest(oldest, t);
  return oldest;
}

// A run of verdicts (bit k: the k-th newest was bad, `window` kept) with the
// newest shifted in; `since`: the first bad one's time while any is kept.
void shiftVerdict(std::uint32_t& bits, Time& since, bool bad, Time t, int window) {
  bits = ((bits << 1) | (bad ? 1u : 0u)) & ((1u << window) - 1u);
  if (bits == 0) since = -1;
  else if (since < 0) since = t;
}

// The earliest `since` of the runs with at least `count` bad verdicts kept.
std::optional<Time> earliestRun(const std::vector<std::uint32_t>& bits, const std::vector<Time>& since, int count) {
  std::optional<Time> onset;
  for (std::size_t i = 0; i < bits.size(); ++i)
    if (std::popcount(bits[i]) >= count) keepEarliest(onset, since[i]);
  return onset;
}

// v moved toward target by at most step.
double toward(double v, double target, double step) { return v < target ? std::min(target, v + step) : std::max(target, v - step); }

}  // namespace

Supervisor::Supervisor(const SupervisorConfig& config, const SupervisorTopics& topics, Time period, Time mpc_horizon)
    : c_(config), t_(topics), period_(period), horizon_(mpc_horizon) {}

// A reading repeated bit for bit: the encoder's velocity noise (and any motion)
// makes that impossible for a live one; the drive's torque moving meanwhile
// says the joint is driven. The onset is the last sample that changed.
void Supervisor::watchEncoders(const JointState& js) {
  const std::size_t n = static_cast<std::size_t>(std::min(js.position_size(), std::min(js.velocity_size(), js.torque_size())));
  const bool first = m_.joint_position.size() != n;
  if (first) {
    m_.joint_position.assign(n, 0.0f), m_.joint_velocity.assign(n, 0.0f), m_.frozen_torque_lo.assign(n, 0.0f);
    m_.frozen_torque_hi.assign(n, 0.0f), m_.frozen_count.assign(n, 0), m_.frozen_since.assign(n, -1);
  }
  for (std::size_t j = 0; j < n; ++j) {
    const float q = js.position(static_cast<int>(j)), qd = js.velocity(static_cast<int>(j)), tau = js.torque(static_cast<int>(j));
    const bool repeated = !first && std::memcmp(&q, &m_.joint_position[j], sizeof q) == 0 && std::memcmp(&qd, &m_.joint_velocity[j], sizeof qd) == 0;
    if (!repeated) {
      m_.frozen_count[j] = 0, m_.frozen_since[j] = -1, m_.frozen_torque_lo[j] = m_.frozen_torque_hi[j] = tau;
    } else {
      if (m_.frozen_count[j]++ == 0) m_.frozen_since[j] = js.stamp_ns();
      m_.frozen_torque_lo[j] = std::min(m_.frozen_torque_lo[j], tau), m_.frozen_torque_hi[j] = std::max(m_.frozen_torque_hi[j], tau);
    }
    m_.joint_position[j] = q, m_.joint_velocity[j] = qd;
  }
}

// Each timed stream's newest output: late when delivered more than the largest
// modelled latency (and the tick that notices it) after its release, or when
// its release came more than 1.5 periods after the previous one. Seen at the
// supervisor's ticks: a stream faster than them is judged on what it shows.
void Supervisor::watchTiming(const Bus& bus, Time now) {
  const std::size_t n = t_.timed.size();
  if (m_.timed_seen.size() != n) {
    m_.timed_seen.assign(n, 0), m_.timed_release.assign(n, -1), m_.timed_slow_since.assign(n, -1);
    m_.timed_slow_bits.assign(n, 0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const TimedStream& ts = t_.timed[i];
    if (bus.deliveredCount(ts.topic) <= m_.timed_seen[i]) continue;
    m_.timed_seen[i] = bus.deliveredCount(ts.topic);
    const Time release = bus.latestPublishTime(ts.topic);
    const bool late = now - release > ts.max_latency + period_;
    const bool stretched = m_.timed_release[i] >= 0 && 2 * (release - m_.timed_release[i]) > 3 * ts.period;
    m_.timed_release[i] = release;
    shiftVerdict(m_.timed_slow_bits[i], m_.timed_slow_since[i], late || stretched, release, c_.compute_window);
  }
}

void Supervisor::watchImage(std::size_t camera, const foxglove::RawImage& img, Time stamp) {
  const std::size_t n = t_.depth.size();
  if (m_.image_bad_bits.size() != n) m_.image_valid.assign(n, {}), m_.image_bad_bits.assign(n, 0), m_.image_bad_since.assign(n, -1);
  const ImageQuality q = judgeDepthImage(img, m_.image_valid[camera]);
  const double sigma = camera < t_.depth_noise.size() ? t_.depth_noise[camera] : 0.0;
  const double floor = kRoughnessPerSigma * sigma;
  const bool rough = sigma > 0.0 && (q.roughness > c_.depth_noisy_factor * floor || q.roughness < c_.depth_smooth_factor * floor);
  const bool bad = rough || q.new_holes > c_.depth_holes_share;
  shiftVerdict(m_.image_bad_bits[camera], m_.image_bad_since[camera], bad, stamp, c_.depth_window);
}

// The external force at each new joint state (the torques the observer
// reads), low-passed; the onset is when it first rose above half the limit.
std::optional<Time> Supervisor::watchPush(const Bus& bus, Time now) {
  if (t_.model && t_.imu && t_.joints && bus.deliveredCount(t_.joints) > m_.pushes_seen) {
    m_.pushes_seen = bus.deliveredCount(t_.joints);
    const ImuReading* imu = bus.latest<ImuReading>(t_.imu);
    Eigen::Vector3d f;
    if (imu && externalForce(*t_.model, *imu, *bus.latest<JointState>(t_.joints), f)) {
      const double k = 1.0 - std::exp(-toSeconds(period_) / c_.push_tau_s);
      for (int i = 0; i < 2; ++i) m_.push_force[i] += k * (f[i] - m_.push_force[i]);
      const double horizontal = std::hypot(m_.push_force[0], m_.push_force[1]);
      if (horizontal <= 0.5 * c_.push_force_n) m_.push_rising_since = -1;
      else if (m_.push_rising_since < 0) m_.push_rising_since = now;
      m_.push_since = horizontal > c_.push_force_n ? m_.push_rising_since : -1;
    }
  }
  return m_.push_since >= 0 ? std::optional<Time>(m_.push_since) : std::nullopt;
}

// A jump between two of the localization's frames; the onset is the last
// frame before it (its last good sample).
std::optional<Time> Supervisor::watchMapFrame(const Bus& bus, Time now) {
  if (t_.map_frame && bus.deliveredCount(t_.map_frame) > m_.frames_seen) {
    m_.frames_seen = bus.deliveredCount(t_.map_frame);
    const LocalizationFrame& f = *bus.latest<LocalizationFrame>(t_.map_frame);
    if (f.translation_size() == 3) {
      const std::vector<double> frame = {f.translation(0), f.translation(1), f.translation(2), f.yaw()};
      if (m_.map_frame.size() == 4) {
        const double moved = std::hypot(frame[0] - m_.map_frame[0], frame[1] - m_.map_frame[1], frame[2] - m_.map_frame[2]);
        const double turned = std::fabs(std::remainder(frame[3] - m_.map_frame[3], 2 * M_PI)) * 180.0 / M_PI;
        if (moved > c_.map_jump_m || turned > c_.map_jump_deg) m_.jump_seen = now, m_.jump_onset = m_.map_frame_stamp;
      }
      m_.map_frame = frame;
      m_.map_frame_stamp = f.stamp_ns();
    }
  }
  if (m_.jump_seen >= 0 && toSeconds(now - m_.jump_seen) <= c_.map_jump_hold_s) return m_.jump_onset;
  return std::nullopt;
}


// The load on the feet: each new /sensors/foot_contact's summed normal force
// into a ring of payload_window_s at the supervisor's rate; over a gait cycle
// the trunk's vertical acceleration averages out, so the mean is the weight
// carried. Summed in ring order from the oldest each tick: the same bits on
// every run.
std::optional<Time> Supervisor::watchLoad(const Bus& bus) {
  if (!t_.contacts || !(t_.mass > 0.0)) return std::nullopt;
  const std::size_t n = static_cast<std::size_t>(std::max<Time>(1, fromSeconds(c_.payload_window_s) / period_));
  if (m_.force_ring.size() != n) m_.force_ring.assign(n, 0.0f), m_.force_next = 0;
  if (bus.deliveredCount(t_.contacts) > m_.contacts_seen) {
    m_.contacts_seen = bus.deliveredCount(t_.contacts);
    const FootContact& fc = *bus.latest<FootContact>(t_.contacts);
    float sum = 0.0f;
    for (int l = 0; l < fc.normal_force_size(); ++l) sum += fc.normal_force(l);
    m_.force_ring[m_.force_next++ % n] = sum;
    if (m_.force_next >= n) {
      double total = 0.0;
      for (std::size_t k = 0; k < n; ++k) total += m_.force_ring[(m_.force_next + k) % n];
      const double carried = total / static_cast<double>(n) / kGravityAccel - t_.mass;
      if (carried <= 0.5 * c_.payload_kg) m_.load_rising_since = -1;
      else if (m_.load_rising_since < 0) m_.load_rising_since = bus.now();
      m_.payload_since = carried > c_.payload_kg ? m_.load_rising_since : -1;
    }
  }
  return m_.payload_since >= 0 ? std::optional<Time>(m_.payload_since) : std::nullopt;
}

// The drive's measured torque against the law it was sent, evaluated at the
// measured joint (the drive evaluates it a physics step earlier: kp q̇ dt,
// under 1 N m) and clamped at its effort: a weak, dead or torque-limited drive
// gives less than that, for as long as it is asked for more.
void Supervisor::watchDrives(const JointState& js, const JointCommand* cmd) {
  const std::size_t n = t_.effort.size();
  m_.residual_count.resize(n, 0), m_.agree_count.resize(n, 0), m_.residual_since.resize(n, -1), m_.drive_faulty_since.resize(n, -1);
  const bool usable = cmd && m_.gains.known && cmd->position_target_size() == static_cast<int>(n) &&
                      cmd->velocity_target_size() == static_cast<int>(n) && cmd->torque_feedforward_size() == static_cast<int>(n) &&
                      js.position_size() == static_cast<int>(n) && js.velocity_size() == static_cast<int>(n) && js.torque_size() == static_cast<int>(n);
  for (std::size_t j = 0; j < n; ++j) {
    bool off = false;
    // A frozen encoder's angle cannot evaluate the law: that joint is encoder_frozen's, not the drive's.
    const bool frozen = j < m_.frozen_count.size() && m_.frozen_count[j] >= static_cast<std::uint32_t>(c_.encoder_frozen_samples);
    if (usable && !frozen) {
      const int i = static_cast<int>(j);
      const double law = cmd->torque_feedforward(i) + m_.gains.kp[j] * (cmd->position_target(i) - js.position(i)) +
                         m_.gains.kd[j] * (cmd->velocity_target(i) - js.velocity(i));
      const double expected = std::clamp(law, -t_.effort[j], t_.effort[j]);
      off = std::fabs(expected - js.torque(i)) > std::max(c_.actuator_residual_nm, c_.actuator_residual_share * std::fabs(expected));
    }
    if (!off) {
      m_.residual_count[j] = 0, m_.residual_since[j] = -1;
      if (usable && m_.drive_faulty_since[j] >= 0 && ++m_.agree_count[j] * period_ >= fromSeconds(c_.actuator_clear_s)) m_.drive_faulty_since[j] = -1;
    } else {
      m_.agree_count[j] = 0;
      if (m_.residual_count[j]++ == 0) m_.residual_since[j] = js.stamp_ns();
      if (m_.residual_count[j] >= static_cast<std::uint32_t>(c_.actuator_fault_samples) && m_.drive_faulty_since[j] < 0)
        m_.drive_faulty_since[j] = m_.residual_since[j];
    }
  }
}

std::optional<Time> Supervisor::faultyDrive() const {
  std::optional<Time> onset;
  for (Time since : m_.drive_faulty_since)
    if (since >= 0) keepEarliest(onset, since);
  return onset;
}

std::optional<Time> Supervisor::frozenEncoder() const {
  std::optional<Time> onset;
  for (std::size_t j = 0; j < m_.frozen_count.size(); ++j)
    if (m_.frozen_count[j] >= static_cast<std::uint32_t>(c_.encoder_frozen_samples) &&
        m_.frozen_torque_hi[j] - m_.frozen_torque_lo[j] > c_.encoder_frozen_torque_nm)
      keepEarliest(onset, m_.frozen_since[j]);
  return onset;
}

// The highest less the lowest ground of the map the MPC uses over the
// rectangle around the estimated trunk (relief_*), sampled at the map's
// resolution in the trunk's heading frame; a sample off the map, or ahead of
// the trunk on a cell not steppable, makes it unknown (+inf).
double Supervisor::knownRelief(const Bus& bus, const EstimatedState* est) const {
  constexpr double kUnknown = std::numeric_limits<double>::infinity();
  const TerrainMap* m = t_.terrain ? bus.latest<TerrainMap>(t_.terrain) : nullptr;
  if (!m || !est || est->base_position_size() != 3 || est->base_orientation_size() != 4 || m->origin_size() != 2 ||
      !(m->resolution() > 0.0) || m->size() < 2 || static_cast<std::size_t>(m->height_size()) != static_cast<std::size_t>(m->size()) * m->size())
    return kUnknown;
  const GridGeometry grid{m->size(), m->resolution(), Eigen::Vector2d(m->origin(0), m->origin(1))};
  const MapFrame frame = m->map_frame_size() == 4 ? MapFrame{m->map_frame(0), m->map_frame(1), m->map_frame(2), m->map_frame(3)} : MapFrame{};
  const double w = est->base_orientation(0), x = est->base_orientation(1), y = est->base_orientation(2), z = est->base_orientation(3);
  const double yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  const Eigen::Vector2d base(est->base_position(0), est->base_position(1)), ahead(std::cos(yaw), std::sin(yaw)), left(-ahead.y(), ahead.x());
  const int n_along = static_cast<int>(std::ceil((c_.relief_ahead_m + c_.relief_behind_m) / grid.resolution));
  const int n_side = static_cast<int>(std::ceil(2.0 * c_.relief_side_m / grid.resolution));
  double lo = kUnknown, hi = -kUnknown;
  for (int i = 0; i <= n_along; ++i)
    for (int j = 0; j <= n_side; ++j) {
      const double a = -c_.relief_behind_m + (c_.relief_ahead_m + c_.relief_behind_m) * i / std::max(1, n_along);
      const double b = -c_.relief_side_m + 2.0 * c_.relief_side_m * j / std::max(1, n_side);
      const Eigen::Vector2d p = frame.toMap(base + a * ahead + b * left);
      int row = 0, col = 0;
      if (!grid.cellOf(p.x(), p.y(), row, col)) return kUnknown;
      const int cell = row * grid.size + col;
      const float h = m->height(cell);
      if (!std::isfinite(h)) return kUnknown;
      // Ahead, where a blind robot would step next: a cell not steppable (a gap, an edge — the filled
      // height hides a gap) or never seen (also not steppable) is no ground to walk blind. Behind and
      // under the trunk the feet stand on what the cameras may never have seen.
      if (a >= 0.0 && cell < m->sdf_size() && !(m->sdf(cell) > 0.0f)) return kUnknown;
      lo = std::min<double>(lo, h), hi = std::max<double>(hi, h);
    }
  return hi - lo;
}

void Supervisor::step(TaskContext& ctx) {
  const Bus& bus = ctx.bus();
  const Time now = ctx.now();
  const double dt = toSeconds(period_);

  // What the messages show.
  m_.newest_per_camera.resize(t_.depth.size(), -1);
  for (std::size_t i = 0; i < t_.depth.size(); ++i)
    if (const auto* img = bus.latest<foxglove::RawImage>(t_.depth[i])) {
      const Time stamp = img->timestamp().seconds() * kSecond + img->timestamp().nanos();
      if (stamp > m_.newest_per_camera[i]) watchImage(i, *img, stamp);  // an old frame again is camera_degraded's
      m_.newest_per_camera[i] = std::max<Time>(m_.newest_per_camera[i], stamp);
      m_.newest_image = std::max<Time>(m_.newest_image, stamp);
    }
  if (t_.joints && bus.deliveredCount(t_.joints) > m_.joint_states_seen) {
    m_.joint_states_seen = bus.deliveredCount(t_.joints);
    const JointState& js = *bus.latest<JointState>(t_.joints);
    watchEncoders(js);
    if (t_.joint_command && bus.deliveredCount(t_.joint_command) > m_.joint_commands_seen) {
      m_.joint_commands_seen = bus.deliveredCount(t_.joint_command);
      holdGains(*bus.latest<JointCommand>(t_.joint_command), m_.gains);
    }
    watchDrives(js, t_.joint_command ? bus.latest<JointCommand>(t_.joint_command) : nullptr);
  }
  watchTiming(bus, now);
  const std::optional<Time> payload = watchLoad(bus);
  const std::optional<Time> relocalized = watchMapFrame(bus, now);
  const std::optional<Time> pushed = watchPush(bus, now);
  if (t_.perception)
    if (const auto* p = bus.latest<PerceptionOutput>(t_.perception)) {
      m_.newest_update = std::max<Time>(m_.newest_update, p->stamp_ns());
      if (p->images_used() > 0) m_.newest_fused = std::max<Time>(m_.newest_fused, p->stamp_ns());
    }
  if (t_.status && bus.deliveredCount(t_.status) > m_.statuses_seen) {
    m_.statuses_seen = bus.deliveredCount(t_.status);
    if (bus.latest<MpcStatus>(t_.status)->converged()) {
      m_.streak = 0;
    } else {
      if (m_.streak == 0) m_.first_nonconverged = now;
      ++m_.streak;
    }
  }
  bool reset = false;
  const BaseCommand* cmd = t_.command ? bus.latest<BaseCommand>(t_.command) : nullptr;
  if (cmd && bus.deliveredCount(t_.command) > m_.commands_seen) {
    m_.commands_seen = bus.deliveredCount(t_.command);
    reset = cmd->reset();
  }
  const EstimatedState* est = t_.estimate ? bus.latest<EstimatedState>(t_.estimate) : nullptr;
  const MpcPolicy* policy = t_.policy ? bus.latest<MpcPolicy>(t_.policy) : nullptr;
  const Time policy_t0 = policy ? fromSeconds(policy->t0()) : -1;

  const bool cameras = !t_.depth.empty();
  const double camera_age = cameras ? ageOf(now, m_.newest_image) : 0.0;
  const double map_age = t_.perception ? ageOf(now, m_.newest_fused) : 0.0;
  const double perception_age = t_.perception ? ageOf(now, m_.newest_update) : 0.0;
  const double policy_age = policy ? toSeconds(now - policy_t0) : 0.0;

  std::vector<Condition> active;
  if (cameras && camera_age > c_.camera_timeout_s) active.push_back({conditionName(ConditionId::kCameraLost), Degraded::kMapFrozen, m_.newest_image, c_.frozen_speed});
  else if (const std::optional<Time> silent = silentCamera(now, m_.newest_per_camera, c_.camera_timeout_s))
    active.push_back({conditionName(ConditionId::kCameraDegraded), Degraded::kNominal, *silent, c_.camera_degraded_speed});
  if (const std::optional<Time> drive = faultyDrive())
    active.push_back({conditionName(ConditionId::kActuatorFault), Degraded::kNominal, *drive, c_.actuator_fault_speed});
  if (payload) active.push_back({conditionName(ConditionId::kPayload), Degraded::kNominal, *payload, c_.payload_speed});
  if (const std::optional<Time> slow = earliestRun(m_.timed_slow_bits, m_.timed_slow_since, c_.compute_slow_outputs))
    active.push_back({conditionName(ConditionId::kComputeSlow), Degraded::kNominal, *slow, c_.compute_slow_speed});
  if (pushed) active.push_back({conditionName(ConditionId::kPushed), Degraded::kNominal, *pushed, c_.push_speed});
  if (relocalized) active.push_back({conditionName(ConditionId::kMapRelocalized), Degraded::kNominal, *relocalized, c_.map_jump_speed});
  if (const std::optional<Time> depth = earliestRun(m_.image_bad_bits, m_.image_bad_since, c_.depth_bad_images))
    active.push_back({conditionName(ConditionId::kDepthDegraded), Degraded::kNominal, *depth, c_.depth_degraded_speed});
  if (const std::optional<Time> frozen = frozenEncoder())
    active.push_back({conditionName(ConditionId::kEncoderFrozen), Degraded::kNominal, *frozen, c_.encoder_frozen_speed});
  // Flat known ground (or a stack without perception): blind is safe there.
  const bool map_stale = t_.perception && map_age > c_.map_timeout_s;
  const bool lost = cameras && camera_age > c_.perception_lost_s;
  // The relief is read only where it decides something (a stale map, a lost one, SAFE_STOP): not every tick.
  std::optional<double> relief_read;
  const auto relief = [&] {
    if (!relief_read) relief_read = t_.perception ? knownRelief(bus, est) : 0.0;
    return *relief_read;
  };
  const auto flat = [&] { return relief() <= c_.blind_relief_m; };
  if (map_stale) {
    if (flat()) active.push_back({conditionName(ConditionId::kMapStale), Degraded::kBlind, m_.newest_fused, c_.blind_speed, true});
    else active.push_back({conditionName(ConditionId::kMapStale), Degraded::kMapFrozen, m_.newest_fused, 0.0});
  }
  if (t_.perception && perception_age > c_.perception_timeout_s)
    active.push_back({conditionName(ConditionId::kPerceptionLate), Degraded::kSdfStale, m_.newest_update});
  if (policy && policy_age > c_.policy_timeout_s) active.push_back({conditionName(ConditionId::kPolicyLate), Degraded::kMpcFallback, policy_t0, c_.fallback_speed});
  const bool nonconverged = m_.streak >= static_cast<std::uint32_t>(c_.nonconverged_limit);
  if (nonconverged) active.push_back({conditionName(ConditionId::kMpcNonconverged), Degraded::kMpcFallback, m_.first_nonconverged, c_.fallback_speed});
  const bool mpc_trouble = nonconverged || (policy && policy_age > c_.policy_timeout_s);
  if (!mpc_trouble) m_.fallback_since = -1;
  else if (m_.fallback_since < 0) m_.fallback_since = now;
  if (lost) active.push_back({conditionName(ConditionId::kPerceptionLost), Degraded::kSafeStop, m_.newest_image, std::numeric_limits<double>::infinity(), flat()});
  if (m_.fallback_since >= 0 && toSeconds(now - m_.fallback_since) > c_.fallback_limit_s)
    active.push_back({conditionName(ConditionId::kMpcFailing), Degraded::kSafeStop, m_.fallback_since});

  if (est && est->sensors_inconsistent())
    active.push_back({conditionName(ConditionId::kSensorsInconsistent), Degraded::kNominal, est->sensors_inconsistent_since_ns(), c_.inconsistent_speed});
  if (est && est->contact_distrusted())
    active.push_back({conditionName(ConditionId::kContactImplausible), Degraded::kNominal, est->contact_distrusted_since_ns(), c_.contact_speed});
  if (est && est->feet_slipping()) {
    active.push_back({conditionName(ConditionId::kSlipping), Degraded::kNominal, est->slipping_since_ns(), c_.slip_speed});
    m_.last_slip = now;
  }
  const bool slippery = m_.last_slip >= 0 && toSeconds(now - m_.last_slip) <= c_.slip_hold_s;
  const double friction_scale = slippery ? c_.slip_friction_scale : 1.0;

  Condition wanted{"recovered", Degraded::kNominal, -1};
  for (const Condition& c : active)
    if (c.state > wanted.state) wanted = c;

  bool transition = false;
  const auto enter = [&](const Condition& c) {
    m_.previous = m_.state;
    m_.state = c.state;
    m_.trigger = c.name;
    m_.since = now;
    m_.onset = c.onset;
    m_.milder_since = -1;
    m_.stopped_since = -1;
    transition = true;
  };
  if (m_.state == Degraded::kSafeStop) {
    if (reset && wanted.state != Degraded::kSafeStop) enter(Condition{"reset", wanted.state, -1});
  } else if (wanted.state > m_.state) {
    enter(wanted);
  } else if (wanted.state < m_.state) {
    if (m_.milder_since < 0) m_.milder_since = now;
    if (toSeconds(now - m_.milder_since) >= c_.recover_after_s) enter(wanted);
  } else {
    m_.milder_since = -1;
  }

  // Effects: the strictest limit of the active conditions, ramped.
  const bool safe_stop = m_.state == Degraded::kSafeStop;
  double limit = std::numeric_limits<double>::infinity();
  bool blind = safe_stop && flat();
  for (const Condition& c : active) {
    limit = std::min(limit, c.speed_limit);
    blind = blind || c.blind;
  }
  if (safe_stop) limit = 0.0;
  const double commanded = cmd ? std::hypot(cmd->vx(), cmd->vy()) : 0.0;
  if (std::isfinite(limit)) {
    // A limit starts from what is asked, then ramps down to its value.
    if (m_.speed_limit < 0) m_.speed_limit = std::max(commanded, limit);
    m_.speed_limit = toward(m_.speed_limit, limit, c_.speed_ramp * dt);
  } else if (m_.speed_limit >= 0) {
    m_.speed_limit += c_.speed_ramp * dt;
    if (m_.speed_limit >= commanded) m_.speed_limit = -1.0;  // released once above the command
  }
  m_.weight = toward(m_.weight, blind ? 0.0 : 1.0, c_.weight_ramp * dt);
  if (safe_stop && m_.speed_limit == 0.0 && m_.stopped_since < 0) m_.stopped_since = now;
  // Expired: the policy the motion tracker follows — while it holds one, the
  // one it reported (older than the newest), else the newest — is older than
  // the MPC's horizon. The newest alone would let a held policy run out.
  const WbcDiagnostics* tracked = t_.wbc ? bus.latest<WbcDiagnostics>(t_.wbc) : nullptr;
  const Time tracked_t0 = nonconverged && tracked ? fromSeconds(tracked->policy_t0()) : policy_t0;
  const bool expired = policy && now - tracked_t0 > horizon_;
  // Stopped in SAFE_STOP: the standing controller where the ground is flat or the MPC is failing; on steps the MPC's stance.
  const bool stand = expired || (safe_stop && (mpc_trouble || flat()) && m_.stopped_since >= 0 &&
                                 toSeconds(now - m_.stopped_since) >= c_.stand_after_s);

  SupervisorCommand decision;
  decision.set_speed_limit(m_.speed_limit);
  decision.set_perceptive_weight(m_.weight);
  decision.set_hold_policy(nonconverged);
  decision.set_stand(stand);
  decision.set_stop(m_.speed_limit == 0.0);
  decision.set_friction_scale(friction_scale);
  ctx.publish(t_.decision, decision);

  if (!transition && m_.last_report >= 0 && now - m_.last_report < kReportEvery) return;
  m_.last_report = now;
  SupervisorState s;
  s.set_stamp_ns(now);
  s.set_state(degradedName(m_.state));
  s.set_previous(degradedName(m_.previous));
  s.set_trigger(m_.trigger);
  s.set_since_ns(m_.since);
  s.set_onset_ns(m_.onset);
  s.set_detection_latency_ns(m_.onset >= 0 ? m_.since - m_.onset : -1);
  s.set_speed_limit(m_.speed_limit);
  s.set_perceptive_weight(m_.weight);
  s.set_hold_policy(nonconverged);
  s.set_stand(stand);
  for (const Condition& c : active) s.add_conditions(c.name);
  s.set_camera_age_s(camera_age);
  s.set_map_age_s(map_age);
  s.set_perception_age_s(perception_age);
  s.set_policy_age_s(policy_age);
  s.set_tracked_policy_age_s(policy ? toSeconds(now - tracked_t0) : 0.0);
  s.set_nonconverged_streak(m_.streak);
  if (t_.perception && (map_stale || lost || safe_stop)) s.set_terrain_relief_m(relief());
  if (slippery) s.set_friction_scale(friction_scale);
  ctx.publish(t_.state, s);
}

}  // namespace terrace
