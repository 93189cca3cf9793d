#pragma once
// Turns the scenario's fault plan into effects on the world at each instant and
// into logged start/end events. Faults act only through what they change
// (forces, later sensor data and task timing), never by reaching into the stack.
#include <array>
#include <vector>

#include "engine/core/time.hpp"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/scenario/scenario.hpp"

namespace terrace {

class ArchiveWriter;
class ArchiveReader;

struct FaultEffects {
  std::array<double, 3> base_force{0, 0, 0};  // world frame [N]
};

class FaultInjector {
 public:
  explicit FaultInjector(std::vector<FaultSpec> plan);
  // Effects in force at t; appends an event for every fault that starts or ends at t.
  FaultEffects update(Time t, std::vector<FaultEvent>& events);

  void save(ArchiveWriter& out) const;
  void load(ArchiveReader& in);

 private:
  std::vector<FaultSpec> plan_;
  std::vector<bool> active_;
};

}  // namespace terrace
