#pragma once
// The system under test: everything between sensor messages and drive
// commands. It reads only its input topics and writes only its output topics,
// so the same object runs closed-loop against the simulator and open-loop from
// a recorded log (replay/).
//
// controller.type "stand": the joint-space standing controller (one task).
// controller.type "mpc": state estimator (400 Hz) → NMPC (100 Hz) → MRT + WBC
// (400 Hz), seed §67.2's planning and execution layers.
#include <memory>
#include <string>
#include <vector>

#include "engine/control/motion_tracker.hpp"
#include "engine/control/stand_controller.hpp"
#include "engine/core/engine.hpp"
#include "engine/estimation/state_estimator.hpp"

namespace terrace {

struct StackTopics {
  TopicId command = 0, imu = 0, joint_state = 0, foot_contact = 0;       // inputs
  TopicId joint_command = 0;                                             // output
  TopicId estimate = 0, policy = 0, mpc_status = 0, wbc_status = 0;      // outputs of the mpc stack
};

// Declares the stack's topics on a bus, in the canonical order.
StackTopics declareStackTopics(Bus& bus, const ControllerConfig& config);
// Finds them on a bus rebuilt from a log; throws std::runtime_error naming the missing one.
StackTopics findStackTopics(const Bus& bus, const ControllerConfig& config);

class Stack {
 public:
  Stack(const RobotModel& model, const Scenario& scenario, const StackTopics& topics);
  ~Stack();

  // The stack's tasks, in execution order at a shared instant.
  std::vector<TaskSpec> taskSpecs() const;
  // Runs the named task (one of taskSpecs()).
  void run(const std::string& task, TaskContext& ctx);

  std::vector<TopicId> inputs() const;
  std::vector<TopicId> outputs() const;

  void save(ArchiveWriter& out) const;
  void load(ArchiveReader& in);

 private:
  void runController(TaskContext& ctx);

  StackTopics topics_;
  ControllerConfig config_;
  Timing timing_;
  StandController stand_;  // the standing controller, and the mpc stack's start-up hold
  std::unique_ptr<StateEstimator> estimator_;
  std::unique_ptr<MpcPlanner> planner_;
  std::unique_ptr<MotionTracker> tracker_;
};

}  // namespace terrace
