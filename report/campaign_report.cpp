#include "report/campaign_report.hpp"

#include "campaign/campaign.hpp"
#include "campaign/fmea.hpp"
#include "campaign/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "campaign/campaign.hpp"
#include "logs/log_file.hpp"
#include "report/page.hpp"
#include "report/svg.hpp"
#include "run/json.hpp"

namespace terrace {
namespace fs = std::filesystem;
namespace {


std::string rateColour(double r) {
  if (r >= 1.0) return "#cfeedd";
  if (r >= 0.8) return "#f3efc4";
  if (r > 0.0) return "#f6d9c4";
  return "#f1c6c2";
}

// A strip of dots (one per case) on [0, max(bound, worst)] with the bound marked.
std::string latencyStrip(const std::vector<double>& v, double bound) {
  const double W = 220, H = 22, hi = std::max(bound, v.empty() ? bound : *std::max_element(v.begin(), v.end())) * 1.05;
  if (!(hi > 0)) return "";
  std::ostringstream o;
  o << "<svg width='" << W << "' height='" << H << "' viewBox='0 0 " << W << " " << H << "'><line x1='0' x2='" << W
    << "' y1='11' y2='11' stroke='#ccc'/>";
  for (double x : v)
    o << "<circle cx='" << fixed(x / hi * W, 1) << "' cy='11' r='3' fill='" << (x <= bound ? "#3a9d5d" : "#b3261e") << "' opacity='0.5'/>";
  o << "<line x1='" << fixed(bound / hi * W, 1) << "' x2='" << fixed(bound / hi * W, 1)
    << "' y1='2' y2='20' stroke='#b3261e' stroke-width='2'><title>bound " << fixed(bound) << "</title></line></svg>";
  return o.str();
}

struct ReqStats {
  int pass = 0, fail = 0, na = 0;
  double bound = 0;
  std::vector<double> measured;  // each fault window's detection latency [s], or each case's worst latency [ms]
  int undetected = 0;            // fault windows never detected
};

// The fault-coverage table (campaign/fmea.hpp): one row per fault type, those never run included.
std::string fmeaSection(const std::string& dir, const std::vector<JsonValue>& results, const std::string& requirements_path,
                        std::vector<std::string>& notes) {
  std::vector<Requirement> reqs;
  if (!requirements_path.empty()) {
    try {
      reqs = loadRequirements(requirements_path);
    } catch (const std::exception& e) {
      notes.push_back(std::string("fault coverage without requirements: ") + e.what());
    }
  }
  std::vector<JsonValue> margins;
  try {
    margins = readMarginsFile(dir);
  } catch (const std::exception& e) {
    notes.push_back(std::string("fault coverage without margins: ") + e.what());
  }
  const Fmea f = buildFmea(results, reqs, margins);
  std::ostringstream o;
  o << "<h2>Fault coverage</h2><p class='sub'>One row per fault type of the fault table (<code>terrace fmea</code>). Diagnostic coverage: "
    << f.covered << " of " << f.rows.size() << " types (" << fixed(100.0 * f.coverage(), 0)
    << " %) have a detector and a detection requirement exercised and never failed.</p>"
    << "<table><tr><th>fault type</th><th>kind</th><th>detector</th><th>reaction</th><th>requirements</th><th>cases</th><th>pass rate (95 % interval)</th>"
       "<th>its requirements held</th><th>detection min / median / p95 / max (bound)</th><th>worst robustness</th><th>margin</th></tr>";
  const auto list = [](const std::vector<std::string>& v, const char* none) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
    return htmlEscape(s.empty() ? none : s);
  };
  for (const FmeaRow& r : f.rows) {
    const double rate = r.cases ? static_cast<double>(r.passed) / static_cast<double>(r.cases) : 0.0;
    o << "<tr><td><code>" << htmlEscape(r.type) << "</code></td><td>" << r.kind << "</td><td" << (r.detectors.empty() ? " class='fail'" : "") << ">"
      << list(r.detectors, "none: no detector") << "</td><td>" << list(r.reactions, "–") << "</td><td>" << list(r.requirements, "–")
      << "</td><td class='num'>" << r.cases << "</td><td class='num' style='background:" << (r.cases ? rateColour(rate) : "#fff") << "'>"
      << fmeaRateText(r.passed, r.cases, r.interval) << "</td><td class='num'>" << fmeaRateText(r.own_passed, r.cases, r.own_interval)
      << "</td><td class='num'>" << htmlEscape(fmeaDetectionText(r))
      << "</td><td class='num'>" << (r.has_robustness ? (r.worst_robustness >= 0 ? "+" : "") + fixed(r.worst_robustness, 3) + " " + htmlEscape(r.robustness_unit) + " (" + htmlEscape(r.robustness_requirement) + ")" : "–")
      << "</td><td>" << list(r.margins, "–") << "</td></tr>";
  }
  o << "</table>";
  return o.str();
}

}  // namespace

CampaignReport campaignReport(const std::string& dir, const CampaignReportOptions& opt) {
  CampaignReport out;
  const std::string results_path = (fs::path(dir) / "results.jsonl").string();
  if (!std::ifstream(results_path)) throw std::runtime_error(results_path + ": cannot read (not a campaign results folder?)");
  std::vector<JsonValue> results;
  for (ResultLine& line : readResultsFile(results_path)) results.push_back(std::move(line.value));
  std::string name = fs::path(dir).filename().string(), requirements_path;
  if (std::ifstream cj((fs::path(dir) / "campaign.json").string()); cj) {
    std::stringstream ss;
    ss << cj.rdbuf();
    if (auto c = parseJson(ss.str())) name = c->str("name", name), requirements_path = c->str("requirements");
  }

  // Pass-rate matrix: rows fault plans, columns scenario (× variant where there are several).
  std::vector<std::string> rows, cols;
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> cell;  // passed, total
  std::map<std::string, ReqStats> reqs;
  std::vector<std::string> req_order;
  std::vector<const JsonValue*> failed;
  bool variants = false;
  for (const JsonValue& r : results) variants |= !r.str("variant").empty() && r.str("variant") != "default";
  for (const JsonValue& r : results) {
    const std::string row = r.str("fault_plan", "none");
    const std::string col = r.str("scenario") + (variants ? " · " + r.str("variant") : "");
    if (std::find(rows.begin(), rows.end(), row) == rows.end()) rows.push_back(row);
    if (std::find(cols.begin(), cols.end(), col) == cols.end()) cols.push_back(col);
    auto& c = cell[{row, col}];
    c.second++;
    ++out.cases;
    if (r.flag("passed")) ++c.first, ++out.passed;
    else failed.push_back(&r);
    if (const JsonValue* rq = r.get("requirements"); rq && rq->type == JsonValue::Type::Array)
      for (const JsonValue& v : rq->items) {
        const std::string id = v.str("id");
        if (!reqs.count(id)) req_order.push_back(id);
        ReqStats& s = reqs[id];
        const std::string verdict = v.str("verdict");
        (verdict == "pass" ? s.pass : verdict == "fail" ? s.fail : s.na)++;
        s.bound = v.num("bound", s.bound);
        if (verdict == "not exercised") continue;
        if (const JsonValue* per_window = v.get("latencies")) {
          for (const JsonValue& x : per_window->items) s.measured.push_back(x.number);
          s.undetected += static_cast<int>(v.num("undetected", 0));
        } else if (const double m = v.num("measured", -1); m >= 0) {
          s.measured.push_back(m);
        }
      }
  }

  std::ostringstream o;
  o << "<h1>terrace campaign report: " << htmlEscape(name) << "</h1><p class='sub'>" << htmlEscape(dir) << " — " << out.passed << " of "
    << out.cases << " cases pass" << (out.cases ? " (" + fixed(100.0 * out.passed / out.cases, 1) + " %)" : "") << "</p>";
  // The builds that ran the cases (more than one only when resumed with --allow-mixed-builds), and
  // their fingerprints (a case with cameras has the Mesa it rendered with in its own).
  std::map<std::string, std::set<std::string>> builds;
  for (const JsonValue& r : results) {
    const JsonValue* b = r.get("build");
    const std::string build = b ? b->str("version") + " " + b->str("commit") + (b->flag("dirty") ? "-dirty" : "") + ", binary " +
                                      b->str("binary")
                                : "(not recorded)";
    if (b) builds[build].insert(b->str("fingerprint"));
    else builds[build];
  }
  o << "<p class='sub'>" << (builds.size() > 1 ? "builds (mixed): " : "build: ");
  bool first = true;
  for (const auto& [text, fingerprints] : builds) {
    std::string fps;
    for (const std::string& f : fingerprints) fps += (fps.empty() ? "" : ", ") + f;
    o << (first ? "" : "; ") << "<code>" << htmlEscape(text) << "</code>" << (fps.empty() ? "" : " (fingerprints " + htmlEscape(fps) + ")");
    first = false;
  }
  o << "</p>";
  o << "<h2>Pass rates</h2><p class='sub'>passed/cases, and below it the pass rate's exact 95 % interval (Clopper–Pearson): "
    << out.passed << "/" << out.cases << " in all, " << rateWithInterval(out.passed, out.cases) << "</p><table><tr><th>fault plan</th>";
  for (const auto& c : cols) o << "<th>" << htmlEscape(c) << "</th>";
  o << "</tr>";
  for (const auto& r : rows) {
    o << "<tr><td><code>" << htmlEscape(r) << "</code></td>";
    for (const auto& c : cols) {
      const auto it = cell.find({r, c});
      if (it == cell.end()) {
        o << "<td class='na'>–</td>";
        continue;
      }
      const double rate = static_cast<double>(it->second.first) / it->second.second;
      // The count, and what it says: the exact 95 % interval of the pass rate.
      const Interval ci = clopperPearson(it->second.first, it->second.second);
      o << "<td class='num' style='background:" << rateColour(rate) << "' title='pass rate " << fixed(100 * rate, 0)
        << " %, 95 % interval " << fixed(100 * ci.lo, 0) << "–" << fixed(100 * ci.hi, 0) << " % (Clopper–Pearson)'>" << it->second.first
        << "/" << it->second.second << "<br><small>" << fixed(100 * ci.lo, 0) << "–" << fixed(100 * ci.hi, 0) << " %</small></td>";
    }
    o << "</tr>";
  }
  o << "</table>";

  if (!req_order.empty()) {
    o << "<h2>Requirements</h2><table><tr><th>id</th><th>pass</th><th>fail</th><th>not exercised</th><th>detection latency / "
         "budget: min · median · p95 · max</th><th>bound</th><th>distribution (red line: bound)</th></tr>";
    for (const auto& id : req_order) {
      const ReqStats& s = reqs[id];
      const auto& m = s.measured;
      o << "<tr><td><code>" << htmlEscape(id) << "</code></td><td class='num pass'>" << s.pass << "</td><td class='num"
        << (s.fail ? " fail" : "") << "'>" << s.fail << "</td><td class='num na'>" << s.na << "</td><td class='num'>"
        << (m.empty() ? "–" : fixed(quantile(m, 0) ) + " · " + fixed(quantile(m, 0.5)) + " · " + fixed(quantile(m, 0.95)) + " · " + fixed(quantile(m, 1)))
        << (s.undetected ? " · never detected: " + std::to_string(s.undetected) : "")
        << "</td><td class='num'>" << fixed(s.bound) << "</td><td>" << (m.empty() ? "" : latencyStrip(m, s.bound)) << "</td></tr>";
    }
    o << "</table><p class='sub'>Latencies in seconds for fault reactions, milliseconds for latency budgets (as the requirement's bound).</p>";
  }

  o << fmeaSection(dir, results, requirements_path, out.notes);

  o << "<h2>Failed cases</h2>";
  if (failed.empty()) o << "<p class='pass'>none</p>";
  else {
    o << "<table><tr><th>case</th><th>status</th><th>what failed</th><th>reproduce</th></tr>";
    const fs::path out_path(opt.output.empty() ? "report.html" : opt.output);
    const std::string cases_dir_name = out_path.stem().string() + "_cases";
    int reported = 0;
    for (const JsonValue* r : failed) {
      const std::string id = r->str("id");
      std::string what;
      if (const JsonValue* c = r->get("criteria"); c && c->type == JsonValue::Type::Array)
        for (const JsonValue& x : c->items)
          if (!x.flag("passed", true)) what += (what.empty() ? "" : "; ") + x.str("name") + ": " + x.str("detail");
      if (const JsonValue* q = r->get("requirements"); q && q->type == JsonValue::Type::Array)
        for (const JsonValue& x : q->items)
          if (x.str("verdict") == "fail") what += (what.empty() ? "" : "; ") + x.str("id") + ": " + x.str("detail");
      if (what.empty()) what = r->str("error");
      std::string link = htmlEscape(id);
      const JsonValue* lg = r->get("log");
      std::string log_path = lg && lg->type == JsonValue::Type::String ? lg->text : "";
      if (!log_path.empty() && !fs::exists(log_path)) log_path = (fs::path(dir) / "logs" / (id + ".mcap")).string();
      if (!log_path.empty() && fs::exists(log_path) && reported < opt.max_case_reports) {
        try {
          const auto log = LogFile::load(log_path);
          LogReport rep = logReport(*log, opt.case_options);
          const std::string rel = cases_dir_name + "/" + id + ".html";
          out.case_reports.emplace_back((out_path.parent_path() / rel).string(), rep.html);
          link = "<a href='" + htmlEscape(rel) + "'>" + htmlEscape(id) + "</a>";
          ++reported;
        } catch (const std::exception& e) {
          out.notes.push_back(id + ": no case report: " + e.what());
        }
      } else if (log_path.empty()) {
        link += " <span class='na'>(log not kept)</span>";
      }
      o << "<tr><td>" << link << "</td><td class='fail'>" << htmlEscape(r->str("status")) << "</td><td>" << htmlEscape(what)
        << "</td><td><code>" << htmlEscape(r->str("reproduce")) << "</code></td></tr>";
    }
    o << "</table>";
  }
  if (!out.notes.empty()) {
    o << "<h2>Notes</h2><ul>";
    for (const auto& n : out.notes) o << "<li>" << htmlEscape(n) << "</li>";
    o << "</ul>";
  }
  out.html = reportPage("terrace campaign report: " + name, o.str());
  return out;
}

}  // namespace terrace
