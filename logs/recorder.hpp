#pragma once
// Records every delivered bus message into an MCAP file, with protobuf schemas
// Foxglove decodes, and keeps the log's hash chain (logs/hash_chain.hpp): at
// every checkpoint window's end (100 ms logical, and the run's end) one record
// on /terrace/hash holds the chain so far, the cumulative message count, the
// window's order fold and every channel's (count, digest) — what a reader
// recomputes, so a log whose stored values disagree with its messages is
// corrupt, and two logs compare by hash first and by content only inside the
// first window whose checkpoints differ. Chunks are flushed to disk at least
// every logical second, so a killed run keeps all but its last second.
//
// Digest-only channels (RecorderOptions::digest_only; thinned goldens) enter the
// chain like every other but their messages are not written: the channel is
// declared without a schema, with metadata terrace.digest_only = "true" and
// terrace.schema = its type, and its entries in the checkpoints stand for it.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/bus.hpp"
#include "engine/core/engine.hpp"
#include "logs/fingerprint.hpp"
#include "logs/hash_chain.hpp"
#include "logs/mcap/mcap.hpp"

namespace terrace {

constexpr std::uint16_t kHashChannelId = 0xFFFF;
constexpr Time kFlushPeriod = kSecond;
extern const char* const kHashTopic;  // "/terrace/hash"

struct RecorderOptions {
  mcap::Compression compression = mcap::Compression::Zstd;
  int zstd_level = 3;
  std::size_t chunk_size = 512 * 1024;
  std::vector<std::string> digest_only;  // topic patterns whose messages are kept as window digests, not bytes
};

// What a log says about its run (metadata "terrace.run" and the attachments:
// scenario.yaml, robot.urdf and, when the scenario names one, timing.yaml).
struct RunInfo {
  std::string scenario_name, scenario_path, scenario_text, robot_path, robot_text;
  std::uint64_t seed = 0;
  Time duration = 0;
  Time start = 0;       // > 0 when resumed from a snapshot
  std::string origin;   // "run", "resume", "replay"
  std::string variations = "{}";  // the values drawn from the seed (JSON object)
  std::string reproduce;          // the command line that runs it again
  std::string timing_text;        // the scenario's timing.file, as read ("" none)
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
  // sequence numbers and the open window. Defined in recorder.cpp: a load
  // checks the channel count.
  template <class A, class S>
  static void fields(A& a, S& recorder);
  void save(ArchiveWriter& out);
  // Restores the state and writes it as terrace.resume, so a reader of the
  // resumed log recomputes its chain from where the snapshot left it.
  void load(ArchiveReader& in);

 private:
  void writeCheckpoint(Time end);
  void writeDigestOnlyList();

  bool writing_ = false;
  mcap::Writer writer_;
  std::map<const google::protobuf::Descriptor*, std::uint16_t> schema_ids_;  // keyed by pointer, never iterated
  std::vector<std::uint32_t> sequence_;  // by channel id
  std::vector<std::string> digest_patterns_;
  std::vector<bool> digest_only_;        // by channel id: hashed, not written
  std::vector<std::string> digest_topic_names_;  // by channel id, for the list
  std::vector<TopicId> digest_only_unlisted_;  // declared, not yet in a terrace.digest_only record
  OpenWindow window_;
  std::uint32_t hash_sequence_ = 0;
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
