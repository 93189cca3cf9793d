#pragma once
// The scenario's pass/fail criteria (`criteria:`), evaluated by the run itself
// from the simulator's ground truth and contacts. Each criterion type is one
// class in criteria.cpp's table; its figures live in one state struct that a
// snapshot writes once.
#include <Eigen/Core>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/time.hpp"
#include "engine/scenario/scenario.hpp"

namespace terrace {

class ArchiveWriter;
class ArchiveReader;

struct CriterionResult {
  std::string name, type;
  bool passed = false;
  std::optional<double> value;  // none: nothing to measure (e.g. goal not reached)
  double limit = 0.0;
  std::string detail;
  // False when the run ended before the criterion could be judged (a goal
  // deadline or an evaluation window after the end of a shortened run): it
  // then passes, and says so in `detail`.
  bool judged = true;
};

// What the criteria see at each ground-truth sample.
struct CriteriaSample {
  Time t = 0;
  double x = 0.0, y = 0.0;                              // trunk, world frame [m]
  double forward_velocity = 0.0, lateral_velocity = 0.0;  // heading frame [m/s]
  double yaw_rate = 0.0;                                // world z [rad/s]
  double height_above_terrain = 0.0;                    // trunk origin [m]
  const CommandPoint* command = nullptr;                // the one in force, if any
};

struct FallStatus {
  bool fell = false;
  Time at = -1;
  std::string reason;
};

// A criterion's running figures: one struct for every type.
struct CriterionState {
  double peak = 0.0, sum = 0.0, best = 1e300;
  std::uint64_t count = 0;
  Time at = -1;
  std::string what;
  bool located = false;                 // `where` holds the event's world position
  std::array<double, 3> where{0, 0, 0};
  Time segment = -1;          // the command (by start time) the average belongs to
  std::vector<double> ring;   // moving-average window, `components` values per sample
  std::uint64_t ring_next = 0, ring_fill = 0;
  // Snapshot state (engine/core/archive.hpp); the ring has the size the
  // criterion's spec gives it, which a load checks.
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.peak, s.sum, s.best, s.count, s.at, s.what, s.located, s.where, s.segment);
    a.f64s(s.ring.data(), s.ring.size());
    a(s.ring_next, s.ring_fill);
  }
};

class Criterion {
 public:
  explicit Criterion(const CriterionSpec& spec) : spec_(spec) {}
  virtual ~Criterion() = default;
  virtual void sample(const CriteriaSample&) {}
  // `where`: the first contact point (world), when known.
  virtual void contactBegan(Time, const std::string& /*link*/, const Eigen::Vector3d* /*where*/) {}
  // `end`: the logical time the run ended.
  virtual CriterionResult result(const FallStatus& fall, Time end) const = 0;

  const CriterionSpec& spec() const { return spec_; }
  CriterionState& state() { return state_; }
  const CriterionState& state() const { return state_; }

 protected:
  CriterionResult base() const;
  CriterionResult notJudged(CriterionResult r, Time end, const char* what) const;
  CriterionSpec spec_;
  CriterionState state_;
};

class CriteriaMonitor {
 public:
  // `watched_links`: the robot links other than feet that can touch the terrain.
  CriteriaMonitor(const Scenario& scenario, std::vector<std::string> watched_links);

  void sample(const CriteriaSample& s);
  // After each physics step: which watched links touch the terrain now.
  // `where` (optional): each link's first contact point, world frame.
  void contacts(Time t, const std::vector<bool>& touching, const std::vector<Eigen::Vector3d>& where = {});
  std::vector<CriterionResult> evaluate(const FallStatus& fall, Time end) const;

  // Snapshot state (engine/core/archive.hpp): each criterion's and which
  // links touch. Defined in criteria.cpp: a load checks both counts against
  // this scenario's.
  template <class A, class S>
  static void fields(A& a, S& monitor);

 private:
  std::vector<std::unique_ptr<Criterion>> criteria_;
  std::vector<std::string> links_;
  std::vector<bool> touching_;
};

bool allPassed(const std::vector<CriterionResult>& results);

}  // namespace terrace
