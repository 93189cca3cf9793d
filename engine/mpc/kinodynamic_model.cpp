#include "engine/mpc/kinodynamic_model.hpp"

#include <ceres/jet.h>

#include <Eigen/LU>
#include <vector>

#include "engine/robot/kinematics.hpp"

namespace terrace {
namespace {

template <class T>
Eigen::Matrix<T, 3, 3> rotationZyxT(const T& yaw, const T& pitch, const T& roll) {
  using std::cos;
  using std::sin;
  const T cy = cos(yaw), sy = sin(yaw), cp = cos(pitch), sp = sin(pitch), cr = cos(roll), sr = sin(roll);
  Eigen::Matrix<T, 3, 3> R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

// Euler rates (yaw, pitch, roll) of a base-frame angular velocity.
template <class T>
Eigen::Matrix<T, 3, 1> eulerRates(const T& pitch, const T& roll, const Eigen::Matrix<T, 3, 1>& w) {
  using std::cos;
  using std::sin;
  const T cp = cos(pitch), sp = sin(pitch), cr = cos(roll), sr = sin(roll);
  Eigen::Matrix<T, 3, 1> d;
  d(0) = (sr * w(1) + cr * w(2)) / cp;
  d(1) = cr * w(1) - sr * w(2);
  d(2) = w(0) + sp / cp * (sr * w(1) + cr * w(2));
  return d;
}

// Per-leg kinematic terms at the current joint angles and rates.
struct LegTerms {
  Eigen::Vector3d r;     // foot relative to the COM, base frame
  Eigen::Matrix3d J;     // ∂r/∂q_leg
  Eigen::Vector3d Jqd;   // J q̇_leg
  Eigen::Matrix3d dJqd;  // ∂(J q̇_leg)/∂q_leg
};

LegTerms legTerms(const ModelParams& m, int leg, const double* q, const double* qd) {
  using J3 = ceres::Jet<double, 3>;
  J3 qj[3], qdj[3];
  for (int k = 0; k < 3; ++k) {
    qj[k] = J3(q[k], k);
    qdj[k] = J3(qd[k]);
  }
  Eigen::Matrix<J3, 3, 1> p, v;
  footKinematics<J3>(m.legs[leg], qj, qdj, p, v);
  LegTerms t;
  for (int i = 0; i < 3; ++i) {
    t.r(i) = p(i).a - m.com(i);
    t.Jqd(i) = v(i).a;
    for (int k = 0; k < 3; ++k) {
      t.J(i, k) = p(i).v(k);
      t.dJqd(i, k) = v(i).v(k);
    }
  }
  return t;
}

// The rigid-body block: (ω̇_B, θ̇) as functions of z = [θ (3), ω (3), f (12), r (12)].
constexpr int kNz = 30;
template <class T>
void bodyBlock(const ModelParams& m, const Eigen::Matrix3d& I_inv, const T* z, Eigen::Matrix<T, 3, 1>& wdot,
               Eigen::Matrix<T, 3, 1>& thetadot) {
  const Eigen::Matrix<T, 3, 3> Rt = rotationZyxT<T>(z[0], z[1], z[2]).transpose();
  const Eigen::Matrix<T, 3, 1> w(z[3], z[4], z[5]);
  Eigen::Matrix<T, 3, 1> torque = -w.cross(m.inertia.cast<T>() * w);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Matrix<T, 3, 1> f(z[6 + 3 * leg], z[7 + 3 * leg], z[8 + 3 * leg]);
    const Eigen::Matrix<T, 3, 1> r(z[18 + 3 * leg], z[19 + 3 * leg], z[20 + 3 * leg]);
    torque = torque + r.cross(Rt * f);
  }
  wdot = I_inv.cast<T>() * torque;
  thetadot = eulerRates<T>(z[1], z[2], w);
}

}  // namespace

Eigen::Matrix3d rotationZyx(const Eigen::Vector3d& t) { return rotationZyxT<double>(t(0), t(1), t(2)); }

Eigen::Vector3d eulerZyx(const Eigen::Matrix3d& R) {
  return Eigen::Vector3d(std::atan2(R(1, 0), R(0, 0)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(2, 1), R(2, 2)));
}

ModelParams modelParams(const RobotModel& model, const JointVector& q) {
  ModelParams p;
  std::vector<Eigen::Isometry3d> T;
  linkPoses(model, q, T);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    p.mass += model.links[l].mass;
    c += model.links[l].mass * (T[l] * model.links[l].com);
  }
  c /= p.mass;
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const RobotLink& L = model.links[l];
    if (L.mass <= 0) continue;
    const Eigen::Vector3d d = T[l] * L.com - c;
    p.inertia += T[l].linear() * L.inertia * T[l].linear().transpose() +
                 L.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  p.com = c;
  for (int leg = 0; leg < kNumLegs; ++leg) p.legs[leg] = legChain(model, leg);
  for (int i = 0; i < kNumJoints; ++i) {
    p.joint_lower[i] = model.actuated(i).lower;
    p.joint_upper[i] = model.actuated(i).upper;
    p.joint_velocity_limit[i] = model.actuated(i).velocity;
  }
  return p;
}

void flowMap(const ModelParams& m, const StateVector& x, const InputVector& u, StateVector& xdot) {
  const Eigen::Matrix3d I_inv = m.inertia.inverse();
  double z[kNz];
  for (int i = 0; i < 3; ++i) {
    z[i] = x(sx::theta + i);
    z[3 + i] = x(sx::w + i);
  }
  for (int i = 0; i < 12; ++i) z[6 + i] = u(su::f + i);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Eigen::Vector3d p, v;
    footKinematics<double>(m.legs[leg], x.data() + sx::q + 3 * leg, u.data() + su::qd + 3 * leg, p, v);
    for (int i = 0; i < 3; ++i) z[18 + 3 * leg + i] = p(i) - m.com(i);
  }
  Eigen::Vector3d wdot, thetadot;
  bodyBlock<double>(m, I_inv, z, wdot, thetadot);
  Eigen::Vector3d ftot = Eigen::Vector3d::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) ftot += u.segment<3>(su::f + 3 * leg);
  xdot.segment<3>(sx::v) = ftot / m.mass + Eigen::Vector3d(0, 0, -m.gravity);
  xdot.segment<3>(sx::w) = wdot;
  xdot.segment<3>(sx::p) = x.segment<3>(sx::v);
  xdot.segment<3>(sx::theta) = thetadot;
  xdot.segment<12>(sx::q) = u.segment<12>(su::qd);
}

void flowMapLinearization(const ModelParams& m, const StateVector& x, const InputVector& u, StateVector& xdot, StateMatrix& Fx,
                          InputMatrix& Fu) {
  using Jz = ceres::Jet<double, kNz>;
  const Eigen::Matrix3d I_inv = m.inertia.inverse();
  std::array<LegTerms, kNumLegs> legs;
  for (int leg = 0; leg < kNumLegs; ++leg)
    legs[leg] = legTerms(m, leg, x.data() + sx::q + 3 * leg, u.data() + su::qd + 3 * leg);
  Jz z[kNz];
  for (int i = 0; i < 3; ++i) {
    z[i] = Jz(x(sx::theta + i), i);
    z[3 + i] = Jz(x(sx::w + i), 3 + i);
  }
  for (int i = 0; i < 12; ++i) z[6 + i] = Jz(u(su::f + i), 6 + i);
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int i = 0; i < 3; ++i) z[18 + 3 * leg + i] = Jz(legs[leg].r(i), 18 + 3 * leg + i);
  Eigen::Matrix<Jz, 3, 1> wdot, thetadot;
  bodyBlock<Jz>(m, I_inv, z, wdot, thetadot);

  Fx.setZero();
  Fu.setZero();
  Eigen::Vector3d ftot = Eigen::Vector3d::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) ftot += u.segment<3>(su::f + 3 * leg);
  xdot.segment<3>(sx::v) = ftot / m.mass + Eigen::Vector3d(0, 0, -m.gravity);
  xdot.segment<3>(sx::p) = x.segment<3>(sx::v);
  xdot.segment<12>(sx::q) = u.segment<12>(su::qd);
  for (int leg = 0; leg < kNumLegs; ++leg) Fu.block<3, 3>(sx::v, su::f + 3 * leg) = Eigen::Matrix3d::Identity() / m.mass;
  Fx.block<3, 3>(sx::p, sx::v).setIdentity();
  Fu.block<12, 12>(sx::q, su::qd).setIdentity();
  // Rigid-body rows from the Jet, with ∂r/∂q = J chained in.
  const auto fill = [&](const Eigen::Matrix<Jz, 3, 1>& out, int row) {
    for (int i = 0; i < 3; ++i) {
      xdot(row + i) = out(i).a;
      const auto& d = out(i).v;
      for (int k = 0; k < 3; ++k) {
        Fx(row + i, sx::theta + k) = d(k);
        Fx(row + i, sx::w + k) = d(3 + k);
      }
      for (int k = 0; k < 12; ++k) Fu(row + i, su::f + k) = d(6 + k);
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const Eigen::RowVector3d dr = d.segment<3>(18 + 3 * leg).transpose();
        Fx.block<1, 3>(row + i, sx::q + 3 * leg) = dr * legs[leg].J;
      }
    }
  };
  fill(wdot, sx::w);
  fill(thetadot, sx::theta);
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

Eigen::Vector3d footPositionWorld(const ModelParams& m, const StateVector& x, int leg, Eigen::Matrix<double, 3, kNx>* Jx) {
  const double zero[3] = {0, 0, 0};
  if (!Jx) {
    Eigen::Vector3d p, v;
    footKinematics<double>(m.legs[leg], x.data() + sx::q + 3 * leg, zero, p, v);
    return x.segment<3>(sx::p) + rotationZyx(x.segment<3>(sx::theta)) * (p - m.com);
  }
  const LegTerms t = legTerms(m, leg, x.data() + sx::q + 3 * leg, zero);
  using J3 = ceres::Jet<double, 3>;
  const Eigen::Matrix<J3, 3, 3> R = rotationZyxT<J3>(J3(x(sx::theta), 0), J3(x(sx::theta + 1), 1), J3(x(sx::theta + 2), 2));
  const Eigen::Matrix<J3, 3, 1> rel = R * t.r.cast<J3>();
  Jx->setZero();
  Jx->block<3, 3>(0, sx::p).setIdentity();
  Eigen::Matrix3d Rd;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) (*Jx)(i, sx::theta + k) = rel(i).v(k);
    for (int k = 0; k < 3; ++k) Rd(i, k) = R(i, k).a;
  }
  Jx->block<3, 3>(0, sx::q + 3 * leg) = Rd * t.J;
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) out(i) = x(sx::p + i) + rel(i).a;
  return out;
}

Eigen::Vector3d footVelocityWorld(const ModelParams& m, const StateVector& x, const InputVector& u, int leg,
                                  Eigen::Matrix<double, 3, kNx>* C, Eigen::Matrix<double, 3, kNu>* D) {
  if (!C || !D) {  // value only: no derivatives to carry
    Eigen::Vector3d p, jqd;
    footKinematics<double>(m.legs[leg], x.data() + sx::q + 3 * leg, u.data() + su::qd + 3 * leg, p, jqd);
    const Eigen::Vector3d w = x.segment<3>(sx::w);
    return x.segment<3>(sx::v) + rotationZyx(x.segment<3>(sx::theta)) * (w.cross(p - m.com) + jqd);
  }
  const LegTerms t = legTerms(m, leg, x.data() + sx::q + 3 * leg, u.data() + su::qd + 3 * leg);
  // v = v_W + R(θ) (ω × r + J q̇) over y = [θ (3), ω (3), r (3), Jq̇ (3)]
  using J12 = ceres::Jet<double, 12>;
  J12 th[3];
  Eigen::Matrix<J12, 3, 1> w, r, jqd;
  for (int i = 0; i < 3; ++i) {
    th[i] = J12(x(sx::theta + i), i);
    w(i) = J12(x(sx::w + i), 3 + i);
    r(i) = J12(t.r(i), 6 + i);
    jqd(i) = J12(t.Jqd(i), 9 + i);
  }
  const Eigen::Matrix<J12, 3, 1> rel = rotationZyxT<J12>(th[0], th[1], th[2]) * (w.cross(r) + jqd);
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v(i) = x(sx::v + i) + rel(i).a;
  if (C && D) {
    C->setZero();
    D->setZero();
    C->block<3, 3>(0, sx::v).setIdentity();
    for (int i = 0; i < 3; ++i) {
      const auto& d = rel(i).v;
      for (int k = 0; k < 3; ++k) {
        (*C)(i, sx::theta + k) = d(k);
        (*C)(i, sx::w + k) = d(3 + k);
      }
      const Eigen::RowVector3d dr = d.segment<3>(6).transpose(), dj = d.segment<3>(9).transpose();
      C->block<1, 3>(i, sx::q + 3 * leg) = dr * t.J + dj * t.dJqd;
      D->block<1, 3>(i, su::qd + 3 * leg) = dj * t.J;
    }
  }
  return v;
}

}  // namespace terrace
