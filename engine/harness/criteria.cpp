#include "engine/harness/criteria.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

#include "engine/core/archive.hpp"

namespace terrace {
namespace {

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

class NoFall : public Criterion {
 public:
  using Criterion::Criterion;
  CriterionResult result(const FallStatus& fall, Time) const override {
    CriterionResult r = base();
    r.value = fall.fell ? 1.0 : 0.0;
    r.passed = !fall.fell;
    r.detail = fall.fell ? fall.reason + fmt(" at %.3f s", toSeconds(fall.at)) : "did not fall";
    return r;
  }
};

// The trunk's (x, y) inside the region before max_time (the limit).
class Goal : public Criterion {
 public:
  using Criterion::Criterion;
  void sample(const CriteriaSample& s) override {
    const double d = distance(s.x, s.y);
    if (d < state_.best) state_.best = d;
    if (d == 0.0 && state_.at < 0) state_.at = s.t;
  }
  CriterionResult result(const FallStatus&, Time end) const override {
    CriterionResult r = base();
    if (state_.at < 0 && toSeconds(end) < spec_.limit) return notJudged(r, end, "max_time");
    if (state_.at >= 0) r.value = toSeconds(state_.at);
    r.passed = state_.at >= 0 && toSeconds(state_.at) <= spec_.limit;
    r.detail = state_.at >= 0 ? fmt("reached at %.3f s (limit %.3f s)", toSeconds(state_.at), spec_.limit)
                              : fmt("not reached; closest %.3f m away", state_.best);
    return r;
  }

 private:
  // 0 inside; else the distance to the bounds box, or to the polygon.
  double distance(double x, double y) const {
    const double dx = std::max({spec_.x_min - x, 0.0, x - spec_.x_max});
    const double dy = std::max({spec_.y_min - y, 0.0, y - spec_.y_max});
    double d = std::hypot(dx, dy);
    if (spec_.polygon.empty()) return d;
    bool inside = false;
    double edge = 1e300;
    const auto& p = spec_.polygon;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
      if ((p[i][1] > y) != (p[j][1] > y) && x < (p[j][0] - p[i][0]) * (y - p[i][1]) / (p[j][1] - p[i][1]) + p[i][0])
        inside = !inside;
      const double ex = p[j][0] - p[i][0], ey = p[j][1] - p[i][1];
      const double len2 = ex * ex + ey * ey;
      const double u = len2 > 0 ? std::clamp(((x - p[i][0]) * ex + (y - p[i][1]) * ey) / len2, 0.0, 1.0) : 0.0;
      edge = std::min(edge, std::hypot(x - p[i][0] - u * ex, y - p[i][1] - u * ey));
    }
    return std::max(d, inside ? 0.0 : edge);
  }
};

// Onsets of contact between the terrain and the trunk, thighs or shanks.
class NoTrunkContact : public Criterion {
 public:
  using Criterion::Criterion;
  void contactBegan(Time t, const std::string& link, const Eigen::Vector3d* where) override {
    if (state_.count++ == 0) {
      state_.at = t;
      state_.what = link;
      state_.located = where != nullptr;
      if (where) state_.where = {where->x(), where->y(), where->z()};
    }
  }
  CriterionResult result(const FallStatus&, Time) const override {
    CriterionResult r = base();
    r.value = static_cast<double>(state_.count);
    r.passed = static_cast<double>(state_.count) <= spec_.limit;
    r.detail = state_.count == 0 ? "no contact"
                                 : std::to_string(state_.count) + " contact(s), the first of " + state_.what +
                                       fmt(" at %.3f s", toSeconds(state_.at)) +
                                       (state_.located ? fmt(", at (%.3f, %.3f, %.3f) m", state_.where[0], state_.where[1], state_.where[2])
                                                       : std::string());
    return r;
  }
};

// A tracking error, sampled inside [from, until] once `settle` has passed since
// the command in force began, averaged over `average` seconds of samples of
// that command: the largest magnitude (max) or the root mean square (rms). The
// magnitude of the averaged components is Euclidean, or their largest absolute
// value (`worst_component`: each component is judged on its own).
class TrackingError : public Criterion {
 public:
  TrackingError(const CriterionSpec& spec, int components, bool rms, bool worst_component, double sample_rate_hz,
                std::function<void(const CriteriaSample&, double*)> error, const char* unit)
      : Criterion(spec),
        components_(components),
        rms_(rms),
        worst_component_(worst_component),
        error_(std::move(error)),
        unit_(unit),
        rate_(sample_rate_hz) {
    window_ = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(spec.average * sample_rate_hz)));
    state_.ring.assign(window_ * components_, 0.0);
  }
  void sample(const CriteriaSample& s) override {
    const bool in_window = s.t >= spec_.from && (spec_.until < 0 || s.t <= spec_.until);
    if (!in_window || !s.command || s.t < s.command->t + fromSeconds(spec_.settle)) {
      state_.ring_fill = 0;
      return;
    }
    if (state_.segment != s.command->t) {
      state_.segment = s.command->t;
      state_.ring_fill = 0;
    }
    double* slot = &state_.ring[(state_.ring_next % window_) * components_];
    error_(s, slot);
    ++state_.ring_next;
    if (++state_.ring_fill < window_) return;
    state_.ring_fill = window_;
    double sq = 0.0;
    for (int c = 0; c < components_; ++c) {
      double mean = 0.0;
      for (std::uint64_t k = 0; k < window_; ++k) mean += state_.ring[k * components_ + c];
      mean /= static_cast<double>(window_);
      sq = worst_component_ ? std::max(sq, mean * mean) : sq + mean * mean;
    }
    const double e = std::sqrt(sq);
    state_.sum += sq;
    ++state_.count;
    if (e > state_.peak || state_.at < 0) {
      state_.peak = e;
      state_.at = s.t;
    }
  }
  CriterionResult result(const FallStatus& fall, Time end) const override {
    CriterionResult r = base();
    if (state_.count == 0) {
      // A window the run never reached; after a fall it is a failure.
      if (!fall.fell) return notJudged(r, end, "evaluation window");
      r.detail = "no sample in the evaluation window";
      return r;
    }
    const double v = rms_ ? std::sqrt(state_.sum / static_cast<double>(state_.count)) : state_.peak;
    r.value = v;
    r.passed = v <= spec_.limit;
    r.detail = rms_ ? fmt("rms over %.2f s of samples", static_cast<double>(state_.count) / rate_) + " (" + unit_ + ")"
                    : fmt("largest at %.3f s", toSeconds(state_.at)) + " (" + unit_ + ")";
    return r;
  }
 private:
  int components_;
  bool rms_, worst_component_;
  std::function<void(const CriteriaSample&, double*)> error_;
  const char* unit_;
  double rate_;
  std::uint64_t window_ = 1;
};

using Factory = std::function<std::unique_ptr<Criterion>(const CriterionSpec&, const Scenario&)>;

std::unique_ptr<Criterion> tracking(const CriterionSpec& c, const Scenario& s, int components, bool rms,
                                    std::function<void(const CriteriaSample&, double*)> error, const char* unit,
                                    bool worst_component = false) {
  return std::make_unique<TrackingError>(c, components, rms, worst_component, s.ground_truth_rate_hz, std::move(error),
                                         unit);
}

void heightError(const CriteriaSample& s, double* e) { e[0] = s.height_above_terrain - s.command->base_height; }
void velocityError(const CriteriaSample& s, double* e) {
  e[0] = s.forward_velocity - s.command->vx;
  e[1] = s.lateral_velocity - s.command->vy;
}
void yawRateError(const CriteriaSample& s, double* e) { e[0] = s.yaw_rate - s.command->yaw_rate; }
// Forward, lateral and yaw-rate errors as fractions of their commands; a
// component commanded at zero is not judged (its absolute error is the other
// criteria's business). Averaging a fraction is averaging the error, since a
// window never mixes two commands.
void relativeTrackingError(const CriteriaSample& s, double* e) {
  const double measured[3] = {s.forward_velocity, s.lateral_velocity, s.yaw_rate};
  const double commanded[3] = {s.command->vx, s.command->vy, s.command->yaw_rate};
  for (int i = 0; i < 3; ++i)
    e[i] = std::fabs(commanded[i]) > 1e-9 ? (measured[i] - commanded[i]) / std::fabs(commanded[i]) : 0.0;
}

// One row per criterion type of kCriterionTypes (engine/scenario).
const std::map<std::string, Factory>& factories() {
  static const std::map<std::string, Factory> table = {
      {"no_fall", [](const CriterionSpec& c, const Scenario&) { return std::make_unique<NoFall>(c); }},
      {"goal", [](const CriterionSpec& c, const Scenario&) { return std::make_unique<Goal>(c); }},
      {"no_trunk_contact", [](const CriterionSpec& c, const Scenario&) { return std::make_unique<NoTrunkContact>(c); }},
      {"max_base_height_error",
       [](const CriterionSpec& c, const Scenario& s) { return tracking(c, s, 1, false, heightError, "m"); }},
      {"max_velocity_rms_error",
       [](const CriterionSpec& c, const Scenario& s) { return tracking(c, s, 2, true, velocityError, "m/s"); }},
      {"max_velocity_error",
       [](const CriterionSpec& c, const Scenario& s) { return tracking(c, s, 2, false, velocityError, "m/s"); }},
      {"max_yaw_rate_error",
       [](const CriterionSpec& c, const Scenario& s) { return tracking(c, s, 1, false, yawRateError, "rad/s"); }},
      {"max_relative_tracking_error",
       [](const CriterionSpec& c, const Scenario& s) {
         return tracking(c, s, 3, false, relativeTrackingError, "fraction of the command", true);
       }},
  };
  return table;
}

}  // namespace

CriterionResult Criterion::notJudged(CriterionResult r, Time end, const char* what) const {
  r.judged = false;
  r.passed = true;
  r.detail = fmt("not judged: the run ended at %.3f s, before its ", toSeconds(end)) + what;
  return r;
}

CriterionResult Criterion::base() const {
  CriterionResult r;
  r.name = spec_.name;
  r.type = spec_.type;
  r.limit = spec_.limit;
  return r;
}

CriteriaMonitor::CriteriaMonitor(const Scenario& scenario, std::vector<std::string> watched_links)
    : links_(std::move(watched_links)), touching_(links_.size(), false) {
  for (const CriterionSpec& c : scenario.criteria) {
    const auto it = factories().find(c.type);
    if (it == factories().end()) throw std::logic_error("criterion type '" + c.type + "' has no implementation");
    criteria_.push_back(it->second(c, scenario));
  }
}

void CriteriaMonitor::sample(const CriteriaSample& s) {
  for (auto& c : criteria_) c->sample(s);
}

void CriteriaMonitor::contacts(Time t, const std::vector<bool>& touching, const std::vector<Eigen::Vector3d>& where) {
  for (std::size_t i = 0; i < links_.size() && i < touching.size(); ++i) {
    if (touching[i] && !touching_[i])
      for (auto& c : criteria_) c->contactBegan(t, links_[i], i < where.size() ? &where[i] : nullptr);
    touching_[i] = touching[i];
  }
}

std::vector<CriterionResult> CriteriaMonitor::evaluate(const FallStatus& fall, Time end) const {
  std::vector<CriterionResult> out;
  for (const auto& c : criteria_) out.push_back(c->result(fall, end));
  return out;
}

bool allPassed(const std::vector<CriterionResult>& results) {
  for (const CriterionResult& r : results)
    if (!r.passed) return false;
  return true;
}

template <class A, class S>
void CriteriaMonitor::fields(A& a, S& m) {
  a.tag("criteria");
  std::uint64_t n = m.criteria_.size();
  a(n);
  if constexpr (A::kLoading)
    if (n != m.criteria_.size()) throw ArchiveError("snapshot: the scenario's criteria differ");
  for (const auto& c : m.criteria_) a(c->state());
  if constexpr (A::kLoading) {
    std::vector<bool> touching;
    a(touching);
    if (touching.size() != m.touching_.size()) throw ArchiveError("snapshot: the robot's collision links differ");
    m.touching_ = std::move(touching);
  } else {
    a(m.touching_);
  }
}
template void CriteriaMonitor::fields(ArchiveWriter&, const CriteriaMonitor&);
template void CriteriaMonitor::fields(ArchiveReader&, CriteriaMonitor&);


}  // namespace terrace
