#pragma once
// `terrace margin`: where a case starts to fail along one fault field — a
// parameter (or one element of a list parameter), the onset or the duration —
// by bisection on a field assumed monotone: the range's first end passes, its
// second fails (so a margin can run down, as a friction coefficient does).
// Each round probes `jobs` values at once, splitting the bracket into jobs + 1
// parts, until the bracket is no wider than the tolerance. The result is the
// bracket with both ends' reproduce commands: the boundary lies between a run
// that passes and one that fails (docs/FAULTS.md).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/scenario/scenario.hpp"
#include "trial/trial.hpp"

namespace terrace {

struct MarginOptions {
  std::string scenario_path;
  LoadOptions load;  // seed and overrides; the scenario's own faults are kept
  std::optional<double> duration_s;
  // The fault: a type the scenario's plan holds (its first fault of that
  // type), or a YAML flow mapping appended to the plan.
  std::string fault;
  std::string field;             // a parameter (force[1] for one element), start or duration
  double pass_end = 0, fail_end = 0;
  double tolerance = 0;          // 0: 1 % of the range
  // Judged by one criterion (by name) or requirement (by id) failing; "":
  // by any criterion failing (the run's verdict).
  std::string criterion;
  std::string requirements;      // the requirements YAML checked on every trial ("": none)
  int jobs = 1;
  double run_timeout_s = 600;
  std::function<void(const std::string&)> say;
};

struct MarginProbe {
  double value = 0;
  bool fails = false;
  std::optional<double> robustness;  // of the requirement, when judged by one
  std::string reproduce;
};

struct MarginResult {
  enum class Outcome { kBoundary, kNoFailure, kFailsAtPassEnd } outcome = Outcome::kBoundary;
  std::string field_key;       // e.g. faults[1].parameters.force[1]
  std::string fault_type;      // the fault whose field moves
  MarginProbe passes, fails;   // the bracket's ends (kBoundary); the range's ends otherwise
  std::vector<MarginProbe> probes;  // every run, in order
  bool monotone = true;        // false: a probe passed beyond one that failed
  int runs = 0;
};

struct MarginError : std::runtime_error {
  MarginError(const std::string& what, int code) : std::runtime_error(what), exit_code(code) {}
  int exit_code;  // 2 bad input; 4 internal
};

// Throws MarginError; ScenarioError from the scenario.
MarginResult findMargin(const MarginOptions& options);

}  // namespace terrace
