#include "engine/core/profiler.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "engine/core/number_text.hpp"

namespace terrace {
namespace {

// The sample at rank floor(p n) of sorted samples (the last for p = 1).
double nearestRank(const std::vector<double>& sorted, double p) {
  return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(p * static_cast<double>(sorted.size())))];
}

}  // namespace

std::string numberList(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : " ") + shortestText(x);
  return out;
}

bool parseNumberList(const std::string& text, std::vector<double>& out) {
  out.clear();
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    double x = 0.0;
    const auto r = std::from_chars(p, end, x);
    if (r.ec != std::errc() || !std::isfinite(x)) return false;
    out.push_back(x);
    p = r.ptr;
    if (p < end && *p++ != ' ') return false;
  }
  return !out.empty();
}

int Profiler::id(const std::string& name) {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  names_.push_back(name);
  samples_.emplace_back();
  return static_cast<int>(names_.size()) - 1;
}

std::vector<TimingStats> Profiler::stats() const {
  std::vector<TimingStats> out;
  for (std::size_t i = 0; i < names_.size(); ++i) {
    TimingStats s;
    s.name = names_[i];
    std::vector<double> v = samples_[i];
    s.count = v.size();
    for (double x : v) s.total_ms += x;
    if (!v.empty()) {
      std::sort(v.begin(), v.end());
      s.median_ms = nearestRank(v, 0.5);
      s.p99_ms = nearestRank(v, 0.99);
      // The quantiles leave out the first release, which pays one-time set-up (the
      // GL context, first allocations): a latency model drawn from them would repeat it.
      std::vector<double> steady(samples_[i].begin() + (samples_[i].size() > 1 ? 1 : 0), samples_[i].end());
      std::sort(steady.begin(), steady.end());
      for (double p : kProfileQuantiles) s.quantiles_ms.push_back(nearestRank(steady, p));
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace terrace
