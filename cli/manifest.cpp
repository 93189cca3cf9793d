#include "cli/manifest.hpp"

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
                   {"/control/joint_command", 1e-2}};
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
      e.hash = g["hash"].as<std::string>();
      e.messages = g["messages"] ? g["messages"].as<std::uint64_t>() : 0;
      e.reason = g["reason"] ? g["reason"].as<std::string>() : "";
      e.commit = g["commit"] ? g["commit"].as<std::string>() : "";
      if (const YAML::Node p = g["platform"])
        for (auto it = p.begin(); it != p.end(); ++it) e.platform.emplace_back(it->first.as<std::string>(), it->second.as<std::string>());
      e.tolerances = defaultTolerances();
      if (const YAML::Node t = g["tolerances"]) {
        for (auto it = t.begin(); it != t.end(); ++it) {
          const std::string k = it->first.as<std::string>();
          if (k == "default") e.tolerances.default_abs = it->second.as<double>();
          else e.tolerances.per_channel[k] = it->second.as<double>();
        }
      }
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
  out << YAML::Comment("Golden logs: written by `terrace golden update`. Tolerances apply only when a run's build "
                       "fingerprint differs from the golden's; the same fingerprint is compared bit for bit.");
  out << YAML::BeginMap << YAML::Key << "format" << YAML::Value << 1 << YAML::Key << "goldens" << YAML::Value << YAML::BeginSeq;
  for (const GoldenEntry& e : m.entries) {
    out << YAML::BeginMap;
    out << YAML::Key << "scenario" << YAML::Value << e.scenario;
    out << YAML::Key << "log" << YAML::Value << e.log;
    out << YAML::Key << "seed" << YAML::Value << e.seed;
    out << YAML::Key << "hash" << YAML::Value << YAML::DoubleQuoted << e.hash;
    out << YAML::Key << "messages" << YAML::Value << e.messages;
    out << YAML::Key << "reason" << YAML::Value << YAML::DoubleQuoted << e.reason;
    out << YAML::Key << "commit" << YAML::Value << e.commit;
    out << YAML::Key << "platform" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, v] : e.platform) out << YAML::Key << k << YAML::Value << YAML::DoubleQuoted << v;
    out << YAML::EndMap;
    out << YAML::Key << "tolerances" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "default" << YAML::Value << e.tolerances.default_abs;
    for (const auto& [k, v] : e.tolerances.per_channel) out << YAML::Key << k << YAML::Value << v;
    out << YAML::EndMap;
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
