#include "engine/harness/simulation.hpp"

#include <cmath>

#include "engine/core/archive.hpp"

namespace terrace {
namespace {

// Every link with a collision shape but the feet: trunk, thighs, shanks.
std::vector<int> bodyLinks(const RobotModel& model) {
  std::vector<int> out;
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    bool foot = false;
    for (int leg = 0; leg < kNumLegs; ++leg) foot = foot || model.foot_link[leg] == static_cast<int>(l);
    if (!foot && !model.links[l].collisions.empty()) out.push_back(static_cast<int>(l));
  }
  return out;
}

std::vector<std::string> linkNames(const RobotModel& model, const std::vector<int>& links) {
  std::vector<std::string> out;
  for (int l : links) out.push_back(model.links[l].name);
  return out;
}

}  // namespace

Simulation::Simulation(const Scenario& scenario, const RobotModel& model, Profiler* profiler)
    : scenario_(scenario),
      engine_(bus_),
      stack_topics_(declareStackTopics(bus_, scenario)),
      // The stack declared it already when its perception runs on ground truth.
      ground_truth_(stack_topics_.ground_truth ? stack_topics_.ground_truth : bus_.declare<GroundTruth>("/sim/ground_truth")),
      fault_events_(bus_.declare<FaultEvent>("/faults/events")),
      world_(std::make_unique<World>(model, scenario)),
      sensors_(scenario.noise, scenario.seed),
      faults_(scenario.faults, scenario.seed),
      stack_(model, scenario, stack_topics_ = declareStackInternalTopics(bus_, scenario, stack_topics_)),
      watched_links_(bodyLinks(model)),
      watched_touching_(watched_links_.size(), false),
      watched_points_(watched_links_.size(), Eigen::Vector3d::Zero()),
      criteria_(scenario, linkNames(model, watched_links_)) {
  if (scenario.perception.enabled)
    cameras_ = std::make_unique<CameraRig>(world_->terrain(), cameraMounts(scenario.perception), scenario.seed);
  engine_.setProfiler(profiler);
  const Timing& tm = scenario.timing;
  physics_dt_ = periodFromRate(tm.physics.rate_hz);

  engine_.addTask({"faults", physics_dt_}, [this](TaskContext& ctx) {
    std::vector<FaultEvent> events;
    effects_ = faults_.update(ctx.now(), events);
    for (const FaultEvent& e : events) ctx.publish(fault_events_, e);
  });
  engine_.addTask(taskSpec("commands", tm.commands, scenario.seed, false),
                  [this](TaskContext& ctx) {
                    // Publish each schedule point once, at the first release at or after its time.
                    if (next_command_ < scenario_.commands.size() && scenario_.commands[next_command_].t <= ctx.now()) {
                      while (next_command_ + 1 < scenario_.commands.size() && scenario_.commands[next_command_ + 1].t <= ctx.now())
                        ++next_command_;
                      const CommandPoint& p = scenario_.commands[next_command_];
                      BaseCommand c;
                      c.set_base_height(p.base_height);
                      c.set_vx(p.vx);
                      c.set_vy(p.vy);
                      c.set_yaw_rate(p.yaw_rate);
                      c.set_reset(p.reset);
                      ctx.publish(stack_topics_.command, c);
                      ++next_command_;
                    }
                  });
  engine_.addTask(taskSpec("sensors", tm.sensors, scenario.seed, false),
                  [this](TaskContext& ctx) {
                    ImuReading imu;
                    JointState js;
                    FootContact fc;
                    sensors_.sample(*world_, ctx.now(), imu, js, fc);
                    publishSensor(ctx, stack_topics_.imu, imu);
                    publishSensor(ctx, stack_topics_.joint_state, js);
                    publishSensor(ctx, stack_topics_.foot_contact, fc);
                  });
  if (cameras_) {
    engine_.addTask(taskSpec("cameras", tm.cameras, scenario.seed, false),
                    [this](TaskContext& ctx) {
                      const BaseState b = world_->base();
                      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
                      T.translation() = b.position;
                      T.linear() = b.orientation.toRotationMatrix();
                      cameras_->render(T, ctx.now(), images_);
                      for (std::size_t i = 0; i < images_.size(); ++i) publishSensor(ctx, stack_topics_.depth[i], images_[i]);
                    });
  }
  if (stack_topics_.map_frame)
    engine_.addTask({"localization", periodFromRate(scenario.localization_rate_hz)}, [this](TaskContext& ctx) {
      LocalizationFrame f;  // perfect: the map frame is the odometry frame (a fault moves it)
      f.set_stamp_ns(ctx.now());
      for (int k = 0; k < 3; ++k) f.add_translation(0.0);
      f.set_yaw(0.0);
      publishSensor(ctx, stack_topics_.map_frame, f);
    });
  engine_.addTask({"ground_truth", periodFromRate(scenario.ground_truth_rate_hz)},
                  [this](TaskContext& ctx) { sampleGroundTruth(ctx); });
  for (const StackTask& task : stack_.tasks()) {
    if (task.prepare) engine_.addConcurrentTask(task.spec, task.prepare);
    else engine_.addTask(task.spec, task.step);
  }
  engine_.setReleaseHook([this](const TaskSpec& spec, Time t, TaskRelease& r) { faults_.release(spec.name, t, r); });
  engine_.addTask({"physics", physics_dt_}, [this](TaskContext& ctx) {
    // A malformed command (wrong array sizes) is not applied: the drives go limp.
    DriveCommand d;
    const JointCommand* c = bus_.latest<JointCommand>(stack_topics_.joint_command);
    if (c && c->position_target_size() == kNumJoints && c->velocity_target_size() == kNumJoints &&
        c->torque_feedforward_size() == kNumJoints && holdGains(*c, drive_gains_) && drive_gains_.known) {
      for (int i = 0; i < kNumJoints; ++i) {
        d.position[i] = c->position_target(i);
        d.velocity[i] = c->velocity_target(i);
        d.torque[i] = c->torque_feedforward(i);
        d.kp[i] = drive_gains_.kp[i];
        d.kd[i] = drive_gains_.kd[i];
      }
    }
    const DriveFaults drive = faults_.drive(ctx.now());
    for (int i = 0; i < kNumJoints; ++i) d.torque_scale[i] = drive.torque_scale[i], d.torque_limit[i] = drive.torque_limit[i];
    WorldEffects fx;
    fx.base_force = Eigen::Vector3d(effects_.base_force[0], effects_.base_force[1], effects_.base_force[2]);
    fx.friction = effects_.friction;
    fx.payload_kg = effects_.payload_kg;
    fx.payload_offset = Eigen::Vector3d(effects_.payload_offset[0], effects_.payload_offset[1], effects_.payload_offset[2]);
    world_->step(d, fx, physics_dt_);
    if (world_->trunkContact() && !monitor_.fell) {
      monitor_.fell = true;
      monitor_.fell_at = ctx.now();
      monitor_.fell_reason = "trunk touched the ground";
    }
    for (std::size_t i = 0; i < watched_links_.size(); ++i) {
      watched_touching_[i] = world_->linkContact()[watched_links_[i]];
      watched_points_[i] = world_->linkContactPoint()[watched_links_[i]];
    }
    criteria_.contacts(ctx.now(), watched_touching_, watched_points_);
  });
}

Simulation::~Simulation() { engine_.quiesce(); }

void Simulation::publishSensor(TaskContext& ctx, TopicId id, google::protobuf::Message& msg) {
  Time visible = ctx.visibleAt();
  if (faults_.message(bus_.topic(id).name, msg, ctx.now(), visible)) bus_.publish(id, msg, ctx.now(), visible);
}

void Simulation::sampleGroundTruth(TaskContext& ctx) {
  const BaseState b = world_->base();
  const JointVector q = world_->jointPositions(), qd = world_->jointVelocities();
  GroundTruth g;
  for (int i = 0; i < 3; ++i) g.add_base_position(b.position[i]);
  g.add_base_orientation(b.orientation.w());
  g.add_base_orientation(b.orientation.x());
  g.add_base_orientation(b.orientation.y());
  g.add_base_orientation(b.orientation.z());
  for (int i = 0; i < 3; ++i) g.add_base_linear_velocity(b.linear_velocity[i]);
  for (int i = 0; i < 3; ++i) g.add_base_angular_velocity(b.angular_velocity[i]);
  for (int i = 0; i < kNumJoints; ++i) {
    g.add_joint_position(q[i]);
    g.add_joint_velocity(qd[i]);
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    g.add_foot_contact(world_->footContact()[leg]);
    g.add_foot_normal_force(world_->footNormalForce()[leg]);
  }
  g.set_trunk_contact(world_->trunkContact());
  const double ground = world_->terrain().heightAt(b.position.x(), b.position.y());
  const double height = b.position.z() - ground;
  g.set_base_height_above_terrain(height);
  ctx.publish(ground_truth_, g);

  // Falls: trunk too low or too tilted (trunk contact is checked every physics step).
  const double tilt_deg = std::acos(std::clamp(b.orientation.toRotationMatrix()(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
  if (!monitor_.fell && (height < scenario_.limits.min_base_height || tilt_deg > scenario_.limits.max_tilt_deg)) {
    monitor_.fell = true;
    monitor_.fell_at = ctx.now();
    monitor_.fell_reason = height < scenario_.limits.min_base_height ? "trunk below min_base_height" : "trunk tilt above max_tilt_deg";
  }
  // Height tracking during holds: from stand_up_duration after each command.
  const CommandPoint* active = nullptr;
  for (const CommandPoint& c : scenario_.commands)
    if (c.t <= ctx.now()) active = &c;
  const double yaw = std::atan2(b.orientation.toRotationMatrix()(1, 0), b.orientation.toRotationMatrix()(0, 0));
  const double vf = std::cos(yaw) * b.linear_velocity.x() + std::sin(yaw) * b.linear_velocity.y();
  const double vl = -std::sin(yaw) * b.linear_velocity.x() + std::cos(yaw) * b.linear_velocity.y();
  criteria_.sample({ctx.now(), b.position.x(), b.position.y(), vf, vl, b.angular_velocity.z(), height, active});
  if (active && ctx.now() >= active->t + 2 * kSecond) {
    monitor_.forward_velocity_sum += vf;
    monitor_.velocity_sq_error_sum += (vf - active->vx) * (vf - active->vx) + (vl - active->vy) * (vl - active->vy);
    ++monitor_.velocity_samples;
  }
  if (active && ctx.now() >= active->t + fromSeconds(scenario_.controller.stand_up_duration)) {
    const double err = height - active->base_height;
    monitor_.height_sq_error_sum += err * err;
    ++monitor_.height_samples;
    monitor_.max_height_error = std::max(monitor_.max_height_error, std::fabs(err));
  }
}

std::vector<CriterionResult> Simulation::criteria() const {
  return criteria_.evaluate({monitor_.fell, monitor_.fell_at, monitor_.fell_reason}, engine_.now());
}

template <class A, class S>
void Simulation::fields(A& a, S& s) {
  a.tag("simulation");
  a(s.engine_, s.bus_, *s.world_, s.sensors_);
  if (s.cameras_) a(*s.cameras_);
  a(s.faults_, s.stack_, s.drive_gains_, s.effects_, s.next_command_, s.monitor_, s.criteria_);
}
template void Simulation::fields(ArchiveWriter&, const Simulation&);
template void Simulation::fields(ArchiveReader&, Simulation&);

}  // namespace terrace
