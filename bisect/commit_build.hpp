#pragma once
// A commit of the repository built in a git worktree of its own, outside the
// user's tree (whose checkout and uncommitted changes are never touched), with
// the project's own CMake build (Release, target terrace; the build folder at
// the depth of build/release, so ccache's relative paths hit the user's
// cache). Commits whose build inputs are the same tree (everything but
// scenarios/, golden/, docs/, tests/, bench/ and *.md) share one binary. Used
// by `terrace bisect` (each probed commit) and `terrace golden materialize`
// (a golden's recorded commit).
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "process/child_process.hpp"

namespace terrace {

// exit_code: 2 bad input (revisions, paths), 4 the environment (git, fork, an interrupt).
struct BuildError : std::runtime_error {
  explicit BuildError(const std::string& what, int code = 4) : std::runtime_error(what), exit_code(code) {}
  int exit_code;
};

// `git -C top ARGS`, captured.
ChildResult git(const std::string& top, std::vector<std::string> args);
// The same, or BuildError naming `what` and git's message.
std::string gitMust(const std::string& top, const std::vector<std::string>& args, const std::string& what);
std::string trimmed(std::string s);
// The repository's top level for any path inside it (BuildError, code 2, outside one).
std::string repositoryTop(const std::string& path);
// $XDG_CACHE_HOME (or ~/.cache)/terrace/KIND/REPO-HASH: per repository, outside it.
std::string defaultWorkDir(const std::string& top, const std::string& kind);

struct CommitBuildOptions {
  std::string top;                // the repository's top level
  std::string work;               // wt/, bin/, logs/ below it
  int jobs = 2;                   // build processes at once
  double build_timeout_s = 1800;  // per build (cmake configure + build)
  std::function<void(const std::string&)> say;  // progress lines
};

class CommitBuilds {
 public:
  explicit CommitBuilds(CommitBuildOptions o);

  // A fresh checkout of a commit, removed (worktree and folder) when it goes
  // out of scope: on every exit path, an exception or an interrupt included.
  class Worktree {
   public:
    Worktree(const CommitBuilds& owner, std::string path);
    ~Worktree();
    Worktree(const Worktree&) = delete;
    Worktree& operator=(const Worktree&) = delete;
    const std::string& path() const { return path_; }

   private:
    const CommitBuilds& owner_;
    std::string path_;
  };
  std::unique_ptr<Worktree> checkout(const std::string& commit) const;

  // The terrace binary for commit's build inputs: reused, or built in `wt`.
  // Empty when it does not build (or not in time), with the reason in `why`.
  std::string binary(const std::string& commit, const Worktree& wt, std::string* why);

  int builds() const { return builds_; }
  const std::string& work() const { return o_.work; }
  const std::string& top() const { return o_.top; }
  void say(const std::string& s) const {
    if (o_.say) o_.say(s);
  }

 private:
  std::string buildKey(const std::string& commit) const;
  CommitBuildOptions o_;
  int builds_ = 0;
};

}  // namespace terrace
