#include "report/log_report.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "check/requirements.hpp"
#include "engine/camera/colour_view.hpp"
#include "engine/camera/terrain_mesh.hpp"
#include "engine/msgs/foxglove/Grid.pb.h"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/robot/kinematics.hpp"
#include "engine/scenario/scenario.hpp"
#include "engine/sim/terrain.hpp"
#include "engine/supervisor/vocabulary.hpp"
#include "logs/grid_layer.hpp"
#include "logs/log_file.hpp"
#include "logs/log_scenario.hpp"
#include "logs/signature.hpp"
#include "report/page.hpp"
#include "report/png.hpp"
#include "report/svg.hpp"
#include "run/json.hpp"

namespace terrace {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;


double sec(Time t) { return toSeconds(t); }

// One colour per supervisor state, mildest to most severe (engine/supervisor/vocabulary.hpp's order).
const char* stateColour(const std::string& s) {
  static constexpr std::array<const char*, kDegradedNames.size()> kColour = {"#3a9d5d", "#9bbf3a", "#e0b02a",
                                                                            "#e07b2a", "#c2452d", "#7a1f1f"};
  for (std::size_t i = 0; i < kDegradedNames.size(); ++i)
    if (s == kDegradedNames[i]) return kColour[i];
  return "#888";
}

const char* kLegColour[kNumLegs] = {"#e6194b", "#3c78d8", "#2e9e44", "#f58231"};

std::string verdictCell(bool pass) { return pass ? "<td class='pass'>pass</td>" : "<td class='fail'>FAIL</td>"; }

std::string verdictCell(Verdict v) {
  switch (v) {
    case Verdict::kPass: return "<td class='pass'>pass</td>";
    case Verdict::kFail: return "<td class='fail'>FAIL</td>";
    default: return "<td class='na'>not exercised</td>";
  }
}

double yawOf(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

Eigen::Quaterniond quat(const google::protobuf::RepeatedField<double>& q) {
  if (q.size() != 4) return Eigen::Quaterniond::Identity();
  Eigen::Quaterniond out(q[0], q[1], q[2], q[3]);
  return out.norm() > 0 ? out.normalized() : Eigen::Quaterniond::Identity();
}

// The last element at or before t (the first when t precedes them all).
template <class T>
const T* at(const std::vector<std::pair<Time, T>>& v, Time t) {
  if (v.empty()) return nullptr;
  auto it = std::upper_bound(v.begin(), v.end(), t, [](Time x, const std::pair<Time, T>& e) { return x < e.first; });
  return it == v.begin() ? &v.front().second : &std::prev(it)->second;
}

struct FaultWindow {
  std::string type, target;
  double t0 = 0, t1 = 0;
};

struct Moment {
  Time t = 0;
  std::string what;
};

// ---- robot and terrain for the views ------------------------------------

void addBox(ColouredMesh& m, const Eigen::Isometry3d& T, const Vector3d& size, const Rgb8& c) {
  Vector3f p[8];
  for (int i = 0; i < 8; ++i) {
    const Vector3d local(((i & 1) ? 0.5 : -0.5) * size.x(), ((i & 2) ? 0.5 : -0.5) * size.y(), ((i & 4) ? 0.5 : -0.5) * size.z());
    p[i] = (T * local).cast<float>();
  }
  static const int f[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& q : f) m.add(p[q[0]], p[q[1]], p[q[2]], c), m.add(p[q[0]], p[q[2]], p[q[3]], c);
}

void addCylinder(ColouredMesh& m, const Eigen::Isometry3d& T, double r, double len, const Rgb8& c) {
  constexpr int n = 14;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
    const Vector3f b0 = (T * Vector3d(r * std::cos(a0), r * std::sin(a0), -0.5 * len)).cast<float>();
    const Vector3f b1 = (T * Vector3d(r * std::cos(a1), r * std::sin(a1), -0.5 * len)).cast<float>();
    const Vector3f t0 = (T * Vector3d(r * std::cos(a0), r * std::sin(a0), 0.5 * len)).cast<float>();
    const Vector3f t1 = (T * Vector3d(r * std::cos(a1), r * std::sin(a1), 0.5 * len)).cast<float>();
    const Vector3f cb = (T * Vector3d(0, 0, -0.5 * len)).cast<float>(), ct = (T * Vector3d(0, 0, 0.5 * len)).cast<float>();
    m.add(b0, b1, t1, c), m.add(b0, t1, t0, c), m.add(cb, b1, b0, c), m.add(ct, t0, t1, c);
  }
}

void addSphere(ColouredMesh& m, const Eigen::Isometry3d& T, double r, const Rgb8& c) {
  constexpr int rings = 7, segs = 12;
  const auto P = [&](int i, int j) -> Vector3f {  // evaluated: an Eigen expression would outlive its operands
    const double th = M_PI * i / rings, ph = 2 * M_PI * j / segs;
    return (T * Vector3d(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th))).cast<float>();
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segs; ++j) {
      if (i > 0) m.add(P(i, j), P(i + 1, j), P(i, j + 1), c);
      if (i + 1 < rings) m.add(P(i, j + 1), P(i + 1, j), P(i + 1, j + 1), c);
    }
}

void addRobot(ColouredMesh& m, const RobotModel& model, const GroundTruth& gt) {
  if (gt.base_position_size() != 3 || gt.joint_position_size() != kNumJoints) return;
  Eigen::Isometry3d world_T_base = Eigen::Isometry3d::Identity();
  world_T_base.linear() = quat(gt.base_orientation()).toRotationMatrix();
  world_T_base.translation() = Vector3d(gt.base_position(0), gt.base_position(1), gt.base_position(2));
  JointVector q;
  for (int i = 0; i < kNumJoints; ++i) q[i] = gt.joint_position(i);
  std::vector<Eigen::Isometry3d> poses;
  linkPoses(model, q, poses);
  for (std::size_t l = 0; l < model.links.size() && l < poses.size(); ++l) {
    const bool trunk = l == 0;
    for (const CollisionShape& s : model.links[l].collisions) {
      const Eigen::Isometry3d T = world_T_base * poses[l] * s.origin;
      const bool foot = s.type == CollisionShape::Type::Sphere && s.name.find("foot") != std::string::npos;
      const Rgb8 c = trunk ? Rgb8{232, 140, 40} : foot ? Rgb8{40, 40, 40} : Rgb8{95, 100, 110};
      switch (s.type) {
        case CollisionShape::Type::Box: addBox(m, T, s.size, c); break;
        case CollisionShape::Type::Cylinder: addCylinder(m, T, s.size.x(), s.size.y(), c); break;
        case CollisionShape::Type::Sphere: addSphere(m, T, s.size.x(), c); break;
      }
    }
    // Links without a shape (the hips): a small sphere at the joint.
    if (model.links[l].collisions.empty() && model.links[l].joint >= 0 && model.joints[model.links[l].joint].actuated >= 0)
      addSphere(m, world_T_base * poses[l], 0.045, Rgb8{70, 74, 82});
  }
}

// The terrain coloured by height (pale low, darker green-brown high) so steps
// and gaps read in a flat-shaded view; a 0.5 m chequer on the ground plane.
ColouredMesh terrainView(const TerrainModel& terrain, const Vector3d& centre) {
  const TriangleMesh tm = terrainMesh(terrain);
  ColouredMesh m;
  for (const Eigen::Vector3i& t : tm.triangles) {
    const Vector3f a = tm.vertices[t[0]], b = tm.vertices[t[1]], c = tm.vertices[t[2]];
    const double big = std::max({(a - b).norm(), (b - c).norm(), (c - a).norm()});
    if (big > 10.0 && std::fabs(a.z() - b.z()) < 1e-6 && std::fabs(a.z() - c.z()) < 1e-6) {
      // The plane's square: replaced by chequered tiles around the robot.
      const double z = a.z(), tile = 0.5;
      const int n = 16;
      const double x0 = std::floor(centre.x() / tile) * tile - n * tile / 2, y0 = std::floor(centre.y() / tile) * tile - n * tile / 2;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const Rgb8 col = ((i + j) & 1) ? Rgb8{200, 204, 196} : Rgb8{178, 184, 174};
          const Vector3f p00(x0 + i * tile, y0 + j * tile, z), p10(x0 + (i + 1) * tile, y0 + j * tile, z),
              p01(x0 + i * tile, y0 + (j + 1) * tile, z), p11(x0 + (i + 1) * tile, y0 + (j + 1) * tile, z);
          m.add(p00, p10, p11, col), m.add(p00, p11, p01, col);
        }
      continue;
    }
    const double h = (a.z() + b.z() + c.z()) / 3.0;
    const double k = std::clamp(h / 0.6, -1.0, 1.0);
    const Rgb8 col = k >= 0 ? Rgb8{static_cast<std::uint8_t>(150 - 60 * k), static_cast<std::uint8_t>(170 - 40 * k),
                                   static_cast<std::uint8_t>(140 - 70 * k)}
                            : Rgb8{static_cast<std::uint8_t>(120 + 40 * k), static_cast<std::uint8_t>(110 + 40 * k),
                                   static_cast<std::uint8_t>(100 + 40 * k)};
    m.add(a, b, c, col);
  }
  return m;
}

// ---- map geometry -------------------------------------------------------

// The polygon {p : A p + b ≥ 0} (rows of A as x, y pairs), clipped from a
// square around `centre` (Sutherland–Hodgman); empty when it is empty.
std::vector<double> halfPlanePolygon(const ConvexRegion& r, double cx, double cy, double half) {
  std::vector<Eigen::Vector2d> poly = {{cx - half, cy - half}, {cx + half, cy - half}, {cx + half, cy + half}, {cx - half, cy + half}};
  for (int k = 0; k < r.b_size() && 2 * k + 1 < r.a_size(); ++k) {
    const Eigen::Vector2d a(r.a(2 * k), r.a(2 * k + 1));
    const double b = r.b(k);
    std::vector<Eigen::Vector2d> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& p = poly[i];
      const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
      const double fp = a.dot(p) + b, fq = a.dot(q) + b;
      if (fp >= 0) out.push_back(p);
      if ((fp >= 0) != (fq >= 0)) out.push_back(p + (q - p) * (fp / (fp - fq)));
    }
    poly.swap(out);
    if (poly.empty()) break;
  }
  std::vector<double> xy;
  for (const auto& p : poly) xy.push_back(p.x()), xy.push_back(p.y());
  return xy;
}

// ---- sections -----------------------------------------------------------

struct Data {
  std::vector<std::pair<Time, GroundTruth>> gt;
  std::vector<std::pair<Time, BaseCommand>> cmd;
  std::vector<std::pair<Time, SupervisorState>> sup;
  std::vector<std::pair<Time, FaultEvent>> faults;
  std::vector<std::pair<Time, TaskEvent>> tasks;
  std::vector<std::pair<Time, MpcStatus>> mpc;
  std::vector<std::pair<Time, PerceptionOutput>> perception;
  std::vector<FaultWindow> windows;
  std::vector<Moment> transitions;
  double t0 = 0, t1 = 1;
  std::string absent = " in the log";  // how to say a channel is missing
};

Data readData(const LogFile& log) {
  Data d;
  d.gt = decodeAll<GroundTruth>(log, "/sim/ground_truth");
  d.cmd = decodeAll<BaseCommand>(log, "/command/base");
  d.sup = decodeAll<SupervisorState>(log, "/supervisor/state");
  d.faults = decodeAll<FaultEvent>(log, "/faults/events");
  d.tasks = decodeAll<TaskEvent>(log, "/engine/task_events");
  d.mpc = decodeAll<MpcStatus>(log, "/mpc/status");
  d.perception = decodeAll<PerceptionOutput>(log, "/perception/snapshot");
  if (!log.digestOnlyTopics().empty())
    d.absent = " in this thinned log (it keeps some channels as digests only; re-run its scenario with terrace run to see them)";
  d.t0 = sec(log.startTime());
  d.t1 = std::max(d.t0 + 1e-3, sec(log.endTime()));
  std::map<std::uint32_t, std::size_t> open;
  for (const auto& [t, e] : d.faults) {
    if (e.phase() == "start") {
      open[e.index()] = d.windows.size();
      d.windows.push_back({e.type(), e.target(), sec(e.time_ns()), d.t1});
    } else if (const auto it = open.find(e.index()); it != open.end()) {
      d.windows[it->second].t1 = sec(e.time_ns());
      open.erase(it);
    }
  }
  std::string last;
  for (const auto& [t, s] : d.sup) {
    if (!last.empty() && s.state() != last)
      d.transitions.push_back({s.since_ns() >= 0 ? s.since_ns() : t, last + " → " + s.state() + " (" + s.trigger() + ")"});
    last = s.state();
  }
  return d;
}

std::vector<Band> faultBands(const Data& d) {
  std::vector<Band> out;
  for (const FaultWindow& w : d.windows)
    out.push_back({w.t0, w.t1, w.type + (w.target.empty() ? "" : " " + w.target), "#b3261e"});
  return out;
}

std::vector<Marker> transitionMarkers(const Data& d) {
  std::vector<Marker> out;
  for (const Moment& m : d.transitions) out.push_back({sec(m.t), m.what});
  return out;
}

std::string headerSection(const LogFile& log, const Data& d, const std::string& requirements) {
  std::ostringstream o;
  const std::string name = log.metadataValue("terrace.run", "scenario_name");
  o << "<h1>terrace report: " << htmlEscape(name.empty() ? log.path() : name) << "</h1>";
  o << "<p class='sub'>" << htmlEscape(log.path()) << " — " << htmlEscape(toString(log.problem().status)) << " log, "
    << fixed(d.t1 - d.t0, 2) << " s simulated</p>";
  o << "<table>";
  const auto row = [&](const std::string& k, const std::string& v) { o << "<tr><th>" << k << "</th><td>" << v << "</td></tr>"; };
  row("scenario", "<code>" + htmlEscape(log.metadataValue("terrace.run", "scenario_path")) + "</code>");
  row("seed", htmlEscape(log.metadataValue("terrace.run", "seed")));
  const std::string variations = log.metadataValue("terrace.run", "variations");
  if (!variations.empty() && variations != "{}") row("variations", "<code>" + htmlEscape(variations) + "</code>");
  row("log hash", "<code>" + htmlEscape(log.hash()) + "</code> (recomputed from the log's messages and checkpoints)");
  const SignatureCheck sig = checkSignature(log);
  row("signature", sig.present ? htmlEscape((sig.valid ? "signed by " : "signature of ") + sig.signer + " (" + sig.key_id + "): " + sig.what)
                               : "<span class='na'>not signed (terrace sign LOG --key KEYFILE)</span>");
  std::string reproduce = log.metadataValue("terrace.run", "reproduce");
  if (reproduce.empty())
    reproduce = "terrace run " + log.metadataValue("terrace.run", "scenario_path") + " --seed " + log.metadataValue("terrace.run", "seed");
  row("reproduce", "<code>" + htmlEscape(reproduce + " --record run.mcap") + "</code>");
  row("requirements", requirements.empty() ? "<span class='na'>none given (--requirements FILE)</span>" : "<code>" + htmlEscape(requirements) + "</code>");
  if (const KeyValues* fp = log.metadata("terrace.fingerprint")) {
    std::string build = "<b>fingerprint</b> " + htmlEscape(fingerprintHash(log.platformKey())) + "<br>";
    for (const auto& [k, v] : *fp)
      if (k == "git_commit" || k == "compiler" || k == "build_type" || k == "cpu_model" || k == "mesa" || k == "build_variant")
        build += "<b>" + htmlEscape(k) + "</b> " + htmlEscape(v) + "<br>";
    row("build", build);
  }
  o << "</table>";
  if (const std::string* scenario = log.attachment("scenario.yaml"))
    o << "<details><summary>scenario as run (stored in the log)</summary><pre>" << htmlEscape(*scenario) << "</pre></details>";
  return o.str();
}

std::string criteriaSection(const LogFile& log, bool& passed) {
  std::ostringstream o;
  o << "<h2>Verdict</h2>";
  const std::string fell = log.metadataValue("terrace.result", "fell");
  passed = log.metadataValue("terrace.result", "passed") == "true";
  o << "<p>Criteria: " << (passed ? "<span class='pass'>all pass</span>" : "<span class='fail'>FAILED</span>");
  if (fell == "true")
    o << " — the robot fell at " << fixed(sec(std::stoll("0" + log.metadataValue("terrace.result", "fell_at_ns"))), 3) << " s ("
      << htmlEscape(log.metadataValue("terrace.result", "fell_reason")) << ")";
  o << "</p>";
  const auto doc = parseJson(log.metadataValue("terrace.result", "criteria"));
  if (doc && doc->type == JsonValue::Type::Array && !doc->items.empty()) {
    o << "<table><tr><th>criterion</th><th>type</th><th>verdict</th><th>value</th><th>limit</th><th>detail</th></tr>";
    for (const JsonValue& c : doc->items)
      o << "<tr><td>" << htmlEscape(c.str("name")) << "</td><td>" << htmlEscape(c.str("type")) << "</td>" << verdictCell(c.flag("passed"))
        << "<td class='num'>" << fixed(c.num("value", NAN), 4) << "</td><td class='num'>" << fixed(c.num("limit", NAN), 4) << "</td><td>"
        << htmlEscape(c.str("detail")) << "</td></tr>";
    o << "</table>";
  }
  return o.str();
}

std::string requirementsSection(const LogFile& log, const std::string& path, const std::vector<Requirement>& reqs, bool& passed,
                                std::vector<std::string>& notes) {
  if (path.empty()) return "";
  std::ostringstream o;
  o << "<h2>Requirements</h2>";
  std::vector<RequirementResult> results;
  try {
    results = checkRequirements(log, reqs);
  } catch (const RequirementError& e) {
    notes.push_back(e.what());
    o << "<p class='na'>not judged: " << htmlEscape(e.what()) << "</p>";
    return o.str();
  }
  int pass = 0, fail = 0, na = 0;
  for (const auto& r : results) (r.verdict == Verdict::kPass ? pass : r.verdict == Verdict::kFail ? fail : na)++;
  passed = passed && fail == 0;
  o << "<p>" << pass << " pass, " << fail << " fail, " << na << " not exercised (of " << results.size() << ", <code>"
    << htmlEscape(path) << "</code>).</p>";
  o << "<table><tr><th>requirement</th><th>verdict</th><th>measured</th><th>bound</th><th>margin</th><th>robustness</th><th>detail</th></tr>";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const RequirementResult& r = results[i];
    const Requirement* q = i < reqs.size() ? &reqs[i] : nullptr;
    const bool latency = q && q->kind == RequirementKind::kBudget;
    const std::string unit = latency ? " ms" : " s";
    std::string bar;
    if (r.measured >= 0 && r.bound > 0) {
      const double frac = std::min(1.0, r.measured / r.bound);
      bar = "<span class='bar' style='width:" + fixed(60 * frac, 0) + "px;background:" + (r.measured <= r.bound ? "#3a9d5d" : "#b3261e") +
            "'></span>";
    }
    o << "<tr><td class='req'><code>" << htmlEscape(r.id) << "</code><div>" << htmlEscape(q ? q->text : "") << "</div></td>"
      << verdictCell(r.verdict) << "<td class='num'>" << (r.measured >= 0 ? fixed(r.measured, 3) + unit : "–") << "</td><td class='num'>"
      << (r.bound > 0 ? fixed(r.bound, 3) + unit : "–") << "</td><td>" << bar << "</td><td class='num'>"
      << (r.has_robustness ? htmlEscape((r.robustness >= 0 ? "+" : "") + fixed(r.robustness, 3) + " " + r.unit + " (" + r.clause + ")") : "–")
      << "</td><td class='detail'>" << htmlEscape(r.detail) << "</td></tr>";
  }
  o << "</table>";
  return o.str();
}

std::string timelineSection(const Data& d, std::vector<std::string>& notes) {
  std::ostringstream o;
  o << "<h2>Supervisor and faults</h2>";
  std::vector<TimelineRow> rows;
  TimelineRow states{"supervisor", {}};
  if (d.sup.empty()) notes.push_back("no /supervisor/state" + d.absent + ": the state timeline is empty");
  for (std::size_t i = 0; i < d.sup.size(); ++i) {
    const std::string& s = d.sup[i].second.state();
    const double a = sec(d.sup[i].first), b = i + 1 < d.sup.size() ? sec(d.sup[i + 1].first) : d.t1;
    if (!states.segments.empty() && states.segments.back().label == s) states.segments.back().t1 = b;
    else states.segments.push_back({a, b, s, stateColour(s)});
  }
  rows.push_back(states);
  for (const FaultWindow& w : d.windows)
    rows.push_back({w.type + (w.target.empty() ? "" : " (" + w.target + ")"), {{w.t0, w.t1, w.type, "#b3261e"}}});
  o << svgTimeline(d.t0, d.t1, rows, transitionMarkers(d));
  if (!d.transitions.empty() || !d.windows.empty()) {
    o << "<table><tr><th>t [s]</th><th>event</th><th>onset [s]</th><th>detection latency [s]</th></tr>";
    std::vector<std::pair<double, std::string>> rows_out;
    for (const FaultWindow& w : d.windows) {
      rows_out.push_back({w.t0, "<td>fault <b>" + htmlEscape(w.type) + "</b> " + htmlEscape(w.target) + " starts</td><td></td><td></td>"});
      if (w.t1 < d.t1) rows_out.push_back({w.t1, "<td>fault " + htmlEscape(w.type) + " ends</td><td></td><td></td>"});
    }
    for (std::size_t i = 1; i < d.sup.size(); ++i) {
      const SupervisorState& s = d.sup[i].second;
      if (s.state() == d.sup[i - 1].second.state()) continue;
      rows_out.push_back({sec(s.since_ns() >= 0 ? s.since_ns() : d.sup[i].first),
                          "<td>" + htmlEscape(s.previous()) + " → <b style='color:" + stateColour(s.state()) + "'>" + htmlEscape(s.state()) +
                              "</b> (" + htmlEscape(s.trigger()) + ")</td><td class='num'>" + (s.onset_ns() >= 0 ? fixed(sec(s.onset_ns())) : "–") +
                              "</td><td class='num'>" + (s.detection_latency_ns() >= 0 ? fixed(sec(s.detection_latency_ns())) : "–") + "</td>"});
    }
    std::stable_sort(rows_out.begin(), rows_out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [t, r] : rows_out) o << "<tr><td class='num'>" << fixed(t) << "</td>" << r << "</tr>";
    o << "</table>";
  }
  return o.str();
}

Series line(const char* name, const char* colour) {
  Series s;
  s.name = name, s.color = colour;
  return s;
}

// A dashed step function (commands, limits).
Series stepped(const char* name, const char* colour) {
  Series s = line(name, colour);
  s.step = s.dashed = true;
  return s;
}

std::string motionSection(const Data& d, std::vector<std::string>& notes) {
  std::ostringstream o;
  o << "<h2>Trunk motion</h2>";
  if (d.gt.empty()) {
    notes.push_back("no /sim/ground_truth" + d.absent + ": no motion plots");
    return o.str() + "<p class='na'>no ground truth recorded</p>";
  }
  Series vx = line("forward velocity", "#1f5fbf"), vy = line("lateral velocity", "#1f5fbf"), wz = line("yaw rate", "#1f5fbf");
  Series cvx = stepped("command", "#222"), cvy = stepped("command", "#222"), cwz = stepped("command", "#222");
  Series lim = stepped("speed limit", "#c2452d");
  Series h = line("height above terrain", "#1f5fbf"), ch = stepped("commanded height", "#222");
  Series roll = line("roll", "#e6194b"), pitch = line("pitch", "#3c78d8"), yaw = line("yaw", "#2e9e44");
  Series px = line("x", "#e6194b"), py = line("y", "#3c78d8"), pz = line("z", "#2e9e44");
  for (const auto& [t, g] : d.gt) {
    if (g.base_position_size() != 3 || g.base_linear_velocity_size() != 3 || g.base_angular_velocity_size() != 3) continue;
    const double ts = sec(t);
    const Eigen::Quaterniond q = quat(g.base_orientation());
    const double psi = yawOf(q);
    const double c = std::cos(psi), s = std::sin(psi);
    const double wx = g.base_linear_velocity(0), wy = g.base_linear_velocity(1);
    for (Series* x : {&vx, &vy, &wz, &h, &roll, &pitch, &yaw, &px, &py, &pz}) x->t.push_back(ts);
    vx.y.push_back(c * wx + s * wy);
    vy.y.push_back(-s * wx + c * wy);
    wz.y.push_back(g.base_angular_velocity(2));
    h.y.push_back(g.base_height_above_terrain());
    const Eigen::Matrix3d R = q.toRotationMatrix();
    roll.y.push_back(std::atan2(R(2, 1), R(2, 2)) * 180 / M_PI);
    pitch.y.push_back(-std::asin(std::clamp(R(2, 0), -1.0, 1.0)) * 180 / M_PI);
    yaw.y.push_back(psi * 180 / M_PI);
    px.y.push_back(g.base_position(0)), py.y.push_back(g.base_position(1)), pz.y.push_back(g.base_position(2));
  }
  for (const auto& [t, cm] : d.cmd) {
    for (Series* x : {&cvx, &cvy, &cwz, &ch}) x->t.push_back(sec(t));
    cvx.y.push_back(cm.vx()), cvy.y.push_back(cm.vy()), cwz.y.push_back(cm.yaw_rate()), ch.y.push_back(cm.base_height());
  }
  for (const auto& [t, s] : d.sup)  // no limit (negative or infinite): a gap
    lim.t.push_back(sec(t)), lim.y.push_back(s.speed_limit() >= 0 && std::isfinite(s.speed_limit()) ? s.speed_limit() : NAN);
  const auto bands = faultBands(d);
  const auto marks = transitionMarkers(d);
  const auto plot = [&](const std::string& title, const std::string& unit, std::vector<Series> series) {
    TimePlot p;
    p.title = title, p.unit = unit, p.t0 = d.t0, p.t1 = d.t1, p.series = std::move(series), p.bands = bands, p.markers = marks;
    o << svgTimePlot(p);
  };
  std::vector<Series> fwd = {vx, cvx};
  if (!lim.t.empty()) fwd.push_back(lim);
  plot("forward velocity (heading frame) against the command", "m/s", fwd);
  plot("lateral velocity", "m/s", {vy, cvy});
  plot("yaw rate", "rad/s", {wz, cwz});
  plot("trunk height above the terrain under it", "m", {h, ch});
  plot("attitude", "deg", {roll, pitch, yaw});
  plot("trunk position", "m", {px, py, pz});
  o << "<p class='sub'>Shaded: fault windows. Dashed purple lines: supervisor transitions (hover for the trigger).</p>";
  return o.str();
}

std::string footholdSection(const LogFile& log, const Data& d, std::vector<std::string>& notes) {
  std::ostringstream o;
  o << "<h2>Footholds and foothold regions</h2>";
  const LogChannel* ch = log.channelByTopic("/perception/map");
  // Every touch-down as last planned: (leg, gait time) → the newest plan for it.
  std::map<std::pair<std::uint32_t, long long>, std::pair<Time, MpcFoothold>> touchdowns;
  for (const auto& [t, s] : d.mpc)
    for (const MpcFoothold& f : s.footholds())
      if (f.target_size() == 3 && f.leg() < kNumLegs) touchdowns[{f.leg(), std::llround(f.time() * 1000)}] = {t, f};
  if (touchdowns.empty() && !ch) {
    notes.push_back("no /mpc/status footholds and no /perception/map" + d.absent + ": no foothold view");
    return o.str() + "<p class='na'>no footholds (not an MPC run) and no elevation map</p>";
  }
  // Views at the first fault's onset (if any) and at the end.
  std::vector<std::pair<Time, std::string>> times;
  if (!d.windows.empty()) times.push_back({fromSeconds(d.windows.front().t0), "at the first fault's onset"});
  times.push_back({log.endTime(), "at the end"});
  o << "<div class='figs'>";
  for (const auto& [when, label] : times) {
    MapView v;
    const LogMessage* pick = nullptr;
    if (ch)
      for (const LogMessage& m : log.messages())
        if (m.channel == ch->id && m.log_time <= when) pick = &m;
    GridLayer layer;
    std::string why;
    foxglove::Grid g;
    const bool have_map = pick && g.ParseFromString(pick->data) && readGridLayer(g, "elevation", layer, why);
    Time map_t = pick ? pick->log_time : when;
    if (have_map) {
      v.x0 = layer.corner_x, v.y0 = layer.corner_y;
      v.x1 = v.x0 + layer.cols * layer.cell_x, v.y1 = v.y0 + layer.rows * layer.cell_y;
      double lo = INFINITY, hi = -INFINITY;
      for (double x : layer.values)
        if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
      if (hi - lo < 0.2) {  // flat ground reads flat, not as amplified noise
        const double mid = 0.5 * (lo + hi);
        lo = mid - 0.1, hi = mid + 0.1;
      }
      RgbImage im(static_cast<int>(layer.cols), static_cast<int>(layer.rows));
      for (std::size_t r = 0; r < layer.rows; ++r)
        for (std::size_t c = 0; c < layer.cols; ++c) {
          const double x = layer.at(r, c);
          im.at(static_cast<int>(c), static_cast<int>(layer.rows - 1 - r)) =
              std::isfinite(x) ? viridis(hi > lo ? (x - lo) / (hi - lo) : 0.5) : Rgb{40, 40, 40};
        }
      v.image_uri = pngDataUri(im);
      v.caption = "elevation " + fixed(lo, 2) + " … " + fixed(hi, 2) + " m (viridis; grey: unobserved)";
    } else {
      // Blind: the trunk's path and its footholds on a plain background.
      double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
      for (const auto& [t, gt] : d.gt)
        if (gt.base_position_size() == 3 && t <= when)
          x0 = std::min(x0, gt.base_position(0)), x1 = std::max(x1, gt.base_position(0)), y0 = std::min(y0, gt.base_position(1)),
          y1 = std::max(y1, gt.base_position(1));
      if (!std::isfinite(x0)) x0 = y0 = -1, x1 = y1 = 1;
      const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1), half = std::max({1.0, 0.5 * (x1 - x0) + 0.6, 0.5 * (y1 - y0) + 0.6});
      v.x0 = cx - half, v.x1 = cx + half, v.y0 = cy - half, v.y1 = cy + half;
      v.caption = "no elevation map in the log (blind run): the trunk's path and the planned footholds";
    }
    // The planes and regions of the perception snapshot the map belongs to.
    std::set<int> chosen;
    const PerceptionOutput* snap = at(d.perception, map_t);
    if (snap) {
      for (const auto& [t, s] : d.mpc)
        if (s.terrain_stamp_ns() == snap->stamp_ns())
          for (const MpcFoothold& f : s.footholds())
            if (f.region() >= 0) chosen.insert(f.region());
      int index = 0;
      for (const PlaneRegion& p : snap->planes()) {
        MapPolygon b;
        b.xy.assign(p.boundary().begin(), p.boundary().end());
        b.stroke = "#ffffff", b.width = 0.8, b.title = "plane " + std::to_string(p.label());
        v.polygons.push_back(b);
        for (const ConvexRegion& r : p.regions()) {
          MapPolygon poly;
          const double cx = p.centroid_size() >= 2 ? p.centroid(0) : 0, cy = p.centroid_size() >= 2 ? p.centroid(1) : 0;
          poly.xy = halfPlanePolygon(r, cx, cy, 3.0);
          const bool used = chosen.count(index) > 0;
          poly.stroke = used ? "#ffe14d" : "#7fd3ff";
          poly.fill = used ? "#ffe14d33" : "";
          poly.width = used ? 2.0 : 1.0;
          poly.title = "region " + std::to_string(index) + (used ? " (chosen for a foothold)" : "");
          v.polygons.push_back(poly);
          ++index;
        }
      }
    }
    // The trunk's path up to now.
    MapPolygon path;
    for (const auto& [t, gt] : d.gt)
      if (gt.base_position_size() == 3 && t <= when) path.xy.push_back(gt.base_position(0)), path.xy.push_back(gt.base_position(1));
    path.closed = false, path.stroke = "#ff4fd8", path.width = 1.4, path.title = "the trunk's path";
    v.polygons.push_back(path);
    int shown = 0;
    for (const auto& [key, tf] : touchdowns) {
      const auto& [t, f] = tf;
      if (t > when + 1 * kSecond || t < when - 3 * kSecond) continue;
      if (f.target(0) < v.x0 || f.target(0) > v.x1 || f.target(1) < v.y0 || f.target(1) > v.y1) continue;
      v.points.push_back({f.target(0), f.target(1), 3.2, kLegColour[f.leg()],
                          std::string(kLegNames[f.leg()]) + " touch-down at gait t=" + fixed(f.time(), 2) + " s, z=" + fixed(f.target(2), 3) +
                              " m" + (f.region() >= 0 ? ", region " + std::to_string(f.region()) : ", no region") + (f.held() ? ", held" : "")});
      ++shown;
    }
    o << "<figure>" << svgMap(v) << "<figcaption>" << htmlEscape(label) << " (map of t=" << fixed(sec(map_t), 2) << " s): "
      << htmlEscape(v.caption) << ". " << shown
      << " planned touch-downs of the 3 s before (LF red, RF blue, LH green, RH orange); white: plane boundaries; cyan: convex "
         "foothold regions, yellow: chosen; magenta: the trunk's path.</figcaption></figure>";
  }
  o << "</div>";
  return o.str();
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string latencySection(const LogFile& log, const Data& d, const std::vector<Requirement>& reqs) {
  std::ostringstream o;
  o << "<h2>Latency budget per task</h2>";
  std::vector<std::string> order;
  std::map<std::string, std::vector<const TaskEvent*>> by_task;
  for (const auto& [t, e] : d.tasks) {
    if (!by_task.count(e.task())) order.push_back(e.task());
    by_task[e.task()].push_back(&e);
  }
  if (order.empty()) return o.str() + "<p class='na'>no /engine/task_events in the log</p>";
  std::map<std::string, double> budget;
  for (const Requirement& r : reqs)
    if (r.kind == RequirementKind::kBudget) budget[r.task] = r.max_latency_ms;
  const KeyValues* prof = log.metadata("terrace.profile");
  const auto profiled = [&](const std::string& key) {
    const std::string v = log.metadataValue("terrace.profile", key);
    return v.empty() ? NAN : std::atof(v.c_str());
  };
  o << "<table><tr><th>task</th><th>releases</th><th>period [ms]</th><th>modelled latency median / max [ms]</th><th>budget [ms]</th>"
       "<th>deadline misses</th><th>overrun skips</th><th>forced failures</th><th>measured compute median / p99 [ms]</th></tr>";
  std::vector<std::string> optimistic;
  for (const std::string& task : order) {
    const auto& ev = by_task[task];
    std::vector<double> periods, lat;
    int forced = 0;
    std::uint64_t skips = 0;
    for (std::size_t i = 0; i < ev.size(); ++i) {
      lat.push_back(ev[i]->latency_ns() * 1e-6);
      forced += ev[i]->forced_failure();
      skips += ev[i]->overrun_skips();
      if (i > 0) periods.push_back((ev[i]->start_ns() - ev[i - 1]->start_ns()) * 1e-6);
    }
    const double period = median(periods);
    int misses = 0;
    for (double l : lat) misses += std::isfinite(period) && l > period;
    const double max_lat = lat.empty() ? NAN : *std::max_element(lat.begin(), lat.end());
    const auto b = budget.find(task);
    const double p99 = profiled(task + ".p99_ms");
    // Modelled latency 0 is a task the model runs instantly (no claim on its compute).
    const bool optimistic_model = std::isfinite(p99) && max_lat > 0 && p99 > max_lat;
    if (optimistic_model) optimistic.push_back(task);
    o << "<tr><td>" << htmlEscape(task) << "</td><td class='num'>" << ev.size() << "</td><td class='num'>" << fixed(period, 2)
      << "</td><td class='num'>" << fixed(median(lat), 2) << " / " << fixed(max_lat, 2) << "</td><td class='num'>"
      << (b == budget.end() ? "–" : fixed(b->second, 1) + (max_lat > b->second ? " <span class='fail'>exceeded</span>" : "")) << "</td><td class='num'>"
      << (misses ? "<span class='fail'>" + std::to_string(misses) + "</span>" : "0") << "</td><td class='num'>" << skips
      << "</td><td class='num'>" << forced << "</td><td class='num'>" << fixed(profiled(task + ".median_ms"), 3) << " / " << fixed(p99, 3)
      << (optimistic_model ? " <span class='fail'>above the modelled max</span>" : "") << "</td></tr>";
  }
  o << "</table><p class='sub'>Modelled latency and period come from the log (logical time; a deadline miss is a release whose output "
       "came later than its period). Compute is measured on the machine that recorded the log (the log's terrace.profile record, "
       "outside the hash chain)"
    << (prof ? "" : "; this log has none") << ". An overrun skip is a release dropped because the task's previous work was still "
       "in flight.</p>";
  if (!optimistic.empty()) {
    std::string names;
    for (const std::string& t : optimistic) names += (names.empty() ? "" : ", ") + t;
    o << "<p class='fail'>The timing model is optimistic for " << htmlEscape(names)
      << ": the measured p99 compute exceeds the largest modelled latency. Fit the model to this machine "
         "(<code>terrace calibrate LOG -o timing.yaml</code>, then <code>timing: {file: timing.yaml}</code>).</p>";
  }
  return o.str();
}

std::string viewsSection(const LogFile& log, const Data& d, const LogReportOptions& opt, std::vector<std::string>& notes) {
  std::ostringstream o;
  o << "<h2>The robot at key moments</h2>";
  const std::string* scenario_text = log.attachment("scenario.yaml");
  const std::string* robot_text = log.attachment("robot.urdf");
  if (!scenario_text || !robot_text || d.gt.empty()) {
    notes.push_back("no views: no scenario, robot or ground truth" + d.absent);
    return o.str() + "<p class='na'>the log lacks its scenario.yaml / robot.urdf attachment or ground truth</p>";
  }
  std::vector<Moment> moments;
  for (const FaultWindow& w : d.windows) moments.push_back({fromSeconds(w.t0), "fault " + w.type + " starts"});
  for (const Moment& m : d.transitions) moments.push_back(m);
  std::sort(moments.begin(), moments.end(), [](const Moment& a, const Moment& b) { return a.t < b.t; });
  std::vector<Moment> keep;
  for (const Moment& m : moments)
    if (keep.empty() || m.t - keep.back().t > 50 * kMillisecond) keep.push_back(m);
    else keep.back().what += "; " + m.what;
  if (static_cast<int>(keep.size()) > opt.max_images - 1) keep.resize(std::max(0, opt.max_images - 1));
  keep.push_back({log.endTime(), "the end"});
  try {
    const Scenario scenario = parseScenario(log.metadataValue("terrace.run", "scenario_path"), *scenario_text, loadOptionsOf(log));
    const RobotModel model = parseRobotModel(*robot_text, "robot.urdf (from the log)");
    const TerrainModel terrain(scenario.terrain);
    o << "<div class='figs'>";
    for (const Moment& m : keep) {
      const GroundTruth* g = at(d.gt, m.t);
      if (!g || g->base_position_size() != 3) continue;
      const Vector3d base(g->base_position(0), g->base_position(1), g->base_position(2));
      ColouredMesh mesh = terrainView(terrain, base);
      addRobot(mesh, model, *g);
      const double psi = yawOf(quat(g->base_orientation()));
      const Eigen::Matrix3d Rz = Eigen::AngleAxisd(psi, Vector3d::UnitZ()).toRotationMatrix();
      ViewPose view;
      view.eye = base + Rz * Vector3d(-1.35, -1.25, 0.75);
      view.target = base + Vector3d(0, 0, -0.15);
      const int W = 460, H = 290;
      const std::vector<Rgb8> px = renderColourView(mesh, view, W, H);
      RgbImage im(W, H);
      for (std::size_t i = 0; i < px.size(); ++i) im.pixels[i] = {px[i][0], px[i][1], px[i][2]};
      const SupervisorState* s = at(d.sup, m.t);
      o << "<figure><img width='" << W << "' height='" << H << "' alt='robot at " << fixed(sec(m.t), 2) << " s' src='" << pngDataUri(im)
        << "'><figcaption><b>t = " << fixed(sec(m.t), 3) << " s</b>: " << htmlEscape(m.what)
        << (s ? " — state " + htmlEscape(s->state()) : "") << "</figcaption></figure>";
    }
    o << "</div>";
  } catch (const std::exception& e) {
    notes.push_back(std::string("no views: ") + e.what());
    o << "<p class='na'>views not rendered: " << htmlEscape(e.what()) << "</p>";
  }
  return o.str();
}

}  // namespace

LogReport logReport(const LogFile& log, const LogReportOptions& opt) {
  LogReport out;
  const Data d = readData(log);
  const std::vector<Requirement> reqs = opt.requirements.empty() ? std::vector<Requirement>{} : loadRequirements(opt.requirements);
  if (!log.complete()) out.notes.push_back(log.problem().describe(log.path()));
  std::ostringstream body;
  body << headerSection(log, d, opt.requirements);
  bool passed = false;
  body << criteriaSection(log, passed);
  body << requirementsSection(log, opt.requirements, reqs, passed, out.notes);
  body << timelineSection(d, out.notes);
  body << motionSection(d, out.notes);
  body << footholdSection(log, d, out.notes);
  body << latencySection(log, d, reqs);
  if (opt.images) body << viewsSection(log, d, opt, out.notes);
  if (!out.notes.empty()) {
    body << "<h2>Notes</h2><ul>";
    for (const auto& n : out.notes) body << "<li>" << htmlEscape(n) << "</li>";
    body << "</ul>";
  }
  out.passed = passed;
  const std::string name = log.metadataValue("terrace.run", "scenario_name");
  out.html = reportPage("terrace report: " + (name.empty() ? log.path() : name), body.str());
  return out;
}

}  // namespace terrace
