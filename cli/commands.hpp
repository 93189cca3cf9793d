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
  std::string override_order;       // 's' / 'f' per --set / --fault, in the order given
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
  std::string sign;     // a key file: the recorded log is signed when the run ends
};

int runCommand(const RunOptions& o);
// --set KEY=VALUE and --fault YAML as scenario overrides (RunError on a malformed one).
// --set and --fault values as overrides, in the order typed (`order`: one 's' or 'f' per flag, as
// parsed): a --set may name a key inside a fault a --fault before it appended.
std::vector<ScenarioOverride> parseSetOptions(const std::vector<std::string>& sets, const std::vector<std::string>& faults,
                                              const std::string& order = "");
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
int checkCommand(const std::string& log, const std::string& requirements, bool json = false);
struct GoldenUpdateOptions {
  std::vector<std::string> scenarios;  // default: every one in the manifest
  std::string reason, dir = "golden";
  std::optional<double> duration_s;    // the golden's length; default: the manifest's, else the scenario's
  std::optional<std::vector<std::string>> digest_only;  // thinned golden's digest-only topics; default: the manifest's
  bool full = false;         // no digest-only channel (clears the manifest's list)
  bool allow_dirty = false;  // from uncommitted sources: the manifest records the diff's hash
};
int goldenUpdateCommand(const GoldenUpdateOptions& o);
struct GoldenMaterializeOptions {
  std::string name;            // the golden's log (NAME or NAME.mcap)
  std::string dir = "golden";  // its folder (MANIFEST.yaml)
  std::string output;          // default: out/materialized/NAME.mcap
  std::string work_dir;        // worktrees and binaries (default: ~/.cache/terrace/materialize/REPO)
  int jobs = 2;
  double build_timeout_s = 1800;
};
// 0 the full log re-recorded with the golden's hash (by this build, or by its
// recorded commit built in a worktree); 1 neither reproduces it; 2 bad input; 4 the build failed.
int goldenMaterializeCommand(const GoldenMaterializeOptions& o);
// Each PATH a log or a golden folder: every chain recomputed, every manifest
// entry against its file (hash, case, fingerprint), every file in the manifest.
// 0 all sound, 2 a bad manifest or a missing path, 3 a corrupt log or golden.
int fsckCommand(const std::vector<std::string>& paths);
struct CampaignCommandOptions {
  std::string file, dir, manifest = "golden/MANIFEST.yaml", keep_logs = "failed", partition;
  int jobs = 1;
  bool restart = false, slurm = false, collect = false, goldens = false, allow_mixed_builds = false;
  std::string retry;
  std::string one_case, run_case;  // --case ID (supervised), --run-case ID (in this process)
  std::size_t sample = 0;          // 0: every case
  std::uint64_t sample_seed = 1;
};
struct ReportCommandOptions {
  std::string input, output, requirements;
  bool pdf = false, images = true;
};
// 0 report written (whatever its verdict), 2 bad input, 3 a corrupt or unreadable log (not written) or a
// truncated one (written), 4 no Chromium for --pdf.
int reportCommand(const ReportCommandOptions& o);
struct BisectCommandOptions {
  std::string good, bad, scenario, work_dir;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  int jobs = 2;
  double build_timeout_s = 1800, run_timeout_s = 600;
};
// 1 good and bad differ (the first differing commit named), 0 they give the same log, 2 bad input
// (revisions, scenario), 4 the environment (git, a GOOD or BAD that does not build or run).
int bisectCommand(const BisectCommandOptions& o);
struct MinimizeCommandOptions {
  std::string case_name;  // a scenario file, or with `campaign` a case id
  std::string campaign, criterion, requirements, output;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::vector<std::string> sets, faults;
  bool quiet = false;
  double run_timeout_s = 600;
};
// 1 the case fails (its minimal plan printed, or it fails without any fault), 0 it passes (nothing to
// minimize), 2 bad input, 4 internal (a trial that cannot run).
int minimizeCommand(const MinimizeCommandOptions& o);
struct MarginCommandOptions {
  std::string scenario, fault, field, requirement, requirements;
  std::vector<double> range;  // pass end, fail end
  double tolerance = 0;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::vector<std::string> sets;
  int jobs = 1;
  double run_timeout_s = 600;
  bool json = false, quiet = false;
};
// 0 a boundary found (or no failure in the range: the output says which), 1 the case fails already at the
// passing end, 2 bad input, 4 internal (a trial that cannot run).
int marginCommand(const MarginCommandOptions& o);
struct FalsifyCommandOptions {
  std::string campaign, scenario, variant, plan, requirement, algorithm = "direct";
  std::optional<std::uint64_t> seed;
  std::uint64_t search_seed = 1;
  int budget = 50;
  double run_timeout_s = 600;
  bool first_failure = false, no_minimize = false, no_course_variations = false, json = false, quiet = false;
};
// 1 the worst case found fails (printed, minimized), 0 none failed within the budget, 2 bad input, 4 internal.
int falsifyCommand(const FalsifyCommandOptions& o);
// 0 all cases passed, 1 some failed, 2 bad campaign file, 3 unreadable results.
int campaignCommand(const CampaignCommandOptions& o);
// `terrace fmea DIR`: the fault-coverage table of a campaign's results; 2 no results or a bad
// requirements file, 3 unreadable results.
int fmeaCommand(const std::string& dir, const std::string& requirements, bool json);
// `terrace campaign plan`: the cases a claim "pass rate >= target at confidence" needs; 2 for a target of 0 or 1.
int campaignPlanCommand(double target, double confidence, std::size_t failures);
// KEYFILE (secret, 0600) and KEYFILE.pub; 2 when either exists.
int keygenCommand(const std::string& path, const std::string& name);
// LOG signed in place (or to `output`); 2 bad key file, 3 a log that cannot be signed (corrupt, truncated).
int signCommand(const std::string& log, const std::string& key_path, const std::string& output);
struct CalibrateOptions {
  std::vector<std::string> logs;
  std::string output;
  double scale = 1.0;
  std::vector<std::string> tasks;  // default: calibrate/calibrate.hpp kCalibratedTasks
};
// Exit 0: written; 2: bad usage or a log without a profile; 3: a log that cannot be read.
int calibrateCommand(const CalibrateOptions& o);
class LogFile;
// "signed by 'NAME' (ed25519:…): holds", or "not signed".
std::string signatureLine(const LogFile& log);

}  // namespace terrace
