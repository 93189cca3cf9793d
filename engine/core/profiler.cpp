#include "engine/core/profiler.hpp"

#include <algorithm>

namespace terrace {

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
      s.median_ms = v[v.size() / 2];
      s.p99_ms = v[std::min(v.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(v.size())))];
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace terrace
