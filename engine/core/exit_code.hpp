#pragma once
// The exit codes of every `terrace` subcommand, one table (README.md, --help):
// scripts and CI jobs branch on them, so they never change meaning.
namespace terrace {

enum ExitCode {
  kExitOk = 0,        // ok / passed / identical
  kExitDiffers = 1,   // the behaviour failed or differs: a criterion or requirement failed, a fall, a divergence
  kExitBadInput = 2,  // bad usage or a bad input file (scenario, campaign, requirements, manifest, key)
  kExitBadLog = 3,    // a bad, corrupt, truncated or unreadable log (a hash chain that does not recompute)
  kExitInternal = 4,  // an environment or internal failure: a build that cannot start, Chromium missing, a crash
};

inline constexpr const char* kExitCodeTable =
    "Exit codes (every subcommand):\n"
    "  0  ok: passed, identical, written\n"
    "  1  the behaviour failed or differs: a criterion or requirement failed, a fall, a divergence\n"
    "  2  bad usage or a bad input file (scenario, campaign, requirements, manifest, key)\n"
    "  3  a bad log: corrupt, truncated, unreadable, or a hash chain that does not recompute\n"
    "  4  an environment or internal failure: a build that cannot start, Chromium missing, a crash\n";

}  // namespace terrace
