#pragma once
// One closed-loop run as a function: scenario + seed + overrides in, log and
// summary out. `terrace run`, campaigns, golden updates and (later) reports
// and bisection call this; the CLI only parses flags and prints.
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/time.hpp"
#include "engine/harness/concurrency.hpp"
#include "engine/harness/criteria.hpp"
#include "engine/scenario/scenario.hpp"
#include "logs/recorder.hpp"

namespace terrace {

// A run that could not start or finish; `exit_code` is the CLI's (commands.hpp).
struct RunError : std::runtime_error {
  RunError(int code, const std::string& what) : std::runtime_error(what), exit_code(code) {}
  int exit_code;
};

struct RunRequest {
  std::string scenario_path;             // or resume
  LoadOptions load;                      // seed, overrides
  std::optional<double> duration_s;      // replaces the scenario's
  std::string record;                    // MCAP log path; empty: hash only
  RecorderOptions recorder;
  std::optional<double> snapshot_at_s;   // with `snapshot`
  std::string snapshot;
  std::string resume;                    // a snapshot file to continue from
  Concurrency concurrency = Concurrency::All;  // the same log at every level
  // Called after every logical second (progress lines).
  std::function<void(const Scenario&, Time now, Time end)> progress;
};

struct RunResult {
  Scenario scenario;                     // as run: seed, duration, drawn variations
  std::string hash;                      // the log hash (the XXH3-128 window chain, logs/hash_chain.hpp)
  std::uint64_t messages = 0;
  bool fell = false;
  std::vector<CriterionResult> criteria;
  bool passed = false;                   // every criterion passed
  double wall_s = 0.0;  // the closed loop (the summary's wall_time_s)
  Time simulated = 0;
  std::vector<double> final_base_position;
  std::vector<std::pair<std::string, std::string>> platform;  // the log's build fingerprint (platform key)
  BuildIdentity build;                   // version, commit, dirty, fingerprint hash of that key
  std::string summary_json;              // the --summary-json document
};

RunResult runScenario(const RunRequest& request);

// Writes `text` to `path` through a temporary file and a rename: readers see
// the old file or the new one, never a part.
void writeFileAtomically(const std::string& path, const std::string& text);

// "terrace run PATH --seed N [--duration S] [--set K=V]... [--fault F]...":
// the command line that runs the scenario with these overrides again.
std::string runCommandLine(const std::string& scenario_path, std::uint64_t seed, std::optional<double> duration_s,
                           const std::vector<ScenarioOverride>& overrides);
// A shell word: the string itself when it is safe, else single-quoted.
std::string shellQuote(const std::string& s);

// The build as a JSON object {version, commit, dirty, fingerprint}.
std::string buildJson(const BuildIdentity& build);
// The criteria as a JSON array [{name, type, passed, value, limit, detail}].
std::string criteriaJson(const std::vector<CriterionResult>& criteria);
// The drawn variations as a JSON object {key: value}.
std::string variationsJson(const std::vector<DrawnVariation>& variations);

}  // namespace terrace
