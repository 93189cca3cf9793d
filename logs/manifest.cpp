#include "logs/manifest.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/scenario/scenario.hpp"

namespace terrace {

GoldenEntry* Manifest::find(const std::string& log_name) {
  for (auto& e : entries)
    if (e.log == log_name) return &e;
  return nullptr;
}

const GoldenEntry* Manifest::find(const std::string& log_name) const { return const_cast<Manifest*>(this)->find(log_name); }

Tolerances defaultTolerances() {
  // Only used when fingerprints differ: float32 sensor payloads, double ground truth.
  Tolerances t;
  t.default_abs = 1e-6;
  t.per_channel = {{"/sim/ground_truth", 1e-4},
                   {"/sensors/imu", 1e-4},
                   {"/sensors/joint_state", 1e-4},
                   {"/sensors/foot_contact", 1e-2},
                   {"/control/joint_command", 1e-2},
                   {"/estimation/state", 1e-4},
                   {"/mpc/policy", 1e-2},  // float32 forces of a few hundred newtons: one ulp is 3e-5
                   {"/mpc/status", 1e-2}};
  return t;
}

Tolerances defaultReplayTolerances() {
  // The stack's outputs when the golden's own inputs are replayed through
  // another build: open loop, so differences stay near rounding (docs/BENCHMARKS.md
  // lists what a build with FMA contraction produces). float32 policy nodes
  // round at 1e-7 relative; the policy's forces reach a few hundred newtons.
  Tolerances t;
  t.default_abs = 1e-6;
  t.per_channel = {{"/mpc/policy", 1e-3}, {"/mpc/status", 1e-3}, {"/control/joint_command", 1e-4}};
  return t;
}

Manifest loadManifest(const std::string& path) {
  Manifest m;
  m.path = path;
  if (!std::filesystem::exists(path)) return m;
  const auto fail = [&](const YAML::Node& n, const std::string& key, const std::string& what) {
    throw ScenarioError(path, n.Mark().line >= 0 ? n.Mark().line + 1 : 0, key, what);
  };
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path, e.mark.line + 1, "", "YAML error: " + e.msg);
  }
  if (!root.IsMap()) fail(root, "", "expected a mapping");
  const YAML::Node goldens = root["goldens"];
  if (!goldens) return m;
  if (!goldens.IsSequence()) fail(goldens, "goldens", "expected a list");
  for (std::size_t i = 0; i < goldens.size(); ++i) {
    const YAML::Node g = goldens[i];
    const std::string key = "goldens[" + std::to_string(i) + "]";
    if (!g.IsMap()) fail(g, key, "expected a mapping");
    try {
      GoldenEntry e;
      e.scenario = g["scenario"].as<std::string>();
      e.log = g["log"].as<std::string>();
      e.seed = g["seed"].as<std::uint64_t>();
      if (g["duration"]) {
        e.duration_s = g["duration"].as<double>();
        if (!(e.duration_s > 0) || e.duration_s > 3600) fail(g["duration"], key + ".duration", "must be in (0, 3600] s");
      }
      e.hash = g["hash"].as<std::string>();
      e.messages = g["messages"] ? g["messages"].as<std::uint64_t>() : 0;
      e.reason = g["reason"] ? g["reason"].as<std::string>() : "";
      e.commit = g["commit"] ? g["commit"].as<std::string>() : "";
      e.dirty_diff = g["dirty_diff"] ? g["dirty_diff"].as<std::string>() : "";
      if (const YAML::Node d = g["digest_only"]) {
        if (!d.IsSequence()) fail(d, key + ".digest_only", "expected a list of topic patterns");
        for (const auto& t : d) e.digest_only.push_back(t.as<std::string>());
      }
      if (const YAML::Node p = g["platform"])
        for (auto it = p.begin(); it != p.end(); ++it) e.platform.emplace_back(it->first.as<std::string>(), it->second.as<std::string>());
      const auto read = [&](const char* name, Tolerances& out) {
        if (const YAML::Node t = g[name]) {
          if (!t.IsMap()) fail(t, key + "." + name, "expected a mapping of topic: tolerance");
          for (auto it = t.begin(); it != t.end(); ++it) {
            const std::string k = it->first.as<std::string>();
            const double v = it->second.as<double>();
            if (!(v >= 0)) fail(it->second, key + "." + name + "." + k, "tolerance must be >= 0");
            if (k == "default") out.default_abs = v;
            else out.per_channel[k] = v;
          }
        }
      };
      e.tolerances = defaultTolerances();
      read("tolerances", e.tolerances);
      e.replay_tolerances = defaultReplayTolerances();
      read("replay_tolerances", e.replay_tolerances);
      m.entries.push_back(e);
    } catch (const YAML::Exception& ex) {
      fail(g, key, "bad entry (needs scenario, log, seed, hash): " + ex.msg);
    }
  }
  return m;
}

void saveManifest(const Manifest& m) {
  YAML::Emitter out;
  out.SetDoublePrecision(6);
  out << YAML::Comment("Golden logs: written by `terrace golden update` (only those whose log hash changed). The same build "
                       "fingerprint, or an identical hash, is compared bit for bit; across fingerprints `terrace verify` "
                       "replays the golden through the other build within replay_tolerances; tolerances are for "
                       "`verify --mode tolerance` on closed-loop logs. duration: the golden covers the scenario's first "
                       "duration seconds. digest_only: channels the golden keeps as the checkpoints' per-window digests, not bytes (compared bit for bit, "
                       "not replayable: `terrace golden materialize NAME` re-records the full log from the scenario, seed and commit). "
                       "commit: the build that made the golden (dirty_diff: the hash of its uncommitted diff).");
  out << YAML::BeginMap << YAML::Key << "format" << YAML::Value << 1 << YAML::Key << "goldens" << YAML::Value << YAML::BeginSeq;
  for (const GoldenEntry& e : m.entries) {
    out << YAML::BeginMap;
    out << YAML::Key << "scenario" << YAML::Value << e.scenario;
    out << YAML::Key << "log" << YAML::Value << e.log;
    out << YAML::Key << "seed" << YAML::Value << e.seed;
    if (e.duration_s > 0) out << YAML::Key << "duration" << YAML::Value << e.duration_s;
    out << YAML::Key << "hash" << YAML::Value << YAML::DoubleQuoted << e.hash;
    out << YAML::Key << "messages" << YAML::Value << e.messages;
    out << YAML::Key << "reason" << YAML::Value << YAML::DoubleQuoted << e.reason;
    out << YAML::Key << "commit" << YAML::Value << e.commit;
    if (!e.dirty_diff.empty()) out << YAML::Key << "dirty_diff" << YAML::Value << YAML::DoubleQuoted << e.dirty_diff;
    if (!e.digest_only.empty()) out << YAML::Key << "digest_only" << YAML::Value << YAML::Flow << e.digest_only;
    out << YAML::Key << "platform" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, v] : e.platform) out << YAML::Key << k << YAML::Value << YAML::DoubleQuoted << v;
    out << YAML::EndMap;
    for (const auto& [name, t] : {std::pair{"tolerances", &e.tolerances}, std::pair{"replay_tolerances", &e.replay_tolerances}}) {
      out << YAML::Key << name << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "default" << YAML::Value << t->default_abs;
      for (const auto& [k, v] : t->per_channel) out << YAML::Key << k << YAML::Value << v;
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  const std::string tmp = m.path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    if (!f) throw std::runtime_error(m.path + ": cannot write manifest");
    f << out.c_str() << "\n";
    if (!f) throw std::runtime_error(m.path + ": write failed");
  }
  if (std::rename(tmp.c_str(), m.path.c_str()) != 0) throw std::runtime_error(m.path + ": cannot move manifest into place");
}

}  // namespace terrace
