#pragma once
// A campaign: scenarios × variants × fault plans × seeds, each case a run with
// its criteria, run in its own child process (docs/CAMPAIGNS.md).
//
//   DIR/campaign.json   what the results belong to (the inputs' hash)
//   DIR/cases/ID.json   one finished case, written atomically by its process
//   DIR/results.jsonl   every finished case, one line each (rewritten atomically)
//   DIR/junit.xml       one testcase per case
//   DIR/logs/ID.mcap    the case's log, kept per --keep-logs
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "campaign/margins.hpp"
#include "engine/scenario/scenario.hpp"
#include "run/json.hpp"

namespace terrace {

struct CampaignCase {
  std::string id;             // scenario.variant.fault_plan.sSEED: stable across runs
  std::string scenario_path;  // as the campaign's user would type it (relative to the working directory)
  std::string scenario_name;
  std::uint64_t seed = 0;
  std::string variant, fault_plan;
  std::vector<ScenarioOverride> overrides;  // the variant's, then the fault plan's faults
  std::optional<double> duration_s;         // the campaign's duration, if it sets one
  double timeout_s = 0.0;
  double length_s = 0.0;  // simulated seconds: the longest cases start first
  // golden cases (--goldens): the golden log the run must reproduce
  std::string golden;
};

struct Campaign {
  std::string path;  // the campaign file ("" for --goldens)
  std::string name;
  std::string inputs_hash;  // campaign file + every scenario file it names
  // Every input file (the campaign, its requirements, scenarios and robots)
  // and the digest of its bytes when the campaign was loaded: a case starts
  // only while they still hold (changedInputFile), so one folder never mixes
  // results of two versions of an input.
  std::vector<std::pair<std::string, std::uint64_t>> input_files;
  std::vector<CampaignCase> cases;
  std::size_t all_cases = 0;  // before --sample
  // `requirements: FILE` (relative to the campaign file): every case's log is
  // checked against it (terrace check) and its verdicts are in the results; a
  // failed requirement fails the case. `judge: requirements` leaves the
  // scenarios' own criteria out of the pass (a fault plan that stops the
  // robot on purpose misses the goal by design); `both` (the default) keeps them.
  std::string requirements;
  bool judge_criteria = true;
  std::vector<CampaignMargin> margins;  // `margins:` (campaign/margins.hpp), measured after the cases
};

// Parses and validates a campaign file and every case's scenario (with its
// overrides); bad input throws ScenarioError naming file, line and key.
// `only_case`: parse just enough for that case (what each case's process does).
Campaign loadCampaign(const std::string& path, const std::string& only_case = "");
// Keeps the first n cases of a fixed shuffle of the campaign's cases (seeded
// by `seed`), in the campaign's order: a larger n extends a smaller one's
// sample, so a sampled campaign resumes and grows. n >= the case count: all.
void sampleCases(Campaign& c, std::size_t n, std::uint64_t seed);
// The first input file whose bytes differ from when the campaign was loaded
// (or that is gone); "" while none does.
std::string changedInputFile(const Campaign& c);
// Every entry of a golden manifest, with its seed and duration; each case's
// log is verified against its golden.
Campaign goldenCampaign(const std::string& manifest_path);

struct CampaignOptions {
  std::string dir;
  int jobs = 1;
  std::string keep_logs = "failed";  // failed | all | none
  bool restart = false;
  bool allow_mixed_builds = false;  // resume with another binary: both recorded in campaign.json and the results
  std::string retry;                // "errors": rerun the cases whose result is an error or a timeout
  bool slurm = false, collect = false;
  std::string partition;
  std::string self;  // this terrace binary (children run `self campaign ... --case ID`)
  bool goldens = false;
  std::string campaign_arg;  // the campaign file as given, for child command lines
  std::string selection;     // " --sample N --sample-seed S" when sampled: what a resume or --collect must repeat
};

// `terrace campaign`: exit 0 all passed, 1 a case failed, 2 bad campaign file,
// 3 unreadable results.
int runCampaign(const Campaign& c, const CampaignOptions& o);
// `terrace campaign ... --run-case ID`: runs one case in this process and
// writes DIR/cases/ID.json (what every case's child process does).
int runCampaignCase(const Campaign& c, const CampaignOptions& o, const std::string& id);
// `terrace campaign ... --case ID` (a Slurm array task): runs the case in a
// child process under its timeout and writes its result, whatever happens.
int superviseCampaignCase(const Campaign& c, const CampaignOptions& o, const std::string& id);

// DIR/results.jsonl read back, for the campaign that resumes and for its report:
// one case result (a JSON object with "id" and "status") per line. A last line
// without its newline is a write that was interrupted and is dropped; any other
// line that is not a result throws ResultsError naming PATH:LINE. A missing
// file is no results.
struct ResultsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct ResultLine {
  std::string text;
  JsonValue value;
};
std::vector<ResultLine> readResultsFile(const std::string& path);
// Any JSON-lines file of the campaign folder read the same way (margins.jsonl):
// each line an object whose `name_key` is a non-empty string and which has the
// `present` keys; `what` names a line in messages.
std::vector<ResultLine> readJsonLinesFile(const std::string& path, const std::string& what, const std::string& name_key,
                                          const std::vector<std::string>& present = {});

}  // namespace terrace
