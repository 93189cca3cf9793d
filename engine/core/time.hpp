#pragma once
// Logical time: an integer count of nanoseconds. Nothing in the simulated path
// reads a wall clock; every component is handed `Time` by the engine.
#include <cmath>
#include <cstdint>

namespace terrace {

using Time = std::int64_t;

constexpr Time kNanosecond = 1;
constexpr Time kMicrosecond = 1000;
constexpr Time kMillisecond = 1000 * kMicrosecond;
constexpr Time kSecond = 1000 * kMillisecond;

constexpr double toSeconds(Time t) { return static_cast<double>(t) * 1e-9; }

// Rounds to the nearest nanosecond; used only when parsing scenario files.
inline Time fromSeconds(double s) { return static_cast<Time>(std::llround(s * 1e9)); }

// The period of a task running at `rate_hz`, to the nanosecond.
inline Time periodFromRate(double rate_hz) { return static_cast<Time>(std::llround(1e9 / rate_hz)); }

}  // namespace terrace
