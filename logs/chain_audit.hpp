#pragma once
// Recomputes a log's hash chain from what the log holds, record by record in
// file order (logs/hash_chain.hpp), and names the first place where a stored
// value disagrees: a checkpoint's per-channel entry against the channel's
// messages, its order fold, its chain against the entries, its message count,
// or the result's hash. Every command that judges a log reads it through this
// (LogFile::load), so a log rewritten with one byte changed — every record
// well formed, every CRC right — is a corrupt log, not a pass.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "logs/fingerprint.hpp"
#include "logs/hash_chain.hpp"

namespace terrace {

struct ChainFinding {
  bool found = false;
  Time window_start = 0, window_end = 0;  // the checkpoint window
  std::string channel;                    // its topic ("" when the window as a whole disagrees)
  Time message_time = -1;                 // the channel's first message in the window, when there is one
  std::string what;
};

class ChainAudit {
 public:
  // From the terrace.format record (which comes first). Format 1: a chain per
  // instant over the messages' bytes (logs before format 2; not thinned ones).
  void format(int version);
  // Metadata that bears on the chain: terrace.digest_only (channels hashed but
  // not written), terrace.resume (a resumed run's chain and open window at its start).
  void metadata(const std::string& name, const KeyValues& entries);
  void channel(std::uint16_t id, const std::string& topic);
  void message(std::uint16_t channel, Time log_time, Time publish_time, std::string_view bytes);
  void checkpoint(Time log_time, std::string_view record);  // a /terrace/hash message
  void result(const KeyValues& entries);                    // terrace.result
  const ChainFinding& finding() const { return finding_; }
  HashChain chain() const { return chain_; }

 private:
  void fail(const std::string& channel, Time message_time, const std::string& what);
  void checkpointV1(Time end, const HashChain& chain, std::uint64_t count);
  void closeTickV1();
  std::string topic(std::uint16_t id) const;
  bool digestOnly(std::uint16_t id) const { return id < digest_only_.size() && digest_only_[id]; }

  int version_ = kLogFormatVersion;
  ChainFinding finding_;
  std::vector<std::string> topics_;   // by channel id
  std::vector<bool> digest_only_;     // by channel id
  HashChain chain_;
  std::uint64_t total_ = 0;           // messages before the open window, from the checkpoints' entries
  Time window_start_ = 0;
  Time last_end_ = -1;                // the newest checkpoint's end
  OpenWindow window_;                 // recomputed from the written messages
  std::vector<Time> first_time_;      // by channel id: its first message in the open window (-1 none)
  Time latest_ = -1;                  // the open window's latest message, and its channel
  std::uint16_t latest_channel_ = 0;
  // Format 1: messages seen, and the open instant.
  std::uint64_t count_ = 0;
  std::vector<std::uint8_t> tick_bytes_;
  bool tick_open_ = false;
  Time tick_time_ = 0;
};

}  // namespace terrace
