#pragma once
// The degradation state machine (seed §67.9, DESIGN.md), a 400 Hz task of the
// mpc stack. It watches only what the stack's messages show — the depth
// images' stamps, the perception updates, the MPC's policies and statuses —
// and decides what the MPC and the MRT do (/supervisor/command) and reports
// it (/supervisor/state).
//
// Conditions, each with its onset measured as the last good sample:
//   camera_lost      no depth image from any camera for > camera_timeout_s   → MAP_FROZEN, speed ≤ frozen_speed
//   map_stale        no perception update fused an image for > map_timeout_s → where the known map under and ahead of the
//                    robot is flat (relief ≤ blind_relief_m): BLIND, perceptive weight → 0, speed ≤ blind_speed;
//                    elsewhere (or unknown): MAP_FROZEN with the speed → 0, the frozen map kept, the MPC stopping in stance
//   perception_late  no perception update for > perception_timeout_s        → SDF_STALE (the MPC keeps the previous SDF)
//   policy_late      newest policy older than policy_timeout_s               → MPC_FALLBACK, speed ≤ fallback_speed
//   mpc_nonconverged nonconverged_limit solves in a row not converged        → MPC_FALLBACK, the MRT holds its last converged policy
//   perception_lost  no depth image for > perception_lost_s                  → SAFE_STOP
//   mpc_failing      MPC_FALLBACK for > fallback_limit_s                     → SAFE_STOP
//   contact_implausible  the estimator distrusts a contact switch             → (state kept) speed ≤ contact_speed
//   slipping         the estimator finds a foot sliding while its load cell reads weight → (state kept) speed ≤ slip_speed,
//                    and the MPC and the WBC plan with slip_friction_scale of their friction coefficient until
//                    slip_hold_s after the last slide
//   camera_degraded  one camera (not every one) silent for > camera_timeout_s → (state kept: the others still feed the map) speed ≤ camera_degraded_speed
//   encoder_frozen   a joint's position and velocity readings repeat bit for bit for encoder_frozen_samples
//                    while its drive's measured torque changes by > encoder_frozen_torque_nm → (state kept) speed ≤ encoder_frozen_speed
//   actuator_fault   a drive's measured torque off the impedance law it was sent (clamped at its effort) by more than
//                    max(actuator_residual_nm, actuator_residual_share × expected) for actuator_fault_samples, held until it
//                    follows its law again for actuator_clear_s (a weak drive is off only while asked for much) → (state kept) speed ≤ actuator_fault_speed
//   compute_slow     of a task's last compute_window outputs (the estimator's, perception's, the MPC's, the
//                    controller's), compute_slow_outputs or more came later after their release than the deployed
//                    timing's largest latency allows (plus one supervisor tick), or after a release interval
//                    over 1.5 periods (a stretched or dropped release) → (state kept) speed ≤ compute_slow_speed
//   payload          the feet's measured normal forces over payload_window_s (a gait cycle: the trunk's vertical
//                    acceleration averages out) carry more than payload_kg above the robot's own weight
//                    → (state kept) speed ≤ payload_speed
//   sensors_inconsistent  the estimator's innovations inconsistent (a sensor disagrees with the others)
//                    → (state kept) speed ≤ inconsistent_speed
//   depth_degraded   depth_bad_images of a camera's last depth_window images too rough (noise), too smooth
//                    (blur) or newly dark in patches (sunlight), image_quality.hpp → (state kept) speed ≤ depth_degraded_speed
//   pushed           the external force on the trunk (wrench_observer.hpp: the IMU's specific force against the legs'
//                    measured torques), horizontal, low-passed over push_tau_s, above push_force_n → (state kept) speed ≤ push_speed
//   map_relocalized  the localization's map frame moved by more than map_jump_m / map_jump_deg between two of its
//                    messages, for map_jump_hold_s after (the MPC blends toward it) → (state kept) speed ≤ map_jump_speed
// A speed limit at 0 asks the MPC to stop: its swings end and the feet stay on
// their footholds (SupervisorCommand.stop). SAFE_STOP takes the perceptive
// terms away and hands over to the standing controller only on flat known
// ground or when the MPC itself fails; on steps the MPC holds the stance on the
// frozen map.
// The state is the most severe active condition's (NOMINAL < SDF_STALE <
// MAP_FROZEN < BLIND < MPC_FALLBACK < SAFE_STOP); a more severe one is taken
// at once, a milder one once it has held for recover_after_s. SAFE_STOP
// (speed → 0, weight → 0, then the standing controller) is left only on a
// command with `reset`. A policy past its horizon puts the standing controller
// in charge in any state. Speed limit and weight ramp (speed_ramp,
// weight_ramp): no step in what the MPC is asked.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/archive.hpp"
#include "engine/control/drive_gains.hpp"
#include "engine/core/engine.hpp"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/robot/robot_model.hpp"
#include "engine/scenario/scenario.hpp"
#include "engine/msgs/foxglove/RawImage.pb.h"
#include "engine/supervisor/vocabulary.hpp"

namespace terrace {

// A task's output stream the supervisor times (compute_slow), by each message's
// publish time (its task's release) and when it was delivered.
struct TimedStream {
  TopicId topic = 0;
  Time period = 0;       // the task's nominal period
  Time max_latency = 0;  // the largest latency the deployed timing model draws
};

struct SupervisorTopics {
  std::vector<TopicId> depth;      // the cameras' images (empty: no perception)
  std::vector<double> depth_noise; // each camera's noise model σ (σ z² per pixel) [1/m]; ≤ 0: its roughness not judged
  TopicId perception = 0;          // /perception/snapshot
  TopicId terrain = 0;             // /perception/terrain (internal): the map the MPC uses, its relief
  TopicId map_frame = 0;           // /localization/map_frame (where published): its jumps
  TopicId policy = 0, status = 0;  // /mpc/policy, /mpc/status
  TopicId estimate = 0;            // /estimation/state (contact plausibility)
  TopicId wbc = 0;                 // /control/wbc_status: the policy the motion tracker follows
  TopicId joints = 0;              // /sensors/joint_state: frozen encoders, the drives' measured torques
  TopicId joint_command = 0;       // /control/joint_command: the impedance law each drive was sent
  TopicId contacts = 0;            // /sensors/foot_contact: the feet's normal forces (payload)
  TopicId imu = 0;                 // /sensors/imu: the specific force and attitude (pushed)
  const RobotModel* model = nullptr;  // the URDF's kinematics and masses (pushed); null: no push check
  double mass = 0.0;               // the robot's own mass [kg] (the URDF's)
  std::vector<double> effort;      // each joint's effort limit [N m] (the URDF's); empty: no actuator check
  std::vector<TimedStream> timed;  // the tasks' outputs compute_slow watches
  TopicId command = 0;             // /command/base (reset)
  TopicId state = 0;               // out: /supervisor/state
  TopicId decision = 0;            // out: /supervisor/command (internal)
};

struct SupervisorMemory {
  Degraded state = Degraded::kNominal;
  Degraded previous = Degraded::kNominal;
  std::string trigger;
  Time since = 0, onset = -1;
  Time milder_since = -1;        // when the wanted state first became milder than the current
  Time fallback_since = -1;      // MPC_FALLBACK's entry (mpc_failing)
  Time stopped_since = -1;       // SAFE_STOP with the speed limit at 0
  Time newest_image = -1, newest_update = -1, newest_fused = -1;
  std::vector<Time> newest_per_camera;  // each camera's newest image stamp (t_.depth's order)
  // Per camera: its previous image's valid pixels, its last images' verdicts
  // (bit k: the k-th newest was bad) and the first bad one's stamp in the window.
  std::vector<std::vector<std::uint8_t>> image_valid;
  std::vector<std::uint32_t> image_bad_bits;
  std::vector<Time> image_bad_since;
  // Each joint's last reading, how many in a row repeated it bit for bit (and
  // the first repeat's stamp), and its drive torque's range over the repeats.
  std::uint64_t joint_states_seen = 0;
  std::vector<float> joint_position, joint_velocity, frozen_torque_lo, frozen_torque_hi;
  std::vector<std::uint32_t> frozen_count;
  std::vector<Time> frozen_since;
  // The drives' impedance law as last sent (gains held as the drives hold
  // them), and each drive's torque residual run: samples in a row off, since.
  std::uint64_t joint_commands_seen = 0;
  DriveGains gains;
  std::vector<std::uint32_t> residual_count, agree_count;  // samples in a row off / on its law
  std::vector<Time> residual_since;
  std::vector<Time> drive_faulty_since;  // a drive found off (latched until it agrees again for actuator_clear_s); -1 none
  // Per timed stream: messages seen, the newest's release, the last outputs'
  // lateness (bit k: the k-th newest was slow) and the release of the first
  // slow output while any is in the window.
  std::vector<std::uint64_t> timed_seen;
  std::vector<Time> timed_release, timed_slow_since;
  std::vector<std::uint32_t> timed_slow_bits;
  // The feet's summed normal force over the last payload window (a ring, the
  // newest at force_next - 1) and when the load first rose above half the limit.
  std::uint64_t contacts_seen = 0;
  std::vector<float> force_ring;
  std::uint64_t force_next = 0;
  Time load_rising_since = -1;
  Time payload_since = -1;  // the payload condition's onset while it holds, else -1
  // The external force's horizontal part, low-passed (push_tau_s), and when it
  // rose above half push_force_n (the onset) and whether it is above it now.
  std::uint64_t pushes_seen = 0;
  std::array<double, 2> push_force{0.0, 0.0};
  Time push_rising_since = -1, push_since = -1;
  // The localization's last map frame (x, y, z, yaw; empty before the first),
  // its stamp, and the last jump: when it was seen and the frame before it.
  std::uint64_t frames_seen = 0;
  std::vector<double> map_frame;
  Time map_frame_stamp = -1, jump_seen = -1, jump_onset = -1;
  Time last_slip = -1;           // the last tick a foot was slipping
  Time first_nonconverged = -1;  // of the current streak
  std::uint64_t statuses_seen = 0, commands_seen = 0;
  std::uint32_t streak = 0;
  double speed_limit = -1.0;     // < 0: no limit in force
  double weight = 1.0;
  Time last_report = -1;
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("supervisor");
    a(s.state, s.previous, s.trigger, s.since, s.onset, s.milder_since, s.fallback_since, s.stopped_since, s.newest_image,
      s.newest_update, s.newest_fused, s.newest_per_camera, s.image_valid, s.image_bad_bits, s.image_bad_since, s.joint_states_seen, s.joint_position, s.joint_velocity,
      s.frozen_torque_lo, s.frozen_torque_hi, s.frozen_count, s.frozen_since, s.joint_commands_seen, s.gains,
      s.residual_count, s.agree_count, s.residual_since, s.drive_faulty_since, s.timed_seen, s.timed_release,
      s.timed_slow_since, s.timed_slow_bits, s.contacts_seen, s.force_ring, s.force_next, s.load_rising_since, s.payload_since, s.pushes_seen, s.push_force, s.push_rising_since, s.push_since, s.frames_seen, s.map_frame, s.map_frame_stamp, s.jump_seen, s.jump_onset, s.last_slip, s.first_nonconverged, s.statuses_seen,
      s.commands_seen, s.streak, s.speed_limit, s.weight, s.last_report);
  }
};

class Supervisor {
 public:
  // period: the task's (the ramps' step); mpc_horizon: a policy older is expired.
  Supervisor(const SupervisorConfig& config, const SupervisorTopics& topics, Time period, Time mpc_horizon);
  void step(TaskContext& ctx);
  const SupervisorMemory& memory() const { return m_; }
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.m_);
  }

 private:
  void watchEncoders(const JointState& js);
  void watchDrives(const JointState& js, const JointCommand* cmd);
  void watchTiming(const Bus& bus, Time now);
  void watchImage(std::size_t camera, const foxglove::RawImage& img, Time stamp);
  std::optional<Time> watchMapFrame(const Bus& bus, Time now);
  std::optional<Time> watchPush(const Bus& bus, Time now);  // the onset of a push, if one acts  // the onset of a recent jump, if one is  // the onset of the earliest degraded camera's bad images, if one is
  std::optional<Time> watchLoad(const Bus& bus);  // the onset of a payload, if one is carried
  std::optional<Time> faultyDrive() const;  // the onset of the longest-off drive, if one is
  std::optional<Time> frozenEncoder() const;  // the onset of the longest-frozen encoder, if one is
  double knownRelief(const Bus& bus, const EstimatedState* est) const;  // +inf: unknown
  SupervisorConfig c_;
  SupervisorTopics t_;
  Time period_, horizon_;
  SupervisorMemory m_;
};

}  // namespace terrace
