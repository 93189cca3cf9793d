#include "engine/mpc/planner.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/core/archive.hpp"
#include "engine/mpc/arkode_rollout.hpp"
#include "engine/robot/kinematics.hpp"

namespace terrace {
namespace {
constexpr double kNominalHeight = 0.48;
}

Gait gaitOf(const ControllerConfig& c) { return c.gait == "trot" ? Gait::trot(c.gait_cycle) : Gait::stance(); }

TouchDownSettings touchDownOf(const ControllerConfig& c) {
  TouchDownSettings s;
  s.measured = c.touch_down == "measured";
  return s;
}

std::array<bool, kNumLegs> measuredContact(const FootContact* contact, const EstimatedState& est, const ContactSchedule& schedule,
                                           double t) {
  std::array<bool, kNumLegs> measured;
  const bool valid = contact && contact->contact_size() == kNumLegs;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const bool trusted = valid && !(est.contact_distrusted() & (1u << leg));
    measured[leg] = trusted ? contact->contact(leg) : schedule.gait().inContact(leg, t);
  }
  return measured;
}

StateVector mpcState(const ModelParams& m, const EstimatedState& est, const JointState& joints) {
  StateVector x = StateVector::Zero();
  const Eigen::Quaterniond q(est.base_orientation(0), est.base_orientation(1), est.base_orientation(2), est.base_orientation(3));
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const Eigen::Vector3d w(est.base_angular_velocity(0), est.base_angular_velocity(1), est.base_angular_velocity(2));
  const Eigen::Vector3d p(est.base_position(0), est.base_position(1), est.base_position(2));
  const Eigen::Vector3d v(est.base_linear_velocity(0), est.base_linear_velocity(1), est.base_linear_velocity(2));
  x.segment<3>(sx::v) = v + R * w.cross(m.com);
  x.segment<3>(sx::w) = w;
  x.segment<3>(sx::p) = p + R * m.com;
  x.segment<3>(sx::theta) = eulerZyx(R);
  for (int i = 0; i < kNumJoints; ++i) x(sx::q + i) = joints.position(i);
  return x;
}

namespace {

// Node index before t, the next one, and the weight of the next (held at the ends).
struct PolicyBracket {
  int i, j;
  double a;
};
PolicyBracket bracket(const MpcPolicy& p, double t) {
  const int n = static_cast<int>(p.nodes());
  const double f = (t - p.t0()) / p.dt();
  const int i = std::clamp(static_cast<int>(std::floor(f)), 0, n - 1);
  return {i, std::min(i + 1, n - 1), std::clamp(f - i, 0.0, 1.0)};
}

}  // namespace

void interpolatePolicyInput(const MpcPolicy& p, double t, InputVector& u) {
  const PolicyBracket b = bracket(p, t);
  for (int k = 0; k < kNu; ++k) u(k) = (1 - b.a) * p.input(b.i * kNu + k) + b.a * p.input(b.j * kNu + k);
}

void rolloutPolicy(const ModelParams& m, const MpcPolicy& p, double t, StateVector& x, InputVector& u) {
  interpolatePolicyInput(p, t, u);
  const PolicyBracket b = bracket(p, t);
  const int n = static_cast<int>(p.nodes());
  for (int k = 0; k < kNx; ++k) x(k) = (1 - b.a) * p.state(b.i * kNx + k) + b.a * p.state(b.j * kNx + k);
  const double ti = p.t0() + b.i * p.dt();
  const double span = std::min(t, p.t0() + (n - 1) * p.dt()) - ti;
  if (!(span > 1e-9)) return;  // at (or before) a node: the node itself
  StateVector xi;
  for (int k = 0; k < kNx; ++k) xi(k) = p.state(b.i * kNx + k);
  const auto input = [&](double tau) {
    InputVector us;
    interpolatePolicyInput(p, ti + tau, us);
    return us;
  };
  x = rolloutArkode(m, xi, input, span, RolloutOptions{0.0025});
}

void TrackingIntegral::apply(double now, double v_forward, double v_lateral, double yaw_rate, bool hold, MpcCommand& cmd) {
  const bool moving = k_i > 0.0 && (cmd.vx != 0.0 || cmd.vy != 0.0 || cmd.yaw_rate != 0.0);
  const double dt = t < 0.0 || !moving || hold ? 0.0 : now - t;
  t = now;
  const auto integrate = [&](double& lead, double& command, double measured) {
    const double bound = moving ? (authority * std::fabs(command) + authority_floor) / k_i : 0.0;
    lead = moving ? std::clamp(lead + dt * (command - measured), -bound, bound) : 0.0;
    command += k_i * lead;
  };
  integrate(forward, cmd.vx, v_forward);
  integrate(lateral, cmd.vy, v_lateral);
  integrate(yaw, cmd.yaw_rate, yaw_rate);
}

void HeadingHold::apply(double now, double yaw, MpcCommand& cmd) {
  if (!(reach > 0.0) || (cmd.vx == 0.0 && cmd.vy == 0.0 && cmd.yaw_rate == 0.0)) {
    t = -1.0;
    return;
  }
  heading = t < 0.0 ? yaw : heading + (now - t) * cmd.yaw_rate;
  t = now;
  const double lead = std::clamp(std::remainder(heading - yaw, 2.0 * M_PI), -reach, reach);
  heading = yaw + lead;
  cmd.heading_offset = lead;
}

namespace {

// The perceived ground spans less than `tolerance` under the trunk's footprint
// and 0.3 m ahead of it (heading frame samples, COM-centred).
bool levelAround(const PerceivedTerrain& terrain, const StateVector& x, double tolerance) {
  const Eigen::Vector2d p = x.segment<2>(sx::p);
  const double c = std::cos(x(sx::theta)), s = std::sin(x(sx::theta));
  double lo = 1e300, hi = -1e300;
  for (const double ahead : {-0.4, 0.0, 0.4, 0.7})
    for (const double side : {-0.2, 0.2}) {
      const double h = terrain.groundHeight(p + Eigen::Vector2d(c * ahead - s * side, s * ahead + c * side));
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  return hi - lo < tolerance;
}

}  // namespace

MpcPlanner::MpcPlanner(const RobotModel& model, const ControllerConfig& config, double perceptive_weight,
                       const MpcSettings& settings)
    : params_(modelParams(model, standingJoints(model, kNominalHeight))),
      schedule_(gaitOf(config), touchDownOf(config)),
      dt_(settings.dt),
      sqp_(params_, [&] {
        MpcSettings s = settings;
        s.friction = config.friction;
        if (const TouchDownSettings td = touchDownOf(config); td.measured) s.swing.touch_down_depth = td.touch_down_depth;
        return s;
      }(), standingJoints(model, kNominalHeight)),
      perceptive_weight_(perceptive_weight),
      map_frame_blend_s_(config.map_frame_blend_s),
      friction_(config.friction) {
  integral_.k_i = config.tracking_integral;
  heading_.reach = config.heading_hold;
}

// A stop begins when every swing in progress has touched down (none lifts off
// from then on) and ends at the gait's first lift-off after it is released, so
// that no swing starts part-way through its window.
void MpcPlanner::updateStop(double tg, bool stop) {
  const Gait& g = schedule_.gait();
  const bool stopping = std::isfinite(g.stance_from) && !std::isfinite(g.stance_until);
  if (std::isfinite(g.stance_until) && tg >= g.stance_until) schedule_.setStance(Gait::kNever, Gait::kNever);
  if (stop && !stopping) {
    double from = tg;
    for (int leg = 0; leg < kNumLegs; ++leg)
      for (const Gait::Window& w : schedule_.swings(leg, tg, tg))
        if (w.lift_off <= tg) from = std::max(from, w.touch_down);
    schedule_.setStance(from, Gait::kNever);
  } else if (!stop && stopping) {
    Gait free = g;
    free.stance_from = Gait::kNever;
    const double after = std::max(tg, g.stance_from);
    double until = Gait::kNever;
    for (int leg = 0; leg < kNumLegs; ++leg)
      for (const Gait::Window& w : free.swings(leg, after, after + free.cycle))
        if (w.lift_off >= after) until = std::min(until, w.lift_off);
    schedule_.setStance(std::isfinite(until) ? g.stance_from : Gait::kNever, until);
  }
}

bool MpcPlanner::plan(Time t, const EstimatedState& est, const JointState& joints, const FootContact* contact,
                      const BaseCommand& cmd, const TerrainMap* terrain, MpcPolicy& policy, MpcStatus& status,
                      const PlanDirectives& directives) {
  const double weight = perceptive_weight_ * directives.perceptive_scale;
  if (est.base_position_size() != 3 || joints.position_size() != kNumJoints || est.position_stddev_size() < 3 ||
      !(est.position_stddev(2) < 1.0))
    return false;
  MpcCommand c;
  c.vx = cmd.vx();
  c.vy = cmd.vy();
  c.yaw_rate = cmd.yaw_rate();
  c.height = cmd.base_height();
  if (terrain && perceptive_weight_ > 0.0 && (!terrain_ || terrain_->stamp != terrain->stamp_ns())) {
    try {
      terrain_ = PerceivedTerrain::fromMessage(*terrain);
    } catch (const std::invalid_argument&) {
      terrain_.reset();  // a malformed map: blind until a good one arrives
    }
  }
  const PerceivedTerrain* view = perceptive_weight_ > 0.0 ? terrain_.get() : nullptr;
  if (view) {
    // Toward the newest map's frame, exponentially: a loop closure never makes the terrain jump.
    const MapFrame& target = view->target_frame;
    MapFrame& b = map_frame_.frame;
    if (map_frame_.since < 0 || map_frame_blend_s_ <= 0.0) {
      b = target;
    } else {
      b = b.blendedToward(target, 1.0 - std::exp(-toSeconds(t - map_frame_.since) / map_frame_blend_s_));
      if (std::fabs(b.x - target.x) + std::fabs(b.y - target.y) + std::fabs(b.z - target.z) + std::fabs(b.yaw - target.yaw) < 1e-9) b = target;
    }
    map_frame_.since = t;
    if (!b.identity()) {
      // Re-framed only when the frame or the snapshot changed (once the blend has settled, never).
      const MapFrame& f = framed_ ? framed_->frame : b;
      if (!framed_ || framed_->stamp != terrain_->stamp || f.x != b.x || f.y != b.y || f.z != b.z || f.yaw != b.yaw)
        framed_ = terrain_->seenThrough(b);
      view = framed_.get();
    }
  }
  const double tg = toSeconds(t);
  updateStop(tg, directives.stop);
  schedule_.update(tg, measuredContact(contact, est, schedule_, tg));
  const StateVector x = mpcState(params_, est, joints);
  // The trunk's own velocity (the command's point), in the heading frame.
  const double c_yaw = std::cos(x(sx::theta)), s_yaw = std::sin(x(sx::theta));
  const double vx_w = est.base_linear_velocity(0), vy_w = est.base_linear_velocity(1);
  heading_.apply(tg, x(sx::theta), c);
  integral_.apply(tg, c_yaw * vx_w + s_yaw * vy_w, -s_yaw * vx_w + c_yaw * vy_w, x(sx::w + 2),
                  view && !levelAround(*view, x, integral_.level_tolerance), c);
  sqp_.setFriction(friction_ * directives.friction_scale);
  const SqpStatus st = sqp_.iterate(tg, x, c, schedule_, view, weight, directives.cut_short);
  if (!st.converged) ++nonconverged_;
  status.Clear();
  status.set_converged(st.converged);
  status.set_qp_ok(st.qp_ok);
  status.set_cost(st.cost);
  status.set_defect(st.defect);
  status.set_eq_violation(st.eq_violation);
  status.set_step_norm(st.step_norm);
  status.set_alpha(st.alpha);
  status.set_line_search_steps(static_cast<std::uint32_t>(st.line_search_steps));
  status.set_nonconverged_count(nonconverged_);
  status.set_rejected(st.rejected);
  status.set_head_violation(st.head_violation);
  status.set_terrain_stamp_ns(view ? view->stamp : -1);
  status.set_perceptive_weight(view ? weight : 0.0);
  status.set_early_touch_down(legMask([&](int leg) { return schedule_.early(leg); }));
  status.set_late_touch_down(legMask([&](int leg) { return schedule_.late(leg); }));
  if (integral_.forward != 0.0 || integral_.lateral != 0.0 || integral_.yaw != 0.0)
    for (const double v : {integral_.forward, integral_.lateral, integral_.yaw}) status.add_tracking_lead(v);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const PlannedFoothold& f = sqp_.footholds()[leg];
    if (f.time <= 0.0) continue;  // a leg that never swings
    MpcFoothold* out = status.add_footholds();
    out->set_leg(static_cast<std::uint32_t>(leg));
    out->set_time(f.time);
    for (int i = 0; i < 3; ++i) out->add_target(f.target(i));
    out->set_region(f.region);
    out->set_held(f.held);
  }
  const Trajectory& tr = sqp_.solution();
  bool finite = st.qp_ok;
  for (int k = 0; finite && k < kPolicyNodes && k < static_cast<int>(tr.u.size()); ++k)
    finite = tr.x[k].allFinite() && tr.u[k].allFinite();
  policy.Clear();
  if (!finite) return true;  // a failed QP: the status says so and the MRT keeps the last good policy
  policy.set_t0(tr.t0);
  policy.set_dt(dt_);
  const int n = std::min<int>(kPolicyNodes, static_cast<int>(tr.u.size()));
  policy.set_nodes(n);
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < kNx; ++i) policy.add_state(static_cast<float>(tr.x[k](i)));
    for (int i = 0; i < kNu; ++i) policy.add_input(static_cast<float>(tr.u[k](i)));
  }
  if (view)
    for (const Eigen::Vector3d& nrm : sqp_.contactNormals())
      for (int i = 0; i < 3; ++i) policy.add_contact_normal(nrm(i));
  if (std::isfinite(schedule_.gait().stance_from)) policy.set_stance_from(schedule_.gait().stance_from);
  if (std::isfinite(schedule_.gait().stance_until)) policy.set_stance_until(schedule_.gait().stance_until);
  if (directives.friction_scale != 1.0) policy.set_friction_scale(directives.friction_scale);
  return true;
}


}  // namespace terrace
