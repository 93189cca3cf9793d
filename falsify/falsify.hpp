#pragma once
// `terrace falsify CAMPAIGN_FILE`: the case of one campaign cell (scenario ×
// variant × fault plan, its first seed) whose drawn fields — the scenario's
// variations (the course) and every distribution the fault plan writes
// (onsets, durations, targets, magnitudes, overlaps) — give the lowest
// robustness of a requirement, searched over the box of those fields (falsify/search.hpp), each probe a trial (trial/). The
// worst case found is handed to minimize (its smallest failing plan) when it
// fails. Every probe is the cell's scenario and seed with the fields set, so
// the best case reproduces with one command line.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "falsify/search.hpp"
#include "trial/trial.hpp"

namespace terrace {

struct FalsifyOptions {
  std::string campaign_file;
  std::string scenario, variant, plan;  // the cell (""= the only one, else required)
  std::optional<std::uint64_t> seed;    // default: the campaign's first seed for the cell
  std::string requirement;              // minimize this one's robustness; "": the least of all (normalized)
  SearchOptions search;
  double run_timeout_s = 600;
  bool minimize = true;                 // hand a failing best case to minimize
  bool course_variations = true;        // the scenario's own variations in the box (false: the fault plan's fields alone)
  std::function<void(const std::string&)> say;
};

struct FalsifyDimension {
  std::string key;        // e.g. faults[0].start
  std::string range;      // "uniform [3, 6]", "choice [all, front]"
};

struct FalsifyResult {
  std::string cell;                    // scenario.variant.plan and the seed
  std::vector<FalsifyDimension> dimensions;
  std::vector<std::pair<std::string, std::string>> best;  // key = value
  double robustness = 0.0;             // of the best case (normalized: robustness / its clause's bound)
  std::string decided_by;              // the requirement and clause that gave it
  bool fails = false;
  int evaluations = 0, first_failure = 0;
  std::string reproduce;
  std::string minimal_plan;            // minimize's (scenario YAML), when the best case fails
  std::string minimal_reproduce;
};

struct FalsifyError : std::runtime_error {
  FalsifyError(const std::string& what, int code) : std::runtime_error(what), exit_code(code) {}
  int exit_code;
};

FalsifyResult falsify(const FalsifyOptions& options);

}  // namespace terrace
