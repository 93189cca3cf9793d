#pragma once
// A task's modelled latency (its compute time), drawn per release: a
// piecewise-linear quantile function through knots (p, latency), p rising from
// 0 to 1. One knot is a constant latency; (0, a), (1, b) is uniform on [a, b];
// `terrace calibrate` writes the quantiles of measured compute. A release's
// draw is a function of the task's seed and its release number alone, so a
// snapshot holds no sampler state and replay needs none.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/time.hpp"

namespace terrace {

class LatencyModel {
 public:
  LatencyModel() = default;
  LatencyModel(Time constant) : knots_{{0.0, constant}} {}  // NOLINT: a constant latency reads as one
  // Knots with p strictly rising from 0 to 1 and latencies not falling; throws
  // std::invalid_argument saying which knot is wrong.
  explicit LatencyModel(std::vector<std::pair<double, Time>> knots);
  static LatencyModel uniform(Time lo, Time hi) { return LatencyModel({{0.0, lo}, {1.0, hi}}); }

  Time at(double u) const;  // the latency at quantile u in [0, 1]
  // The draw for release number `release` of the stream `seed`.
  Time draw(std::uint64_t seed, std::uint64_t release) const;
  Time min() const { return knots_.front().second; }
  Time max() const { return knots_.back().second; }
  bool isConstant() const { return min() == max(); }

 private:
  std::vector<std::pair<double, Time>> knots_{{0.0, 0}};
};

}  // namespace terrace
