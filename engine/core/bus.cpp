#include "engine/core/bus.hpp"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

#include <algorithm>
#include <iterator>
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
  publishReserved(id, bytes, start, visible, next_order_++);
}

void Bus::publishReserved(TopicId id, const std::string& bytes, Time start, Time visible, std::uint64_t order) {
  if (visible <= now_ || visible < start) throw std::logic_error("bus: a reserved publish on " + topic(id).name + " is not in flight");
  Pending p{visible, order, id, start, bytes};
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
  s.latest_start = start;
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

namespace {

// A slot as a snapshot holds it: the messages as their deterministic bytes.
struct SlotImage {
  bool has_latest = false;  // pass-through topics never have one
  std::string latest;
  Time latest_time = -1, latest_start = -1;
  std::uint64_t count = 0;
  std::vector<std::string> history;  // oldest first
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.has_latest, s.latest, s.latest_time, s.latest_start, s.count, s.history);
  }
};

std::unique_ptr<google::protobuf::Message> decode(const Topic& topic, const std::string& bytes, const char* what) {
  std::unique_ptr<google::protobuf::Message> m(google::protobuf::MessageFactory::generated_factory()->GetPrototype(topic.type)->New());
  if (!m->ParseFromString(bytes)) throw ArchiveError(std::string("snapshot: undecodable ") + what + " on " + topic.name);
  return m;
}

}  // namespace

template <class A, class S>
void Bus::fields(A& a, S& bus) {
  a.tag("bus");
  std::vector<std::string> names;
  if constexpr (!A::kLoading)
    for (const Topic& t : bus.topics_) names.push_back(t.name);
  a(names);
  if constexpr (A::kLoading) {
    if (names.size() != bus.topics_.size()) throw ArchiveError("snapshot: topic count differs from this build's stack");
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] != bus.topics_[i].name)
        throw ArchiveError("snapshot: topic " + names[i] + " where " + bus.topics_[i].name + " expected");
  }
  for (std::size_t i = 0; i < bus.slots_.size(); ++i) {
    auto& s = bus.slots_[i];
    SlotImage image;
    if constexpr (!A::kLoading) {
      image.has_latest = s.latest != nullptr;
      if (s.latest) image.latest = serializeDeterministic(*s.latest);
      image.latest_time = s.latest_time;
      image.latest_start = s.latest_start;
      image.count = s.count;
      for (const auto& m : s.history) image.history.push_back(serializeDeterministic(*m));
    }
    a(image);
    if constexpr (A::kLoading) {
      const Topic& topic = bus.topics_[i];
      if (image.history.size() > s.history_depth)
        throw ArchiveError("snapshot: more history on " + topic.name + " than this build keeps");
      s.latest = image.has_latest ? decode(topic, image.latest, "message") : nullptr;
      s.latest_time = image.latest_time;
      s.latest_start = image.latest_start;
      s.count = image.count;
      s.history.clear();
      for (const std::string& m : image.history) s.history.push_back(decode(topic, m, "history"));
    }
  }
  std::vector<Pending> pending;  // the archive takes vectors, not deques
  if constexpr (!A::kLoading) pending.assign(bus.pending_.begin(), bus.pending_.end());
  a(pending, bus.next_order_, bus.now_);
  if constexpr (A::kLoading) {
    for (const Pending& p : pending)
      if (p.id == 0 || p.id > bus.topics_.size()) throw ArchiveError("snapshot: bad pending topic id");
    bus.pending_.assign(std::make_move_iterator(pending.begin()), std::make_move_iterator(pending.end()));
  }
}
template void Bus::fields(ArchiveWriter&, const Bus&);
template void Bus::fields(ArchiveReader&, Bus&);


}  // namespace terrace
