#pragma once
// The logical-clock engine: periodic tasks with period, phase and modelled
// latency, run single-threaded in one fixed order at every instant.
//
// At each instant t the engine (1) tells the clock observers, (2) delivers the
// messages that became visible at or before t, (3) runs the tasks due at t in
// the order they were added. The next instant is the earliest of the next task
// release and the next message delivery. Output published by a task started at
// t is visible at t + latency; with zero latency, to the tasks after it at t.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "engine/core/bus.hpp"
#include "engine/core/time.hpp"

namespace terrace {

class Profiler;

struct TaskSpec {
  std::string name;
  Time period = 0;
  Time phase = 0;
  Time latency = 0;
  bool record_event = false;  // publish a TaskEvent on /engine/task_events at each start
};

class TaskContext {
 public:
  TaskContext(Bus& bus, Time now, Time visible, bool forced_failure = false)
      : bus_(bus), now_(now), visible_(visible), forced_failure_(forced_failure) {}
  Time now() const { return now_; }
  Time visibleAt() const { return visible_; }
  // A timing fault asks this release to fail (the MPC reports non-convergence).
  bool forcedFailure() const { return forced_failure_; }
  Bus& bus() { return bus_; }
  void publish(TopicId id, const google::protobuf::Message& msg) { bus_.publish(id, msg, now_, visible_); }

 private:
  Bus& bus_;
  Time now_;
  Time visible_;
  bool forced_failure_;
};

// A task's release as the engine will run it; a release hook (timing faults)
// may change it. The task event records the start and the latency.
struct TaskRelease {
  Time period = 0;    // to the next release
  Time latency = 0;   // output visible at start + latency
  bool skip = false;  // not run (no task event)
  bool fail = false;  // run, told to fail (TaskContext::forcedFailure)
};

// Called at the start of every instant, before delivery (the recorder closes
// hash-chain checkpoints here).
class ClockObserver {
 public:
  virtual ~ClockObserver() = default;
  virtual void beginInstant(Time t) = 0;
};

class Engine {
 public:
  using TaskFn = std::function<void(TaskContext&)>;
  using ReleaseHook = std::function<void(const TaskSpec&, Time, TaskRelease&)>;

  explicit Engine(Bus& bus);
  int addTask(const TaskSpec& spec, TaskFn fn);
  void setObserver(ClockObserver* obs) { observer_ = obs; }
  void setProfiler(Profiler* p) { profiler_ = p; }
  // Asked at every release of a task with record_event set (the stack's tasks).
  void setReleaseHook(ReleaseHook hook) { release_hook_ = std::move(hook); }

  // Runs every instant t with now() <= t < end. Returns the time reached (= end).
  void runUntil(Time end);
  // Runs the single next instant (< end). False when none remains before end.
  bool step(Time end);
  Time now() const { return now_; }
  Time nextInstant() const;

  const std::vector<TaskSpec>& tasks() const { return specs_; }

  // Snapshot state (engine/core/archive.hpp): the clock and each task's
  // timing, next release and sequence number. Defined in engine.cpp: a load
  // checks the tasks against this build's and sets the bus's clock.
  template <class A, class S>
  static void fields(A& a, S& engine);

 private:
  Bus& bus_;
  std::vector<TaskSpec> specs_;
  std::vector<TaskFn> fns_;
  std::vector<Time> next_release_;
  std::vector<std::uint64_t> sequence_;
  std::vector<int> profile_ids_;
  TopicId task_events_ = 0;
  Time now_ = 0;
  bool started_ = false;
  ClockObserver* observer_ = nullptr;
  Profiler* profiler_ = nullptr;
  ReleaseHook release_hook_;
};

}  // namespace terrace
