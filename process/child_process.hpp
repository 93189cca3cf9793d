#pragma once
// Child processes for the tools that run other programs (campaign cases,
// bisect's builds and runs, minimize's trials, materializing a golden): each in
// its own process group, killed with its parent, with a deadline after which
// the whole group is stopped, so a crash or a hang of a child is a verdict of
// the tool, never the end of it.
#include <sys/types.h>

#include <string>
#include <vector>

namespace terrace {

struct SpawnOptions {
  std::string cwd;             // "" = the parent's
  std::string output;          // stdout and stderr to this file (appended); "" = to `output_fd`
  int output_fd = -1;          // with output "": stdout and stderr here (-1: /dev/null)
  std::string error;           // stderr alone to this file (truncated); overrides for stderr
  bool self = false;           // exec this very binary (/proc/self/exe) rather than args[0]
};
// Forks and execs args (args[0] is the program, looked up in PATH). The child
// leads its own process group and dies with the parent; stdin is /dev/null.
// Throws std::runtime_error when it cannot fork.
pid_t spawnChild(const std::vector<std::string>& args, const SpawnOptions& o);
// SIGTERM to the child's group, SIGKILL after `grace_s`; reaps the child. Returns its wait status.
int stopChildGroup(pid_t pid, double grace_s = 2.0);

struct ChildResult {
  int code = -1;           // exit status; 128 + signal when killed; 124 when timed out
  bool timed_out = false;
  bool interrupted = false;  // this process got SIGINT or SIGTERM while waiting (the child was stopped)
  std::string out;         // stdout + stderr when captured
  std::string describe() const;  // "exit 3", "killed by signal 11 (Segmentation fault)", "timed out after 600 s"
  double timeout_s = 0;
};

struct RunChildOptions {
  std::string cwd, output;  // output: a file (appended); "" = captured in ChildResult::out
  double timeout_s = 0;     // 0 = no deadline
  bool self = false;
};
// Runs a child to completion or to its deadline.
ChildResult runChild(const std::vector<std::string>& args, const RunChildOptions& o = {});

// SIGINT and SIGTERM set a flag (instead of ending the process) that runChild
// checks, so a tool interrupted by the user stops its child and unwinds (its
// worktrees and temporary files removed) before it exits. Idempotent.
void catchInterrupts();
bool interrupted();

}  // namespace terrace
