#include "bisect/bisect.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "logs/log_file.hpp"
#include "logs/log_seek.hpp"

namespace terrace {
namespace fs = std::filesystem;
namespace {

class Prober {
 public:
  Prober(const BisectOptions& o, CommitBuilds& builds) : o_(o), builds_(builds) {}

  BisectProbe probe(const std::string& commit) {
    if (const auto it = done_.find(commit); it != done_.end()) return it->second;
    BisectProbe p;
    p.commit = commit;
    p.subject = gitMust(builds_.top(), {"log", "-1", "--format=%s", commit}, "git log " + commit);
    const auto wt = builds_.checkout(commit);  // removed when this returns or throws
    const fs::path scenario = fs::path(wt->path()) / o_.scenario;
    if (!fs::exists(scenario)) {
      p.skipped = "the commit has no " + o_.scenario;
    } else {
      say(commit.substr(0, 12) + " (" + p.subject + ")");
      const std::string bin = builds_.binary(commit, *wt, &p.skipped);
      if (!bin.empty()) run(p, bin, scenario.string());
    }
    done_[commit] = p;
    return p;
  }

  int runs() const { return runs_; }
  void say(const std::string& s) const { builds_.say(s); }

 private:
  void run(BisectProbe& p, const std::string& bin, const std::string& scenario) {
    const std::string log = (fs::path(builds_.work()) / "logs" / (p.commit.substr(0, 12) + ".mcap")).string();
    std::remove(log.c_str());
    std::vector<std::string> args = {bin, "run", scenario, "--quiet", "--record", log};
    if (o_.seed) args.insert(args.end(), {"--seed", std::to_string(*o_.seed)});
    if (o_.duration_s) args.insert(args.end(), {"--duration", std::to_string(*o_.duration_s)});
    RunChildOptions ro;
    ro.timeout_s = o_.run_timeout_s;
    const ChildResult r = runChild(args, ro);
    ++runs_;
    if (r.interrupted) throw BuildError("interrupted while running " + p.commit.substr(0, 12));
    // Exit 1 is a run whose criteria failed: still a log to compare.
    if ((r.code != 0 && r.code != 1) || !fs::exists(log)) {
      p.skipped = "its run failed (" + r.describe() + "): " + trimmed(r.out).substr(0, 300);
      return;
    }
    // Its hash recomputed from its messages (the chain audit), not taken as stored.
    const auto l = LogFile::load(log, false);
    if (!l->complete()) {
      p.skipped = "its log is not usable: " + l->problem().describe(log);
      return;
    }
    p.tested = true;
    p.hash = l->hash();
    p.log = log;
  }

  const BisectOptions& o_;
  CommitBuilds& builds_;
  std::map<std::string, BisectProbe> done_;
  int runs_ = 0;
};

}  // namespace

BisectResult bisect(const BisectOptions& o) {
  if (o.scenario.empty()) throw BisectError("give a SCENARIO (a path relative to the repository's top level)", 2);
  const std::string top = repositoryTop(o.repo);
  std::string scenario = o.scenario;
  // A path given relative to the working directory inside the repository: make it relative to the top level.
  if (fs::path(scenario).is_absolute() || fs::exists(scenario)) {
    const fs::path rel = fs::relative(fs::weakly_canonical(fs::absolute(scenario)), fs::weakly_canonical(top));
    if (!rel.empty() && rel.begin()->string() != "..") scenario = rel.string();
  }
  const auto resolve = [&](const std::string& rev, const char* which) {
    const ChildResult p = git(top, {"rev-parse", "--verify", "--quiet", rev + "^{commit}"});
    if (p.code != 0) throw BisectError(std::string("--") + which + " " + rev + ": not a commit of " + top, 2);
    return trimmed(p.out);
  };
  const std::string good = resolve(o.good, "good"), bad = resolve(o.bad, "bad");
  if (good == bad) throw BisectError("--good and --bad are the same commit", 2);
  if (git(top, {"merge-base", "--is-ancestor", good, bad}).code != 0)
    throw BisectError("--good " + o.good + " is not an ancestor of --bad " + o.bad, 2);
  std::vector<std::string> commits;
  {
    std::istringstream in(gitMust(top, {"rev-list", "--reverse", "--ancestry-path", good + ".." + bad}, "git rev-list"));
    for (std::string c; std::getline(in, c);)
      if (!c.empty()) commits.push_back(c);
  }
  BisectOptions opt = o;
  opt.scenario = scenario;
  const std::string work = o.work_dir.empty() ? defaultWorkDir(top, "bisect") : o.work_dir;
  CommitBuilds builds({top, work, o.jobs, o.build_timeout_s, o.say});
  Prober prober(opt, builds);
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
  res.builds = builds.builds(), res.runs = prober.runs();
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
  // Both logs were audited when their hashes were read (LogFile::load).
  if (const auto d = seekFirstDivergence(parent_log, first_log)) {
    res.divergence = *d;
  } else {
    const auto a = LogFile::load(parent_log), c = LogFile::load(first_log);
    res.divergence = compareLogs(*a, *c, true, Tolerances{});
  }
  res.builds = builds.builds(), res.runs = prober.runs();
  return res;
}

}  // namespace terrace
