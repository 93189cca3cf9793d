#pragma once
// Requirements checked on a log (`terrace check LOG --requirements FILE`,
// scenarios/requirements.yaml; docs/FAULTS.md). A requirement is one of:
//  * a fault reaction (EARS: WHEN fault … the supervisor SHALL be in STATES
//    within FDTI, the speed limit ≤ v within t, the robot SHALL NOT fall):
//      when: {fault: TYPE or [TYPE, ...], target: T (optional), min_duration: s (optional)}
//      states: [MAP_FROZEN, ...] and/or conditions: [contact_implausible, ...]   within: s
//        (neither: only the speed and no-fall clauses are judged)
//      speed: {max: m/s, within: s}   (optional)
//      no_fall: true                 (optional)
//    For every matching fault window in /faults/events (t_f = its start):
//    t_s = the first /supervisor/state report at or after t_f in one of the
//    states or with one of the conditions active; pass iff t_s − t_f ≤ within (and the log reaches t_f + within),
//    likewise the speed limit, and the run did not fall. No matching fault:
//    not exercised.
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

struct Requirement {
  std::string id, text;
  int line = 0;
  // fault reaction
  std::vector<std::string> faults;
  std::string target;
  double min_duration = 0.0;
  std::vector<std::string> states, conditions;
  double within = 0.0;
  double max_speed = -1.0, speed_within = 0.0;  // max_speed < 0: no speed clause
  bool no_fall = false;
  // latency budget
  std::string task;
  double max_latency_ms = -1.0;
};

// Throws ScenarioError "FILE:LINE: KEY: what" (engine/scenario).
std::vector<Requirement> loadRequirements(const std::string& path);

enum class Verdict { kPass, kFail, kNotExercised };
const char* verdictName(Verdict v);

struct RequirementResult {
  std::string id;
  Verdict verdict = Verdict::kNotExercised;
  double measured = -1.0;  // [s] worst detection latency (fault) or [ms] worst latency (budget); -1 none
  double bound = 0.0;      // [s] or [ms]
  std::string detail;
};

// Throws RequirementError when the log lacks what a requirement needs (no /supervisor/state).
std::vector<RequirementResult> checkRequirements(const LogFile& log, const std::vector<Requirement>& reqs);

}  // namespace terrace
