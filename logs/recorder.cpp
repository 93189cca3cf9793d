#include "logs/recorder.hpp"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/descriptor.pb.h>

#include <cstdio>
#include <functional>
#include <set>

#include "engine/core/archive.hpp"
#include "engine/msgs/terrace_msgs.pb.h"

namespace terrace {

const char* const kHashTopic = "/terrace/hash";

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
                          {"variations", run.variations}}});
  writer_.writeAttachment({0, 0, "scenario.yaml", "application/yaml", run.scenario_text});
  writer_.writeAttachment({0, 0, "robot.urdf", "application/xml", run.robot_text});

  writer_.addSchema({kHashChannelId, HashCheckpoint::descriptor()->full_name(), "protobuf",
                     fileDescriptorSet(HashCheckpoint::descriptor())});
  writer_.addChannel({kHashChannelId, kHashChannelId, kHashTopic, "protobuf", {}});
}

Recorder::~Recorder() {
  // An unfinished recorder leaves a log without summary: readable up to its
  // last flushed chunk and reported as truncated, as after a crash.
}

void Recorder::declare(TopicId id, const Topic& topic) {
  if (sequence_.size() <= id) sequence_.resize(id + 1, 0);
  if (!writing_) return;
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
  if (writing_) writer_.write({id, seq, static_cast<std::uint64_t>(log_time), static_cast<std::uint64_t>(publish_time), bytes});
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

void Recorder::finish(Time end, const KeyValues& verdict) {
  if (finished_) return;
  beginInstant(end);
  finished_ = true;
  if (!writing_) return;
  if (next_checkpoint_ - kCheckpointPeriod != end) writeCheckpoint(end);
  KeyValues result = {{"hash", chain_.hex()}, {"message_count", std::to_string(count_)}, {"end_ns", std::to_string(end)}};
  result.insert(result.end(), verdict.begin(), verdict.end());
  writer_.writeMetadata({"terrace.result", result});
  writer_.close();
}

void Recorder::save(ArchiveWriter& out) {
  closeTick();
  out.tag("recorder");
  out.u64(chain_.high);
  out.u64(chain_.low);
  out.u64(count_);
  out.u64(sequence_.size());
  for (auto s : sequence_) out.u32(s);
  out.u32(hash_sequence_);
  out.i64(next_checkpoint_);
  out.i64(next_flush_);
}

void Recorder::load(ArchiveReader& in) {
  in.tag("recorder");
  chain_.high = in.u64();
  chain_.low = in.u64();
  count_ = in.u64();
  const std::uint64_t n = in.u64();
  if (n > 0x10000) throw ArchiveError("snapshot: bad channel count");
  sequence_.assign(n, 0);
  for (auto& s : sequence_) s = in.u32();
  hash_sequence_ = in.u32();
  next_checkpoint_ = in.i64();
  next_flush_ = in.i64();
}

}  // namespace terrace
