// Campaign files and the golden campaign: the cases, validated before any runs.
#include <fnmatch.h>
#include <glob.h>
#include <xxhash.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "campaign/campaign.hpp"
#include "check/requirements.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/core/rng.hpp"
#include "engine/scenario/yaml_fields.hpp"
#include "fault_injection/fault_types.hpp"
#include "logs/manifest.hpp"

namespace terrace {
namespace {

// A case's timeout guards against a hang, not against a slow machine: ten
// times its simulated length, and at least a minute (a 1 s golden under the
// sanitizers on a loaded machine took over 10 s).
double defaultTimeout(double length_s) { return std::max(60.0, 10.0 * length_s); }

namespace fs = std::filesystem;

std::string readText(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, 0, "", "cannot open " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A file's bytes as they are now (0: unreadable).
std::uint64_t fileDigest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return 0;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  return XXH3_64bits(bytes.data(), bytes.size());
}

struct Hasher {
  XXH3_state_t* s = XXH3_createState();
  std::vector<std::string> files;  // every file added, once
  Hasher() { XXH3_64bits_reset(s); }
  ~Hasher() { XXH3_freeState(s); }
  // The files as the campaign read them, for changedInputFile.
  void watch(Campaign& c) const {
    c.input_files.clear();
    for (const std::string& f : files) c.input_files.emplace_back(f, fileDigest(f));
  }
  void add(const std::string& name, const std::string& text) {
    if (std::find(files.begin(), files.end(), name) == files.end()) files.push_back(name);
    for (const std::string* p : {&name, &text}) {
      const std::uint64_t n = p->size();
      XXH3_64bits_update(s, &n, sizeof n);
      XXH3_64bits_update(s, p->data(), p->size());
    }
  }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(XXH3_64bits_digest(s)));
    return buf;
  }
};

// A variant or a fault plan: its overrides and the scenarios (names, globs) it applies to.
struct Axis {
  std::string name;
  std::vector<ScenarioOverride> overrides;
  std::vector<std::string> only;
  // A combined plan applies where each of its plans does (their `only` lists).
  std::vector<std::vector<std::string>> only_each;
  YAML::Node combine;  // a `combine:` entry of fault_plans (a mapping), expanded into its combinations
  bool isCombination() const { return combine.IsMap(); }
  bool appliesTo(const std::string& scenario) const {
    const auto matches = [&](const std::vector<std::string>& globs) {
      if (globs.empty()) return true;
      for (const std::string& g : globs)
        if (fnmatch(g.c_str(), scenario.c_str(), 0) == 0) return true;
      return false;
    };
    if (!matches(only)) return false;
    for (const std::vector<std::string>& globs : only_each)
      if (!matches(globs)) return false;
    return true;
  }
};

void checkName(YamlFields& f, const YAML::Node& key, const std::string& path, const std::string& name) {
  if (name.empty() || name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos)
    f.fail(key, path, "name '" + name + "': expected lower-case letters, digits, '_' and '-' (it is part of case ids)");
}

std::vector<std::string> stringList(YamlFields& f, const std::string& key) {
  const YAML::Node n = f.node(key);
  std::vector<std::string> out;
  if (n.IsScalar()) return {n.Scalar()};
  if (!n.IsSequence()) f.fail(n, f.keyPath(key), "expected a list of strings");
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) f.fail(n[i], f.keyPath(key) + "[" + std::to_string(i) + "]", "expected a string");
    out.push_back(n[i].Scalar());
  }
  return out;
}

std::vector<std::uint64_t> parseSeeds(YamlFields& f) {
  const YAML::Node n = f.node("seeds");
  const std::string key = f.keyPath("seeds");
  const auto number = [&](const YAML::Node& v, const std::string& k) {
    return static_cast<std::uint64_t>(f.toNumber(v, k, 0, 9007199254740992.0));
  };
  std::vector<std::uint64_t> out;
  if (n.IsScalar() && n.Scalar().find("..") != std::string::npos) {
    const std::string s = n.Scalar();
    const std::size_t dots = s.find("..");
    unsigned long long a = 0, b = 0;
    char tail = 0;
    if (std::sscanf(s.substr(0, dots).c_str(), "%llu%c", &a, &tail) != 1 || std::sscanf(s.substr(dots + 2).c_str(), "%llu%c", &b, &tail) != 1 ||
        a > b || b - a >= 100000)
      f.fail(n, key, "expected a range FIRST..LAST (at most 100000 seeds), found '" + s + "'");
    for (unsigned long long v = a; v <= b; ++v) out.push_back(v);
  } else if (n.IsScalar()) {
    out.push_back(number(n, key));
  } else if (n.IsSequence() && n.size() > 0) {
    for (std::size_t i = 0; i < n.size(); ++i) out.push_back(number(n[i], key + "[" + std::to_string(i) + "]"));
  } else {
    f.fail(n, key, "expected a list of seeds or a range like 1..20");
  }
  std::set<std::uint64_t> seen;
  for (std::uint64_t s : out)
    if (!seen.insert(s).second) f.fail(n, key, "seed " + std::to_string(s) + " is listed twice");
  return out;
}

// SECTION: {NAME: BODY, ...}, or in the long form {NAME: {scenarios: [...], BODY_KEY: BODY}};
// `toOverrides` checks BODY (null when absent) and turns it into the axis's overrides.
using BodyParser = std::function<void(Axis&, YamlFields& section, const YAML::Node& body, const YAML::Node& entry, const std::string& path)>;
std::vector<Axis> parseAxes(const std::string& file, YamlFields& f, const std::string& section, const std::string& body_key,
                            const BodyParser& toOverrides) {
  std::vector<Axis> out;
  const YAML::Node n = f.node(section);
  YamlFields all(file, n, section);
  for (auto it = n.begin(); it != n.end(); ++it) {
    Axis a;
    a.name = it->first.Scalar();
    const std::string path = section + "." + a.name;
    checkName(all, it->first, path, a.name);
    all.has(a.name);
    // reset(), not '=': assigning to a Node handle overwrites the document node.
    YAML::Node body;
    body.reset(it->second);
    if (body.IsMap() && !body["combine"] && (body["scenarios"] || body[body_key])) {
      YamlFields longForm(file, body, path);
      if (longForm.has("scenarios")) a.only = stringList(longForm, "scenarios");
      body.reset(longForm.has(body_key) ? longForm.node(body_key) : YAML::Node());
      longForm.finish();
    }
    toOverrides(a, all, body, it->second, path);
    out.push_back(a);
  }
  return out;
}

// variants: {NAME: {KEY: VALUE, ...}} or {NAME: {scenarios: [...], set: {KEY: VALUE}}}
std::vector<Axis> parseVariants(const std::string& file, YamlFields& f) {
  return parseAxes(file, f, "variants", "set", [&](Axis& a, YamlFields& all, const YAML::Node& set, const YAML::Node&, const std::string& path) {
    if (!set || set.IsNull()) return;
    if (!set.IsMap()) all.fail(set, path, "expected a mapping of scenario keys to values, e.g. {controller.kp: 25}");
    for (auto kv = set.begin(); kv != set.end(); ++kv)
      a.overrides.push_back({kv->first.Scalar(), YAML::Dump(kv->second), false, file, lineOf(kv->first)});
  });
}

// fault_plans: {NAME: [FAULT, ...]} or {NAME: {scenarios: [...], faults: [...]}}; none = no faults;
// {NAME: {combine: K, from: [...], ...}}: combined plans (expandCombined).
// `section` fault_library takes the same plans, run only inside combinations.
std::vector<Axis> parseFaultPlans(const std::string& file, YamlFields& f, const std::string& section = "fault_plans") {
  return parseAxes(file, f, section, "faults",
                   [&](Axis& a, YamlFields& all, const YAML::Node& faults, const YAML::Node& entry, const std::string& path) {
                     if (faults && faults.IsMap() && faults["combine"]) {
                       if (section != "fault_plans") all.fail(faults, path, "a combination belongs in fault_plans");
                       a.combine.reset(faults);
                       return;
                     }
                     if (!faults || faults.IsNull()) return;
                     if (!faults.IsSequence()) all.fail(faults, path, "expected a list of faults in the scenario's fault syntax");
                     if (a.name == "none" && faults.size() > 0) all.fail(faults, path, "the plan 'none' means no faults");
                     if (faults.size() > 0) a.overrides.push_back({"faults", YAML::Dump(faults), true, file, lineOf(entry)});
                   });
}

// The faults a plan appends (its overrides' `faults` lists, in order).
YAML::Node planFaults(const Axis& a) {
  YAML::Node out(YAML::NodeType::Sequence);
  for (const ScenarioOverride& o : a.overrides) {
    const YAML::Node list = YAML::Load(o.value);
    for (std::size_t i = 0; i < list.size(); ++i) out.push_back(list[i]);
  }
  return out;
}

// {combine: K, from: [PLAN or TYPE, ...], overlap: F, start: S, duration: D,
//  sample: N, sample_seed: X, scenarios: [...]}: every K of `from` (or N of
// them, chosen by sample_seed), one plan each, named NAME-A+B. Each plan's
// first fault starts while the previous plan's first fault is in force, F of
// its window still ahead (start: {overlap: F, with: -n}, the scenario's
// overlapping start; F a number or a distribution, default uniform [0, 1]).
// A fault TYPE stands for that type with its defaults over the window S, D.
std::vector<Axis> expandCombined(const std::string& file, const Axis& combined, const std::vector<Axis>& plans) {
  const std::string path = "fault_plans." + combined.name;
  YamlFields f(file, combined.combine, path);
  const double k_value = f.requiredNumber("combine", 2, 4);
  if (k_value != std::floor(k_value)) f.fail(f.node("combine"), path + ".combine", "expected 2, 3 or 4 plans per combination");
  const std::size_t k = static_cast<std::size_t>(k_value);
  if (!f.has("from")) f.fail(combined.combine, path + ".from", "required key is missing");
  const std::vector<std::string> from = stringList(f, "from");
  const YAML::Node overlap = f.has("overlap") ? f.node("overlap") : YAML::Load("{uniform: [0, 1]}");
  const YAML::Node start = f.node("start"), duration = f.node("duration");
  const double sample = f.number("sample", 0, 1, 1e6);  // 0: every combination
  const std::uint64_t sample_seed = static_cast<std::uint64_t>(f.number("sample_seed", 1, 0, 9007199254740992.0));
  const std::vector<std::string> only = f.has("scenarios") ? stringList(f, "scenarios") : std::vector<std::string>{};
  f.finish();
  const int line = lineOf(combined.combine);
  // Each `from` entry as a plan: its faults and where it applies.
  std::vector<Axis> parts;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const std::string key = path + ".from[" + std::to_string(i) + "]";
    const YAML::Node at = f.node("from").IsSequence() ? f.node("from")[i] : f.node("from");
    if (!seen.insert(from[i]).second) f.fail(at, key, "'" + from[i] + "' is listed twice");
    const auto plan = std::find_if(plans.begin(), plans.end(), [&](const Axis& a) { return a.name == from[i] && !a.isCombination(); });
    Axis part;
    part.name = from[i];
    if (plan != plans.end()) {
      part.overrides = plan->overrides;
      part.only = plan->only;
      if (planFaults(part).size() == 0) f.fail(at, key, "plan '" + from[i] + "' has no faults");
    } else if (const FaultTypeSpec* type = findFaultType(from[i])) {
      if (!start || !duration) f.fail(at, key, "the fault type " + from[i] + " needs the combination's start and duration");
      for (const FaultParamSpec& p : type->params)
        if (p.fallback == p.neutral)
          f.fail(at, key, "the fault type " + from[i] + " does nothing at its defaults (" + p.name + " = " +
                              YAML::Dump(YAML::Node(p.fallback)) + "): name a plan that sets it");
      YAML::Node fault(YAML::NodeType::Map);
      fault["type"] = from[i];
      fault["start"] = start;
      fault["duration"] = duration;
      YAML::Node list(YAML::NodeType::Sequence);
      list.push_back(fault);
      part.overrides.push_back({"faults", YAML::Dump(list), true, file, line});
    } else {
      f.fail(at, key, "'" + from[i] + "' is neither a plan of fault_plans or fault_library nor a fault type");
    }
    parts.push_back(part);
  }
  if (parts.size() < k) f.fail(f.node("from"), path + ".from", "combine: " + std::to_string(k) + " needs at least " + std::to_string(k) + " plans");
  // Every K-subset, in lexicographic order of `from`.
  std::vector<std::vector<std::size_t>> subsets;
  std::vector<std::size_t> idx(k);
  for (std::size_t i = 0; i < k; ++i) idx[i] = i;
  while (true) {
    subsets.push_back(idx);
    std::size_t i = k;
    while (i > 0 && idx[i - 1] == parts.size() - k + i - 1) --i;
    if (i == 0) break;
    ++idx[i - 1];
    for (std::size_t j = i; j < k; ++j) idx[j] = idx[j - 1] + 1;
  }
  if (sample > 0 && sample < static_cast<double>(subsets.size())) {
    // A partial Fisher-Yates shuffle, kept in the combinations' order.
    Rng rng(deriveSeed(sample_seed, "combine/" + combined.name));
    std::vector<std::size_t> order(subsets.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    const std::size_t n = static_cast<std::size_t>(sample);
    for (std::size_t i = 0; i < n; ++i) std::swap(order[i], order[i + static_cast<std::size_t>(rng.uniform() * static_cast<double>(order.size() - i))]);
    order.resize(n);
    std::sort(order.begin(), order.end());
    std::vector<std::vector<std::size_t>> chosen;
    for (std::size_t i : order) chosen.push_back(subsets[i]);
    subsets = chosen;
  }
  std::vector<Axis> out;
  for (const std::vector<std::size_t>& subset : subsets) {
    Axis a;
    a.name = combined.name + "-";
    a.only = only;
    YAML::Node faults(YAML::NodeType::Sequence);
    std::size_t previous = 0;  // the previous plan's fault count
    for (std::size_t j = 0; j < subset.size(); ++j) {
      const Axis& part = parts[subset[j]];
      a.name += (j ? "+" : "") + part.name;
      a.only_each.push_back(part.only);
      const YAML::Node list = planFaults(part);
      for (std::size_t n = 0; n < list.size(); ++n) {
        YAML::Node fault = YAML::Clone(list[n]);
        if (j > 0 && n == 0) {
          YAML::Node overlapping(YAML::NodeType::Map);
          overlapping["overlap"] = YAML::Clone(overlap);
          overlapping["with"] = -static_cast<int>(previous);
          fault["start"] = overlapping;
        }
        faults.push_back(fault);
      }
      previous = list.size();
    }
    a.overrides.push_back({"faults", YAML::Dump(faults), true, file, line});
    out.push_back(a);
  }
  return out;
}

std::string displayPath(const fs::path& p) { return p.lexically_normal().string(); }

// A scenario's robot description for the inputs hash; one that cannot be read
// is its case's error (the case says why), not the campaign file's.
std::string robotText(const std::string& path) {
  try {
    return readRobotDescription(path);
  } catch (const std::exception& e) {
    return std::string("(unreadable: ") + e.what() + ")";
  }
}

// A requirements document (check/requirements.hpp): a top-level `requirements:` list.
bool isRequirementsFile(const std::string& path) {
  try {
    const YAML::Node doc = YAML::LoadFile(path);
    return doc.IsMap() && doc["requirements"] && !doc["name"];
  } catch (const std::exception&) {
    return false;  // not YAML: loadScenario names the problem
  }
}

}  // namespace

Campaign loadCampaign(const std::string& path, const std::string& only_case) {
  const std::string text = readText(path, "campaign file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (!root || !root.IsMap()) throw ScenarioError(path, 0, "", "expected a mapping (name, scenarios, seeds, variants, fault_plans)");
  YamlFields f(path, root, "");
  Campaign c;
  c.path = path;
  c.name = f.text("name", fs::path(path).stem().string());
  if (f.has("margins")) c.margins = parseMargins(path, f);
  if (!f.has("scenarios") && c.margins.empty()) f.fail(root, "scenarios", "required key is missing (or give `margins:`)");
  const std::vector<std::string> patterns = f.has("scenarios") ? stringList(f, "scenarios") : std::vector<std::string>{};
  const std::optional<std::vector<std::uint64_t>> seeds =
      f.has("seeds") ? std::optional(parseSeeds(f)) : std::nullopt;
  std::optional<double> duration;
  if (f.has("duration")) duration = f.number("duration", 0, 0.001, 3600);
  std::optional<double> timeout;
  if (f.has("timeout")) timeout = f.number("timeout", 0, 0.1, 86400 * 7);
  std::vector<Axis> variants = f.has("variants") ? parseVariants(path, f) : std::vector<Axis>{};
  if (variants.empty()) variants.push_back({"default", {}, {}, {}, {}});
  const std::vector<Axis> declared = f.has("fault_plans") ? parseFaultPlans(path, f) : std::vector<Axis>{};
  std::vector<Axis> library = f.has("fault_library") ? parseFaultPlans(path, f, "fault_library") : std::vector<Axis>{};
  std::vector<Axis> plans;
  for (const Axis& a : declared) {
    if (!a.isCombination()) {
      plans.push_back(a);
      continue;
    }
    std::vector<Axis> known = declared;
    known.insert(known.end(), library.begin(), library.end());
    for (Axis& c : expandCombined(path, a, known)) plans.push_back(std::move(c));
  }
  if (plans.empty()) plans.push_back({"none", {}, {}, {}, {}});
  if (f.has("requirements")) {
    c.requirements = displayPath((fs::path(path).parent_path() / f.requiredText("requirements")).string());
    loadRequirements(c.requirements);  // a bad file fails here, naming its own file, line and key
  }
  const std::string judge = f.text("judge", "both");
  if (judge != "both" && judge != "requirements") f.fail(f.node("judge"), "judge", "expected both or requirements, got '" + judge + "'");
  if (judge == "requirements" && c.requirements.empty()) f.fail(f.node("judge"), "judge", "judge: requirements needs a `requirements` file");
  c.judge_criteria = judge == "both";
  f.finish();

  // Scenario files, in the order given; each glob sorted.
  const fs::path dir = fs::path(path).parent_path();
  std::vector<std::string> files;
  std::set<std::string> seen_files;
  const YAML::Node list = root["scenarios"];
  for (std::size_t i = 0; i < patterns.size(); ++i) {
    const std::string pattern = (dir / patterns[i]).string();
    glob_t g{};
    const int rc = glob(pattern.c_str(), 0, nullptr, &g);
    if (rc != 0 || g.gl_pathc == 0) {
      globfree(&g);
      throw ScenarioError(path, lineOf(list.IsSequence() ? list[i] : list), "scenarios[" + std::to_string(i) + "]",
                          "'" + patterns[i] + "' matches no file (looked for " + pattern + ")");
    }
    const bool wildcard = patterns[i].find_first_of("*?[") != std::string::npos;
    for (std::size_t k = 0; k < g.gl_pathc; ++k) {
      const std::string p = displayPath(g.gl_pathv[k]);
      // A wildcard beside the scenarios also matches their requirements file, never a scenario.
      if (wildcard && isRequirementsFile(p)) continue;
      if (seen_files.insert(p).second) files.push_back(p);
    }
    globfree(&g);
  }

  Hasher h;
  h.add(path, text);
  if (!c.requirements.empty()) {
    std::ifstream rq(c.requirements);
    std::stringstream rt;
    rt << rq.rdbuf();
    h.add(c.requirements, rt.str());
  }
  std::map<std::string, std::string> names;  // scenario name -> file
  for (const std::string& file : files) {
    const Scenario plain = loadScenario(file);
    h.add(file, plain.text);
    h.add(plain.robot, robotText(plain.robot));  // a changed URDF is changed inputs too
    if (names.count(plain.name))
      throw ScenarioError(path, lineOf(list), "scenarios",
                          "two scenario files are named '" + plain.name + "': " + names[plain.name] + " and " + file);
    names[plain.name] = file;
    for (const Axis& v : variants) {
      if (!v.appliesTo(plain.name)) continue;
      for (const Axis& p : plans) {
        if (!p.appliesTo(plain.name)) continue;
        LoadOptions lo;
        lo.overrides = v.overrides;
        lo.overrides.insert(lo.overrides.end(), p.overrides.begin(), p.overrides.end());
        const std::string prefix = plain.name + "." + v.name + "." + p.name + ".s";
        if (!only_case.empty() && only_case.rfind(prefix, 0) != 0) continue;  // a case's own process needs only its case
        // Validates the overrides on this scenario (file, line and key on error).
        const Scenario with = loadScenario(file, lo);
        const double length = duration ? *duration : toSeconds(with.duration);
        for (std::uint64_t seed : seeds ? *seeds : std::vector<std::uint64_t>{plain.seed}) {
          CampaignCase cc;
          cc.scenario_path = file;
          cc.scenario_name = plain.name;
          cc.seed = seed;
          cc.variant = v.name;
          cc.fault_plan = p.name;
          cc.overrides = lo.overrides;
          cc.duration_s = duration;
          cc.timeout_s = timeout ? *timeout : defaultTimeout(length);
          cc.length_s = length;
          cc.id = prefix + std::to_string(seed);
          c.cases.push_back(cc);
        }
      }
    }
  }
  for (const CampaignMargin& m : c.margins) {
    const Scenario s = loadScenario(m.search.scenario_path);
    h.add(m.search.scenario_path, s.text);
    h.add(s.robot, robotText(s.robot));
  }
  if (c.cases.empty() && c.margins.empty() && only_case.empty())
    throw ScenarioError(path, 0, "", "the campaign has no cases (every variant or fault plan excludes every scenario)");
  c.inputs_hash = h.hex();
  h.watch(c);
  c.all_cases = c.cases.size();
  return c;
}

std::string changedInputFile(const Campaign& c) {
  for (const auto& [path, digest] : c.input_files)
    if (fileDigest(path) != digest) return path;
  return "";
}

void sampleCases(Campaign& c, std::size_t n, std::uint64_t seed) {
  if (!c.all_cases) c.all_cases = c.cases.size();
  if (n >= c.cases.size()) return;
  std::vector<std::size_t> order(c.cases.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  Rng rng(deriveSeed(seed, "sample/" + c.name));
  for (std::size_t i = 0; i < n; ++i)
    std::swap(order[i], order[i + static_cast<std::size_t>(rng.uniform() * static_cast<double>(order.size() - i))]);
  order.resize(n);
  std::sort(order.begin(), order.end());
  std::vector<CampaignCase> kept;
  for (std::size_t i : order) kept.push_back(c.cases[i]);
  c.cases = std::move(kept);
}

Campaign goldenCampaign(const std::string& manifest_path) {
  const Manifest m = loadManifest(manifest_path);
  if (m.entries.empty()) throw ScenarioError(manifest_path, 0, "", "no goldens in the manifest");
  Campaign c;
  c.name = "goldens";
  Hasher h;
  h.add(manifest_path, readText(manifest_path, "golden manifest"));
  // Scenario paths in the manifest are relative to the repository: the manifest's parent folder.
  const fs::path dir = fs::path(manifest_path).parent_path();
  for (const GoldenEntry& e : m.entries) {
    CampaignCase cc;
    cc.scenario_path = displayPath(dir / ".." / e.scenario);
    const Scenario s = loadScenario(cc.scenario_path);
    h.add(cc.scenario_path, s.text);
    h.add(s.robot, robotText(s.robot));
    cc.scenario_name = s.name;
    cc.seed = e.seed;
    cc.variant = "default";
    cc.fault_plan = "none";
    if (e.duration_s > 0) cc.duration_s = e.duration_s;
    cc.length_s = e.duration_s > 0 ? e.duration_s : toSeconds(s.duration);
    cc.timeout_s = defaultTimeout(cc.length_s);
    cc.golden = displayPath(dir / e.log);
    cc.id = "golden." + fs::path(e.log).stem().string();
    c.cases.push_back(cc);
  }
  c.inputs_hash = h.hex();
  h.watch(c);
  return c;
}

}  // namespace terrace
