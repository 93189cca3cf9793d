#include "campaign/margins.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "campaign/campaign.hpp"
#include "campaign/statistics.hpp"
#include "engine/core/exit_code.hpp"
#include "engine/scenario/yaml_fields.hpp"
#include "margin/margin.hpp"
#include "run/run.hpp"

namespace terrace {
namespace fs = std::filesystem;
namespace {

std::string marginLine(const CampaignMargin& m, const MarginResult& r) {
  JsonWriter j;
  j.begin();
  j.field("name", m.name);
  j.field("scenario", m.search.scenario_path);
  j.field("field", r.field_key);
  j.field("fault_type", r.fault_type);
  j.field("judged_by", m.search.criterion.empty() ? std::string("the case") : m.search.criterion);
  const char* outcome = r.outcome == MarginResult::Outcome::kBoundary    ? "boundary"
                        : r.outcome == MarginResult::Outcome::kNoFailure ? "no failure in the range"
                                                                         : "fails at the passing end";
  j.field("outcome", outcome);
  j.key("boundary");
  r.outcome == MarginResult::Outcome::kBoundary ? j.value(0.5 * (r.passes.value + r.fails.value)) : j.raw("null");
  j.field("passes", r.passes.value);
  j.field("fails", r.fails.value);
  j.field("pass_end", m.search.pass_end);
  j.field("fail_end", m.search.fail_end);
  j.field("tolerance", m.search.tolerance);
  j.field("runs", static_cast<std::uint64_t>(r.runs));
  j.field("monotone", r.monotone);
  j.field("passes_reproduce", r.passes.reproduce);
  j.field("fails_reproduce", r.fails.reproduce);
  j.end();
  return j.str();
}

// How far a margin reaches from its passing end toward its failing end: a
// boundary, or the range's end when nothing failed (at least that far), or 0.
double reach(const JsonValue& m) {
  const double dir = m.num("fail_end") > m.num("pass_end") ? 1.0 : -1.0;
  const std::string outcome = m.str("outcome");
  const double at = outcome == "boundary" ? m.num("boundary") : outcome == "no failure in the range" ? m.num("fail_end") : m.num("pass_end");
  return (at - m.num("pass_end")) * dir;
}

}  // namespace

namespace {
// DIR/margins.jsonl read back (campaign.hpp readJsonLinesFile: a torn last line is dropped and the margin runs again).
std::vector<ResultLine> marginLines(const std::string& dir) { return readJsonLinesFile((fs::path(dir) / "margins.jsonl").string(), "margin", "name"); }
}  // namespace

std::vector<JsonValue> readMarginsFile(const std::string& dir) {
  std::vector<JsonValue> out;
  for (ResultLine& line : marginLines(dir)) out.push_back(std::move(line.value));
  return out;
}

std::vector<CampaignMargin> parseMargins(const std::string& file, YamlFields& campaign) {
  std::vector<CampaignMargin> out;
  const YAML::Node n = campaign.node("margins");
  YamlFields all(file, n, "margins");
  const fs::path dir = fs::path(file).parent_path();
  for (auto it = n.begin(); it != n.end(); ++it) {
    CampaignMargin m;
    m.name = it->first.Scalar();
    const std::string key = "margins." + m.name;
    all.has(m.name);
    m.line = lineOf(it->first);
    YamlFields f(file, it->second, key);
    MarginOptions& o = m.search;
    o.scenario_path = (dir / f.requiredText("scenario")).lexically_normal().string();
    const YAML::Node fault = f.node("fault");
    if (!fault) f.fail(it->second, key + ".fault", "required key is missing");
    if (fault.IsScalar()) {
      o.fault = fault.Scalar();
    } else {
      YAML::Emitter e;
      e << YAML::Flow << fault;
      o.fault = e.c_str();
    }
    o.field = f.requiredText("param");
    if (!f.has("range")) f.fail(it->second, key + ".range", "required key is missing");
    const std::array<double, 2> range = f.vec<2>("range", {0, 0}, -1e9, 1e9);
    if (range[0] == range[1]) f.fail(f.node("range"), key + ".range", "the two ends are equal");
    o.pass_end = range[0];
    o.fail_end = range[1];
    o.tolerance = f.number("tol", std::fabs(range[1] - range[0]) / 100.0, 1e-9, 1e9);
    o.criterion = f.text("requirement", "");
    if (f.has("duration")) o.duration_s = f.number("duration", 0, 0.001, 3600);
    if (f.has("seed")) o.load.seed = static_cast<std::uint64_t>(f.number("seed", 0, 0, 9007199254740992.0));
    f.finish();
    try {
      loadScenario(o.scenario_path);
    } catch (const ScenarioError& e) {
      throw ScenarioError(file, m.line, key + ".scenario", e.what());
    }
    out.push_back(m);
  }
  return out;
}

bool runMargins(const std::vector<CampaignMargin>& margins, const std::string& dir, const std::string& requirements, int jobs) {
  const std::string path = (fs::path(dir) / "margins.jsonl").string();
  std::map<std::string, JsonValue> done;
  std::string kept;  // the complete lines: a torn last one is rewritten away before a margin is appended
  try {
    for (ResultLine& line : marginLines(dir)) {
      kept += line.text + "\n";
      done[line.value.str("name")] = std::move(line.value);
    }
  } catch (const ResultsError& e) {
    std::cerr << "terrace campaign: " << e.what() << "\n";
    return false;
  }
  if (fs::exists(path)) writeFileAtomically(path, kept);
  bool ok = true;
  for (const CampaignMargin& m : margins) {
    if (done.count(m.name)) continue;
    MarginOptions o = m.search;
    o.requirements = requirements;
    o.jobs = jobs;
    try {
      const MarginResult r = findMargin(o);
      const std::string line = marginLine(m, r);
      std::ofstream(path, std::ios::app) << line << "\n";
      done[m.name] = *parseJson(line);
      std::printf("margin %s: %s\n", m.name.c_str(), done[m.name].str("outcome").c_str());
    } catch (const std::exception& e) {
      std::cerr << "terrace campaign: margins." << m.name << ": " << e.what() << "\n";
      ok = false;
    }
  }
  if (!margins.empty()) {
    std::printf("%-22s %-36s %-12s %12s %12s %10s\n", "margin", "field", "judged by", "passes at", "fails at", "runs");
    for (const CampaignMargin& m : margins) {
      if (!done.count(m.name)) continue;
      const JsonValue& v = done[m.name];
      const std::string outcome = v.str("outcome");
      char passes[32], fails[32];
      std::snprintf(passes, sizeof passes, "%.6g", v.num("passes"));
      std::snprintf(fails, sizeof fails, "%.6g", v.num("fails"));
      std::printf("%-22s %-36s %-12s %12s %12s %10.0f%s\n", m.name.c_str(), v.str("field").c_str(), v.str("judged_by").c_str(),
                  outcome == "fails at the passing end" ? "—" : passes, outcome == "no failure in the range" ? "—" : fails, v.num("runs"),
                  outcome == "boundary" ? "" : ("  (" + outcome + ")").c_str());
    }
  }
  return ok;
}

int compareCampaigns(const std::string& a, const std::string& b) {
  std::vector<ResultLine> ra, rb;
  std::vector<JsonValue> ma, mb;
  try {
    ra = readResultsFile((fs::path(a) / "results.jsonl").string());
    rb = readResultsFile((fs::path(b) / "results.jsonl").string());
    ma = readMarginsFile(a);
    mb = readMarginsFile(b);
  } catch (const std::exception& e) {
    std::cerr << "terrace campaign compare: " << e.what() << "\n";
    return kExitBadLog;
  }
  if (ra.empty() && ma.empty()) {
    std::cerr << "terrace campaign compare: " << a << ": no results and no margins\n";
    return kExitBadInput;
  }
  int worse = 0;
  // Pass rates per cell: the same seeds give the same cases, so any drop is a change of behaviour.
  std::map<std::string, std::pair<std::array<std::size_t, 2>, std::array<std::size_t, 2>>> cells;  // (passed, cases) in A, in B
  const auto tally = [&](const std::vector<ResultLine>& rs, int side) {
    for (const ResultLine& l : rs) {
      auto& c = side == 0 ? cells[l.value.str("scenario") + "." + l.value.str("variant") + "." + l.value.str("fault_plan")].first
                          : cells[l.value.str("scenario") + "." + l.value.str("variant") + "." + l.value.str("fault_plan")].second;
      c[0] += l.value.flag("passed");
      ++c[1];
    }
  };
  tally(ra, 0);
  tally(rb, 1);
  if (!cells.empty()) std::printf("%-48s %18s %18s\n", "cell (scenario.variant.fault_plan)", a.c_str(), b.c_str());
  for (const auto& [cell, ab] : cells) {
    const auto& [pa, pb] = ab;
    const auto rate = [](const std::array<std::size_t, 2>& p) {
      if (p[1] == 0) return std::string("—");
      const Interval i = clopperPearson(p[0], p[1]);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%zu/%zu [%.0f-%.0f%%]", p[0], p[1], 100 * i.lo, 100 * i.hi);
      return std::string(buf);
    };
    const bool got_worse = pa[1] && pb[1] && static_cast<double>(pb[0]) / pb[1] < static_cast<double>(pa[0]) / pa[1];
    worse += got_worse;
    std::printf("%-48s %18s %18s%s\n", cell.c_str(), rate(pa).c_str(), rate(pb).c_str(), got_worse ? "  WORSE" : "");
  }
  if (!ma.empty() || !mb.empty()) {
    std::printf("\n%-22s %14s %14s %12s\n", "margin", a.c_str(), b.c_str(), "tolerance");
    std::map<std::string, const JsonValue*> by_name;
    for (const JsonValue& m : mb) by_name[m.str("name")] = &m;
    for (const JsonValue& m : ma) {
      const auto it = by_name.find(m.str("name"));
      const auto text = [](const JsonValue& v) {
        const std::string outcome = v.str("outcome");
        char buf[48];
        if (outcome == "boundary") std::snprintf(buf, sizeof buf, "%.6g", v.num("boundary"));
        else if (outcome == "no failure in the range") std::snprintf(buf, sizeof buf, "beyond %.6g", v.num("fail_end"));
        else std::snprintf(buf, sizeof buf, "none (fails)");
        return std::string(buf);
      };
      if (it == by_name.end()) {
        std::printf("%-22s %14s %14s\n", m.str("name").c_str(), text(m).c_str(), "missing");
        ++worse;
        continue;
      }
      const double tol = std::max(m.num("tolerance"), it->second->num("tolerance"));
      const bool got_worse = reach(*it->second) < reach(m) - tol;
      worse += got_worse;
      std::printf("%-22s %14s %14s %12.6g%s\n", m.str("name").c_str(), text(m).c_str(), text(*it->second).c_str(), tol, got_worse ? "  WORSE" : "");
    }
  }
  std::printf("compare: %d got worse\n", worse);
  return worse ? kExitDiffers : kExitOk;
}

}  // namespace terrace
