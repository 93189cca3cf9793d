#include "calibrate/calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/core/number_text.hpp"
#include "engine/core/profiler.hpp"
#include "logs/log_file.hpp"

namespace terrace {
namespace {

// A YAML scalar that reads back as the same string.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

double TaskCalibration::at(double p) const {
  const auto it = std::find(kProfileQuantiles.begin(), kProfileQuantiles.end(), p);
  if (it == kProfileQuantiles.end()) throw std::invalid_argument("calibrate: no quantile at p = " + shortestText(p));
  return quantiles_ms[static_cast<std::size_t>(it - kProfileQuantiles.begin())];
}

Calibration calibrate(const std::vector<std::string>& logs, const std::vector<std::string>& tasks, double scale) {
  if (logs.empty()) throw CalibrateError(2, "no log given");
  if (!(scale > 0.0) || scale > 1000.0) throw CalibrateError(2, "--scale must be in (0, 1000], found " + shortestText(scale));
  Calibration c;
  c.scale = scale;
  struct Pool {
    std::uint64_t samples = 0;
    std::vector<double> weighted;  // sum over logs of count * quantile
  };
  std::map<std::string, Pool> pools;
  for (const std::string& path : logs) {
    std::unique_ptr<LogFile> log;
    try {
      log = LogFile::load(path, false);
    } catch (const std::exception& e) {
      throw CalibrateError(3, e.what());
    }
    if (!log->complete()) throw CalibrateError(3, log->problem().describe(path));
    if (!log->metadata("terrace.profile")) throw CalibrateError(2, path + ": no terrace.profile record (a log from `terrace run` has one)");
    const auto profiled = [&](const std::string& key) { return log->metadataValue("terrace.profile", key); };
    std::vector<double> p;
    if (!parseNumberList(profiled("quantile_p"), p) ||
        !std::equal(p.begin(), p.end(), kProfileQuantiles.begin(), kProfileQuantiles.end()))
      throw CalibrateError(2, path + ": terrace.profile has no quantiles at this build's quantile_p (recorded by an older terrace)");
    c.sources.push_back({path, log->hash(), log->metadataValue("terrace.fingerprint", "cpu_model"),
                         log->metadataValue("terrace.run", "scenario_path")});
    for (const std::string& task : tasks) {
      const std::string count = profiled(task + ".count");
      std::vector<double> q;
      if (count.empty() || count == "0") continue;
      if (!parseNumberList(profiled(task + ".quantiles_ms"), q) || q.size() != kProfileQuantiles.size())
        throw CalibrateError(2, path + ": terrace.profile: " + task + ".quantiles_ms is not " + std::to_string(kProfileQuantiles.size()) + " numbers");
      const std::uint64_t n = std::stoull(count);
      Pool& pool = pools[task];
      pool.weighted.resize(q.size(), 0.0);
      for (std::size_t k = 0; k < q.size(); ++k) pool.weighted[k] += static_cast<double>(n) * q[k];
      pool.samples += n;
    }
  }
  for (const std::string& task : tasks) {
    const auto it = pools.find(task);
    if (it == pools.end()) throw CalibrateError(2, "no log measured task '" + task + "' (a run with cameras and perception measures every default task)");
    TaskCalibration t;
    t.task = task;
    t.samples = it->second.samples;
    for (double w : it->second.weighted) t.quantiles_ms.push_back(w / static_cast<double>(t.samples) * scale);
    c.tasks.push_back(t);
  }
  return c;
}

std::string Calibration::yaml() const {
  std::string o =
      "# Latency models from measured compute (terrace calibrate): per task, the\n"
      "# quantiles of its compute time per release, averaged over the logs below\n"
      "# weighted by their releases, times `scale`. A scenario draws from them\n"
      "# with `timing: {file: THIS_FILE}` (its own timing entries override).\n"
      "calibrated_from:\n";
  for (const CalibrationSource& s : sources)
    o += "  - {log: " + quoted(s.path) + ", hash: " + s.hash + ", cpu: " + quoted(s.cpu_model) + ", scenario: " + quoted(s.scenario) + "}\n";
  o += "scale: " + shortestText(scale) + "\ntasks:\n";
  for (const TaskCalibration& t : tasks) {
    o += "  " + t.task + ":\n    samples: " + std::to_string(t.samples) + "\n    latency_quantiles_ms: [";
    for (std::size_t k = 0; k < t.quantiles_ms.size(); ++k) {
      // Rounded to 1 µs (rounding keeps non-decreasing values non-decreasing).
      o += (k ? ", [" : "[") + shortestText(kProfileQuantiles[k]) + ", " + shortestText(std::round(t.quantiles_ms[k] * 1e3) / 1e3) + "]";
    }
    o += "]\n";
  }
  return o;
}

}  // namespace terrace
