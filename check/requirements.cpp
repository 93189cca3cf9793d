#include "check/requirements.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "engine/core/time.hpp"
#include "engine/msgs/foxglove/RawImage.pb.h"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/scenario/scenario.hpp"
#include "engine/scenario/yaml_fields.hpp"
#include "engine/supervisor/vocabulary.hpp"
#include "fault_injection/fault_types.hpp"
#include "logs/log_file.hpp"
#include "logs/log_scenario.hpp"
#include "run/json.hpp"

namespace terrace {

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::kPass: return "pass";
    case Verdict::kFail: return "fail";
    case Verdict::kNotExercised: return "not exercised";
  }
  return "?";
}

namespace {

// `KEY: X` or `KEY: [X, Y, ...]`: the items (a scalar is its own one item).
std::vector<YAML::Node> scalarOrItems(const YAML::Node& n) {
  if (!n.IsSequence()) return {n};
  return std::vector<YAML::Node>(n.begin(), n.end());
}

}  // namespace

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
    const bool reaction = f.has("when"), budget = f.has("latency"), quiet = f.has("no_false_alarm"), e2e = f.has("end_to_end");
    if (int(reaction) + int(budget) + int(quiet) + int(e2e) != 1)
      f.fail(list[i], key, "expected exactly one of `when` (a fault reaction), `latency` (a budget), `end_to_end` or `no_false_alarm`");
    if (e2e) {
      r.kind = RequirementKind::kEndToEnd;
      YamlFields l(path, f.node("end_to_end"), key + ".end_to_end");
      r.max_latency_ms = l.requiredNumber("max_ms", 0.0, 1e6);
      l.finish();
    } else if (quiet) {
      r.kind = RequirementKind::kNoFalseAlarm;
      const YAML::Node q = f.node("no_false_alarm");
      if (!(q.IsScalar() && q.Scalar() == "true")) {
        YamlFields n(path, q, key + ".no_false_alarm");
        r.after = n.number("after", 0.0, 0.0, 3600.0);
        if (n.has("ignore")) {
          const YAML::Node ig = n.node("ignore");
          if (!ig.IsSequence()) n.fail(ig, key + ".no_false_alarm.ignore", "expected a list of conditions");
          for (std::size_t k = 0; k < ig.size(); ++k) {
            const std::string v = ig[k].IsScalar() ? ig[k].Scalar() : "";
            if (!kConditions.count(v)) n.fail(ig[k], key + ".no_false_alarm.ignore[" + std::to_string(k) + "]", "unknown condition '" + v + "'");
            r.ignore.push_back(v);
          }
        }
        n.finish();
      }
    } else if (reaction) {
      YamlFields w(path, f.node("when"), key + ".when");
      const YAML::Node fault = w.node("fault");
      if (!fault || (!fault.IsScalar() && !fault.IsSequence()) || (fault.IsSequence() && fault.size() == 0))
        w.fail(fault ? fault : list[i], key + ".when.fault", "expected a fault type or a list of them");
      for (const YAML::Node& n : scalarOrItems(fault)) {
        const std::string type = n.IsScalar() ? n.Scalar() : "";
        if (!findFaultType(type)) w.fail(n, key + ".when.fault", "unknown fault type '" + type + "'");
        r.faults.push_back(type);
      }
      if (const YAML::Node t = w.node("target")) {
        if (!t.IsScalar() && (!t.IsSequence() || t.size() == 0)) w.fail(t, key + ".when.target", "expected a target or a list of them");
        for (const YAML::Node& n : scalarOrItems(t)) {
          if (!n.IsScalar()) w.fail(n, key + ".when.target", "expected a target name");
          r.targets.push_back(n.Scalar());
        }
      }
      r.min_duration = w.number("min_duration", 0.0, 0.0, 3600.0);
      if (w.has("parameters")) {
        YamlFields ps(path, w.node("parameters"), key + ".when.parameters");
        const YAML::Node pn = w.node("parameters");
        for (auto it = pn.begin(); it != pn.end(); ++it) {
          Requirement::ParameterRange pr;
          std::string name = it->first.Scalar();
          const std::string pkey = key + ".when.parameters." + name;
          const bool norm = name.size() > 2 && name.front() == '|' && name.back() == '|';
          if (norm) name = name.substr(1, name.size() - 2);
          if (const std::size_t open = name.find('['); !norm && open != std::string::npos && name.back() == ']') {
            pr.element = static_cast<std::size_t>(std::atoi(name.substr(open + 1).c_str()));
            name = name.substr(0, open);
          }
          pr.name = name;
          // Every listed type must have the parameter (a norm: with the same size in each).
          for (const std::string& type : r.faults) {
            bool found = false;
            for (const FaultParamSpec& spec : findFaultType(type)->params)
              if (spec.name == name && pr.element < static_cast<std::size_t>(spec.size)) {
                found = found || !norm || pr.norm == 0 || pr.norm == static_cast<std::size_t>(spec.size);
                if (norm) pr.norm = static_cast<std::size_t>(spec.size);
              }
            if (!found) ps.fail(it->first, pkey, "fault " + type + " has no parameter " + it->first.Scalar());
          }
          ps.has(it->first.Scalar());
          YamlFields range(path, it->second, pkey);
          if (range.has("above")) pr.lo = range.number("above", 0, -1e300, 1e300), pr.lo_open = true;
          if (range.has("min")) pr.lo = range.number("min", 0, -1e300, 1e300);
          if (range.has("below")) pr.hi = range.number("below", 0, -1e300, 1e300), pr.hi_open = true;
          if (range.has("max")) pr.hi = range.number("max", 0, -1e300, 1e300);
          range.finish();
          if (pr.lo > pr.hi) range.fail(it->second, pkey, "an empty range");
          r.parameters.push_back(pr);
        }
        ps.finish();
      }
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
      names("trigger", kConditions, r.triggers);
      if (!r.states.empty() || !r.conditions.empty()) r.within = f.requiredNumber("within", 0.0, 3600.0);
      if (!r.states.empty() && r.triggers.empty()) {
        // A state answers the fault only with the condition that detects it.
        for (const std::string& type : r.faults)
          for (const char* c : findFaultType(type)->detected_by)
            if (std::find(r.triggers.begin(), r.triggers.end(), c) == r.triggers.end()) r.triggers.push_back(c);
        if (r.triggers.empty())
          f.fail(f.node("states"), key + ".states",
                 (r.faults.empty() ? std::string("no fault named (when.fault)") : "no supervisor condition detects " + r.faults.front() + " (fault_types.hpp detected_by)") +
                     ": name the condition that answers it with `trigger: [...]`");
      }
      if (f.has("speed")) {
        YamlFields v(path, f.node("speed"), key + ".speed");
        r.max_speed = v.requiredNumber("max", 0.0, 10.0);
        r.speed_within = v.requiredNumber("within", 0.0, 3600.0);
        r.speed_average = v.number("average", r.speed_average, 0.0, 60.0);
        v.finish();
      }
      r.no_fall = f.flag("no_fall", false);
      if (f.has("recovery")) {
        YamlFields v(path, f.node("recovery"), key + ".recovery");
        r.recovery_within = v.requiredNumber("within", 0.0, 3600.0);
        v.finish();
      }
      if (r.states.empty() && r.conditions.empty() && r.max_speed < 0 && !r.no_fall && r.recovery_within < 0)
        f.fail(list[i], key, "a fault reaction needs `states`, `conditions`, `speed`, `no_fall` or `recovery`");
    } else {
      r.kind = RequirementKind::kBudget;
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
  std::size_t index = 0;     // in the scenario's fault list
  Time endOr(Time log_end) const { return end < 0 ? log_end : end; }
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

std::string number(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

// What the checks read from a log, decoded once.
struct Signals {
  std::vector<Window> windows;
  std::vector<std::pair<Time, SupervisorState>> states;
  std::vector<std::pair<Time, TaskEvent>> tasks;
  std::vector<std::pair<Time, GroundTruth>> truth;  // empty in a thinned log
  std::vector<std::pair<Time, Time>> images;        // (visible at, captured at), every camera, in log order
  std::vector<std::pair<Time, PerceptionOutput>> snapshots;
  std::vector<std::pair<Time, MpcStatus>> statuses;
  std::vector<Time> commands;                       // /control/joint_command's log times
  Time end = 0;
  bool fell = false;
  Time fell_at = -1;
  Limits limits;  // the stored scenario's fall thresholds
  std::vector<FaultSpec> faults;  // the stored scenario's plan, drawn from the run's seed
  bool has_scenario = false;
  bool supervised = true;  // false: the stored scenario's stack has no supervisor (not the mpc controller)
};

// `trace`: also what an end-to-end budget follows (every depth image's stamp, the
// perception updates, the MPC's statuses, the joint commands), decoded only then.
Signals readSignals(const LogFile& log, bool trace) {
  Signals s;
  for (const auto& [t, ev] : messagesOf<FaultEvent>(log, "/faults/events")) {
    if (ev.phase() == "start") s.windows.push_back({ev.type(), ev.target(), ev.time_ns(), -1, ev.index()});
    if (ev.phase() == "end")
      for (Window& w : s.windows)
        if (w.type == ev.type() && w.target == ev.target() && w.end < 0) w.end = ev.time_ns();
  }
  s.states = messagesOf<SupervisorState>(log, "/supervisor/state");
  s.tasks = messagesOf<TaskEvent>(log, "/engine/task_events");
  s.truth = messagesOf<GroundTruth>(log, "/sim/ground_truth");
  for (const LogChannel& c : log.channels()) {
    if (!trace || c.topic.rfind("/sensors/depth/", 0) != 0) continue;
    for (const auto& [t, img] : messagesOf<foxglove::RawImage>(log, c.topic))
      s.images.emplace_back(t, img.timestamp().seconds() * kSecond + img.timestamp().nanos());
  }
  std::sort(s.images.begin(), s.images.end());
  if (trace) {
    s.snapshots = messagesOf<PerceptionOutput>(log, "/perception/snapshot");
    s.statuses = messagesOf<MpcStatus>(log, "/mpc/status");
    for (const auto& [t, c] : messagesOf<JointCommand>(log, "/control/joint_command")) s.commands.push_back(t);
  }
  s.end = log.endTime();
  s.fell = log.metadataValue("terrace.result", "fell") == "true";
  const std::string fell_at = log.metadataValue("terrace.result", "fell_at_ns");
  if (!fell_at.empty()) s.fell_at = std::stoll(fell_at);
  if (const std::string* text = log.attachment("scenario.yaml")) {
    try {
      const Scenario scenario = parseScenario(log.metadataValue("terrace.run", "scenario_path"), *text, loadOptionsOf(log));
      s.limits = scenario.limits;
      s.faults = scenario.faults;
      s.has_scenario = true;
      s.supervised = scenario.controller.type == "mpc";
    } catch (const std::exception&) {
      // A scenario this build cannot parse keeps the default thresholds (and no parameters to judge by).
    }
  }
  return s;
}

bool contains(const std::vector<std::string>& list, const std::string& v) {
  return std::find(list.begin(), list.end(), v) != list.end();
}

// Each clause's worst robustness, and the clause that decides the verdict:
// the least robustness relative to the clause's scale (its bound).
class Clauses {
 public:
  void add(const std::string& clause, double robustness, const std::string& unit, double scale) {
    for (Entry& e : entries_)
      if (e.result.clause == clause) {
        e.result.robustness = std::min(e.result.robustness, robustness);
        return;
      }
    entries_.push_back({{clause, robustness, unit}, scale > 0 ? scale : 1.0});
  }
  void into(RequirementResult& r) const {
    const Entry* decisive = nullptr;
    for (const Entry& e : entries_) {
      r.clauses.push_back(e.result);
      if (!decisive || e.result.robustness / e.scale < decisive->result.robustness / decisive->scale) decisive = &e;
    }
    if (!decisive) return;
    r.has_robustness = true;
    r.robustness = decisive->result.robustness;
    r.normalized = decisive->result.robustness / decisive->scale;
    r.unit = decisive->result.unit;
    r.clause = decisive->result.clause;
  }

 private:
  struct Entry {
    ClauseResult result;
    double scale;
  };
  std::vector<Entry> entries_;
};

// The least no-fall margin over the run [m]: the trunk's height above the
// terrain less min_base_height, or its tilt margin below max_tilt_deg as an
// arc at 1 m, whichever is smaller (the simulation's fall test, per sample).
double noFallMargin(const Signals& s) {
  double margin = std::numeric_limits<double>::infinity();
  for (const auto& [t, g] : s.truth) {
    if (g.base_orientation_size() != 4) continue;
    const double x = g.base_orientation(1), y = g.base_orientation(2);
    const double tilt = std::acos(std::clamp(1.0 - 2.0 * (x * x + y * y), -1.0, 1.0));
    margin = std::min({margin, g.base_height_above_terrain() - s.limits.min_base_height, s.limits.max_tilt_deg * M_PI / 180.0 - tilt});
  }
  return margin;
}

// The trunk's horizontal speed, the mean velocity over the `average` s up to
// each sample, at its highest in [from, to] [m/s]; -1: no sample there.
double peakSpeed(const Signals& s, Time from, Time to, double average) {
  double peak = -1.0;
  std::size_t first = 0;
  double sx = 0, sy = 0;
  const Time span = fromSeconds(average);
  for (std::size_t i = 0; i < s.truth.size(); ++i) {
    const GroundTruth& g = s.truth[i].second;
    sx += g.base_linear_velocity_size() == 3 ? g.base_linear_velocity(0) : 0.0;
    sy += g.base_linear_velocity_size() == 3 ? g.base_linear_velocity(1) : 0.0;
    const Time t = s.truth[i].first;
    while (first < i && s.truth[first].first <= t - span) {
      const GroundTruth& o = s.truth[first].second;
      sx -= o.base_linear_velocity_size() == 3 ? o.base_linear_velocity(0) : 0.0;
      sy -= o.base_linear_velocity_size() == 3 ? o.base_linear_velocity(1) : 0.0;
      ++first;
    }
    if (t < from || t > to) continue;
    const double n = static_cast<double>(i - first + 1);
    peak = std::max(peak, std::hypot(sx / n, sy / n));
  }
  return peak;
}

RequirementResult checkBudget(const Requirement& r, const Signals& s) {
  RequirementResult res;
  res.id = r.id;
  res.bound = r.max_latency_ms;
  // A timing fault on this task (or on every task) excuses its releases; one on another task does not.
  const auto excusedAt = [&](Time t) {
    for (const Window& w : s.windows) {
      const FaultTypeSpec* spec = findFaultType(w.type);
      if (spec && std::string(spec->kind) == "timing" && (w.target == r.task || w.target == "all") && t >= w.start && t < w.endOr(s.end + 1))
        return true;
    }
    return false;
  };
  int n = 0, excused = 0;
  for (const auto& [t, ev] : s.tasks) {
    if (ev.task() != r.task) continue;
    if (excusedAt(ev.start_ns())) {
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
  const std::string also = excused ? " (" + std::to_string(excused) + " under a timing fault on " + r.task + " not judged)" : "";
  if (n > 0 && res.verdict != Verdict::kFail) res.verdict = Verdict::kPass, res.detail = std::to_string(n) + " releases" + also;
  if (n == 0) res.detail = "no release of task " + r.task + " outside timing faults on it" + also;
  if (n > 0) {
    Clauses c;
    c.add("budget", r.max_latency_ms - res.measured, "ms", r.max_latency_ms);
    c.into(res);
  }
  return res;
}

// Each depth image's capture to the first joint command that ran on it: the
// command at t_c uses the newest policy visible (its /mpc/status), solved on
// the perception update of its terrain stamp; that update's map holds the
// images visible at the newest update at or before it that fused any.
RequirementResult checkEndToEnd(const Requirement& r, const Signals& s, const std::string& log_path) {
  RequirementResult res;
  res.id = r.id;
  res.bound = r.max_latency_ms;
  if (s.images.empty() || s.snapshots.empty()) {
    res.detail = "no depth image or perception update in the log (a blind run, or a thinned log)";
    return res;
  }
  if (s.statuses.empty() || s.commands.empty())
    throw RequirementError(log_path + ": no /mpc/status or /control/joint_command (" + r.id + " traces an image to the joint command)");
  // What excuses an image's chain from its capture to the command: a timing fault on a task
  // of the chain, or a camera fault, acting at any time between them (a dropped rate
  // carries the lag past the window's end).
  const auto excused = [&](Time capture, Time t) {
    for (const Window& w : s.windows) {
      if (t < w.start || capture >= w.endOr(s.end + 1)) continue;
      const FaultTypeSpec* spec = findFaultType(w.type);
      if (!spec) continue;
      if (std::string(spec->kind) == "timing") return true;
      if (spec->target == FaultTarget::kCamera || (w.type == "sensor_delay" && w.target != "imu" && w.target != "encoders" && w.target != "contacts"))
        return true;
    }
    return false;
  };
  // The image each policy was solved on (-1: none), a function of the policy alone: the newest
  // image visible at the newest update at or before its terrain stamp that fused any.
  std::vector<Time> newest(s.images.size());  // the newest capture among the first k + 1 images visible
  for (std::size_t k = 0; k < s.images.size(); ++k) newest[k] = std::max(k ? newest[k - 1] : -1, s.images[k].second);
  std::vector<Time> traced(s.statuses.size(), -1);
  for (std::size_t i = 0; i < s.statuses.size(); ++i) {
    const MpcStatus& m = s.statuses[i].second;
    if (m.terrain_stamp_ns() < 0 || m.perceptive_weight() <= 0.0) continue;  // a blind solve uses no image
    Time fused_at = -1;
    for (auto it = s.snapshots.rbegin(); it != s.snapshots.rend() && fused_at < 0; ++it)
      if (it->second.stamp_ns() <= m.terrain_stamp_ns() && it->second.images_used() > 0) fused_at = it->second.stamp_ns();
    const auto after = std::upper_bound(s.images.begin(), s.images.end(), std::make_pair(fused_at, std::numeric_limits<Time>::max()));
    if (fused_at >= 0 && after != s.images.begin()) traced[i] = newest[static_cast<std::size_t>(after - s.images.begin()) - 1];
  }
  // Images taken before the first perceptive solve wait for the MPC to start using the map (warm-up).
  Time first_perceptive = -1;
  for (std::size_t i = 0; i < s.statuses.size() && first_perceptive < 0; ++i)
    if (traced[i] >= 0) first_perceptive = s.statuses[i].first;
  std::size_t status = 0, excused_count = 0, judged = 0;
  Time last_capture = -1, worst_at = -1;
  for (const Time t_c : s.commands) {
    while (status + 1 < s.statuses.size() && s.statuses[status + 1].first <= t_c) ++status;
    if (s.statuses[status].first > t_c) continue;  // no policy yet
    const Time capture = traced[status];
    if (capture < 0 || capture == last_capture) continue;  // no image, or not the first command on this image
    if (capture < first_perceptive) continue;
    last_capture = capture;
    if (excused(capture, t_c)) {
      ++excused_count;
      continue;
    }
    ++judged;
    const double ms = toSeconds(t_c - capture) * 1e3;
    if (ms > res.measured) res.measured = ms, worst_at = t_c;
  }
  const std::string also = excused_count ? " (" + std::to_string(excused_count) + " under a timing or camera fault not judged)" : "";
  if (judged == 0) {
    res.detail = "no image reached a joint command outside faults" + also;
    return res;
  }
  res.verdict = res.measured <= r.max_latency_ms ? Verdict::kPass : Verdict::kFail;
  res.detail = std::to_string(judged) + " images to the joint command, worst " + number(res.measured) + " ms (at " +
               seconds(toSeconds(worst_at)) + ")" + also;
  Clauses c;
  c.add("budget", r.max_latency_ms - res.measured, "ms", r.max_latency_ms);
  c.into(res);
  return res;
}

RequirementResult checkNoFalseAlarm(const Requirement& r, const Signals& s) {
  RequirementResult res;
  res.id = r.id;
  Time until = s.end;
  for (const Window& w : s.windows) until = std::min(until, w.start);
  const Time from = fromSeconds(r.after);
  if (until <= from) {
    res.detail = "nothing to judge: a fault starts at " + seconds(toSeconds(until)) + ", before " + seconds(r.after);
    return res;
  }
  Time alarmed = 0, first = -1;
  std::string what;
  for (std::size_t i = 0; i < s.states.size(); ++i) {
    const SupervisorState& st = s.states[i].second;
    if (st.stamp_ns() < from || st.stamp_ns() >= until) continue;
    std::string why = st.state() != "NOMINAL" ? st.state() : "";
    for (const std::string& c : st.conditions())
      if (!contains(r.ignore, c)) why += (why.empty() ? "" : " + ") + c;
    if (why.empty()) continue;
    const Time next = i + 1 < s.states.size() ? std::min(until, s.states[i + 1].second.stamp_ns()) : until;
    alarmed += std::max<Time>(next - st.stamp_ns(), 1);
    if (first < 0) first = st.stamp_ns(), what = why;
  }
  Clauses c;
  if (first < 0) {
    res.verdict = Verdict::kPass;
    res.detail = "NOMINAL with no condition from " + seconds(r.after) + " to " + seconds(toSeconds(until)) +
                 (until < s.end ? " (the first fault's onset)" : " (the end)");
    c.add("no_false_alarm", toSeconds(until - from), "s", toSeconds(until - from));
  } else {
    res.verdict = Verdict::kFail;
    res.detail = "false alarm at " + seconds(toSeconds(first)) + ": " + what + ", " + seconds(toSeconds(alarmed)) + " in all before " +
                 (until < s.end ? "the first fault" : "the end");
    c.add("no_false_alarm", -toSeconds(alarmed), "s", toSeconds(until - from));
  }
  c.into(res);
  return res;
}

RequirementResult checkReaction(const Requirement& r, const Signals& s, const std::string& log_path) {
  RequirementResult res;
  res.id = r.id;
  res.bound = r.within;
  // A window whose parameters are outside the requirement's ranges is not its business.
  const auto inRange = [&](const Window& w) {
    if (r.parameters.empty()) return true;
    if (w.index >= s.faults.size() || s.faults[w.index].type != w.type) return false;
    for (const Requirement::ParameterRange& p : r.parameters) {
      double v = s.faults[w.index].param(p.name, p.element);
      if (p.norm) {
        double sq = 0.0;
        for (std::size_t k = 0; k < p.norm; ++k) sq += s.faults[w.index].param(p.name, k) * s.faults[w.index].param(p.name, k);
        v = std::sqrt(sq);
      }
      if (v < p.lo || v > p.hi || (p.lo_open && v == p.lo) || (p.hi_open && v == p.hi)) return false;
    }
    return true;
  };
  const auto matches = [&](const Window& w) {
    return contains(r.faults, w.type) && (r.targets.empty() || contains(r.targets, w.target)) && inRange(w);
  };
  if (!r.parameters.empty() && !s.has_scenario && std::any_of(s.windows.begin(), s.windows.end(), [&](const Window& w) { return contains(r.faults, w.type); }))
    throw RequirementError(log_path + ": " + r.id + " judges by the fault's parameters, and the log's scenario cannot be read to know them");
  const bool detects = !r.states.empty() || !r.conditions.empty();
  if ((detects || r.recovery_within >= 0) && !s.supervised) {
    // The supervisor's reactions are the mpc stack's: a standing controller's run has none to judge.
    res.verdict = Verdict::kNotExercised;
    res.detail = "the log's controller has no supervisor (" + r.id + " judges the mpc stack's reactions)";
    return res;
  }
  if ((detects || r.recovery_within >= 0) && s.states.empty() && std::any_of(s.windows.begin(), s.windows.end(), matches))
    throw RequirementError(log_path + ": no /supervisor/state channel (a run of the mpc stack is needed for " + r.id + ")");
  if (r.max_speed >= 0 && s.truth.empty() && std::any_of(s.windows.begin(), s.windows.end(), matches))
    throw RequirementError(log_path + ": no /sim/ground_truth channel (" + r.id + "'s speed clause judges the trunk's measured speed: a full log is needed)");
  // A report answers the fault: in one of the states with a trigger active
  // (or as its trigger), or with one of the listed conditions active.
  const auto answers = [&](const SupervisorState& st) {
    for (const std::string& c : st.conditions())
      if (contains(r.conditions, c) || (contains(r.states, st.state()) && contains(r.triggers, c))) return true;
    return contains(r.states, st.state()) && contains(r.triggers, st.trigger());
  };
  const auto firstReport = [&](Time from, const auto& pred) -> Time {
    for (const auto& [t, st] : s.states)
      if (st.stamp_ns() >= from && pred(st)) return st.stamp_ns();
    return -1;
  };
  Clauses clauses;
  int episodes = 0, inconclusive = 0;
  std::string fails;
  for (const Window& w : s.windows) {
    if (!matches(w)) continue;
    const Time end = w.endOr(s.end);
    if (toSeconds(end - w.start) < r.min_duration) continue;
    std::string why;
    bool judged = false;
    if (detects) {
      const Time t_s = firstReport(w.start, answers);
      if (t_s < 0 && toSeconds(s.end - w.start) < r.within) {
        ++inconclusive;  // the log ends before the bound: neither met nor missed
        continue;
      }
      const double latency = toSeconds((t_s < 0 ? s.end : t_s) - w.start);
      clauses.add("detection", r.within - latency, "s", r.within);
      if (t_s >= 0) res.latencies.push_back(latency), res.measured = std::max(res.measured, latency);
      else ++res.undetected;
      if (latency > r.within) why = t_s < 0 ? "never detected (by its trigger)" : "detected only after " + seconds(latency);
      judged = true;
    }
    if (r.max_speed >= 0) {
      // Held for the whole window: from `within` after the onset to its end.
      const Time from = w.start + fromSeconds(r.speed_within);
      const double peak = from < end ? peakSpeed(s, from, end, r.speed_average) : -1.0;
      if (peak >= 0) {
        clauses.add("speed", r.max_speed - peak, "m/s", r.max_speed);
        if (peak > r.max_speed && why.empty())
          why = "the trunk's speed reached " + number(peak) + " m/s (bound " + number(r.max_speed) + " m/s from " + seconds(r.speed_within) + " on)";
        judged = true;
      }
    }
    if (r.recovery_within >= 0 && w.end >= 0) {
      const Time bound_end = w.end + fromSeconds(r.recovery_within);
      bool other_active = false, safe_stop = false;
      for (const Window& o : s.windows)
        other_active = other_active || (&o != &w && o.start < bound_end && o.endOr(s.end + 1) > w.end);
      for (const auto& [t, st] : s.states)
        safe_stop = safe_stop || (st.stamp_ns() >= w.start && st.stamp_ns() <= bound_end && st.state() == "SAFE_STOP");
      const Time t_n = firstReport(w.end, [](const SupervisorState& st) { return st.state() == "NOMINAL"; });
      if (!other_active && !safe_stop && !(t_n < 0 && s.end < bound_end)) {
        const double took = toSeconds((t_n < 0 ? s.end : t_n) - w.end);
        clauses.add("recovery", r.recovery_within - took, "s", r.recovery_within);
        if (took > r.recovery_within && why.empty())
          why = t_n < 0 ? "never back to NOMINAL" : "back to NOMINAL only " + seconds(took) + " after the fault";
        judged = true;
      }
    }
    if (r.no_fall) {
      judged = true;
      if (s.fell && why.empty()) why = "the robot fell at " + seconds(toSeconds(s.fell_at < 0 ? 0 : s.fell_at));
    }
    if (!judged) {
      ++inconclusive;
      continue;
    }
    ++episodes;
    if (!why.empty()) fails += (fails.empty() ? "" : "; ") + std::string("fault at ") + seconds(toSeconds(w.start)) + ": " + why;
  }
  if (r.no_fall && episodes > 0 && !s.truth.empty()) {
    double margin = noFallMargin(s);
    if (s.fell) margin = std::min(margin, -0.0);
    clauses.add("no_fall", margin, "m", s.limits.min_base_height);
  }
  const std::string open = inconclusive ? " (" + std::to_string(inconclusive) + " window(s) the log ends before judging)" : "";
  if (episodes == 0) {
    std::string types;
    for (const std::string& f : r.faults) types += (types.empty() ? "" : "/") + f;
    std::string range;
    for (const Requirement::ParameterRange& p : r.parameters) {
      range += range.empty() ? " with " : " and ";
      range += p.norm ? "|" + p.name + "|" : p.name + (p.element ? "[" + std::to_string(p.element) + "]" : "");
      if (p.lo > -1e300) range += (p.lo_open ? " > " : " ≥ ") + number(p.lo);
      if (p.hi < 1e300) range += (p.lo > -1e300 ? "," : "") + std::string(p.hi_open ? " < " : " ≤ ") + number(p.hi);
    }
    std::string on;
    for (const std::string& t : r.targets) on += (on.empty() ? " on " : " or ") + t;
    res.detail = "no " + types + " fault" + on + range + " in the log" + open;
    return res;
  }
  clauses.into(res);
  if (fails.empty()) {
    res.verdict = Verdict::kPass;
    res.detail = std::to_string(episodes) + " fault window(s)" +
                 (detects ? ", worst detection " + seconds(res.measured) + " (bound " + seconds(r.within) + ")" : "") + open;
  } else {
    res.verdict = Verdict::kFail;
    res.detail = fails + open;
  }
  return res;
}

}  // namespace

std::vector<RequirementResult> checkRequirements(const LogFile& log, const std::vector<Requirement>& reqs) {
  const Signals s = readSignals(log, std::any_of(reqs.begin(), reqs.end(), [](const Requirement& r) { return r.kind == RequirementKind::kEndToEnd; }));
  std::vector<RequirementResult> out;
  for (const Requirement& r : reqs) {
    switch (r.kind) {
      case RequirementKind::kBudget: out.push_back(checkBudget(r, s)); break;
      case RequirementKind::kNoFalseAlarm: out.push_back(checkNoFalseAlarm(r, s)); break;
      case RequirementKind::kEndToEnd: out.push_back(checkEndToEnd(r, s, log.path())); break;
      case RequirementKind::kReaction: out.push_back(checkReaction(r, s, log.path())); break;
    }
  }
  return out;
}

std::string requirementsJson(const std::vector<RequirementResult>& results) {
  JsonWriter j;
  j.beginArray();
  for (const RequirementResult& v : results) {
    j.begin();
    j.field("id", v.id);
    j.field("verdict", verdictName(v.verdict));
    j.key("measured");
    v.measured >= 0 ? j.value(v.measured) : j.raw("null");
    j.field("bound", v.bound);
    if (!v.latencies.empty() || v.undetected > 0) {
      j.key("latencies");
      j.beginArray();
      for (double x : v.latencies) j.value(x);
      j.endArray();
      j.field("undetected", static_cast<std::uint64_t>(v.undetected));
    }
    j.key("robustness");
    v.has_robustness ? j.value(v.robustness) : j.raw("null");
    j.field("unit", v.unit);
    j.field("clause", v.clause);
    j.key("clauses");
    j.beginArray();
    for (const ClauseResult& c : v.clauses) {
      j.begin();
      j.field("clause", c.clause);
      j.field("robustness", c.robustness);
      j.field("unit", c.unit);
      j.end();
    }
    j.endArray();
    j.field("detail", v.detail);
    j.end();
  }
  j.endArray();
  return j.str();
}

}  // namespace terrace
