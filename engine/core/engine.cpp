#include "engine/core/engine.hpp"

#include <stdexcept>

#include "engine/core/archive.hpp"
#include "engine/core/profiler.hpp"
#include "engine/core/worker.hpp"
#include "engine/msgs/terrace_msgs.pb.h"

namespace terrace {

Bus& TaskContext::bus() {
  if (!bus_) throw std::logic_error("a concurrent task's work read the bus (read inputs when preparing it)");
  return *bus_;
}

void TaskContext::publish(TopicId id, const google::protobuf::Message& msg) {
  if (bus_) bus_->publish(id, msg, now_, visible_);
  else staged_->push_back({id, msg.GetDescriptor(), serializeDeterministic(msg)});
}

Engine::Engine(Bus& bus) : bus_(bus) {
  task_events_ = bus_.find("/engine/task_events");
  if (task_events_ == 0) task_events_ = bus_.declare<TaskEvent>("/engine/task_events");
}

Engine::~Engine() { quiesce(); }

int Engine::addTask(const TaskSpec& spec, TaskFn fn) {
  // Work in flight holds a reference into in_flight_.
  for (const auto& w : workers_)
    if (w) throw std::logic_error("engine: task " + spec.name + " added after the run started");
  if (spec.period <= 0) throw std::invalid_argument("task " + spec.name + ": period must be positive");
  if (spec.phase < 0) throw std::invalid_argument("task " + spec.name + ": negative phase");
  specs_.push_back(spec);
  fns_.push_back(std::move(fn));
  prepares_.emplace_back();
  in_flight_.emplace_back();
  workers_.emplace_back();
  next_release_.push_back(spec.phase);
  sequence_.push_back(0);
  busy_until_.push_back(0);
  overruns_.push_back(0);
  skipped_.push_back(0);
  profile_ids_.push_back(profiler_ ? profiler_->id(spec.name) : -1);
  wait_ids_.push_back(-1);
  return static_cast<int>(specs_.size()) - 1;
}

int Engine::addConcurrentTask(const TaskSpec& spec, PrepareFn prepare) {
  if (!prepare) throw std::invalid_argument("task " + spec.name + ": no work");
  const int i = addTask(spec, [prepare](TaskContext& ctx) { prepare(ctx)(ctx); });  // in place
  prepares_[static_cast<std::size_t>(i)] = std::move(prepare);
  return i;
}

Time Engine::nextInstant() const {
  Time t = bus_.nextPending();
  for (Time r : next_release_) t = std::min(t, r);
  for (const InFlight& f : in_flight_)
    if (f.active) t = std::min(t, f.visible);
  return t;
}

void Engine::runInPlace(std::size_t i, TaskContext& ctx) {
  if (profiler_ && profile_ids_[i] < 0) profile_ids_[i] = profiler_->id(specs_[i].name);
  ScopedTimer timer(profiler_, profile_ids_[i]);
  fns_[i](ctx);
}

void Engine::launch(std::size_t i, TaskContext& ctx) {
  TaskFn work = prepares_[i](ctx);
  InFlight& f = in_flight_[i];
  f.active = true;
  f.start = ctx.now();
  f.visible = ctx.visibleAt();
  f.order = bus_.reserveOrder();
  f.staged.clear();
  if (!workers_[i]) workers_[i] = std::make_unique<Worker>();
  workers_[i]->start([&f, work = std::move(work), fail = ctx.forcedFailure()] {
    const double t0 = Profiler::nowMs();
    TaskContext out(f.staged, f.start, f.visible, fail);
    work(out);
    f.ms = Profiler::nowMs() - t0;
  });
}

void Engine::commit(std::size_t i) {
  InFlight& f = in_flight_[i];
  const double w0 = Profiler::nowMs();
  if (workers_[i]) workers_[i]->wait();  // none after a snapshot's load: the work ran before it
  if (profiler_ && workers_[i]) {
    // The work's time, and how long the clock waited for it: the part of it on the critical path.
    if (profile_ids_[i] < 0) profile_ids_[i] = profiler_->id(specs_[i].name);
    if (wait_ids_[i] < 0) wait_ids_[i] = profiler_->id(specs_[i].name + "_wait");
    profiler_->add(wait_ids_[i], Profiler::nowMs() - w0);
    profiler_->add(profile_ids_[i], f.ms);
  }
  f.active = false;
  for (const StagedMessage& m : f.staged) {
    if (m.type && m.type != bus_.topic(m.id).type) throw std::logic_error("bus: wrong message type on " + bus_.topic(m.id).name);
    bus_.publishReserved(m.id, m.bytes, f.start, f.visible, f.order);
  }
  f.staged.clear();
}

void Engine::settle() {
  for (auto& w : workers_)
    if (w) w->wait();
}

void Engine::quiesce() noexcept {
  for (auto& w : workers_)
    if (w) w->waitQuietly();
}

bool Engine::step(Time end) {
  const Time t = nextInstant();
  if (t >= end) return false;
  if (t < now_) throw std::logic_error("engine: time went backwards");
  // Staged output goes on the bus while it is still in flight (the bus's
  // clock is the last instant's), before this instant delivers.
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (in_flight_[i].active && (in_flight_[i].visible <= t || next_release_[i] <= t)) commit(i);
  now_ = t;
  bus_.setNow(t);
  if (observer_) observer_->beginInstant(t);
  bus_.deliverUpTo(t);
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    if (next_release_[i] != t) continue;
    const TaskSpec& spec = specs_[i];
    TaskRelease release{spec.period, spec.latency.draw(spec.seed, sequence_[i]), false, false};
    if (release_hook_ && spec.record_event) release_hook_(spec, t, release);
    if (!(release.period > 0) || release.latency < 0) throw std::logic_error("engine: release hook gave task " + spec.name + " a bad period or latency");
    next_release_[i] = t + release.period;
    if (release.skip) continue;
    if (t < busy_until_[i]) {  // the previous release's work is still in flight: an overrun
      ++overruns_[i];
      ++skipped_[i];
      continue;
    }
    const Time visible = t + release.latency;
    busy_until_[i] = visible;
    if (spec.record_event) {
      TaskEvent ev;
      ev.set_task(spec.name);
      ev.set_start_ns(t);
      ev.set_latency_ns(release.latency);
      ev.set_forced_failure(release.fail);
      ev.set_sequence(sequence_[i]);
      ev.set_overrun_skips(skipped_[i]);
      bus_.publish(task_events_, ev, t, t);
    }
    skipped_[i] = 0;
    ++sequence_[i];
    TaskContext ctx(bus_, t, visible, release.fail);
    if (prepares_[i] && concurrency_ && visible > t) launch(i, ctx);
    else runInPlace(i, ctx);
  }
  return true;
}

void Engine::runUntil(Time end) {
  while (step(end)) {
  }
  now_ = std::max(now_, end);
  settle();
}

template <class A, class S>
void Engine::InFlight::fields(A& a, S& s) {
  a(s.active, s.start, s.visible, s.order, s.staged);
}

template <class A, class S>
void Engine::fields(A& a, S& e) {
  a.tag("engine");
  if constexpr (!A::kLoading)
    for (const auto& w : e.workers_)
      if (w && w->busy()) throw std::logic_error("engine: a snapshot with work still running (settle() first)");
  a(e.now_);
  std::vector<std::string> names;
  if constexpr (!A::kLoading)
    for (const TaskSpec& t : e.specs_) names.push_back(t.name);
  a(names);
  if constexpr (A::kLoading) {
    if (names.size() != e.specs_.size()) throw ArchiveError("snapshot: task count differs from this build's stack");
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] != e.specs_[i].name) throw ArchiveError("snapshot: task " + names[i] + " where " + e.specs_[i].name + " expected");
  }
  for (std::size_t i = 0; i < e.specs_.size(); ++i)
    a(e.specs_[i].period, e.next_release_[i], e.sequence_[i], e.busy_until_[i], e.overruns_[i], e.skipped_[i], e.in_flight_[i]);
  if constexpr (A::kLoading) {
    e.bus_.setNow(e.now_);
    for (const InFlight& f : e.in_flight_)
      for (const StagedMessage& m : f.staged)
        if (m.id == 0 || m.id > e.bus_.topics().size()) throw ArchiveError("snapshot: staged message on unknown channel " + std::to_string(m.id));
  }
}
template void Engine::fields(ArchiveWriter&, const Engine&);
template void Engine::fields(ArchiveReader&, Engine&);

}  // namespace terrace
