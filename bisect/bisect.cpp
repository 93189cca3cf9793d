#include "bisect/bisect.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <xxhash.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "logs/log_file.hpp"
#include "logs/log_seek.hpp"

namespace terrace {
namespace fs = std::filesystem;
namespace {

struct Proc {
  int code = -1;
  std::string out;  // standard output and error (when not sent to a file)
};

// Runs args[0] with args in `cwd`; output to `log` (appended) or captured.
Proc runProcess(const std::vector<std::string>& args, const std::string& cwd = "", const std::string& log = "") {
  int pipefd[2] = {-1, -1};
  if (log.empty() && pipe(pipefd) != 0) throw BisectError("pipe failed", 4);
  const pid_t pid = fork();
  if (pid < 0) throw BisectError("fork failed", 4);
  if (pid == 0) {
    const int out = log.empty() ? pipefd[1] : ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (out < 0) _exit(126);
    dup2(out, STDOUT_FILENO);
    dup2(out, STDERR_FILENO);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  Proc r;
  if (log.empty()) {
    close(pipefd[1]);
    char buf[4096];
    for (ssize_t n; (n = read(pipefd[0], buf, sizeof buf)) != 0;) {
      if (n < 0) {
        if (errno == EINTR) continue;
        break;
      }
      r.out.append(buf, static_cast<std::size_t>(n));
    }
    close(pipefd[0]);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return r;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string tailOf(const std::string& path, std::size_t lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) out += all[i] + "\n";
  return out;
}

class Git {
 public:
  explicit Git(std::string top) : top_(std::move(top)) {}
  Proc operator()(std::vector<std::string> args) const {
    args.insert(args.begin(), {"git", "-C", top_});
    return runProcess(args);
  }
  std::string must(const std::vector<std::string>& args, const std::string& what) const {
    const Proc p = (*this)(args);
    if (p.code != 0) throw BisectError(what + ": " + trim(p.out), 4);
    return trim(p.out);
  }

 private:
  std::string top_;
};

// The build inputs of a commit: its tree without what the terrace binary does
// not depend on. Two commits with the same key build the same binary.
std::string buildKey(const Git& git, const std::string& commit) {
  const std::string tree = git.must({"ls-tree", "-r", "--full-tree", commit}, "git ls-tree " + commit);
  std::istringstream in(tree);
  XXH3_state_t* st = XXH3_createState();
  XXH3_64bits_reset(st);
  for (std::string line; std::getline(in, line);) {
    const std::size_t tab = line.find('\t');
    const std::string path = tab == std::string::npos ? line : line.substr(tab + 1);
    const bool unused = path.rfind("scenarios/", 0) == 0 || path.rfind("golden/", 0) == 0 || path.rfind("docs/", 0) == 0 ||
                        path.rfind("tests/", 0) == 0 || path.rfind("bench/", 0) == 0 ||
                        (path.size() > 3 && path.compare(path.size() - 3, 3, ".md") == 0);
    if (!unused) XXH3_64bits_update(st, line.data(), line.size());
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(XXH3_64bits_digest(st)));
  XXH3_freeState(st);
  return buf;
}

std::string defaultWorkDir(const std::string& top) {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  const fs::path base = xdg && *xdg ? fs::path(xdg) : fs::path(home && *home ? home : "/tmp") / ".cache";
  char h[17];
  std::snprintf(h, sizeof h, "%016llx", static_cast<unsigned long long>(XXH3_64bits(top.data(), top.size())));
  return (base / "terrace" / "bisect" / (fs::path(top).filename().string() + "-" + std::string(h, 8))).string();
}

class Prober {
 public:
  Prober(const BisectOptions& o, const Git& git, std::string top, std::string work)
      : o_(o), git_(git), top_(std::move(top)), work_(std::move(work)) {
    fs::create_directories(fs::path(work_) / "bin");
    fs::create_directories(fs::path(work_) / "logs");
    fs::create_directories(fs::path(work_) / "wt");
  }

  BisectProbe probe(const std::string& commit) {
    if (const auto it = done_.find(commit); it != done_.end()) return it->second;
    BisectProbe p;
    p.commit = commit;
    p.subject = git_.must({"log", "-1", "--format=%s", commit}, "git log " + commit);
    const std::string key = buildKey(git_, commit);
    const fs::path wt = fs::path(work_) / "wt" / commit.substr(0, 12);
    const fs::path bin_dir = fs::path(work_) / "bin" / key;
    const fs::path bin = bin_dir / "terrace";
    std::error_code ec;
    git_({"worktree", "remove", "--force", wt.string()});
    fs::remove_all(wt, ec);
    git_.must({"worktree", "add", "--detach", "--force", wt.string(), commit}, "git worktree add " + commit);
    const auto cleanup = [&]() {
      git_({"worktree", "remove", "--force", wt.string()});
      fs::remove_all(wt, ec);
    };
    const fs::path scenario = wt / o_.scenario;
    if (!fs::exists(scenario)) {
      p.skipped = "the commit has no " + o_.scenario;
    } else {
      if (!fs::exists(bin)) {
        const std::string log = (fs::path(work_) / "logs" / (commit.substr(0, 12) + ".build.txt")).string();
        std::remove(log.c_str());
        say("building " + commit.substr(0, 12) + " (" + p.subject + ") in " + wt.string());
        const auto t0 = std::chrono::steady_clock::now();
        const fs::path build = wt / "build" / "release";  // the depth of the user's build/release: ccache hits
        Proc c = runProcess({"cmake", "-S", wt.string(), "-B", build.string(), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release"}, "", log);
        if (c.code == 0) c = runProcess({"cmake", "--build", build.string(), "-j", std::to_string(o_.jobs), "--target", "terrace"}, "", log);
        ++builds_;
        if (c.code != 0) {
          p.skipped = "does not build (" + log + "): " + trim(tailOf(log, 3));
        } else {
          fs::create_directories(bin_dir);
          fs::copy_file(build / "terrace", bin, fs::copy_options::overwrite_existing, ec);
          if (fs::exists(build / "terrace_png.so")) fs::copy_file(build / "terrace_png.so", bin_dir / "terrace_png.so", fs::copy_options::overwrite_existing, ec);
          if (ec) p.skipped = "cannot keep its binary: " + ec.message();
          const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          char buf[64];
          std::snprintf(buf, sizeof buf, "built in %.0f s", s);
          say(std::string("  ") + buf);
        }
      } else {
        say("reusing the binary of the same build inputs for " + commit.substr(0, 12) + " (" + p.subject + ")");
      }
      if (p.skipped.empty()) {
        const std::string log = (fs::path(work_) / "logs" / (commit.substr(0, 12) + ".mcap")).string();
        std::vector<std::string> args = {bin.string(), "run", scenario.string(), "--quiet", "--record", log};
        if (o_.seed) args.insert(args.end(), {"--seed", std::to_string(*o_.seed)});
        if (o_.duration_s) args.insert(args.end(), {"--duration", std::to_string(*o_.duration_s)});
        const Proc r = runProcess(args);
        ++runs_;
        // Exit 1 is a run whose criteria failed: still a log to compare.
        if ((r.code != 0 && r.code != 1) || !fs::exists(log)) {
          p.skipped = "its run failed (exit " + std::to_string(r.code) + "): " + trim(r.out).substr(0, 300);
        } else {
          const auto l = LogFile::load(log);
          p.tested = true;
          p.hash = l->hash();
          p.log = log;
        }
      }
    }
    cleanup();
    done_[commit] = p;
    return p;
  }

  int builds() const { return builds_; }
  int runs() const { return runs_; }
  void say(const std::string& s) const {
    if (o_.say) o_.say(s);
  }

 private:
  const BisectOptions& o_;
  const Git& git_;
  std::string top_, work_;
  std::map<std::string, BisectProbe> done_;
  int builds_ = 0, runs_ = 0;
};

}  // namespace

BisectResult bisect(const BisectOptions& o) {
  if (o.scenario.empty()) throw BisectError("give a SCENARIO (a path relative to the repository's top level)");
  const Proc t = runProcess({"git", "-C", o.repo, "rev-parse", "--show-toplevel"});
  if (t.code != 0) throw BisectError(o.repo + " is not inside a git repository: " + trim(t.out));
  const std::string top = trim(t.out);
  const Git git(top);
  std::string scenario = o.scenario;
  // A path given relative to the working directory inside the repository: make it relative to the top level.
  if (fs::path(scenario).is_absolute() || fs::exists(scenario)) {
    const fs::path rel = fs::relative(fs::weakly_canonical(fs::absolute(scenario)), fs::weakly_canonical(top));
    if (!rel.empty() && rel.begin()->string() != "..") scenario = rel.string();
  }
  const auto resolve = [&](const std::string& rev, const char* which) {
    const Proc p = git({"rev-parse", "--verify", "--quiet", rev + "^{commit}"});
    if (p.code != 0) throw BisectError(std::string("--") + which + " " + rev + ": not a commit of " + top);
    return trim(p.out);
  };
  const std::string good = resolve(o.good, "good"), bad = resolve(o.bad, "bad");
  if (good == bad) throw BisectError("--good and --bad are the same commit");
  if (git({"merge-base", "--is-ancestor", good, bad}).code != 0)
    throw BisectError("--good " + o.good + " is not an ancestor of --bad " + o.bad);
  std::vector<std::string> commits;
  {
    std::istringstream in(git.must({"rev-list", "--reverse", "--ancestry-path", good + ".." + bad}, "git rev-list"));
    for (std::string c; std::getline(in, c);)
      if (!c.empty()) commits.push_back(c);
  }
  BisectOptions opt = o;
  opt.scenario = scenario;
  const std::string work = o.work_dir.empty() ? defaultWorkDir(top) : o.work_dir;
  Prober prober(opt, git, top, work);
  BisectResult res;
  res.commits = commits.size();
  prober.say(std::to_string(commits.size()) + " commits after good " + good.substr(0, 12) + " up to bad " + bad.substr(0, 12) +
             "; scenario " + scenario + (o.seed ? ", seed " + std::to_string(*o.seed) : "") + "; work folder " + work);
  const auto record = [&](BisectProbe p, const std::string* good_hash) {
    p.differs = p.tested && good_hash && p.hash != *good_hash;
    res.probes.push_back(p);
    prober.say("  " + p.commit.substr(0, 12) + " " + (p.tested ? (p.differs ? "DIFFERS" : "same") + std::string(" (log hash ") + p.hash + ")"
                                                             : "skipped: " + p.skipped));
    return p;
  };
  const BisectProbe g = record(prober.probe(good), nullptr);
  if (!g.tested) throw BisectError("--good " + o.good + " cannot be tested: " + g.skipped, 4);
  const BisectProbe b = record(prober.probe(bad), &g.hash);
  res.builds = prober.builds(), res.runs = prober.runs();
  if (!b.tested) throw BisectError("--bad " + o.bad + " cannot be tested: " + b.skipped, 4);
  if (!b.differs) return res;  // the same log at both ends: nothing to find
  // The first differing commit is in [lo, hi]; commits[hi] is known to differ.
  std::size_t lo = 0, hi = commits.size() - 1;
  std::vector<std::size_t> skipped;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    // The testable commit nearest to mid within [lo, hi).
    std::optional<std::size_t> pick;
    for (std::size_t d = 0; d < hi - lo && !pick; ++d) {
      for (const long cand : {static_cast<long>(mid) - static_cast<long>(d), static_cast<long>(mid) + static_cast<long>(d)}) {
        if (cand < static_cast<long>(lo) || cand >= static_cast<long>(hi)) continue;
        const std::size_t c = static_cast<std::size_t>(cand);
        if (std::find(skipped.begin(), skipped.end(), c) != skipped.end()) continue;
        const BisectProbe p = record(prober.probe(commits[c]), &g.hash);
        if (!p.tested) {
          skipped.push_back(c);
          continue;
        }
        pick = c;
        if (p.differs) hi = c;
        else lo = c + 1;
        break;
      }
    }
    if (!pick) break;  // everything in [lo, hi) is skipped
  }
  res.found = true;
  res.first_bad = commits[hi];
  for (const auto& p : res.probes)
    if (p.commit == res.first_bad) res.subject = p.subject;
  for (std::size_t i = lo; i < hi; ++i) res.ambiguous.push_back(commits[i]);
  // Compare with the newest tested commit before it that gives GOOD's log.
  std::string parent_log = g.log;
  res.parent = good;
  for (std::size_t i = hi; i-- > 0;) {
    const auto it = std::find_if(res.probes.begin(), res.probes.end(), [&](const BisectProbe& p) { return p.commit == commits[i]; });
    if (it != res.probes.end() && it->tested && !it->differs) {
      parent_log = it->log, res.parent = it->commit;
      break;
    }
  }
  std::string first_log;
  for (const auto& p : res.probes)
    if (p.commit == res.first_bad) first_log = p.log;
  if (const auto d = seekFirstDivergence(parent_log, first_log)) {
    res.divergence = *d;
  } else {
    const auto a = LogFile::load(parent_log), c = LogFile::load(first_log);
    res.divergence = compareLogs(*a, *c, true, Tolerances{});
  }
  res.builds = prober.builds(), res.runs = prober.runs();
  return res;
}

}  // namespace terrace
