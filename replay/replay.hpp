#pragma once
// Open-loop replay: the recorded inputs of the stack (sensors, commands) and
// the recorded task timing are fed to a fresh stack built from the scenario
// and robot stored in the log, without the simulator; every stack output is
// checked against the recorded one. Everything else in the log is passed
// through, so a replay recorded to a new log hashes like the original when the
// stack behaves the same.
#include <map>
#include <optional>
#include <string>

#include "logs/compare.hpp"
#include "logs/log_file.hpp"

namespace terrace {

struct ReplayError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ReplayResult {
  std::uint64_t outputs_checked = 0;
  std::uint64_t tasks_run = 0;
  Divergence divergence;  // found == false when every output matched
  std::string hash;       // of the replayed message stream
  // With tolerances: per output topic, the largest |recorded - replayed| over
  // its floating-point fields, and the number of outputs that were not bit-identical.
  std::map<std::string, double> max_error;
  std::map<std::string, std::uint64_t> inexact;
};

// Every stack output is compared bit for bit, or, given `tolerances` (another
// build's log: no closed loop amplifies the last bit here), each floating-point
// field within its topic's tolerance and every other field exactly. Throws
// ReplayError when the log cannot be replayed (no stored scenario, a scenario
// or robot this build rejects).
ReplayResult replayLog(const LogFile& log, const std::string& record_path, const Tolerances* tolerances = nullptr);

}  // namespace terrace
