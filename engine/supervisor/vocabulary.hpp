#pragma once
// What the supervisor can say on /supervisor/state — its states and the
// conditions that trigger them — named once, so that a requirement
// (check/requirements) can name only what the supervisor reports. Header
// only: the checker reads logs and links no part of the stack.
#include <array>
#include <cstddef>
#include <string_view>

namespace terrace {

// Mildest to most severe (supervisor.hpp).
enum class Degraded { kNominal = 0, kSdfStale, kMapFrozen, kBlind, kMpcFallback, kSafeStop };
inline constexpr std::array<std::string_view, 6> kDegradedNames = {"NOMINAL", "SDF_STALE", "MAP_FROZEN",
                                                                   "BLIND",   "MPC_FALLBACK", "SAFE_STOP"};
constexpr const char* degradedName(Degraded s) { return kDegradedNames[static_cast<std::size_t>(s)].data(); }

// The conditions, in the order supervisor.hpp describes them.
enum class ConditionId {
  kCameraLost,
  kMapStale,
  kPerceptionLate,
  kPolicyLate,
  kMpcNonconverged,
  kPerceptionLost,
  kMpcFailing,
  kContactImplausible,
  kCameraDegraded,
  kEncoderFrozen,
  kActuatorFault,
  kComputeSlow,
  kPayload,
  kSensorsInconsistent,
  kDepthDegraded,
  kMapRelocalized,
  kPushed,
  kSlipping
};
inline constexpr std::array<std::string_view, 18> kConditionNames = {
    "camera_lost",     "map_stale",   "perception_late",     "policy_late",     "mpc_nonconverged", "perception_lost",
    "mpc_failing",     "contact_implausible", "camera_degraded", "encoder_frozen", "actuator_fault", "compute_slow", "payload",
    "sensors_inconsistent", "depth_degraded", "map_relocalized", "pushed", "slipping"};
constexpr const char* conditionName(ConditionId c) { return kConditionNames[static_cast<std::size_t>(c)].data(); }

}  // namespace terrace
