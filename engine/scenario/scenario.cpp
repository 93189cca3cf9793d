#include "engine/scenario/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace terrace {

ScenarioError::ScenarioError(const std::string& f, int l, const std::string& k, const std::string& what)
    : std::runtime_error(f + (l > 0 ? ":" + std::to_string(l) : "") + (k.empty() ? "" : ": " + k) + ": " + what),
      file(f),
      key(k),
      line(l) {}

namespace {

int lineOf(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

// Strict reader for one YAML mapping: typed fields with ranges, and every key
// not asked for is an error.
class Fields {
 public:
  Fields(const std::string& file, const YAML::Node& node, std::string path)
      : file_(file), node_(node), path_(std::move(path)) {
    if (!node_.IsMap()) fail(node_, path_, "expected a mapping");
    // YAML says keys are unique; yaml-cpp keeps the first silently. Reject repeats.
    std::set<std::string> seen;
    for (auto it = node_.begin(); it != node_.end(); ++it)
      if (!seen.insert(it->first.Scalar()).second) fail(it->first, keyPath(it->first.Scalar()), "duplicate key");
  }

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& what) const {
    throw ScenarioError(file_, lineOf(n), key, what);
  }

  std::string keyPath(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

  bool has(const std::string& k) {
    used_.insert(k);
    return static_cast<bool>(node_[k]);
  }

  YAML::Node node(const std::string& k) {
    used_.insert(k);
    return node_[k];
  }

  double number(const std::string& k, double def, double lo, double hi) {
    if (!has(k)) return def;
    return toNumber(node_[k], keyPath(k), lo, hi);
  }
  double requiredNumber(const std::string& k, double lo, double hi) {
    if (!has(k)) fail(node_, keyPath(k), "required key is missing");
    return toNumber(node_[k], keyPath(k), lo, hi);
  }
  std::string text(const std::string& k, const std::string& def) {
    if (!has(k)) return def;
    const YAML::Node n = node_[k];
    if (!n.IsScalar()) fail(n, keyPath(k), "expected a string");
    return n.Scalar();
  }
  std::string requiredText(const std::string& k) {
    if (!has(k)) fail(node_, keyPath(k), "required key is missing");
    return text(k, "");
  }
  template <std::size_t N>
  std::array<double, N> vec(const std::string& k, const std::array<double, N>& def, double lo, double hi) {
    if (!has(k)) return def;
    const YAML::Node n = node_[k];
    if (!n.IsSequence() || n.size() != N) fail(n, keyPath(k), "expected a list of " + std::to_string(N) + " numbers");
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = toNumber(n[i], keyPath(k) + "[" + std::to_string(i) + "]", lo, hi);
    return out;
  }

  double toNumber(const YAML::Node& n, const std::string& key, double lo, double hi) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(n, key, "expected a number, found '" + (n.IsScalar() ? n.Scalar() : std::string("a non-scalar")) + "'");
    if (v < lo || v > hi) {
      std::ostringstream os;
      os << "value " << v << " out of range [" << lo << ", " << hi << "]";
      fail(n, key, os.str());
    }
    return v;
  }

  // Call after reading every field.
  void finish() const {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (!used_.count(k)) fail(it->first, keyPath(k), "unknown key");
    }
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> used_;
};

TerrainFeature parseFeature(const std::string& file, const YAML::Node& n, const std::string& path) {
  Fields f(file, n, path);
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

TaskTiming parseTiming(Fields& parent, const std::string& key, TaskTiming def, double max_rate) {
  if (!parent.has(key)) return def;
  Fields f(parent.file(), parent.node(key), parent.keyPath(key));
  TaskTiming t;
  t.rate_hz = f.number("rate_hz", def.rate_hz, 1.0, max_rate);
  t.latency_ms = f.number("latency_ms", def.latency_ms, 0.0, 1000.0);
  f.finish();
  return t;
}

CameraSpec parseCamera(const std::string& file, const YAML::Node& n, const std::string& path) {
  Fields f(file, n, path);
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

PerceptionSpec parsePerception(Fields& parent) {
  const std::string& file = parent.file();
  Fields f(file, parent.node("perception"), "perception");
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
  f.finish();
  return p;
}

}  // namespace

Scenario loadScenario(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, 0, "", "cannot open scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseScenario(path, ss.str());
}

Scenario parseScenario(const std::string& path, const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) throw ScenarioError(path, 0, "", "empty scenario file");
  Scenario s;
  s.path = path;
  s.text = text;
  Fields f(path, root, "");
  s.name = f.requiredText("name");
  s.description = f.text("description", "");
  s.robot_ref = f.requiredText("robot");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  s.robot = (dir / s.robot_ref).lexically_normal().string();
  s.duration = fromSeconds(f.requiredNumber("duration", 0.001, 3600.0));
  s.seed = static_cast<std::uint64_t>(f.number("seed", 0, 0, 9007199254740992.0));

  if (f.has("terrain")) {
    Fields t(path, f.node("terrain"), "terrain");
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
    Fields t(path, f.node("initial"), "initial");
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
      Fields c(path, cs[i], key);
      CommandPoint p;
      p.t = fromSeconds(c.requiredNumber("t", 0.0, 3600.0));
      p.base_height = c.number("base_height", p.base_height, 0.2, 0.7);
      p.vx = c.number("vx", p.vx, -10.0, 10.0);
      p.vy = c.number("vy", p.vy, -10.0, 10.0);
      p.yaw_rate = c.number("yaw_rate", p.yaw_rate, -10.0, 10.0);
      c.finish();
      if (!s.commands.empty() && p.t <= s.commands.back().t)
        c.fail(cs[i], key + ".t", "command times must increase");
      s.commands.push_back(p);
    }
  }
  if (s.commands.empty()) s.commands.push_back(CommandPoint{});

  if (f.has("controller")) {
    Fields c(path, f.node("controller"), "controller");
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
    s.controller.state_source = c.text("state_source", s.controller.state_source);
    if (s.controller.state_source != "estimate" && s.controller.state_source != "ground_truth")
      c.fail(c.node("state_source"), "controller.state_source",
             "expected estimate or ground_truth, found '" + s.controller.state_source + "'");
    c.finish();
  }

  if (f.has("timing")) {
    Fields t(path, f.node("timing"), "timing");
    s.timing.physics = parseTiming(t, "physics", s.timing.physics, 20000.0);
    s.timing.sensors = parseTiming(t, "sensors", s.timing.sensors, 20000.0);
    s.timing.controller = parseTiming(t, "controller", s.timing.controller, 20000.0);
    s.timing.commands = parseTiming(t, "commands", s.timing.commands, 20000.0);
    s.timing.estimator = parseTiming(t, "estimator", s.timing.estimator, 20000.0);
    s.timing.mpc = parseTiming(t, "mpc", s.timing.mpc, 20000.0);
    s.timing.cameras = parseTiming(t, "cameras", s.timing.cameras, 20000.0);
    s.timing.perception = parseTiming(t, "perception", s.timing.perception, 20000.0);
    t.finish();
  }
  // Integer periods in nanoseconds, and every rate an integer divisor of physics.
  const auto checkRate = [&](const char* key, const TaskTiming& tt) {
    const double period = 1e9 / tt.rate_hz;
    if (std::fabs(period - std::round(period)) > 1e-6)
      throw ScenarioError(path, lineOf(root), std::string("timing.") + key + ".rate_hz", "period must be a whole number of nanoseconds");
  };
  checkRate("physics", s.timing.physics);
  checkRate("sensors", s.timing.sensors);
  checkRate("controller", s.timing.controller);
  checkRate("commands", s.timing.commands);
  checkRate("estimator", s.timing.estimator);
  checkRate("mpc", s.timing.mpc);
  checkRate("cameras", s.timing.cameras);
  checkRate("perception", s.timing.perception);

  if (f.has("noise")) {
    Fields n(path, f.node("noise"), "noise");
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

  if (f.has("faults")) {
    const YAML::Node fs = f.node("faults");
    if (!fs.IsSequence()) f.fail(fs, "faults", "expected a list");
    for (std::size_t i = 0; i < fs.size(); ++i) {
      const std::string key = "faults[" + std::to_string(i) + "]";
      Fields c(path, fs[i], key);
      FaultSpec spec;
      spec.line = lineOf(fs[i]);
      spec.type = c.requiredText("type");
      if (spec.type != "push") c.fail(c.node("type"), key + ".type", "unknown fault type '" + spec.type + "' (push)");
      spec.target = c.text("target", "base");
      if (spec.target != "base") c.fail(c.node("target"), key + ".target", "push acts on 'base' only");
      spec.start = fromSeconds(c.requiredNumber("start", 0.0, 3600.0));
      spec.duration = fromSeconds(c.requiredNumber("duration", 0.0, 3600.0));
      if (c.has("parameters")) {
        Fields p(path, c.node("parameters"), key + ".parameters");
        spec.force = p.vec<3>("force", spec.force, -10000, 10000);
        p.finish();
      }
      c.finish();
      s.faults.push_back(spec);
    }
  }

  if (f.has("limits")) {
    Fields l(path, f.node("limits"), "limits");
    s.limits.min_base_height = l.number("min_base_height", s.limits.min_base_height, 0.0, 2.0);
    s.limits.max_tilt_deg = l.number("max_tilt_deg", s.limits.max_tilt_deg, 1.0, 180.0);
    l.finish();
  }
  if (f.has("perception")) s.perception = parsePerception(f);
  const bool gt_state = s.controller.type == "mpc" && s.controller.state_source == "ground_truth";
  if (gt_state) s.ground_truth_rate_hz = s.timing.estimator.rate_hz;
  if (f.has("recording")) {
    Fields r(path, f.node("recording"), "recording");
    s.ground_truth_rate_hz = r.number("ground_truth_rate_hz", s.ground_truth_rate_hz, 1.0, s.timing.physics.rate_hz);
    if (gt_state && s.ground_truth_rate_hz < s.timing.estimator.rate_hz)
      r.fail(r.node("ground_truth_rate_hz"), "recording.ground_truth_rate_hz",
             "controller.state_source ground_truth needs at least the estimator's rate (" +
                 std::to_string(static_cast<int>(s.timing.estimator.rate_hz)) + " Hz)");
    r.finish();
  }
  checkRate("recording.ground_truth", TaskTiming{s.ground_truth_rate_hz, 0});
  f.finish();
  return s;
}

}  // namespace terrace
