#pragma once
// Snapshots: the full state of a run at logical time T — the scenario and
// robot it runs (as text), the clock and task releases, the bus with messages in
// flight, ODE bodies and its random seed, every generator, every component's
// state and the recorder's hash chain — so a resumed run continues bit-exactly.
#include <string>

#include "engine/harness/simulation.hpp"
#include "logs/recorder.hpp"

namespace terrace {

struct SnapshotError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr int kSnapshotFormatVersion = 8;

struct SnapshotHeader {
  std::string scenario_path, scenario_text, robot_path, robot_text;
  std::string timing_text;  // the scenario's timing.file ("" none)
  std::uint64_t seed = 0;
  Time duration = 0;
  Time time = 0;
  KeyValues platform;
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.scenario_path, s.scenario_text, s.robot_path, s.robot_text, s.timing_text, s.seed, s.duration, s.time, s.platform);
  }
};

// Writes atomically (temporary file, then rename).
void writeSnapshot(const std::string& path, const SnapshotHeader& header, const Simulation& sim, Recorder& recorder);

class SnapshotFile {
 public:
  // Reads the header; throws SnapshotError naming the file and what is wrong.
  explicit SnapshotFile(const std::string& path);
  const SnapshotHeader& header() const { return header_; }
  // Restores the state into a simulation built from header()'s scenario.
  void restore(Simulation& sim, Recorder& recorder) const;

 private:
  std::string path_, bytes_;
  SnapshotHeader header_;
};

}  // namespace terrace
