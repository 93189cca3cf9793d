#include "replay/verify.hpp"

#include <cstdio>

#include "engine/core/exit_code.hpp"
#include "logs/fingerprint.hpp"
#include "engine/scenario/scenario.hpp"
#include "replay/replay.hpp"

namespace terrace {
namespace {


// Closed-loop comparison of two logs: bit for bit (`exact`, by hash checkpoints
// first) or every message within its channel's tolerance.
}  // namespace

int compareAndReport(const std::string& cmd, const LogFile& a, const LogFile& b, const std::string& name_a,
                     const std::string& name_b, const Tolerances& tol, bool exact, std::ostream& out) {
  const std::vector<std::string> diffs = platformDifferences(a.platformKey(), b.platformKey());
  if (!diffs.empty()) {
    out << cmd << ": build fingerprints differ, so bit-exactness is not promised; "
              << (exact ? "comparing bit for bit as asked" : "comparing closed-loop logs within per-channel tolerances") << ":\n";
    for (const auto& d : diffs) out << "  " << d << "\n";
  }
  const Divergence d = compareLogs(a, b, exact, tol);
  if (d.found) {
    out << cmd << ": FAILED — " << formatDivergence(d, name_a, name_b) << "\n";
    return kExitDiffers;
  }
  out << cmd << ": OK — " << a.path() << " matches " << b.path()
            << (exact ? " bit for bit" : " within tolerances") << " (hash " << a.hash() << ", " << a.messages().size()
            << " messages)\n";
  return kExitOk;
}

// Across builds whose numbers differ: the golden's recorded inputs and timing
// through this build's stack, every output within its tolerance (open loop:
// nothing amplifies the last bit), then the log's own closed-loop verdict.
namespace {

int verifyByReplay(const LogFile& log, const LogFile& golden, const Tolerances& tol, const Tolerances& closed_loop_tol,
                   std::ostream& out) {
  for (const char* key : {"scenario_name", "seed", "duration_ns"})
    if (log.metadataValue("terrace.run", key) != golden.metadataValue("terrace.run", key)) {
      out << "verify: FAILED — not the same case: " << key << " '" << log.metadataValue("terrace.run", key)
                << "' in the log, '" << golden.metadataValue("terrace.run", key) << "' in the golden\n";
      return kExitDiffers;
    }
  const std::string *sa = log.attachment("scenario.yaml"), *sb = golden.attachment("scenario.yaml");
  // Criteria and description judge or describe a run; they do not change it.
  if (!sa || !sb || behaviourOfScenario(*sa) != behaviourOfScenario(*sb)) {
    out << "verify: FAILED — not the same case: the scenario stored in the log differs from the golden's\n";
    return kExitDiffers;
  }
  if (!golden.digestOnlyTopics().empty()) {
    out << "verify: the golden is thinned (" << golden.digestOnlyTopics().size()
        << " channels kept as digests, so its inputs cannot be replayed): comparing the closed-loop logs within per-channel "
           "tolerances on the channels it keeps\n";
    return compareAndReport("verify", log, golden, "log", "golden", closed_loop_tol, false, out);
  }
  ReplayResult r;
  try {
    r = replayLog(golden, "", &tol);
  } catch (const std::exception& e) {
    out << "terrace verify: cannot replay the golden: " << e.what() << "\n";
    return kExitBadLog;
  }
  if (r.divergence.found) {
    out << "verify: FAILED (replay) after " << r.outputs_checked << " outputs within tolerances — "
              << formatDivergence(r.divergence, "golden", "this build") << "\n";
    return kExitDiffers;
  }
  out << "verify: replay of the golden through this build's stack: " << r.outputs_checked << " outputs from " << r.tasks_run
            << " task runs, all within tolerances; largest difference per output:\n";
  for (const auto& [topic, err] : r.max_error) {
    const auto n = r.inexact.count(topic) ? r.inexact.at(topic) : 0;
    char line[200];
    std::snprintf(line, sizeof line, "  %-28s max |d| %-10.3g (tolerance %.3g; %llu not bit-identical)\n", topic.c_str(), err,
                  tol.forTopic(topic), static_cast<unsigned long long>(n));
    out << line;
  }
  // Closed loop: the criteria of the run itself (older logs: it did not fall).
  if (log.metadataValue("terrace.result", "passed") == "false") {
    out << "verify: FAILED (closed loop) — the log's criteria failed: " << log.metadataValue("terrace.result", "criteria") << "\n";
    return kExitDiffers;
  }
  const std::string fell = log.metadataValue("terrace.result", "fell");
  if (fell.empty()) {
    out << "verify: FAILED — the log records no closed-loop verdict (terrace.result fell); re-record it with this terrace\n";
    return kExitDiffers;
  }
  if (fell == "true") {
    out << "verify: FAILED (closed loop) — the robot fell at " << log.metadataValue("terrace.result", "fell_at_ns") << " ns ("
              << log.metadataValue("terrace.result", "fell_reason") << ")\n";
    return kExitDiffers;
  }
  out << "verify: OK — replay within tolerances and the closed loop meets its criteria; " << log.path() << " hash "
            << log.hash() << ", golden " << golden.hash() << "\n";
  return kExitOk;
}

}  // namespace

int verifyLogs(const LogFile& log, const LogFile& golden, const Tolerances& tol, const Tolerances& replay_tol,
               const std::string& mode, std::ostream& out) {
  if (mode == "exact") return compareAndReport("verify", log, golden, "log", "golden", tol, true, out);
  if (mode == "tolerance") return compareAndReport("verify", log, golden, "log", "golden", tol, false, out);
  if (mode == "replay") {
    out << "verify: replay mode (asked for)\n";
    return verifyByReplay(log, golden, replay_tol, tol, out);
  }
  const std::vector<std::string> diffs = platformDifferences(log.platformKey(), golden.platformKey());
  if (diffs.empty()) return compareAndReport("verify", log, golden, "log", "golden", tol, true, out);
  out << "verify: build fingerprints differ:\n";
  for (const auto& d : diffs) out << "  " << d << "\n";
  if (log.hash() == golden.hash()) {
    out << "verify: OK — the log hashes are identical (" << log.hash() << "), so " << log.path() << " matches "
              << golden.path() << " bit for bit on this build too\n";
    return kExitOk;
  }
  out << "verify: replay mode — the hashes differ and a closed loop amplifies the last bit, so the golden's recorded inputs "
               "are replayed open-loop through this build's stack and its outputs compared within per-channel tolerances\n";
  return verifyByReplay(log, golden, replay_tol, tol, out);
}

}  // namespace terrace
