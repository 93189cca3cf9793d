#pragma once
// Strict reading of YAML mappings for scenario, campaign and manifest files:
// typed fields with ranges, every key not asked for is an error, and every
// error names the file, the line and the key path (ScenarioError).
#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <set>
#include <sstream>
#include <string>

#include "engine/scenario/scenario.hpp"

namespace terrace {

inline int lineOf(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

// Strict reader for one YAML mapping: typed fields with ranges, and every key
// not asked for is an error.
class YamlFields {
 public:
  YamlFields(const std::string& file, const YAML::Node& node, std::string path)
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
  bool flag(const std::string& k, bool def) {
    if (!has(k)) return def;
    const YAML::Node n = node_[k];
    if (n.IsScalar() && (n.Scalar() == "true" || n.Scalar() == "false")) return n.Scalar() == "true";
    fail(n, keyPath(k), "expected true or false, found '" + (n.IsScalar() ? n.Scalar() : std::string("a non-scalar")) + "'");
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

}  // namespace terrace
