#include "logs/log_file.hpp"

#include <google/protobuf/descriptor.pb.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "engine/msgs/terrace_msgs.pb.h"

namespace terrace {
namespace {

// Metadata values come from the file: a malformed number reads as `fallback`.
Time parseTime(const std::string& s, Time fallback) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(s, &used);
    return used == s.size() ? v : fallback;
  } catch (const std::exception&) {
    return fallback;
  }
}

}  // namespace

const char* toString(LogStatus s) {
  switch (s) {
    case LogStatus::Complete: return "complete";
    case LogStatus::Truncated: return "truncated";
    case LogStatus::Corrupt: return "corrupt";
    case LogStatus::UnsupportedVersion: return "unsupported format version";
  }
  return "?";
}

std::string LogProblem::describe(const std::string& path) const {
  if (status == LogStatus::Complete) return path + ": complete";
  return path + ": " + toString(status) + " at byte " + std::to_string(offset) + " (" + record + "): " + what;
}

void LogFile::addChannel(const mcap::Channel& c, const mcap::Schema* schema) {
  LogChannel ch;
  ch.id = c.id;
  ch.topic = c.topic;
  if (schema) {
    ch.schema_name = schema->name;
    ch.schema_encoding = schema->encoding;
    if (schema->encoding == "protobuf") {
      google::protobuf::FileDescriptorSet set;
      if (set.ParseFromString(schema->data)) {
        for (const auto& f : set.file())
          if (!pool_.FindFileByName(f.name())) pool_.BuildFile(f);
        ch.type = pool_.FindMessageTypeByName(schema->name);
      }
    }
  }
  channels_.push_back(ch);
}

void LogFile::addMessage(const mcap::Message& m, LogChannel* channel) {
  if (channel) ++channel->count;
  if (m.channel_id == kHashChannelId) {
    HashCheckpoint cp;
    if (cp.ParseFromArray(m.data.data(), static_cast<int>(m.data.size())))
      checkpoints_.push_back({cp.end_ns(), {cp.chain_high(), cp.chain_low()}, cp.message_count(), messages_.size()});
  } else if (m.channel_id == kDigestChannelId) {
    ChannelDigests d;
    if (d.ParseFromArray(m.data.data(), static_cast<int>(m.data.size()))) {
      DigestWindow w{d.end_ns(), {}};
      for (const auto& e : d.channels()) w.channels[e.topic()] = {e.digest(), e.count()};
      digests_.push_back(std::move(w));
    }
  }
  messages_.push_back({m.channel_id, m.sequence, static_cast<Time>(m.log_time), static_cast<Time>(m.publish_time), std::string(m.data)});
}

bool LogFile::addMetadata(const mcap::MetadataRecord& r) {
  metadata_.emplace_back(r.name, r.entries);
  if (r.name == "terrace.format")
    for (const auto& [k, val] : r.entries)
      if (k == "format_version" && val != std::to_string(kLogFormatVersion)) {
        problem_ = {LogStatus::UnsupportedVersion, 0, "Metadata terrace.format",
                    "format_version " + val + " is not supported by this build (it reads version " + std::to_string(kLogFormatVersion) + ")"};
        return false;
      }
  return true;
}

void LogFile::finishLoad() {
  std::sort(channels_.begin(), channels_.end(), [](const LogChannel& a, const LogChannel& b) { return a.id < b.id; });
  // The digest-only channels: as the result lists them, or (cut short) as the digests name them.
  std::set<std::string> digest_only;
  std::stringstream topics(metadataValue("terrace.digest_only", "topics"));
  for (std::string t; std::getline(topics, t, ',');)
    if (!t.empty()) digest_only.insert(t);
  for (const auto& w : digests_)
    for (const auto& [t, d] : w.channels) digest_only.insert(t);
  digest_only_.assign(digest_only.begin(), digest_only.end());
}

std::unique_ptr<LogFile> LogFile::load(const std::string& path) {
  std::unique_ptr<LogFile> log(new LogFile());
  log->path_ = path;
  mcap::Reader reader(path);
  std::map<std::uint16_t, mcap::Schema> schemas;
  std::map<std::uint16_t, std::size_t> channel_index;
  bool version_ok = true;

  mcap::Reader::Visitor v;
  v.schema = [&](const mcap::Schema& s) { schemas[s.id] = s; };
  v.channel = [&](const mcap::Channel& c) {
    const auto it = schemas.find(c.schema_id);
    channel_index[c.id] = log->channels_.size();
    log->addChannel(c, it == schemas.end() ? nullptr : &it->second);
  };
  v.message = [&](const mcap::Message& m) {
    if (!version_ok) return;
    const auto it = channel_index.find(m.channel_id);
    log->addMessage(m, it == channel_index.end() ? nullptr : &log->channels_[it->second]);
  };
  v.metadata = [&](const mcap::MetadataRecord& r) { version_ok = log->addMetadata(r) && version_ok; };
  v.attachment = [&](const mcap::Attachment& a) { log->attachments_.emplace_back(a.name, a.data); };

  const mcap::ReadError err = reader.scan(v);
  log->chunk_count_ = reader.chunksRead();
  // A channel that never carried a message appears only in the summary.
  for (const auto& [id, c] : reader.summary().channels)
    if (!channel_index.count(id)) {
      for (const auto& [sid, schema] : reader.summary().schemas)
        if (!schemas.count(sid)) schemas[sid] = schema;
      v.channel(c);
    }
  if (version_ok && !err.ok()) {
    log->problem_ = {err.status == mcap::ReadStatus::Truncated ? LogStatus::Truncated : LogStatus::Corrupt, err.offset,
                     err.record, err.what};
  }
  if (version_ok && err.ok() && !log->metadata("terrace.result"))
    log->problem_ = {LogStatus::Truncated, 0, "Metadata terrace.result", "the run did not finish (no result record)"};
  if (version_ok && err.ok() && !log->metadata("terrace.format"))
    log->problem_ = {LogStatus::Corrupt, 0, "Metadata terrace.format", "not a terrace log (no terrace.format record)"};
  log->finishLoad();
  return log;
}

std::unique_ptr<LogFile> LogFile::loadWindow(mcap::Reader& reader, const std::string& path, Time after, Time until) {
  std::unique_ptr<LogFile> log(new LogFile());
  log->path_ = path;
  const mcap::Summary& sum = reader.summary();
  for (const auto& [id, c] : sum.channels) {
    const auto it = sum.schemas.find(c.schema_id);
    log->addChannel(c, it == sum.schemas.end() ? nullptr : &it->second);
  }
  for (const mcap::MetadataIndexInfo& mi : sum.metadata) {
    mcap::MetadataRecord r;
    if (const mcap::ReadError e = reader.metadataAt(mi, r); !e.ok()) {
      log->problem_ = {LogStatus::Corrupt, e.offset, e.record, e.what};
      return log;
    }
    if (!log->addMetadata(r)) return log;
  }
  // Keep what follows the checkpoint at `after` (exclusive; from the start when
  // after < 0) up to the checkpoint at `until` (inclusive), in file order.
  bool open = after < 0;
  std::map<std::uint16_t, std::size_t> index;
  for (std::size_t i = 0; i < log->channels_.size(); ++i) index[log->channels_[i].id] = i;
  for (const mcap::ChunkIndexInfo& ci : sum.chunks) {
    if (static_cast<Time>(ci.message_end_time) < std::max<Time>(after, 0) || static_cast<Time>(ci.message_start_time) > until) continue;
    bool done = false;
    const mcap::ReadError e = reader.chunkMessages(ci, [&](const mcap::Message& m) {
      if (done) return;
      const bool hash = m.channel_id == kHashChannelId;
      if (!open) {
        if (hash && static_cast<Time>(m.log_time) == after) open = true;
        return;
      }
      const auto it = index.find(m.channel_id);
      log->addMessage(m, it == index.end() ? nullptr : &log->channels_[it->second]);
      if (hash && static_cast<Time>(m.log_time) == until) done = true;
    });
    ++log->chunk_count_;
    if (!e.ok()) {
      log->problem_ = {LogStatus::Corrupt, e.offset, e.record, e.what};
      return log;
    }
    if (done) break;
  }
  log->finishLoad();
  return log;
}

bool LogFile::digestOnly(const std::string& topic) const {
  return std::binary_search(digest_only_.begin(), digest_only_.end(), topic);
}

std::uint64_t LogFile::digestedCount(const std::string& topic) const {
  std::uint64_t n = 0;
  for (const auto& w : digests_)
    if (const auto it = w.channels.find(topic); it != w.channels.end()) n += it->second.count;
  return n;
}

std::map<std::string, WindowDigest> LogFile::windowDigests(std::size_t k, const std::vector<std::string>& topics) const {
  std::map<std::string, WindowDigest> out;
  if (k >= checkpoints_.size()) return out;
  const Time end = checkpoints_[k].end;
  const auto w = std::lower_bound(digests_.begin(), digests_.end(), end, [](const DigestWindow& d, Time t) { return d.end < t; });
  std::vector<std::uint16_t> folded;
  for (const auto& t : topics) {
    if (digestOnly(t)) {
      if (w != digests_.end() && w->end == end && w->channels.count(t)) out[t] = w->channels.at(t);
    } else if (const LogChannel* c = channelByTopic(t)) {
      folded.push_back(c->id);
    }
  }
  const std::size_t from = k == 0 ? 0 : checkpoints_[k - 1].message_index;
  for (std::size_t i = from; i < checkpoints_[k].message_index; ++i) {
    const LogMessage& m = messages_[i];
    if (std::find(folded.begin(), folded.end(), m.channel) != folded.end())
      out[channel(m.channel)->topic].add(m.log_time, m.publish_time, m.data);
  }
  return out;
}

const LogChannel* LogFile::channel(std::uint16_t id) const {
  const auto it = std::lower_bound(channels_.begin(), channels_.end(), id, [](const LogChannel& c, std::uint16_t i) { return c.id < i; });
  return it != channels_.end() && it->id == id ? &*it : nullptr;
}

const LogChannel* LogFile::channelByTopic(const std::string& topic) const {
  for (const auto& c : channels_)
    if (c.topic == topic) return &c;
  return nullptr;
}

const KeyValues* LogFile::metadata(const std::string& name) const {
  for (const auto& [n, kv] : metadata_)
    if (n == name) return &kv;
  return nullptr;
}

std::string LogFile::metadataValue(const std::string& name, const std::string& key) const {
  if (const KeyValues* kv = metadata(name))
    for (const auto& [k, v] : *kv)
      if (k == key) return v;
  return "";
}

const std::string* LogFile::attachment(const std::string& name) const {
  for (const auto& [n, d] : attachments_)
    if (n == name) return &d;
  return nullptr;
}

KeyValues LogFile::platformKey() const {
  KeyValues out;
  const KeyValues* fp = metadata("terrace.fingerprint");
  if (!fp) return out;
  const Fingerprint mine = buildFingerprint();
  for (const auto& [k, v] : *fp) {
    bool platform = false;
    for (const auto& p : mine.platform) platform |= p.first == k;
    if (platform) out.emplace_back(k, v);
  }
  return out;
}

std::string LogFile::hash() const {
  const std::string h = metadataValue("terrace.result", "hash");
  if (!h.empty()) return h;
  return checkpoints_.empty() ? HashChain{}.hex() : checkpoints_.back().chain.hex();
}

Time LogFile::startTime() const {
  const std::string s = metadataValue("terrace.run", "start_ns");
  return parseTime(s, 0);
}

Time LogFile::endTime() const {
  const std::string s = metadataValue("terrace.result", "end_ns");
  const Time fallback = checkpoints_.empty() ? startTime() : checkpoints_.back().end;
  return s.empty() ? fallback : parseTime(s, fallback);
}

std::unique_ptr<google::protobuf::Message> LogFile::decode(const LogMessage& m) const {
  const LogChannel* c = channel(m.channel);
  if (!c || !c->type) return nullptr;
  const google::protobuf::Message* proto = factory_.GetPrototype(c->type);
  if (!proto) return nullptr;
  std::unique_ptr<google::protobuf::Message> msg(proto->New());
  if (!msg->ParseFromString(m.data)) return nullptr;
  return msg;
}

}  // namespace terrace
