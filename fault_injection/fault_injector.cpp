#include "fault_injection/fault_injector.hpp"

#include "engine/core/archive.hpp"

namespace terrace {

FaultInjector::FaultInjector(std::vector<FaultSpec> plan) : plan_(std::move(plan)), active_(plan_.size(), false) {}

FaultEffects FaultInjector::update(Time t, std::vector<FaultEvent>& events) {
  FaultEffects fx;
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    const FaultSpec& f = plan_[i];
    const bool on = t >= f.start && t < f.start + f.duration;
    if (on != active_[i]) {
      FaultEvent ev;
      ev.set_index(static_cast<std::uint32_t>(i));
      ev.set_type(f.type);
      ev.set_target(f.target);
      ev.set_phase(on ? "start" : "end");
      ev.set_time_ns(t);
      events.push_back(ev);
      active_[i] = on;
    }
    if (on && f.type == "push")
      for (int k = 0; k < 3; ++k) fx.base_force[k] += f.force[k];
  }
  return fx;
}

void FaultInjector::save(ArchiveWriter& out) const {
  out.tag("faults");
  out.u64(active_.size());
  for (bool a : active_) out.boolean(a);
}

void FaultInjector::load(ArchiveReader& in) {
  in.tag("faults");
  if (in.u64() != active_.size()) throw ArchiveError("snapshot: fault plan differs from the scenario's");
  for (std::size_t i = 0; i < active_.size(); ++i) active_[i] = in.boolean();
}

}  // namespace terrace
