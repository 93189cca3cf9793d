#pragma once
// The `terrace` subcommands. Each returns the process exit code
// (engine/core/exit_code.hpp: 0 ok, 1 differs or failed, 2 bad input, 3 bad log, 4 internal).
#include <optional>
#include <string>
#include <vector>

#include "engine/core/exit_code.hpp"
#include "engine/scenario/scenario.hpp"

namespace terrace {

struct RunOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::vector<std::string> sets;    // KEY=VALUE scenario overrides
  std::vector<std::string> faults;  // YAML fault entries appended to the scenario's
  std::string record;
  std::string summary_json;
  std::optional<double> snapshot_at_s;
  std::string snapshot;
  std::string resume;
  std::string compression = "zstd";
  int zstd_level = 3;
  std::vector<std::string> digest_only;
  bool quiet = false;
  bool serial = false;  // = concurrency "none"
  std::string concurrency = "all";
};

int runCommand(const RunOptions& o);
// --set KEY=VALUE and --fault YAML as scenario overrides (RunError on a malformed one).
std::vector<ScenarioOverride> parseSetOptions(const std::vector<std::string>& sets, const std::vector<std::string>& faults);
// mode: "auto" (bit for bit on the same build fingerprint; across fingerprints
// identical hashes pass, else replay), "exact", "tolerance" (closed-loop logs
// within the manifest's tolerances) or "replay" (the golden's inputs through
// this build's stack within the replay tolerances, then the log's verdict).
int verifyCommand(const std::string& log, const std::string& golden, const std::string& manifest, const std::string& mode);
// Same build: the first divergence by seeking through the hash checkpoints, then (unless
// first_only) a per-channel summary; across builds: within tolerances, by scanning.
int diffCommand(const std::string& a, const std::string& b, bool first_only);
int infoCommand(const std::string& log, bool json);
struct ExportOptions {
  std::string channel, format = "csv", output;
  std::string layer;             // a foxglove.Grid field: csv or png of one message
  std::optional<double> time_s;  // with --layer: the last message at or before it
};
int exportCommand(const std::string& log, const ExportOptions& o);
int replayCommand(const std::string& log, const std::string& record);
// Exit 0: every requirement passes or is not exercised; 1: a violation; 2: bad requirements file; 3: bad log.
int checkCommand(const std::string& log, const std::string& requirements);
struct GoldenUpdateOptions {
  std::vector<std::string> scenarios;  // default: every one in the manifest
  std::string reason, dir = "golden";
  std::optional<double> duration_s;    // the golden's length; default: the manifest's, else the scenario's
  std::optional<std::vector<std::string>> digest_only;  // thinned golden's digest-only topics; default: the manifest's
};
int goldenUpdateCommand(const GoldenUpdateOptions& o);
struct CampaignCommandOptions {
  std::string file, dir, manifest = "golden/MANIFEST.yaml", keep_logs = "failed", partition;
  int jobs = 1;
  bool restart = false, slurm = false, collect = false, goldens = false;
  std::string one_case, run_case;  // --case ID (supervised), --run-case ID (in this process)
};
struct ReportCommandOptions {
  std::string input, output, requirements;
  bool pdf = false, images = true;
};
// 0 report written (whatever its verdict), 2 bad input or no Chromium for --pdf, 3 unreadable log.
int reportCommand(const ReportCommandOptions& o);
struct BisectCommandOptions {
  std::string good, bad, scenario, work_dir;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  int jobs = 2;
};
// 0 the first differing commit named, 1 good and bad give the same log, 2 bad input (revisions, scenario).
int bisectCommand(const BisectCommandOptions& o);
struct MinimizeCommandOptions {
  std::string case_name;  // a scenario file, or with `campaign` a case id
  std::string campaign, criterion, requirements, output;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::vector<std::string> sets, faults;
  bool quiet = false;
};
// 0 a minimal plan printed, 1 nothing to minimize (the case passes, or fails without faults), 2 bad input.
int minimizeCommand(const MinimizeCommandOptions& o);
// 0 all cases passed, 1 some failed, 2 bad campaign file, 3 unreadable results.
int campaignCommand(const CampaignCommandOptions& o);

}  // namespace terrace
