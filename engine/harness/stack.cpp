#include "engine/harness/stack.hpp"

#include <stdexcept>

#include "engine/core/archive.hpp"

namespace terrace {
namespace {

bool isMpc(const ControllerConfig& c) { return c.type == "mpc"; }
bool estimatesFromGroundTruth(const ControllerConfig& c) { return isMpc(c) && c.state_source == "ground_truth"; }
// The stack reads /sim/ground_truth: perception without an estimator, or the debug state source.
bool readsGroundTruth(const Scenario& s) {
  return estimatesFromGroundTruth(s.controller) || (s.perception.enabled && !isMpc(s.controller));
}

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

StackTopics declareStackTopics(Bus& bus, const Scenario& scenario) {
  const ControllerConfig& config = scenario.controller;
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
  if (scenario.perception.enabled) {
    for (const CameraMount& m : cameraMounts(scenario.perception)) t.depth.push_back(bus.declare<foxglove::RawImage>(m.topic));
    t.perception_map = bus.declare<foxglove::Grid>("/perception/map");
    t.perception_planes = bus.declare<foxglove::SceneUpdate>("/perception/planes");
    t.perception_output = bus.declare<PerceptionOutput>("/perception/snapshot");
  }
  if (readsGroundTruth(scenario)) t.ground_truth = bus.declare<GroundTruth>("/sim/ground_truth");
  return t;
}

StackTopics findStackTopics(const Bus& bus, const Scenario& scenario) {
  const ControllerConfig& config = scenario.controller;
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
  if (scenario.perception.enabled) {
    for (const CameraMount& m : cameraMounts(scenario.perception)) t.depth.push_back(need(m.topic.c_str()));
    t.perception_map = need("/perception/map");
    t.perception_planes = need("/perception/planes");
    t.perception_output = need("/perception/snapshot");
  }
  if (readsGroundTruth(scenario)) t.ground_truth = need("/sim/ground_truth");
  return t;
}

StackTopics declareStackInternalTopics(Bus& bus, const Scenario& scenario, StackTopics t) {
  if (scenario.perception.enabled && isMpc(scenario.controller)) {
    t.terrain = bus.declare<TerrainMap>("/perception/terrain", false);
    bus.keepHistory(t.estimate, kPoseHistoryDepth);
  }
  return t;
}

Stack::Stack(const RobotModel& model, const Scenario& scenario, const StackTopics& topics)
    : model_(model), topics_(topics), config_(scenario.controller), timing_(scenario.timing), stand_(model, holdConfig(scenario.controller)) {
  if (isMpc(config_)) {
    EstimatorConfig ec;
    ec.initial_x = scenario.initial.base_position[0];
    ec.initial_y = scenario.initial.base_position[1];
    estimator_ = std::make_unique<StateEstimator>(model, ec);
    const bool perceptive = scenario.perception.enabled && scenario.perception.use_in_mpc;
    planner_ = std::make_unique<MpcPlanner>(model, config_, perceptive ? 1.0 : 0.0);
    tracker_ = std::make_unique<MotionTracker>(model, config_, planner_->params());
  }
  if (scenario.perception.enabled) {
    PerceptionTopics pt;
    pt.depth = topics_.depth;
    pt.pose_is_estimate = isMpc(config_);
    pt.pose = pt.pose_is_estimate ? topics_.estimate : topics_.ground_truth;
    pt.map = topics_.perception_map;
    pt.planes = topics_.perception_planes;
    pt.snapshot = topics_.perception_output;
    pt.terrain = topics_.terrain;
    perception_ = std::make_unique<PerceptionTask>(model, scenario.perception, pt);
  }
}

Stack::~Stack() = default;

std::vector<TaskSpec> Stack::taskSpecs() const {
  std::vector<TaskSpec> out;
  if (estimator_) out.push_back(task("estimator", timing_.estimator));
  if (perception_) out.push_back(task("perception", timing_.perception));
  if (planner_) out.push_back(task("mpc", timing_.mpc));
  out.push_back(task("controller", timing_.controller));
  return out;
}

void Stack::run(const std::string& name, TaskContext& ctx) {
  Bus& bus = ctx.bus();
  if (name == "controller") return runController(ctx);
  if (name == "perception" && perception_) return perception_->run(ctx);
  if (name == "estimator" && estimator_) {
    if (estimatesFromGroundTruth(config_)) {
      if (const GroundTruth* g = bus.latest<GroundTruth>(topics_.ground_truth)) ctx.publish(topics_.estimate, estimateFromGroundTruth(model_, ctx.now(), *g));
      return;
    }
    ctx.publish(topics_.estimate, estimator_->step(ctx.now(), bus.latest<ImuReading>(topics_.imu), bus.latest<JointState>(topics_.joint_state),
                                                   bus.latest<FootContact>(topics_.foot_contact)));
    return;
  }
  if (name == "mpc" && planner_) {
    const EstimatedState* est = bus.latest<EstimatedState>(topics_.estimate);
    const JointState* js = bus.latest<JointState>(topics_.joint_state);
    const BaseCommand* cmd = bus.latest<BaseCommand>(topics_.command);
    const TerrainMap* terrain = topics_.terrain ? bus.latest<TerrainMap>(topics_.terrain) : nullptr;
    MpcPolicy policy;
    MpcStatus status;
    const FootContact* contact = bus.latest<FootContact>(topics_.foot_contact);
    if (est && js && planner_->plan(ctx.now(), *est, *js, contact, cmd ? *cmd : BaseCommand{}, terrain, policy, status)) {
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
      JointCommand cmd = tracker_->track(ctx.now(), *policy, *est, *js, bus.latest<FootContact>(topics_.foot_contact), diag);
      omitUnchangedGains(cmd, sent_gains_);
      ctx.publish(topics_.joint_command, cmd);
      ctx.publish(topics_.wbc_status, diag);
      return;
    }
  }
  JointCommand cmd = stand_.step(ctx.now(), bus.latest<ImuReading>(topics_.imu), js, bus.latest<FootContact>(topics_.foot_contact),
                                 bus.latest<BaseCommand>(topics_.command));
  omitUnchangedGains(cmd, sent_gains_);
  ctx.publish(topics_.joint_command, cmd);
}

std::vector<TopicId> Stack::inputs() const {
  std::vector<TopicId> in = {topics_.command, topics_.imu, topics_.joint_state, topics_.foot_contact};
  in.insert(in.end(), topics_.depth.begin(), topics_.depth.end());
  if (topics_.ground_truth) in.push_back(topics_.ground_truth);
  return in;
}

std::vector<TopicId> Stack::outputs() const {
  std::vector<TopicId> out = {topics_.joint_command};
  if (isMpc(config_)) out.insert(out.end(), {topics_.estimate, topics_.policy, topics_.mpc_status, topics_.wbc_status});
  if (perception_) out.insert(out.end(), {topics_.perception_map, topics_.perception_planes, topics_.perception_output});
  return out;
}

void Stack::save(ArchiveWriter& out) const {
  out.tag("stack");
  sent_gains_.save(out);
  stand_.save(out);
  if (estimator_) estimator_->save(out);
  if (planner_) planner_->save(out);
  if (tracker_) tracker_->save(out);
  if (perception_) perception_->save(out);
}

void Stack::load(ArchiveReader& in) {
  in.tag("stack");
  sent_gains_.load(in);
  stand_.load(in);
  if (estimator_) estimator_->load(in);
  if (planner_) planner_->load(in);
  if (tracker_) tracker_->load(in);
  if (perception_) perception_->load(in);
}

}  // namespace terrace
