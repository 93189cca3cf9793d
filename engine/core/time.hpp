#pragma once
// Logical time: an integer count of nanoseconds. Nothing in the simulated path
// reads a wall clock; every component is handed `Time` by the engine.
#include <cmath>
#include <cstdint>
#include <string>

namespace terrace {

using Time = std::int64_t;

constexpr Time kNanosecond = 1;
constexpr Time kMicrosecond = 1000;
constexpr Time kMillisecond = 1000 * kMicrosecond;
constexpr Time kSecond = 1000 * kMillisecond;

constexpr double toSeconds(Time t) { return static_cast<double>(t) * 1e-9; }

// Rounds to the nearest nanosecond; used only when parsing scenario files.
inline Time fromSeconds(double s) { return static_cast<Time>(std::llround(s * 1e9)); }

// Logical time as exact decimal seconds ("2.803", "0.069", "0"; never 0.069000000000000006).
inline std::string secondsText(Time t) {
  const bool neg = t < 0;
  const unsigned long long a = static_cast<unsigned long long>(neg ? -t : t);
  std::string s = std::to_string(a / 1000000000ULL);
  if (const unsigned long long frac = a % 1000000000ULL) {
    std::string f = std::to_string(frac);
    f = std::string(9 - f.size(), '0') + f;
    while (f.back() == '0') f.pop_back();
    s += "." + f;
  }
  return (neg ? "-" : "") + s;
}

// The period of a task running at `rate_hz`, to the nanosecond.
inline Time periodFromRate(double rate_hz) { return static_cast<Time>(std::llround(1e9 / rate_hz)); }

}  // namespace terrace
