#include "falsify/falsify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "campaign/campaign.hpp"
#include "engine/core/exit_code.hpp"
#include "engine/core/number_text.hpp"
#include "minimize/minimize.hpp"

namespace terrace {
namespace {

// Six significant digits: what a person would type (the text is the value the run uses).
std::string sixDigits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A unit coordinate as the field's value (YAML scalar text).
std::string valueAt(const VariationSpec& v, double u) {
  u = std::clamp(u, 0.0, 1.0);
  if (!v.uniform) return v.choice[std::min(v.choice.size() - 1, static_cast<std::size_t>(u * static_cast<double>(v.choice.size())))];
  if (v.log_uniform) return sixDigits(v.lo == v.hi ? v.lo : std::exp(std::log(v.lo) + (std::log(v.hi) - std::log(v.lo)) * u));
  return sixDigits(v.lo + (v.hi - v.lo) * u);
}

std::string rangeText(const VariationSpec& v) {
  if (!v.uniform) {
    std::string s;
    for (const std::string& c : v.choice) s += (s.empty() ? "" : ", ") + c;
    return "choice [" + s + "]";
  }
  return std::string(v.log_uniform ? "log_uniform" : "uniform") + " [" + shortestText(v.lo) + ", " + shortestText(v.hi) + "]";
}

const CampaignCase& pickCell(const Campaign& c, const FalsifyOptions& o) {
  std::vector<const CampaignCase*> cells;  // one case (the first seed) per cell
  for (const CampaignCase& k : c.cases) {
    if ((!o.scenario.empty() && k.scenario_name != o.scenario) || (!o.variant.empty() && k.variant != o.variant) ||
        (!o.plan.empty() && k.fault_plan != o.plan))
      continue;
    if (o.seed && k.seed != *o.seed) continue;
    const bool seen = std::any_of(cells.begin(), cells.end(), [&](const CampaignCase* x) {
      return x->scenario_name == k.scenario_name && x->variant == k.variant && x->fault_plan == k.fault_plan;
    });
    if (!seen) cells.push_back(&k);
  }
  if (cells.size() == 1) return *cells.front();
  std::string list;
  for (std::size_t i = 0; i < cells.size() && i < 8; ++i) list += (i ? ", " : "") + cells[i]->scenario_name + "." + cells[i]->variant + "." + cells[i]->fault_plan;
  if (cells.empty()) throw FalsifyError("no case of " + c.path + " matches --scenario/--variant/--plan/--seed", kExitBadInput);
  throw FalsifyError(std::to_string(cells.size()) + " cells match (" + list + (cells.size() > 8 ? ", …" : "") +
                         "): pick one with --scenario, --variant and --plan",
                     kExitBadInput);
}

}  // namespace

FalsifyResult falsify(const FalsifyOptions& o) {
  const Campaign campaign = loadCampaign(o.campaign_file);
  const CampaignCase& cell = pickCell(campaign, o);
  LoadOptions load;
  load.seed = cell.seed;
  load.overrides = cell.overrides;
  const Scenario scenario = loadScenario(cell.scenario_path, load);
  // The box: the scenario's own variations (the course: positions, step heights), then the fault plan's draws.
  std::vector<VariationSpec> box = o.course_variations ? scenario.variation_specs : std::vector<VariationSpec>{};
  box.insert(box.end(), scenario.fault_draws.begin(), scenario.fault_draws.end());
  FalsifyResult res;
  res.cell = cell.scenario_name + "." + cell.variant + "." + cell.fault_plan + " seed " + std::to_string(cell.seed);
  if (box.empty())
    throw FalsifyError(res.cell + ": nothing is drawn (no variations, and the fault plan writes no distribution in place of a start, duration, target or parameter)",
                       kExitBadInput);
  for (const VariationSpec& v : box) res.dimensions.push_back({v.key, rangeText(v)});
  const std::string requirements = campaign.requirements;
  if (requirements.empty()) throw FalsifyError(o.campaign_file + ": falsify minimizes a requirement's robustness: the campaign needs `requirements:`", kExitBadInput);
  if (!o.requirement.empty()) {
    bool known = false;
    for (const Requirement& q : loadRequirements(requirements)) known = known || q.id == o.requirement;
    if (!known) throw FalsifyError("--requirement " + o.requirement + ": no such requirement in " + requirements, kExitBadInput);
  }

  ScratchDir work("terrace-falsify");
  const TrialRunner trials(work.path(), requirements, o.run_timeout_s, "all");  // one trial at a time: all cores to it
  const auto caseAt = [&](const std::vector<double>& u) {
    TrialCase c{cell.scenario_path, cell.seed, cell.duration_s, cell.overrides};
    for (std::size_t i = 0; i < box.size(); ++i) {
      // A variation is pinned by replacing its entry with a one-value choice (its draw still
      // taken from the stream, so the fault plan's draws stay where they were); a fault field is set.
      if (box[i].in_fault_plan) c.overrides.push_back({box[i].key, valueAt(box[i], u[i]), false, "", 0});
      else c.overrides.push_back({"variations[" + std::to_string(i) + "]", "{key: '" + box[i].key + "', choice: [" + valueAt(box[i], u[i]) + "]}", false, "", 0});
    }
    return c;
  };
  // The objective: the requirement's normalized robustness (the least over
  // every exercised requirement without --requirement); a case where it is
  // not exercised holds it vacuously: kVacuous, above any exercised value
  // (a clause's margin is at most its bound, a trunk's clearance a few times
  // the fall height), so the search never prefers a case that tests nothing.
  // Exercised values are not capped: above one bound of margin they still
  // tell a nearer miss from a farther one.
  std::vector<std::pair<std::vector<double>, std::string>> decided;  // each evaluated point, and what gave its value
  const Objective objective = [&](const std::vector<double>& u) {
    TrialResult r;
    try {
      r = trials.run(caseAt(u));
    } catch (const TrialError& e) {
      throw FalsifyError(e.what(), e.exit_code);
    }
    constexpr double kVacuous = 10.0;
    Evaluation e{kVacuous, false};
    std::string by;
    for (const RequirementResult& q : r.requirements) {
      if (!o.requirement.empty() && q.id != o.requirement) continue;
      if (q.verdict == Verdict::kFail) e.fails = true;
      if (q.has_robustness && q.normalized < e.value) e.value = q.normalized, by = q.id + " (" + q.clause + ")";
    }
    if (r.fails("timeout") || r.fails("crash")) e = {-1.0, true}, by = r.fails("timeout") ? "timeout" : "crash";
    decided.emplace_back(u, by);
    if (o.say) {
      std::string point;
      for (std::size_t i = 0; i < box.size(); ++i) point += (i ? ", " : "") + box[i].key + " = " + valueAt(box[i], u[i]);
      char v[32];
      std::snprintf(v, sizeof v, "%+.4f", e.value);
      o.say("  run " + std::to_string(trials.runs()) + ": " + v + (e.fails ? " FAIL " : "      ") + by + "  " + point);
    }
    return e;
  };
  const SearchResult s = searchMinimum(box.size(), objective, o.search);
  res.evaluations = s.evaluations;
  res.first_failure = s.first_failure;
  res.robustness = s.best_value.value;
  res.fails = s.best_value.fails;
  for (std::size_t i = 0; i < box.size(); ++i) res.best.emplace_back(box[i].key, valueAt(box[i], s.best[i]));
  const TrialCase best = caseAt(s.best);
  res.reproduce = best.reproduce();
  for (const auto& [u, by] : decided)
    if (u == s.best) res.decided_by = by;
  if (res.fails && o.minimize) {
    MinimizeOptions m;
    m.scenario_path = cell.scenario_path;
    m.load.seed = cell.seed;
    m.load.overrides = best.overrides;
    m.duration_s = cell.duration_s;
    m.requirements = requirements;
    m.criterion = o.requirement;
    m.run_timeout_s = o.run_timeout_s;
    try {
      const MinimizeResult mr = minimizeFaultPlan(m);
      res.minimal_plan = mr.faults_yaml;
      res.minimal_reproduce = mr.reproduce;
    } catch (const MinimizeError& e) {
      res.minimal_plan = std::string("(minimize: ") + e.what() + ")\n";
    }
  }
  return res;
}

}  // namespace terrace
