#include "margin/margin.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <thread>

#include "engine/core/exit_code.hpp"
#include "engine/core/number_text.hpp"
#include "fault_injection/fault_types.hpp"

namespace terrace {
namespace {

// Which value of the fault the field names.
struct FieldRef {
  enum class Kind { kStart, kDuration, kParam } kind = Kind::kParam;
  std::size_t param = 0, element = 0;
};

FieldRef parseField(const FaultSpec& f, const std::string& field) {
  FieldRef r;
  if (field == "start") return r.kind = FieldRef::Kind::kStart, r;
  if (field == "duration") return r.kind = FieldRef::Kind::kDuration, r;
  std::string name = field;
  std::optional<std::size_t> element;
  if (const std::size_t open = field.find('['); open != std::string::npos) {
    name = field.substr(0, open);
    const std::string digits = field.substr(open + 1, field.size() - open - 2);
    if (field.back() != ']' || digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
      throw MarginError("--param " + field + ": expected NAME or NAME[i]", kExitBadInput);
    element = std::stoul(digits);
  }
  std::string known = "start, duration";
  for (std::size_t i = 0; i < f.params.size(); ++i) {
    known += ", " + f.params[i].first;
    if (f.params[i].first != name) continue;
    const std::size_t size = f.params[i].second.size();
    if (size > 1 && !element) throw MarginError("--param " + field + ": " + name + " is a list of " + std::to_string(size) + ": name one element, " + name + "[1]", kExitBadInput);
    if (element && *element >= size) throw MarginError("--param " + field + ": " + name + " has " + std::to_string(size) + " element(s)", kExitBadInput);
    r.param = i;
    r.element = element.value_or(0);
    return r;
  }
  throw MarginError("--param " + field + ": fault " + f.type + " has no such field (" + known + ")", kExitBadInput);
}

void setField(FaultSpec& f, const FieldRef& r, double v) {
  switch (r.kind) {
    case FieldRef::Kind::kStart: f.start = fromSeconds(v); break;
    case FieldRef::Kind::kDuration: f.duration = fromSeconds(v); break;
    case FieldRef::Kind::kParam: f.params[r.param].second[r.element] = v; break;
  }
}

}  // namespace

MarginResult findMargin(const MarginOptions& o) {
  if (o.pass_end == o.fail_end) throw MarginError("--range: the two ends are equal", kExitBadInput);
  if (o.jobs < 1) throw MarginError("-j must be at least 1", kExitBadInput);
  // The plan: the scenario's faults (drawn from its seed, written out), the fault under study among them.
  const Scenario scenario = loadScenario(o.scenario_path, o.load);
  std::vector<FaultSpec> plan = scenario.faults;
  std::size_t index = plan.size();
  if (findFaultType(o.fault)) {
    for (std::size_t i = 0; i < plan.size() && index == plan.size(); ++i)
      if (plan[i].type == o.fault) index = i;
    if (index == plan.size())
      throw MarginError("--fault " + o.fault + ": the scenario has no " + o.fault + " fault; give the fault as YAML, e.g. --fault '{type: " + o.fault +
                            ", start: 1, duration: 0.5}'",
                        kExitBadInput);
  } else {
    // A YAML fault, appended: parsed (and checked) as the scenario would.
    LoadOptions with = o.load;
    with.overrides.push_back({"faults", "[" + o.fault + "]", true, "", 0});
    const std::vector<FaultSpec> all = loadScenario(o.scenario_path, with).faults;
    if (all.size() != plan.size() + 1)
      throw MarginError("--fault: expected one fault (a type or a YAML mapping without repeat), got " + std::to_string(all.size() - plan.size()), kExitBadInput);
    plan = all;
    index = plan.size() - 1;
  }
  const FieldRef field = parseField(plan[index], o.field);
  std::vector<ScenarioOverride> base;
  for (const ScenarioOverride& ov : o.load.overrides)
    if (ov.key != "faults") base.push_back(ov);  // the plan is written whole
  const double tolerance = o.tolerance > 0 ? o.tolerance : std::fabs(o.fail_end - o.pass_end) / 100.0;
  // Probes on a grid a tenth of the tolerance fine: values a person can type.
  const double quantum = std::pow(10.0, std::floor(std::log10(tolerance / 10.0)));
  const double per_unit = std::round(1.0 / quantum);  // a whole number when the grid is finer than 1
  const auto onGrid = [&](double v) { return quantum < 1.0 ? std::round(v * per_unit) / per_unit : std::round(v / quantum) * quantum; };
  if (!o.criterion.empty()) {
    bool known = false;
    for (const CriterionSpec& c : scenario.criteria) known = known || c.name == o.criterion;
    if (!o.requirements.empty())
      for (const Requirement& q : loadRequirements(o.requirements)) known = known || q.id == o.criterion;
    if (!known) throw MarginError("'" + o.criterion + "' is neither a criterion of the scenario nor a requirement" +
                                      (o.requirements.empty() ? "" : " of " + o.requirements), kExitBadInput);
  }

  ScratchDir work("terrace-margin");
  const TrialRunner trials(work.path(), o.requirements, o.run_timeout_s);
  MarginResult res;
  res.fault_type = plan[index].type;
  res.field_key = "faults[" + std::to_string(index) + "]." +
                  (field.kind == FieldRef::Kind::kParam ? "parameters." + o.field : o.field);
  const auto caseAt = [&](double v) {
    std::vector<FaultSpec> p = plan;
    setField(p[index], field, v);
    TrialCase c{o.scenario_path, scenario.seed, o.duration_s, base};
    c.overrides.push_back({"faults", faultPlanYaml(p), false, "", 0});
    return c;
  };
  // Probes the values at once (one thread per trial, each its own scratch slot).
  const auto probe = [&](const std::vector<double>& values) {
    std::vector<MarginProbe> out(values.size());
    std::vector<std::thread> threads;
    std::exception_ptr error;
    std::mutex m;
    for (std::size_t k = 0; k < values.size(); ++k)
      threads.emplace_back([&, k] {
        try {
          const TrialCase c = caseAt(values[k]);
          const TrialResult r = trials.run(c, static_cast<int>(k));
          MarginProbe& p = out[k];
          p.value = values[k];
          p.reproduce = c.reproduce();
          p.fails = o.criterion.empty() ? !r.failed.empty() : r.fails(o.criterion);
          if (!o.criterion.empty()) p.robustness = r.robustness(o.criterion);
        } catch (...) {
          std::lock_guard<std::mutex> lock(m);
          if (!error) error = std::current_exception();
        }
      });
    for (std::thread& t : threads) t.join();
    if (error) {
      try {
        std::rethrow_exception(error);
      } catch (const TrialError& e) {
        throw MarginError(e.what(), e.exit_code);
      }
    }
    for (const MarginProbe& p : out) {
      res.probes.push_back(p);
      if (o.say) o.say("  run " + std::to_string(res.probes.size()) + ": " + o.field + " = " + shortestText(p.value) + (p.fails ? "  FAIL" : "  pass"));
    }
    return out;
  };
  const std::vector<MarginProbe> ends = probe({o.pass_end, o.fail_end});
  res.passes = ends[0];
  res.fails = ends[1];
  if (ends[0].fails) res.outcome = MarginResult::Outcome::kFailsAtPassEnd;
  else if (!ends[1].fails) res.outcome = MarginResult::Outcome::kNoFailure;
  while (res.outcome == MarginResult::Outcome::kBoundary && std::fabs(res.fails.value - res.passes.value) > tolerance) {
    std::vector<double> values;
    const double lo = res.passes.value, step = (res.fails.value - lo) / (o.jobs + 1);
    for (int k = 1; k <= o.jobs; ++k) {
      const double v = onGrid(lo + step * k);
      if (v != lo && v != res.fails.value && (values.empty() || v != values.back())) values.push_back(v);
    }
    if (values.empty()) break;  // the grid cannot split the bracket further
    const std::vector<MarginProbe> round = probe(values);
    // The bracket: the last pass before the first failure.
    std::size_t first_fail = round.size();
    for (std::size_t k = 0; k < round.size() && first_fail == round.size(); ++k)
      if (round[k].fails) first_fail = k;
    for (std::size_t k = first_fail + 1; k < round.size(); ++k) res.monotone = res.monotone && round[k].fails;
    if (first_fail > 0) res.passes = round[first_fail - 1];
    if (first_fail < round.size()) res.fails = round[first_fail];
  }
  res.runs = trials.runs();
  return res;
}

}  // namespace terrace
