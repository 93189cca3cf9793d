#include "campaign/report.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "campaign/statistics.hpp"
#include "run/json.hpp"
#include "run/run.hpp"

namespace terrace {
namespace {

namespace fs = std::filesystem;

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}

std::vector<JsonValue> parsed(const std::vector<std::string>& results) {
  std::vector<JsonValue> out;
  for (const std::string& l : results)
    if (auto v = parseJson(l)) out.push_back(*v);
  return out;
}

// "goal: value 7.2 > limit 6 (not reached; ...)" for each failed criterion.
std::string failedCriteria(const JsonValue& r, std::string* names) {
  std::string text;
  if (const JsonValue* cs = r.get("criteria"))
    for (const JsonValue& c : cs->items) {
      if (c.flag("passed")) continue;
      const JsonValue* v = c.get("value");
      const std::string value = v && v->type == JsonValue::Type::Number ? v->text : "none";
      char limit[32];
      std::snprintf(limit, sizeof limit, "%.6g", c.num("limit"));
      text += c.str("name") + ": value " + value + ", limit " + limit + " — " + c.str("detail") + "\n";
      if (names) *names += (names->empty() ? "" : ", ") + c.str("name");
    }
  // The requirements the case failed, beside its criteria.
  if (const JsonValue* rs = r.get("requirements"))
    for (const JsonValue& q : rs->items) {
      if (q.str("verdict") != "fail") continue;
      text += q.str("id") + ": " + q.str("detail") + "\n";
      if (names) *names += (names->empty() ? "" : ", ") + q.str("id");
    }
  return text;
}

// A case's requirement verdicts as testcase properties: robustness.ID = "VALUE UNIT CLAUSE" (the
// signed margin of the deciding clause: positive holds, negative is violated).
std::string robustnessProperties(const JsonValue& r) {
  const JsonValue* rs = r.get("requirements");
  std::string out;
  if (rs)
    for (const JsonValue& q : rs->items) {
      const JsonValue* v = q.get("robustness");
      if (!v || v->type != JsonValue::Type::Number) continue;
      out += "        <property name=\"" + xmlEscape("robustness." + q.str("id")) + "\" value=\"" +
             xmlEscape(v->text + " " + q.str("unit") + " " + q.str("clause") + " " + q.str("verdict")) + "\"/>\n";
    }
  return out.empty() ? "" : "      <properties>\n" + out + "      </properties>\n";
}

// "0.1.0 abc123…-dirty binary 4567…": the build of a result (its fingerprint apart: a case with
// cameras has the Mesa it rendered with in its own).
std::string buildText(const JsonValue* b) {
  if (!b) return "unknown";
  return b->str("version") + " " + b->str("commit") + (b->flag("dirty") ? "-dirty" : "") + " binary " + b->str("binary");
}

}  // namespace

bool allCasesPassed(const std::vector<std::string>& results) {
  for (const JsonValue& r : parsed(results))
    if (!r.flag("passed")) return false;
  return !results.empty();
}

void writeJunit(const Campaign& c, const std::string& dir, const std::vector<std::string>& results) {
  const std::vector<JsonValue> rs = parsed(results);
  std::size_t failures = 0, errors = 0;
  double time = 0.0;
  for (const JsonValue& r : rs) {
    const std::string st = r.str("status");
    failures += st == "failed";
    errors += st == "timeout" || st == "error";
    time += r.num("wall_time_s");
  }
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  char host[256] = "localhost";
  gethostname(host, sizeof host - 1);
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"" << xmlEscape("terrace campaign " + c.name) << "\" tests=\"" << rs.size() << "\" failures=\"" << failures
    << "\" errors=\"" << errors << "\" time=\"" << seconds(time) << "\">\n";
  x << "  <testsuite name=\"" << xmlEscape(c.name) << "\" tests=\"" << rs.size() << "\" failures=\"" << failures << "\" errors=\""
    << errors << "\" skipped=\"0\" time=\"" << seconds(time) << "\" timestamp=\"" << stamp << "\" hostname=\"" << xmlEscape(host)
    << "\">\n";
  x << "    <properties>\n      <property name=\"inputs_hash\" value=\"" << c.inputs_hash << "\"/>\n";
  // Which builds ran the cases (more than one only with --allow-mixed-builds), and their fingerprints.
  std::set<std::string> builds, fingerprints;
  for (const JsonValue& r : rs) {
    builds.insert(buildText(r.get("build")));
    if (const JsonValue* b = r.get("build")) fingerprints.insert(b->str("fingerprint"));
  }
  std::size_t b = 0;
  for (const std::string& text : builds) {
    x << "      <property name=\"build";
    if (builds.size() > 1) x << "." << ++b;
    x << "\" value=\"" << xmlEscape(text) << "\"/>\n";
  }
  std::string fps;
  for (const std::string& f : fingerprints) fps += (fps.empty() ? "" : " ") + f;
  x << "      <property name=\"fingerprints\" value=\"" << xmlEscape(fps) << "\"/>\n";
  // Every pass rate with its exact 95 % interval: the whole suite, and each scenario × variant × fault plan.
  std::map<std::string, std::pair<std::size_t, std::size_t>> cells;  // passed, cases
  std::size_t all_passed = 0;
  for (const JsonValue& r : rs) {
    auto& c = cells[r.str("scenario") + "." + r.str("variant") + "." + r.str("fault_plan")];
    c.first += r.flag("passed");
    ++c.second;
    all_passed += r.flag("passed");
  }
  const auto rateProperty = [&](const std::string& name, std::size_t passed, std::size_t cases) {
    const Interval i = clopperPearson(passed, cases);
    char v[96];
    std::snprintf(v, sizeof v, "%zu/%zu %.4f [%.4f, %.4f]", passed, cases, cases ? static_cast<double>(passed) / cases : 0.0, i.lo, i.hi);
    x << "      <property name=\"" << xmlEscape(name) << "\" value=\"" << v << "\"/>\n";
  };
  rateProperty("pass_rate", all_passed, rs.size());
  for (const auto& [key, c] : cells) rateProperty("pass_rate." + key, c.first, c.second);
  if (!c.path.empty()) x << "      <property name=\"campaign_file\" value=\"" << xmlEscape(c.path) << "\"/>\n";
  x << "    </properties>\n";
  for (const JsonValue& r : rs) {
    const std::string st = r.str("status");
    x << "    <testcase name=\"" << xmlEscape(r.str("id")) << "\" classname=\""
      << xmlEscape("terrace." + r.str("scenario") + "." + r.str("variant") + "." + r.str("fault_plan")) << "\" time=\""
      << seconds(r.num("wall_time_s")) << "\"";
    const std::string repro = "reproduce: " + r.str("reproduce") + "\nlog_hash: " + r.str("log_hash", "none") + "\nbuild: " +
                              buildText(r.get("build")) + " fingerprint " + (r.get("build") ? r.get("build")->str("fingerprint") : "") +
                              "\n";
    x << ">\n" << robustnessProperties(r);
    if (st == "passed") {
      x << "      <system-out>" << xmlEscape(repro) << "</system-out>\n    </testcase>\n";
      continue;
    }
    if (st == "failed") {
      std::string names;
      std::string body = failedCriteria(r, &names);
      if (!r.str("verify").empty() && r.str("verify").find("OK") == std::string::npos) {
        names += (names.empty() ? "" : ", ") + std::string("golden");
        body += r.str("verify") + "\n";
      }
      x << "      <failure type=\"criteria\" message=\"" << xmlEscape("failed: " + names) << "\">" << xmlEscape(body + repro)
        << "</failure>\n";
    } else {
      x << "      <error type=\"" << xmlEscape(st) << "\" message=\"" << xmlEscape(r.str("error")) << "\">"
        << xmlEscape(repro + r.str("stderr_tail")) << "</error>\n";
    }
    x << "    </testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  writeFileAtomically((fs::path(dir) / "junit.xml").string(), x.str());
}

void printTable(const Campaign& c, const std::vector<std::string>& results, std::ostream& out) {
  struct Row {
    std::size_t cases = 0, results = 0, passed = 0, failed = 0, broken = 0;
  };
  std::map<std::string, Row> rows;
  std::vector<std::string> order;
  const auto keyOf = [](const std::string& s, const std::string& v, const std::string& p) { return s + "\t" + v + "\t" + p; };
  for (const CampaignCase& k : c.cases) {
    const std::string key = keyOf(k.scenario_name, k.variant, k.fault_plan);
    if (!rows.count(key)) order.push_back(key);
    ++rows[key].cases;
  }
  for (const JsonValue& r : parsed(results)) {
    Row& row = rows[keyOf(r.str("scenario"), r.str("variant"), r.str("fault_plan"))];
    ++row.results;
    const std::string st = r.str("status");
    (st == "passed" ? row.passed : st == "failed" ? row.failed : row.broken)++;
  }
  std::size_t w0 = 8, w1 = 7, w2 = 10;
  for (const std::string& k : order) {
    std::istringstream in(k);
    std::string s, v, p;
    std::getline(in, s, '\t');
    std::getline(in, v, '\t');
    std::getline(in, p, '\t');
    w0 = std::max(w0, s.size());
    w1 = std::max(w1, v.size());
    w2 = std::max(w2, p.size());
  }
  char line[512];
  std::snprintf(line, sizeof line, "%-*s  %-*s  %-*s  %5s  %6s  %6s  %5s  %9s  %s\n", static_cast<int>(w0), "scenario", static_cast<int>(w1),
                "variant", static_cast<int>(w2), "fault_plan", "cases", "passed", "failed", "error", "pass rate", "95 % interval");
  out << line;
  std::size_t all = 0, all_passed = 0;
  for (const std::string& k : order) {
    const Row& r = rows[k];
    std::istringstream in(k);
    std::string s, v, p;
    std::getline(in, s, '\t');
    std::getline(in, v, '\t');
    std::getline(in, p, '\t');
    char rate[32], ci[32] = "-";
    if (r.results == 0) {
      std::snprintf(rate, sizeof rate, "-");
    } else {
      std::snprintf(rate, sizeof rate, "%.0f %%", 100.0 * r.passed / r.results);
      const Interval i = clopperPearson(r.passed, r.results);
      std::snprintf(ci, sizeof ci, "%.0f-%.0f %%", 100.0 * i.lo, 100.0 * i.hi);
    }
    std::snprintf(line, sizeof line, "%-*s  %-*s  %-*s  %5zu  %6zu  %6zu  %5zu  %9s  %s\n", static_cast<int>(w0), s.c_str(), static_cast<int>(w1),
                  v.c_str(), static_cast<int>(w2), p.c_str(), r.cases, r.passed, r.failed, r.broken, rate, ci);
    out << line;
    all += r.results;
    all_passed += r.passed;
  }
  const Interval i = clopperPearson(all_passed, all);
  std::snprintf(line, sizeof line, "all: %zu of %zu cases passed (%.0f %%; 95 %% interval %.1f-%.1f %%, Clopper-Pearson)\n", all_passed, all,
                all ? 100.0 * all_passed / all : 0.0, 100.0 * i.lo, 100.0 * i.hi);
  out << line;
}

}  // namespace terrace
