#include "logs/recorder.hpp"

#include <fnmatch.h>
#include <google/protobuf/descriptor.h>
#include <google/protobuf/descriptor.pb.h>

#include <cstdio>
#include <functional>
#include <set>

#include "engine/core/archive.hpp"
#include "engine/msgs/terrace_msgs.pb.h"

namespace terrace {

const char* const kHashTopic = "/terrace/hash";
const char* const kDigestTopic = "/terrace/digest";

void WindowDigest::add(Time log_time, Time publish_time, const std::string& bytes) {
  const std::uint64_t head[3] = {static_cast<std::uint64_t>(log_time), static_cast<std::uint64_t>(publish_time), bytes.size()};
  digest = XXH3_64bits_withSeed(bytes.data(), bytes.size(), XXH3_64bits_withSeed(head, sizeof head, digest));
  ++count;
}

bool topicMatchesAny(const std::vector<std::string>& patterns, const std::string& topic) {
  for (const auto& p : patterns)
    if (fnmatch(p.c_str(), topic.c_str(), 0) == 0) return true;
  return false;
}

std::string HashChain::hex() const {
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(high), static_cast<unsigned long long>(low));
  return buf;
}

std::string fileDescriptorSet(const google::protobuf::Descriptor* d) {
  google::protobuf::FileDescriptorSet set;
  std::set<std::string> seen;
  // Dependencies first, each file once.
  std::function<void(const google::protobuf::FileDescriptor*)> add = [&](const google::protobuf::FileDescriptor* f) {
    if (!seen.insert(f->name()).second) return;
    for (int i = 0; i < f->dependency_count(); ++i) add(f->dependency(i));
    f->CopyTo(set.add_file());
  };
  add(d->file());
  return serializeDeterministic(set);
}

Recorder::Recorder(const std::string& path, const RecorderOptions& options, const RunInfo& run, const Fingerprint& fp) {
  mcap::WriterOptions wo;
  wo.profile = "";
  wo.library = std::string("terrace ") + fp.info.front().second;
  wo.compression = options.compression;
  wo.zstd_level = options.zstd_level;
  wo.chunk_size = options.chunk_size;
  tick_state_.reset(XXH3_createState());
  writing_ = !path.empty();
  if (!writing_) return;
  writer_.open(path, wo);

  writer_.writeMetadata({"terrace.format", {{"format_version", std::to_string(kLogFormatVersion)}, {"hash", "xxh3-128 tick chain"}}});
  writer_.writeMetadata({"terrace.fingerprint", fp.all()});
  writer_.writeMetadata({"terrace.run",
                         {{"scenario_name", run.scenario_name},
                          {"scenario_path", run.scenario_path},
                          {"robot_path", run.robot_path},
                          {"seed", std::to_string(run.seed)},
                          {"duration_ns", std::to_string(run.duration)},
                          {"start_ns", std::to_string(run.start)},
                          {"origin", run.origin},
                          {"variations", run.variations},
                          {"reproduce", run.reproduce}}});
  writer_.writeAttachment({0, 0, "scenario.yaml", "application/yaml", run.scenario_text});
  writer_.writeAttachment({0, 0, "robot.urdf", "application/xml", run.robot_text});

  writer_.addSchema({kHashChannelId, HashCheckpoint::descriptor()->full_name(), "protobuf",
                     fileDescriptorSet(HashCheckpoint::descriptor())});
  writer_.addChannel({kHashChannelId, kHashChannelId, kHashTopic, "protobuf", {}});
  digest_patterns_ = options.digest_only;
  if (!digest_patterns_.empty()) {
    writer_.addSchema({kDigestChannelId, ChannelDigests::descriptor()->full_name(), "protobuf",
                       fileDescriptorSet(ChannelDigests::descriptor())});
    writer_.addChannel({kDigestChannelId, kDigestChannelId, kDigestTopic, "protobuf", {}});
  }
}

Recorder::~Recorder() {
  // An unfinished recorder leaves a log without summary: readable up to its
  // last flushed chunk and reported as truncated, as after a crash.
}

void Recorder::declare(TopicId id, const Topic& topic) {
  if (sequence_.size() <= id) {
    sequence_.resize(id + 1, 0);
    digest_topics_.resize(id + 1);
    window_.resize(id + 1);
  }
  if (!writing_) return;
  if (topicMatchesAny(digest_patterns_, topic.name)) digest_topics_[id] = topic.name;
  if (!topic.type) {
    writer_.addChannel({id, 0, topic.name, "protobuf", {}});
    return;
  }
  auto it = schema_ids_.find(topic.type);
  std::uint16_t schema;
  if (it == schema_ids_.end()) {
    schema = static_cast<std::uint16_t>(schema_ids_.size() + 1);
    writer_.addSchema({schema, topic.type->full_name(), "protobuf", fileDescriptorSet(topic.type)});
    schema_ids_.emplace(topic.type, schema);
  } else {
    schema = it->second;
  }
  writer_.addChannel({id, schema, topic.name, "protobuf", {}});
}

void Recorder::record(TopicId id, Time log_time, Time publish_time, const std::string& bytes) {
  if (!tick_open_ || log_time != tick_time_) {
    closeTick();
    XXH3_128bits_reset(tick_state_.get());
    tick_open_ = true;
    tick_time_ = log_time;
  }
  struct {
    std::uint16_t id;
    std::uint16_t pad;
    std::uint32_t size;
    std::int64_t log_time, publish_time;
  } head{id, 0, static_cast<std::uint32_t>(bytes.size()), log_time, publish_time};
  XXH3_128bits_update(tick_state_.get(), &head, sizeof head);
  XXH3_128bits_update(tick_state_.get(), bytes.data(), bytes.size());
  const std::uint32_t seq = sequence_[id]++;
  ++count_;
  if (!writing_) return;
  if (!digest_topics_[id].empty())
    window_[id].add(log_time, publish_time, bytes);
  else
    writer_.write({id, seq, static_cast<std::uint64_t>(log_time), static_cast<std::uint64_t>(publish_time), bytes});
}

void Recorder::closeTick() {
  if (!tick_open_) return;
  const XXH128_hash_t d = XXH3_128bits_digest(tick_state_.get());
  const std::uint64_t buf[5] = {chain_.high, chain_.low, static_cast<std::uint64_t>(tick_time_), d.high64, d.low64};
  const XXH128_hash_t c = XXH3_128bits(buf, sizeof buf);
  chain_ = {c.high64, c.low64};
  tick_open_ = false;
}

void Recorder::writeCheckpoint(Time end) {
  if (!writing_) return;
  HashCheckpoint cp;
  cp.set_end_ns(end);
  cp.set_chain_high(chain_.high);
  cp.set_chain_low(chain_.low);
  cp.set_message_count(count_);
  const std::string bytes = serializeDeterministic(cp);
  writer_.write({kHashChannelId, hash_sequence_++, static_cast<std::uint64_t>(end), static_cast<std::uint64_t>(end), bytes});
  writeDigests(end);
}

void Recorder::writeDigests(Time end) {
  ChannelDigests msg;
  msg.set_end_ns(end);
  for (std::size_t id = 0; id < window_.size(); ++id) {
    if (window_[id].count == 0) continue;
    auto* e = msg.add_channels();
    e->set_topic(digest_topics_[id]);
    e->set_count(window_[id].count);
    e->set_digest(window_[id].digest);
    window_[id] = {};
  }
  if (msg.channels().empty()) return;
  const std::string bytes = serializeDeterministic(msg);
  writer_.write({kDigestChannelId, digest_sequence_++, static_cast<std::uint64_t>(end), static_cast<std::uint64_t>(end), bytes});
}

void Recorder::beginInstant(Time t) {
  closeTick();
  while (t >= next_checkpoint_) {
    writeCheckpoint(next_checkpoint_);
    next_checkpoint_ += kCheckpointPeriod;
  }
  if (t >= next_flush_) {
    if (writing_) writer_.flushChunk();
    while (next_flush_ <= t) next_flush_ += kFlushPeriod;
  }
}

void Recorder::writeMetadata(const std::string& name, const KeyValues& entries) {
  if (writing_ && !finished_) writer_.writeMetadata({name, entries});
}

void Recorder::finish(Time end, const KeyValues& verdict) {
  if (finished_) return;
  beginInstant(end);
  finished_ = true;
  if (!writing_) return;
  if (next_checkpoint_ - kCheckpointPeriod != end) writeCheckpoint(end);
  if (!digest_patterns_.empty()) {
    std::string topics;
    for (const auto& t : digest_topics_)
      if (!t.empty()) topics += (topics.empty() ? "" : ",") + t;
    writer_.writeMetadata({"terrace.digest_only", {{"topics", topics}}});
  }
  KeyValues result = {{"hash", chain_.hex()}, {"message_count", std::to_string(count_)}, {"end_ns", std::to_string(end)}};
  result.insert(result.end(), verdict.begin(), verdict.end());
  writer_.writeMetadata({"terrace.result", result});
  writer_.close();
}

template <class A, class S>
void Recorder::fields(A& a, S& r) {
  a.tag("recorder");
  a(r.chain_, r.count_, r.sequence_, r.hash_sequence_, r.digest_sequence_, r.window_, r.next_checkpoint_, r.next_flush_);
  if constexpr (A::kLoading) {
    if (r.sequence_.size() > 0x10000 || r.window_.size() != r.sequence_.size()) throw ArchiveError("snapshot: bad channel count");
    r.digest_topics_.resize(r.sequence_.size());
  }
}
template void Recorder::fields(ArchiveWriter&, const Recorder&);
template void Recorder::fields(ArchiveReader&, Recorder&);

void Recorder::save(ArchiveWriter& out) {
  closeTick();
  out(*this);
}

void Recorder::load(ArchiveReader& in) { in(*this); }

}  // namespace terrace
