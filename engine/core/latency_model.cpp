#include "engine/core/latency_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/core/rng.hpp"

namespace terrace {

LatencyModel::LatencyModel(std::vector<std::pair<double, Time>> knots) : knots_(std::move(knots)) {
  const auto bad = [&](std::size_t k, const std::string& why) {
    throw std::invalid_argument("latency quantile " + std::to_string(k + 1) + " of " + std::to_string(knots_.size()) + ": " + why);
  };
  if (knots_.empty()) throw std::invalid_argument("latency model without quantiles");
  if (knots_.size() == 1) {
    if (knots_[0].second < 0) bad(0, "negative latency");
    knots_[0].first = 0.0;
    return;
  }
  for (std::size_t k = 0; k < knots_.size(); ++k) {
    const auto& [p, l] = knots_[k];
    if (l < 0) bad(k, "negative latency");
    if (k == 0 && p != 0.0) bad(k, "the first quantile's p must be 0");
    if (k + 1 == knots_.size() && p != 1.0) bad(k, "the last quantile's p must be 1");
    if (k > 0 && !(p > knots_[k - 1].first)) bad(k, "p must rise");
    if (k > 0 && l < knots_[k - 1].second) bad(k, "latencies must not fall as p rises");
  }
}

Time LatencyModel::at(double u) const {
  if (knots_.size() == 1 || !(u > 0.0)) return knots_.front().second;
  if (u >= 1.0) return knots_.back().second;
  const auto hi = std::upper_bound(knots_.begin(), knots_.end(), u, [](double v, const auto& k) { return v < k.first; });
  const auto lo = hi - 1;
  const double f = (u - lo->first) / (hi->first - lo->first);
  return lo->second + static_cast<Time>(std::llround(f * static_cast<double>(hi->second - lo->second)));
}

Time LatencyModel::draw(std::uint64_t seed, std::uint64_t release) const {
  if (isConstant()) return min();
  Rng rng(seed ^ (release * 0xD1B54A32D192ED03ull));
  return at(rng.uniform());
}

}  // namespace terrace
