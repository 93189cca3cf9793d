#pragma once
// Requirements checked on a log (`terrace check LOG --requirements FILE`,
// scenarios/requirements.yaml; docs/FAULTS.md). A requirement is one of:
//  * a fault reaction (EARS: WHEN fault … the supervisor SHALL be in STATES
//    within FDTI, the speed limit ≤ v within t, the robot SHALL NOT fall):
//      when: {fault: TYPE or [TYPE, ...], target: T or [T, ...] (optional), min_duration: s (optional),
//             parameters: {NAME: {above: x, below: y, min: x, max: y}} (optional)}
//      states: [MAP_FROZEN, ...] and/or conditions: [contact_implausible, ...]   within: s
//        (neither: only the speed and no-fall clauses are judged)
//      trigger: [condition, ...]      (optional; default: the fault table's detected_by)
//      speed: {max: m/s, within: s, average: s}   (optional)
//      no_fall: true                 (optional)
//      recovery: {within: s}         (optional)
//    For every matching fault window in /faults/events (t_f = its start):
//    t_s = the first /supervisor/state report at or after t_f in one of the
//    states with a trigger active (or with one of the conditions active);
//    pass iff t_s − t_f ≤ within; the trunk's measured speed ≤ max from
//    t_f + within to the window's end; back to NOMINAL within the recovery
//    bound after the window ends (unless SAFE_STOP, which latches); no fall.
//    A window the log ends before judging is not exercised. No matching
//    fault: not exercised.
//  * an end-to-end budget: end_to_end: {max_ms: x} — every depth image's
//    capture to the first joint command that used it ≤ x, traced through the
//    messages' provenance: the command at t_c runs on the newest policy
//    visible (/mpc/status), solved against the perception update of its
//    terrain_stamp_ns, which fused the depth images visible at that update's
//    release (/perception/snapshot with images_used > 0). Commands of a blind
//    MPC use no image, and images taken before the first perceptive solve
//    (the warm-up, while the MPC waits for its map) are not judged; under a
//    timing fault on the chain's tasks or a camera fault acting at any time
//    from the capture to the command the budget is the fault's reaction
//    requirement's, not this one's.
//  * no false alarm: no_false_alarm: {after: s, ignore: [condition, ...]} —
//    every report from `after` to the first fault's onset (the whole run
//    without faults) is NOMINAL with no condition active.
//  * a latency budget: latency: {task: NAME, max_ms: x} — every task event of
//    the task has a modelled latency ≤ x, except the releases inside a timing
//    fault's window (an injected overrun breaks the budget by design; what
//    must hold then is the fault's reaction requirement).
#include <stdexcept>
#include <string>
#include <vector>

namespace terrace {

class LogFile;

struct RequirementError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A requirement's kind: which of the keys below it uses.
enum class RequirementKind { kReaction, kBudget, kNoFalseAlarm, kEndToEnd };

struct Requirement {
  std::string id, text;
  int line = 0;
  RequirementKind kind = RequirementKind::kReaction;
  // fault reaction
  std::vector<std::string> faults;
  std::vector<std::string> targets;  // empty: any
  double min_duration = 0.0;
  // when.parameters: {NAME or NAME[i]: {above, below, min, max}}: only the
  // fault windows whose parameter is in that range (the magnitude the
  // requirement is about: an overrun short enough never makes a policy late).
  struct ParameterRange {
    std::string name;
    std::size_t element = 0;
    std::size_t norm = 0;  // > 0 (written |name|): the Euclidean norm of the parameter's `norm` elements
    double lo = -1e300, hi = 1e300;
    bool lo_open = false, hi_open = false;
  };
  std::vector<ParameterRange> parameters;
  std::vector<std::string> states, conditions;
  // The conditions that answer the fault (`trigger:`, else the fault table's
  // detected_by): a report in `states` counts only with one of them active or
  // as its trigger.
  std::vector<std::string> triggers;
  double within = 0.0;
  // speed: the trunk's measured horizontal speed, averaged over `average` s,
  // at most max_speed from `within` after the onset to the window's end.
  double max_speed = -1.0, speed_within = 0.0, speed_average = 0.5;  // max_speed < 0: no speed clause
  bool no_fall = false;
  double recovery_within = -1.0;  // < 0: no recovery clause
  // latency budget
  std::string task;
  double max_latency_ms = -1.0;
  // end to end: end_to_end: {max_ms: x} — from a depth image's capture to the
  // first joint command that used it (max_latency_ms holds x)
  // no false alarm: no degraded state and no condition (but `ignore`) outside
  // fault windows, judged from `after` s and up to the first fault's onset
  double after = 0.0;
  std::vector<std::string> ignore;
};

// Throws ScenarioError "FILE:LINE: KEY: what" (engine/scenario).
std::vector<Requirement> loadRequirements(const std::string& path);

enum class Verdict { kPass, kFail, kNotExercised };
const char* verdictName(Verdict v);

// One clause's robustness, signal-temporal-logic style: positive holds,
// negative is violated, in the clause's own unit — detection: s left before
// the bound; speed: m/s under the bound; no_fall: m, the trunk's least
// clearance above the fall threshold (or its tilt margin as an arc at 1 m);
// recovery: s left; budget: ms left; no_false_alarm: s (+ the nominal time
// judged, − the time in false alarm).
struct ClauseResult {
  std::string clause;  // detection | speed | no_fall | recovery | budget | no_false_alarm
  double robustness = 0.0;
  std::string unit;
};

struct RequirementResult {
  std::string id;
  Verdict verdict = Verdict::kNotExercised;
  double measured = -1.0;  // [s] worst detection latency (fault) or [ms] worst latency (budget); -1 none
  std::vector<double> latencies;  // [s] each judged fault window's detection latency (detected ones)
  int undetected = 0;             // judged fault windows never detected (by their trigger) before the log ends
  double bound = 0.0;      // [s] or [ms]
  std::string detail;
  // The clause that decides: the most violated one on a failure, else the one
  // with the least margin relative to its bound. Unset when not exercised.
  bool has_robustness = false;
  double robustness = 0.0;
  double normalized = 0.0;  // robustness / its clause's bound: comparable across units (what falsify minimizes)
  std::string unit, clause;
  std::vector<ClauseResult> clauses;  // each clause's worst over the fault windows
};

// Throws RequirementError when the log lacks what a requirement needs (no /supervisor/state).
std::vector<RequirementResult> checkRequirements(const LogFile& log, const std::vector<Requirement>& reqs);

// The results as JSON: [{id, verdict, measured, bound, latencies, undetected, robustness, unit, clause, clauses, detail}].
std::string requirementsJson(const std::vector<RequirementResult>& results);

}  // namespace terrace
