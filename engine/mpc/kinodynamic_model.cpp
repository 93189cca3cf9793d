#include "engine/mpc/kinodynamic_model.hpp"

#include <Eigen/LU>

#include "engine/dynamics/rigid_body.hpp"

namespace terrace {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

// The base-frame axes of the ZYX Euler angles: ∂R/∂θ_k = R [a_k]×, with
// a_yaw = Rᵀ e_z, a_pitch = R_xᵀ e_y, a_roll = e_x.
std::array<Eigen::Vector3d, 3> eulerAxes(const Eigen::Matrix3d& R, double roll) {
  return {R.row(2).transpose(), Eigen::Vector3d(0, std::cos(roll), -std::sin(roll)), Eigen::Vector3d::UnitX()};
}

// Leg terms relative to the COM.
LegKinematics legTerms(const ModelParams& m, int leg, const double* q, const double* qd, bool velocity_derivative = true) {
  LegKinematics t = legKinematics(m.legs[leg], q, qd, velocity_derivative);
  t.p -= m.com;
  return t;
}

// ẋ from the feet relative to the COM (base frame), shared by flowMap and its
// linearisation: v̇ = Σ f / m + g, ω̇_B = I⁻¹ (Σ r_i × (Rᵀ f_i) − ω × I ω),
// ṗ = v, θ̇ = E(θ)⁻¹ ω, q̇ = u_q.
void flow(const ModelParams& m, const Eigen::Matrix3d& I_inv, const Eigen::Matrix3d& R, const StateVector& x,
          const InputVector& u, const std::array<Eigen::Vector3d, kNumLegs>& r, StateVector& xdot) {
  const Eigen::Vector3d w = x.segment<3>(sx::w);
  Eigen::Vector3d torque = -w.cross(m.inertia * w);
  for (int leg = 0; leg < kNumLegs; ++leg) torque += r[leg].cross(R.transpose() * u.segment<3>(su::f + 3 * leg));
  const double pitch = x(sx::theta + 1), roll = x(sx::theta + 2);
  const double cp = std::cos(pitch), sp = std::sin(pitch), cr = std::cos(roll), sr = std::sin(roll);
  const double s = sr * w(1) + cr * w(2);
  Eigen::Vector3d ftot = Eigen::Vector3d::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) ftot += u.segment<3>(su::f + 3 * leg);
  xdot.segment<3>(sx::v) = ftot / m.mass + Eigen::Vector3d(0, 0, -m.gravity);
  xdot.segment<3>(sx::w) = I_inv * torque;
  xdot.segment<3>(sx::p) = x.segment<3>(sx::v);
  xdot.segment<3>(sx::theta) << s / cp, cr * w(1) - sr * w(2), w(0) + sp / cp * s;
  xdot.segment<12>(sx::q) = u.segment<12>(su::qd);
}

}  // namespace

Eigen::Matrix3d rotationZyx(const Eigen::Vector3d& t) {
  const double cy = std::cos(t(0)), sy = std::sin(t(0)), cp = std::cos(t(1)), sp = std::sin(t(1)), cr = std::cos(t(2)),
               sr = std::sin(t(2));
  Eigen::Matrix3d R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

Eigen::Vector3d eulerZyx(const Eigen::Matrix3d& R) {
  return Eigen::Vector3d(std::atan2(R(1, 0), R(0, 0)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(2, 1), R(2, 2)));
}

ModelParams modelParams(const RobotModel& model, const JointVector& q) {
  ModelParams p;
  const RigidBodyDynamics dynamics(model);
  p.mass = dynamics.totalMass();
  p.inertia = dynamics.compositeInertiaBase(q);
  p.com = dynamics.comInBase(q);
  for (int leg = 0; leg < kNumLegs; ++leg) p.legs[leg] = legChain(model, leg);
  for (int i = 0; i < kNumJoints; ++i) {
    p.joint_lower[i] = model.actuated(i).lower;
    p.joint_upper[i] = model.actuated(i).upper;
    p.joint_velocity_limit[i] = model.actuated(i).velocity;
  }
  return p;
}

void flowMap(const ModelParams& m, const StateVector& x, const InputVector& u, StateVector& xdot) {
  std::array<Eigen::Vector3d, kNumLegs> r;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Eigen::Vector3d v;
    footKinematics<double>(m.legs[leg], x.data() + sx::q + 3 * leg, u.data() + su::qd + 3 * leg, r[leg], v);
    r[leg] -= m.com;
  }
  flow(m, m.inertia.inverse(), rotationZyx(x.segment<3>(sx::theta)), x, u, r, xdot);
}

void flowMapLinearization(const ModelParams& m, const StateVector& x, const InputVector& u, StateVector& xdot, StateMatrix& Fx,
                          InputMatrix& Fu) {
  const Eigen::Matrix3d I_inv = m.inertia.inverse();
  const Eigen::Matrix3d R = rotationZyx(x.segment<3>(sx::theta));
  std::array<Eigen::Vector3d, kNumLegs> r;
  std::array<Eigen::Matrix3d, kNumLegs> J;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegKinematics t = legTerms(m, leg, x.data() + sx::q + 3 * leg, u.data() + su::qd + 3 * leg);
    r[leg] = t.p;
    J[leg] = t.J;
  }
  flow(m, I_inv, R, x, u, r, xdot);

  Fx.setZero();
  Fu.setZero();
  for (int leg = 0; leg < kNumLegs; ++leg) Fu.block<3, 3>(sx::v, su::f + 3 * leg) = Eigen::Matrix3d::Identity() / m.mass;
  Fx.block<3, 3>(sx::p, sx::v).setIdentity();
  Fu.block<12, 12>(sx::q, su::qd).setIdentity();

  // Torque τ = Σ r_i × g_i − ω × I ω with g_i = Rᵀ f_i:
  //   ∂τ/∂f_i = [r_i]× Rᵀ,  ∂τ/∂q_i = −[g_i]× J_i,  ∂τ/∂ω = [Iω]× − [ω]× I,
  //   ∂τ/∂θ_k = Σ_i r_i × (g_i × a_k)  (∂Rᵀ/∂θ_k f = g × a_k, eulerAxes).
  const Eigen::Vector3d w = x.segment<3>(sx::w);
  const std::array<Eigen::Vector3d, 3> axes = eulerAxes(R, x(sx::theta + 2));
  Eigen::Matrix3d dtau_dtheta = Eigen::Matrix3d::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector3d g = R.transpose() * u.segment<3>(su::f + 3 * leg);
    Fu.block<3, 3>(sx::w, su::f + 3 * leg) = I_inv * skew(r[leg]) * R.transpose();
    Fx.block<3, 3>(sx::w, sx::q + 3 * leg) = -I_inv * skew(g) * J[leg];
    for (int k = 0; k < 3; ++k) dtau_dtheta.col(k) += r[leg].cross(g.cross(axes[k]));
  }
  Fx.block<3, 3>(sx::w, sx::theta) = I_inv * dtau_dtheta;
  Fx.block<3, 3>(sx::w, sx::w) = I_inv * (skew(m.inertia * w) - skew(w) * m.inertia);

  // θ̇ = E⁻¹ ω: yaw = s / c_p, pitch = c_r ω_y − s_r ω_z, roll = ω_x + t_p s, with s = s_r ω_y + c_r ω_z.
  const double pitch = x(sx::theta + 1), roll = x(sx::theta + 2);
  const double cp = std::cos(pitch), sp = std::sin(pitch), cr = std::cos(roll), sr = std::sin(roll), tp = sp / cp;
  const double s = sr * w(1) + cr * w(2), d1 = cr * w(1) - sr * w(2);
  Fx.block<3, 2>(sx::theta, sx::theta + 1) << s * sp / (cp * cp), d1 / cp,  //
      0.0, -s,                                                                //
      s / (cp * cp), tp * d1;
  Fx.block<3, 3>(sx::theta, sx::w) << 0.0, sr / cp, cr / cp,  //
      0.0, cr, -sr,                                           //
      1.0, tp * sr, tp * cr;
}

void rk2Step(const ModelParams& m, const StateVector& x, const InputVector& u, double dt, StateVector& x_next) {
  StateVector k1, k2;
  flowMap(m, x, u, k1);
  flowMap(m, x + dt * k1, u, k2);
  x_next = x + 0.5 * dt * (k1 + k2);
}

void rk2Linearization(const ModelParams& m, const StateVector& x, const InputVector& u, double dt, StateVector& x_next,
                      StateMatrix& A, InputMatrix& B) {
  StateVector k1, k2;
  StateMatrix F1x, F2x;
  InputMatrix F1u, F2u;
  flowMapLinearization(m, x, u, k1, F1x, F1u);
  flowMapLinearization(m, x + dt * k1, u, k2, F2x, F2u);
  x_next = x + 0.5 * dt * (k1 + k2);
  // x2 = x + dt k1(x, u):  ∂x2/∂x = I + dt F1x,  ∂x2/∂u = dt F1u.
  // F2x · (…) only has rows ω, θ (dense blocks) and p (= the v rows of the
  // right factor, because ∂ṗ/∂v = I); the v and q rows of Fx are zero.
  StateMatrix F21 = StateMatrix::Zero();
  InputMatrix F21u = InputMatrix::Zero();
  for (const int row : {sx::w, sx::theta}) {
    F21.middleRows<3>(row).noalias() = F2x.middleRows<3>(row) * F1x;
    F21u.middleRows<3>(row).noalias() = F2x.middleRows<3>(row) * F1u;
  }
  F21.middleRows<3>(sx::p) = F1x.middleRows<3>(sx::v);
  F21u.middleRows<3>(sx::p) = F1u.middleRows<3>(sx::v);
  A = StateMatrix::Identity() + 0.5 * dt * (F1x + F2x + dt * F21);
  B = 0.5 * dt * (F1u + F2u + dt * F21u);
}

void legPoints(const ModelParams& m, const StateVector& x, const InputVector& u, bool derivatives, NodePoints& out) {
  // Positions p_W + R r:  ∂/∂p = I, ∂/∂θ_k = R (a_k × r), ∂/∂q = R J.
  // Velocity v_W + R b, b = ω × r + J q̇:  ∂/∂θ_k = R (a_k × b), ∂/∂ω = −R [r]×,
  // ∂/∂q = R ([ω]× J + ∂(J q̇)/∂q), ∂/∂q̇ = R J.
  const Eigen::Matrix3d R = rotationZyx(x.segment<3>(sx::theta));
  const std::array<Eigen::Vector3d, 3> axes = eulerAxes(R, x(sx::theta + 2));
  const Eigen::Vector3d w = x.segment<3>(sx::w), p = x.segment<3>(sx::p);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegPoints& o = out[leg];
    const LegKinematics t = legTerms(m, leg, x.data() + sx::q + 3 * leg, u.data() + su::qd + 3 * leg, derivatives);
    const Eigen::Vector3d knee = t.knee - m.com, b = w.cross(t.p) + t.Jqd;
    o.foot = p + R * t.p;
    o.knee = p + R * knee;
    o.foot_velocity = x.segment<3>(sx::v) + R * b;
    if (!derivatives) continue;
    o.J_foot.leftCols<3>().setIdentity();
    o.J_knee.leftCols<3>().setIdentity();
    o.C_velocity.setZero();
    o.D_velocity.setZero();
    o.C_velocity.block<3, 3>(0, sx::v).setIdentity();
    for (int k = 0; k < 3; ++k) {
      o.J_foot.col(3 + k) = R * axes[k].cross(t.p);
      o.J_knee.col(3 + k) = R * axes[k].cross(knee);
      o.C_velocity.col(sx::theta + k) = R * axes[k].cross(b);
    }
    o.J_foot.rightCols<3>() = R * t.J;
    o.J_knee.rightCols<3>() = R * t.J_knee;
    o.C_velocity.block<3, 3>(0, sx::w) = -R * skew(t.p);
    o.C_velocity.block<3, 3>(0, sx::q + 3 * leg) = R * (skew(w) * t.J + t.dJqd);
    o.D_velocity.block<3, 3>(0, su::qd + 3 * leg) = o.J_foot.rightCols<3>();
  }
}

Eigen::Matrix<double, 3, kNx> scatter(const Eigen::Matrix<double, 3, LegPoints::kCols>& J, int leg) {
  Eigen::Matrix<double, 3, kNx> full = Eigen::Matrix<double, 3, kNx>::Zero();
  full.middleCols<6>(sx::p) = J.leftCols<6>();  // p and θ are adjacent
  full.middleCols<3>(sx::q + 3 * leg) = J.rightCols<3>();
  return full;
}

namespace {
NodePoints pointsAt(const ModelParams& m, const StateVector& x, const InputVector& u, bool derivatives) {
  NodePoints points;
  legPoints(m, x, u, derivatives, points);
  return points;
}
}  // namespace

Eigen::Vector3d footPositionWorld(const ModelParams& m, const StateVector& x, int leg, Eigen::Matrix<double, 3, kNx>* Jx) {
  const NodePoints points = pointsAt(m, x, InputVector::Zero(), Jx != nullptr);
  if (Jx) *Jx = scatter(points[leg].J_foot, leg);
  return points[leg].foot;
}

Eigen::Vector3d footVelocityWorld(const ModelParams& m, const StateVector& x, const InputVector& u, int leg,
                                  Eigen::Matrix<double, 3, kNx>* C, Eigen::Matrix<double, 3, kNu>* D) {
  const NodePoints points = pointsAt(m, x, u, C && D);
  if (C && D) *C = points[leg].C_velocity, *D = points[leg].D_velocity;
  return points[leg].foot_velocity;
}

}  // namespace terrace
