#pragma once
// verify and diff without the CLI: the report goes to `out`, the result is
// the exit code (0 same, 1 differs, 3 a log cannot be used). Campaigns call
// these for their golden cases.
#include <ostream>
#include <string>

#include "logs/compare.hpp"
#include "logs/log_file.hpp"

namespace terrace {

// Closed-loop comparison of two logs: bit for bit (`exact`, by hash
// checkpoints first) or every message within its channel's tolerance.
int compareAndReport(const std::string& cmd, const LogFile& a, const LogFile& b, const std::string& name_a,
                     const std::string& name_b, const Tolerances& tol, bool exact, std::ostream& out);

// mode: "auto" (bit for bit on the same build fingerprint; across fingerprints
// identical hashes pass, else replay), "exact", "tolerance" or "replay" (the
// golden's inputs through this build's stack within `replay_tol`, then the
// log's closed-loop criteria).
int verifyLogs(const LogFile& log, const LogFile& golden, const Tolerances& tol, const Tolerances& replay_tol,
               const std::string& mode, std::ostream& out);

}  // namespace terrace
