#include "trial/trial.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/exit_code.hpp"
#include "engine/core/number_text.hpp"
#include "logs/log_file.hpp"
#include "process/child_process.hpp"
#include "run/json.hpp"
#include "run/run.hpp"

namespace terrace {
namespace fs = std::filesystem;

std::string faultYaml(const FaultSpec& f) {
  std::string s = "{type: " + f.type + ", target: " + f.target + ", start: " + secondsText(f.start) +
                  ", duration: " + secondsText(f.duration);
  if (!f.params.empty()) {
    s += ", parameters: {";
    for (std::size_t i = 0; i < f.params.size(); ++i) {
      const auto& [name, v] = f.params[i];
      s += (i ? ", " : "") + name + ": ";
      if (v.size() == 1) {
        s += shortestText(v[0]);
      } else {
        s += "[";
        for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + shortestText(v[k]);
        s += "]";
      }
    }
    s += "}";
  }
  return s + "}";
}

std::string faultPlanYaml(const std::vector<FaultSpec>& plan) {
  std::string s = "[";
  for (std::size_t i = 0; i < plan.size(); ++i) s += (i ? ", " : "") + faultYaml(plan[i]);
  return s + "]";
}

std::string TrialCase::reproduce() const { return runCommandLine(scenario_path, seed, duration_s, overrides); }

bool TrialResult::fails(const std::string& what) const {
  for (const std::string& f : failed)
    if (f == what) return true;
  return false;
}

std::optional<double> TrialResult::robustness(const std::string& id) const {
  for (const RequirementResult& r : requirements)
    if (r.id == id && r.has_robustness) return r.robustness;
  return std::nullopt;
}

ScratchDir::ScratchDir(const std::string& prefix) {
  path_ = (fs::temp_directory_path() / (prefix + ".XXXXXX")).string();
  if (!mkdtemp(path_.data())) throw TrialError("cannot make a temporary folder for " + prefix, kExitInternal);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

TrialRunner::TrialRunner(std::string work_dir, const std::string& requirements, double timeout_s, std::string concurrency)
    : work_(std::move(work_dir)), requirements_path_(requirements), concurrency_(std::move(concurrency)), timeout_s_(timeout_s) {
  if (!requirements.empty()) requirements_ = loadRequirements(requirements);
}

TrialResult TrialRunner::run(const TrialCase& c, int slot) const {
  const std::string base = (fs::path(work_) / ("trial" + std::to_string(slot))).string();
  const std::string summary = base + ".json", log = base + ".mcap";
  std::remove(summary.c_str());
  std::remove(log.c_str());
  // The same binary as this one ("terrace" in the reproducible command line), by its
  // /proc entry: it stays this binary when a rebuild replaces the file mid-search.
  const std::string self = "/proc/" + std::to_string(getpid()) + "/exe";
  const std::string command = c.reproduce();
  const std::string cmd = self + command.substr(std::string("terrace").size()) + " --quiet --concurrency " + concurrency_ + " --summary-json " +
                          shellQuote(summary) + (requirements_path_.empty() ? "" : " --record " + shellQuote(log));
  RunChildOptions ro;
  ro.timeout_s = timeout_s_;
  const ChildResult r = runChild({"/bin/sh", "-c", cmd}, ro);
  ++runs_;
  if (r.interrupted) throw TrialError("interrupted", kExitInternal);
  TrialResult out;
  if (r.timed_out) {
    out.failed.push_back("timeout");
  } else if (r.code >= 128) {
    out.failed.push_back("crash");
  } else if (r.code != 0 && r.code != 1) {
    throw TrialError("a trial could not run (" + r.describe() + "): " + r.out.substr(0, 400) + "\n  " + command, r.code);
  } else {
    std::ifstream in(summary);
    std::stringstream text;
    text << in.rdbuf();
    const auto doc = parseJson(text.str());
    if (!doc) throw TrialError("a trial wrote no summary (" + summary + ")", kExitInternal);
    if (const JsonValue* cs = doc->get("criteria"))
      for (const JsonValue& cr : cs->items)
        if (!cr.flag("passed")) out.failed.push_back(cr.str("name"));
    if (!requirements_path_.empty()) {
      const auto l = LogFile::load(log);
      out.requirements = checkRequirements(*l, requirements_);
      for (const RequirementResult& q : out.requirements)
        if (q.verdict == Verdict::kFail) out.failed.push_back(q.id);
    }
  }
  std::remove(log.c_str());
  std::remove(summary.c_str());
  return out;
}

}  // namespace terrace
