#pragma once
// terrace calibrate: latency models fitted from measured compute. Each log's
// profile record (terrace.profile, outside the hash chain) holds the
// quantiles of every task's measured compute per release; a task's model is
// the quantile average over the logs weighted by their release counts
// (Vincentization), times `scale` (a slower target computer: 1.8). A
// scenario's `timing: {file: ...}` draws its latencies from them.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace terrace {

// exit_code: 2 (bad usage or input) or 3 (a log that cannot be read or is corrupt).
struct CalibrateError : std::runtime_error {
  CalibrateError(int code, const std::string& what) : std::runtime_error(what), exit_code(code) {}
  int exit_code;
};

struct TaskCalibration {
  std::string task;
  std::uint64_t samples = 0;          // releases measured, over every log
  std::vector<double> quantiles_ms;   // at kProfileQuantiles, scaled
  double at(double p) const;          // the quantile at p, one of kProfileQuantiles
};

struct CalibrationSource {
  std::string path, hash, cpu_model, scenario;  // the computer the compute was measured on
};

struct Calibration {
  std::vector<CalibrationSource> sources;
  double scale = 1.0;
  std::vector<TaskCalibration> tasks;
  // The timing file a scenario names (engine/scenario: timing.file).
  std::string yaml() const;
};

// The tasks `terrace calibrate` fits by default: those the stack models with a latency.
inline const std::vector<std::string> kCalibratedTasks = {"cameras", "perception", "mpc", "controller"};

Calibration calibrate(const std::vector<std::string>& logs, const std::vector<std::string>& tasks, double scale);

}  // namespace terrace
