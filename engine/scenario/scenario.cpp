#include "engine/scenario/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include "engine/core/number_text.hpp"
#include "engine/core/rng.hpp"
#include "engine/scenario/yaml_fields.hpp"
#include "fault_injection/fault_types.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace terrace {

ScenarioError::ScenarioError(const std::string& f, int l, const std::string& k, const std::string& what)
    : std::runtime_error(f + (l > 0 ? ":" + std::to_string(l) : "") + (k.empty() ? "" : ": " + k) + ": " + what),
      file(f),
      key(k),
      line(l),
      problem(what) {}

namespace {

TerrainFeature parseFeature(const std::string& file, const YAML::Node& n, const std::string& path) {
  YamlFields f(file, n, path);
  TerrainFeature t;
  const std::string type = f.requiredText("type");
  if (type == "plane") {
    t.type = TerrainFeature::Type::Plane;
    t.height = f.number("height", 0.0, -100, 100);
  } else if (type == "box") {
    t.type = TerrainFeature::Type::Box;
    t.center = f.vec<3>("center", t.center, -1000, 1000);
    t.size = f.vec<3>("size", t.size, 1e-3, 1000);
    t.yaw_deg = f.number("yaw_deg", 0.0, -360, 360);
  } else if (type == "ramp") {
    t.type = TerrainFeature::Type::Ramp;
    t.origin = f.vec<3>("origin", t.origin, -1000, 1000);
    t.slope_deg = f.requiredNumber("slope_deg", -60, 60);
    t.direction_deg = f.number("direction_deg", 0.0, -360, 360);
    t.length = f.number("length", 4.0, 0.1, 1000);
    t.width = f.number("width", 4.0, 0.1, 1000);
  } else if (type == "heightfield") {
    t.type = TerrainFeature::Type::Heightfield;
    t.hf_origin = f.vec<2>("origin", t.hf_origin, -1000, 1000);
    t.resolution = f.requiredNumber("resolution", 1e-3, 10);
    t.rows = static_cast<int>(f.requiredNumber("rows", 2, 4096));
    t.cols = static_cast<int>(f.requiredNumber("cols", 2, 4096));
    const YAML::Node h = f.node("heights");
    if (!h || !h.IsSequence()) f.fail(n, f.keyPath("heights"), "expected a list of rows*cols heights");
    if (h.size() != static_cast<std::size_t>(t.rows) * static_cast<std::size_t>(t.cols))
      f.fail(h, f.keyPath("heights"),
             "expected " + std::to_string(t.rows * t.cols) + " heights (rows*cols), found " + std::to_string(h.size()));
    for (std::size_t i = 0; i < h.size(); ++i)
      t.heights.push_back(f.toNumber(h[i], f.keyPath("heights") + "[" + std::to_string(i) + "]", -100, 100));
  } else {
    f.fail(n["type"], f.keyPath("type"), "unknown terrain type '" + type + "' (plane, box, ramp, heightfield)");
  }
  f.finish();
  return t;
}

// latency_ms: a constant or [lo, hi] (drawn uniformly); latency_quantiles_ms:
// [[p, ms], ...], p from 0 to 1 (what `terrace calibrate` writes).
LatencyModel parseLatency(YamlFields& f, const LatencyModel& def) {
  const bool plain = f.has("latency_ms"), quantiles = f.has("latency_quantiles_ms");
  if (plain && quantiles)
    f.fail(f.node("latency_quantiles_ms"), f.keyPath("latency_quantiles_ms"), "give latency_ms or latency_quantiles_ms, not both");
  const auto ns = [](double ms) { return fromSeconds(ms * 1e-3); };
  if (plain) {
    const YAML::Node n = f.node("latency_ms");
    if (!n.IsSequence()) return LatencyModel(ns(f.number("latency_ms", 0.0, 0.0, 1000.0)));
    const std::string key = f.keyPath("latency_ms");
    if (n.size() != 2) f.fail(n, key, "expected a number or [lo, hi] (drawn uniformly)");
    const double lo = f.toNumber(n[0], key + "[0]", 0.0, 1000.0), hi = f.toNumber(n[1], key + "[1]", 0.0, 1000.0);
    if (hi < lo) f.fail(n, key, "expected [lo, hi] with lo <= hi");
    return LatencyModel::uniform(ns(lo), ns(hi));
  }
  if (!quantiles) return def;
  const YAML::Node n = f.node("latency_quantiles_ms");
  const std::string key = f.keyPath("latency_quantiles_ms");
  if (!n.IsSequence() || n.size() < 1) f.fail(n, key, "expected a list of [p, ms] pairs, p from 0 to 1");
  std::vector<std::pair<double, Time>> knots;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsSequence() || n[i].size() != 2) f.fail(n[i], k, "expected [p, ms]");
    knots.emplace_back(f.toNumber(n[i][0], k + "[0]", 0.0, 1.0), ns(f.toNumber(n[i][1], k + "[1]", 0.0, 1000.0)));
  }
  try {
    return LatencyModel(std::move(knots));
  } catch (const std::invalid_argument& e) {
    f.fail(n, key, e.what());
  }
}

TaskTiming parseTiming(YamlFields& parent, const std::string& key, TaskTiming def, double max_rate) {
  if (!parent.has(key)) return def;
  YamlFields f(parent.file(), parent.node(key), parent.keyPath(key));
  TaskTiming t;
  t.rate_hz = f.number("rate_hz", def.rate_hz, 1.0, max_rate);
  t.phase_ms = f.number("phase_ms", def.phase_ms, 0.0, 1000.0);
  if (t.phase_ms * 1e-3 >= 1.0 / t.rate_hz) f.fail(f.node("phase_ms"), f.keyPath("phase_ms"), "the phase must be shorter than the period");
  t.latency = parseLatency(f, def.latency);
  f.finish();
  return t;
}

// timing.file: the latency models `terrace calibrate` wrote, one per task;
// the scenario's own timing entries override them.
void applyTimingFile(const std::string& scenario_path, YamlFields& t, const LoadOptions& options, Timing& timing) {
  const std::string ref = t.requiredText("file");
  timing.file = (std::filesystem::path(scenario_path).parent_path() / ref).lexically_normal().string();
  if (options.timing_file_text) {
    timing.file_text = *options.timing_file_text;
  } else {
    std::ifstream in(timing.file, std::ios::binary);
    if (!in) t.fail(t.node("file"), "timing.file", "cannot open " + timing.file);
    std::stringstream ss;
    ss << in.rdbuf();
    timing.file_text = ss.str();
  }
  YAML::Node root;
  try {
    root = YAML::Load(timing.file_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(timing.file, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  YamlFields f(timing.file, root, "");
  f.has("calibrated_from");  // provenance, free form
  f.number("scale", 1.0, 0.0, 1000.0);
  if (!f.has("tasks")) f.fail(root, "tasks", "required key is missing");
  const YAML::Node tasks = f.node("tasks");
  if (!tasks.IsMap()) f.fail(tasks, "tasks", "expected a mapping of task names");
  YamlFields tf(timing.file, tasks, "tasks");
  for (auto it = tasks.begin(); it != tasks.end(); ++it) {
    const std::string name = it->first.Scalar();
    const auto* entry = std::find_if(Timing::tasks().begin(), Timing::tasks().end(), [&](const Timing::Entry& e) { return name == e.first; });
    if (entry == Timing::tasks().end()) tf.fail(it->first, "tasks." + name, "unknown task (physics, sensors, controller, commands, estimator, mpc, cameras, perception)");
    YamlFields e(timing.file, tf.node(name), "tasks." + name);
    e.number("samples", 0.0, 0.0, 1e12);
    TaskTiming& task = timing.*(entry->second);
    task.latency = parseLatency(e, task.latency);
    e.finish();
  }
  tf.finish();
  f.finish();
}

CameraSpec parseCamera(const std::string& file, const YAML::Node& n, const std::string& path) {
  YamlFields f(file, n, path);
  CameraSpec c;
  c.line = lineOf(n);
  c.name = f.requiredText("name");
  if (c.name.empty() || c.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
    f.fail(f.node("name"), f.keyPath("name"), "expected lower-case letters, digits and '_' (it names a topic)");
  c.position = f.vec<3>("position", c.position, -2, 2);
  c.rpy_deg = f.vec<3>("rpy_deg", c.rpy_deg, -180, 180);
  c.width = static_cast<int>(f.number("width", c.width, 4, 1024));
  c.height = static_cast<int>(f.number("height", c.height, 4, 1024));
  c.hfov_deg = f.number("hfov_deg", c.hfov_deg, 1, 170);
  c.vfov_deg = f.number("vfov_deg", c.vfov_deg, 1, 170);
  c.near = f.number("near", c.near, 0.01, 10);
  c.far = f.number("far", c.far, 0.1, 100);
  if (c.far <= c.near) f.fail(n, f.keyPath("far"), "must be greater than near");
  c.noise_stddev_per_m2 = f.number("noise_stddev_per_m2", c.noise_stddev_per_m2, 0, 1);
  c.dropout = f.number("dropout", c.dropout, 0, 1);
  f.finish();
  return c;
}

// The fault plan, checked against the fault types' table (targets that name
// cameras need the perception section, parsed before).
std::vector<FaultSpec> parseFaults(YamlFields& f, const PerceptionSpec& perception) {
  const std::string& path = f.file();
  const YAML::Node fs = f.node("faults");
  if (!fs.IsSequence()) f.fail(fs, "faults", "expected a list");
  std::vector<std::string> cameras;
  if (perception.enabled)
    for (const CameraSpec& c : perception.cameras) cameras.push_back(c.name);
  std::vector<FaultSpec> out;
  for (std::size_t i = 0; i < fs.size(); ++i) {
    const std::string key = "faults[" + std::to_string(i) + "]";
    YamlFields c(path, fs[i], key);
    FaultSpec spec;
    spec.line = lineOf(fs[i]);
    spec.type = c.requiredText("type");
    const FaultTypeSpec* type = findFaultType(spec.type);
    if (!type) {
      std::string known;
      for (const FaultTypeSpec& t : faultTypes()) known += std::string(known.empty() ? "" : ", ") + t.type;
      c.fail(c.node("type"), key + ".type", "unknown fault type '" + spec.type + "' (" + known + ")");
    }
    spec.target = c.text("target", type->default_target);
    std::vector<std::string> targets;
    switch (type->target) {
      case FaultTarget::kBase: targets = {"base"}; break;
      case FaultTarget::kCamera: targets = cameras, targets.push_back("all"); break;
      case FaultTarget::kSensor: targets = cameras, targets.insert(targets.end(), {"imu", "encoders", "contacts", "cameras"}); break;
      case FaultTarget::kImu: targets = {"gyro", "accel"}; break;
      case FaultTarget::kJoint:
        targets = {"all"};
        for (const char* leg : {"LF", "RF", "LH", "RH"})  // the robot model's joint order
          for (const char* j : {"HAA", "HFE", "KFE"}) targets.push_back(std::string(leg) + "_" + j);
        break;
      case FaultTarget::kLeg: targets = {"LF", "RF", "LH", "RH", "all"}; break;
      case FaultTarget::kTask: targets = {"estimator", "perception", "mpc", "controller", "all"}; break;
      case FaultTarget::kMpc: targets = {"mpc"}; break;
      case FaultTarget::kPerception: targets = {"perception"}; break;
    }
    if (std::find(targets.begin(), targets.end(), spec.target) == targets.end()) {
      std::string known;
      for (const std::string& t : targets) known += (known.empty() ? "" : ", ") + t;
      if (targets.size() == 1 && (type->target == FaultTarget::kCamera || type->target == FaultTarget::kSensor))
        known += "; the scenario has no cameras";
      c.fail(c.has("target") ? c.node("target") : fs[i], key + ".target", "fault " + spec.type + " cannot target '" + spec.target + "' (" + known + ")");
    }
    spec.start = fromSeconds(c.requiredNumber("start", 0.0, 3600.0));
    spec.duration = fromSeconds(c.requiredNumber("duration", 0.0, 3600.0));
    // repeat: {every: S, count: N}: N windows, one every S seconds (an
    // intermittent fault), each its own fault with its own random stream.
    int repeats = 1;
    Time every = 0;
    if (c.has("repeat")) {
      YamlFields r(path, c.node("repeat"), key + ".repeat");
      every = fromSeconds(r.requiredNumber("every", 0.001, 3600.0));
      const double count = r.requiredNumber("count", 1.0, 1000.0);
      if (count != std::floor(count)) r.fail(r.node("count"), key + ".repeat.count", "expected a whole number of windows");
      if (every <= spec.duration)
        r.fail(r.node("every"), key + ".repeat.every",
               "the fault repeats before it ends (every " + secondsText(every) + " s, duration " + secondsText(spec.duration) + " s)");
      r.finish();
      repeats = static_cast<int>(count);
    }
    YamlFields p(path, c.has("parameters") ? c.node("parameters") : YAML::Node(YAML::NodeType::Map), key + ".parameters");
    for (const FaultParamSpec& ps : type->params) {
      std::vector<double> v(static_cast<std::size_t>(ps.size), ps.fallback);
      if (ps.size == 1) {
        v[0] = p.number(ps.name, ps.fallback, ps.lo, ps.hi);
      } else {
        const std::array<double, 3> d{ps.fallback, ps.fallback, ps.fallback};
        const std::array<double, 3> got = p.vec<3>(ps.name, d, ps.lo, ps.hi);
        v.assign(got.begin(), got.end());
      }
      spec.params.emplace_back(ps.name, std::move(v));
    }
    p.finish();
    c.finish();
    for (int k = 0; k < repeats; ++k) {
      out.push_back(spec);
      out.back().start = spec.start + k * every;
    }
  }
  return out;
}

PerceptionSpec parsePerception(YamlFields& parent) {
  const std::string& file = parent.file();
  YamlFields f(file, parent.node("perception"), "perception");
  PerceptionSpec p;
  p.enabled = true;
  const YAML::Node cams = f.node("cameras");
  if (!cams || !cams.IsSequence() || cams.size() == 0) f.fail(cams ? cams : parent.node("perception"), "perception.cameras", "expected a list of at least one camera");
  std::set<std::string> names;
  for (std::size_t i = 0; i < cams.size(); ++i) {
    const std::string key = "perception.cameras[" + std::to_string(i) + "]";
    p.cameras.push_back(parseCamera(file, cams[i], key));
    if (!names.insert(p.cameras.back().name).second) f.fail(cams[i], key + ".name", "duplicate camera name");
  }
  p.max_slope_deg = f.number("max_slope_deg", p.max_slope_deg, 0, 90);
  p.max_roughness = f.number("max_roughness", p.max_roughness, 0, 1);
  p.max_step_height = f.number("max_step_height", p.max_step_height, 0, 2);
  p.sdf_vertical_margin = f.number("sdf_vertical_margin", p.sdf_vertical_margin, 0, 1);
  p.sdf_dilation_cells = static_cast<int>(f.number("sdf_dilation_cells", p.sdf_dilation_cells, 0, 10));
  p.sdf_smoothing_sigma = f.number("sdf_smoothing_sigma", p.sdf_smoothing_sigma, 0, 10);
  p.nominal_height = f.number("nominal_height", p.nominal_height, 0.2, 0.7);
  p.map_every = static_cast<int>(f.number("map_every", p.map_every, 1, 1000));
  p.stale_after_s = f.number("stale_after_s", p.stale_after_s, 0.0, 3600.0);
  p.use_in_mpc = f.flag("use_in_mpc", p.use_in_mpc);
  f.finish();
  return p;
}

CriterionSpec parseCriterion(const std::string& file, const YAML::Node& n, const std::string& path, const Scenario& s) {
  YamlFields f(file, n, path);
  CriterionSpec c;
  c.line = lineOf(n);
  c.type = f.requiredText("type");
  const CriterionType* t = nullptr;
  std::string known;
  for (const CriterionType& k : kCriterionTypes) {
    if (c.type == k.type) t = &k;
    known += std::string(known.empty() ? "" : ", ") + k.type;
  }
  if (!t) f.fail(f.node("type"), f.keyPath("type"), "unknown criterion type '" + c.type + "' (" + known + ")");
  c.name = f.text("name", c.type);
  if (c.name.empty() || c.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
    f.fail(f.node("name"), f.keyPath("name"), "expected lower-case letters, digits and '_'");
  const auto takes = [&](const char* k) {
    for (const char* x : t->keys)
      if (std::string(x) == k) return true;
    return false;
  };
  const double end = toSeconds(s.duration);
  if (t->limit_required && !f.has("limit")) f.fail(n, f.keyPath("limit"), "required key is missing");
  if (takes("limit")) c.limit = f.number("limit", 0.0, 0.0, 1e6);
  if (takes("from")) c.from = fromSeconds(f.number("from", 0.0, 0.0, 3600.0));
  if (takes("until")) {
    if (f.has("until")) c.until = fromSeconds(f.number("until", 0.0, toSeconds(c.from), 3600.0));
  }
  // Settling after a command change: the stand-up for heights, 2 s for velocities.
  const bool height = c.type == "max_base_height_error";
  if (takes("settle")) c.settle = f.number("settle", height ? s.controller.stand_up_duration : 2.0, 0.0, 3600.0);
  // Gait-averaged by default: a trot's trunk velocity swings within every cycle.
  if (takes("average")) c.average = f.number("average", height ? 0.0 : s.controller.gait_cycle, 0.0, 60.0);
  if (c.type == "no_trunk_contact") c.limit = f.number("max_count", 0.0, 0.0, 1e9);
  if (c.type == "goal") {
    c.limit = f.number("max_time", end, 0.0, 3600.0);
    c.x_min = f.number("x_min", c.x_min, -1e6, 1e6);
    c.x_max = f.number("x_max", c.x_max, -1e6, 1e6);
    c.y_min = f.number("y_min", c.y_min, -1e6, 1e6);
    c.y_max = f.number("y_max", c.y_max, -1e6, 1e6);
    if (f.has("polygon")) {
      const YAML::Node p = f.node("polygon");
      if (!p.IsSequence() || p.size() < 3) f.fail(p, f.keyPath("polygon"), "expected a list of at least 3 [x, y] vertices");
      for (std::size_t i = 0; i < p.size(); ++i) {
        const std::string k = f.keyPath("polygon") + "[" + std::to_string(i) + "]";
        if (!p[i].IsSequence() || p[i].size() != 2) f.fail(p[i], k, "expected [x, y]");
        c.polygon.push_back({f.toNumber(p[i][0], k + "[0]", -1e6, 1e6), f.toNumber(p[i][1], k + "[1]", -1e6, 1e6)});
      }
    }
    if (c.polygon.empty() && !f.has("x_min") && !f.has("x_max") && !f.has("y_min") && !f.has("y_max"))
      f.fail(n, path, "a goal needs a region: x_min, x_max, y_min, y_max and/or polygon");
    if (c.x_min > c.x_max || c.y_min > c.y_max) f.fail(n, path, "empty goal region (min above max)");
  }
  f.finish();
  return c;
}

// The distribution's keys of `f` (uniform, log_uniform or choice) into `v`.
void parseDistribution(YamlFields& f, const YAML::Node& n, const std::string& path, VariationSpec& v) {
  const bool uniform = f.has("uniform"), log_uniform = f.has("log_uniform"), choice = f.has("choice");
  if (int(uniform) + int(log_uniform) + int(choice) != 1)
    f.fail(n, path, "give exactly one of uniform: [lo, hi], log_uniform: [lo, hi] and choice: [...]");
  if (uniform || log_uniform) {
    const std::string k = uniform ? "uniform" : "log_uniform";
    const std::array<double, 2> r = f.vec<2>(k, {0, 0}, -1e9, 1e9);
    if (r[0] > r[1]) f.fail(f.node(k), f.keyPath(k), "expected [lo, hi] with lo <= hi, found [" + shortestText(r[0]) + ", " + shortestText(r[1]) + "]");
    if (log_uniform && r[0] <= 0.0) f.fail(f.node(k), f.keyPath(k), "a log-uniform range must be positive, found lo = " + shortestText(r[0]));
    v.log_uniform = log_uniform;
    v.lo = r[0];
    v.hi = r[1];
  } else {
    v.uniform = false;
    const YAML::Node c = f.node("choice");
    if (!c.IsSequence() || c.size() == 0) f.fail(c, f.keyPath("choice"), "expected a non-empty list of values");
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!c[i].IsScalar()) f.fail(c[i], f.keyPath("choice") + "[" + std::to_string(i) + "]", "expected a number or a string");
      v.choice.push_back(c[i].Scalar());
    }
  }
}

VariationSpec parseVariation(const std::string& file, const YAML::Node& n, const std::string& path) {
  YamlFields f(file, n, path);
  VariationSpec v;
  v.line = lineOf(n);
  v.key = f.requiredText("key");
  const std::vector<KeyStep> steps = splitKeyPath(v.key);
  if (steps.empty()) f.fail(f.node("key"), f.keyPath("key"), "malformed key '" + v.key + "' (expected a.b[1].c)");
  if (steps.front().name == "variations" || steps.front().name == "seed" || steps.front().name == "name")
    f.fail(f.node("key"), f.keyPath("key"), "'" + steps.front().name + "' cannot vary");
  parseDistribution(f, n, path, v);
  f.finish();
  return v;
}

Scenario parseDocument(const std::string& path, const YAML::Node& root, const LoadOptions& options) {
  if (!root || root.IsNull()) throw ScenarioError(path, 0, "", "empty scenario file");
  Scenario s;
  s.path = path;
  YamlFields f(path, root, "");
  s.name = f.requiredText("name");
  s.description = f.text("description", "");
  s.robot_ref = f.requiredText("robot");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  s.robot = (dir / s.robot_ref).lexically_normal().string();
  s.duration = fromSeconds(f.requiredNumber("duration", 0.001, 3600.0));
  s.seed = static_cast<std::uint64_t>(f.number("seed", 0, 0, 9007199254740992.0));

  if (f.has("terrain")) {
    YamlFields t(path, f.node("terrain"), "terrain");
    s.terrain.friction = t.number("friction", s.terrain.friction, 0.0, 10.0);
    s.terrain.contact_erp = t.number("contact_erp", s.terrain.contact_erp, 0.01, 1.0);
    s.terrain.contact_cfm = t.number("contact_cfm", s.terrain.contact_cfm, 0.0, 1.0);
    if (t.has("features")) {
      const YAML::Node fs = t.node("features");
      if (!fs.IsSequence()) t.fail(fs, "terrain.features", "expected a list");
      for (std::size_t i = 0; i < fs.size(); ++i)
        s.terrain.features.push_back(parseFeature(path, fs[i], "terrain.features[" + std::to_string(i) + "]"));
    }
    t.finish();
  }
  if (s.terrain.features.empty()) throw ScenarioError(path, lineOf(root), "terrain.features", "at least one terrain feature is needed");

  if (f.has("initial")) {
    YamlFields t(path, f.node("initial"), "initial");
    s.initial.base_position = t.vec<3>("base_position", s.initial.base_position, -1000, 1000);
    s.initial.base_rpy_deg = t.vec<3>("base_rpy_deg", s.initial.base_rpy_deg, -180, 180);
    if (t.has("joint_positions")) {
      s.initial.posture = "explicit";
      s.initial.joint_positions = t.vec<12>("joint_positions", s.initial.joint_positions, -7, 7);
      if (t.has("posture")) t.fail(t.node("posture"), "initial.posture", "give either posture or joint_positions");
    } else {
      s.initial.posture = t.text("posture", s.initial.posture);
      if (s.initial.posture != "crouch" && s.initial.posture != "stand")
        t.fail(t.node("posture"), "initial.posture", "expected crouch or stand, found '" + s.initial.posture + "'");
    }
    t.finish();
  }

  if (f.has("commands")) {
    const YAML::Node cs = f.node("commands");
    if (!cs.IsSequence()) f.fail(cs, "commands", "expected a list");
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const std::string key = "commands[" + std::to_string(i) + "]";
      YamlFields c(path, cs[i], key);
      CommandPoint p;
      p.t = fromSeconds(c.requiredNumber("t", 0.0, 3600.0));
      p.base_height = c.number("base_height", p.base_height, 0.2, 0.7);
      p.vx = c.number("vx", p.vx, -10.0, 10.0);
      p.vy = c.number("vy", p.vy, -10.0, 10.0);
      p.yaw_rate = c.number("yaw_rate", p.yaw_rate, -10.0, 10.0);
      p.reset = c.flag("reset", p.reset);
      c.finish();
      if (!s.commands.empty() && p.t <= s.commands.back().t)
        c.fail(cs[i], key + ".t", "command times must increase");
      s.commands.push_back(p);
    }
  }
  if (s.commands.empty()) s.commands.push_back(CommandPoint{});

  if (f.has("controller")) {
    YamlFields c(path, f.node("controller"), "controller");
    s.controller.type = c.text("type", s.controller.type);
    if (s.controller.type != "stand" && s.controller.type != "mpc")
      c.fail(c.node("type"), "controller.type", "unknown controller '" + s.controller.type + "' (stand, mpc)");
    s.controller.kp = c.number("kp", s.controller.kp, 0.0, 5000.0);
    s.controller.kd = c.number("kd", s.controller.kd, 0.0, 500.0);
    s.controller.stand_up_duration = c.number("stand_up_duration", s.controller.stand_up_duration, 0.01, 60.0);
    s.controller.gait = c.text("gait", s.controller.gait);
    if (s.controller.gait != "trot" && s.controller.gait != "stance")
      c.fail(c.node("gait"), "controller.gait", "unknown gait '" + s.controller.gait + "' (trot, stance)");
    s.controller.gait_cycle = c.number("gait_cycle", s.controller.gait_cycle, 0.2, 5.0);
    s.controller.friction = c.number("friction", s.controller.friction, 0.05, 2.0);
    s.controller.touch_down = c.text("touch_down", s.controller.touch_down);
    if (s.controller.touch_down != "scheduled" && s.controller.touch_down != "measured")
      c.fail(c.node("touch_down"), "controller.touch_down", "expected scheduled or measured, found '" + s.controller.touch_down + "'");
    s.controller.tracking_integral = c.number("tracking_integral", s.controller.tracking_integral, 0.0, 20.0);
    s.controller.heading_hold = c.number("heading_hold", s.controller.heading_hold, 0.0, 0.5);
    s.controller.map_frame_blend_s = c.number("map_frame_blend_s", s.controller.map_frame_blend_s, 0.0, 60.0);
    s.controller.state_source = c.text("state_source", s.controller.state_source);
    if (s.controller.state_source != "estimate" && s.controller.state_source != "ground_truth")
      c.fail(c.node("state_source"), "controller.state_source",
             "expected estimate or ground_truth, found '" + s.controller.state_source + "'");
    c.finish();
  }

  if (f.has("timing")) {
    YamlFields t(path, f.node("timing"), "timing");
    if (t.has("file")) applyTimingFile(path, t, options, s.timing);
    for (const auto& [name, member] : Timing::tasks()) s.timing.*member = parseTiming(t, name, s.timing.*member, 20000.0);
    t.finish();
  }
  // Integer periods and phases in nanoseconds.
  const auto checkRate = [&](const std::string& key, double rate_hz) {
    const double period = 1e9 / rate_hz;
    if (std::fabs(period - std::round(period)) > 1e-6)
      throw ScenarioError(path, lineOf(root), key + ".rate_hz", "period must be a whole number of nanoseconds");
  };
  for (const auto& [name, member] : Timing::tasks()) {
    const TaskTiming& tt = s.timing.*member;
    checkRate(std::string("timing.") + name, tt.rate_hz);
    const double phase = tt.phase_ms * 1e6;
    if (std::fabs(phase - std::round(phase)) > 1e-6)
      throw ScenarioError(path, lineOf(root), std::string("timing.") + name + ".phase_ms", "phase must be a whole number of nanoseconds");
  }

  if (f.has("noise")) {
    YamlFields n(path, f.node("noise"), "noise");
    auto& z = s.noise;
    z.imu_gyro_stddev = n.number("imu_gyro_stddev", z.imu_gyro_stddev, 0.0, 10.0);
    z.imu_accel_stddev = n.number("imu_accel_stddev", z.imu_accel_stddev, 0.0, 100.0);
    z.imu_orientation_stddev = n.number("imu_orientation_stddev", z.imu_orientation_stddev, 0.0, 1.0);
    z.encoder_position_stddev = n.number("encoder_position_stddev", z.encoder_position_stddev, 0.0, 1.0);
    z.encoder_resolution = n.number("encoder_resolution", z.encoder_resolution, 0.0, 0.1);
    z.encoder_velocity_stddev = n.number("encoder_velocity_stddev", z.encoder_velocity_stddev, 0.0, 10.0);
    z.torque_resolution = n.number("torque_resolution", z.torque_resolution, 0.0, 10.0);
    n.finish();
  }

  if (f.has("limits")) {
    YamlFields l(path, f.node("limits"), "limits");
    s.limits.min_base_height = l.number("min_base_height", s.limits.min_base_height, 0.0, 2.0);
    s.limits.max_tilt_deg = l.number("max_tilt_deg", s.limits.max_tilt_deg, 1.0, 180.0);
    l.finish();
  }
  if (f.has("perception")) s.perception = parsePerception(f);
  if (f.has("supervisor")) {
    YamlFields v(path, f.node("supervisor"), "supervisor");
    SupervisorConfig& c = s.supervisor;
    c.camera_timeout_s = v.number("camera_timeout_s", c.camera_timeout_s, 0.0, 3600.0);
    c.map_timeout_s = v.number("map_timeout_s", c.map_timeout_s, 0.0, 3600.0);
    c.perception_timeout_s = v.number("perception_timeout_s", c.perception_timeout_s, 0.0, 3600.0);
    c.policy_timeout_s = v.number("policy_timeout_s", c.policy_timeout_s, 0.0, 3600.0);
    c.nonconverged_limit = static_cast<int>(v.number("nonconverged_limit", c.nonconverged_limit, 1, 1000));
    c.perception_lost_s = v.number("perception_lost_s", c.perception_lost_s, 0.0, 3600.0);
    c.fallback_limit_s = v.number("fallback_limit_s", c.fallback_limit_s, 0.0, 3600.0);
    c.recover_after_s = v.number("recover_after_s", c.recover_after_s, 0.0, 3600.0);
    c.frozen_speed = v.number("frozen_speed", c.frozen_speed, 0.0, 10.0);
    c.contact_speed = v.number("contact_speed", c.contact_speed, 0.0, 10.0);
    c.slip_speed = v.number("slip_speed", c.slip_speed, 0.0, 10.0);
    c.slip_friction_scale = v.number("slip_friction_scale", c.slip_friction_scale, 0.05, 1.0);
    c.slip_hold_s = v.number("slip_hold_s", c.slip_hold_s, 0.0, 3600.0);
    c.camera_degraded_speed = v.number("camera_degraded_speed", c.camera_degraded_speed, 0.0, 10.0);
    c.encoder_frozen_samples = static_cast<int>(v.number("encoder_frozen_samples", c.encoder_frozen_samples, 2, 100000));
    c.encoder_frozen_torque_nm = v.number("encoder_frozen_torque_nm", c.encoder_frozen_torque_nm, 0.0, 1e4);
    c.encoder_frozen_speed = v.number("encoder_frozen_speed", c.encoder_frozen_speed, 0.0, 10.0);
    c.actuator_fault_samples = static_cast<int>(v.number("actuator_fault_samples", c.actuator_fault_samples, 1, 100000));
    c.actuator_residual_nm = v.number("actuator_residual_nm", c.actuator_residual_nm, 0.0, 1e4);
    c.actuator_residual_share = v.number("actuator_residual_share", c.actuator_residual_share, 0.0, 1.0);
    c.actuator_fault_speed = v.number("actuator_fault_speed", c.actuator_fault_speed, 0.0, 10.0);
    c.actuator_clear_s = v.number("actuator_clear_s", c.actuator_clear_s, 0.0, 3600.0);
    c.compute_window = static_cast<int>(v.number("compute_window", c.compute_window, 1, 31));
    c.compute_slow_outputs = static_cast<int>(v.number("compute_slow_outputs", c.compute_slow_outputs, 1, c.compute_window));
    c.compute_slow_speed = v.number("compute_slow_speed", c.compute_slow_speed, 0.0, 10.0);
    c.payload_window_s = v.number("payload_window_s", c.payload_window_s, 0.01, 10.0);
    c.payload_kg = v.number("payload_kg", c.payload_kg, 0.0, 1e4);
    c.payload_speed = v.number("payload_speed", c.payload_speed, 0.0, 10.0);
    c.inconsistent_speed = v.number("inconsistent_speed", c.inconsistent_speed, 0.0, 10.0);
    c.depth_noisy_factor = v.number("depth_noisy_factor", c.depth_noisy_factor, 1.0, 1e3);
    c.depth_smooth_factor = v.number("depth_smooth_factor", c.depth_smooth_factor, 0.0, 1.0);
    c.depth_holes_share = v.number("depth_holes_share", c.depth_holes_share, 0.0, 1.0);
    c.depth_window = static_cast<int>(v.number("depth_window", c.depth_window, 1, 31));
    c.depth_bad_images = static_cast<int>(v.number("depth_bad_images", c.depth_bad_images, 1, c.depth_window));
    c.depth_degraded_speed = v.number("depth_degraded_speed", c.depth_degraded_speed, 0.0, 10.0);
    c.map_jump_m = v.number("map_jump_m", c.map_jump_m, 0.0, 100.0);
    c.map_jump_deg = v.number("map_jump_deg", c.map_jump_deg, 0.0, 180.0);
    c.map_jump_hold_s = v.number("map_jump_hold_s", c.map_jump_hold_s, 0.0, 3600.0);
    c.map_jump_speed = v.number("map_jump_speed", c.map_jump_speed, 0.0, 10.0);
    c.push_force_n = v.number("push_force_n", c.push_force_n, 0.0, 1e5);
    c.push_tau_s = v.number("push_tau_s", c.push_tau_s, 1e-3, 10.0);
    c.push_speed = v.number("push_speed", c.push_speed, 0.0, 10.0);
    c.blind_speed = v.number("blind_speed", c.blind_speed, 0.0, 10.0);
    c.fallback_speed = v.number("fallback_speed", c.fallback_speed, 0.0, 10.0);
    c.speed_ramp = v.number("speed_ramp", c.speed_ramp, 1e-3, 100.0);
    c.weight_ramp = v.number("weight_ramp", c.weight_ramp, 1e-3, 1000.0);
    c.stand_after_s = v.number("stand_after_s", c.stand_after_s, 0.0, 3600.0);
    c.blind_relief_m = v.number("blind_relief_m", c.blind_relief_m, 0.0, 10.0);
    c.relief_ahead_m = v.number("relief_ahead_m", c.relief_ahead_m, 0.0, 20.0);
    c.relief_behind_m = v.number("relief_behind_m", c.relief_behind_m, 0.0, 20.0);
    c.relief_side_m = v.number("relief_side_m", c.relief_side_m, 0.0, 20.0);
    v.finish();
  }
  if (f.has("faults")) s.faults = parseFaults(f, s.perception);
  for (const FaultSpec& fs : s.faults)
    if (fs.type == "map_frame_jump") s.localization_rate_hz = 10.0;
  const bool gt_state = s.controller.type == "mpc" && s.controller.state_source == "ground_truth";
  if (gt_state) s.ground_truth_rate_hz = s.timing.estimator.rate_hz;
  if (f.has("recording")) {
    YamlFields r(path, f.node("recording"), "recording");
    s.ground_truth_rate_hz = r.number("ground_truth_rate_hz", s.ground_truth_rate_hz, 1.0, s.timing.physics.rate_hz);
    if (gt_state && s.ground_truth_rate_hz < s.timing.estimator.rate_hz)
      r.fail(r.node("ground_truth_rate_hz"), "recording.ground_truth_rate_hz",
             "controller.state_source ground_truth needs at least the estimator's rate (" +
                 std::to_string(static_cast<int>(s.timing.estimator.rate_hz)) + " Hz)");
    r.finish();
  }
  checkRate("recording.ground_truth", s.ground_truth_rate_hz);
  if (f.has("criteria")) {
    const YAML::Node cs = f.node("criteria");
    if (!cs.IsSequence()) f.fail(cs, "criteria", "expected a list of criteria ({type: ..., ...})");
    std::set<std::string> names;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const std::string key = "criteria[" + std::to_string(i) + "]";
      s.criteria.push_back(parseCriterion(path, cs[i], key, s));
      if (!names.insert(s.criteria.back().name).second)
        throw ScenarioError(path, lineOf(cs[i]), key + ".name", "duplicate criterion name '" + s.criteria.back().name + "'");
    }
  }
  // Every run is judged on not falling; a scenario without criteria only on that.
  bool has_no_fall = false;
  for (const CriterionSpec& c : s.criteria) has_no_fall = has_no_fall || c.type == "no_fall";
  if (!has_no_fall) {
    CriterionSpec c;
    c.type = c.name = "no_fall";
    s.criteria.insert(s.criteria.begin(), c);
  }
  if (f.has("variations")) {
    const YAML::Node vs = f.node("variations");
    if (!vs.IsSequence()) f.fail(vs, "variations", "expected a list of {key, uniform: [lo, hi]} or {key, choice: [...]}");
    for (std::size_t i = 0; i < vs.size(); ++i) s.variation_specs.push_back(parseVariation(path, vs[i], "variations[" + std::to_string(i) + "]"));
  }
  f.finish();
  return s;
}

// The node at `steps` below `root`, created (as mappings) where missing; an
// index must name an existing element.
YAML::Node nodeAt(YAML::Node root, const std::vector<KeyStep>& steps, const std::string& key, const std::string& file, int line) {
  YAML::Node n;
  n.reset(root);
  std::string at;
  for (const KeyStep& st : steps) {
    if (st.index < 0) {
      if (n.IsDefined() && !n.IsNull() && !n.IsMap())
        throw ScenarioError(file, line, key, "'" + (at.empty() ? std::string("the document") : at) + "' is not a mapping");
      YAML::Node next = n[st.name];
      n.reset(next);
      at += (at.empty() ? "" : ".") + st.name;
    } else {
      if (!n.IsSequence() || static_cast<std::size_t>(st.index) >= n.size())
        throw ScenarioError(file, line, key,
                            "'" + at + "' has no element [" + std::to_string(st.index) + "]" +
                                (n.IsSequence() ? " (it has " + std::to_string(n.size()) + ")" : " (not a list)"));
      YAML::Node next = n[static_cast<std::size_t>(st.index)];
      n.reset(next);
      at += "[" + std::to_string(st.index) + "]";
    }
  }
  return n;
}

std::string joinKeyPath(const std::vector<KeyStep>& steps) {
  std::string k;
  for (const KeyStep& st : steps) {
    if (st.index >= 0) {
      k += "[" + std::to_string(st.index) + "]";
      continue;
    }
    if (!k.empty()) k += '.';
    k += st.name;
  }
  return k;
}

YAML::Node loadYaml(const std::string& file, int line, const std::string& key, const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(file, line, key, "YAML syntax error in '" + text + "': " + e.msg);
  }
}

YAML::Node unmarked(const YAML::Node& n) {
  if (n.IsMap()) {
    YAML::Node m(YAML::NodeType::Map);
    for (auto it = n.begin(); it != n.end(); ++it) m[it->first.Scalar()] = unmarked(it->second);
    return m;
  }
  if (n.IsSequence()) {
    YAML::Node q(YAML::NodeType::Sequence);
    for (std::size_t i = 0; i < n.size(); ++i) q.push_back(unmarked(n[i]));
    return q;
  }
  if (n.IsScalar()) return YAML::Node(n.Scalar());
  return YAML::Node();
}

void applyOverride(const std::string& path, YAML::Node& root, const ScenarioOverride& o) {
  const std::vector<KeyStep> steps = splitKeyPath(o.key);
  const std::string file = o.origin_file.empty() ? path : o.origin_file;
  if (steps.empty()) throw ScenarioError(file, o.origin_line, o.key, "malformed key (expected a.b[1].c)");
  // One variation may be replaced (falsify pins it: {key, choice: [value]}); the list, the seed and the name not.
  const bool one_variation = steps.front().name == "variations" && steps.size() == 2 && steps[1].index >= 0 && !o.append;
  if ((steps.front().name == "variations" && !one_variation) || steps.front().name == "seed" || steps.front().name == "name")
    throw ScenarioError(file, o.origin_line, o.key, "'" + steps.front().name + "' cannot be overridden" +
                                                       (steps.front().name == "variations" ? " (one entry can: variations[i]={key: K, choice: [V]})" : ""));
  // Rebuilt without line marks: errors inside it are then the override's.
  const YAML::Node value = unmarked(loadYaml(file, o.origin_line, o.key, o.value));
  YAML::Node target = nodeAt(root, steps, o.key, file, o.origin_line);
  if (!o.append) {
    target = value;
    return;
  }
  if (!value.IsSequence()) throw ScenarioError(file, o.origin_line, o.key, "expected a list to append");
  if (target.IsDefined() && !target.IsNull() && !target.IsSequence())
    throw ScenarioError(file, o.origin_line, o.key, "is not a list");
  if (!target.IsSequence()) target = YAML::Node(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < value.size(); ++i) target.push_back(value[i]);
}

// Errors inside a node an override or a variation wrote (it has no line in
// the scenario file) are reported where that value came from.
bool writtenBy(const ScenarioError& e, const std::string& key) {
  return e.line == 0 && (e.key == key || e.key.rfind(key + ".", 0) == 0 || e.key.rfind(key + "[", 0) == 0);
}

// --- fault fields drawn per run (VariationSpec::in_fault_plan) --------------

bool isDistribution(const YAML::Node& n) {
  if (!n.IsMap() || n.size() != 1) return false;
  const std::string k = n.begin()->first.Scalar();
  return k == "uniform" || k == "log_uniform" || k == "choice";
}

// Where a node of the document was written: its line in the scenario or, for
// a node an override wrote (it has no line), the override's file and line.
std::pair<std::string, int> originOf(const std::string& path, const YAML::Node& n, const std::string& key,
                                     const std::vector<ScenarioOverride>& overrides) {
  if (lineOf(n) > 0) return {path, lineOf(n)};
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
    const std::string k = joinKeyPath(splitKeyPath(it->key));
    if (key == k || key.rfind(k + ".", 0) == 0 || key.rfind(k + "[", 0) == 0)
      return {it->origin_file.empty() ? path : it->origin_file, it->origin_line};
  }
  return {path, 0};
}

// Runs `read` and gives its errors the origin's line (a node an override wrote has none).
template <class F>
void atOrigin(const std::string& file, int line, F read) {
  try {
    read();
  } catch (const ScenarioError& e) {
    if (e.line != 0) throw;
    throw ScenarioError(file, line, e.key, e.problem);
  }
}

// Every distribution written in the fault plan, in document order. Only a
// fault's start (or the overlap of a start written {overlap, with}), duration,
// target (a choice) and parameters (a number, or one element of a list) can
// take one.
std::vector<VariationSpec> faultDistributions(const std::string& path, const YAML::Node& root,
                                              const std::vector<ScenarioOverride>& overrides) {
  std::vector<VariationSpec> out;
  const YAML::Node faults = root.IsMap() ? root["faults"] : YAML::Node();
  if (!faults || !faults.IsSequence()) return out;
  const auto add = [&](const YAML::Node& n, const std::string& key, bool numeric) {
    const auto origin = originOf(path, n, key, overrides);  // not a structured binding: clang 14 cannot capture one
    const std::string file = origin.first;
    const int line = origin.second;
    VariationSpec v;
    v.key = key;
    v.in_fault_plan = true;
    v.origin_file = file;
    v.line = line;
    atOrigin(file, line, [&] {
      YamlFields f(file, n, key);
      parseDistribution(f, n, key, v);
      f.finish();
    });
    if (!numeric && v.uniform) throw ScenarioError(file, line, key, "a target is drawn with choice: [...], not from a range");
    out.push_back(std::move(v));
  };
  const auto notDrawn = [&](const YAML::Node& n, const std::string& key) {
    const auto origin = originOf(path, n, key, overrides);
    const std::string file = origin.first;
    const int line = origin.second;
    throw ScenarioError(file, line, key, "cannot be drawn (a fault's start, duration, target and parameters can)");
  };
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const YAML::Node fault = faults[i];
    if (!fault.IsMap()) continue;  // parseFaults names it
    for (auto it = fault.begin(); it != fault.end(); ++it) {
      const std::string name = it->first.Scalar();
      const YAML::Node value = it->second;
      const std::string key = "faults[" + std::to_string(i) + "]." + name;
      if (name == "start" && value.IsMap() && value["overlap"]) {
        if (isDistribution(value["overlap"])) add(value["overlap"], key + ".overlap", true);
      } else if ((name == "parameters" || name == "repeat") && value.IsMap()) {
        for (auto p = value.begin(); p != value.end(); ++p) {
          const std::string pk = key + "." + p->first.Scalar();
          if (isDistribution(p->second)) {
            if (name == "repeat") notDrawn(p->second, pk);
            add(p->second, pk, true);
          } else if (p->second.IsSequence() && name == "parameters") {
            for (std::size_t j = 0; j < p->second.size(); ++j)
              if (isDistribution(p->second[j])) add(p->second[j], pk + "[" + std::to_string(j) + "]", true);
          }
        }
      } else if (isDistribution(value)) {
        if (name != "start" && name != "duration" && name != "target") notDrawn(value, key);
        add(value, key, name != "target");
      }
    }
  }
  return out;
}

// A start written {overlap: F, with: J} begins while the earlier fault J (an
// index, or counted back: -1 the fault before) is in force, with F of J's window still ahead: start = start_J + (1 - F)·duration_J
// (F = 1: together; F = 0: as J ends). Written into `doc` once every drawn
// value is; returns the starts it wrote.
std::vector<DrawnVariation> resolveOverlaps(const std::string& path, const YAML::Node& doc,
                                            const std::vector<ScenarioOverride>& overrides) {
  std::vector<DrawnVariation> out;
  const YAML::Node faults = doc.IsMap() ? doc["faults"] : YAML::Node();
  if (!faults || !faults.IsSequence()) return out;
  for (std::size_t i = 0; i < faults.size(); ++i) {
    YAML::Node fault = faults[i];
    const YAML::Node start = fault.IsMap() ? static_cast<const YAML::Node&>(fault)["start"] : YAML::Node();
    if (!start || !start.IsMap() || !start["overlap"]) continue;
    const std::string key = "faults[" + std::to_string(i) + "].start";
    const auto origin = originOf(path, start, key, overrides);
    const std::string file = origin.first;
    const int line = origin.second;
    atOrigin(file, line, [&] {
      YamlFields f(file, start, key);
      const double overlap = f.requiredNumber("overlap", 0.0, 1.0);
      if (i == 0) f.fail(start, key + ".with", "the first fault has no earlier fault to overlap");
      // An index, or counted back from this fault (-1: the one before).
      const double with = f.requiredNumber("with", -static_cast<double>(i), static_cast<double>(i - 1));
      f.finish();
      if (with != std::floor(with)) f.fail(start, key + ".with", "expected the index of an earlier fault");
      const std::size_t j = with < 0 ? i - static_cast<std::size_t>(-with) : static_cast<std::size_t>(with);
      const YAML::Node other = faults[j];
      double other_start = 0.0, other_duration = 0.0;
      if (!other.IsMap() || !other["start"] || !YAML::convert<double>::decode(other["start"], other_start) ||
          !other["duration"] || !YAML::convert<double>::decode(other["duration"], other_duration))
        f.fail(start, key + ".with", "faults[" + std::to_string(j) + "] needs a start and a duration");
      DrawnVariation d{key, shortestText(other_start + (1.0 - overlap) * other_duration), true};
      fault["start"] = YAML::Node(d.value);
      out.push_back(d);
    });
  }
  return out;
}

}  // namespace

const std::vector<CriterionType> kCriterionTypes = {
    {"no_fall", {}, false},
    {"goal", {"x_min", "x_max", "y_min", "y_max", "polygon", "max_time"}, false},
    {"no_trunk_contact", {"max_count"}, false},
    {"max_base_height_error", {"limit", "from", "until", "settle", "average"}, true},
    {"max_velocity_rms_error", {"limit", "from", "until", "settle"}, true},
    {"max_velocity_error", {"limit", "from", "until", "settle", "average"}, true},
    {"max_yaw_rate_error", {"limit", "from", "until", "settle", "average"}, true},
    {"max_relative_tracking_error", {"limit", "from", "until", "settle", "average"}, true},
};

namespace {

void canonical(const YAML::Node& n, std::string& out) {
  if (n.IsMap()) {
    std::map<std::string, YAML::Node> sorted;
    for (auto it = n.begin(); it != n.end(); ++it) sorted.emplace(it->first.Scalar(), it->second);
    out += "{";
    for (const auto& [k, v] : sorted) {
      out += k + ":";
      canonical(v, out);
      out += ",";
    }
    out += "}";
  } else if (n.IsSequence()) {
    out += "[";
    for (std::size_t i = 0; i < n.size(); ++i) {
      canonical(n[i], out);
      out += ",";
    }
    out += "]";
  } else if (n.IsScalar()) {
    out += std::to_string(n.Scalar().size()) + "'" + n.Scalar();
  } else {
    out += "~";
  }
}

}  // namespace

std::string behaviourOfScenario(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return text;
  }
  if (!root.IsMap()) return text;
  root.remove("criteria");
  root.remove("description");
  std::string out;
  canonical(root, out);
  return out;
}

std::vector<KeyStep> splitKeyPath(const std::string& key) {
  std::vector<KeyStep> out;
  std::size_t i = 0;
  const auto ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  while (i < key.size()) {
    if (key[i] == '[') {
      const std::size_t close = key.find(']', i);
      if (close == std::string::npos || close == i + 1 || out.empty()) return {};
      const std::string digits = key.substr(i + 1, close - i - 1);
      if (digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos) return {};
      out.push_back({"", std::stoi(digits)});
      i = close + 1;
    } else {
      if (key[i] == '.') {
        if (out.empty()) return {};
        ++i;
      }
      const std::size_t start = i;
      while (i < key.size() && ident(key[i])) ++i;
      if (i == start) return {};
      out.push_back({key.substr(start, i - start), -1});
    }
  }
  return out;
}

Scenario loadScenario(const std::string& path, const LoadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, 0, "", "cannot open scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseScenario(path, ss.str(), options);
}

Scenario parseScenario(const std::string& path, const std::string& text, const LoadOptions& options) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    // The usual cause in a {...} mapping: an unquoted key path with [i].
    const bool flow = e.msg.find("flow") != std::string::npos;
    throw ScenarioError(path, e.mark.line + 1, "", "YAML syntax error: " + e.msg +
                                                       (flow ? " (inside {...} or [...], quote values with [ ] , { }: key: 'a[1].b')" : ""));
  }
  if (!root || root.IsNull()) throw ScenarioError(path, 0, "", "empty scenario file");
  if (!root.IsMap()) throw ScenarioError(path, lineOf(root), "", "expected a mapping");
  for (const ScenarioOverride& o : options.overrides) applyOverride(path, root, o);
  const std::vector<VariationSpec> fault_draws = faultDistributions(path, root, options.overrides);
  // A copy of the document that keeps the file's line numbers (YAML::Clone
  // drops them) with values[k], where given, written at specs[k].key and the
  // overlapping starts resolved (into `starts`).
  using Values = std::vector<std::optional<std::string>>;
  const auto document = [&](const std::vector<VariationSpec>& specs, const Values& values,
                            std::vector<DrawnVariation>* starts = nullptr) {
    YAML::Node doc = YAML::Load(text);
    for (const ScenarioOverride& o : options.overrides) applyOverride(path, doc, o);
    for (std::size_t k = 0; k < specs.size(); ++k)
      if (values[k])
        nodeAt(doc, splitKeyPath(specs[k].key), specs[k].in_fault_plan ? specs[k].key : "variations[" + std::to_string(k) + "].key",
               specs[k].origin_file.empty() ? path : specs[k].origin_file, specs[k].line) = YAML::Node(*values[k]);
    std::vector<DrawnVariation> resolved = resolveOverlaps(path, doc, options.overrides);
    if (starts) *starts = std::move(resolved);
    return doc;
  };
  // A drawn fault field's error, named where the distribution was written.
  const auto drawError = [&](const VariationSpec& v, const std::string& value, const ScenarioError& e) {
    const std::string range = v.uniform ? std::string(v.log_uniform ? "log_uniform" : "uniform") + ": [" +
                                              shortestText(v.lo) + ", " + shortestText(v.hi) + "]"
                                        : "choice";
    return ScenarioError(v.origin_file.empty() ? path : v.origin_file, v.line, v.key,
                         "value " + value + " of {" + range + "}: " + (e.key == v.key ? "" : e.key + ": ") + e.problem);
  };
  const auto firstValue = [](const VariationSpec& v) { return v.uniform ? shortestText(v.lo) : v.choice.front(); };
  // Errors in a value a distribution or an override wrote (it has no line in
  // the scenario file) are reported where that value came from.
  const auto parse = [&](const YAML::Node& doc) {
    try {
      return parseDocument(path, doc, options);
    } catch (const ScenarioError& e) {
      for (const VariationSpec& v : fault_draws)
        if (writtenBy(e, v.key)) throw drawError(v, firstValue(v), e);
      for (auto it = options.overrides.rbegin(); it != options.overrides.rend(); ++it)
        if (writtenBy(e, joinKeyPath(splitKeyPath(it->key))))
          throw ScenarioError(it->origin_file.empty() ? path : it->origin_file, it->origin_line, e.key,
                              e.problem + " (set by " +
                                  (it->append ? "appending " : "") + it->key + "=" + it->value + ")");
      throw;
    }
  };
  Values placeholders;
  for (const VariationSpec& v : fault_draws) placeholders.push_back(firstValue(v));
  Scenario s = parse(document(fault_draws, placeholders));
  if (options.seed) s.seed = *options.seed;
  // The `variations:` list, then the fault plan's distributions.
  std::vector<VariationSpec> specs = s.variation_specs;
  specs.insert(specs.end(), fault_draws.begin(), fault_draws.end());
  if (!specs.empty()) {
    const std::vector<VariationSpec> own = s.variation_specs;
    Values base(own.size());
    base.insert(base.end(), placeholders.begin(), placeholders.end());
    // Every value a distribution can take must give a valid scenario (not only
    // the one this seed draws), so a bad range fails on every seed.
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const VariationSpec& v = specs[i];
      const std::vector<std::string> values = v.uniform ? std::vector<std::string>{shortestText(v.lo), shortestText(v.hi)} : v.choice;
      for (const std::string& value : values) {
        Values with = base;
        with[i] = value;
        try {
          parseDocument(path, document(specs, with), options);
        } catch (const ScenarioError& e) {
          if (v.in_fault_plan) throw drawError(v, value, e);
          if (!writtenBy(e, joinKeyPath(splitKeyPath(v.key)))) throw;
          throw ScenarioError(path, v.line, "variations[" + std::to_string(i) + "].key", v.key + " = " + value + ": " + e.problem);
        }
      }
    }
    Rng rng(deriveSeed(s.seed, "variations"));
    Values drawn_values;
    std::vector<DrawnVariation> drawn;
    for (const VariationSpec& v : specs) {
      DrawnVariation d;
      d.key = v.key;
      const double u = rng.uniform();  // one draw per distribution, in order
      if (v.log_uniform) {
        d.value = shortestText(v.lo == v.hi ? v.lo : std::exp(std::log(v.lo) + (std::log(v.hi) - std::log(v.lo)) * u));
        d.numeric = true;
      } else if (v.uniform) {
        d.value = shortestText(v.lo + (v.hi - v.lo) * u);
        d.numeric = true;
      } else {
        d.value = v.choice[std::min(v.choice.size() - 1, static_cast<std::size_t>(u * static_cast<double>(v.choice.size())))];
        double ignored = 0.0;
        d.numeric = YAML::convert<double>::decode(YAML::Node(d.value), ignored);
      }
      drawn_values.push_back(d.value);
      drawn.push_back(d);
    }
    std::vector<DrawnVariation> starts;
    const YAML::Node varied = document(specs, drawn_values, &starts);
    const std::uint64_t seed = s.seed;
    try {
      s = parseDocument(path, varied, options);
    } catch (const ScenarioError& e) {
      // Each value alone is valid; these together are not (a drawn duration
      // against a repeat, say): the message names them all.
      std::string all;
      for (const DrawnVariation& d : drawn) all += (all.empty() ? "" : ", ") + d.key + " = " + d.value;
      throw ScenarioError(e.file, e.line, e.key, e.problem + " (with the values seed " + std::to_string(seed) + " draws: " + all + ")");
    }
    drawn.insert(drawn.end(), starts.begin(), starts.end());
    s.seed = seed;
    s.variation_specs = own;
    s.fault_draws = fault_draws;
    s.variations = drawn;
  }
  if (options.overrides.empty()) {
    s.text = text;
  } else {
    YAML::Emitter e;
    e << root;
    s.text = "# " + path + " with overrides (terrace run --set/--fault, or a campaign case)\n" + e.c_str() + "\n";
  }
  return s;
}

}  // namespace terrace
