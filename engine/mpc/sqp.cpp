#include "engine/mpc/sqp.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "engine/core/archive.hpp"

namespace terrace {
namespace {

using Eigen::Dynamic;
using MatX = Eigen::Matrix<double, Dynamic, Dynamic, 0, kNu, kNu>;  // ≤ 24 x 24, no heap
using VecX = Eigen::Matrix<double, Dynamic, 1, 0, kNu, 1>;

// OCS2's relaxed log barrier for h ≥ 0 and its first two derivatives.
struct Barrier {
  double value, d1, d2;
};
Barrier relaxedLog(double h, double mu, double delta) {
  if (h > delta) return {-mu * std::log(h), -mu / h, mu / (h * h)};
  const double z = (h - 2 * delta) / delta;
  return {mu * (-std::log(delta) + 0.5 * z * z - 0.5), mu * z / delta, mu / (delta * delta)};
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
  dx_.resize(n_ + 1);
  du_.resize(n_);
}

SqpSolver::~SqpSolver() = default;

double SqpSolver::jointLimitBarriers(const StateVector& x, const InputVector& u, StateVector* q, StateMatrix* Q, InputVector* r,
                                     Eigen::Matrix<double, kNu, kNu>* R) const {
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
    if (q) {
      (*q)(sx::q + i) += s_.dt * (lo.d1 - hi.d1);
      (*Q)(sx::q + i, sx::q + i) += s_.dt * (lo.d2 + hi.d2);
      (*r)(su::qd + i) += s_.dt * (vlo.d1 - vhi.d1);
      (*R)(su::qd + i, su::qd + i) += s_.dt * (vlo.d2 + vhi.d2);
    }
  }
  return s_.dt * value;
}

bool SqpSolver::footholdTarget(double t0, double tau, const StateVector& x0, const MpcCommand& cmd, const Gait& gait, int leg,
                               Eigen::Vector2d& target) const {
  const double t = t0 + tau;
  const double sp = gait.swingProgress(leg, t);
  if (sp < 0 || !gait.inContact(leg, t + s_.dt)) return false;  // not the swing's last node
  StateVector xr;
  InputVector ur;
  reference(t0, tau, x0, cmd, gait, xr, ur);
  const double yaw = xr(sx::theta), c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector3d hip = nominal_foot_[leg];
  const double stance = (1.0 - (gait.touch_down[leg] - gait.lift_off[leg])) * gait.cycle;
  const Eigen::Vector2d v_ref = xr.segment<2>(sx::v), v = x0.segment<2>(sx::v);
  target = xr.segment<2>(sx::p) + Eigen::Vector2d(c * hip.x() - s * hip.y(), s * hip.x() + c * hip.y()) + 0.5 * stance * v_ref +
           s_.k_capture * std::sqrt(cmd.height / model_.gravity) * (v - v_ref);
  return true;
}

void SqpSolver::reference(double t0, double tau, const StateVector& x0, const MpcCommand& cmd, const Gait& gait,
                          StateVector& xr, InputVector& ur) const {
  const double yaw0 = x0(sx::theta);
  const double yaw = yaw0 + cmd.yaw_rate * tau;
  xr.setZero();
  ur.setZero();
  const double c = std::cos(yaw), s = std::sin(yaw);
  xr.segment<3>(sx::v) << c * cmd.vx - s * cmd.vy, s * cmd.vx + c * cmd.vy, 0.0;
  xr(sx::w + 2) = cmd.yaw_rate;
  // Position: the commanded twist integrated from the measured position.
  double px = x0(sx::p), py = x0(sx::p + 1);
  if (std::fabs(cmd.yaw_rate) > 1e-9) {
    const double a = (std::sin(yaw) - std::sin(yaw0)) / cmd.yaw_rate, b = (std::cos(yaw0) - std::cos(yaw)) / cmd.yaw_rate;
    px += a * cmd.vx - b * cmd.vy;
    py += b * cmd.vx + a * cmd.vy;
  } else {
    px += tau * (c * cmd.vx - s * cmd.vy);
    py += tau * (s * cmd.vx + c * cmd.vy);
  }
  xr.segment<3>(sx::p) << px, py, cmd.height + model_.com.z();
  xr(sx::theta) = yaw;
  xr.segment<12>(sx::q) = q_nominal_;
  int stance = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) stance += gait.inContact(leg, t0 + tau);
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (stance > 0 && gait.inContact(leg, t0 + tau)) ur(su::f + 3 * leg + 2) = model_.mass * model_.gravity / stance;
}

void SqpSolver::initialise(double t0, const StateVector& x, const Gait& gait) {
  traj_.t0 = t0;
  traj_.x.assign(n_ + 1, x);
  traj_.u.assign(n_, InputVector::Zero());
  StateVector xr;
  InputVector ur;
  for (int k = 0; k < n_; ++k) {
    reference(t0, k * s_.dt, x, MpcCommand{}, gait, xr, ur);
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

double SqpSolver::trackingCost(const StateVector& dx, const InputVector& du) const {
  return 0.5 * s_.dt * (wq_.cwiseProduct(dx.cwiseAbs2()).sum() + wr_.cwiseProduct(du.cwiseAbs2()).sum());
}

double SqpSolver::terminalCost(const StateVector& dx) const {
  return 0.5 * s_.terminal_scale * wq_.cwiseProduct(dx.cwiseAbs2()).sum();
}

double SqpSolver::evaluate(const Trajectory& tr, const StateVector& x0, const MpcCommand& cmd, const Gait& gait, double& defect,
                           double& eq) const {
  double cost = 0;
  defect = 0;
  eq = 0;
  StateVector xr, xn;
  InputVector ur;
  for (int k = 0; k < n_; ++k) {
    const double tau = k * s_.dt, t = tr.t0 + tau;
    reference(tr.t0, tau, x0, cmd, gait, xr, ur);
    cost += trackingCost(tr.x[k] - xr, tr.u[k] - ur);
    cost += jointLimitBarriers(tr.x[k], tr.u[k], nullptr, nullptr, nullptr, nullptr);
    rk2Step(model_, tr.x[k], tr.u[k], s_.dt, xn);
    defect += (xn - tr.x[k + 1]).lpNorm<1>();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Eigen::Vector3d f = tr.u[k].segment<3>(su::f + 3 * leg);
      if (gait.inContact(leg, t)) {
        eq += footVelocityWorld(model_, tr.x[k], tr.u[k], leg).lpNorm<1>();
        const double h = s_.friction * f.z() - std::sqrt(f.x() * f.x() + f.y() * f.y() + s_.cone_eps * s_.cone_eps);
        cost += s_.dt * relaxedLog(h, s_.barrier_mu, s_.barrier_delta).value;
      } else {
        const double sp = gait.swingProgress(leg, t);
        Eigen::Vector2d target;
        if (footholdTarget(tr.t0, tau, x0, cmd, gait, leg, target))
          cost += 0.5 * s_.w_foothold * (footPositionWorld(model_, tr.x[k], leg).head<2>() - target).squaredNorm();
        eq += f.lpNorm<1>();
        eq += std::fabs(footVelocityWorld(model_, tr.x[k], tr.u[k], leg).z() - s_.swing.zdot(sp, gait.swingDuration(leg)));
      }
    }
  }
  reference(tr.t0, n_ * s_.dt, x0, cmd, gait, xr, ur);
  cost += terminalCost(tr.x[n_] - xr);
  return cost;
}

SqpStatus SqpSolver::iterate(double t0, const StateVector& x_measured, const MpcCommand& cmd, const Gait& gait) {
  if (!initialised_) initialise(t0, x_measured, gait);
  else shift(t0);
  // The estimate's yaw lives in (−π, π]; the plan's is continuous. Unwrap the
  // measurement next to the plan so a turn past ±π is not a 2π step.
  StateVector x0 = x_measured;
  x0(sx::theta) += 2 * M_PI * std::round((traj_.x[0](sx::theta) - x0(sx::theta)) / (2 * M_PI));
  traj_.x[0] = x0;  // the initial condition holds exactly; δx_0 = 0

  const StateVector& wq = wq_;
  const InputVector& wr = wr_;
  std::vector<Stage>& st = stages_;
  StateVector xr, xn;
  InputVector ur;
  // The merit of the current iterate, from the same evaluations as the linearisation.
  double cost0 = 0, defect0 = 0, eq0 = 0;
  for (int k = 0; k < n_; ++k) {
    Stage& g = st[k];
    const double tau = k * s_.dt, t = t0 + tau;
    const StateVector& x = traj_.x[k];
    const InputVector& u = traj_.u[k];
    StateMatrix A;
    InputMatrix B;
    rk2Linearization(model_, x, u, s_.dt, xn, A, B);
    const StateVector defect = xn - traj_.x[k + 1];
    defect0 += defect.lpNorm<1>();
    reference(t0, tau, x0, cmd, gait, xr, ur);
    cost0 += trackingCost(x - xr, u - ur);

    // Quadratic cost model (Gauss–Newton), per unit time × dt.
    StateMatrix Q = (s_.dt * wq).asDiagonal();
    StateVector q = s_.dt * wq.cwiseProduct(x - xr);
    Eigen::Matrix<double, kNu, kNu> R = (s_.dt * wr).asDiagonal();
    InputVector r = s_.dt * wr.cwiseProduct(u - ur);
    cost0 += jointLimitBarriers(x, u, &q, &Q, &r, &R);

    // Equalities C δx + D δu + e = 0 and the friction barrier, leg by leg.
    Eigen::Matrix<double, 16, kNx> C = Eigen::Matrix<double, 16, kNx>::Zero();
    Eigen::Matrix<double, 16, kNu> D = Eigen::Matrix<double, 16, kNu>::Zero();
    Eigen::Matrix<double, 16, 1> e = Eigen::Matrix<double, 16, 1>::Zero();
    int m = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      Eigen::Matrix<double, 3, kNx> Cl;
      Eigen::Matrix<double, 3, kNu> Dl;
      const Eigen::Vector3d v = footVelocityWorld(model_, x, u, leg, &Cl, &Dl);
      const Eigen::Vector3d f = u.segment<3>(su::f + 3 * leg);
      if (gait.inContact(leg, t)) {
        C.middleRows<3>(m) = Cl;
        D.middleRows<3>(m) = Dl;
        e.segment<3>(m) = v;
        eq0 += v.lpNorm<1>();
        m += 3;
        const double n = std::sqrt(f.x() * f.x() + f.y() * f.y() + s_.cone_eps * s_.cone_eps);
        const double h = s_.friction * f.z() - n;
        const Eigen::Vector3d dh(-f.x() / n, -f.y() / n, s_.friction);
        const Barrier bar = relaxedLog(h, s_.barrier_mu, s_.barrier_delta);
        cost0 += s_.dt * bar.value;
        r.segment<3>(su::f + 3 * leg) += s_.dt * bar.d1 * dh;
        R.block<3, 3>(su::f + 3 * leg, su::f + 3 * leg) += s_.dt * bar.d2 * dh * dh.transpose();
      } else {
        for (int i = 0; i < 3; ++i) D(m + i, su::f + 3 * leg + i) = 1.0;
        e.segment<3>(m) = f;
        m += 3;
        Eigen::Vector2d target;
        if (footholdTarget(t0, tau, x0, cmd, gait, leg, target)) {
          Eigen::Matrix<double, 3, kNx> Jp;
          const Eigen::Vector2d res = footPositionWorld(model_, x, leg, &Jp).head<2>() - target;
          Q += s_.w_foothold * Jp.topRows<2>().transpose() * Jp.topRows<2>();
          q += s_.w_foothold * Jp.topRows<2>().transpose() * res;
          cost0 += 0.5 * s_.w_foothold * res.squaredNorm();
        }
        const double sp = gait.swingProgress(leg, t);
        C.row(m) = Cl.row(2);
        D.row(m) = Dl.row(2);
        e(m) = v.z() - s_.swing.zdot(sp, gait.swingDuration(leg));
        eq0 += f.lpNorm<1>() + std::fabs(e(m));
        ++m;
      }
    }
    // Projection: D = [R_qr 0] Qᵀ over Dᵀ's QR; δu = −Q1 R⁻ᵀ (C δx + e) + Q2 ũ.
    const Eigen::Matrix<double, kNu, Dynamic, 0, kNu, 16> Dt = D.topRows(m).transpose();
    Eigen::HouseholderQR<Eigen::Matrix<double, kNu, Dynamic, 0, kNu, 16>> qr(Dt);
    const Eigen::Matrix<double, kNu, kNu> Qf = qr.householderQ();
    const auto Rqr = qr.matrixQR().topRows(m).template triangularView<Eigen::Upper>();
    const Eigen::Matrix<double, kNu, Dynamic, 0, kNu, 16> Q1 = Qf.leftCols(m);
    // Dpinv = Q1 R⁻ᵀ  (24 x m)
    Eigen::Matrix<double, Dynamic, kNu, 0, 16, kNu> RtInvQ1t = Rqr.transpose().solve(Q1.transpose());
    const Eigen::Matrix<double, kNu, Dynamic, 0, kNu, 16> Dpinv = RtInvQ1t.transpose();
    g.Px_full = -Dpinv * C.topRows(m);
    g.p0 = -Dpinv * e.head(m);
    g.Pu = Qf.rightCols(kNu - m);

    g.A = A + B * g.Px_full;
    g.B = B * g.Pu;
    g.b = defect + B * g.p0;
    const InputVector Rp0r = R * g.p0 + r;
    g.Q = Q + g.Px_full.transpose() * R * g.Px_full;
    g.S = g.Pu.transpose() * R * g.Px_full;
    g.R = g.Pu.transpose() * R * g.Pu;
    g.q = q + g.Px_full.transpose() * Rp0r;
    g.r = g.Pu.transpose() * Rp0r;
  }
  reference(t0, n_ * s_.dt, x0, cmd, gait, xr, ur);
  cost0 += terminalCost(traj_.x[n_] - xr);
  StateMatrix P = (s_.terminal_scale * wq).asDiagonal();
  StateVector sv = s_.terminal_scale * wq.cwiseProduct(traj_.x[n_] - xr);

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

  // Backtracking line search on the ℓ1 merit function.
  const double merit0 = cost0 + s_.merit_penalty * (defect0 + eq0);
  Trajectory& trial = trial_;
  trial = traj_;
  double alpha = 1.0;
  for (;; alpha *= 0.5, ++status.line_search_steps) {
    for (int k = 0; k <= n_; ++k) trial.x[k] = traj_.x[k] + alpha * dx[k];
    for (int k = 0; k < n_; ++k) trial.u[k] = traj_.u[k] + alpha * du[k];
    double dt, et;
    const double ct = evaluate(trial, x0, cmd, gait, dt, et);
    const double merit = ct + s_.merit_penalty * (dt + et);
    // Sufficient decrease measured on the infeasibility the step removes (the
    // ℓ1 merit's directional derivative has that term; near a feasible optimum
    // any decrease is accepted rather than a relative one that cannot happen).
    if (merit <= merit0 - s_.armijo * alpha * s_.merit_penalty * (defect0 + eq0) || alpha <= s_.alpha_min) {
      status.cost = ct, status.defect = dt, status.eq_violation = et, status.merit = merit;
      break;
    }
  }
  status.alpha = alpha;
  traj_ = trial;
  status.converged = status.qp_ok && alpha >= s_.converged_alpha && status.defect < s_.converged_violation * n_ &&
                     status.eq_violation < s_.converged_violation * n_;
  return status;
}

void SqpSolver::save(ArchiveWriter& out) const {
  out.tag("sqp");
  out.boolean(initialised_);
  out.f64(traj_.t0);
  out.u64(traj_.x.size());
  for (const auto& x : traj_.x) out.f64s(x.data(), kNx);
  out.u64(traj_.u.size());
  for (const auto& u : traj_.u) out.f64s(u.data(), kNu);
}

void SqpSolver::load(ArchiveReader& in) {
  in.tag("sqp");
  initialised_ = in.boolean();
  traj_.t0 = in.f64();
  const std::uint64_t nx = in.u64();
  if (nx > 100000) throw ArchiveError("snapshot: bad MPC trajectory length");
  traj_.x.assign(nx, StateVector::Zero());
  for (auto& x : traj_.x) in.f64s(x.data(), kNx);
  const std::uint64_t nu = in.u64();
  if (nu > 100000) throw ArchiveError("snapshot: bad MPC trajectory length");
  traj_.u.assign(nu, InputVector::Zero());
  for (auto& u : traj_.u) in.f64s(u.data(), kNu);
}

}  // namespace terrace
