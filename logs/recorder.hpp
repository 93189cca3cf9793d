#pragma once
// Records every delivered bus message into an MCAP file, with protobuf schemas
// Foxglove decodes, and keeps the running hash chain:
//
//   tick digest  d_t = XXH3-128(messages delivered at instant t, in order:
//                               channel id, log time, publish time, length, bytes)
//   chain        c_t = XXH3-128(c_prev || t || d_t)            (c_0 = 0)
//
// At every checkpoint period boundary (10 ms logical) the chain so far goes on
// /terrace/hash, so two logs compare by hash first and by content only inside
// the first window whose checkpoints differ. Chunks are flushed to disk at least
// every logical second, so a killed run keeps all but its last second.
//
// Digest-only channels (RecorderOptions::digest_only; thinned goldens) enter the
// chain like every other but are not written: per checkpoint window, their
// message count and WindowDigest go on /terrace/digest instead, so a comparison
// still names the first window and channel where they differ.
#include <xxhash.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/bus.hpp"
#include "engine/core/engine.hpp"
#include "logs/fingerprint.hpp"
#include "logs/mcap/mcap.hpp"

namespace terrace {

constexpr std::uint16_t kHashChannelId = 0xFFFF;
constexpr std::uint16_t kDigestChannelId = 0xFFFE;
constexpr Time kCheckpointPeriod = 10 * kMillisecond;
constexpr Time kFlushPeriod = kSecond;
constexpr int kLogFormatVersion = 1;
extern const char* const kHashTopic;    // "/terrace/hash"
extern const char* const kDigestTopic;  // "/terrace/digest"

// One channel's messages in one checkpoint window, folded message by message
// (d <- XXH3-64(bytes, seed XXH3-64(log time, publish time, length, seed d))),
// so the state is two numbers (snapshots) and a reader recomputes it from a full log.
struct WindowDigest {
  std::uint64_t digest = 0;
  std::uint32_t count = 0;
  void add(Time log_time, Time publish_time, const std::string& bytes);
  bool operator==(const WindowDigest&) const = default;
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.digest, s.count);
  }
};

// Topic patterns are shell globs (fnmatch, '*' also across '/': "/sensors/depth/*").
bool topicMatchesAny(const std::vector<std::string>& patterns, const std::string& topic);

struct HashChain {
  std::uint64_t high = 0, low = 0;
  bool operator==(const HashChain&) const = default;
  std::string hex() const;  // 32 hex digits
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.high, s.low);
  }
};

struct RecorderOptions {
  mcap::Compression compression = mcap::Compression::Zstd;
  int zstd_level = 3;
  std::size_t chunk_size = 512 * 1024;
  std::vector<std::string> digest_only;  // topic patterns whose messages are kept as window digests, not bytes
};

// What a log says about its run (metadata "terrace.run" and two attachments).
struct RunInfo {
  std::string scenario_name, scenario_path, scenario_text, robot_path, robot_text;
  std::uint64_t seed = 0;
  Time duration = 0;
  Time start = 0;       // > 0 when resumed from a snapshot
  std::string origin;   // "run", "resume", "replay"
  std::string variations = "{}";  // the values drawn from the seed (JSON object)
  std::string reproduce;          // the command line that runs it again
};

class Recorder : public RecordSink, public ClockObserver {
 public:
  // An empty path keeps the hash chain without writing a file.
  Recorder(const std::string& path, const RecorderOptions& options, const RunInfo& run, const Fingerprint& fp);
  ~Recorder() override;

  void declare(TopicId id, const Topic& topic) override;
  void record(TopicId id, Time log_time, Time publish_time, const std::string& bytes) override;
  void beginInstant(Time t) override;

  // A metadata record outside the hash chain (measured compute times: they
  // describe the machine, not the run, and differ between two identical runs).
  void writeMetadata(const std::string& name, const KeyValues& entries);
  // Closes the last tick, writes the final checkpoint at `end` and the result
  // metadata (hash, counts and the run's `verdict`, e.g. fell), then the
  // summary. The file is complete only after this.
  void finish(Time end, const KeyValues& verdict = {});

  HashChain chain() const { return chain_; }
  std::uint64_t messageCount() const { return count_; }

  // Snapshot state (engine/core/archive.hpp): the chain, counters, per-channel
  // sequence numbers and open digest windows. Defined in recorder.cpp: a load
  // checks the channel count. Write it through save(), which first closes the
  // open tick (its digest is in the chain, not in the snapshot).
  template <class A, class S>
  static void fields(A& a, S& recorder);
  void save(ArchiveWriter& out);
  void load(ArchiveReader& in);

 private:
  void closeTick();
  void writeCheckpoint(Time end);
  void writeDigests(Time end);

  bool writing_ = false;
  mcap::Writer writer_;
  std::map<const google::protobuf::Descriptor*, std::uint16_t> schema_ids_;  // keyed by pointer, never iterated
  std::vector<std::uint32_t> sequence_;  // by channel id
  std::vector<std::string> digest_patterns_;
  std::vector<std::string> digest_topics_;   // by channel id; empty: the channel is written
  std::vector<WindowDigest> window_;         // by channel id: the open window of a digest-only channel
  std::uint32_t digest_sequence_ = 0;
  std::uint32_t hash_sequence_ = 0;
  struct FreeXxh3 {
    void operator()(XXH3_state_t* s) const { XXH3_freeState(s); }
  };
  std::unique_ptr<XXH3_state_t, FreeXxh3> tick_state_;  // owned before the file opens (which may throw)
  bool tick_open_ = false;
  Time tick_time_ = 0;
  HashChain chain_;
  std::uint64_t count_ = 0;
  Time next_checkpoint_ = kCheckpointPeriod;
  Time next_flush_ = kFlushPeriod;
  bool finished_ = false;
};

// The protobuf FileDescriptorSet of a message type and its dependencies, as
// MCAP's "protobuf" schema encoding wants it.
std::string fileDescriptorSet(const google::protobuf::Descriptor* d);

}  // namespace terrace
