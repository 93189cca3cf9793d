#include "engine/harness/stack.hpp"

#include <stdexcept>

#include "engine/core/archive.hpp"

namespace terrace {
namespace {

bool isMpc(const ControllerConfig& c) { return c.type == "mpc"; }

// The mpc stack stands still with the standing controller's defaults until its first policy.
ControllerConfig holdConfig(const ControllerConfig& c) {
  if (!isMpc(c)) return c;
  ControllerConfig h;
  h.stand_up_duration = 0.5;
  return h;
}

TaskSpec task(const char* name, const TaskTiming& t) {
  TaskSpec s;
  s.name = name;
  s.period = periodFromRate(t.rate_hz);
  s.latency = fromSeconds(t.latency_ms * 1e-3);
  s.record_event = true;
  return s;
}

}  // namespace

StackTopics declareStackTopics(Bus& bus, const ControllerConfig& config) {
  StackTopics t;
  t.command = bus.declare<BaseCommand>("/command/base");
  t.imu = bus.declare<ImuReading>("/sensors/imu");
  t.joint_state = bus.declare<JointState>("/sensors/joint_state");
  t.foot_contact = bus.declare<FootContact>("/sensors/foot_contact");
  t.joint_command = bus.declare<JointCommand>("/control/joint_command");
  if (isMpc(config)) {
    t.estimate = bus.declare<EstimatedState>("/estimation/state");
    t.policy = bus.declare<MpcPolicy>("/mpc/policy");
    t.mpc_status = bus.declare<MpcStatus>("/mpc/status");
    t.wbc_status = bus.declare<WbcDiagnostics>("/control/wbc_status");
  }
  return t;
}

StackTopics findStackTopics(const Bus& bus, const ControllerConfig& config) {
  const auto need = [&](const char* name) {
    const TopicId id = bus.find(name);
    if (!id || !bus.topic(id).type) throw std::runtime_error(std::string("no replayable channel ") + name);
    return id;
  };
  StackTopics t;
  t.command = need("/command/base");
  t.imu = need("/sensors/imu");
  t.joint_state = need("/sensors/joint_state");
  t.foot_contact = need("/sensors/foot_contact");
  t.joint_command = need("/control/joint_command");
  if (isMpc(config)) {
    t.estimate = need("/estimation/state");
    t.policy = need("/mpc/policy");
    t.mpc_status = need("/mpc/status");
    t.wbc_status = need("/control/wbc_status");
  }
  return t;
}

Stack::Stack(const RobotModel& model, const Scenario& scenario, const StackTopics& topics)
    : topics_(topics), config_(scenario.controller), timing_(scenario.timing), stand_(model, holdConfig(scenario.controller)) {
  if (isMpc(config_)) {
    EstimatorConfig ec;
    ec.initial_x = scenario.initial.base_position[0];
    ec.initial_y = scenario.initial.base_position[1];
    estimator_ = std::make_unique<StateEstimator>(model, ec);
    planner_ = std::make_unique<MpcPlanner>(model, config_);
    tracker_ = std::make_unique<MotionTracker>(model, config_, planner_->params());
  }
}

Stack::~Stack() = default;

std::vector<TaskSpec> Stack::taskSpecs() const {
  if (!isMpc(config_)) return {task("controller", timing_.controller)};
  return {task("estimator", timing_.estimator), task("mpc", timing_.mpc), task("controller", timing_.controller)};
}

void Stack::run(const std::string& name, TaskContext& ctx) {
  Bus& bus = ctx.bus();
  if (name == "controller") return runController(ctx);
  if (name == "estimator" && estimator_) {
    ctx.publish(topics_.estimate, estimator_->step(ctx.now(), bus.latest<ImuReading>(topics_.imu), bus.latest<JointState>(topics_.joint_state),
                                                   bus.latest<FootContact>(topics_.foot_contact)));
    return;
  }
  if (name == "mpc" && planner_) {
    const EstimatedState* est = bus.latest<EstimatedState>(topics_.estimate);
    const JointState* js = bus.latest<JointState>(topics_.joint_state);
    const BaseCommand* cmd = bus.latest<BaseCommand>(topics_.command);
    MpcPolicy policy;
    MpcStatus status;
    if (est && js && planner_->plan(ctx.now(), *est, *js, cmd ? *cmd : BaseCommand{}, policy, status)) {
      if (policy.nodes() > 0) ctx.publish(topics_.policy, policy);
      ctx.publish(topics_.mpc_status, status);
    }
    return;
  }
  throw std::logic_error("stack: no task named " + name);
}

void Stack::runController(TaskContext& ctx) {
  Bus& bus = ctx.bus();
  const JointState* js = bus.latest<JointState>(topics_.joint_state);
  if (tracker_) {
    const MpcPolicy* policy = bus.latest<MpcPolicy>(topics_.policy);
    const EstimatedState* est = bus.latest<EstimatedState>(topics_.estimate);
    if (policy && est && js) {
      WbcDiagnostics diag;
      ctx.publish(topics_.joint_command, tracker_->track(ctx.now(), *policy, *est, *js, diag));
      ctx.publish(topics_.wbc_status, diag);
      return;
    }
  }
  const JointCommand cmd = stand_.step(ctx.now(), bus.latest<ImuReading>(topics_.imu), js, bus.latest<FootContact>(topics_.foot_contact),
                                       bus.latest<BaseCommand>(topics_.command));
  ctx.publish(topics_.joint_command, cmd);
}

std::vector<TopicId> Stack::inputs() const { return {topics_.command, topics_.imu, topics_.joint_state, topics_.foot_contact}; }

std::vector<TopicId> Stack::outputs() const {
  if (!isMpc(config_)) return {topics_.joint_command};
  return {topics_.joint_command, topics_.estimate, topics_.policy, topics_.mpc_status, topics_.wbc_status};
}

void Stack::save(ArchiveWriter& out) const {
  out.tag("stack");
  stand_.save(out);
  if (estimator_) estimator_->save(out);
  if (planner_) planner_->save(out);
}

void Stack::load(ArchiveReader& in) {
  in.tag("stack");
  stand_.load(in);
  if (estimator_) estimator_->load(in);
  if (planner_) planner_->load(in);
}

}  // namespace terrace
