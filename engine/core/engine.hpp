#pragma once
// The logical-clock engine: periodic tasks with period, phase and modelled
// latency (drawn per release, engine/core/latency_model.hpp), released in one
// fixed order at every instant. A release that comes while the task's previous
// work is still in flight (before its output is visible) is skipped and
// counted, as on a real single-threaded solver: a 30 ms MPC at 100 Hz runs at
// 33 Hz.
//
// At each instant t the engine (1) tells the clock observers, (2) delivers the
// messages that became visible at or before t, (3) runs the tasks due at t in
// the order they were added. The next instant is the earliest of the next task
// release and the next message delivery. Output published by a task started at
// t is visible at t + latency; with zero latency, to the tasks after it at t.
//
// A concurrent task (addConcurrentTask) reads its inputs at its release on
// the engine's thread and hands the work to a worker thread of its own, while
// the clock runs on. What the work publishes is staged and put on the bus at
// the earliest of its visible time and the task's next release, in the place
// in the publish order the release reserved — so the bus, the log and every
// other task see what the same task run in place would give, bit for bit. Its
// work may not read the bus (its messages change as other tasks publish).
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/bus.hpp"
#include "engine/core/latency_model.hpp"
#include "engine/core/time.hpp"

namespace terrace {

class Profiler;

struct TaskSpec {
  std::string name;
  Time period = 0;
  Time phase = 0;
  LatencyModel latency;        // drawn per release
  bool record_event = false;  // publish a TaskEvent on /engine/task_events at each start
  std::uint64_t seed = 0;      // the stream of the latency draws
};

// A message a concurrent task's work published, not yet on the bus.
struct StagedMessage {
  TopicId id = 0;
  const google::protobuf::Descriptor* type = nullptr;  // checked against the topic's (null: loaded from a snapshot)
  std::string bytes;
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.id, s.bytes);
  }
};

class TaskContext {
 public:
  TaskContext(Bus& bus, Time now, Time visible, bool forced_failure = false)
      : bus_(&bus), now_(now), visible_(visible), forced_failure_(forced_failure) {}
  // A concurrent task's work: publishes go to `staged`; there is no bus.
  TaskContext(std::vector<StagedMessage>& staged, Time now, Time visible, bool forced_failure)
      : staged_(&staged), now_(now), visible_(visible), forced_failure_(forced_failure) {}
  Time now() const { return now_; }
  Time visibleAt() const { return visible_; }
  // A timing fault asks this release to fail (the MPC reports non-convergence).
  bool forcedFailure() const { return forced_failure_; }
  Bus& bus();
  void publish(TopicId id, const google::protobuf::Message& msg);

 private:
  Bus* bus_ = nullptr;
  std::vector<StagedMessage>* staged_ = nullptr;
  Time now_;
  Time visible_;
  bool forced_failure_;
};

// A task's release as the engine will run it; a release hook (timing faults)
// may change it. The task event records the start, the latency and the
// releases skipped since the task's previous start.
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

class Worker;

class Engine {
 public:
  using TaskFn = std::function<void(TaskContext&)>;
  // Called at a release with the bus; returns the work (which gets no bus).
  using PrepareFn = std::function<TaskFn(TaskContext&)>;
  using ReleaseHook = std::function<void(const TaskSpec&, Time, TaskRelease&)>;

  explicit Engine(Bus& bus);
  ~Engine();  // quiesce()
  int addTask(const TaskSpec& spec, TaskFn fn);
  // A task whose work runs beside the clock when its release has a latency
  // (in place when it has none, or when concurrency is off).
  int addConcurrentTask(const TaskSpec& spec, PrepareFn prepare);
  // Off: every task runs in place on this thread (the same output, slower).
  void setConcurrency(bool on) { concurrency_ = on; }
  void setObserver(ClockObserver* obs) { observer_ = obs; }
  void setProfiler(Profiler* p) { profiler_ = p; }
  // Asked at every release of a task with record_event set (the stack's tasks).
  void setReleaseHook(ReleaseHook hook) { release_hook_ = std::move(hook); }

  // Runs every instant t with now() <= t < end, then waits for work in flight
  // (its output stays staged until its time), so the tasks' state is settled.
  void runUntil(Time end);
  // Runs the single next instant (< end). False when none remains before end.
  // Work may still be in flight after it: settle() before reading task state.
  bool step(Time end);
  // Waits for every concurrent task's work in flight; rethrows its exception.
  void settle();
  // As settle(), dropping the exceptions: before the tasks' owners go.
  void quiesce() noexcept;
  Time now() const { return now_; }
  Time nextInstant() const;

  const std::vector<TaskSpec>& tasks() const { return specs_; }
  // Releases of task i skipped so far because its previous work was in flight.
  std::uint64_t overruns(std::size_t i) const { return overruns_[i]; }

  // Snapshot state (engine/core/archive.hpp): the clock, each task's timing,
  // next release and sequence number, and the staged output of work in
  // flight (settled first). Defined in engine.cpp: a load checks the tasks
  // against this build's and sets the bus's clock.
  template <class A, class S>
  static void fields(A& a, S& engine);

 private:
  // A concurrent task's release whose output is not on the bus yet.
  struct InFlight {
    bool active = false;
    Time start = 0, visible = 0;
    std::uint64_t order = 0;  // reserved at the release
    std::vector<StagedMessage> staged;
    double ms = 0.0;  // the work's wall time (profiler)
    template <class A, class S>
    static void fields(A& a, S& s);
  };
  void runInPlace(std::size_t i, TaskContext& ctx);
  void launch(std::size_t i, TaskContext& ctx);
  // Waits for task i's work and puts its staged output on the bus.
  void commit(std::size_t i);

  Bus& bus_;
  std::vector<TaskSpec> specs_;
  std::vector<TaskFn> fns_;
  std::vector<PrepareFn> prepares_;  // empty for a task that runs in place
  std::vector<InFlight> in_flight_;
  std::vector<std::unique_ptr<Worker>> workers_;  // made at a task's first launch
  bool concurrency_ = true;
  std::vector<Time> next_release_;
  std::vector<std::uint64_t> sequence_;
  std::vector<Time> busy_until_;            // the visible time of the task's newest release
  std::vector<std::uint64_t> overruns_;     // releases skipped, in all
  std::vector<std::uint32_t> skipped_;      // releases skipped since the newest start
  std::vector<int> profile_ids_;
  std::vector<int> wait_ids_;  // "<task>_wait": the clock waiting for a concurrent task's work
  TopicId task_events_ = 0;
  Time now_ = 0;
  bool started_ = false;
  ClockObserver* observer_ = nullptr;
  Profiler* profiler_ = nullptr;
  ReleaseHook release_hook_;
};

}  // namespace terrace
