#pragma once
// The message bus: latest-value channels on the logical clock.
//
// A task publishes at its start time; the message becomes visible to readers
// (and is recorded) at start + modelled latency. Readers always see the newest
// delivered message — the seed's double buffer (perception → MPC) and triple
// buffer (MPC → MRT) are both "newest complete value", which is what this gives.
// Delivery order is (visible time, publish order), so it never depends on
// container iteration or pointers.
#include <google/protobuf/message.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/time.hpp"

namespace terrace {

class ArchiveWriter;
class ArchiveReader;

using TopicId = std::uint16_t;  // 1-based, in declaration order (= MCAP channel id)

struct Topic {
  std::string name;
  const google::protobuf::Descriptor* type = nullptr;  // null: recorded as bytes, never decoded
  bool recorded = true;
};

// Where delivered messages go (the recorder). The bus calls it in delivery order.
class RecordSink {
 public:
  virtual ~RecordSink() = default;
  virtual void declare(TopicId id, const Topic& topic) = 0;
  virtual void record(TopicId id, Time log_time, Time publish_time, const std::string& bytes) = 0;
};

std::string serializeDeterministic(const google::protobuf::Message& m);

class Bus {
 public:
  template <class T>
  TopicId declare(const std::string& name, bool recorded = true) {
    return declareTopic(name, T::descriptor(), recorded);
  }
  TopicId declareTopic(const std::string& name, const google::protobuf::Descriptor* type, bool recorded);
  TopicId find(const std::string& name) const;  // 0 when absent
  const std::vector<Topic>& topics() const { return topics_; }
  const Topic& topic(TopicId id) const { return topics_.at(id - 1); }

  void setSink(RecordSink* sink);
  void setNow(Time t) { now_ = t; }
  Time now() const { return now_; }

  // Publishes `msg` started at `start`, visible at `visible` (>= start).
  void publish(TopicId id, const google::protobuf::Message& msg, Time start, Time visible);
  // Delivers an already-serialized message (open-loop replay feeds recorded inputs this way).
  void deliverBytes(TopicId id, const std::string& bytes, Time start, Time visible);
  // A place in the publish order, taken now for messages published later
  // (a concurrent task's, engine.hpp): among messages of the same visible and
  // start time they go where a publish now would have put them.
  std::uint64_t reserveOrder() { return next_order_++; }
  // Puts a message in flight (visible > now()) at a reserved place.
  void publishReserved(TopicId id, const std::string& bytes, Time start, Time visible, std::uint64_t order);

  // Newest delivered message on `id`, or nullptr before the first one.
  template <class T>
  const T* latest(TopicId id) const {
    return static_cast<const T*>(slot(id).latest.get());
  }
  std::uint64_t deliveredCount(TopicId id) const { return slot(id).count; }
  // The publish time (its task's release) of the newest delivered message; -1 none.
  Time latestPublishTime(TopicId id) const { return slot(id).latest_start; }

  // Keep the newest `depth` delivered messages of `id` as well (snapshot
  // state), for a reader that needs the value at an earlier time — the
  // perception task's pose at an image's capture time.
  void keepHistory(TopicId id, std::size_t depth);
  // The kept messages, oldest first (the last is latest()); i < historySize(id).
  std::size_t historySize(TopicId id) const { return slot(id).history.size(); }
  template <class T>
  const T* history(TopicId id, std::size_t i) const {
    return static_cast<const T*>(slot(id).history.at(i).get());
  }

  // Earliest visible time of a message in flight, or INT64_MAX.
  Time nextPending() const;
  void deliverUpTo(Time t);

  // Snapshot state (engine/core/archive.hpp): each topic's latest message,
  // count and kept history, and the messages in flight. Defined in bus.cpp: a
  // load checks the topics against this build's and decodes the messages.
  template <class A, class S>
  static void fields(A& a, S& bus);

 private:
  struct Slot {
    std::unique_ptr<google::protobuf::Message> latest;
    Time latest_time = -1;
    Time latest_start = -1;
    std::uint64_t count = 0;
    std::size_t history_depth = 0;
    std::deque<std::unique_ptr<google::protobuf::Message>> history;  // oldest first
  };
  struct Pending {
    Time visible;
    std::uint64_t order;
    TopicId id;
    Time start;
    std::string bytes;
    template <class A, class S>
    static void fields(A& a, S& s) {
      a(s.visible, s.order, s.id, s.start, s.bytes);
    }
  };
  const Slot& slot(TopicId id) const { return slots_.at(id - 1); }
  void deliver(TopicId id, const std::string& bytes, Time start, Time visible);

  std::vector<Topic> topics_;
  std::vector<Slot> slots_;
  std::deque<Pending> pending_;  // sorted by (visible, start, order)
  std::uint64_t next_order_ = 0;
  Time now_ = 0;
  RecordSink* sink_ = nullptr;
};

}  // namespace terrace
