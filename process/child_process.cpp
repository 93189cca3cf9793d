#include "process/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace terrace {
namespace {

std::atomic<bool> g_interrupted{false};

void onInterrupt(int) { g_interrupted = true; }

double nowS() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

void catchInterrupts() {
  struct sigaction sa {};
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupted() { return g_interrupted; }

pid_t spawnChild(const std::vector<std::string>& args, const SpawnOptions& o) {
  if (args.empty()) throw std::runtime_error("spawnChild: no program");
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    setpgid(0, 0);  // its own group: a deadline stops the child and anything it started
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    const int devnull = ::open("/dev/null", O_RDWR);
    int out = o.output_fd >= 0 ? o.output_fd : devnull;
    if (!o.output.empty()) out = ::open(o.output.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (out < 0) _exit(126);
    const int err = o.error.empty() ? out : ::open(o.error.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    dup2(devnull, STDIN_FILENO);
    dup2(out, STDOUT_FILENO);
    dup2(err >= 0 ? err : out, STDERR_FILENO);
    if (!o.cwd.empty() && chdir(o.cwd.c_str()) != 0) _exit(126);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    // This very binary (a fork's /proc/self/exe is its parent's), not what the
    // path holds now: a rebuild meanwhile must not split the work between two builds.
    if (o.self) execv("/proc/self/exe", argv.data());
    execvp(argv[0], argv.data());
    std::fprintf(stderr, "cannot execute %s: %s\n", args[0].c_str(), std::strerror(errno));
    _exit(127);
  }
  setpgid(pid, pid);
  return pid;
}

int stopChildGroup(pid_t pid, double grace_s) {
  kill(-pid, SIGTERM);
  int status = 0;
  const double until = nowS() + grace_s;
  while (nowS() < until) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid || (r < 0 && errno != EINTR)) {
      kill(-pid, SIGKILL);  // anything it left in its group
      return status;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(-pid, SIGKILL);
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::string ChildResult::describe() const {
  char buf[96];
  if (timed_out) std::snprintf(buf, sizeof buf, "timed out after %g s", timeout_s);
  else if (interrupted) std::snprintf(buf, sizeof buf, "interrupted");
  else if (code > 128) std::snprintf(buf, sizeof buf, "killed by signal %d (%s)", code - 128, strsignal(code - 128));
  else std::snprintf(buf, sizeof buf, "exit %d", code);
  return buf;
}

ChildResult runChild(const std::vector<std::string>& args, const RunChildOptions& o) {
  int pipefd[2] = {-1, -1};
  const bool capture = o.output.empty();
  if (capture && pipe2(pipefd, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  SpawnOptions so;
  so.cwd = o.cwd;
  so.output = o.output;
  so.output_fd = capture ? pipefd[1] : -1;
  so.self = o.self;
  const pid_t pid = spawnChild(args, so);
  ChildResult r;
  r.timeout_s = o.timeout_s;
  if (capture) {
    close(pipefd[1]);
    fcntl(pipefd[0], F_SETFL, O_NONBLOCK);  // what the group left holding the pipe cannot block the drain
  }
  const double deadline = o.timeout_s > 0 ? nowS() + o.timeout_s : 0;
  int status = 0;
  bool reaped = false;
  while (!reaped) {
    if (capture) {
      pollfd p{pipefd[0], POLLIN, 0};
      if (poll(&p, 1, 50) > 0) {
        char buf[4096];
        const ssize_t n = read(pipefd[0], buf, sizeof buf);
        if (n > 0) r.out.append(buf, static_cast<std::size_t>(n));
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) {
      reaped = true;
      kill(-pid, SIGKILL);  // anything it started and left behind
    } else if (interrupted() || (deadline > 0 && nowS() >= deadline)) {
      r.interrupted = interrupted();
      r.timed_out = !r.interrupted;
      status = stopChildGroup(pid);
      reaped = true;
    }
  }
  if (capture) {
    char buf[4096];
    for (ssize_t n; (n = read(pipefd[0], buf, sizeof buf)) > 0;) r.out.append(buf, static_cast<std::size_t>(n));
    close(pipefd[0]);
  }
  if (r.timed_out) r.code = 124;
  else r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return r;
}

}  // namespace terrace
