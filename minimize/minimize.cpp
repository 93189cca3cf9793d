#include "minimize/minimize.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/core/exit_code.hpp"
#include "fault_injection/fault_types.hpp"
#include "run/run.hpp"
#include "trial/trial.hpp"

namespace terrace {
namespace {

// Times in whole milliseconds: what a person would write, and what the window search resolves.
Time toMs(Time t) { return (t + kMillisecond / 2) / kMillisecond * kMillisecond; }

// An override that writes the fault plan or a key inside it (`faults[1].start`, falsify's): the
// trials replace the plan whole, with every value written out.
bool isPlanOverride(const ScenarioOverride& ov) { return ov.key == "faults" || ov.key.rfind("faults[", 0) == 0; }

class Minimizer {
 public:
  Minimizer(const MinimizeOptions& o, const std::string& work) : o_(o), trials_(work, o.requirements, o.run_timeout_s) {
    for (const ScenarioOverride& ov : o.load.overrides)
      if (!isPlanOverride(ov)) base_.push_back(ov);  // the plan is replaced whole
    seed_ = loadScenario(o.scenario_path, o.load).seed;
  }

  std::vector<FaultSpec> fullPlan() {
    const Scenario s = loadScenario(o_.scenario_path, o_.load);
    return s.faults;
  }

  // The case with `plan` as one trial (trial/trial.hpp): the names of what
  // failed, criteria by name, requirements by id.
  std::vector<std::string> failures(const std::vector<FaultSpec>& plan) {
    const std::string key = faultPlanYaml(plan);
    if (const auto it = cache_.find(key); it != cache_.end()) return it->second;
    TrialCase c{o_.scenario_path, seed_, o_.duration_s, base_};
    c.overrides.push_back({"faults", key, false, "", 0});
    std::vector<std::string> failed;
    try {
      failed = trials_.run(c).failed;
    } catch (const TrialError& e) {
      throw MinimizeError(e.what(), e.exit_code);
    }
    cache_[key] = failed;
    return failed;
  }

  bool fails(const std::vector<FaultSpec>& plan) {
    const int before = runs();
    const auto f = failures(plan);
    const bool yes = std::find(f.begin(), f.end(), criterion_) != f.end();
    if (runs() != before)
      say("  run " + std::to_string(runs()) + ": " + std::to_string(plan.size()) + " fault(s) " + (yes ? "FAIL" : "pass") + "  " + faultPlanYaml(plan));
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
  int runs() const { return trials_.runs(); }
  void say(const std::string& s) const {
    if (o_.say) o_.say(s);
  }

 private:
  const MinimizeOptions& o_;
  TrialRunner trials_;
  std::vector<ScenarioOverride> base_;
  std::uint64_t seed_ = 0;
  std::map<std::string, std::vector<std::string>> cache_;
  std::string criterion_;
};

}  // namespace

MinimizeResult minimizeFaultPlan(const MinimizeOptions& o) {
  // A folder of its own for the trials, removed on every exit path.
  std::optional<ScratchDir> work;
  try {
    work.emplace("terrace-minimize");
  } catch (const TrialError& e) {
    throw MinimizeError(e.what(), e.exit_code);
  }
  Minimizer m(o, work->path());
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
    if (!isPlanOverride(ov)) ovs.push_back(ov);
  ovs.push_back({"faults", faultPlanYaml(res.minimal), false, "", 0});
  const Scenario s = loadScenario(o.scenario_path, o.load);
  res.reproduce = runCommandLine(o.scenario_path, s.seed, o.duration_s, ovs);
  return res;
}

}  // namespace terrace
