#include "logs/chain_audit.hpp"

#include <xxhash.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <sstream>

#include "engine/msgs/terrace_msgs.pb.h"

namespace terrace {
namespace {

std::string seconds(Time t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", toSeconds(t));
  return buf;
}

std::string describe(const WindowDigest* d) {
  if (!d) return "no messages";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%u messages, digest %016llx", d->count, static_cast<unsigned long long>(d->digest));
  return buf;
}

// "12345" -> 12345; anything else -> nullopt.
std::optional<std::uint64_t> parseCount(const std::string& s, int base = 10) {
  if (s.empty()) return std::nullopt;
  std::size_t used = 0;
  try {
    const unsigned long long v = std::stoull(s, &used, base);
    if (used != s.size()) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string value(const KeyValues& kv, const std::string& key) {
  for (const auto& [k, v] : kv)
    if (k == key) return v;
  return "";
}

}  // namespace

void ChainAudit::format(int version) { version_ = version; }

void ChainAudit::metadata(const std::string& name, const KeyValues& entries) {
  if (finding_.found) return;
  if (name == "terrace.digest_only") {
    std::stringstream ids(value(entries, "ids"));
    for (std::string id; std::getline(ids, id, ',');) {
      const auto c = parseCount(id);
      if (!c || *c > 0xFFFF) return fail("", -1, "terrace.digest_only names channel '" + id + "'");
      if (digest_only_.size() <= *c) digest_only_.resize(*c + 1, false);
      digest_only_[*c] = true;
    }
  } else if (name == "terrace.resume") {
    // A resumed run's log starts inside a window: the chain, the count and the
    // window's folds as the uninterrupted run had them at the snapshot.
    const std::string chain = value(entries, "chain");
    const auto count = parseCount(value(entries, "message_count"));
    const auto start = parseCount(value(entries, "window_start_ns"));
    const auto order = parseCount(value(entries, "window_order"), 16);
    if (chain.size() != 32 || !count || !start || !order) return fail("", -1, "terrace.resume is malformed");
    const auto high = parseCount(chain.substr(0, 16), 16), low = parseCount(chain.substr(16), 16);
    if (!high || !low) return fail("", -1, "terrace.resume: chain '" + chain + "' is not 32 hex digits");
    chain_ = {*high, *low};
    window_start_ = last_end_ = static_cast<Time>(*start);
    std::vector<ChannelWindow> open;
    std::uint64_t pre_start = 0;
    std::stringstream list(value(entries, "window_channels"));
    for (std::string item; std::getline(list, item, ';');) {
      unsigned channel = 0, n = 0;
      unsigned long long digest = 0;
      if (std::sscanf(item.c_str(), "%u:%u:%llx", &channel, &n, &digest) != 3 || channel > 0xFFFF)
        return fail("", -1, "terrace.resume: window entry '" + item + "'");
      open.push_back({static_cast<std::uint16_t>(channel), {digest, n}});
      pre_start += n;
    }
    if (pre_start > *count) return fail("", -1, "terrace.resume: its window holds more messages than the run");
    total_ = *count - pre_start;
    window_ = OpenWindow::from(*order, open);
  }
}

void ChainAudit::channel(std::uint16_t id, const std::string& topic) {
  if (topics_.size() <= id) topics_.resize(id + 1u);
  topics_[id] = topic;
}

std::string ChainAudit::topic(std::uint16_t id) const {
  return id < topics_.size() && !topics_[id].empty() ? topics_[id] : "channel " + std::to_string(id);
}

void ChainAudit::fail(const std::string& channel, Time message_time, const std::string& what) {
  if (finding_.found) return;
  finding_ = {true, window_start_, last_end_ < window_start_ ? window_start_ : last_end_, channel, message_time, what};
}

void ChainAudit::message(std::uint16_t channel, Time log_time, Time publish_time, std::string_view bytes) {
  if (finding_.found) return;
  if (version_ == 1) {
    ++count_;
    if (!tick_open_ || log_time != tick_time_) {
      closeTickV1();
      tick_open_ = true;
      tick_time_ = log_time;
    }
    struct {
      std::uint16_t id;
      std::uint16_t pad;
      std::uint32_t size;
      std::int64_t log_time, publish_time;
    } head{channel, 0, static_cast<std::uint32_t>(bytes.size()), log_time, publish_time};
    const auto* h = reinterpret_cast<const std::uint8_t*>(&head);
    tick_bytes_.insert(tick_bytes_.end(), h, h + sizeof head);
    tick_bytes_.insert(tick_bytes_.end(), bytes.begin(), bytes.end());
    return;
  }
  if (log_time < window_start_)
    return fail(topic(channel), log_time,
                "a message at t=" + seconds(log_time) + " s comes after the checkpoint at " + seconds(window_start_) + " s");
  if (digestOnly(channel))
    return fail(topic(channel), log_time, "a message on a channel the log declares digest-only");
  if (first_time_.size() <= channel) first_time_.resize(channel + 1u, -1);
  if (first_time_[channel] < 0) first_time_[channel] = log_time;
  latest_ = std::max(latest_, log_time);
  if (latest_ == log_time) latest_channel_ = channel;
  window_.add(channel, log_time, publish_time, bytes);
}

void ChainAudit::closeTickV1() {
  if (!tick_open_) return;
  const XXH128_hash_t d = XXH3_128bits(tick_bytes_.data(), tick_bytes_.size());
  const std::uint64_t buf[5] = {chain_.high, chain_.low, static_cast<std::uint64_t>(tick_time_), d.high64, d.low64};
  const XXH128_hash_t c = XXH3_128bits(buf, sizeof buf);
  chain_ = {c.high64, c.low64};
  tick_bytes_.clear();
  tick_open_ = false;
}

void ChainAudit::checkpointV1(Time end, const HashChain& chain, std::uint64_t count) {
  if (tick_open_ && tick_time_ < end) closeTickV1();
  if (!(chain == chain_) || count != count_)
    fail("", -1, "the messages before the checkpoint at " + seconds(end) + " s recompute to chain " + chain_.hex() + " (" +
                     std::to_string(count_) + " messages); the log stores " + chain.hex() + " (" + std::to_string(count) + ")");
  window_start_ = last_end_ = end;
}

void ChainAudit::checkpoint(Time log_time, std::string_view record) {
  if (finding_.found) return;
  HashCheckpoint cp;
  if (!cp.ParseFromArray(record.data(), static_cast<int>(record.size())))
    return fail("", -1, "a /terrace/hash record at t=" + seconds(log_time) + " s does not parse");
  const Time end = cp.end_ns();
  const HashChain stored_chain{cp.chain_high(), cp.chain_low()};
  if (end != log_time || end <= last_end_)
    return fail("", -1, "a checkpoint for " + seconds(end) + " s at log time " + seconds(log_time) + " s, after one at " +
                            seconds(last_end_) + " s");
  if (version_ == 1) return checkpointV1(end, stored_chain, cp.message_count());
  last_end_ = end;
  if (latest_ >= end)
    return fail(topic(latest_channel_), latest_, "a message at t=" + seconds(latest_) + " s is written before the checkpoint at " +
                                                     seconds(end) + " s");
  std::vector<ChannelWindow> stored;
  std::uint64_t stored_count = 0;
  for (const auto& e : cp.channels()) {
    if (e.channel() > 0xFFFF || (!stored.empty() && e.channel() <= stored.back().channel))
      return fail("", -1, "the checkpoint at " + seconds(end) + " s lists channel " + std::to_string(e.channel()) + " out of order");
    stored.push_back({static_cast<std::uint16_t>(e.channel()), {e.digest(), e.count()}});
    stored_count += e.count();
  }
  // Every written channel's entry against its recomputed messages; a digest-only one's stands for it.
  const std::vector<ChannelWindow> mine = window_.entries();
  std::size_t i = 0, j = 0;
  while (i < stored.size() || j < mine.size()) {
    const std::uint16_t c = j == mine.size() || (i < stored.size() && stored[i].channel < mine[j].channel) ? stored[i].channel
                                                                                                          : mine[j].channel;
    const WindowDigest* s = i < stored.size() && stored[i].channel == c ? &stored[i++].digest : nullptr;
    const WindowDigest* m = j < mine.size() && mine[j].channel == c ? &mine[j++].digest : nullptr;
    if (digestOnly(c)) continue;  // its messages would have failed in message()
    if (s && m && *s == *m) continue;
    const Time first = c < first_time_.size() ? first_time_[c] : -1;
    return fail(topic(c), first,
                "its messages recompute to " + describe(m) + "; the checkpoint stores " + describe(s) + (s && !m ? " (messages missing)" : ""));
  }
  const bool thinned = std::find(digest_only_.begin(), digest_only_.end(), true) != digest_only_.end();
  if (!thinned && cp.order() != window_.order())
    return fail("", -1, "the window's messages are not in the order the log recorded them (order fold differs)");
  const HashChain chain = nextChain(chain_, end, cp.order(), stored);
  if (!(chain == stored_chain))
    return fail("", -1, "the checkpoint's chain " + stored_chain.hex() + " does not follow from its entries and the chain before it (" +
                            chain.hex() + ")");
  total_ += stored_count;
  if (cp.message_count() != total_)
    return fail("", -1, "the checkpoint counts " + std::to_string(cp.message_count()) + " messages; its windows hold " +
                            std::to_string(total_));
  chain_ = chain;
  window_start_ = end;
  window_.clear();
  std::fill(first_time_.begin(), first_time_.end(), -1);
  latest_ = -1;
}

void ChainAudit::result(const KeyValues& entries) {
  if (finding_.found) return;
  if (version_ == 1) closeTickV1();
  if (version_ != 1 && !window_.entries().empty())
    return fail(topic(latest_channel_), latest_, "messages after the last checkpoint (" + seconds(last_end_) + " s)");
  const std::string hash = value(entries, "hash");
  const auto count = parseCount(value(entries, "message_count"));
  const std::uint64_t mine = version_ == 1 ? count_ : total_;
  if (hash != chain_.hex())
    return fail("", -1, "the result's hash " + hash + " is not the chain the log's messages give (" + chain_.hex() + ")");
  if (!count || *count != mine)
    return fail("", -1, "the result counts " + value(entries, "message_count") + " messages; the log holds " + std::to_string(mine));
}

}  // namespace terrace
