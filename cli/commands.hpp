#pragma once
// The `terrace` subcommands. Each returns the process exit code:
//   0 ok · 1 behaviour differs / check failed · 2 bad usage or bad input file ·
//   3 corrupt, truncated or unreadable log.
#include <optional>
#include <string>
#include <vector>

namespace terrace {

enum ExitCode { kExitOk = 0, kExitDiffers = 1, kExitBadInput = 2, kExitBadLog = 3 };

struct RunOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::string record;
  std::string summary_json;
  std::optional<double> snapshot_at_s;
  std::string snapshot;
  std::string resume;
  std::string compression = "zstd";
  int zstd_level = 3;
  bool quiet = false;
};

struct RunOutcome {
  int exit_code = kExitOk;
  std::string hash;
  std::uint64_t messages = 0;
  std::uint64_t seed = 0;
  std::string scenario_name;
  std::vector<std::pair<std::string, std::string>> platform;  // the log's build fingerprint (platform key)
};

RunOutcome runCommand(const RunOptions& o);
// mode: "auto" (bit for bit on the same build fingerprint; across fingerprints
// identical hashes pass, else replay), "exact", "tolerance" (closed-loop logs
// within the manifest's tolerances) or "replay" (the golden's inputs through
// this build's stack within the replay tolerances, then the log's verdict).
int verifyCommand(const std::string& log, const std::string& golden, const std::string& manifest, const std::string& mode);
int diffCommand(const std::string& a, const std::string& b);
int infoCommand(const std::string& log, bool json);
struct ExportOptions {
  std::string channel, format = "csv", output;
  std::string layer;             // a foxglove.Grid field: csv or png of one message
  std::optional<double> time_s;  // with --layer: the last message at or before it
};
int exportCommand(const std::string& log, const ExportOptions& o);
int replayCommand(const std::string& log, const std::string& record);
struct GoldenUpdateOptions {
  std::vector<std::string> scenarios;  // default: every one in the manifest
  std::string reason, dir = "golden";
  std::optional<double> duration_s;    // the golden's length; default: the manifest's, else the scenario's
};
int goldenUpdateCommand(const GoldenUpdateOptions& o);

}  // namespace terrace
