#include "logs/log_seek.hpp"

#include <algorithm>
#include <list>
#include <map>
#include <memory>

#include "engine/msgs/terrace_msgs.pb.h"
#include "logs/fingerprint.hpp"
#include "logs/mcap/mcap.hpp"

namespace terrace {
namespace {

// One log opened by its index, with the checkpoints of the chunks it decoded.
class Seeker {
 public:
  explicit Seeker(const std::string& path) : path_(path), reader_(path, true) {}

  bool open() {
    if (!reader_.readIndex().ok()) return false;
    chunks_ = reader_.summary().chunks;
    std::sort(chunks_.begin(), chunks_.end(),
              [](const mcap::ChunkIndexInfo& x, const mcap::ChunkIndexInfo& y) { return x.message_start_time < y.message_start_time; });
    // Channels and metadata only (an empty window): start, end and build fingerprint.
    meta_ = LogFile::loadWindow(reader_, path_, -1, -1);
    if (!meta_->complete() || !meta_->metadata("terrace.run") || !meta_->metadata("terrace.result")) return false;
    start_ = meta_->startTime(), end_ = meta_->endTime();
    return start_ >= 0 && end_ >= start_;
  }

  // The checkpoint written at `end`, from the chunk(s) whose time range holds it.
  std::optional<Checkpoint> checkpoint(Time end) {
    for (std::size_t i = 0; i < chunks_.size(); ++i) {
      const auto& c = chunks_[i];
      if (static_cast<Time>(c.message_start_time) > end) break;
      if (static_cast<Time>(c.message_end_time) < end) continue;
      if (!decoded_.count(i)) {
        auto& found = decoded_[i];
        ++decodes_;
        if (!reader_.chunkMessages(c, [&](const mcap::Message& m) {
              if (m.channel_id != kHashChannelId) return;
              HashCheckpoint cp;
              if (cp.ParseFromArray(m.data.data(), static_cast<int>(m.data.size())))
                found[cp.end_ns()] = {cp.end_ns(), {cp.chain_high(), cp.chain_low()}, cp.message_count(), 0};
            }).ok())
          return std::nullopt;
      }
      const auto& found = decoded_[i];
      if (const auto it = found.find(end); it != found.end()) return it->second;
    }
    return std::nullopt;
  }

  std::unique_ptr<LogFile> window(Time after, Time until) { return LogFile::loadWindow(reader_, path_, after, until); }
  const LogFile& metadata() const { return *meta_; }
  Time start() const { return start_; }
  Time end() const { return end_; }
  std::size_t decodes() const { return decodes_; }
  std::size_t chunkCount() const { return chunks_.size(); }

 private:
  std::string path_;
  mcap::Reader reader_;
  std::vector<mcap::ChunkIndexInfo> chunks_;
  std::map<std::size_t, std::map<Time, Checkpoint>> decoded_;  // chunk → its checkpoints
  std::size_t decodes_ = 0;
  std::unique_ptr<LogFile> meta_;
  Time start_ = -1, end_ = -1;
};

bool same(const Checkpoint& x, const Checkpoint& y) { return x.chain == y.chain && x.message_count == y.message_count; }

}  // namespace

std::optional<Divergence> seekFirstDivergence(const std::string& path_a, const std::string& path_b, SeekStats* stats) {
  Seeker a(path_a), b(path_b);
  if (!a.open() || !b.open() || a.start() != b.start()) return std::nullopt;
  // Bit for bit is promised on one build only; across builds the caller compares within tolerances.
  if (!platformDifferences(a.metadata().platformKey(), b.metadata().platformKey()).empty()) return std::nullopt;
  // The checkpoint grid: every checkpoint period of logical time after the start, then the end.
  const Time period = a.metadata().checkpointPeriod();
  if (period != b.metadata().checkpointPeriod()) return std::nullopt;
  std::vector<Time> grid;
  const Time last = std::min(a.end(), b.end());
  for (Time t = (a.start() / period + 1) * period; t <= last; t += period) grid.push_back(t);
  if (grid.empty() || grid.back() != last) grid.push_back(last);
  int probes = 0;
  // Is checkpoint k the same in both? (nullopt: not found where expected.)
  const auto agree = [&](std::size_t k) -> std::optional<bool> {
    ++probes;
    const auto ca = a.checkpoint(grid[k]), cb = b.checkpoint(grid[k]);
    if (!ca || !cb) return std::nullopt;
    return same(*ca, *cb);
  };
  // First k whose checkpoint differs, or grid.size() when all agree.
  std::size_t lo = 0, hi = grid.size();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    const auto ok = agree(mid);
    if (!ok) return std::nullopt;
    if (*ok) lo = mid + 1;
    else hi = mid;
  }
  const Time after = lo == 0 ? -1 : grid[lo - 1];
  // All agree up to the shorter log's end: the rest (a longer log, the final hash) is in the tail.
  const Time until = lo < grid.size() ? grid[lo] : std::max(a.end(), b.end());
  const auto wa = a.window(after, until), wb = b.window(after, until);
  if (stats) {
    stats->probes = probes;
    stats->chunks_decoded = a.decodes() + b.decodes() + wa->chunkCount() + wb->chunkCount();
    stats->chunks_total = a.chunkCount() + b.chunkCount();
    stats->window_end = until;
  }
  if (!wa->complete() || !wb->complete()) return std::nullopt;
  Divergence d = compareLogs(*wa, *wb, true, Tolerances{});
  if (!d.found && lo < grid.size()) return std::nullopt;  // the checkpoints differ but the window does not say why: scan
  if (d.found && d.channel == kHashTopic && lo == grid.size() && a.end() != b.end()) return std::nullopt;
  return d;
}

}  // namespace terrace
