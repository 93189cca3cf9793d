#include "check/requirements.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "engine/core/time.hpp"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/scenario/yaml_fields.hpp"
#include "engine/supervisor/vocabulary.hpp"
#include "fault_injection/fault_types.hpp"
#include "logs/log_file.hpp"

namespace terrace {

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::kPass: return "pass";
    case Verdict::kFail: return "fail";
    case Verdict::kNotExercised: return "not exercised";
  }
  return "?";
}

std::vector<Requirement> loadRequirements(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path, 0, "", "cannot open the requirements file");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (!root || !root.IsMap()) throw ScenarioError(path, 0, "", "expected a mapping with a `requirements` list");
  YamlFields top(path, root, "");
  const YAML::Node list = top.node("requirements");
  if (!list || !list.IsSequence()) top.fail(list ? list : root, "requirements", "expected a list");
  top.finish();
  static const std::set<std::string> kStates(kDegradedNames.begin(), kDegradedNames.end());
  static const std::set<std::string> kConditions(kConditionNames.begin(), kConditionNames.end());
  std::vector<Requirement> out;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = "requirements[" + std::to_string(i) + "]";
    YamlFields f(path, list[i], key);
    Requirement r;
    r.line = lineOf(list[i]);
    r.id = f.requiredText("id");
    if (!ids.insert(r.id).second) f.fail(f.node("id"), key + ".id", "duplicate id " + r.id);
    r.text = f.text("text", "");
    const bool reaction = f.has("when"), budget = f.has("latency");
    if (reaction == budget) f.fail(list[i], key, "expected exactly one of `when` (a fault reaction) or `latency` (a budget)");
    if (reaction) {
      YamlFields w(path, f.node("when"), key + ".when");
      const YAML::Node fault = w.node("fault");
      if (!fault || (!fault.IsScalar() && !fault.IsSequence()) || (fault.IsSequence() && fault.size() == 0))
        w.fail(fault ? fault : list[i], key + ".when.fault", "expected a fault type or a list of them");
      for (std::size_t k = 0; k < (fault.IsSequence() ? fault.size() : 1); ++k) {
        const YAML::Node n = fault.IsSequence() ? fault[k] : fault;
        const std::string type = n.IsScalar() ? n.Scalar() : "";
        if (!findFaultType(type)) w.fail(n, key + ".when.fault", "unknown fault type '" + type + "'");
        r.faults.push_back(type);
      }
      r.target = w.text("target", "");
      r.min_duration = w.number("min_duration", 0.0, 0.0, 3600.0);
      w.finish();
      const auto names = [&](const char* field, const std::set<std::string>& known, std::vector<std::string>& out) {
        if (!f.has(field)) return;
        const YAML::Node st = f.node(field);
        if (!st.IsSequence() || st.size() == 0) f.fail(st, key + "." + field, "expected a non-empty list");
        for (std::size_t k = 0; k < st.size(); ++k) {
          const std::string v = st[k].IsScalar() ? st[k].Scalar() : "";
          if (v.empty() || !known.count(v)) {
            std::string all;  // the supervisor's vocabulary, for the message
            for (const std::string& name : known) all += (all.empty() ? "" : ", ") + name;
            f.fail(st[k], key + "." + field + "[" + std::to_string(k) + "]",
                   "unknown " + std::string(field == std::string("states") ? "state" : "condition") + " '" + v + "' (one of " + all + ")");
          }
          out.push_back(v);
        }
      };
      names("states", kStates, r.states);
      names("conditions", kConditions, r.conditions);
      if (!r.states.empty() || !r.conditions.empty()) r.within = f.requiredNumber("within", 0.0, 3600.0);
      if (f.has("speed")) {
        YamlFields v(path, f.node("speed"), key + ".speed");
        r.max_speed = v.requiredNumber("max", 0.0, 10.0);
        r.speed_within = v.requiredNumber("within", 0.0, 3600.0);
        v.finish();
      }
      r.no_fall = f.flag("no_fall", false);
      if (r.states.empty() && r.conditions.empty() && r.max_speed < 0 && !r.no_fall)
        f.fail(list[i], key, "a fault reaction needs `states`, `conditions`, `speed` or `no_fall`");
    } else {
      YamlFields l(path, f.node("latency"), key + ".latency");
      r.task = l.requiredText("task");
      r.max_latency_ms = l.requiredNumber("max_ms", 0.0, 1e6);
      l.finish();
    }
    f.finish();
    out.push_back(std::move(r));
  }
  return out;
}

namespace {

struct Window {
  std::string type, target;
  Time start = 0, end = -1;  // end < 0: still active at the log's end
};

template <class T>
std::vector<std::pair<Time, T>> messagesOf(const LogFile& log, const std::string& topic) {
  std::size_t bad = 0;
  auto out = decodeAll<T>(log, topic, &bad);
  if (bad) throw RequirementError(log.path() + ": undecodable message on " + topic);
  return out;
}

std::string seconds(double s) {
  std::ostringstream o;
  o.precision(4);
  o << s << " s";
  return o.str();
}

}  // namespace

std::vector<RequirementResult> checkRequirements(const LogFile& log, const std::vector<Requirement>& reqs) {
  std::vector<Window> windows;
  for (const auto& [t, ev] : messagesOf<FaultEvent>(log, "/faults/events")) {
    if (ev.phase() == "start") windows.push_back({ev.type(), ev.target(), ev.time_ns(), -1});
    if (ev.phase() == "end")
      for (Window& w : windows)
        if (w.type == ev.type() && w.target == ev.target() && w.end < 0) w.end = ev.time_ns();
  }
  const auto states = messagesOf<SupervisorState>(log, "/supervisor/state");
  const auto tasks = messagesOf<TaskEvent>(log, "/engine/task_events");
  const Time log_end = log.endTime();
  const bool fell = log.metadataValue("terrace.result", "fell") == "true";
  const std::string fell_at = log.metadataValue("terrace.result", "fell_at_ns");

  std::vector<RequirementResult> out;
  for (const Requirement& r : reqs) {
    RequirementResult res;
    res.id = r.id;
    if (r.max_latency_ms >= 0) {
      res.bound = r.max_latency_ms;
      int n = 0, excused = 0;
      const auto underTimingFault = [&](Time t) {
        for (const Window& w : windows) {
          const FaultTypeSpec* spec = findFaultType(w.type);
          if (spec && std::string(spec->kind) == "timing" && t >= w.start && (w.end < 0 || t < w.end)) return true;
        }
        return false;
      };
      for (const auto& [t, ev] : tasks)
        if (ev.task() == r.task) {
          if (underTimingFault(ev.start_ns())) {
            ++excused;
            continue;
          }
          ++n;
          const double ms = ev.latency_ns() * 1e-6;
          if (ms > res.measured) res.measured = ms;
          if (ms > r.max_latency_ms && res.verdict != Verdict::kFail) {
            res.verdict = Verdict::kFail;
            res.detail = r.task + " at " + seconds(toSeconds(ev.start_ns())) + ": modelled latency " + std::to_string(ms) + " ms";
          }
        }
      const std::string also = excused ? " (" + std::to_string(excused) + " under a timing fault not judged)" : "";
      if (n > 0 && res.verdict != Verdict::kFail) res.verdict = Verdict::kPass, res.detail = std::to_string(n) + " releases" + also;
      if (n == 0) res.detail = "no release of task " + r.task + " outside timing faults" + also;
      out.push_back(res);
      continue;
    }
    res.bound = r.within;
    const auto matches = [&](const Window& w) { return std::find(r.faults.begin(), r.faults.end(), w.type) != r.faults.end(); };
    const bool detects = !r.states.empty() || !r.conditions.empty();
    if (states.empty() && std::any_of(windows.begin(), windows.end(), matches))
      throw RequirementError(log.path() + ": no /supervisor/state channel (a run of the mpc stack is needed for " + r.id + ")");
    int episodes = 0;
    std::string fails;
    for (const Window& w : windows) {
      if (!matches(w) || (!r.target.empty() && w.target != r.target)) continue;
      const Time end = w.end < 0 ? log_end : w.end;
      if (toSeconds(end - w.start) < r.min_duration) continue;
      ++episodes;
      std::string why;
      // Detection: the first report in one of the states or with one of the conditions.
      const auto detected = [&](const SupervisorState& s) {
        if (std::find(r.states.begin(), r.states.end(), s.state()) != r.states.end()) return true;
        for (const std::string& c : s.conditions())
          if (std::find(r.conditions.begin(), r.conditions.end(), c) != r.conditions.end()) return true;
        return false;
      };
      Time t_s = -1;
      for (const auto& [t, s] : states)
        if (s.stamp_ns() >= w.start && detected(s)) {
          t_s = s.stamp_ns();
          break;
        }
      const double latency = t_s >= 0 ? toSeconds(t_s - w.start) : -1.0;
      if (detects && (t_s < 0 || latency > r.within)) {
        if (t_s < 0 && toSeconds(log_end - w.start) < r.within) why = "the log ends before the bound";
        else why = t_s < 0 ? "never detected" : "detected only after " + seconds(latency);
      }
      if (detects) res.measured = std::max(res.measured, t_s >= 0 ? latency : 1e9);
      if (why.empty() && r.max_speed >= 0) {
        Time t_v = -1;
        for (const auto& [t, s] : states)
          if (s.stamp_ns() >= w.start && s.speed_limit() >= 0 && s.speed_limit() <= r.max_speed + 1e-9) {
            t_v = s.stamp_ns();
            break;
          }
        // WHILE the fault lasts: a fault over before the bound need not have brought the limit down.
        const bool lasted = toSeconds(end - w.start) >= r.speed_within;
        if ((t_v < 0 && lasted) || (t_v >= 0 && toSeconds(t_v - w.start) > r.speed_within && lasted)) {
          std::ostringstream o;
          o << "the speed limit ≤ " << r.max_speed << " m/s " << (t_v < 0 ? "never" : "only after " + seconds(toSeconds(t_v - w.start)));
          why = o.str();
        }
      }
      if (why.empty() && r.no_fall && fell) why = "the robot fell at " + seconds(std::stod(fell_at.empty() ? "0" : fell_at) * 1e-9);
      if (!why.empty()) fails += (fails.empty() ? "" : "; ") + std::string("fault at ") + seconds(toSeconds(w.start)) + ": " + why;
    }
    if (episodes == 0) {
      std::string types;
      for (const std::string& f : r.faults) types += (types.empty() ? "" : "/") + f;
      res.detail = "no " + types + " fault" + (r.target.empty() ? "" : " on " + r.target) + " in the log";
    } else if (fails.empty()) {
      res.verdict = Verdict::kPass;
      res.detail = std::to_string(episodes) + " fault window(s)" +
                   (detects ? ", worst detection " + seconds(res.measured) + " (bound " + seconds(r.within) + ")" : "");
    } else {
      res.verdict = Verdict::kFail;
      res.detail = fails;
    }
    out.push_back(res);
  }
  return out;
}

}  // namespace terrace
