#pragma once
// The fault types a scenario's `faults:` list may name — one entry per type:
// what it acts on, its targets and its parameters (defaults and ranges). The
// scenario parser validates a plan against this table (an unknown type,
// target or parameter names file, line and key); FaultInjector implements
// each entry (fault_injector.cpp, one class per type, found by name).
// Header-only data: the parser needs no link to the injector.
#include <string_view>
#include <limits>
#include <vector>

namespace terrace {

// What a fault's target names.
enum class FaultTarget {
  kBase,     // "base"
  kCamera,   // a camera's name or "all"
  kSensor,   // "imu", "encoders", "contacts", "cameras" or a camera's name
  kImu,      // "gyro" or "accel"
  kJoint,    // a joint's name (LF_HAA … RH_KFE) or "all"
  kLeg,      // LF, RF, LH, RH or "all"
  kTask,     // a stack task (estimator, perception, mpc, controller) or "all"
  kMpc,      // "mpc"
  kPerception,  // "perception"
};

struct FaultParamSpec {
  const char* name;
  int size;  // 1: a number; 3: a list of three
  double fallback, lo, hi;
  const char* unit;
  // The value at which the parameter has no effect (what `terrace minimize`
  // shrinks a magnitude toward); NaN: none (a shape, or the scenario's own value).
  double neutral = std::numeric_limits<double>::quiet_NaN();
};

struct FaultTypeSpec {
  const char* type;
  const char* kind;  // sensor | timing | estimation | actuator | environment (SOTIF trigger)
  FaultTarget target;
  const char* default_target;
  std::vector<FaultParamSpec> params;
  const char* doc;
  // The supervisor conditions (engine/supervisor/vocabulary.hpp) that answer
  // this fault: a requirement's reaction counts only when one of them is
  // reported. Empty: no detector (the fault is judged by its consequences).
  std::vector<const char*> detected_by = {};
};

inline const std::vector<FaultTypeSpec>& faultTypes() {
  static const std::vector<FaultTypeSpec> types = {
      {"push", "environment", FaultTarget::kBase, "base", {{"force", 3, 0.0, -1e4, 1e4, "N, world", 0.0}},
       "a constant force on the trunk", {"pushed"}},
      {"camera_dropout", "sensor", FaultTarget::kCamera, "all", {}, "no images from the camera(s)", {"camera_lost", "camera_degraded", "map_stale", "perception_lost"}},
      {"depth_noise", "sensor", FaultTarget::kCamera, "all", {{"stddev_per_m2", 1, 0.01, 0.0, 1.0, "m/m²", 0.0}},
       "extra depth noise, σ = k·z² (stereo), on every valid pixel", {"depth_degraded"}},
      {"sunlight_holes", "sensor", FaultTarget::kCamera, "all",
       {{"patches", 1, 6.0, 0.0, 1000.0, "per image", 0.0}, {"radius_px", 1, 8.0, 1.0, 200.0, "px"}},
       "random round patches of invalid depth (saturated stereo)", {"depth_degraded"}},
      {"motion_blur", "sensor", FaultTarget::kCamera, "all",
       {{"length_px", 1, 9.0, 1.0, 100.0, "px", 1.0}, {"angle_deg", 1, 90.0, -180.0, 180.0, "° in the image (90: vertical)"}},
       "depth smeared along the image motion: each pixel the mean of the valid depths on a segment through it; a segment across an edge (neighbouring samples > 10 % apart in depth) reads invalid", {"depth_degraded"}},
      {"stale_image", "sensor", FaultTarget::kCamera, "all", {},
       "the frame before the fault repeated with its old stamp", {"camera_lost", "camera_degraded", "map_stale", "perception_lost"}},
      {"sensor_delay", "sensor", FaultTarget::kSensor, "imu", {{"delay_ms", 1, 20.0, 0.0, 2000.0, "ms", 0.0}},
       "messages delivered late (stamps honest)", {"sensors_inconsistent"}},
      {"imu_bias", "sensor", FaultTarget::kImu, "gyro", {{"bias", 3, 0.0, -100.0, 100.0, "rad/s or m/s², base", 0.0}},
       "a constant bias", {"sensors_inconsistent"}},
      {"imu_drift", "sensor", FaultTarget::kImu, "gyro", {{"rate", 3, 0.0, -10.0, 10.0, "rad/s² or m/s³, base", 0.0}},
       "a bias growing linearly from the onset", {"sensors_inconsistent"}},
      {"imu_noise", "sensor", FaultTarget::kImu, "gyro", {{"stddev", 1, 0.05, 0.0, 100.0, "rad/s or m/s²", 0.0}},
       "extra white noise per sample", {"sensors_inconsistent"}},
      {"encoder_noise", "sensor", FaultTarget::kJoint, "all", {{"stddev", 1, 0.01, 0.0, 1.0, "rad", 0.0}},
       "extra white noise on the joint position", {"sensors_inconsistent"}},
      {"encoder_stuck", "sensor", FaultTarget::kJoint, "LF_KFE", {}, "position and velocity frozen at the onset", {"encoder_frozen"}},
      {"contact_false", "sensor", FaultTarget::kLeg, "LF", {}, "the contact switch reads contact", {"contact_implausible"}},
      {"contact_missing", "sensor", FaultTarget::kLeg, "LF", {}, "the contact switch reads no contact", {"contact_implausible"}},
      {"estimator_drift", "estimation", FaultTarget::kBase, "base",
       {{"yaw_rate_deg_s", 1, 2.0, -90.0, 90.0, "°/s", 0.0}},
       "the IMU's attitude output drifts in yaw from the onset (a heading the estimator cannot correct)", {"sensors_inconsistent"}},
      {"map_frame_jump", "estimation", FaultTarget::kBase, "base",
       {{"offset", 3, 0.0, -0.5, 0.5, "m, world", 0.0}, {"yaw_deg", 1, 0.0, -20.0, 20.0, "°", 0.0}},
       "the localization's map-to-odom transform jumps by the offset and yaw for the fault's duration, as after a loop closure", {"map_relocalized"}},
      {"mpc_overrun", "timing", FaultTarget::kMpc, "mpc", {{"latency_ms", 1, 30.0, 0.0, 5000.0, "ms"}},
       "the MPC's modelled latency (late policies)", {"policy_late", "mpc_failing"}},
      {"mpc_skip", "timing", FaultTarget::kMpc, "mpc", {}, "every MPC release in the window skipped", {"policy_late", "mpc_failing"}},
      {"mpc_nonconvergence", "timing", FaultTarget::kMpc, "mpc", {}, "every MPC solve in the window is cut short before its line search: no step accepted, the shifted previous plan published, the solver's own status not converged", {"mpc_nonconverged", "mpc_failing"}},
      {"perception_overrun", "timing", FaultTarget::kPerception, "perception",
       {{"latency_ms", 1, 200.0, 0.0, 5000.0, "ms"}}, "the perception update's modelled latency (SDF timeout)", {"perception_late"}},
      {"cpu_load", "timing", FaultTarget::kTask, "all", {{"factor", 1, 2.0, 1.0, 100.0, "×", 1.0}},
       "the task's period and latency stretched by the factor", {"compute_slow"}},
      {"release_jitter", "timing", FaultTarget::kTask, "all", {{"max_ms", 1, 5.0, 0.0, 1000.0, "ms", 0.0}},
       "each release's output delayed by a seeded uniform [0, max_ms) beyond its modelled latency", {"compute_slow"}},
      {"torque_limit", "actuator", FaultTarget::kJoint, "all", {{"limit", 1, 20.0, 0.0, 1e4, "N m", 10000.0}},
       "the drive's torque limit lowered", {"actuator_fault"}},
      {"weak_joint", "actuator", FaultTarget::kJoint, "LF_KFE", {{"gain", 1, 0.5, 0.0, 1.0, "×", 1.0}},
       "the drive's torque scaled by the gain", {"actuator_fault"}},
      {"dead_joint", "actuator", FaultTarget::kJoint, "LF_KFE", {}, "the drive gives no torque", {"actuator_fault"}},
      {"friction_change", "environment", FaultTarget::kBase, "base", {{"mu", 1, 0.3, 0.0, 5.0, ""}},
       "every contact's friction coefficient set to mu (wet or icy ground)", {"slipping"}},
      {"payload", "environment", FaultTarget::kBase, "base",
       {{"mass", 1, 5.0, 0.0, 200.0, "kg", 0.0}, {"offset", 3, 0.0, -1.0, 1.0, "m, trunk frame from its centre of mass", 0.0}},
       "a mass strapped to the trunk (its weight's moment included)", {"payload"}},
  };
  return types;
}

inline const FaultTypeSpec* findFaultType(std::string_view type) {
  for (const FaultTypeSpec& t : faultTypes())
    if (type == t.type) return &t;
  return nullptr;
}

}  // namespace terrace
