#pragma once
// The first divergence of two logs of one build by seeking, not scanning: the
// hash chain is cumulative, so "checkpoint k agrees" is monotone in k and a
// binary search over the checkpoints (every 100 ms) finds the first window that differs
// after decoding O(log n) chunks of each log (through the MCAP summary's chunk
// index); only that window's messages are then decoded and compared.
#include <optional>
#include <string>

#include "logs/compare.hpp"

namespace terrace {

struct SeekStats {
  int probes = 0;                   // checkpoints compared
  std::size_t chunks_decoded = 0;   // of both logs
  std::size_t chunks_total = 0;     // in both logs
  Time window_end = 0;              // the first checkpoint that differs
};

// Bit-exact comparison (logs of one build). nullopt when a log cannot be
// sought — cut short (no summary), a checkpoint not where the index says, or
// logs that start at different times — and the caller compares by scanning.
// Throws mcap::Error when a file cannot be read.
std::optional<Divergence> seekFirstDivergence(const std::string& a, const std::string& b, SeekStats* stats = nullptr);

}  // namespace terrace
