#include "logs/recorder.hpp"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/descriptor.pb.h>

#include <cstdio>
#include <functional>
#include <set>

#include "engine/core/archive.hpp"
#include "logs/log_scenario.hpp"
#include "engine/msgs/terrace_msgs.pb.h"

namespace terrace {

const char* const kHashTopic = "/terrace/hash";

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
  writing_ = !path.empty();
  if (!writing_) return;
  writer_.open(path, wo);

  writer_.writeMetadata({"terrace.format",
                         {{"format_version", std::to_string(kLogFormatVersion)},
                          {"hash", "xxh3-128 window chain"},
                          {"checkpoint_period_ns", std::to_string(kCheckpointPeriod)}}});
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
  if (!run.timing_text.empty()) writer_.writeAttachment({0, 0, kTimingAttachment, "application/yaml", run.timing_text});

  writer_.addSchema({kHashChannelId, HashCheckpoint::descriptor()->full_name(), "protobuf",
                     fileDescriptorSet(HashCheckpoint::descriptor())});
  writer_.addChannel({kHashChannelId, kHashChannelId, kHashTopic, "protobuf", {}});
  digest_patterns_ = options.digest_only;
}

Recorder::~Recorder() {
  // An unfinished recorder leaves a log without summary: readable up to its
  // last flushed chunk and reported as truncated, as after a crash.
}

void Recorder::declare(TopicId id, const Topic& topic) {
  if (sequence_.size() <= id) {
    sequence_.resize(id + 1, 0);
    digest_only_.resize(id + 1, false);
  }
  if (!writing_) return;
  if (topicMatchesAny(digest_patterns_, topic.name)) {
    // No messages on it, so no schema: the type is named for people (terrace info).
    digest_only_[id] = true;
    digest_only_unlisted_.push_back(id);
    if (digest_topic_names_.size() <= id) digest_topic_names_.resize(id + 1u);
    digest_topic_names_[id] = topic.name;
    writer_.addChannel({id, 0, topic.name, "protobuf",
                        {{"terrace.digest_only", "true"}, {"terrace.schema", topic.type ? topic.type->full_name() : ""}}});
    return;
  }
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

// Readers must know a channel is digest-only before the first checkpoint names
// it, and such a channel's record is only in the summary (it carries no message).
void Recorder::writeDigestOnlyList() {
  if (digest_only_unlisted_.empty() || !writing_ || finished_) return;
  std::string ids, topics;
  for (const TopicId id : digest_only_unlisted_) {
    ids += (ids.empty() ? "" : ",") + std::to_string(id);
    topics += (topics.empty() ? "" : ",") + digest_topic_names_[id];
  }
  writer_.writeMetadata({"terrace.digest_only", {{"ids", ids}, {"topics", topics}}});
  digest_only_unlisted_.clear();
}

void Recorder::record(TopicId id, Time log_time, Time publish_time, const std::string& bytes) {
  writeDigestOnlyList();
  window_.add(id, log_time, publish_time, bytes);
  const std::uint32_t seq = sequence_[id]++;
  ++count_;
  if (!writing_ || digest_only_[id]) return;
  writer_.write({id, seq, static_cast<std::uint64_t>(log_time), static_cast<std::uint64_t>(publish_time), bytes});
}

void Recorder::writeCheckpoint(Time end) {
  const std::vector<ChannelWindow> entries = window_.entries();
  chain_ = nextChain(chain_, end, window_.order(), entries);
  if (writing_) {
    HashCheckpoint cp;
    cp.set_end_ns(end);
    cp.set_chain_high(chain_.high);
    cp.set_chain_low(chain_.low);
    cp.set_message_count(count_);
    cp.set_order(window_.order());
    for (const ChannelWindow& e : entries) {
      auto* c = cp.add_channels();
      c->set_channel(e.channel);
      c->set_count(e.digest.count);
      c->set_digest(e.digest.digest);
    }
    const std::string bytes = serializeDeterministic(cp);
    writer_.write({kHashChannelId, hash_sequence_++, static_cast<std::uint64_t>(end), static_cast<std::uint64_t>(end), bytes});
  }
  window_.clear();
}

void Recorder::beginInstant(Time t) {
  writeDigestOnlyList();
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
  // The last window ends at the run's end (on the grid it is already closed).
  if (next_checkpoint_ - kCheckpointPeriod != end) writeCheckpoint(end);
  if (!writing_) return;
  KeyValues result = {{"hash", chain_.hex()}, {"message_count", std::to_string(count_)}, {"end_ns", std::to_string(end)}};
  result.insert(result.end(), verdict.begin(), verdict.end());
  writer_.writeMetadata({"terrace.result", result});
  writer_.close();
}

template <class A, class S>
void Recorder::fields(A& a, S& r) {
  a.tag("recorder");
  a(r.chain_, r.count_, r.sequence_, r.hash_sequence_, r.window_, r.next_checkpoint_, r.next_flush_);
  if constexpr (A::kLoading) {
    if (r.sequence_.size() > 0x10000) throw ArchiveError("snapshot: bad channel count");
    r.digest_only_.resize(r.sequence_.size(), false);
  }
}
template void Recorder::fields(ArchiveWriter&, const Recorder&);
template void Recorder::fields(ArchiveReader&, Recorder&);

void Recorder::save(ArchiveWriter& out) { out(*this); }

void Recorder::load(ArchiveReader& in) {
  in(*this);
  if (!writing_) return;
  writeDigestOnlyList();
  std::string open;
  for (const ChannelWindow& e : window_.entries()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%u:%u:%016llx", open.empty() ? "" : ";", e.channel, e.digest.count,
                  static_cast<unsigned long long>(e.digest.digest));
    open += buf;
  }
  char order[17];
  std::snprintf(order, sizeof order, "%016llx", static_cast<unsigned long long>(window_.order()));
  writer_.writeMetadata({"terrace.resume",
                         {{"chain", chain_.hex()},
                          {"message_count", std::to_string(count_)},
                          {"window_start_ns", std::to_string(next_checkpoint_ - kCheckpointPeriod)},
                          {"window_order", order},
                          {"window_channels", open}}});
}

}  // namespace terrace
