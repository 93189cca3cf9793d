#pragma once
// Measured compute time per task, for reporting only (the run summary's
// `timing`). This is the one place in the engine that reads a clock, and its
// readings never flow back into the simulation.
#include <array>
#include <chrono>
#include <string>
#include <vector>

namespace terrace {

// The quantiles a profile records per task (the log's terrace.profile), from
// which `terrace calibrate` fits latency models.
inline constexpr std::array<double, 12> kProfileQuantiles = {0.0, 0.01, 0.05, 0.1, 0.25, 0.5, 0.75, 0.9, 0.95, 0.99, 0.999, 1.0};

struct TimingStats {
  std::string name;
  std::size_t count = 0;
  double median_ms = 0.0;
  double p99_ms = 0.0;
  double total_ms = 0.0;
  std::vector<double> quantiles_ms;  // at kProfileQuantiles (nearest rank, without the first release); empty without samples
};

// A list of numbers as a profile record holds it: shortest text, space-separated.
std::string numberList(const std::vector<double>& v);
// Reads numberList's text back; false on anything else.
bool parseNumberList(const std::string& text, std::vector<double>& out);

class Profiler {
 public:
  int id(const std::string& name);
  void add(int id, double ms) { samples_[id].push_back(ms); }
  std::vector<TimingStats> stats() const;  // in id order

  static double nowMs() {
    using namespace std::chrono;
    return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
  }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> samples_;
};

class ScopedTimer {
 public:
  ScopedTimer(Profiler* p, int id) : p_(p), id_(id), t0_(p && id >= 0 ? Profiler::nowMs() : 0.0) {}
  ~ScopedTimer() {
    if (p_ && id_ >= 0) p_->add(id_, Profiler::nowMs() - t0_);
  }

 private:
  Profiler* p_;
  int id_;
  double t0_;
};

}  // namespace terrace
