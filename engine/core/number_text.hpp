#pragma once
// A double in the shortest text that reads back to the same bits (what a
// person would type, and what a YAML override or a command line must carry).
#include <charconv>
#include <string>

namespace terrace {

inline std::string shortestText(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace terrace
