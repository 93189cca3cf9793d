#pragma once
// Turns the scenario's fault plan into effects, acting only where a fault
// would act on the robot, never by reaching into the stack:
//  * world: forces on the trunk (update, every physics step);
//  * messages: an interposer between a world-side producer (sensors, cameras)
//    and the bus — drop, delay, corrupt, freeze, replace (message);
//  * timing: the engine asks at every release of a stack task (release):
//    modelled latency, period, skip; the task event records the result;
//  * drives: torque scale and limit per joint (drive).
// So a faulted log replays bit for bit: the recorded messages and task events
// already carry every fault. Each fault has its own random stream
// (deriveSeed(seed, "fault/<index>/<type>")) and its state is in snapshots.
// Every start and end is an event on /faults/events; how many samples each
// fault altered, from when, is in activity().
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/time.hpp"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/scenario/scenario.hpp"

namespace terrace {

class ArchiveWriter;
class ArchiveReader;

// The environment's part (engine/sim WorldEffects), as the faults in force set it.
struct FaultEffects {
  std::array<double, 3> base_force{0, 0, 0};  // world frame [N]
  double friction = -1.0;                     // < 0: the terrain's
  double payload_kg = 0.0;
  std::array<double, 3> payload_offset{0, 0, 0};  // trunk frame [m]
  bool operator==(const FaultEffects&) const = default;
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.base_force, s.friction, s.payload_kg, s.payload_offset);
  }
};

// What the drives can give, per joint (robot model order): torque × scale, then
// clamped to ±min(effort, limit).
struct DriveFaults {
  std::array<double, 12> torque_scale;
  std::array<double, 12> torque_limit;
  DriveFaults();
};

struct FaultActivity {
  std::uint64_t altered = 0;  // samples (messages, releases, steps) the fault changed
  Time first_altered = -1;    // the first of them, -1: none
};

// True for every type of fault_types.hpp's table (a test checks it).
bool faultTypeImplemented(const std::string& type);

class Fault;

class FaultInjector {
 public:
  FaultInjector(const std::vector<FaultSpec>& plan, std::uint64_t seed);
  ~FaultInjector();

  // At every physics step: the effects in force at t; an event for every fault
  // that starts or ends at t.
  FaultEffects update(Time t, std::vector<FaultEvent>& events);
  // A world-side message about to be published on `topic` at `now`, visible at
  // `visible`: false drops it; a fault may change it and its visibility.
  bool message(const std::string& topic, google::protobuf::Message& msg, Time now, Time& visible);
  // The release of stack task `task` at t (Engine's release hook).
  void release(const std::string& task, Time t, TaskRelease& r);
  DriveFaults drive(Time t);
  std::vector<FaultActivity> activity() const;

  // Snapshot state: every fault's (engine/core/archive.hpp).
  template <class A, class S>
  static void fields(A& a, S& s);

 private:
  std::vector<std::unique_ptr<Fault>> faults_;
};

}  // namespace terrace
