#pragma once
// One closed-loop run: the world (ODE + sensors + operator commands + fault
// injection) and the stack on one bus, driven by the logical-clock engine.
//
// Task order at a shared instant (documented in docs/ARCHITECTURE.md):
//   faults → commands → sensors → cameras → ground_truth → stack tasks → physics
// so sensors sample the state at t, the stack sees this instant's readings, and
// physics integrates [t, t + dt) with the newest visible drive command.
#include <memory>

#include "engine/camera/camera_rig.hpp"
#include "engine/harness/criteria.hpp"
#include "engine/core/engine.hpp"
#include "engine/harness/concurrency.hpp"
#include "engine/harness/stack.hpp"
#include "engine/sensors/sensors.hpp"
#include "engine/sim/world.hpp"
#include "fault_injection/fault_injector.hpp"

namespace terrace {

// Figures of merit, accumulated at the ground-truth rate (part of the state).
struct RunMonitor {
  bool fell = false;
  Time fell_at = -1;
  std::string fell_reason;
  double height_sq_error_sum = 0.0;  // over the hold phase
  std::uint64_t height_samples = 0;
  double max_height_error = 0.0;
  // Velocity tracking, heading frame, from 2 s after each command change.
  double forward_velocity_sum = 0.0;
  double velocity_sq_error_sum = 0.0;
  std::uint64_t velocity_samples = 0;
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.fell, s.fell_at, s.fell_reason, s.height_sq_error_sum, s.height_samples, s.max_height_error, s.forward_velocity_sum,
      s.velocity_sq_error_sum, s.velocity_samples);
  }
};

class Simulation {
 public:
  Simulation(const Scenario& scenario, const RobotModel& model, Profiler* profiler = nullptr);
  ~Simulation();  // the stack's work in flight ends before the stack does

  Bus& bus() { return bus_; }
  const Bus& bus() const { return bus_; }
  Engine& engine() { return engine_; }
  const Engine& engine() const { return engine_; }
  const World& world() const { return *world_; }
  const Scenario& scenario() const { return scenario_; }
  const RunMonitor& monitor() const { return monitor_; }
  // The scenario's criteria judged on the run so far.
  std::vector<CriterionResult> criteria() const;

  void runUntil(Time t) { engine_.runUntil(t); }
  void setConcurrency(Concurrency c) {
    engine_.setConcurrency(c == Concurrency::All);
    stack_.setSplitLoops(c != Concurrency::None);
  }

  // Snapshot state (engine/core/archive.hpp): the engine, the bus, the world and every component's.
  template <class A, class S>
  static void fields(A& a, S& s);

 private:
  void sampleGroundTruth(TaskContext& ctx);
  // A world-side message through the fault injector's interposer to the bus.
  void publishSensor(TaskContext& ctx, TopicId id, google::protobuf::Message& msg);

  const Scenario& scenario_;
  Bus bus_;
  Engine engine_;
  StackTopics stack_topics_;
  TopicId ground_truth_ = 0, fault_events_ = 0;
  std::unique_ptr<World> world_;
  SensorSuite sensors_;
  std::unique_ptr<CameraRig> cameras_;  // with a perception section
  std::vector<foxglove::RawImage> images_;
  FaultInjector faults_;
  Stack stack_;
  DriveGains drive_gains_;  // the drives hold the last gains a joint command carried
  FaultEffects effects_;
  std::size_t next_command_ = 0;
  Time physics_dt_ = 0;
  RunMonitor monitor_;
  std::vector<int> watched_links_;  // links that must not touch the terrain (criteria)
  std::vector<bool> watched_touching_;
  std::vector<Eigen::Vector3d> watched_points_;
  CriteriaMonitor criteria_;
};

}  // namespace terrace
