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
};

RunOutcome runCommand(const RunOptions& o);
int verifyCommand(const std::string& log, const std::string& golden, const std::string& manifest);
int diffCommand(const std::string& a, const std::string& b);
int infoCommand(const std::string& log, bool json);
struct ExportOptions {
  std::string channel, format = "csv", output;
  std::string layer;             // a foxglove.Grid field: csv or png of one message
  std::optional<double> time_s;  // with --layer: the last message at or before it
};
int exportCommand(const std::string& log, const ExportOptions& o);
int replayCommand(const std::string& log, const std::string& record);
int goldenUpdateCommand(const std::vector<std::string>& scenarios, const std::string& reason, const std::string& dir);

}  // namespace terrace
