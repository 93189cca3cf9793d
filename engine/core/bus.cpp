#include "engine/core/bus.hpp"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "engine/core/archive.hpp"

namespace terrace {

std::string serializeDeterministic(const google::protobuf::Message& m) {
  std::string out;
  {
    google::protobuf::io::StringOutputStream sos(&out);
    google::protobuf::io::CodedOutputStream cos(&sos);
    cos.SetSerializationDeterministic(true);
    m.SerializeToCodedStream(&cos);
  }
  return out;
}

TopicId Bus::declareTopic(const std::string& name, const google::protobuf::Descriptor* type, bool recorded) {
  if (find(name) != 0) throw std::logic_error("bus: topic declared twice: " + name);
  if (topics_.size() >= 0xFFFF) throw std::logic_error("bus: too many topics");
  topics_.push_back(Topic{name, type, recorded});
  slots_.emplace_back();
  const auto id = static_cast<TopicId>(topics_.size());
  if (sink_ && recorded) sink_->declare(id, topics_.back());
  return id;
}

TopicId Bus::find(const std::string& name) const {
  for (std::size_t i = 0; i < topics_.size(); ++i)
    if (topics_[i].name == name) return static_cast<TopicId>(i + 1);
  return 0;
}

void Bus::setSink(RecordSink* sink) {
  sink_ = sink;
  if (!sink_) return;
  for (std::size_t i = 0; i < topics_.size(); ++i)
    if (topics_[i].recorded) sink_->declare(static_cast<TopicId>(i + 1), topics_[i]);
}

void Bus::publish(TopicId id, const google::protobuf::Message& msg, Time start, Time visible) {
  if (msg.GetDescriptor() != topic(id).type)
    throw std::logic_error("bus: wrong message type on " + topic(id).name);
  deliverBytes(id, serializeDeterministic(msg), start, visible);
}

void Bus::deliverBytes(TopicId id, const std::string& bytes, Time start, Time visible) {
  if (visible < start) throw std::logic_error("bus: negative latency on " + topic(id).name);
  if (visible <= now_) {
    deliver(id, bytes, start, visible);
    return;
  }
  Pending p{visible, next_order_++, id, start, bytes};
  auto it = std::upper_bound(pending_.begin(), pending_.end(), p, [](const Pending& a, const Pending& b) {
    // Same visible time: publish time, then publish order (the same in a run;
    // replay puts recorded inputs back in flight late, by their publish time).
    return a.visible != b.visible ? a.visible < b.visible : a.start != b.start ? a.start < b.start : a.order < b.order;
  });
  pending_.insert(it, std::move(p));
}

Time Bus::nextPending() const {
  return pending_.empty() ? std::numeric_limits<Time>::max() : pending_.front().visible;
}

void Bus::deliverUpTo(Time t) {
  while (!pending_.empty() && pending_.front().visible <= t) {
    Pending p = std::move(pending_.front());
    pending_.pop_front();
    deliver(p.id, p.bytes, p.start, p.visible);
  }
}

void Bus::deliver(TopicId id, const std::string& bytes, Time start, Time visible) {
  Slot& s = slots_.at(id - 1);
  s.latest_time = visible;
  ++s.count;
  if (sink_ && topic(id).recorded) sink_->record(id, visible, start, bytes);
  if (!topic(id).type) return;  // pass-through topic (replay of a type this build does not know)
  if (!s.latest) s.latest.reset(google::protobuf::MessageFactory::generated_factory()->GetPrototype(topic(id).type)->New());
  if (!s.latest->ParseFromString(bytes)) throw std::runtime_error("bus: undecodable message on " + topic(id).name);
  if (s.history_depth == 0) return;
  std::unique_ptr<google::protobuf::Message> kept;
  if (s.history.size() == s.history_depth) {
    kept = std::move(s.history.front());  // reuse the oldest one's storage
    s.history.pop_front();
  } else {
    kept.reset(s.latest->New());
  }
  kept->CopyFrom(*s.latest);
  s.history.push_back(std::move(kept));
}

void Bus::keepHistory(TopicId id, std::size_t depth) {
  Slot& s = slots_.at(id - 1);
  if (!topic(id).type) throw std::logic_error("bus: no history of a pass-through topic: " + topic(id).name);
  s.history_depth = depth;
  while (s.history.size() > depth) s.history.pop_front();
}

void Bus::save(ArchiveWriter& out) const {
  out.tag("bus");
  out.u64(topics_.size());
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    out.str(topics_[i].name);
    const Slot& s = slots_[i];
    out.boolean(s.latest != nullptr);  // pass-through topics never have one
    if (s.latest) out.str(serializeDeterministic(*s.latest));
    out.i64(s.latest_time);
    out.u64(s.count);
    out.u64(s.history.size());
    for (const auto& m : s.history) out.str(serializeDeterministic(*m));
  }
  out.u64(pending_.size());
  for (const Pending& p : pending_) {
    out.i64(p.visible);
    out.u64(p.order);
    out.u32(p.id);
    out.i64(p.start);
    out.str(p.bytes);
  }
  out.u64(next_order_);
  out.i64(now_);
}

void Bus::load(ArchiveReader& in) {
  in.tag("bus");
  if (in.u64() != topics_.size()) throw ArchiveError("snapshot: topic count differs from this build's stack");
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    const std::string name = in.str();
    if (name != topics_[i].name) throw ArchiveError("snapshot: topic " + name + " where " + topics_[i].name + " expected");
    Slot& s = slots_[i];
    s.latest.reset();
    if (in.boolean()) {
      s.latest.reset(google::protobuf::MessageFactory::generated_factory()->GetPrototype(topics_[i].type)->New());
      if (!s.latest->ParseFromString(in.str())) throw ArchiveError("snapshot: undecodable message on " + name);
    }
    s.latest_time = in.i64();
    s.count = in.u64();
    const std::uint64_t kept = in.u64();
    if (kept > s.history_depth) throw ArchiveError("snapshot: more history on " + name + " than this build keeps");
    s.history.clear();
    for (std::uint64_t k = 0; k < kept; ++k) {
      s.history.emplace_back(google::protobuf::MessageFactory::generated_factory()->GetPrototype(topics_[i].type)->New());
      if (!s.history.back()->ParseFromString(in.str())) throw ArchiveError("snapshot: undecodable history on " + name);
    }
  }
  pending_.clear();
  const std::uint64_t n = in.u64();
  for (std::uint64_t k = 0; k < n; ++k) {
    Pending p;
    p.visible = in.i64();
    p.order = in.u64();
    p.id = static_cast<TopicId>(in.u32());
    p.start = in.i64();
    p.bytes = in.str();
    if (p.id == 0 || p.id > topics_.size()) throw ArchiveError("snapshot: bad pending topic id");
    pending_.push_back(std::move(p));
  }
  next_order_ = in.u64();
  now_ = in.i64();
}

}  // namespace terrace
