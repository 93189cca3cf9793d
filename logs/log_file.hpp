#pragma once
// A terrace log read back: channels with their protobuf types (built from the
// log's own schemas, so an old log decodes with the schema it was written
// with), every message in file order, the hash checkpoints, and the run's
// metadata. Reading never throws on bad content; `problem` says what stopped it.
#include <google/protobuf/descriptor.h>
#include <google/protobuf/dynamic_message.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/time.hpp"
#include "logs/chain_audit.hpp"
#include "logs/fingerprint.hpp"
#include "logs/mcap/mcap.hpp"
#include "logs/recorder.hpp"

namespace terrace {

// Format 1's /terrace/digest channel (thinned logs of format 1 are refused: their chain cannot be recomputed).
constexpr std::uint16_t kFormat1DigestChannelId = 0xFFFE;

struct LogChannel {
  std::uint16_t id = 0;
  std::string topic, schema_name, schema_encoding;
  const google::protobuf::Descriptor* type = nullptr;  // null when the schema cannot be decoded
  std::uint64_t count = 0;
};

struct LogMessage {
  std::uint16_t channel = 0;
  std::uint32_t sequence = 0;
  Time log_time = 0, publish_time = 0;
  std::string data;
};

struct Checkpoint {
  Time end = 0;
  HashChain chain;
  std::uint64_t message_count = 0;
  std::size_t message_index = 0;  // index into messages() of the first message after it
  std::vector<ChannelWindow> channels;  // format 2: every channel's (count, digest) in the window, by id
};

enum class LogStatus { Complete, Truncated, Corrupt, UnsupportedVersion };
const char* toString(LogStatus s);

struct LogProblem {
  LogStatus status = LogStatus::Complete;
  std::uint64_t offset = 0;
  std::string record, what;
  ChainFinding chain;  // a hash chain that does not recompute (status Corrupt)
  // "LOG: truncated at byte N (Chunk): ...", or for the chain
  // "LOG: corrupt: hash chain, window 1.2-1.3 s, channel /x (first message at 1.2015 s): ..."
  std::string describe(const std::string& path) const;
};

class LogFile {
 public:
  // Throws mcap::Error when the file cannot be opened or read at all. Every
  // load recomputes the hash chain (logs/chain_audit.hpp); a disagreement is
  // problem() Corrupt. With keep_messages false, only channels, metadata and
  // checkpoints are kept: the integrity check of a log that is then sought
  // through its index (logs/log_seek.hpp) rather than held in memory.
  static std::unique_ptr<LogFile> load(const std::string& path, bool keep_messages = true);
  // Only the messages after the checkpoint at `after` (< 0: from the start) up
  // to and with the checkpoint at `until`, decoded from the chunks whose time
  // range overlaps them; channels and metadata from the index (`reader` has
  // read it: mcap::Reader::readIndex). For comparing one window of two logs
  // without reading them whole (logs/log_seek.hpp).
  static std::unique_ptr<LogFile> loadWindow(mcap::Reader& reader, const std::string& path, Time after, Time until);

  const std::string& path() const { return path_; }
  const LogProblem& problem() const { return problem_; }
  bool complete() const { return problem_.status == LogStatus::Complete; }

  const std::vector<LogChannel>& channels() const { return channels_; }
  const LogChannel* channel(std::uint16_t id) const;
  const LogChannel* channelByTopic(const std::string& topic) const;
  const std::vector<LogMessage>& messages() const { return messages_; }
  const std::vector<Checkpoint>& checkpoints() const { return checkpoints_; }

  int formatVersion() const { return format_version_; }
  Time checkpointPeriod() const { return format_version_ == 1 ? kCheckpointPeriodV1 : kCheckpointPeriod; }
  // Channels recorded as window digests only (a thinned golden); empty for a full log.
  const std::vector<std::string>& digestOnlyTopics() const { return digest_only_; }
  bool digestOnly(const std::string& topic) const;
  std::uint64_t digestedCount(const std::string& topic) const;  // messages of a digest-only channel
  // The (count, digest) of `topics` in checkpoint window k (the messages before
  // checkpoint k and after checkpoint k-1), as the checkpoint holds them
  // (recomputed and checked at load for every written channel).
  std::map<std::string, WindowDigest> windowDigests(std::size_t k, const std::vector<std::string>& topics) const;

  // Metadata records by name ("terrace.run", "terrace.fingerprint", ...).
  const KeyValues* metadata(const std::string& name) const;
  std::string metadataValue(const std::string& name, const std::string& key) const;  // "" when absent
  const std::string* attachment(const std::string& name) const;
  KeyValues platformKey() const;  // the fingerprint's platform entries

  // The log's final hash: from terrace.result, or the last checkpoint when cut short.
  std::string hash() const;
  Time startTime() const;
  Time endTime() const;
  std::uint64_t chunkCount() const { return chunk_count_; }

  // Decodes a message with its channel's schema; null if it cannot.
  std::unique_ptr<google::protobuf::Message> decode(const LogMessage& m) const;

 private:
  LogFile() = default;
  void addChannel(const mcap::Channel& c, const mcap::Schema* schema);
  void addMessage(const mcap::Message& m, LogChannel* channel, bool keep = true);
  bool addMetadata(const mcap::MetadataRecord& r);  // false: an unsupported format version (problem_ says so)
  void finishLoad();
  std::string path_;
  LogProblem problem_;
  int format_version_ = kLogFormatVersion;
  std::vector<LogChannel> channels_;
  std::vector<LogMessage> messages_;
  std::vector<Checkpoint> checkpoints_;
  std::vector<std::uint64_t> digested_count_;  // by channel id: a digest-only channel's messages, from the checkpoints
  std::vector<std::string> digest_only_;
  std::vector<std::uint16_t> digest_only_ids_;
  std::vector<std::pair<std::string, KeyValues>> metadata_;
  std::vector<std::pair<std::string, std::string>> attachments_;
  std::uint64_t chunk_count_ = 0;
  google::protobuf::DescriptorPool pool_;
  mutable google::protobuf::DynamicMessageFactory factory_{&pool_};
};

// Every message of `topic` decoded as T, with its log time; messages that do
// not parse are skipped and counted in `undecodable`.
template <class T>
std::vector<std::pair<Time, T>> decodeAll(const LogFile& log, const std::string& topic, std::size_t* undecodable = nullptr) {
  std::vector<std::pair<Time, T>> out;
  const LogChannel* c = log.channelByTopic(topic);
  if (!c) return out;
  for (const LogMessage& m : log.messages())
    if (m.channel == c->id) {
      T x;
      if (x.ParseFromString(m.data)) out.emplace_back(m.log_time, std::move(x));
      else if (undecodable) ++*undecodable;
    }
  return out;
}

}  // namespace terrace
