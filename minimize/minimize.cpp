#include "minimize/minimize.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>

#include "check/requirements.hpp"
#include "engine/core/exit_code.hpp"
#include "fault_injection/fault_types.hpp"
#include "logs/log_file.hpp"
#include "process/child_process.hpp"
#include "run/json.hpp"
#include "run/run.hpp"

namespace terrace {
namespace fs = std::filesystem;
namespace {

std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact form
  return std::string(buf, r.ptr);
}

std::string planYaml(const std::vector<FaultSpec>& plan) {
  std::string s = "[";
  for (std::size_t i = 0; i < plan.size(); ++i) s += (i ? ", " : "") + faultYaml(plan[i]);
  return s + "]";
}

// Times in whole milliseconds: what a person would write, and what the window search resolves.
Time toMs(Time t) { return (t + kMillisecond / 2) / kMillisecond * kMillisecond; }

class Minimizer {
 public:
  Minimizer(const MinimizeOptions& o, std::string work) : o_(o), work_(std::move(work)) {
    for (const ScenarioOverride& ov : o.load.overrides)
      if (!(ov.append && ov.key == "faults")) base_.push_back(ov);  // the plan is replaced whole
    seed_ = loadScenario(o.scenario_path, o.load).seed;
  }

  std::vector<FaultSpec> fullPlan() {
    const Scenario s = loadScenario(o_.scenario_path, o_.load);
    return s.faults;
  }

  // Runs the case with `plan` in a child process (a crash or a hang of one
  // trial is its verdict, "crash" or "timeout", not the end of minimize); the
  // names of what failed: criteria by name, requirements by id.
  std::vector<std::string> failures(const std::vector<FaultSpec>& plan) {
    const std::string key = planYaml(plan);
    if (const auto it = cache_.find(key); it != cache_.end()) return it->second;
    std::vector<ScenarioOverride> overrides = base_;
    overrides.push_back({"faults", key, false, "", 0});
    const std::string command = runCommandLine(o_.scenario_path, seed_, o_.duration_s, overrides);
    const std::string summary = (fs::path(work_) / "trial.json").string(), log = (fs::path(work_) / "trial.mcap").string();
    std::remove(summary.c_str());
    std::remove(log.c_str());
    // The same binary as this one ("terrace" in the reproducible command line).
    const std::string self = shellQuote(fs::read_symlink("/proc/self/exe").string());
    const std::string cmd = self + command.substr(std::string("terrace").size()) + " --quiet --concurrency none --summary-json " +
                            shellQuote(summary) + (o_.requirements.empty() ? "" : " --record " + shellQuote(log));
    RunChildOptions ro;
    ro.timeout_s = o_.run_timeout_s;
    const ChildResult r = runChild({"/bin/sh", "-c", cmd}, ro);
    ++runs_;
    if (r.interrupted) throw MinimizeError("interrupted", kExitInternal);
    std::vector<std::string> failed;
    if (r.timed_out) {
      failed.push_back("timeout");
    } else if (r.code >= 128) {
      failed.push_back("crash");
    } else if (r.code != 0 && r.code != 1) {
      throw MinimizeError("a trial could not run (" + r.describe() + "): " + r.out.substr(0, 400), r.code);
    } else {
      std::ifstream in(summary);
      std::stringstream text;
      text << in.rdbuf();
      const auto doc = parseJson(text.str());
      if (!doc) throw MinimizeError("a trial wrote no summary (" + summary + ")", kExitInternal);
      if (const JsonValue* cs = doc->get("criteria"))
        for (const JsonValue& c : cs->items)
          if (!c.flag("passed")) failed.push_back(c.str("name"));
      if (!o_.requirements.empty()) {
        const auto l = LogFile::load(log);
        for (const RequirementResult& q : checkRequirements(*l, requirements_))
          if (q.verdict == Verdict::kFail) failed.push_back(q.id);
      }
    }
    std::remove(log.c_str());
    cache_[key] = failed;
    return failed;
  }

  bool fails(const std::vector<FaultSpec>& plan) {
    const int before = runs_;
    const auto f = failures(plan);
    const bool yes = std::find(f.begin(), f.end(), criterion_) != f.end();
    if (runs_ != before)
      say("  run " + std::to_string(runs_) + ": " + std::to_string(plan.size()) + " fault(s) " + (yes ? "FAIL" : "pass") + "  " + planYaml(plan));
    return yes;
  }

  // Zeller's ddmin: a 1-minimal subset of `c` that still fails (c fails).
  std::vector<FaultSpec> ddmin(std::vector<FaultSpec> c) {
    std::size_t n = 2;
    while (c.size() >= 2) {
      const std::size_t size = c.size();
      std::vector<std::vector<FaultSpec>> parts(std::min(n, size));
      for (std::size_t i = 0; i < size; ++i) parts[i * parts.size() / size].push_back(c[i]);
      bool reduced = false;
      for (const auto& p : parts)
        if (fails(p)) {
          c = p, n = 2, reduced = true;
          break;
        }
      // Complements (with two parts they are the parts themselves, already tried).
      if (!reduced && parts.size() > 2)
        for (std::size_t k = 0; k < parts.size() && !reduced; ++k) {
          std::vector<FaultSpec> complement;
          for (std::size_t j = 0; j < parts.size(); ++j)
            if (j != k) complement.insert(complement.end(), parts[j].begin(), parts[j].end());
          if (fails(complement)) c = complement, n = std::max<std::size_t>(n - 1, 2), reduced = true;
        }
      if (!reduced) {
        if (n >= size) break;
        n = std::min(2 * n, size);
      }
    }
    return c;
  }

  // Shortens fault i from its end, then from its start, while the plan still fails.
  void narrowWindow(std::vector<FaultSpec>& plan, std::size_t i) {
    const Time tick = kMillisecond;
    FaultSpec& f = plan[i];
    {
      Time lo = tick, hi = f.duration;  // hi fails
      for (int s = 0; s < o_.window_steps && hi - lo > 2 * tick; ++s) {
        const Time mid = toMs(lo + (hi - lo) / 2);
        std::vector<FaultSpec> trial = plan;
        trial[i].duration = mid;
        if (fails(trial)) hi = mid;
        else lo = mid;
      }
      f.duration = hi;
    }
    {
      const Time end = f.start + f.duration;
      Time lo = f.start, hi = end - tick;  // lo fails
      for (int s = 0; s < o_.window_steps && hi - lo > 2 * tick; ++s) {
        const Time mid = toMs(lo + (hi - lo) / 2);
        std::vector<FaultSpec> trial = plan;
        trial[i].start = mid;
        trial[i].duration = end - mid;
        if (fails(trial)) lo = mid;
        else hi = mid;
      }
      f.duration = end - lo;
      f.start = lo;
    }
  }

  // Moves each parameter of fault i that has a neutral value toward it while the plan still fails.
  void shrinkMagnitudes(std::vector<FaultSpec>& plan, std::size_t i) {
    const FaultTypeSpec* type = findFaultType(plan[i].type);
    if (!type) return;
    for (const FaultParamSpec& ps : type->params) {
      if (!std::isfinite(ps.neutral)) continue;
      auto it = std::find_if(plan[i].params.begin(), plan[i].params.end(), [&](const auto& p) { return p.first == ps.name; });
      if (it == plan[i].params.end()) continue;
      const std::size_t k = static_cast<std::size_t>(it - plan[i].params.begin());
      const std::vector<double> orig = it->second;
      if (std::all_of(orig.begin(), orig.end(), [&](double v) { return v == ps.neutral; })) continue;
      const auto at = [&](double t) {
        std::vector<double> v = orig;
        for (double& x : v) x = x + t * (ps.neutral - x);
        return v;
      };
      double lo = 0.0, hi = 1.0;  // lo fails; hi is the neutral value
      for (int s = 0; s < o_.magnitude_steps; ++s) {
        const double mid = 0.5 * (lo + hi);
        std::vector<FaultSpec> trial = plan;
        trial[i].params[k].second = at(mid);
        if (fails(trial)) lo = mid;
        else hi = mid;
      }
      plan[i].params[k].second = at(lo);
    }
  }

  void setCriterion(const std::string& c) { criterion_ = c; }
  void loadRequirementsFile() {
    if (!o_.requirements.empty()) requirements_ = loadRequirements(o_.requirements);
  }
  int runs() const { return runs_; }
  void say(const std::string& s) const {
    if (o_.say) o_.say(s);
  }

 private:
  const MinimizeOptions& o_;
  std::string work_;  // the trials' summary and log
  std::vector<ScenarioOverride> base_;
  std::uint64_t seed_ = 0;
  std::vector<Requirement> requirements_;
  std::map<std::string, std::vector<std::string>> cache_;
  std::string criterion_;
  int runs_ = 0;
};

}  // namespace

std::string faultYaml(const FaultSpec& f) {
  std::string s = "{type: " + f.type + ", target: " + f.target + ", start: " + secondsText(f.start) +
                  ", duration: " + secondsText(f.duration);
  if (!f.params.empty()) {
    s += ", parameters: {";
    for (std::size_t i = 0; i < f.params.size(); ++i) {
      const auto& [name, v] = f.params[i];
      s += (i ? ", " : "") + name + ": ";
      if (v.size() == 1) {
        s += num(v[0]);
      } else {
        s += "[";
        for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + num(v[k]);
        s += "]";
      }
    }
    s += "}";
  }
  return s + "}";
}

MinimizeResult minimizeFaultPlan(const MinimizeOptions& o) {
  // A folder of its own for the trials, removed on every exit path.
  std::string work = (fs::temp_directory_path() / "terrace-minimize.XXXXXX").string();
  if (!mkdtemp(work.data())) throw MinimizeError("cannot make a temporary folder", kExitInternal);
  struct Cleanup {
    std::string dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{work};
  Minimizer m(o, work);
  m.loadRequirementsFile();
  MinimizeResult res;
  res.original = m.fullPlan();
  if (res.original.empty()) throw MinimizeError(o.scenario_path + ": the case has no fault plan to minimize", 2);
  const std::vector<std::string> failed = m.failures(res.original);
  if (failed.empty()) throw MinimizeError("the case passes with its whole fault plan: nothing fails to minimize for", 0);
  res.criterion = o.criterion.empty() ? failed.front() : o.criterion;
  if (std::find(failed.begin(), failed.end(), res.criterion) == failed.end()) {
    std::string list;
    for (const auto& f : failed) list += (list.empty() ? "" : ", ") + f;
    throw MinimizeError("'" + res.criterion + "' does not fail with the whole plan (what fails: " + list + ")", 2);
  }
  m.setCriterion(res.criterion);
  m.say("minimizing " + std::to_string(res.original.size()) + " fault(s) for the failure of " + res.criterion);
  if (m.fails({})) {
    res.fails_without_faults = true;
  } else {
    std::vector<FaultSpec> plan = m.ddmin(res.original);
    for (std::size_t i = 0; i < plan.size(); ++i) m.narrowWindow(plan, i);
    for (std::size_t i = 0; i < plan.size(); ++i) m.shrinkMagnitudes(plan, i);
    if (!m.fails(plan)) throw MinimizeError("internal: the minimal plan does not fail (non-monotone behaviour?)", 4);
    res.minimal = plan;
  }
  res.runs = m.runs();
  res.faults_yaml = "faults:\n";
  for (const FaultSpec& f : res.minimal) res.faults_yaml += "  - " + faultYaml(f) + "\n";
  if (res.minimal.empty()) res.faults_yaml = "faults: []\n";
  std::vector<ScenarioOverride> ovs;
  for (const ScenarioOverride& ov : o.load.overrides)
    if (!(ov.append && ov.key == "faults")) ovs.push_back(ov);
  ovs.push_back({"faults", planYaml(res.minimal), false, "", 0});
  const Scenario s = loadScenario(o.scenario_path, o.load);
  res.reproduce = runCommandLine(o.scenario_path, s.seed, o.duration_s, ovs);
  return res;
}

}  // namespace terrace
