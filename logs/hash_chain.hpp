#pragma once
// The hash chain of a terrace log (format 2): one definition, used by the
// Recorder that writes it and by every reader that recomputes it.
//
// Logical time is cut into checkpoint windows of kCheckpointPeriod (the last
// one ends at the run's end). In window k = [end_{k-1}, end_k):
//   per channel c   D_c <- XXH3-64(bytes, seed XXH3-64(log time, publish time, length, seed D_c)),  n_c += 1
//   order           O   <- XXH3-64(channel id, seed O)            (every message, in recording order)
//   window          W_k  = XXH3-128(end_k, O, (c, n_c, D_c) for every c with n_c > 0, by id)
//   chain           c_k  = XXH3-128(c_{k-1} || W_k)                 (c_0 = 0)
// Everything a window contributes is a few numbers per channel, so a log that
// keeps some channels as digests only (a thinned golden) has the same chain as
// the full run, and a reader recomputes it from whatever the log holds: the
// messages of a written channel, the stored entries of a digest-only one.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/time.hpp"

namespace terrace {

constexpr int kLogFormatVersion = 2;
constexpr Time kCheckpointPeriod = 100 * kMillisecond;
// Format 1 (read for older logs, e.g. the commits `bisect` builds): a chain per
// logical instant over the messages' bytes, checkpointed every 10 ms.
constexpr Time kCheckpointPeriodV1 = 10 * kMillisecond;

// One channel's messages in one window, folded message by message; two numbers
// of state, so a snapshot carries a half-open window.
struct WindowDigest {
  std::uint64_t digest = 0;
  std::uint32_t count = 0;
  void add(Time log_time, Time publish_time, std::string_view bytes);
  bool operator==(const WindowDigest&) const = default;
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.digest, s.count);
  }
};

struct ChannelWindow {
  std::uint16_t channel = 0;
  WindowDigest digest;
  bool operator==(const ChannelWindow&) const = default;
};

struct HashChain {
  std::uint64_t high = 0, low = 0;
  bool operator==(const HashChain&) const = default;
  std::string hex() const;  // 32 hex digits
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.high, s.low);
  }
};

// The open window: every channel's digest (indexed by channel id) and the order fold.
class OpenWindow {
 public:
  // A window restored from its entries (a resumed run's log starts inside one).
  static OpenWindow from(std::uint64_t order, const std::vector<ChannelWindow>& entries);
  void add(std::uint16_t channel, Time log_time, Time publish_time, std::string_view bytes);
  // The channels with messages, by id.
  std::vector<ChannelWindow> entries() const;
  std::uint64_t order() const { return order_; }
  bool empty() const { return entries().empty(); }
  void clear();
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.channels_, s.order_);
  }

 private:
  std::vector<WindowDigest> channels_;
  std::uint64_t order_ = 0;
};

// c_k from c_{k-1} and window k's order fold and entries (sorted by channel id).
HashChain nextChain(const HashChain& previous, Time end, std::uint64_t order, const std::vector<ChannelWindow>& entries);

// Topic patterns are shell globs (fnmatch, '*' also across '/': "/sensors/depth/*").
bool topicMatchesAny(const std::vector<std::string>& patterns, const std::string& topic);

}  // namespace terrace
