#include "engine/harness/stack.hpp"

#include <stdexcept>

#include "engine/core/archive.hpp"

namespace terrace {

StackTopics declareStackTopics(Bus& bus) {
  StackTopics t;
  t.command = bus.declare<BaseCommand>("/command/base");
  t.imu = bus.declare<ImuReading>("/sensors/imu");
  t.joint_state = bus.declare<JointState>("/sensors/joint_state");
  t.foot_contact = bus.declare<FootContact>("/sensors/foot_contact");
  t.joint_command = bus.declare<JointCommand>("/control/joint_command");
  return t;
}

Stack::Stack(const RobotModel& model, const Scenario& scenario, const StackTopics& topics)
    : topics_(topics), controller_timing_(scenario.timing.controller), controller_(model, scenario.controller) {}

std::vector<TaskSpec> Stack::taskSpecs() const {
  TaskSpec c;
  c.name = "controller";
  c.period = periodFromRate(controller_timing_.rate_hz);
  c.latency = fromSeconds(controller_timing_.latency_ms * 1e-3);
  c.record_event = true;
  return {c};
}

void Stack::run(const std::string& task, TaskContext& ctx) {
  if (task != "controller") throw std::logic_error("stack: no task named " + task);
  Bus& bus = ctx.bus();
  const JointCommand cmd = controller_.step(ctx.now(), bus.latest<ImuReading>(topics_.imu), bus.latest<JointState>(topics_.joint_state),
                                            bus.latest<FootContact>(topics_.foot_contact), bus.latest<BaseCommand>(topics_.command));
  ctx.publish(topics_.joint_command, cmd);
}

std::vector<TopicId> Stack::inputs() const { return {topics_.command, topics_.imu, topics_.joint_state, topics_.foot_contact}; }
std::vector<TopicId> Stack::outputs() const { return {topics_.joint_command}; }

void Stack::save(ArchiveWriter& out) const {
  out.tag("stack");
  controller_.save(out);
}

void Stack::load(ArchiveReader& in) {
  in.tag("stack");
  controller_.load(in);
}

}  // namespace terrace
