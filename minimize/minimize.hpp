#pragma once
// `terrace minimize`: the smallest fault plan that still fails a case the same
// way (docs/REPORTS.md). Zeller's ddmin drops faults until removing any one
// makes the case pass (1-minimal); then each remaining fault's window is
// narrowed from its end and from its start, and each parameter with a neutral
// value (fault_types.hpp) is moved toward it, by bisection, as long as the
// case still fails. "Fails the same way" is one criterion (by name) or one
// requirement (by id) failing: by default the first criterion that fails in
// the full plan's run, else its first failed requirement. Every run is the
// case's scenario and seed with only the plan changed, so the result
// reproduces with one command line.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/scenario/scenario.hpp"
#include "trial/trial.hpp"  // faultYaml

namespace terrace {

struct MinimizeOptions {
  std::string scenario_path;
  LoadOptions load;                   // seed and overrides; fault overrides (appends to faults) form the plan with the scenario's own
  std::optional<double> duration_s;
  std::string criterion;              // a criterion's name or a requirement's id; empty: the first that fails
  std::string requirements;           // requirements YAML (needed for a requirement as the criterion)
  int window_steps = 6, magnitude_steps = 6;  // bisection steps per window end and per parameter
  double run_timeout_s = 600;         // per trial (a child process); one that takes longer fails as "timeout"
  std::function<void(const std::string&)> say;
};

struct MinimizeResult {
  std::string criterion;         // what keeps failing
  std::vector<FaultSpec> original, minimal;
  bool fails_without_faults = false;  // the case fails with no fault at all: nothing to blame on the plan
  int runs = 0;
  std::string faults_yaml;       // the minimal plan, as a scenario's `faults:` block
  std::string reproduce;         // terrace run ... with the minimal plan
};

struct MinimizeError : std::runtime_error {
  MinimizeError(const std::string& what, int code) : std::runtime_error(what), exit_code(code) {}
  int exit_code;  // 0: nothing to minimize (the case passes); 2: bad input; 4: internal
};

// Throws MinimizeError when the full plan passes or the criterion is unknown;
// ScenarioError / RunError from the scenario and its runs.
MinimizeResult minimizeFaultPlan(const MinimizeOptions& options);

}  // namespace terrace
