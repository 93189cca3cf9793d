#include "engine/mpc/sqp.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace terrace {
namespace {

using Eigen::Dynamic;
using MatX = Eigen::Matrix<double, Dynamic, Dynamic, 0, kNu, kNu>;  // ≤ 24 x 24, no heap
using VecX = Eigen::Matrix<double, Dynamic, 1, 0, kNu, 1>;
constexpr int kMaxEq = 16;  // equality rows of a stage: 3 per stance leg, 4 per swing leg

// OCS2's relaxed log barrier for h ≥ 0 and its first two derivatives.
struct Barrier {
  double value, d1, d2;
};
Barrier relaxedLog(double h, double mu, double delta) {
  if (h > delta) return {-mu * std::log(h), -mu / h, mu / (h * h)};
  const double z = (h - 2 * delta) / delta;
  return {mu * (-std::log(delta) + 0.5 * z * z - 0.5), mu * z / delta, mu / (delta * delta)};
}

// World x-y displacement over tau of a constant base-frame twist (vx, vy,
// yaw rate) starting at yaw0: the arc, exactly.
Eigen::Vector2d twistDisplacement(double vx, double vy, double yaw_rate, double yaw0, double tau) {
  const double yaw = yaw0 + yaw_rate * tau;
  if (std::fabs(yaw_rate) > 1e-9) {
    const double a = (std::sin(yaw) - std::sin(yaw0)) / yaw_rate, b = (std::cos(yaw0) - std::cos(yaw)) / yaw_rate;
    return {a * vx - b * vy, b * vx + a * vy};
  }
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {tau * (c * vx - s * vy), tau * (s * vx + c * vy)};
}

Eigen::Matrix2d yawRotation(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return (Eigen::Matrix2d() << c, -s, s, c).finished();
}

}  // namespace

// One stage's linear-quadratic model after the equality projection.
struct SqpSolver::Stage {
  StateMatrix A;        // Ã = A + B P_x
  MatX B;               // B̃ = B P_u            (24 x nũ)
  StateVector b;        // b̃ = defect + B p_0
  StateMatrix Q;        // Q̃
  MatX S;               // S̃ (nũ x 24)
  MatX R;               // R̃ (nũ x nũ)
  StateVector q;        // q̃
  VecX r;               // r̃
  StateMatrix Px_full;  // δu = Px δx + Pu ũ + p0
  MatX Pu;
  InputVector p0;
  MatX K;               // feedback (nũ x 24)
  VecX kff;
};

// A stage's Gauss–Newton model as the terms add to it (costs already × dt),
// and its equalities C δx + D δu + e = 0.
struct SqpSolver::StageModel {
  StateVector q = StateVector::Zero();
  StateMatrix Q = StateMatrix::Zero();
  InputVector r = InputVector::Zero();
  Eigen::Matrix<double, kNu, kNu> R = Eigen::Matrix<double, kNu, kNu>::Zero();
  Eigen::Matrix<double, kMaxEq, kNx> C = Eigen::Matrix<double, kMaxEq, kNx>::Zero();
  Eigen::Matrix<double, kMaxEq, kNu> D = Eigen::Matrix<double, kMaxEq, kNu>::Zero();
  Eigen::Matrix<double, kMaxEq, 1> e = Eigen::Matrix<double, kMaxEq, 1>::Zero();
  int m = 0;
  // Leg l's equality rows are leg_rows[l] .. leg_rows[l + 1]; they involve only
  // its own inputs (its force and joint velocities).
  std::array<int, kNumLegs + 1> leg_rows{};

  // Costs on the legs' points are modelled in the points' own coordinates
  // y = [knee; foot] (world) and folded into Q, q once per leg (fold): a term
  // touches 6 numbers, not the 24 x 24 Hessian.
  using PointVector = Eigen::Matrix<double, 6, 1>;
  struct PointModel {
    PointVector g = PointVector::Zero();
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    bool used = false;
  };
  std::array<PointModel, kNumLegs> points;

  // A cost ℓ(h(x)) × scale with ∂h/∂x = g: gradient scale ℓ′ gᵀ, Gauss–Newton Hessian scale ℓ″ gᵀg.
  void addStateScalar(const Eigen::Matrix<double, 1, kNx>& g, double d1, double d2, double scale) {
    q += scale * d1 * g.transpose();
    Q += scale * d2 * g.transpose() * g;
  }
  // The same for h(y) of leg `leg`'s points with ∂h/∂y = g.
  void addPointScalar(int leg, const PointVector& g, double d1, double d2, double scale) {
    PointModel& pm = points[leg];
    pm.g += scale * d1 * g;
    pm.H += scale * d2 * g * g.transpose();
    pm.used = true;
  }
  // Q += Jᵀ H J, q += Jᵀ g with J = ∂y/∂x (on p, θ and the leg's joints).
  void fold(const NodePoints& kin) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const PointModel& pm = points[leg];
      if (!pm.used) continue;
      Eigen::Matrix<double, 6, LegPoints::kCols> J;
      J << kin[leg].J_knee, kin[leg].J_foot;
      const Eigen::Matrix<double, LegPoints::kCols, 6> JtH = J.transpose() * pm.H;
      const Eigen::Matrix<double, LegPoints::kCols, LegPoints::kCols> Hx = JtH * J;
      const Eigen::Matrix<double, LegPoints::kCols, 1> gx = J.transpose() * pm.g;
      const int cols[2] = {sx::p, sx::q + 3 * leg}, widths[2] = {6, 3}, offsets[2] = {0, 6};
      for (int a = 0; a < 2; ++a) {
        q.segment(cols[a], widths[a]) += gx.segment(offsets[a], widths[a]);
        for (int b = 0; b < 2; ++b)
          Q.block(cols[a], cols[b], widths[a], widths[b]) += Hx.block(offsets[a], offsets[b], widths[a], widths[b]);
      }
    }
  }
};

// One swing of one leg inside the horizon, as planned this iteration.
struct SqpSolver::Swing {
  double lift_off = 0, touch_down = 0;  // gait times [s]
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), target = Eigen::Vector3d::Zero();  // foot sphere centre
  Eigen::Vector2d pull = Eigen::Vector2d::Zero();  // the foothold the last node is pulled to (blended)
  SwingHeights heights;                            // absolute [m]
  double path_weight = 0;                          // of the swing path term: how much of an edge the swing climbs
  double path_delay = 0;                           // the path's x-y runs over progress [delay, 1] (fitPathToEdge)
  const FootholdRegion* region = nullptr;          // of the stance that follows; null: none
};

struct SqpSolver::LegNode {
  bool contact = true;
  double progress = -1, duration = 0;  // swing
  const Swing* swing = nullptr;        // the swing this node is in, or (stance) the one before
  bool last_swing_node = false;        // pulled to the foothold
  bool planned_stance = false;         // a stance after a swing inside the horizon (region barrier)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // contact normal (stance)
};

struct SqpSolver::NodePlan {
  StateVector xr;
  InputVector ur;
  std::array<LegNode, kNumLegs> legs;
};

// The stage terms, in the order their values are summed. A new term is one
// member function and one entry here.
const SqpSolver::StageTerm SqpSolver::kStageTerms[] = {
    &SqpSolver::trackingTerm,       &SqpSolver::jointLimitTerm,     &SqpSolver::frictionConeTerm,
    &SqpSolver::footholdPullTerm,   &SqpSolver::footholdRegionTerm, &SqpSolver::swingPathTerm,
    &SqpSolver::swingClearanceTerm, &SqpSolver::legClearanceTerm,   &SqpSolver::bodyClearanceTerm,
};

SqpSolver::SqpSolver(const ModelParams& model, const MpcSettings& settings, const JointVector& nominal)
    : model_(model), s_(settings), q_nominal_(nominal), n_(static_cast<int>(std::lround(settings.horizon / settings.dt))) {
  StateVector x = StateVector::Zero();
  x.segment<12>(sx::q) = nominal;
  for (int leg = 0; leg < kNumLegs; ++leg) nominal_foot_[leg] = footPositionWorld(model_, x, leg);
  wq_.segment<3>(sx::v).setConstant(s_.w_lin_vel);
  wq_.segment<3>(sx::w).setConstant(s_.w_ang_vel);
  wq_.segment<2>(sx::p).setConstant(s_.w_pos_xy);
  wq_(sx::p + 2) = s_.w_height;
  wq_(sx::theta) = s_.w_yaw;
  wq_.segment<2>(sx::theta + 1).setConstant(s_.w_tilt);
  wq_.segment<12>(sx::q).setConstant(s_.w_joint);
  wr_.segment<12>(su::f).setConstant(s_.w_force);
  wr_.segment<12>(su::qd).setConstant(s_.w_joint_vel);
  stages_.resize(n_);
  merit_.resize(n_);
  dx_.resize(n_ + 1);
  du_.resize(n_);
  plan_.resize(n_ + 1);
  normals_.fill(Eigen::Vector3d::UnitZ());
}

SqpSolver::~SqpSolver() = default;

void SqpSolver::reference(double t0, double tau, const StateVector& x0, const MpcCommand& cmd, const ContactSchedule& schedule,
                          StateVector& xr, InputVector& ur) const {
  // The command's frame: the held heading (the measured yaw without one).
  const double yaw0 = x0(sx::theta) + cmd.heading_offset;
  const double yaw = yaw0 + cmd.yaw_rate * tau;
  xr.setZero();
  ur.setZero();
  // The command is the trunk's twist; the COM (model_.com in the base frame)
  // moves at v + ω × r_com.
  const double vx = cmd.vx - cmd.yaw_rate * model_.com.y(), vy = cmd.vy + cmd.yaw_rate * model_.com.x();
  const double c = std::cos(yaw), s = std::sin(yaw);
  xr.segment<3>(sx::v) << c * vx - s * vy, s * vx + c * vy, 0.0;
  xr(sx::w + 2) = cmd.yaw_rate;
  // Position: the commanded twist integrated from the measured position.
  const Eigen::Vector2d p = x0.segment<2>(sx::p) + twistDisplacement(vx, vy, cmd.yaw_rate, yaw0, tau);
  xr.segment<3>(sx::p) << p.x(), p.y(), cmd.height + model_.com.z();
  xr(sx::theta) = yaw;
  xr.segment<12>(sx::q) = q_nominal_;
  int stance = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) stance += schedule.inContact(leg, t0 + tau);
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (stance > 0 && schedule.inContact(leg, t0 + tau)) ur(su::f + 3 * leg + 2) = model_.mass * model_.gravity / stance;
}

Eigen::Vector2d SqpSolver::heuristicFoothold(double t0, double tau, const StateVector& x0, const MpcCommand& cmd,
                                             const ContactSchedule& schedule, int leg) const {
  StateVector xr;
  InputVector ur;
  reference(t0, tau, x0, cmd, schedule, xr, ur);
  const Eigen::Vector2d v_ref = xr.segment<2>(sx::v), v = x0.segment<2>(sx::v);
  return xr.segment<2>(sx::p) + yawRotation(xr(sx::theta)) * nominal_foot_[leg].head<2>() +
         0.5 * schedule.stanceDuration(leg) * v_ref + s_.k_capture * std::sqrt(cmd.height / model_.gravity) * (v - v_ref);
}

Eigen::Vector2d SqpSolver::clearOfEdgeBehind(const Eigen::Vector3d& start, const Eigen::Vector2d& xy, const FootholdRegion& region) const {
  // Stepping down, the shank trails from the foot back up over the edge just
  // left (the knees point backward): at a shank slope near 45° it clears an
  // edge `drop` above the landing from `drop + margin` past it. Shift the
  // foothold forward along the step to that distance, inside the region.
  const PerceptiveSettings& ps = s_.perceptive;
  const Eigen::Vector2d step = xy - start.head<2>();
  const double length = step.norm();
  if (!(length > 0.05)) return xy;
  const Eigen::Vector2d dir = step / length;
  const double ground = region.heightAt(xy);
  const double drop = terrain_->maxHeightAlong(start.head<2>(), xy) - ground;
  if (!(drop > ps.descent_min_drop)) return xy;
  // The edge: where the ground behind the foothold first rises above it.
  const double behind = terrain_->firstRise(xy, -dir, length, ground + 0.5 * ps.descent_min_drop);
  const double need = drop + ps.descent_edge_margin;
  return behind < need ? region.polygon.project(xy + (need - behind) * dir) : xy;
}

namespace {
// σ(s) = 3s² − 2s³ and its inverse on [0, 1] (bisection: σ is monotone).
double smoothstep(double s) { return s * s * (3.0 - 2.0 * s); }
double inverseSmoothstep(double f) {
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 30; ++k) {
    const double m = 0.5 * (lo + hi);
    (smoothstep(m) < f ? lo : hi) = m;
  }
  return lo;
}
}  // namespace

void SqpSolver::fitPathToEdge(Swing& sw) const {
  // Climbing, the foot must be above the edge before it reaches it: with the
  // path's σ(s) over the whole swing, a foot climbing to a riser close to its
  // start came to it still below the nosing and caught on it (stairs_18).
  // Find the edge (where the ground along the step first rises above the
  // start's) and the progress s_up at which the height profile is edge_margin
  // over the terrain beyond it; then the path's x-y runs over [delay, 1]
  // instead of [0, 1], so that the foot stays climb_edge_distance short of
  // the edge until s_up.
  const PerceptiveSettings& ps = s_.perceptive;
  const double rise_min = ps.shank_check.min_rise;
  if (!(sw.target.z() > sw.start.z() + rise_min)) return;
  const Eigen::Vector2d a = sw.start.head<2>(), step = sw.target.head<2>() - a;
  const double length = step.norm();
  if (!(length > 0.05)) return;
  const Eigen::Vector2d dir = step / length;
  const double base = sw.start.z() - ps.foot_radius + 0.5 * rise_min;
  const double edge = terrain_->firstRise(a, dir, length, base);
  if (!(edge < length)) return;
  const double top = terrain_->maxHeightAlong(a + edge * dir, sw.target.head<2>()) + ps.foot_radius + ps.edge_margin;
  const double duration = sw.touch_down - sw.lift_off;
  double s_up = 0.5;
  for (int k = 0; k <= 50; ++k)
    if (s_.swing.z(0.01 * k, duration, sw.heights) >= top) {
      s_up = 0.01 * k;
      break;
    }
  const double u = inverseSmoothstep(std::clamp((edge - ps.foot_radius - ps.climb_edge_distance) / length, 0.0, 1.0));
  if (s_up > u) sw.path_delay = std::clamp((s_up - u) / (1.0 - u), 0.0, ps.max_path_delay);
}

FootholdChoice SqpSolver::chooseFoothold(const Eigen::Vector2d& heuristic, double touch_down, double start_z, const StateVector& x0,
                                         int leg) const {
  const PerceptiveSettings& ps = s_.perceptive;
  const Eigen::Vector3d over(heuristic.x(), heuristic.y(), x0(sx::p + 2));  // for the reach: hip height ≈ the COM's
  if (traj_.x.empty()) return terrain_->chooseFoothold(heuristic, over, ps.selection);
  // The HFE joint where the previous plan has the trunk at the touch-down.
  const int k = std::clamp(static_cast<int>(std::lround((touch_down - traj_.t0) / s_.dt)), 0, static_cast<int>(traj_.x.size()) - 1);
  const StateVector& x = traj_.x[static_cast<std::size_t>(k)];
  const Eigen::Matrix3d R = rotationZyx(x.segment<3>(sx::theta));
  const LegChain& chain = model_.legs[leg];
  ShankCheck check = ps.shank_check;
  check.hip = x.segment<3>(sx::p) + R * (chain.origin_translation[0] + chain.origin_translation[1] - model_.com);
  check.heading = Eigen::Vector2d(std::cos(x(sx::theta)), std::sin(x(sx::theta)));
  check.thigh = chain.origin_translation[2].norm();
  check.shank = chain.foot.norm();
  check.foot_radius = ps.foot_radius;
  check.start_z = start_z;
  return terrain_->chooseFoothold(heuristic, over, ps.selection, &check);
}

void SqpSolver::planSwings(double t0, const StateVector& x0, const MpcCommand& cmd, const ContactSchedule& schedule) {
  const PerceptiveSettings& ps = s_.perceptive;
  const bool perceptive = terrain_ && w_ > 0.0;
  const double horizon = n_ * s_.dt;
  NodePoints now;
  legPoints(model_, x0, InputVector::Zero(), false, now);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegMemory& mem = legs_[leg];
    const Eigen::Vector3d& foot = now[leg].foot;
    // Lift-off and touch-down as they happen on the gait clock, as measured.
    const bool swinging = !schedule.inContact(leg, t0);
    if (swinging && !mem.swinging) {
      mem.lift_off = foot;
      mem.has_region = mem.has_planned;  // the region chosen before lift-off is held
      mem.region = mem.planned;
      mem.has_planned = false;
    }
    mem.swinging = swinging;
    if (!perceptive) mem.has_region = mem.has_planned = false;

    std::vector<Swing>& out = swings_[leg];
    out.clear();
    for (const Gait::Window& w : schedule.swings(leg, t0, t0 + horizon)) {
      Swing sw;
      sw.lift_off = w.lift_off;
      sw.touch_down = w.touch_down;
      const bool current = w.lift_off <= t0;
      sw.start = current ? mem.lift_off : out.empty() ? foot : out.back().target;
      // The heuristic foothold at the swing's last node (inside the horizon).
      const double tau_last = std::clamp(std::ceil((w.touch_down - t0) / s_.dt - 1e-9) - 1.0, 0.0, n_ - 1.0) * s_.dt;
      const Eigen::Vector2d heuristic = heuristicFoothold(t0, tau_last, x0, cmd, schedule, leg);
      sw.pull = heuristic;
      sw.target << heuristic, sw.start.z();
      sw.heights = {sw.start.z(), sw.start.z() + s_.swing.height, sw.start.z()};
      if (perceptive) {
        // The region: held for the swing in progress, else chosen now (for the
        // next swing of a leg in stance, remembered as the planned one).
        // (A swing in progress without one — no map before lift-off — chooses
        // now and holds that.)
        const FootholdRegion* region = nullptr;
        if (current && mem.has_region) {
          region = &mem.region;
        } else {
          const FootholdChoice choice = chooseFoothold(heuristic, w.touch_down, sw.start.z(), x0, leg);
          if (choice.region >= 0) {
            region = &terrain_->regions[static_cast<std::size_t>(choice.region)];
            if (current) {
              mem.region = *region;
              mem.has_region = true;
              region = &mem.region;
            } else if (out.empty() && !swinging) {
              mem.planned = *region;
              mem.has_planned = true;
            }
          }
        }
        Eigen::Vector2d xy = region ? region->polygon.project(heuristic) : heuristic;
        if (region) xy = clearOfEdgeBehind(sw.start, xy, *region);
        const double ground = region ? region->heightAt(xy) : terrain_->groundHeight(xy);
        const double nz = region ? region->normal.z() : 1.0;
        sw.region = region;
        sw.pull = heuristic + w_ * (xy - heuristic);
        sw.target << xy, ground + ps.foot_radius / nz;
        const double high = std::max(sw.start.z(), sw.target.z());
        const double obstacle = terrain_->maxHeightAlong(sw.start.head<2>(), xy) + ps.foot_radius + ps.swing_clearance;
        sw.heights = {sw.start.z(), std::min(std::max(high + s_.swing.height, obstacle), high + ps.max_swing_height),
                      sw.target.z()};
        // The path matters where the swing crosses an edge: full weight from
        // path_rise of terrain above the lower of the two footholds (climbing
        // or descending: stepping down, the foot must clear the edge it leaves
        // while high, not drop onto the tread it stands on), none on the level.
        const double rise = obstacle - ps.swing_clearance - std::min(sw.start.z(), sw.target.z());
        sw.path_weight = std::clamp(rise / ps.path_rise, 0.0, 1.0);
        fitPathToEdge(sw);
      }
      out.push_back(sw);
    }
    PlannedFoothold& f = footholds_[leg];
    f = PlannedFoothold{};
    if (!out.empty()) {
      const Swing& next = out.front().touch_down > t0 ? out.front() : out.back();
      f.time = next.touch_down;
      f.target = next.target;
      f.held = next.lift_off <= t0 && next.region;
      f.region = next.region ? next.region->index : -1;
    }
  }
}

void SqpSolver::planNodes(double t0, const StateVector& x0, const MpcCommand& cmd, const ContactSchedule& schedule) {
  planSwings(t0, x0, cmd, schedule);
  const bool perceptive = terrain_ && w_ > 0.0;
  for (int k = 0; k <= n_; ++k) {
    NodePlan& node = plan_[k];
    const double tau = k * s_.dt, t = t0 + tau;
    reference(t0, tau, x0, cmd, schedule, node.xr, node.ur);
    if (perceptive) {
      // Body height and pitch from the terrain under the nominal feet of the
      // reference pose, each foot averaged over ±10 cm along the heading (so a
      // step edge ramps the reference in over 20 cm of travel).
      const Eigen::Matrix2d Rz = yawRotation(node.xr(sx::theta));
      const Eigen::Vector2d base = node.xr.segment<2>(sx::p), ahead = Rz.col(0);
      double front = 0, hind = 0;
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const Eigen::Vector2d xy = base + Rz * nominal_foot_[leg].head<2>();
        double h = 0;
        for (const double d : {-0.1, 0.0, 0.1}) h += terrain_->groundHeight(xy + d * ahead) / 3.0;
        (nominal_foot_[leg].x() > 0 ? front : hind) += 0.5 * h;
      }
      const double length = nominal_foot_[0].x() - nominal_foot_[2].x();
      node.xr(sx::p + 2) += w_ * 0.5 * (front + hind);
      const double gain = front < hind ? s_.perceptive.descent_pitch_from_slope : s_.perceptive.pitch_from_slope;
      node.xr(sx::theta + 1) = w_ * gain * -std::atan2(front - hind, length);
    }
    for (int leg = 0; leg < kNumLegs; ++leg) {
      LegNode& l = node.legs[leg];
      l = LegNode{};
      l.contact = schedule.inContact(leg, t);
      // The swing this node is in (nearest by mid-time), or the last one before it.
      const Swing* in = nullptr;
      const Swing* before = nullptr;
      for (const Swing& sw : swings_[leg]) {
        if (sw.touch_down <= t) before = &sw;
        if (!in || std::fabs(t - 0.5 * (sw.lift_off + sw.touch_down)) < std::fabs(t - 0.5 * (in->lift_off + in->touch_down))) in = &sw;
      }
      if (!l.contact) {
        l.swing = in;
        l.progress = schedule.swingProgress(leg, t);
        l.duration = schedule.swingDuration(leg);
        l.last_swing_node = k < n_ && schedule.inContact(leg, t + s_.dt);
        continue;
      }
      l.swing = before;
      l.planned_stance = before && before->touch_down > t0;
      if (!perceptive) continue;
      const FootholdRegion* region = l.planned_stance ? before->region : legs_[leg].has_region ? &legs_[leg].region : nullptr;
      if (region) l.normal = (Eigen::Vector3d::UnitZ() + w_ * (region->normal - Eigen::Vector3d::UnitZ())).normalized();
    }
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // The normal of the stance the leg is in now, or (swinging) of the next one.
    normals_[leg] = plan_[0].legs[leg].normal;
    if (!plan_[0].legs[leg].contact)
      for (int k = 1; k <= n_; ++k)
        if (plan_[k].legs[leg].contact) {
          normals_[leg] = plan_[k].legs[leg].normal;
          break;
        }
  }
}

double SqpSolver::trackingTerm(const NodePlan& p, const NodePoints&, const StateVector& x, const InputVector& u, StageModel* lq) const {
  const StateVector dx = x - p.xr;
  const InputVector du = u - p.ur;
  if (lq) {
    lq->Q.diagonal() += s_.dt * wq_;
    lq->q += s_.dt * wq_.cwiseProduct(dx);
    lq->R.diagonal() += s_.dt * wr_;
    lq->r += s_.dt * wr_.cwiseProduct(du);
  }
  return 0.5 * s_.dt * (wq_.cwiseProduct(dx.cwiseAbs2()).sum() + wr_.cwiseProduct(du.cwiseAbs2()).sum());
}

double SqpSolver::jointLimitTerm(const NodePlan&, const NodePoints&, const StateVector& x, const InputVector& u, StageModel* lq) const {
  double value = 0;
  for (int i = 0; i < kNumJoints; ++i) {
    // Position: h = q − q_min ≥ 0 and q_max − q ≥ 0 (∂h/∂q = ±1).
    const Barrier lo = relaxedLog(x(sx::q + i) - model_.joint_lower[i], s_.joint_limit_mu, s_.joint_limit_delta);
    const Barrier hi = relaxedLog(model_.joint_upper[i] - x(sx::q + i), s_.joint_limit_mu, s_.joint_limit_delta);
    // Velocity: q̇_max − q̇ ≥ 0 and q̇ + q̇_max ≥ 0.
    const double vmax = model_.joint_velocity_limit[i];
    const Barrier vhi = relaxedLog(vmax - u(su::qd + i), s_.joint_velocity_mu, s_.joint_velocity_delta);
    const Barrier vlo = relaxedLog(u(su::qd + i) + vmax, s_.joint_velocity_mu, s_.joint_velocity_delta);
    value += lo.value + hi.value + vhi.value + vlo.value;
    if (lq) {
      lq->q(sx::q + i) += s_.dt * (lo.d1 - hi.d1);
      lq->Q(sx::q + i, sx::q + i) += s_.dt * (lo.d2 + hi.d2);
      lq->r(su::qd + i) += s_.dt * (vlo.d1 - vhi.d1);
      lq->R(su::qd + i, su::qd + i) += s_.dt * (vlo.d2 + vhi.d2);
    }
  }
  return s_.dt * value;
}

double SqpSolver::frictionConeTerm(const NodePlan& p, const NodePoints&, const StateVector&, const InputVector& u, StageModel* lq) const {
  // h = μ f·n − sqrt(‖f_t‖² + ε²) ≥ 0 with f_t = f − (f·n) n;  ∂h/∂f = μ n − f_t / sqrt(…).
  double value = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegNode& l = p.legs[leg];
    if (!l.contact) continue;
    const Eigen::Vector3d f = u.segment<3>(su::f + 3 * leg);
    const double fn = f.dot(l.normal);
    const Eigen::Vector3d ft = f - fn * l.normal;
    const double n = std::sqrt(ft.squaredNorm() + s_.cone_eps * s_.cone_eps);
    const Barrier bar = relaxedLog(s_.friction * fn - n, s_.barrier_mu, s_.barrier_delta);
    value += bar.value;
    if (lq) {
      const Eigen::Vector3d dh = s_.friction * l.normal - ft / n;
      lq->r.segment<3>(su::f + 3 * leg) += s_.dt * bar.d1 * dh;
      lq->R.block<3, 3>(su::f + 3 * leg, su::f + 3 * leg) += s_.dt * bar.d2 * dh * dh.transpose();
    }
  }
  return s_.dt * value;
}

double SqpSolver::footholdPullTerm(const NodePlan& p, const NodePoints& kin, const StateVector&, const InputVector&,
                                   StageModel* lq) const {
  // At a swing's last node: ½ w ‖p_xy − target‖² (not × dt: a point cost).
  double value = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegNode& l = p.legs[leg];
    if (!l.last_swing_node || !l.swing) continue;
    const Eigen::Vector2d res = kin[leg].foot.head<2>() - l.swing->pull;
    value += 0.5 * s_.w_foothold * res.squaredNorm();
    if (lq) {
      for (int i = 0; i < 2; ++i) lq->addPointScalar(leg, StageModel::PointVector::Unit(3 + i), res(i), 1.0, s_.w_foothold);
    }
  }
  return value;
}

double SqpSolver::footholdRegionTerm(const NodePlan& p, const NodePoints& kin, const StateVector&, const InputVector&,
                                     StageModel* lq) const {
  // Every node of a planned stance: Σ_rows B(a_i·p_xy + b_i), a relaxed barrier per polygon edge.
  if (!(w_ > 0.0)) return 0.0;
  const PerceptiveSettings& ps = s_.perceptive;
  double value = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegNode& l = p.legs[leg];
    if (!l.contact || !l.planned_stance || !l.swing->region) continue;
    const ConvexPolygon& poly = l.swing->region->polygon;
    const Eigen::Vector2d xy = kin[leg].foot.head<2>();
    for (Eigen::Index i = 0; i < poly.A.rows(); ++i) {
      const Eigen::Vector2d a = poly.A.row(i).transpose();
      const Barrier bar = relaxedLog(a.dot(xy) + poly.b(i), ps.foothold_mu, ps.foothold_delta);
      value += bar.value;
      if (lq) {
        StageModel::PointVector g = StageModel::PointVector::Zero();
        g.segment<2>(3) = a;
        lq->addPointScalar(leg, g, bar.d1, bar.d2, s_.dt * w_);
      }
    }
  }
  return s_.dt * w_ * value;
}

double SqpSolver::swingPathTerm(const NodePlan& p, const NodePoints& kin, const StateVector&, const InputVector&,
                                StageModel* lq) const {
  // Swing feet: ½ w_path c ‖p_xy − (start + σ(s) (target − start))‖², σ = 3s² − 2s³ (× dt w),
  // c ∈ [0, 1] the climb of the swing's edge (Swing::path_weight).
  if (!(w_ > 0.0) || !terrain_) return 0.0;
  double value = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegNode& l = p.legs[leg];
    if (l.contact || !l.swing || !(l.swing->path_weight > 0.0)) continue;
    const double s = std::clamp((l.progress - l.swing->path_delay) / (1.0 - l.swing->path_delay), 0.0, 1.0);
    const double sigma = smoothstep(s);
    const double weight = s_.perceptive.w_swing_path * l.swing->path_weight;
    const Eigen::Vector2d start = l.swing->start.head<2>(), target = l.swing->target.head<2>();
    const Eigen::Vector2d res = kin[leg].foot.head<2>() - (start + sigma * (target - start));
    value += 0.5 * weight * res.squaredNorm();
    if (lq)
      for (int i = 0; i < 2; ++i) lq->addPointScalar(leg, StageModel::PointVector::Unit(3 + i), res(i), 1.0, s_.dt * w_ * weight);
  }
  return s_.dt * w_ * value;
}

double SqpSolver::swingClearanceTerm(const NodePlan& p, const NodePoints& kin, const StateVector&, const InputVector&,
                                     StageModel* lq) const {
  // Swing feet: B(clearance(p_foot) − r_foot − margin(s)), margin a bump from the ends to mid-swing.
  if (!(w_ > 0.0) || !terrain_) return 0.0;
  const PerceptiveSettings& ps = s_.perceptive;
  double value = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegNode& l = p.legs[leg];
    if (l.contact) continue;
    const double bump = 4.0 * l.progress * (1.0 - l.progress);
    const double margin = ps.swing_margin_end + (ps.swing_margin_mid - ps.swing_margin_end) * bump;
    value += clearanceBarrier(kin, leg, 1.0, ps.foot_radius, margin, ps.swing_sdf_mu, lq);
  }
  return s_.dt * w_ * value;
}

double SqpSolver::clearanceBarrier(const NodePoints& kin, int leg, double lambda, double radius, double margin, double mu,
                                   StageModel* lq) const {
  // B(clearance(y) − radius − margin) at y = (1 − λ) knee + λ foot (points of
  // one rigid link), and with `lq` its Gauss–Newton model (× dt w).
  const Eigen::Vector3d y = (1.0 - lambda) * kin[leg].knee + lambda * kin[leg].foot;
  Eigen::Vector3d grad;
  const Barrier bar = relaxedLog(terrain_->clearance(y, lq ? &grad : nullptr) - radius - margin, mu, s_.perceptive.sdf_delta);
  if (lq) {
    StageModel::PointVector g;
    g << (1.0 - lambda) * grad, lambda * grad;
    lq->addPointScalar(leg, g, bar.d1, bar.d2, s_.dt * w_);
  }
  return bar.value;
}

double SqpSolver::legClearanceTerm(const NodePlan&, const NodePoints& kin, const StateVector&, const InputVector&,
                                   StageModel* lq) const {
  // Every leg, every node: B(clearance(y) − r) at the knee and at shank points.
  if (!(w_ > 0.0) || !terrain_) return 0.0;
  const PerceptiveSettings& ps = s_.perceptive;
  double value = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    value += clearanceBarrier(kin, leg, 0.0, ps.knee_radius, 0.0, ps.knee_sdf_mu, lq);
    for (const double lambda : ps.shank_points) value += clearanceBarrier(kin, leg, lambda, ps.shank_radius, 0.0, ps.knee_sdf_mu, lq);
  }
  return s_.dt * w_ * value;
}

double SqpSolver::bodyClearanceTerm(const NodePlan&, const NodePoints&, const StateVector& x, const InputVector&,
                                    StageModel* lq) const {
  // Trunk underside points b (base frame, yaw only): w_b max(0, d − clearance(p))², p = c + R_z(ψ)(b − com).
  if (!(w_ > 0.0) || !terrain_) return 0.0;
  const PerceptiveSettings& ps = s_.perceptive;
  const double yaw = x(sx::theta), c = std::cos(yaw), s = std::sin(yaw);
  double value = 0;
  for (const double bx : ps.body_points_x) {
    const Eigen::Vector3d r = Eigen::Vector3d(bx, 0.0, ps.body_points_z) - model_.com;
    const Eigen::Vector3d p = x.segment<3>(sx::p) + Eigen::Vector3d(c * r.x() - s * r.y(), s * r.x() + c * r.y(), r.z());
    Eigen::Vector3d grad;
    const double gap = ps.body_clearance - terrain_->clearance(p, lq ? &grad : nullptr);
    if (gap <= 0.0) continue;
    value += gap * gap;
    if (lq) {
      Eigen::Matrix<double, 1, kNx> g = Eigen::Matrix<double, 1, kNx>::Zero();  // ∂clearance/∂x
      g.segment<3>(sx::p) = grad.transpose();
      g(sx::theta) = grad.x() * (-s * r.x() - c * r.y()) + grad.y() * (c * r.x() - s * r.y());
      lq->addStateScalar(g, -gap, 1.0, s_.dt * w_ * ps.w_body_clearance * 2.0);
    }
  }
  return s_.dt * w_ * ps.w_body_clearance * value;
}

double SqpSolver::terminalCost(const StateVector& dx) const {
  return 0.5 * s_.terminal_scale * wq_.cwiseProduct(dx.cwiseAbs2()).sum();
}

double SqpSolver::stage(int k, const StateVector& x, const InputVector& u, StageModel* lq, double& violation) const {
  NodePoints kin;
  legPoints(model_, x, u, lq != nullptr, kin);
  double cost = 0;
  for (const StageTerm term : kStageTerms) cost += (this->*term)(plan_[k], kin, x, u, lq);
  if (lq) lq->fold(kin);
  violation = stageEqualities(k, kin, u, lq);
  return cost;
}

double SqpSolver::stageEqualities(int k, const NodePoints& kin, const InputVector& u, StageModel* lq) const {
  // Stance: v_foot = 0. Swing: f = 0 and v_z = ż_blind + w (ż_terrain + k (z_terrain − z_foot) − ż_blind).
  double violation = 0;
  int m = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegNode& l = plan_[k].legs[leg];
    const LegPoints& pts = kin[leg];
    const Eigen::Vector3d& v = pts.foot_velocity;
    if (lq) lq->leg_rows[leg] = m;
    if (l.contact) {
      violation += v.lpNorm<1>();
      if (lq) {
        lq->C.middleRows<3>(m) = pts.C_velocity;
        lq->D.middleRows<3>(m) = pts.D_velocity;
        lq->e.segment<3>(m) = v;
      }
      m += 3;
      continue;
    }
    const Eigen::Vector3d f = u.segment<3>(su::f + 3 * leg);
    // Blind: v_z = ż(s) of the profile relative to the lift-off ground.
    // Perceptive: blended by w to ż_ref + k (z_ref − z_foot) of the terrain's
    // heights (OCS2's normal-direction constraint with position feedback).
    // (Position feedback on the blind profile too was measured: height RMS
    // 1.2 → 0.5 cm but the trot 4 % slower, 0.463 → 0.440 m/s; not taken.)
    double target = s_.swing.zdot(l.progress, l.duration);
    const double gain = s_.swing.position_gain;
    const bool terrain_swing = w_ > 0.0 && terrain_ && l.swing;
    if (terrain_swing) {
      const double z_ref = s_.swing.z(l.progress, l.duration, l.swing->heights);
      const double zdot_ref = s_.swing.zdot(l.progress, l.duration, l.swing->heights);
      target += w_ * (zdot_ref + gain * (z_ref - pts.foot.z()) - target);
    }
    const double ez = v.z() - target;
    violation += f.lpNorm<1>() + std::fabs(ez);
    if (lq) {
      for (int i = 0; i < 3; ++i) lq->D(m + i, su::f + 3 * leg + i) = 1.0;
      lq->e.segment<3>(m) = f;
      lq->C.row(m + 3) = pts.C_velocity.row(2);
      if (terrain_swing) {
        lq->C.block<1, 6>(m + 3, sx::p) += w_ * gain * pts.J_foot.block<1, 6>(2, 0);
        lq->C.block<1, 3>(m + 3, sx::q + 3 * leg) += w_ * gain * pts.J_foot.block<1, 3>(2, 6);
      }
      lq->D.row(m + 3) = pts.D_velocity.row(2);
      lq->e(m + 3) = ez;
    }
    m += 4;
  }
  if (lq) lq->m = lq->leg_rows[kNumLegs] = m;
  return violation;
}

void SqpSolver::initialise(double t0, const StateVector& x, const ContactSchedule& schedule) {
  traj_.t0 = t0;
  traj_.x.assign(n_ + 1, x);
  traj_.u.assign(n_, InputVector::Zero());
  StateVector xr;
  InputVector ur;
  for (int k = 0; k < n_; ++k) {
    reference(t0, k * s_.dt, x, MpcCommand{}, schedule, xr, ur);
    traj_.u[k] = ur;
  }
  for (auto& xk : traj_.x) xk.segment<3>(sx::v).setZero(), xk.segment<3>(sx::w).setZero();
  initialised_ = true;
}

void SqpSolver::shift(double t0) {
  // Interpolate the previous solution at the new node times (hold the ends).
  const Trajectory old = traj_;
  const auto at = [&](double t, auto get, int count) {
    const double f = (t - old.t0) / s_.dt;
    const int i = std::clamp(static_cast<int>(std::floor(f)), 0, count - 1);
    const double a = std::clamp(f - i, 0.0, 1.0);
    return i + 1 < count ? ((1 - a) * get(i) + a * get(i + 1)).eval() : get(count - 1);
  };
  for (int k = 0; k <= n_; ++k) traj_.x[k] = at(t0 + k * s_.dt, [&](int i) { return old.x[i]; }, n_ + 1);
  for (int k = 0; k < n_; ++k) traj_.u[k] = at(t0 + k * s_.dt, [&](int i) { return old.u[i]; }, n_);
  traj_.t0 = t0;
}

double SqpSolver::evaluate(const Trajectory& tr, double& defect, double& eq, double* head) {
  nodes_.run(n_, [&](int begin, int end) {
    StateVector xn;
    for (int k = begin; k < end; ++k) {
      NodeMerit& m = merit_[k];
      m.cost = stage(k, tr.x[k], tr.u[k], nullptr, m.eq);
      rk2Step(model_, tr.x[k], tr.u[k], s_.dt, xn);
      m.defect = (xn - tr.x[k + 1]).lpNorm<1>();
    }
  });
  double cost = 0;
  defect = 0;
  eq = 0;
  if (head) *head = 0;
  for (int k = 0; k < n_; ++k) {
    const NodeMerit& m = merit_[k];
    cost += m.cost;
    defect += m.defect;
    eq += m.eq;
    if (head && k < s_.head_nodes) *head += m.defect + m.eq;
  }
  cost += terminalCost(tr.x[n_] - plan_[n_].xr);
  return cost;
}

void SqpSolver::linearise(int k) {
  Stage& g = stages_[k];
  NodeMerit& m = merit_[k];
  const StateVector& x = traj_.x[k];
  const InputVector& u = traj_.u[k];
  StateMatrix A;
  InputMatrix B;
  StateVector xn;
  rk2Linearization(model_, x, u, s_.dt, xn, A, B);
  const StateVector defect = xn - traj_.x[k + 1];
  m.defect = defect.lpNorm<1>();
  StageModel lq;
  m.cost = stage(k, x, u, &lq, m.eq);

  // Projection, leg by leg (D is block-diagonal: a leg's rows involve only
  // its inputs u_l = [f_l, q̇_l]), with a rank-revealing QR of D_lᵀ = Q R Πᵀ:
  // the first r pivoted rows are independent, D_l,Π = R₁ᵀ Q₁ᵀ on them, and
  // δu_l = −Q₁ R₁⁻ᵀ (Πᵀ (C δx + e))₁..r + Q₂ ũ_l. Rows beyond the rank are dropped.
  g.Px_full.setZero();
  g.p0.setZero();
  MatX Pu = MatX::Zero(kNu, kNu);
  int free = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    constexpr int kLegInputs = 6;
    const int row0 = lq.leg_rows[leg], rows = lq.leg_rows[leg + 1] - row0;
    const int idx[kLegInputs] = {su::f + 3 * leg, su::f + 3 * leg + 1, su::f + 3 * leg + 2,
                                 su::qd + 3 * leg, su::qd + 3 * leg + 1, su::qd + 3 * leg + 2};
    using LegCols = Eigen::Matrix<double, kLegInputs, Dynamic, 0, kLegInputs, kLegInputs>;
    LegCols Dt(kLegInputs, rows);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < kLegInputs; ++j) Dt(j, i) = lq.D(row0 + i, idx[j]);
    Eigen::ColPivHouseholderQR<LegCols> qr(Dt);
    qr.setThreshold(1e-9);
    const int rank = static_cast<int>(qr.rank());
    const Eigen::Matrix<double, kLegInputs, kLegInputs> Qf = qr.householderQ();
    const Eigen::Matrix<double, Dynamic, Dynamic, 0, kLegInputs, kLegInputs> R1 =
        qr.matrixR().topLeftCorner(rank, rank).template triangularView<Eigen::Upper>();
    Eigen::Matrix<double, Dynamic, kNx, 0, kLegInputs, kNx> Cp(rank, kNx);
    Eigen::Matrix<double, Dynamic, 1, 0, kLegInputs, 1> ep(rank);
    for (int i = 0; i < rank; ++i) {
      const int row = row0 + qr.colsPermutation().indices()(i);
      Cp.row(i) = lq.C.row(row);
      ep(i) = lq.e(row);
    }
    // Dpinv = Q₁ R₁⁻ᵀ = (R₁⁻¹ Q₁ᵀ)ᵀ  (6 x r), so that D_l,Π,1..r Dpinv = R₁ᵀ Q₁ᵀ Q₁ R₁⁻ᵀ = I.
    const LegCols Dpinv = R1.template triangularView<Eigen::Upper>().solve(Qf.leftCols(rank).transpose()).transpose();
    const Eigen::Matrix<double, kLegInputs, kNx> Px = -Dpinv * Cp;
    const Eigen::Matrix<double, kLegInputs, 1> p0 = -Dpinv * ep;
    for (int j = 0; j < kLegInputs; ++j) {
      g.Px_full.row(idx[j]) = Px.row(j);
      g.p0(idx[j]) = p0(j);
      for (int c = rank; c < kLegInputs; ++c) Pu(idx[j], free + c - rank) = Qf(j, c);
    }
    free += kLegInputs - rank;
  }
  g.Pu = Pu.leftCols(free);

  g.A = A + B * g.Px_full;
  g.B = B * g.Pu;
  g.b = defect + B * g.p0;
  const InputVector Rp0r = lq.R * g.p0 + lq.r;
  g.Q = lq.Q + g.Px_full.transpose() * lq.R * g.Px_full;
  g.S = g.Pu.transpose() * lq.R * g.Px_full;
  g.R = g.Pu.transpose() * lq.R * g.Pu;
  g.q = lq.q + g.Px_full.transpose() * Rp0r;
  g.r = g.Pu.transpose() * Rp0r;
}

void SqpSolver::reject(SqpStatus& status, double merit0) {
  status.rejected = true;
  status.alpha = 0.0;
  double dk, ek, head_k;
  status.cost = evaluate(traj_, dk, ek, &head_k);
  status.defect = dk, status.eq_violation = ek, status.head_violation = head_k;
  status.merit = merit0;
}

SqpStatus SqpSolver::iterate(double t0, const StateVector& x_measured, const MpcCommand& cmd, const ContactSchedule& schedule,
                             const PerceivedTerrain* terrain, double perceptive_weight, bool cut_short) {
  if (!initialised_) initialise(t0, x_measured, schedule);
  else shift(t0);
  // The estimate's yaw lives in (−π, π]; the plan's is continuous. Unwrap the
  // measurement next to the plan so a turn past ±π is not a 2π step.
  StateVector x0 = x_measured;
  x0(sx::theta) += 2 * M_PI * std::round((traj_.x[0](sx::theta) - x0(sx::theta)) / (2 * M_PI));
  traj_.x[0] = x0;  // the initial condition holds exactly; δx_0 = 0
  terrain_ = terrain;
  w_ = terrain ? std::clamp(perceptive_weight, 0.0, 1.0) : 0.0;
  planNodes(t0, x0, cmd, schedule);

  std::vector<Stage>& st = stages_;
  // Each node's linear-quadratic model, node by node (independent: split over two threads).
  nodes_.run(n_, [&](int begin, int end) {
    for (int k = begin; k < end; ++k) linearise(k);
  });
  // The merit of the current iterate, from the same evaluations as the linearisation.
  double cost0 = 0, defect0 = 0, eq0 = 0;
  for (int k = 0; k < n_; ++k) {
    cost0 += merit_[k].cost;
    defect0 += merit_[k].defect;
    eq0 += merit_[k].eq;
  }
  cost0 += terminalCost(traj_.x[n_] - plan_[n_].xr);
  StateMatrix P = (s_.terminal_scale * wq_).asDiagonal();
  StateVector sv = s_.terminal_scale * wq_.cwiseProduct(traj_.x[n_] - plan_[n_].xr);

  // Riccati backward pass.
  SqpStatus status;
  for (int k = n_ - 1; k >= 0; --k) {
    Stage& g = st[k];
    const Eigen::Matrix<double, kNx, Dynamic, 0, kNx, kNu> PB = P * g.B;
    MatX H = g.R + g.B.transpose() * PB;
    const MatX G = g.S + PB.transpose() * g.A;
    const StateVector Pbs = P * g.b + sv;
    const VecX h = g.r + g.B.transpose() * Pbs;
    Eigen::LLT<MatX> llt(H);
    if (llt.info() != Eigen::Success) {
      H += 1e-6 * MatX::Identity(H.rows(), H.cols());
      llt.compute(H);
      if (llt.info() != Eigen::Success) status.qp_ok = false;
    }
    g.K = -llt.solve(G);
    g.kff = -llt.solve(h);
    const StateMatrix AtP = g.A.transpose() * P;
    P = g.Q + AtP * g.A + G.transpose() * g.K;
    P = 0.5 * (P + P.transpose()).eval();
    sv = g.q + g.A.transpose() * Pbs + G.transpose() * g.kff;
  }
  if (!status.qp_ok) return status;

  // Forward pass: the full step.
  std::vector<StateVector>& dx = dx_;
  std::vector<InputVector>& du = du_;
  dx[0].setZero();
  for (int k = 0; k < n_; ++k) {
    const Stage& g = st[k];
    const VecX dut = g.K * dx[k] + g.kff;
    du[k] = g.Px_full * dx[k] + g.Pu * dut + g.p0;
    dx[k + 1] = g.A * dx[k] + g.B * dut + g.b;
    status.step_norm = std::max(status.step_norm, du[k].lpNorm<Eigen::Infinity>());
  }

  // Backtracking line search on the ℓ1 merit function. Sufficient decrease is
  // measured on the infeasibility the step removes (the ℓ1 merit's directional
  // derivative has that term; near a feasible optimum any decrease is accepted
  // rather than a relative one that cannot happen). No trial down to α's floor
  // lowering the merit: the step is rejected and the current iterate kept.
  const double merit0 = cost0 + s_.merit_penalty * (defect0 + eq0);
  Trajectory& trial = trial_;
  trial = traj_;
  double alpha = 1.0;
  for (;; alpha *= 0.5, ++status.line_search_steps) {
    if (cut_short) {
      reject(status, merit0);
      break;
    }
    for (int k = 0; k <= n_; ++k) trial.x[k] = traj_.x[k] + alpha * dx[k];
    for (int k = 0; k < n_; ++k) trial.u[k] = traj_.u[k] + alpha * du[k];
    double dt, et, head;
    const double ct = evaluate(trial, dt, et, &head);
    const double merit = ct + s_.merit_penalty * (dt + et);
    if (merit <= merit0 - s_.armijo * alpha * s_.merit_penalty * (defect0 + eq0)) {
      status.cost = ct, status.defect = dt, status.eq_violation = et, status.merit = merit, status.head_violation = head;
      status.alpha = alpha;
      traj_ = trial;
      break;
    }
    if (alpha <= s_.alpha_min) {
      reject(status, merit0);
      break;
    }
  }
  status.converged = status.qp_ok && !status.rejected && status.alpha > s_.alpha_min &&
                     status.head_violation < s_.converged_violation * s_.head_nodes;
  return status;
}

}  // namespace terrace
