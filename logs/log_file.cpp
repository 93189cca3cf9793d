#include "logs/log_file.hpp"

#include <google/protobuf/descriptor.pb.h>

#include <algorithm>
#include <set>
#include <cstdio>
#include <sstream>

#include "engine/msgs/terrace_msgs.pb.h"
#include "logs/signature.hpp"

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
  if (chain.found) {
    char window[96];
    std::snprintf(window, sizeof window, "window %.6f-%.6f s", toSeconds(chain.window_start), toSeconds(chain.window_end));
    std::string where = window;
    if (!chain.channel.empty()) where += ", channel " + chain.channel;
    if (chain.message_time >= 0) {
      char t[48];
      std::snprintf(t, sizeof t, " (first message at %.6f s)", toSeconds(chain.message_time));
      where += t;
    }
    return path + ": corrupt: its hash chain does not recompute: " + where + ": " + chain.what;
  }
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
  } else {
    // A digest-only channel carries no messages and so no schema; its type is named.
    for (const auto& [k, v] : c.metadata)
      if (k == "terrace.schema") ch.schema_name = v;
  }
  channels_.push_back(ch);
}

void LogFile::addMessage(const mcap::Message& m, LogChannel* channel, bool keep) {
  if (channel) ++channel->count;
  if (m.channel_id == kHashChannelId) {
    HashCheckpoint cp;
    if (cp.ParseFromArray(m.data.data(), static_cast<int>(m.data.size()))) {
      Checkpoint k{cp.end_ns(), {cp.chain_high(), cp.chain_low()}, cp.message_count(), messages_.size(), {}};
      for (const auto& e : cp.channels()) {
        const auto id = static_cast<std::uint16_t>(e.channel());
        k.channels.push_back({id, {e.digest(), e.count()}});
        if (std::binary_search(digest_only_ids_.begin(), digest_only_ids_.end(), id)) {
          if (digested_count_.size() <= id) digested_count_.resize(id + 1u, 0);
          digested_count_[id] += e.count();
        }
      }
      checkpoints_.push_back(std::move(k));
    }
  }
  if (keep || m.channel_id == kHashChannelId)
    messages_.push_back({m.channel_id, m.sequence, static_cast<Time>(m.log_time), static_cast<Time>(m.publish_time), std::string(m.data)});
}

bool LogFile::addMetadata(const mcap::MetadataRecord& r) {
  metadata_.emplace_back(r.name, r.entries);
  if (r.name == "terrace.format")
    for (const auto& [k, val] : r.entries)
      if (k == "format_version") {
        if (val == "1" || val == std::to_string(kLogFormatVersion)) {
          format_version_ = val == "1" ? 1 : kLogFormatVersion;
          continue;
        }
        problem_ = {LogStatus::UnsupportedVersion, 0, "Metadata terrace.format",
                    "format_version " + val + " is not supported by this build (it reads versions 1 and " +
                        std::to_string(kLogFormatVersion) + ")", {}};
        return false;
      }
  if (r.name == "terrace.digest_only") {
    if (format_version_ == 1) {
      problem_ = {LogStatus::UnsupportedVersion, 0, "Metadata terrace.digest_only",
                  "a thinned log of format 1, whose hash chain cannot be recomputed from what it holds; re-record it with "
                  "this terrace (terrace golden update)", {}};
      return false;
    }
    for (const auto& [k, v] : r.entries)
      if (k == "ids") {
        std::stringstream ids(v);
        for (std::string id; std::getline(ids, id, ',');)
          if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos && id.size() <= 5 && std::stoul(id) <= 0xFFFF)
            digest_only_ids_.push_back(static_cast<std::uint16_t>(std::stoul(id)));
      }
    std::sort(digest_only_ids_.begin(), digest_only_ids_.end());
  }
  return true;
}

void LogFile::finishLoad() {
  std::sort(channels_.begin(), channels_.end(), [](const LogChannel& a, const LogChannel& b) { return a.id < b.id; });
  std::set<std::string> digest_only;
  for (const std::uint16_t id : digest_only_ids_)
    if (const LogChannel* c = channel(id)) digest_only.insert(c->topic);
  digest_only_.assign(digest_only.begin(), digest_only.end());
}

std::unique_ptr<LogFile> LogFile::load(const std::string& path, bool keep_messages) {
  std::unique_ptr<LogFile> log(new LogFile());
  log->path_ = path;
  mcap::Reader reader(path);
  std::map<std::uint16_t, mcap::Schema> schemas;
  std::map<std::uint16_t, std::size_t> channel_index;
  bool version_ok = true;
  ChainAudit audit;

  mcap::Reader::Visitor v;
  v.schema = [&](const mcap::Schema& s) { schemas[s.id] = s; };
  v.channel = [&](const mcap::Channel& c) {
    const auto it = schemas.find(c.schema_id);
    channel_index[c.id] = log->channels_.size();
    log->addChannel(c, it == schemas.end() ? nullptr : &it->second);
    audit.channel(c.id, c.topic);
    if (c.id == kFormat1DigestChannelId && log->format_version_ == 1 && version_ok) {
      log->problem_ = {LogStatus::UnsupportedVersion, 0, "Channel /terrace/digest",
                       "a thinned log of format 1, whose hash chain cannot be recomputed from what it holds; re-record it "
                       "with this terrace (terrace golden update)", {}};
      version_ok = false;
    }
  };
  v.message = [&](const mcap::Message& m) {
    if (!version_ok) return;
    const auto it = channel_index.find(m.channel_id);
    log->addMessage(m, it == channel_index.end() ? nullptr : &log->channels_[it->second], keep_messages);
    if (m.channel_id == kHashChannelId) audit.checkpoint(static_cast<Time>(m.log_time), m.data);
    else audit.message(m.channel_id, static_cast<Time>(m.log_time), static_cast<Time>(m.publish_time), m.data);
  };
  v.metadata = [&](const mcap::MetadataRecord& r) {
    version_ok = log->addMetadata(r) && version_ok;
    if (r.name == "terrace.format") audit.format(log->format_version_);
    if (r.name == "terrace.result") audit.result(r.entries);
    else audit.metadata(r.name, r.entries);
  };
  v.attachment = [&](const mcap::Attachment& a) { log->attachments_.emplace_back(a.name, a.data); };

  const mcap::ReadError err = reader.scan(v);
  log->chunk_count_ = reader.chunksRead();
  // A channel that never carried a message (a digest-only one) appears only in the summary.
  for (const auto& [id, c] : reader.summary().channels)
    if (!channel_index.count(id)) {
      for (const auto& [sid, schema] : reader.summary().schemas)
        if (!schemas.count(sid)) schemas[sid] = schema;
      v.channel(c);
    }
  if (version_ok && audit.finding().found) {
    log->problem_ = {LogStatus::Corrupt, 0, "/terrace/hash", audit.finding().what, audit.finding()};
  } else if (version_ok && !err.ok()) {
    log->problem_ = {err.status == mcap::ReadStatus::Truncated ? LogStatus::Truncated : LogStatus::Corrupt, err.offset,
                     err.record, err.what, {}};
  }
  if (version_ok && err.ok() && !log->problem_.chain.found && !log->metadata("terrace.result"))
    log->problem_ = {LogStatus::Truncated, 0, "Metadata terrace.result", "the run did not finish (no result record)", {}};
  if (version_ok && err.ok() && !log->metadata("terrace.format"))
    log->problem_ = {LogStatus::Corrupt, 0, "Metadata terrace.format", "not a terrace log (no terrace.format record)", {}};
  log->finishLoad();
  // A signed log changed after signing is as corrupt as one whose chain does not recompute.
  if (log->complete() && log->metadata("terrace.signature")) {
    const SignatureCheck sig = checkSignature(*log);
    if (!sig.valid)
      log->problem_ = {LogStatus::Corrupt, 0, "Metadata terrace.signature",
                       "its signature (" + sig.signer + ", " + sig.key_id + ") does not hold: " + sig.what, {}};
  }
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
      log->problem_ = {LogStatus::Corrupt, e.offset, e.record, e.what, {}};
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
      log->problem_ = {LogStatus::Corrupt, e.offset, e.record, e.what, {}};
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
  const LogChannel* c = channelByTopic(topic);
  return c && c->id < digested_count_.size() ? digested_count_[c->id] : 0;
}

std::map<std::string, WindowDigest> LogFile::windowDigests(std::size_t k, const std::vector<std::string>& topics) const {
  std::map<std::string, WindowDigest> out;
  if (k >= checkpoints_.size()) return out;
  for (const ChannelWindow& e : checkpoints_[k].channels)
    if (const LogChannel* c = channel(e.channel); c && std::find(topics.begin(), topics.end(), c->topic) != topics.end())
      out[c->topic] = e.digest;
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
