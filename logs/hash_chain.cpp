#include "logs/hash_chain.hpp"

#include <fnmatch.h>
#include <xxhash.h>

#include <cstdio>

namespace terrace {

void WindowDigest::add(Time log_time, Time publish_time, std::string_view bytes) {
  const std::uint64_t head[3] = {static_cast<std::uint64_t>(log_time), static_cast<std::uint64_t>(publish_time), bytes.size()};
  digest = XXH3_64bits_withSeed(bytes.data(), bytes.size(), XXH3_64bits_withSeed(head, sizeof head, digest));
  ++count;
}

std::string HashChain::hex() const {
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(high), static_cast<unsigned long long>(low));
  return buf;
}

void OpenWindow::add(std::uint16_t channel, Time log_time, Time publish_time, std::string_view bytes) {
  if (channels_.size() <= channel) channels_.resize(channel + 1u);
  channels_[channel].add(log_time, publish_time, bytes);
  order_ = XXH3_64bits_withSeed(&channel, sizeof channel, order_);
}

OpenWindow OpenWindow::from(std::uint64_t order, const std::vector<ChannelWindow>& entries) {
  OpenWindow w;
  for (const ChannelWindow& e : entries) {
    if (w.channels_.size() <= e.channel) w.channels_.resize(e.channel + 1u);
    w.channels_[e.channel] = e.digest;
  }
  w.order_ = order;
  return w;
}

std::vector<ChannelWindow> OpenWindow::entries() const {
  std::vector<ChannelWindow> out;
  for (std::size_t c = 0; c < channels_.size(); ++c)
    if (channels_[c].count > 0) out.push_back({static_cast<std::uint16_t>(c), channels_[c]});
  return out;
}

void OpenWindow::clear() {
  for (WindowDigest& d : channels_) d = {};
  order_ = 0;
}

HashChain nextChain(const HashChain& previous, Time end, std::uint64_t order, const std::vector<ChannelWindow>& entries) {
  // Fixed-width little-endian words: the same bytes on every build.
  std::vector<std::uint64_t> words = {static_cast<std::uint64_t>(end), order};
  words.reserve(2 + 2 * entries.size());
  for (const ChannelWindow& e : entries) {
    words.push_back(static_cast<std::uint64_t>(e.channel) << 32 | e.digest.count);
    words.push_back(e.digest.digest);
  }
  const XXH128_hash_t w = XXH3_128bits(words.data(), words.size() * sizeof(std::uint64_t));
  const std::uint64_t link[4] = {previous.high, previous.low, w.high64, w.low64};
  const XXH128_hash_t c = XXH3_128bits(link, sizeof link);
  return {c.high64, c.low64};
}

bool topicMatchesAny(const std::vector<std::string>& patterns, const std::string& topic) {
  for (const auto& p : patterns)
    if (fnmatch(p.c_str(), topic.c_str(), 0) == 0) return true;
  return false;
}

}  // namespace terrace
