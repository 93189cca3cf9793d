#pragma once
// `terrace bisect --good REV --bad REV SCENARIO [--seed N]`: the first commit
// whose log of SCENARIO differs from GOOD's, and where it parts from its
// parent's log (tick, channel, field).
//
// Each probed commit is built in its own git worktree under the work folder
// (outside the user's tree, whose checkout and uncommitted changes are never
// touched) with the project's own CMake build (Release, target terrace; the
// build dir at the depth of build/release, so ccache's relative paths hit the
// user's cache). Commits whose build inputs are the same tree (everything but
// scenarios/, golden/, docs/, tests/, bench/ and *.md) share one binary. A
// commit that does not build, or lacks the scenario, is skipped, like `git
// bisect run`'s exit 125. The scenario and its robot are the probed commit's
// own. Behaviour is compared by log hash, then located with
// seekFirstDivergence (logs/log_seek.hpp).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "logs/compare.hpp"

namespace terrace {

struct BisectOptions {
  std::string good, bad;           // revisions
  std::string scenario;            // path relative to the repository's top level
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::string repo = ".";          // any path inside the repository
  std::string work_dir;            // default: $XDG_CACHE_HOME (or ~/.cache)/terrace/bisect
  int jobs = 2;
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
struct BisectError : std::runtime_error {
  explicit BisectError(const std::string& what, int code = 2) : std::runtime_error(what), exit_code(code) {}
  int exit_code;
};

// Throws BisectError for bad revisions, a GOOD that cannot be tested, or git failing.
BisectResult bisect(const BisectOptions& options);

}  // namespace terrace
