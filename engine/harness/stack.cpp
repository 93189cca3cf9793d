#include "engine/harness/stack.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "engine/core/archive.hpp"
#include "engine/core/rng.hpp"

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

// The one table of the stack's recorded topics, in channel order;
// `topic(std::type_identity<T>{}, name)` declares or finds one.
template <class TopicFn>
StackTopics stackTopics(const Scenario& scenario, TopicFn topic) {
  StackTopics t;
  t.command = topic(std::type_identity<BaseCommand>{}, "/command/base");
  t.imu = topic(std::type_identity<ImuReading>{}, "/sensors/imu");
  t.joint_state = topic(std::type_identity<JointState>{}, "/sensors/joint_state");
  t.foot_contact = topic(std::type_identity<FootContact>{}, "/sensors/foot_contact");
  t.joint_command = topic(std::type_identity<JointCommand>{}, "/control/joint_command");
  if (isMpc(scenario.controller)) {
    t.estimate = topic(std::type_identity<EstimatedState>{}, "/estimation/state");
    t.policy = topic(std::type_identity<MpcPolicy>{}, "/mpc/policy");
    t.mpc_status = topic(std::type_identity<MpcStatus>{}, "/mpc/status");
    t.wbc_status = topic(std::type_identity<WbcDiagnostics>{}, "/control/wbc_status");
  }
  if (scenario.perception.enabled) {
    for (const CameraMount& m : cameraMounts(scenario.perception))
      t.depth.push_back(topic(std::type_identity<foxglove::RawImage>{}, m.topic));
    t.perception_map = topic(std::type_identity<foxglove::Grid>{}, "/perception/map");
    t.perception_planes = topic(std::type_identity<foxglove::SceneUpdate>{}, "/perception/planes");
    t.perception_output = topic(std::type_identity<PerceptionOutput>{}, "/perception/snapshot");
  }
  if (readsGroundTruth(scenario)) t.ground_truth = topic(std::type_identity<GroundTruth>{}, "/sim/ground_truth");
  if (isMpc(scenario.controller)) t.supervisor_state = topic(std::type_identity<SupervisorState>{}, "/supervisor/state");
  t.safety = topic(std::type_identity<SafetyEvent>{}, "/control/safety");
  if (scenario.localization_rate_hz > 0) t.map_frame = topic(std::type_identity<LocalizationFrame>{}, "/localization/map_frame");
  return t;
}

}  // namespace

TaskSpec taskSpec(const std::string& name, const TaskTiming& timing, std::uint64_t run_seed, bool record_event) {
  TaskSpec s;
  s.name = name;
  s.period = periodFromRate(timing.rate_hz);
  s.phase = fromSeconds(timing.phase_ms * 1e-3);
  s.latency = timing.latency;
  s.seed = deriveSeed(run_seed, "timing/" + name);
  s.record_event = record_event;
  return s;
}

StackTopics declareStackTopics(Bus& bus, const Scenario& scenario) {
  return stackTopics(scenario, [&](auto type, const std::string& name) { return bus.declare<typename decltype(type)::type>(name); });
}

StackTopics findStackTopics(const Bus& bus, const Scenario& scenario) {
  return stackTopics(scenario, [&](auto, const std::string& name) {
    const TopicId id = bus.find(name);
    if (!id || !bus.topic(id).type) throw std::runtime_error("no replayable channel " + name);
    return id;
  });
}

StackTopics declareStackInternalTopics(Bus& bus, const Scenario& scenario, StackTopics t) {
  if (isMpc(scenario.controller)) t.supervisor_command = bus.declare<SupervisorCommand>("/supervisor/command", false);
  if (scenario.perception.enabled && isMpc(scenario.controller)) {
    t.terrain = bus.declare<TerrainMap>("/perception/terrain", false);
    bus.keepHistory(t.estimate, kPoseHistoryDepth);
  }
  return t;
}

Stack::Stack(const RobotModel& model, const Scenario& scenario, const StackTopics& topics)
    : model_(model), topics_(topics), config_(scenario.controller), stand_(model, holdConfig(scenario.controller)), safety_(model) {
  if (isMpc(config_)) {
    EstimatorConfig ec;
    ec.initial_x = scenario.initial.base_position[0];
    ec.initial_y = scenario.initial.base_position[1];
    estimator_ = std::make_unique<StateEstimator>(model, ec);
    const bool perceptive = scenario.perception.enabled && scenario.perception.use_in_mpc;
    planner_ = std::make_unique<MpcPlanner>(model, config_, perceptive ? 1.0 : 0.0);
    tracker_ = std::make_unique<MotionTracker>(model, config_, planner_->params());
    SupervisorTopics st;
    st.depth = topics_.depth;
    for (const CameraSpec& c : scenario.perception.cameras) st.depth_noise.push_back(c.noise_stddev_per_m2);
    st.perception = topics_.perception_output;
    st.terrain = topics_.terrain;
    st.map_frame = topics_.map_frame;
    st.policy = topics_.policy;
    st.status = topics_.mpc_status;
    st.estimate = topics_.estimate;
    st.command = topics_.command;
    st.wbc = topics_.wbc_status;
    st.joints = topics_.joint_state;
    st.joint_command = topics_.joint_command;
    st.contacts = topics_.foot_contact;
    st.imu = topics_.imu;
    st.model = &model;
    st.mass = model.total_mass;
    for (int j = 0; j < kNumJoints; ++j) st.effort.push_back(model.actuated(j).effort);
    // The outputs whose timing the supervisor judges against the deployed schedule (compute_slow).
    const Timing& tm = scenario.timing;
    const auto timed = [&](TopicId topic, const TaskTiming& t) {
      if (topic) st.timed.push_back({topic, periodFromRate(t.rate_hz), t.latency.max()});
    };
    timed(topics_.estimate, tm.estimator);
    timed(topics_.perception_output, tm.perception);
    timed(topics_.policy, tm.mpc);
    timed(topics_.joint_command, tm.controller);
    st.state = topics_.supervisor_state;
    st.decision = topics_.supervisor_command;
    supervisor_ = std::make_unique<Supervisor>(scenario.supervisor, st, periodFromRate(scenario.timing.controller.rate_hz),
                                               fromSeconds(MpcSettings{}.horizon));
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
    pt.map_frame = topics_.map_frame;
    perception_ = std::make_unique<PerceptionTask>(model, scenario.perception, pt);
  }

  // The tasks, in execution order at a shared instant.
  const Timing& tm = scenario.timing;
  const StackTopics& t = topics_;
  if (estimator_) {
    std::vector<TopicId> reads = {t.imu, t.joint_state, t.foot_contact};
    if (estimatesFromGroundTruth(config_)) reads = {t.ground_truth};
    tasks_.push_back({taskSpec("estimator", tm.estimator, scenario.seed, true), reads, {t.estimate}, {}, [this](TaskContext& c) { runEstimator(c); },
                      TaskState::of(*estimator_), {}});
  }
  if (perception_) {
    std::vector<TopicId> reads = t.depth;
    reads.push_back(isMpc(config_) ? t.estimate : t.ground_truth);
    if (t.map_frame) reads.push_back(t.map_frame);
    std::vector<TopicId> internal;
    if (t.terrain) internal.push_back(t.terrain);
    tasks_.push_back({taskSpec("perception", tm.perception, scenario.seed, true), reads, {t.perception_map, t.perception_planes, t.perception_output}, internal,
                      {}, TaskState::of(*perception_), [this](TaskContext& c) { return perception_->prepare(c); }});
  }
  if (supervisor_) {
    std::vector<TopicId> reads = t.depth;
    if (t.perception_output) reads.push_back(t.perception_output);
    if (t.terrain) reads.push_back(t.terrain);
    if (t.map_frame) reads.push_back(t.map_frame);
    reads.insert(reads.end(), {t.policy, t.mpc_status, t.command, t.estimate, t.wbc_status, t.joint_state, t.joint_command, t.foot_contact, t.imu});
    // At the controller's rate, zero latency: the MPC and the MRT after it see this tick's decision.
    TaskSpec spec = taskSpec("supervisor", tm.controller, scenario.seed, true);
    spec.latency = 0;
    tasks_.push_back({spec, reads, {t.supervisor_state}, {t.supervisor_command}, [this](TaskContext& c) { supervisor_->step(c); },
                      TaskState::of(*supervisor_), {}});
  }
  if (planner_) {
    std::vector<TopicId> reads = {t.estimate, t.joint_state, t.command, t.foot_contact, t.supervisor_command};
    if (t.terrain) reads.push_back(t.terrain);
    tasks_.push_back({taskSpec("mpc", tm.mpc, scenario.seed, true), reads, {t.policy, t.mpc_status}, {}, {},
                      TaskState::of(*planner_), [this](TaskContext& c) { return prepareMpc(c); }});
  }
  std::vector<TopicId> reads = {t.joint_state, t.imu, t.foot_contact, t.command}, writes = {t.joint_command, t.safety};
  if (tracker_) reads.insert(reads.end(), {t.policy, t.estimate, t.supervisor_command}), writes.push_back(t.wbc_status);
  tasks_.push_back({taskSpec("controller", tm.controller, scenario.seed, true), reads, writes, {}, [this](TaskContext& c) { runController(c); },
                    tracker_ ? TaskState::of(sent_gains_, stand_, *tracker_, controller_) : TaskState::of(sent_gains_, stand_, controller_), {}});
  // A concurrent task's step in place is its prepare's work, run at once (replay, --concurrency none).
  for (StackTask& t : tasks_)
    if (t.prepare) t.step = [p = t.prepare](TaskContext& c) { p(c)(c); };
}

Stack::~Stack() = default;

std::vector<TaskSpec> Stack::taskSpecs() const {
  std::vector<TaskSpec> out;
  for (const StackTask& t : tasks_) out.push_back(t.spec);
  return out;
}

bool Stack::run(const std::string& name, TaskContext& ctx) {
  for (StackTask& t : tasks_)
    if (t.spec.name == name) {
      t.step(ctx);
      return true;
    }
  return false;
}

void Stack::runEstimator(TaskContext& ctx) {
  Bus& bus = ctx.bus();
  if (estimatesFromGroundTruth(config_)) {
    if (const GroundTruth* g = bus.latest<GroundTruth>(topics_.ground_truth)) ctx.publish(topics_.estimate, estimateFromGroundTruth(model_, ctx.now(), *g));
    return;
  }
  ctx.publish(topics_.estimate, estimator_->step(ctx.now(), bus.latest<ImuReading>(topics_.imu), bus.latest<JointState>(topics_.joint_state),
                                                 bus.latest<FootContact>(topics_.foot_contact)));
}

Engine::TaskFn Stack::prepareMpc(TaskContext& ctx) {
  Bus& bus = ctx.bus();
  const EstimatedState* est = bus.latest<EstimatedState>(topics_.estimate);
  const JointState* js = bus.latest<JointState>(topics_.joint_state);
  if (!est || !js) return [](TaskContext&) {};
  const BaseCommand* cmd = bus.latest<BaseCommand>(topics_.command);
  const FootContact* contact = bus.latest<FootContact>(topics_.foot_contact);
  if (topics_.terrain && bus.deliveredCount(topics_.terrain) != mpc_terrain_count_) {
    mpc_terrain_count_ = bus.deliveredCount(topics_.terrain);
    mpc_terrain_ = std::make_shared<const TerrainMap>(*bus.latest<TerrainMap>(topics_.terrain));
  }
  // The supervisor's speed limit (on the planar speed, the yaw rate scaled with it) and perceptive weight.
  BaseCommand asked = cmd ? *cmd : BaseCommand{};
  PlanDirectives directives;
  if (const SupervisorCommand* sc = topics_.supervisor_command ? bus.latest<SupervisorCommand>(topics_.supervisor_command) : nullptr) {
    const double v = std::hypot(asked.vx(), asked.vy());
    if (sc->speed_limit() >= 0.0 && v > sc->speed_limit()) {
      const double k = sc->speed_limit() / v;
      asked.set_vx(asked.vx() * k);
      asked.set_vy(asked.vy() * k);
      asked.set_yaw_rate(asked.yaw_rate() * k);
    }
    directives.perceptive_scale = sc->perceptive_weight();
    directives.stop = sc->stop();
    if (sc->friction_scale() > 0.0) directives.friction_scale = sc->friction_scale();
  }
  std::optional<FootContact> touch;
  if (contact) touch = *contact;
  return [this, est = *est, js = *js, touch = std::move(touch), asked, terrain = mpc_terrain_, directives](TaskContext& out) mutable {
    MpcPolicy policy;
    MpcStatus status;
    // A forced failure (mpc_nonconvergence) cuts the solve short: the solver's own failing state, published as is.
    directives.cut_short = out.forcedFailure();
    if (!planner_->plan(out.now(), est, js, touch ? &*touch : nullptr, asked, terrain.get(), policy, status, directives)) return;
    if (policy.nodes() > 0) out.publish(topics_.policy, policy);
    out.publish(topics_.mpc_status, status);
  };
}

void Stack::runController(TaskContext& ctx) {
  Bus& bus = ctx.bus();
  const JointState* js = bus.latest<JointState>(topics_.joint_state);
  if (tracker_) {
    const SupervisorCommand* sc = bus.latest<SupervisorCommand>(topics_.supervisor_command);
    const MpcPolicy* policy = bus.latest<MpcPolicy>(topics_.policy);
    const EstimatedState* est = bus.latest<EstimatedState>(topics_.estimate);
    // The MRT keeps the last policy it took while the supervisor holds it.
    if (policy && bus.deliveredCount(topics_.policy) > controller_.policies_seen && !(sc && sc->hold_policy())) {
      controller_.policies_seen = bus.deliveredCount(topics_.policy);
      controller_.held = *policy;
    }
    if (controller_.held.nodes() > 0) policy = &controller_.held;
    const bool stand = sc && sc->stand();
    if (stand && !controller_.standing) stand_.restart();  // blend from where the joints are
    controller_.standing = stand;
    if (policy && est && js && !stand) {
      WbcDiagnostics diag;
      JointCommand cmd = tracker_->track(ctx.now(), *policy, *est, *js, bus.latest<FootContact>(topics_.foot_contact), diag);
      diag.set_policy_t0(policy->t0());  // what the supervisor judges the fallback by
      send(ctx, js, diag.force_limited(), cmd);
      ctx.publish(topics_.wbc_status, diag);
      return;
    }
  }
  JointCommand cmd = stand_.step(ctx.now(), bus.latest<ImuReading>(topics_.imu), js, bus.latest<FootContact>(topics_.foot_contact),
                                 bus.latest<BaseCommand>(topics_.command));
  send(ctx, js, 0, cmd);
}

void Stack::send(TaskContext& ctx, const JointState* js, std::uint32_t force_limited, JointCommand& cmd) {
  SafetyEvent ev;
  if (safety_.apply(ctx.now(), js, force_limited, cmd, ev)) ctx.publish(topics_.safety, ev);
  omitUnchangedGains(cmd, sent_gains_);
  ctx.publish(topics_.joint_command, cmd);
}

void Stack::setSplitLoops(bool split) {
  if (planner_) planner_->setSplitNodes(split);
  if (perception_) perception_->setSplit(split);
}

std::vector<TopicId> Stack::inputs() const {
  std::vector<TopicId> written, in;
  for (const StackTask& t : tasks_) {
    written.insert(written.end(), t.writes.begin(), t.writes.end());
    written.insert(written.end(), t.internal_writes.begin(), t.internal_writes.end());
  }
  for (const StackTask& t : tasks_)
    for (TopicId id : t.reads)
      if (std::find(written.begin(), written.end(), id) == written.end() && std::find(in.begin(), in.end(), id) == in.end())
        in.push_back(id);
  return in;
}

std::vector<TopicId> Stack::outputs() const {
  std::vector<TopicId> out;
  for (const StackTask& t : tasks_) out.insert(out.end(), t.writes.begin(), t.writes.end());
  return out;
}

template <class A, class S>
void Stack::fields(A& a, S& s) {
  a.tag("stack");
  for (const StackTask& t : s.tasks_) {
    a.tag(t.spec.name);
    if constexpr (A::kLoading) t.state.load(a);
    else t.state.save(a);
  }
}
template void Stack::fields(ArchiveWriter&, const Stack&);
template void Stack::fields(ArchiveReader&, Stack&);

}  // namespace terrace
