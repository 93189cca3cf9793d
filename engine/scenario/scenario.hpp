#pragma once
// A scenario file, parsed and validated. Everything a run needs besides the
// seed override lives here; the raw text is also stored in every log so a log
// replays without its scenario file.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/latency_model.hpp"
#include "engine/core/time.hpp"

namespace terrace {

// Bad input: names the file, the line (1-based, 0 if unknown) and the key path.
struct ScenarioError : std::runtime_error {
  ScenarioError(const std::string& file, int line, const std::string& key, const std::string& what);
  std::string file, key;
  int line;
  std::string problem;  // `what` alone, without file, line and key
};

struct TerrainFeature {
  enum class Type { Plane, Box, Ramp, Heightfield };
  Type type = Type::Plane;
  // plane
  double height = 0.0;
  // box: centre, size, yaw; ramp: top surface through `origin`, rising at
  // slope_deg along direction_deg, footprint length x width centred on origin
  std::array<double, 3> center{0, 0, 0};
  std::array<double, 3> size{1, 1, 1};
  double yaw_deg = 0.0;
  std::array<double, 3> origin{0, 0, 0};
  double slope_deg = 0.0, direction_deg = 0.0, length = 4.0, width = 4.0;
  // heightfield: rows x cols samples, row-major, x along columns
  std::array<double, 2> hf_origin{0, 0};  // corner (min x, min y)
  double resolution = 0.04;
  int rows = 0, cols = 0;
  std::vector<double> heights;
};

struct Terrain {
  double friction = 0.8;
  double contact_erp = 0.2;
  double contact_cfm = 1e-5;
  std::vector<TerrainFeature> features;
};

struct InitialState {
  std::array<double, 3> base_position{0, 0, 0.3};
  std::array<double, 3> base_rpy_deg{0, 0, 0};
  std::string posture = "crouch";                 // crouch | stand | explicit
  std::array<double, 12> joint_positions{};       // used when posture == explicit
};

struct CommandPoint {
  Time t = 0;
  double base_height = 0.48;
  double vx = 0.0, vy = 0.0, yaw_rate = 0.0;  // base frame [m/s], [rad/s]
  bool reset = false;  // the operator's reset (leaves SAFE_STOP)
};

// The degradation state machine's thresholds (`supervisor:`; seed §67.9 and
// DESIGN.md's table; engine/supervisor/supervisor.hpp has the rules).
struct SupervisorConfig {
  double camera_timeout_s = 0.5;       // no depth image from any camera → MAP_FROZEN
  double map_timeout_s = 1.0;          // no update fused an image → BLIND
  double perception_timeout_s = 0.15;  // no perception update (watchdog: period + latency + margin) → SDF_STALE
  double policy_timeout_s = 0.025;     // newest policy older (2.5 MPC periods) → MPC_FALLBACK
  int nonconverged_limit = 3;          // consecutive non-converged solves → MPC_FALLBACK
  double perception_lost_s = 3.0;      // no depth image that long: all perception lost → SAFE_STOP
  double fallback_limit_s = 1.0;       // MPC_FALLBACK that long: repeated failure → SAFE_STOP
  double recover_after_s = 0.2;        // hysteresis: a milder state only after this long
  double frozen_speed = 0.3, blind_speed = 0.3, fallback_speed = 0.2;  // [m/s] limits
  double contact_speed = 0.3;          // [m/s] while a contact switch is distrusted (the estimator's plausibility)
  double slip_speed = 0.3;             // [m/s] while a foot slides on the ground (the estimator's slip verdict)
  // The ground is more slippery than the MPC and the WBC assume: their friction
  // coefficient at this share from a slip until slip_hold_s after the last one.
  // 0.2 of the configured 0.6: a trot at 0.5 m/s does not slip on μ = 0.15 (its
  // peak traction ratio is below), so a slip says the ground gives less.
  double slip_friction_scale = 0.2, slip_hold_s = 3.0;
  double camera_degraded_speed = 0.3;  // [m/s] while one camera is silent (camera_timeout_s) and another still sees
  int encoder_frozen_samples = 8;      // joint readings in a row repeated bit for bit (20 ms at 400 Hz) → encoder_frozen
  double encoder_frozen_torque_nm = 0.05;  // ... while the drive's measured torque moved by more (5 torque resolutions)
  int actuator_fault_samples = 20;     // joint states in a row with a drive's torque off its law (50 ms at 400 Hz) → actuator_fault
  double actuator_residual_nm = 3.0;   // [N m] ... off by more than this (the one-step lag of the law, kp Δq, stays under 1 N m)
  double actuator_residual_share = 0.3;  // ... and by more than this share of the expected torque
  double actuator_clear_s = 0.5;       // [s] a drive found off is trusted again after following its law this long
  double actuator_fault_speed = 0.2;   // [m/s] while a drive is off its law
  double encoder_frozen_speed = 0.2;   // [m/s] while an encoder is frozen: its leg's kinematics are wrong, worse than a distrusted contact (0.3); MPC_FALLBACK's
  int compute_window = 10;             // a task's last outputs judged for compute_slow
  int compute_slow_outputs = 3;        // ... this many of them late or after a stretched release → compute_slow
  double compute_slow_speed = 0.3;     // [m/s] while compute is slow: the policies and maps come later than the schedule allows
  double payload_window_s = 0.8;       // [s] the feet's normal forces averaged (a trot cycle)
  double payload_kg = 5.0;             // [kg] carried above the robot's own mass → payload (nominal courses read within ±3.3 kg)
  double payload_speed = 0.3;          // [m/s] while carrying a payload: the drives have less torque left
  double inconsistent_speed = 0.3;     // [m/s] while the estimator's sensors disagree (its state is less sure)
  // depth_degraded (engine/supervisor/image_quality.hpp): an image is bad when its
  // roughness is over depth_noisy_factor or under depth_smooth_factor times the
  // camera's noise model (3.0 σ), or when depth_holes_share of its pixels went dark
  // since the camera's previous image; a camera is degraded when depth_bad_images of
  // its last depth_window images were bad.
  double depth_noisy_factor = 3.0;     // the noise's σ about 3x the model's (nominal: 1.0-1.1x)
  double depth_smooth_factor = 0.65;   // the courses read ≥ 1.0x; a 7 px blur 0.56x
  double depth_holes_share = 0.08;     // nominal ≤ 0.062 (stairs_18), 12 patches of 6 px: 0.12-0.16
  int depth_window = 5, depth_bad_images = 3;
  double depth_degraded_speed = 0.3;   // [m/s] while a camera's depth is degraded: the map it feeds is less sure
  // map_relocalized: the localization's map frame moved between two of its
  // messages by more than map_jump_m or map_jump_deg (a loop closure, a jump):
  // held map_jump_hold_s, three time constants of the MPC's map-frame blend.
  double map_jump_m = 0.01, map_jump_deg = 0.25, map_jump_hold_s = 1.5;
  double map_jump_speed = 0.3;         // [m/s] while the MPC's map frame blends toward the moved one
  // pushed (engine/supervisor/wrench_observer.hpp): the external force's
  // horizontal part, low-passed with push_tau_s, above push_force_n (the
  // courses read ≤ 54 N; 100 N for 0.2 s reads 86 N).
  double push_force_n = 65.0, push_tau_s = 0.1;
  double push_speed = 0.3;             // [m/s] while pushed
  double speed_ramp = 0.5;             // [m/s²]
  double weight_ramp = 2.0;            // [1/s]: 1 → 0 in 0.5 s
  double stand_after_s = 1.0;          // SAFE_STOP: stand once stopped this long
  // The known map's relief (highest less lowest ground) over a rectangle
  // relief_behind_m behind to relief_ahead_m ahead of the trunk, ± relief_side_m
  // (the feet and the stopping distance): at most blind_relief_m (a third of the
  // blind swing's 8 cm apex), a stale map lets the MPC run blind; above, or
  // unknown, the robot stops on the frozen map and SAFE_STOP keeps it.
  double blind_relief_m = 0.03;
  double relief_ahead_m = 1.0, relief_behind_m = 0.5, relief_side_m = 0.35;
};

struct ControllerConfig {
  std::string type = "stand";   // stand | mpc
  double kp = 300.0;            // joint impedance [N m / rad] (mpc: PD on the planned joints, on top of the WBC)
  double kd = 8.0;              // [N m s / rad]
  double stand_up_duration = 2.0;  // [s] (stand)
  std::string gait = "trot";    // mpc: trot | stance
  double gait_cycle = 0.8;      // [s]
  double friction = 0.7;        // μ the MPC and WBC assume
  // mpc: "scheduled": stance exactly as the gait says. "measured": touch-down
  // from measurement (an early contact ends the swing, a late foot keeps
  // reaching down; ContactSchedule) — measured on the courses as worse
  // (docs/history/BENCHMARKS-journal-2026.md), so not the default.
  std::string touch_down = "scheduled";
  // mpc: gain of the integral action on the commanded twist [1/s] (the
  // planner's TrackingIntegral); 0: none.
  double tracking_integral = 2.0;
  // mpc: how far the reference heading (the command's yaw rate integrated
  // since motion began; HeadingHold) may lead the measured yaw [rad]; 0: the
  // reference starts at the measured yaw. Off by default: measured as worse on
  // the stairs (docs/history/BENCHMARKS-journal-2026.md).
  double heading_hold = 0.0;
  // mpc: what /estimation/state carries. "estimate": the Kalman filter on the
  // sensors; "ground_truth": the simulator's state (debugging only; the
  // ground-truth rate then defaults to the estimator's).
  std::string state_source = "estimate";
  // mpc: time constant of the exponential blend of the map frame the MPC
  // queries the map through toward the localization's newest (seed §67.9:
  // after a loop closure the terrain never jumps) [s]; 0: taken at once.
  double map_frame_blend_s = 0.5;
};

struct TaskTiming {
  double rate_hz = 0.0;
  double phase_ms = 0.0;  // the first release, after 0
  LatencyModel latency;   // drawn per release (engine/core/latency_model.hpp)
};

// The deployed schedule. Latencies by default: the seed's latency table
// (§67.9), ANYmal D's measured range per module, drawn uniformly per release
// — point cloud 5–8 ms, elevation map 10–15 ms + steppability, segmentation
// and SDF 5–8 ms, MPC 5–10 ms, WBC 1–2 ms. Phases: the cameras expose at 0;
// perception is released 8 ms later (the point cloud's longest latency), so
// it fuses the frame just taken; the MPC at 2 ms past each 10 ms, so it takes
// the update perception finishes at 23–31 ms at its release at 32 ms. A depth
// image then reaches the joint commands in 38.5–44.5 ms (the seed's measured
// 30–45 ms; the 50 ms budget is a requirement). `timing: {file: ...}` takes
// the latencies from `terrace calibrate`.
struct Timing {
  TaskTiming physics{2000.0};
  TaskTiming sensors{400.0};
  TaskTiming controller{400.0, 0.0, LatencyModel::uniform(1'000'000, 2'000'000)};
  TaskTiming commands{100.0};
  TaskTiming estimator{400.0};
  TaskTiming mpc{100.0, 2.0, LatencyModel::uniform(5'000'000, 10'000'000)};
  TaskTiming cameras{20.0, 0.0, LatencyModel::uniform(5'000'000, 8'000'000)};  // depth image → point cloud
  TaskTiming perception{20.0, 8.0, LatencyModel::uniform(15'000'000, 23'000'000)};  // elevation map + analysis
  std::string file;  // the calibration file the latencies came from, resolved ("" none)
  std::string file_text;

  // Every task's timing by its name in `timing:` (the engine's task name).
  using Entry = std::pair<const char*, TaskTiming Timing::*>;
  static const std::array<Entry, 8>& tasks() {
    static const std::array<Entry, 8> t = {{{"physics", &Timing::physics},
                                            {"sensors", &Timing::sensors},
                                            {"controller", &Timing::controller},
                                            {"commands", &Timing::commands},
                                            {"estimator", &Timing::estimator},
                                            {"mpc", &Timing::mpc},
                                            {"cameras", &Timing::cameras},
                                            {"perception", &Timing::perception}}};
    return t;
  }
};

struct SensorNoise {
  double imu_gyro_stddev = 0.002;     // rad/s
  double imu_accel_stddev = 0.02;     // m/s^2
  double imu_orientation_stddev = 0.001;  // rad
  double encoder_position_stddev = 0.0;       // rad, on top of quantization
  double encoder_resolution = 2.396844980841822e-05;  // rad: an 18-bit absolute encoder (2 pi / 2^18)
  double encoder_velocity_stddev = 0.01;      // rad/s
  double torque_resolution = 0.01;            // N m, the drive's torque sensing
};

// A depth camera on the trunk. The camera body frame (x forward, y left, z up)
// sits at `position` in the base frame, rotated by roll-pitch-yaw (ZYX,
// degrees; positive pitch looks down); it renders along its x axis.
struct CameraSpec {
  std::string name;  // topic /sensors/depth/<name>
  std::array<double, 3> position{0.3, 0.0, 0.0};
  std::array<double, 3> rpy_deg{0.0, 30.0, 0.0};
  int width = 64, height = 48;
  double hfov_deg = 87.0, vfov_deg = 58.0;  // Intel RealSense D435 depth FOV
  double near = 0.1, far = 5.0;            // [m]
  double noise_stddev_per_m2 = 0.0;        // σ = this · z² [m]
  double dropout = 0.0;                    // probability a pixel returns nothing
  int line = 0;
};

// The perception layer (seed §67.3–67.5). Absent: no cameras, no perception task.
struct PerceptionSpec {
  bool enabled = false;
  std::vector<CameraSpec> cameras;
  double max_slope_deg = 30.0, max_roughness = 0.05, max_step_height = 0.15;  // seed §67.3 defaults
  double sdf_vertical_margin = 0.02;  // [m] obstacles raised (seed §67.4)
  int sdf_dilation_cells = 1;
  double sdf_smoothing_sigma = 0.0;  // [cells], 0 = off
  double nominal_height = 0.48;      // [m] torso above the foot planes (seed §67.5)
  // /perception/map carries every map_every-th update's layers (the first one
  // included); /perception/snapshot, with the layers' hash, carries every update.
  int map_every = 1;
  double stale_after_s = 1.0;  // MAP_STALE when no cell was updated for longer (DESIGN.md)
  // The MPC solves against the newest snapshot with its perceptive terms on;
  // false: the same cameras and perception, the blind MPC (the baseline).
  bool use_in_mpc = true;
};

// One entry of the fault plan (`faults:`); the types, their targets and
// parameters are fault_injection/fault_types.hpp's table.
struct FaultSpec {
  std::string type;
  std::string target;
  Time start = 0;
  Time duration = 0;
  // Every parameter of the type, in the table's order, defaults filled in.
  std::vector<std::pair<std::string, std::vector<double>>> params;
  int line = 0;  // where it was declared, for messages
  double param(std::string_view name, std::size_t i = 0) const {
    for (const auto& [n, v] : params)
      if (n == name) return v.at(i);
    throw std::out_of_range("fault " + type + ": no parameter " + std::string(name));
  }
};

// A pass/fail criterion of the run, evaluated by the run itself
// (engine/harness/criteria.hpp; docs/CAMPAIGNS.md lists the types). `value` is
// compared with `limit`; the error criteria look only at samples inside
// [from, until] and at least `settle` after each command change, optionally
// averaged over `average` seconds.
struct CriterionSpec {
  std::string type;            // see kCriterionTypes
  std::string name;            // unique in the scenario; default: the type
  double limit = 0.0;          // goal: max_time [s]; no_trunk_contact: max_count
  Time from = 0, until = -1;   // until < 0: the end of the run
  double settle = 0.0;         // [s]
  double average = 0.0;        // [s], 0 = every sample as it is
  // goal: the trunk's (x, y) inside these bounds and, if given, the polygon
  double x_min = -1e300, x_max = 1e300, y_min = -1e300, y_max = 1e300;
  std::vector<std::array<double, 2>> polygon;
  int line = 0;
};

// The criterion types and the keys each takes besides `type` and `name`.
struct CriterionType {
  const char* type;
  std::vector<const char*> keys;
  bool limit_required;
};
extern const std::vector<CriterionType> kCriterionTypes;

// A value drawn from the run's seed: a `variations:` entry (uniform in
// [lo, hi], log-uniform in [lo, hi] or one of `choice`, written into the
// scenario at `key`), or a distribution written in place of a fault's start,
// duration, target or parameter (`start: {uniform: [3, 6]}`; `in_fault_plan`).
// One stream (deriveSeed(seed, "variations")), one draw each: the
// `variations:` list first, then the fault plan's, in document order.
struct VariationSpec {
  std::string key;
  bool uniform = true;
  bool log_uniform = false;  // with uniform: exp of a uniform draw in [ln lo, ln hi]
  double lo = 0.0, hi = 0.0;
  std::vector<std::string> choice;  // YAML scalars
  bool in_fault_plan = false;
  std::string origin_file;  // where it was written, for messages ("": the scenario)
  int line = 0;
};
struct DrawnVariation {
  std::string key;
  std::string value;   // as written into the scenario (YAML scalar)
  bool numeric = false;
};

// A change to the scenario before it is parsed: `key` (a.b[1].c) set to the
// YAML `value`, or with `append`, the YAML list `value` appended to the list at
// `key`. Errors in what it wrote name origin_file:origin_line (a campaign file;
// empty: the scenario, line 0: the command line).
struct ScenarioOverride {
  std::string key, value;
  bool append = false;
  std::string origin_file;
  int origin_line = 0;
};

struct LoadOptions {
  std::optional<std::uint64_t> seed;        // replaces the file's seed (variations draw from it)
  std::vector<ScenarioOverride> overrides;  // applied in order, before the variations
  // The text of the scenario's `timing.file` as a log recorded it (replay and
  // resume); unset: read from the file, relative to the scenario.
  std::optional<std::string> timing_file_text;
};

struct Limits {
  double min_base_height = 0.18;  // trunk origin above the terrain under it [m]
  double max_tilt_deg = 60.0;
};

struct Scenario {
  std::string path;  // as given
  // The file's bytes; with overrides, the overridden document (emitted YAML),
  // so a log's stored scenario replays without them.
  std::string text;
  std::string name;
  std::string description;
  std::string robot;  // resolved path to the URDF
  std::string robot_ref;  // as written in the file
  Time duration = 0;
  std::uint64_t seed = 0;
  Terrain terrain;
  InitialState initial;
  std::vector<CommandPoint> commands;
  ControllerConfig controller;
  Timing timing;
  SensorNoise noise;
  std::vector<FaultSpec> faults;
  Limits limits;
  PerceptionSpec perception;
  SupervisorConfig supervisor;
  double ground_truth_rate_hz = 100.0;
  // The localization's map-to-odom transform (/localization/map_frame), at
  // this rate; 0: none. A simulation's localization is perfect (identity), so
  // it exists only where a map_frame_jump fault needs it to jump.
  double localization_rate_hz = 0.0;
  std::vector<CriterionSpec> criteria;  // no_fall first, always
  std::vector<VariationSpec> variation_specs;
  std::vector<VariationSpec> fault_draws;  // the fault plan's distributions (in_fault_plan), in document order
  std::vector<DrawnVariation> variations;  // drawn from `seed`: the variations', then the fault plan's
};

// Parses and validates. `text_override` parses given bytes as if they were the
// file (replay and resume read the scenario stored in a log or snapshot); the
// robot path still resolves relative to `path`'s directory.
Scenario loadScenario(const std::string& path, const LoadOptions& options = {});
Scenario parseScenario(const std::string& path, const std::string& text, const LoadOptions& options = {});

// The scenario document without what does not change a run (criteria,
// description), in a canonical form: two texts that give the same run give the
// same string. A text that is not YAML is returned as it is.
std::string behaviourOfScenario(const std::string& text);

// "terrain.features[1].size[2]" -> {"terrain", "features", 1, "size", 2}; empty
// on a malformed key.
struct KeyStep {
  std::string name;  // a mapping key, or empty for an index
  int index = -1;
};
std::vector<KeyStep> splitKeyPath(const std::string& key);

}  // namespace terrace
