#pragma once
// `terrace bisect --good REV --bad REV SCENARIO [--seed N]`: the first commit
// whose log of SCENARIO differs from GOOD's, and where it parts from its
// parent's log (tick, channel, field).
//
// Each probed commit is built in its own git worktree (bisect/commit_build.hpp),
// each build and each run under a deadline. A commit that does not build (in
// time), lacks the scenario or whose run fails is skipped, like `git bisect
// run`'s exit 125. The scenario and its robot are the probed commit's
// own. Behaviour is compared by log hash, then located with
// seekFirstDivergence (logs/log_seek.hpp).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bisect/commit_build.hpp"
#include "logs/compare.hpp"

namespace terrace {

struct BisectOptions {
  std::string good, bad;           // revisions
  std::string scenario;            // path relative to the repository's top level
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::string repo = ".";          // any path inside the repository
  std::string work_dir;            // default: $XDG_CACHE_HOME (or ~/.cache)/terrace/bisect
  int jobs = 2;                    // build processes at once
  double build_timeout_s = 1800;   // per probed commit's build
  double run_timeout_s = 600;      // per probed commit's run
  std::function<void(const std::string&)> say;  // progress lines
};

struct BisectProbe {
  std::string commit, subject;
  bool tested = false;
  std::string skipped;  // why it could not be tested ("does not build: ...", "no scenario")
  std::string hash, log;
  bool differs = false;  // from GOOD's log
};

struct BisectResult {
  bool found = false;              // false: GOOD and BAD give the same log
  std::string first_bad, subject;  // the first commit whose log differs
  std::string parent;              // the tested commit it was compared with (its parent unless that was skipped)
  std::vector<std::string> ambiguous;  // skipped commits that may be the first instead
  Divergence divergence;           // between the parent's log and first_bad's
  std::vector<BisectProbe> probes;  // in the order they ran
  int builds = 0, runs = 0;
  std::size_t commits = 0;         // in GOOD..BAD
};

// exit_code: 2 bad revisions or scenario, 4 what the environment failed (fork, git, a GOOD or BAD that cannot be built or run).
using BisectError = BuildError;

// Throws BisectError for bad revisions, a GOOD that cannot be tested, or git failing.
BisectResult bisect(const BisectOptions& options);

}  // namespace terrace
