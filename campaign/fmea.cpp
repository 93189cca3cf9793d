#include "campaign/fmea.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "fault_injection/fault_types.hpp"

namespace terrace {
namespace {

void addOnce(std::vector<std::string>& list, const std::string& v) {
  if (std::find(list.begin(), list.end(), v) == list.end()) list.push_back(v);
}

std::string joined(const std::vector<std::string>& v, const char* none = "—") {
  if (v.empty()) return none;
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string number(double v, const char* format = "%.3g") {
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

Fmea buildFmea(const std::vector<JsonValue>& results, const std::vector<Requirement>& requirements, const std::vector<JsonValue>& margins) {
  Fmea out;
  for (const FaultTypeSpec& t : faultTypes()) {
    FmeaRow row;
    row.type = t.type;
    row.kind = t.kind;
    for (const char* d : t.detected_by) row.detectors.push_back(d);
    std::set<std::string> detection_ids;  // requirements with a detection clause for this type
    for (const Requirement& r : requirements) {
      if (r.kind != RequirementKind::kReaction || std::find(r.faults.begin(), r.faults.end(), row.type) == r.faults.end()) continue;
      row.requirements.push_back(r.id);
      for (const std::string& s : r.states) addOnce(row.reactions, s);
      for (const std::string& c : r.conditions) addOnce(row.reactions, c);
      if (!r.states.empty() || !r.conditions.empty()) detection_ids.insert(r.id);
    }
    bool exercised = false, failed = false;
    std::map<std::string, std::pair<double, std::string>> worst;  // unit -> (robustness, requirement)
    for (const JsonValue& res : results) {
      const JsonValue* faults = res.get("faults");
      if (!faults) continue;
      bool has = false;
      for (const JsonValue& f : faults->items) has = has || f.str("type") == row.type;
      if (!has) continue;
      ++row.cases;
      row.passed += res.flag("passed");
      const JsonValue* verdicts = res.get("requirements");
      const JsonValue* summary = res.get("summary");
      bool own_failed = summary && summary->flag("fell");  // a fall fails a type with no requirement of its own too
      if (verdicts)
        for (const JsonValue& v : verdicts->items)
          own_failed = own_failed || (v.str("verdict") == "fail" &&
                                      std::find(row.requirements.begin(), row.requirements.end(), v.str("id")) != row.requirements.end());
      row.own_passed += !own_failed;
      if (!verdicts) continue;
      for (const JsonValue& v : verdicts->items) {
        const std::string id = v.str("id");
        if (std::find(row.requirements.begin(), row.requirements.end(), id) == row.requirements.end()) continue;
        const std::string verdict = v.str("verdict");
        if (verdict == "not exercised") continue;
        if (detection_ids.count(id)) {
          exercised = true;
          failed = failed || verdict == "fail";
          row.latency_bound = std::max(row.latency_bound, v.num("bound"));
          if (const JsonValue* per_window = v.get("latencies"))
            for (const JsonValue& x : per_window->items) row.latencies.push_back(x.number);
          row.undetected += static_cast<int>(v.num("undetected", 0));
        }
        const JsonValue* rob = v.get("robustness");
        if (rob && rob->type == JsonValue::Type::Number) {
          auto [it, fresh] = worst.try_emplace(v.str("unit"), rob->number, id);
          if (!fresh && rob->number < it->second.first) it->second = {rob->number, id};
        }
      }
    }
    // Units do not mix: the most violated unit's worst, else the detection's (s), else any.
    for (const auto& [unit, w] : worst) {
      const bool better = !row.has_robustness || (w.first < 0 && (row.worst_robustness >= 0 || w.first < row.worst_robustness)) ||
                          (row.worst_robustness >= 0 && w.first >= 0 && unit == "s");
      if (!better) continue;
      row.has_robustness = true;
      row.worst_robustness = w.first;
      row.robustness_unit = unit;
      row.robustness_requirement = w.second;
    }
    for (const JsonValue& m : margins) {
      if (m.str("fault_type") != row.type) continue;
      const std::string field = m.str("field").substr(m.str("field").find('.') + 1);
      const std::string outcome = m.str("outcome");
      row.margins.push_back(m.str("name") + ": " + field +
                            (outcome == "boundary" ? " holds at " + number(m.num("passes"), "%.6g") + ", fails at " + number(m.num("fails"), "%.6g")
                             : outcome == "no failure in the range" ? " holds up to " + number(m.num("fail_end"), "%.6g")
                                                                    : " fails at " + number(m.num("pass_end"), "%.6g")));
    }
    if (!row.latencies.empty()) row.worst_latency = quantile(row.latencies, 1.0);
    if (row.cases > 0) row.interval = clopperPearson(row.passed, row.cases), row.own_interval = clopperPearson(row.own_passed, row.cases);
    row.covered = !row.detectors.empty() && exercised && !failed;
    out.covered += row.covered;
    out.rows.push_back(row);
  }
  return out;
}

std::string fmeaRateText(std::size_t passed, std::size_t cases, const Interval& ci) {
  if (cases == 0) return "not run";
  return std::to_string(passed) + "/" + std::to_string(cases) + " (" + number(100.0 * ci.lo, "%.1f") + "–" + number(100.0 * ci.hi, "%.1f") + " %)";
}

std::string fmeaDetectionText(const FmeaRow& r) {
  if (r.latencies.empty() && r.undetected == 0) return "—";
  std::string s;
  if (!r.latencies.empty())
    s = number(quantile(r.latencies, 0)) + " / " + number(quantile(r.latencies, 0.5)) + " / " + number(quantile(r.latencies, 0.95)) + " / " +
        number(quantile(r.latencies, 1)) + " s";
  if (r.undetected) s += (s.empty() ? "" : ", ") + std::string("never ×") + std::to_string(r.undetected);
  return s + " (" + number(r.latency_bound) + " s)";
}

std::string fmeaText(const Fmea& f) {
  std::string s =
      "| fault type | kind | detector | reaction | requirements | cases | pass rate (95 % interval) | its requirements held (95 % interval) | detection min / median / p95 / max (bound) | worst robustness | margin | covered |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const FmeaRow& r : f.rows) {
    const std::string rate = fmeaRateText(r.passed, r.cases, r.interval), own = fmeaRateText(r.own_passed, r.cases, r.own_interval);
    const std::string latency = fmeaDetectionText(r);
    const std::string robust = r.has_robustness ? number(r.worst_robustness, "%+.3g") + " " + r.robustness_unit + " (" + r.robustness_requirement + ")" : "—";
    s += "| " + r.type + " | " + r.kind + " | " + joined(r.detectors, "none: no detector") + " | " + joined(r.reactions) + " | " +
         joined(r.requirements) + " | " + std::to_string(r.cases) + " | " + rate + " | " + own + " | " + latency + " | " + robust + " | " +
         joined(r.margins) + " | " + (r.covered ? "yes" : "no") + " |\n";
  }
  s += "\ndiagnostic coverage: " + std::to_string(f.covered) + " of " + std::to_string(f.rows.size()) + " fault types (" +
       number(100.0 * f.coverage(), "%.0f") + " %) have a detector and a detection requirement exercised and never failed\n";
  return s;
}

std::string fmeaJson(const Fmea& f) {
  JsonWriter j;
  j.begin();
  j.field("coverage", f.coverage());
  j.field("covered", static_cast<std::uint64_t>(f.covered));
  j.key("rows");
  j.beginArray();
  const auto list = [&](const char* key, const std::vector<std::string>& v) {
    j.key(key);
    j.beginArray();
    for (const std::string& x : v) j.value(x);
    j.endArray();
  };
  for (const FmeaRow& r : f.rows) {
    j.begin();
    j.field("type", r.type);
    j.field("kind", r.kind);
    list("detectors", r.detectors);
    list("reactions", r.reactions);
    list("requirements", r.requirements);
    list("margins", r.margins);
    j.field("cases", static_cast<std::uint64_t>(r.cases));
    j.field("passed", static_cast<std::uint64_t>(r.passed));
    j.key("interval");
    r.cases ? j.array({r.interval.lo, r.interval.hi}) : j.raw("null");
    j.field("own_passed", static_cast<std::uint64_t>(r.own_passed));  // every requirement judging the type held, and no fall
    j.key("own_interval");
    r.cases ? j.array({r.own_interval.lo, r.own_interval.hi}) : j.raw("null");
    j.key("worst_latency_s");
    r.worst_latency >= 0 ? j.value(r.worst_latency) : j.raw("null");
    j.field("latency_bound_s", r.latency_bound);
    j.key("detection_latency_s");  // the distribution over every detected window
    if (r.latencies.empty()) j.raw("null");
    else {
      j.begin();
      j.field("min", quantile(r.latencies, 0));
      j.field("median", quantile(r.latencies, 0.5));
      j.field("p95", quantile(r.latencies, 0.95));
      j.field("max", quantile(r.latencies, 1));
      j.field("windows", static_cast<std::uint64_t>(r.latencies.size()));
      j.end();
    }
    j.field("undetected", static_cast<std::uint64_t>(r.undetected));
    j.key("worst_robustness");
    r.has_robustness ? j.value(r.worst_robustness) : j.raw("null");
    j.field("robustness_unit", r.robustness_unit);
    j.field("robustness_requirement", r.robustness_requirement);
    j.field("covered", r.covered);
    j.end();
  }
  j.endArray();
  j.end();
  return j.str();
}

}  // namespace terrace
