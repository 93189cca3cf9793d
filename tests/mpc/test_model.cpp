// The MPC's kinodynamic model: its closed-form Jacobians against central
// differences and the leg derivatives against ceres::Jet forward mode, its RK2 discretisation against SUNDIALS ARKODE,
// the templated leg kinematics against the robot model's, and statics.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "engine/mpc/arkode_rollout.hpp"
#include "engine/robot/kinematics.hpp"

using namespace terrace;

namespace {

const RobotModel& model() {
  static const RobotModel m = loadRobotModel(std::string(TERRACE_SOURCE_DIR) + "/scenarios/robots/quadruped.urdf");
  return m;
}

// A generic, not-too-symmetric state and input.
void sample(const ModelParams& p, StateVector& x, InputVector& u) {
  const JointVector q0 = standingJoints(model(), 0.48);
  x.setZero();
  u.setZero();
  x.segment<3>(sx::v) << 0.3, -0.1, 0.05;
  x.segment<3>(sx::w) << 0.2, -0.3, 0.4;
  x.segment<3>(sx::p) << 0.1, 0.2, 0.45;
  x.segment<3>(sx::theta) << 0.3, -0.1, 0.15;
  for (int i = 0; i < 12; ++i) {
    x(sx::q + i) = q0[i] + 0.05 * std::sin(1.3 * i);
    u(su::qd + i) = 0.4 * std::cos(0.7 * i);
  }
  for (int leg = 0; leg < 4; ++leg) u.segment<3>(su::f + 3 * leg) << 5.0 * leg - 7, 3.0 - leg, p.mass * 9.81 / 4 + 10 * leg;
}

}  // namespace

TEST(MpcModel, LegChainMatchesTheRobotKinematics) {
  const JointVector q = standingJoints(model(), 0.42) + JointVector::Constant(0.03);
  for (int leg = 0; leg < 4; ++leg) {
    const LegChain c = legChain(model(), leg);
    Eigen::Vector3d p, v;
    const Eigen::Vector3d qd(0.3, -0.2, 0.5);
    footKinematics<double>(c, q.data() + 3 * leg, qd.data(), p, v);
    EXPECT_LT((p - footPosition(model(), q, leg)).norm(), 1e-12);
    EXPECT_LT((v - footJacobian(model(), q, leg) * qd).norm(), 1e-12);
  }
}

TEST(MpcModel, ClosedFormLegDerivativesMatchJetForwardMode) {
  using J3 = ceres::Jet<double, 3>;
  const JointVector q = standingJoints(model(), 0.45) + JointVector::Constant(0.07);
  const Eigen::Vector3d qd(0.9, -1.3, 2.1);
  for (int leg = 0; leg < 4; ++leg) {
    const LegChain c = legChain(model(), leg);
    const LegKinematics t = legKinematics(c, q.data() + 3 * leg, qd.data());
    J3 qj[3], qdj[3];
    for (int k = 0; k < 3; ++k) qj[k] = J3(q[3 * leg + k], k), qdj[k] = J3(qd[k]);
    Eigen::Matrix<J3, 3, 1> p, v;
    footKinematics<J3>(c, qj, qdj, p, v);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(t.p(i), p(i).a, 1e-14);
      EXPECT_NEAR(t.Jqd(i), v(i).a, 1e-14);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(t.J(i, k), p(i).v(k), 1e-14) << "leg " << leg;
        EXPECT_NEAR(t.dJqd(i, k), v(i).v(k), 1e-13) << "leg " << leg;
      }
    }
  }
}

TEST(MpcModel, FlowJacobiansMatchCentralDifferences) {
  const ModelParams p = modelParams(model(), standingJoints(model(), 0.48));
  StateVector x, xdot, a, b;
  InputVector u;
  sample(p, x, u);
  StateMatrix Fx;
  InputMatrix Fu;
  flowMapLinearization(p, x, u, xdot, Fx, Fu);
  StateVector f0;
  flowMap(p, x, u, f0);
  EXPECT_LT((f0 - xdot).norm(), 1e-12);
  const double h = 1e-6;
  for (int k = 0; k < kNx; ++k) {
    StateVector xp = x, xm = x;
    xp(k) += h, xm(k) -= h;
    flowMap(p, xp, u, a);
    flowMap(p, xm, u, b);
    EXPECT_LT(((a - b) / (2 * h) - Fx.col(k)).norm(), 1e-6) << "state " << k;
  }
  for (int k = 0; k < kNu; ++k) {
    InputVector up = u, um = u;
    up(k) += h, um(k) -= h;
    flowMap(p, x, up, a);
    flowMap(p, x, um, b);
    EXPECT_LT(((a - b) / (2 * h) - Fu.col(k)).norm(), 1e-6) << "input " << k;
  }
}

TEST(MpcModel, DiscreteJacobiansMatchCentralDifferences) {
  const ModelParams p = modelParams(model(), standingJoints(model(), 0.48));
  StateVector x, xn, a, b;
  InputVector u;
  sample(p, x, u);
  StateMatrix A;
  InputMatrix B;
  const double dt = 0.015, h = 1e-6;
  rk2Linearization(p, x, u, dt, xn, A, B);
  for (int k = 0; k < kNx; ++k) {
    StateVector xp = x, xm = x;
    xp(k) += h, xm(k) -= h;
    rk2Step(p, xp, u, dt, a);
    rk2Step(p, xm, u, dt, b);
    EXPECT_LT(((a - b) / (2 * h) - A.col(k)).norm(), 1e-6) << "state " << k;
  }
  for (int k = 0; k < kNu; ++k) {
    InputVector up = u, um = u;
    up(k) += h, um(k) -= h;
    rk2Step(p, x, up, dt, a);
    rk2Step(p, x, um, dt, b);
    EXPECT_LT(((a - b) / (2 * h) - B.col(k)).norm(), 1e-6) << "input " << k;
  }
}

TEST(MpcModel, FootVelocityJacobiansMatchCentralDifferences) {
  const ModelParams p = modelParams(model(), standingJoints(model(), 0.48));
  StateVector x;
  InputVector u;
  sample(p, x, u);
  const double h = 1e-6;
  for (int leg = 0; leg < 4; ++leg) {
    Eigen::Matrix<double, 3, kNx> C;
    Eigen::Matrix<double, 3, kNu> D;
    footVelocityWorld(p, x, u, leg, &C, &D);
    for (int k = 0; k < kNx; ++k) {
      StateVector xp = x, xm = x;
      xp(k) += h, xm(k) -= h;
      const Eigen::Vector3d d = (footVelocityWorld(p, xp, u, leg) - footVelocityWorld(p, xm, u, leg)) / (2 * h);
      EXPECT_LT((d - C.col(k)).norm(), 1e-6) << "leg " << leg << " state " << k;
    }
    for (int k = 0; k < kNu; ++k) {
      InputVector up = u, um = u;
      up(k) += h, um(k) -= h;
      const Eigen::Vector3d d = (footVelocityWorld(p, x, up, leg) - footVelocityWorld(p, x, um, leg)) / (2 * h);
      EXPECT_LT((d - D.col(k)).norm(), 1e-6) << "leg " << leg << " input " << k;
    }
    Eigen::Matrix<double, 3, kNx> Jp;
    footPositionWorld(p, x, leg, &Jp);
    for (int k = 0; k < kNx; ++k) {
      StateVector xp = x, xm = x;
      xp(k) += h, xm(k) -= h;
      const Eigen::Vector3d d = (footPositionWorld(p, xp, leg) - footPositionWorld(p, xm, leg)) / (2 * h);
      EXPECT_LT((d - Jp.col(k)).norm(), 1e-6) << "foot position, leg " << leg << " state " << k;
    }
    // The knee (KFE origin), from the same pass down the chain (legPoints).
    NodePoints at;
    legPoints(p, x, u, true, at);
    const Eigen::Matrix<double, 3, kNx> Jk = scatter(at[leg].J_knee, leg);
    for (int k = 0; k < kNx; ++k) {
      StateVector xp = x, xm = x;
      xp(k) += h, xm(k) -= h;
      NodePoints plus, minus;
      legPoints(p, xp, u, false, plus);
      legPoints(p, xm, u, false, minus);
      EXPECT_LT(((plus[leg].knee - minus[leg].knee) / (2 * h) - Jk.col(k)).norm(), 1e-6) << "knee, leg " << leg << " state " << k;
    }
    // The foot velocity is the time derivative of the foot position along the flow.
    StateVector xdot;
    flowMap(p, x, u, xdot);
    const Eigen::Vector3d fd = (footPositionWorld(p, x + h * xdot, leg) - footPositionWorld(p, x - h * xdot, leg)) / (2 * h);
    EXPECT_LT((fd - footVelocityWorld(p, x, u, leg)).norm(), 1e-6);
  }
}

TEST(MpcModel, Rk2AgreesWithArkodeToSecondOrder) {
  // One MPC interval (15 ms) of RK2 against ARKODE's 4th-order table at a fine
  // step: the local error of RK2 is O(dt^3), and halving dt cuts it ~8x.
  const ModelParams p = modelParams(model(), standingJoints(model(), 0.48));
  StateVector x, x1, x2, xm;
  InputVector u;
  sample(p, x, u);
  const auto constant = [&](double) { return u; };
  const StateVector ref15 = rolloutArkode(p, x, constant, 0.015, {1e-4});
  const StateVector ref75 = rolloutArkode(p, x, constant, 0.0075, {1e-4});
  rk2Step(p, x, u, 0.015, x1);
  rk2Step(p, x, u, 0.0075, x2);
  const double e15 = (x1 - ref15).norm(), e75 = (x2 - ref75).norm();
  EXPECT_LT(e15, 1e-2);  // a fast-tumbling sample state; the order check below is the point
  EXPECT_GT(e15 / e75, 5.0);
  EXPECT_LT(e15 / e75, 11.0);
  // ARKODE against itself at two fine steps: converged.
  EXPECT_LT((rolloutArkode(p, x, constant, 0.015, {5e-5}) - ref15).norm(), 1e-10);
}

TEST(MpcModel, StandingStillIsAnEquilibrium) {
  const JointVector q0 = standingJoints(model(), 0.48);
  const ModelParams p = modelParams(model(), q0);
  StateVector x = StateVector::Zero(), xdot;
  InputVector u = InputVector::Zero();
  x.segment<12>(sx::q) = q0;
  x(sx::p + 2) = 0.48 + p.com.z();
  // Vertical forces carrying the weight with no moment about the COM (min-norm).
  Eigen::Matrix<double, 3, 4> M;
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d r = footPositionWorld(p, x, leg) - x.segment<3>(sx::p);
    M.col(leg) << 1.0, r.y(), r.x();
  }
  const Eigen::Vector4d fz = M.transpose() * (M * M.transpose()).inverse() * Eigen::Vector3d(p.mass * 9.81, 0, 0);
  for (int leg = 0; leg < 4; ++leg) u(su::f + 3 * leg + 2) = fz(leg);
  flowMap(p, x, u, xdot);
  EXPECT_LT(xdot.norm(), 1e-9) << xdot.transpose();
  EXPECT_NEAR(p.mass, 38.8, 1e-9);
  for (int leg = 0; leg < 4; ++leg) EXPECT_NEAR(footPositionWorld(p, x, leg).z(), 0.03, 1e-9);
}
