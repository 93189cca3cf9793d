// terrace run: one closed-loop run of a scenario, recorded and summarised.
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "logs/signature.hpp"
#include "run/run.hpp"

namespace terrace {

std::vector<ScenarioOverride> parseSetOptions(const std::vector<std::string>& sets, const std::vector<std::string>& faults,
                                              const std::string& order) {
  std::vector<ScenarioOverride> out;
  std::size_t next_set = 0, next_fault = 0;
  const auto set = [&](const std::string& s) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw RunError(kExitBadInput, "--set '" + s + "': expected KEY=VALUE (e.g. controller.kp=25)");
    out.push_back({s.substr(0, eq), s.substr(eq + 1), false, "", 0});
  };
  // In the order given ('s' a --set, 'f' a --fault), then whatever the order does not cover.
  for (const char c : order) {
    if (c == 's' && next_set < sets.size()) set(sets[next_set++]);
    if (c == 'f' && next_fault < faults.size()) out.push_back({"faults", "[" + faults[next_fault++] + "]", true, "", 0});
  }
  for (; next_set < sets.size(); ++next_set) set(sets[next_set]);
  for (; next_fault < faults.size(); ++next_fault) out.push_back({"faults", "[" + faults[next_fault] + "]", true, "", 0});
  return out;
}

int runCommand(const RunOptions& o) {
  RunRequest rq;
  rq.scenario_path = o.scenario;
  rq.load.seed = o.seed;
  rq.duration_s = o.duration_s;
  rq.record = o.record;
  rq.recorder.compression = o.compression == "none" ? mcap::Compression::None : mcap::Compression::Zstd;
  rq.recorder.zstd_level = o.zstd_level;
  rq.recorder.digest_only = o.digest_only;
  rq.snapshot_at_s = o.snapshot_at_s;
  rq.snapshot = o.snapshot;
  rq.resume = o.resume;
  rq.concurrency = o.serial || o.concurrency == "none" ? Concurrency::None : o.concurrency == "loops" ? Concurrency::Loops : Concurrency::All;
  const bool progress = !o.quiet && isatty(STDERR_FILENO);
  if (progress)
    rq.progress = [](const Scenario& s, Time now, Time end) {
      std::fprintf(stderr, "\r[terrace run] %s  %.1f / %.1f s", s.name.c_str(), toSeconds(now), toSeconds(end));
    };
  if (!o.sign.empty()) {
    try {
      loadKey(o.sign);  // a bad key file fails before the run, not after it
    } catch (const SignatureError& e) {
      std::cerr << "terrace run: --sign: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  RunResult r;
  try {
    rq.load.overrides = parseSetOptions(o.sets, o.faults, o.override_order);
    r = runScenario(rq);
  } catch (const RunError& e) {
    std::cerr << "terrace run: " << e.what() << "\n";
    return e.exit_code;
  }
  if (progress) std::fprintf(stderr, "\n");
  if (!o.quiet) {
    std::string failed;
    for (const CriterionResult& c : r.criteria)
      if (!c.passed) failed += (failed.empty() ? "" : ",") + c.name;
    std::printf("%s seed=%llu sim=%.2fs wall=%.2fs rtf=%.1fx fell=%s passed=%s%s base=[%.3f, %.3f, %.3f] hash=%s%s%s\n",
                r.scenario.name.c_str(), static_cast<unsigned long long>(r.scenario.seed), toSeconds(r.simulated), r.wall_s,
                r.wall_s > 0 ? toSeconds(r.simulated) / r.wall_s : 0.0, r.fell ? "yes" : "no", r.passed ? "yes" : "no",
                failed.empty() ? "" : (" failed=" + failed).c_str(), r.final_base_position[0], r.final_base_position[1],
                r.final_base_position[2], r.hash.c_str(), o.record.empty() ? "" : " log=", o.record.c_str());
  }
  if (!o.summary_json.empty()) {
    try {
      writeFileAtomically(o.summary_json, r.summary_json + "\n");
    } catch (const std::exception& e) {
      std::cerr << "terrace run: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  if (!o.sign.empty()) {
    if (const int rc = signCommand(o.record, o.sign, ""); rc != kExitOk) return rc;
  }
  // A run that falls or fails a criterion fails the job that ran it (a CI step, a script).
  return r.passed ? kExitOk : kExitDiffers;
}

}  // namespace terrace
