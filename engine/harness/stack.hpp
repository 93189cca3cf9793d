#pragma once
// The system under test: everything between sensor messages and drive
// commands. It reads only its input topics and writes only its output topics,
// so the same object runs closed-loop against the simulator and open-loop from
// a recorded log (replay/).
#include <string>
#include <vector>

#include "engine/control/stand_controller.hpp"
#include "engine/core/engine.hpp"

namespace terrace {

struct StackTopics {
  TopicId command = 0, imu = 0, joint_state = 0, foot_contact = 0;  // inputs
  TopicId joint_command = 0;                                         // output
};

// Declares the stack's topics on a bus, in the canonical order.
StackTopics declareStackTopics(Bus& bus);

class Stack {
 public:
  Stack(const RobotModel& model, const Scenario& scenario, const StackTopics& topics);

  // The stack's tasks, in execution order at a shared instant.
  std::vector<TaskSpec> taskSpecs() const;
  // Runs the named task (one of taskSpecs()).
  void run(const std::string& task, TaskContext& ctx);

  std::vector<TopicId> inputs() const;
  std::vector<TopicId> outputs() const;

  void save(ArchiveWriter& out) const;
  void load(ArchiveReader& in);

 private:
  StackTopics topics_;
  TaskTiming controller_timing_;
  StandController controller_;
};

}  // namespace terrace
