#include "engine/core/engine.hpp"

#include <stdexcept>

#include "engine/core/archive.hpp"
#include "engine/core/profiler.hpp"
#include "engine/msgs/terrace_msgs.pb.h"

namespace terrace {

Engine::Engine(Bus& bus) : bus_(bus) {
  task_events_ = bus_.find("/engine/task_events");
  if (task_events_ == 0) task_events_ = bus_.declare<TaskEvent>("/engine/task_events");
}

int Engine::addTask(const TaskSpec& spec, TaskFn fn) {
  if (spec.period <= 0) throw std::invalid_argument("task " + spec.name + ": period must be positive");
  if (spec.phase < 0 || spec.latency < 0) throw std::invalid_argument("task " + spec.name + ": negative phase or latency");
  specs_.push_back(spec);
  fns_.push_back(std::move(fn));
  next_release_.push_back(spec.phase);
  sequence_.push_back(0);
  profile_ids_.push_back(profiler_ ? profiler_->id(spec.name) : -1);
  return static_cast<int>(specs_.size()) - 1;
}

Time Engine::nextInstant() const {
  Time t = bus_.nextPending();
  for (Time r : next_release_) t = std::min(t, r);
  return t;
}

bool Engine::step(Time end) {
  const Time t = nextInstant();
  if (t >= end) return false;
  if (t < now_) throw std::logic_error("engine: time went backwards");
  now_ = t;
  bus_.setNow(t);
  if (observer_) observer_->beginInstant(t);
  bus_.deliverUpTo(t);
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    if (next_release_[i] != t) continue;
    const TaskSpec& spec = specs_[i];
    TaskRelease release{spec.period, spec.latency, false, false};
    if (release_hook_ && spec.record_event) release_hook_(spec, t, release);
    if (!(release.period > 0) || release.latency < 0) throw std::logic_error("engine: release hook gave task " + spec.name + " a bad period or latency");
    next_release_[i] = t + release.period;
    if (release.skip) continue;
    const Time visible = t + release.latency;
    if (spec.record_event) {
      TaskEvent ev;
      ev.set_task(spec.name);
      ev.set_start_ns(t);
      ev.set_latency_ns(release.latency);
      ev.set_forced_failure(release.fail);
      ev.set_sequence(sequence_[i]);
      bus_.publish(task_events_, ev, t, t);
    }
    ++sequence_[i];
    TaskContext ctx(bus_, t, visible, release.fail);
    if (profiler_ && profile_ids_[i] < 0) profile_ids_[i] = profiler_->id(spec.name);
    {
      ScopedTimer timer(profiler_, profile_ids_[i]);
      fns_[i](ctx);
    }
  }
  return true;
}

void Engine::runUntil(Time end) {
  while (step(end)) {
  }
  now_ = std::max(now_, end);
}

template <class A, class S>
void Engine::fields(A& a, S& e) {
  a.tag("engine");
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
    a(e.specs_[i].period, e.specs_[i].latency, e.next_release_[i], e.sequence_[i]);
  if constexpr (A::kLoading) e.bus_.setNow(e.now_);
}
template void Engine::fields(ArchiveWriter&, const Engine&);
template void Engine::fields(ArchiveReader&, Engine&);


}  // namespace terrace
