#include "engine/wbc/whole_body_controller.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "engine/robot/kinematics.hpp"

namespace terrace {

const char* toString(WbcStatus s) {
  switch (s) {
    case WbcStatus::Ok: return "Ok";
    case WbcStatus::Fallback: return "Fallback";
  }
  return "Unknown";
}

namespace {

bool finite(const RobotState& s) {
  return s.position.allFinite() && s.orientation.coeffs().allFinite() && s.q.allFinite() && s.v.allFinite() &&
         s.orientation.coeffs().squaredNorm() > 0.0;
}

}  // namespace

Eigen::Vector3d baseLinearAccelerationWorld(const RobotState& s, const GenVector& vdot) {
  const Eigen::Matrix3d R = s.orientation.normalized().toRotationMatrix();
  const Eigen::Vector3d vB = s.v.head<3>(), wB = s.v.segment<3>(3);
  return R * (vdot.head<3>() + wB.cross(vB));
}

Eigen::Vector3d baseAngularAccelerationWorld(const RobotState& s, const GenVector& vdot) {
  return s.orientation.normalized().toRotationMatrix() * vdot.segment<3>(3);
}

Eigen::Vector3d orientationError(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  Eigen::Quaterniond e = a.normalized() * b.normalized().conjugate();
  if (e.w() < 0.0) e.coeffs() = -e.coeffs();  // shortest rotation
  const Eigen::Vector3d u = e.vec();
  const double s = u.norm();
  if (s < 1e-12) return 2.0 * u;  // first order: angle ≈ 2 s, exact to O(s³)
  return (2.0 * std::atan2(s, e.w()) / s) * u;
}

std::array<Eigen::Vector3d, kNumLegs> staticContactForces(const RigidBodyDynamics& dyn, const RobotState& s,
                                                          const std::array<bool, kNumLegs>& contact,
                                                          const Eigen::Vector3d& g_world) {
  std::array<Eigen::Vector3d, kNumLegs> f;
  for (auto& x : f) x.setZero();
  const double gn = g_world.norm();
  if (!(gn > 0.0)) return f;
  const Eigen::Vector3d n = -g_world / gn;  // support direction
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  const Eigen::Vector3d c = dyn.centerOfMassWorld(s);
  // Σ f = m|g| exactly (Lagrange multiplier), moment about the COM along e1, e2
  // in least squares, plus a relative 1e-10 ridge so the minimum-norm solution
  // is picked (and a stance that cannot balance the moment stays solvable). A
  // foot that would have to pull is dropped and the rest re-solved (at most
  // kNumLegs passes). Fixed-size KKT system, no allocation.
  Eigen::Matrix<double, 2, kNumLegs> Mo = Eigen::Matrix<double, 2, kNumLegs>::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contact[leg]) continue;
    const Eigen::Vector3d m = (dyn.footPositionWorld(s, leg) - c).cross(n);
    Mo(0, leg) = e1.dot(m);
    Mo(1, leg) = e2.dot(m);
  }
  const double weight = dyn.totalMass() * gn;
  std::array<bool, kNumLegs> use = contact;
  Eigen::Matrix<double, kNumLegs, 1> fz = Eigen::Matrix<double, kNumLegs, 1>::Zero();
  for (int pass = 0; pass < kNumLegs; ++pass) {
    int ns = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) ns += use[leg];
    if (ns == 0) return f;
    Eigen::Matrix<double, kNumLegs + 1, kNumLegs + 1> K = Eigen::Matrix<double, kNumLegs + 1, kNumLegs + 1>::Zero();
    Eigen::Matrix<double, kNumLegs + 1, 1> rhs = Eigen::Matrix<double, kNumLegs + 1, 1>::Zero();
    const Eigen::Matrix<double, kNumLegs, kNumLegs> MtM = Mo.transpose() * Mo;
    const double ridge = 1e-10 * (MtM.trace() + 1e-6);
    for (int i = 0; i < kNumLegs; ++i) {
      if (!use[i]) {
        K(i, i) = 1.0;  // f_i = 0
        continue;
      }
      for (int j = 0; j < kNumLegs; ++j)
        if (use[j]) K(i, j) = MtM(i, j);
      K(i, i) += ridge;
      K(i, kNumLegs) = 1.0;
      K(kNumLegs, i) = 1.0;
    }
    rhs[kNumLegs] = weight;
    const Eigen::Matrix<double, kNumLegs + 1, 1> sol = K.fullPivLu().solve(rhs);
    fz = sol.head<kNumLegs>();
    int worst = -1;
    for (int leg = 0; leg < kNumLegs; ++leg)
      if (use[leg] && fz[leg] < 0.0 && (worst < 0 || fz[leg] < fz[worst])) worst = leg;
    if (worst < 0) break;
    use[worst] = false;
    fz[worst] = 0.0;
  }
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (use[leg]) f[leg] = std::max(fz[leg], 0.0) * n;
  return f;
}

WholeBodyController::WholeBodyController(const RobotModel& model, const WbcConfig& config)
    : model_(model), config_(config), dyn_(model) {
  for (int i = 0; i < kNumJoints; ++i)
    tau_max_[i] = config_.torque_limit ? (*config_.torque_limit)[i] : model_.actuated(i).effort;
  for (int ns = 0; ns <= kNumLegs; ++ns) {
    Slot& sl = slots_[ns];
    const int n = kNv + 3 * ns, me = 6 + 3 * ns, mi = 5 * ns + 2 * kNumJoints + (config_.max_normal_force > 0 ? ns : 0);
    sl.problem.H.setZero(n, n);
    sl.problem.g.setZero(n);
    sl.problem.A_eq.setZero(me, n);
    sl.problem.b_eq.setZero(me);
    sl.problem.A_in.setZero(mi, n);
    sl.problem.b_in.setZero(mi);
    sl.result.x.setZero(n);
    sl.result.y_eq.setZero(me);
    sl.result.y_in.setZero(mi);
    sl.result.active_set.reserve(static_cast<std::size_t>(n + mi));
  }
  // Warm-up: one solve per stance count at the nominal stance sizes every
  // workspace of the solvers, so compute() never allocates afterwards.
  RobotState s;
  s.q = standingJoints(model_, 0.48);
  s.position = Eigen::Vector3d(0.0, 0.0, 0.48);
  WbcReference ref;
  ref.base_position = s.position;
  ref.joint_position = s.q;
  for (int ns = 0; ns <= kNumLegs; ++ns) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      ref.contact[leg] = leg < ns;
      ref.foot_position[leg] = dyn_.footPositionWorld(s, leg);
    }
    ref.contact_force = staticContactForces(dyn_, s, ref.contact, config_.gravity);
    (void)compute(s, ref);
  }
}

void WholeBodyController::fallback(const RobotState& measured, const WbcReference& ref, WbcOutput& out) const {
  out.status = WbcStatus::Fallback;
  out.vdot.setZero();
  for (auto& f : out.force) f.setZero();
  out.torque.setZero();
  // Pose: the measurement if finite, else the reference's, else none (zero torques).
  RobotState s = measured;
  if (!finite(s)) {
    s.position = ref.base_position;
    s.orientation = ref.base_orientation;
    s.q = ref.joint_position;
    s.v.setZero();
    if (!finite(s)) return;
  }
  s.v.setZero();
  s.orientation.normalize();
  const auto f = staticContactForces(dyn_, s, ref.contact, config_.gravity);
  // τ = (h(q, 0) − Σ J_iᵀ f_i)_joints: at rest this equals staticTorques with
  // the feet pushing −f_i (kinematics.hpp), but allocates nothing.
  GenVector h;
  dyn_.nonlinearEffects(s, config_.gravity, h);
  JointVector tau = h.tail<kNumJoints>();
  Eigen::Matrix<double, 3, kNv> J;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!ref.contact[leg]) continue;
    dyn_.footJacobianWorld(s, leg, J);
    tau.noalias() -= J.rightCols<kNumJoints>().transpose() * f[leg];
  }
  if (!tau.allFinite()) return;
  out.torque = tau.cwiseMax(-tau_max_).cwiseMin(tau_max_);
  out.force = f;
}

WbcOutput WholeBodyController::compute(const RobotState& measured, const WbcReference& ref) {
  WbcOutput out;
  if (!finite(measured)) {  // the model terms would be NaN: no QP (reported as InvalidInput)
    out.qp_status = QpStatus::InvalidInput;
    fallback(measured, ref, out);
    return out;
  }
  int legs[kNumLegs];
  int ns = 0;
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (ref.contact[leg]) legs[ns++] = leg;
  Slot& sl = slots_[ns];
  QpProblem& p = sl.problem;
  const int n = kNv + 3 * ns;

  // ---- model terms at the measured state ----------------------------------
  const Eigen::Quaterniond quat = measured.orientation.normalized();
  const Eigen::Matrix3d R = quat.toRotationMatrix();
  const Eigen::Vector3d vB = measured.v.head<3>(), wB = measured.v.segment<3>(3);
  const Eigen::Vector3d v_world = R * vB, w_world = R * wB;
  dyn_.massMatrix(measured, M_);
  dyn_.nonlinearEffects(measured, config_.gravity, h_);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    dyn_.footJacobianWorld(measured, leg, J_[leg]);
    drift_[leg] = dyn_.footDriftWorld(measured, leg);
  }

  p.H.setZero();
  p.g.setZero();
  p.A_eq.setZero();
  p.b_eq.setZero();
  p.A_in.setZero();
  p.b_in.setZero();

  // ---- objective: ½ zᵀ H z + gᵀ z = Σ w ‖J z + d − a‖² / 2 (+ const) ---------
  // Base linear: J = [R 0 0], d = R (ω_B × v_B). JᵀJ = I, Jᵀ(d − a) = ω_B × v_B − Rᵀ a.
  {
    const Eigen::Vector3d a = ref.base_acceleration +
                              config_.kp_base_linear.cwiseProduct(ref.base_position - measured.position) +
                              config_.kd_base_linear.cwiseProduct(ref.base_velocity - v_world);
    const double w = config_.w_base_linear;
    p.H.block<3, 3>(0, 0).diagonal().array() += w;
    p.g.segment<3>(0) += w * (wB.cross(vB) - R.transpose() * a);
  }
  // Base angular: J = [0 R 0], d = 0.
  {
    const Eigen::Vector3d a = ref.base_angular_acceleration +
                              config_.kp_base_angular.cwiseProduct(orientationError(ref.base_orientation, quat)) +
                              config_.kd_base_angular.cwiseProduct(ref.base_angular_velocity - w_world);
    const double w = config_.w_base_angular;
    p.H.block<3, 3>(3, 3).diagonal().array() += w;
    p.g.segment<3>(3) -= w * (R.transpose() * a);
  }
  // Swing feet.
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (ref.contact[leg]) continue;
    const Eigen::Matrix<double, 3, kNv>& J = J_[leg];
    const Eigen::Vector3d pos = dyn_.footPositionWorld(measured, leg);
    const Eigen::Vector3d vel = J * measured.v;
    const Eigen::Vector3d a = ref.foot_acceleration[leg] + config_.kp_swing * (ref.foot_position[leg] - pos) +
                              config_.kd_swing * (ref.foot_velocity[leg] - vel);
    const double w = config_.w_swing_foot;
    p.H.topLeftCorner<kNv, kNv>().noalias() += w * (J.transpose() * J);
    p.g.head<kNv>().noalias() += w * (J.transpose() * (drift_[leg] - a));
  }
  // Joint posture: J = [0 0 I], d = 0.
  {
    const JointVector a = config_.kp_posture * (ref.joint_position - measured.q) +
                          config_.kd_posture * (ref.joint_velocity - measured.v.tail<kNumJoints>());
    const double w = config_.w_posture;
    p.H.block<kNumJoints, kNumJoints>(6, 6).diagonal().array() += w;
    p.g.segment<kNumJoints>(6) -= w * a;
  }
  // Forces towards the MPC's, and ε on everything.
  for (int k = 0; k < ns; ++k) {
    const int c = kNv + 3 * k;
    p.H.block<3, 3>(c, c).diagonal().array() += config_.w_force;
    p.g.segment<3>(c) -= config_.w_force * ref.contact_force[legs[k]];
  }
  p.H.diagonal().array() += config_.epsilon;
  // Exact symmetry (the solver checks it).
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i) {
      const double s = 0.5 * (p.H(i, j) + p.H(j, i));
      p.H(i, j) = s;
      p.H(j, i) = s;
    }

  // ---- equalities ---------------------------------------------------------
  // Floating base: M_b v̇ − Σ J_i,bᵀ λ_i = −h_b.
  p.A_eq.block<6, kNv>(0, 0) = M_.topRows<6>();
  p.b_eq.head<6>() = -h_.head<6>();
  for (int k = 0; k < ns; ++k) {
    const int c = kNv + 3 * k;
    p.A_eq.block<6, 3>(0, c) = -J_[legs[k]].leftCols<6>().transpose();
    // Stance: J_i v̇ = −J̇_i v.
    p.A_eq.block<3, kNv>(6 + 3 * k, 0) = J_[legs[k]];
    p.b_eq.segment<3>(6 + 3 * k) = -drift_[legs[k]];
  }

  // ---- inequalities -------------------------------------------------------
  // The inner pyramid of the cone |λ_t| ≤ μ λ·n about the contact normal n:
  // |λ·t_i| ≤ (μ/√2) λ·n on two orthogonal tangents (so |λ_t| ≤ μ λ·n holds
  // at the pyramid's corners too), and λ·n ≥ f_min.
  const double mu = config_.friction * ref.friction_scale / std::sqrt(2.0);
  for (int k = 0; k < ns; ++k) {
    const int c = kNv + 3 * k, r = 5 * k;
    const Eigen::Vector3d& nrm = ref.contact_normal[legs[k]];
    const Eigen::Vector3d t1 = (Eigen::Vector3d::UnitX() - nrm.x() * nrm).normalized(), t2 = nrm.cross(t1);
    p.A_in.block<1, 3>(r + 0, c) = (mu * nrm - t1).transpose();
    p.A_in.block<1, 3>(r + 1, c) = (mu * nrm + t1).transpose();
    p.A_in.block<1, 3>(r + 2, c) = (mu * nrm - t2).transpose();
    p.A_in.block<1, 3>(r + 3, c) = (mu * nrm + t2).transpose();
    p.A_in.block<1, 3>(r + 4, c) = nrm.transpose();
    p.b_in[r + 4] = config_.min_normal_force;
  }
  // τ(z) = T z + h_j with T = [M_j, −J_jᵀ]:  T z ≥ −τ_max − h_j  and  −T z ≥ h_j − τ_max.
  {
    const int r0 = 5 * ns, r1 = 5 * ns + kNumJoints;
    p.A_in.block<kNumJoints, kNv>(r0, 0) = M_.bottomRows<kNumJoints>();
    for (int k = 0; k < ns; ++k)
      p.A_in.block<kNumJoints, 3>(r0, kNv + 3 * k) = -J_[legs[k]].rightCols<kNumJoints>().transpose();
    p.A_in.block(r1, 0, kNumJoints, n) = -p.A_in.block(r0, 0, kNumJoints, n);
    p.b_in.segment<kNumJoints>(r0) = -tau_max_ - h_.tail<kNumJoints>();
    p.b_in.segment<kNumJoints>(r1) = h_.tail<kNumJoints>() - tau_max_;
  }
  // The contact-force limit, last (rows after the others: while none binds, the solve is the same bit for bit).
  if (config_.max_normal_force > 0)
    for (int k = 0; k < ns; ++k) {
      const int r = 5 * ns + 2 * kNumJoints + k;
      p.A_in.block<1, 3>(r, kNv + 3 * k) = -ref.contact_normal[legs[k]].transpose();
      p.b_in[r] = -config_.max_normal_force;
    }

  // ---- solve ----------------------------------------------------------------
  last_slot_ = ns;
  sl.solver.solve(p, sl.result, config_.qp);
  out.qp_status = sl.result.status;
  out.qp_iterations = sl.result.iterations;
  if (sl.result.status != QpStatus::Optimal || !sl.result.x.allFinite()) {
    fallback(measured, ref, out);
    return out;
  }
  const auto& z = sl.result.x;
  out.vdot = z.head<kNv>();
  JointVector tau = M_.bottomRows<kNumJoints>() * out.vdot + h_.tail<kNumJoints>();
  for (int k = 0; k < ns; ++k) {
    const Eigen::Vector3d f = z.segment<3>(kNv + 3 * k);
    out.force[legs[k]] = f;
    if (config_.max_normal_force > 0 && ref.contact_normal[legs[k]].dot(f) >= config_.max_normal_force * (1 - 1e-6))
      out.force_limited |= 1u << legs[k];
    tau.noalias() -= J_[legs[k]].rightCols<kNumJoints>().transpose() * f;
  }
  // The QP satisfies the limits to its relative feasibility tolerance; clip
  // that round-off so the drives never see more than τ_max.
  out.torque = tau.cwiseMax(-tau_max_).cwiseMin(tau_max_);
  out.status = WbcStatus::Ok;
  return out;
}

}  // namespace terrace
