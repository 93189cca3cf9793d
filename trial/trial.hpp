#pragma once
// One run of a case in a child process — this very binary's `terrace run` —
// the unit of the searches over a case's faults (minimize, margin): a crash
// or a hang of one trial is its verdict ("crash", "timeout"), never the end of
// the search. A trial is the case's scenario, seed and duration with its
// overrides, so every one reproduces with one command line.
#include <atomic>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "check/requirements.hpp"
#include "engine/scenario/scenario.hpp"

namespace terrace {

// A fault as a YAML flow entry, every field and parameter written out:
// {type: push, target: base, start: 1, duration: 0.2, parameters: {force: [0, 60, 0]}}.
std::string faultYaml(const FaultSpec& f);
// A plan as a YAML flow list of faultYaml entries (a scenario's whole `faults:`).
std::string faultPlanYaml(const std::vector<FaultSpec>& plan);

struct TrialCase {
  std::string scenario_path;
  std::uint64_t seed = 0;
  std::optional<double> duration_s;
  std::vector<ScenarioOverride> overrides;
  std::string reproduce() const;  // the `terrace run ...` command line
};

struct TrialResult {
  std::vector<std::string> failed;              // criteria by name, requirements by id; or "timeout" / "crash"
  std::vector<RequirementResult> requirements;  // with a requirements file
  bool fails(const std::string& what) const;
  // The robustness of requirement `id` (its deciding clause); nullopt when not exercised or absent.
  std::optional<double> robustness(const std::string& id) const;
};

struct TrialError : std::runtime_error {
  TrialError(const std::string& what, int code) : std::runtime_error(what), exit_code(code) {}
  int exit_code;  // 2: the case cannot run (bad input); 4: internal; kExitInternal on an interrupt
};

// A temporary folder, removed with everything in it when this goes.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& prefix);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

class TrialRunner {
 public:
  // requirements: a requirements YAML checked on every trial's log ("" = none).
  // concurrency: the run's (`none` where trials run side by side, `all` for one at a time).
  TrialRunner(std::string work_dir, const std::string& requirements, double timeout_s, std::string concurrency = "none");
  // Thread-safe: trials of different `slot`s run at once (each its own scratch files).
  TrialResult run(const TrialCase& c, int slot = 0) const;
  int runs() const { return runs_.load(); }
  bool checksRequirements() const { return !requirements_path_.empty(); }

 private:
  std::string work_, requirements_path_, concurrency_;
  std::vector<Requirement> requirements_;
  double timeout_s_;
  mutable std::atomic<int> runs_{0};
};

}  // namespace terrace
