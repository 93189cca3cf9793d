#pragma once
// Where two logs part: the first logical time, channel and field at which they
// differ, with both values. Bit-exact logs are compared by hash checkpoints
// first and by content only inside the first window whose checkpoints differ;
// across build fingerprints every message is compared within per-channel
// tolerances instead.
#include <map>
#include <string>

#include "logs/log_file.hpp"

namespace terrace {

struct Tolerances {
  double default_abs = 0.0;
  std::map<std::string, double> per_channel;  // topic -> absolute tolerance on floating-point fields
  double forTopic(const std::string& topic) const;
};

struct Divergence {
  bool found = false;
  Time log_time = 0;
  std::string channel;
  std::string field;   // "joint_position[3]", or "(message)" for presence/order differences
  std::string a, b;    // both values as text
  std::string what;    // one sentence for people
};

// First difference between two messages' fields; tolerance 0 means bit-exact.
// Returns an empty path when they match.
bool firstFieldDifference(const google::protobuf::Message& a, const google::protobuf::Message& b, double tol,
                          std::string& path, std::string& va, std::string& vb);

// `exact` compares bits (and uses the hash checkpoints); otherwise within `tol`.
Divergence compareLogs(const LogFile& a, const LogFile& b, bool exact, const Tolerances& tol);

// Compares one recorded message with another (replay uses this per output).
Divergence compareMessages(const LogFile& log_a, const LogMessage& a, const LogFile& log_b, const LogMessage& b, double tol);

// The largest absolute difference over the floating-point fields of two
// messages of one type (0 when they agree; NaN against a number counts as
// infinite). Fields of other types are not looked at.
double maxFloatDifference(const google::protobuf::Message& a, const google::protobuf::Message& b);

// How far two logs part on each channel: messages paired in order per topic,
// the first pair that is not bit-identical, the largest absolute difference
// over their floating-point fields (and when), and where it exceeds the
// channel's tolerance. Digest-only channels compare counts only.
struct ChannelDivergence {
  std::string topic;
  std::uint64_t count_a = 0, count_b = 0;
  std::uint64_t differing = 0;  // pairs not bit-identical
  Time first = -1;              // the first such pair (or where one log's messages run out); -1 none
  double max_error = 0.0;
  Time max_at = -1;
  double tolerance = 0.0;
  std::uint64_t over = 0;       // pairs whose error exceeds the tolerance
  Time first_over = -1;
  bool digest_only = false;
};
std::vector<ChannelDivergence> channelDivergences(const LogFile& a, const LogFile& b, const Tolerances& tol);

std::string formatDivergence(const Divergence& d, const std::string& name_a, const std::string& name_b);

}  // namespace terrace
