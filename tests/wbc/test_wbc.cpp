// Whole-body controller (engine/wbc/whole_body_controller.hpp): the QP's
// equations of motion, contact and friction constraints, torque limits, task
// tracking, frame conventions (against finite differences), the fallback, no
// allocation and determinism, and closed loop against the ODE world.
#include <gtest/gtest.h>

#include "engine/core/rng.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>

#include "engine/robot/kinematics.hpp"
#include "engine/scenario/scenario.hpp"
#include "engine/sim/world.hpp"
#include "engine/wbc/whole_body_controller.hpp"

using namespace terrace;

#include "tests/common/allocation_counter.hpp"

namespace {

const std::string kUrdf = std::string(TERRACE_SOURCE_DIR) + "/scenarios/robots/quadruped.urdf";
constexpr double kStandHeight = 0.48;

const RobotModel& model() {
  static const RobotModel m = loadRobotModel(kUrdf);
  return m;
}

// The project's own seeded generator (engine/core/rng.hpp).
using Lcg = terrace::Rng;

RobotState standingState() {
  RobotState s;
  s.q = standingJoints(model(), kStandHeight);
  s.position = Eigen::Vector3d(0.0, 0.0, kStandHeight);
  return s;
}

// Reference = the current pose at rest (zero velocities), feet where they are,
// contact forces from statics.
WbcReference holdReference(const RigidBodyDynamics& dyn, const RobotState& s, const std::array<bool, kNumLegs>& contact) {
  WbcReference r;
  r.base_position = s.position;
  r.base_orientation = s.orientation;
  r.contact = contact;
  for (int leg = 0; leg < kNumLegs; ++leg) r.foot_position[leg] = dyn.footPositionWorld(s, leg);
  r.contact_force = staticContactForces(dyn, s, contact);
  r.joint_position = s.q;
  return r;
}

constexpr std::array<bool, kNumLegs> kAll = {true, true, true, true};

// Full EOM residual M v̇ + h − Sᵀτ − Σ Jᵀλ at state s.
GenVector eomResidual(const RigidBodyDynamics& dyn, const RobotState& s, const WbcOutput& out) {
  GenMatrix M;
  GenVector h;
  dyn.massMatrix(s, M);
  dyn.nonlinearEffects(s, kGravity, h);
  GenVector r = M * out.vdot + h;
  r.tail<kNumJoints>() -= out.torque;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Eigen::Matrix<double, 3, kNv> J;
    dyn.footJacobianWorld(s, leg, J);
    r -= J.transpose() * out.force[leg];
  }
  return r;
}

// Joint torques implied by the QP's (v̇, λ) before clipping.
JointVector impliedTorque(const RigidBodyDynamics& dyn, const RobotState& s, const WbcOutput& out) {
  GenMatrix M;
  GenVector h;
  dyn.massMatrix(s, M);
  dyn.nonlinearEffects(s, kGravity, h);
  GenVector t = M * out.vdot + h;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Eigen::Matrix<double, 3, kNv> J;
    dyn.footJacobianWorld(s, leg, J);
    t -= J.transpose() * out.force[leg];
  }
  return t.tail<kNumJoints>();
}

Eigen::Vector3d footAcceleration(const RigidBodyDynamics& dyn, const RobotState& s, const GenVector& vdot, int leg) {
  Eigen::Matrix<double, 3, kNv> J;
  dyn.footJacobianWorld(s, leg, J);
  return J * vdot + dyn.footDriftWorld(s, leg);
}

JointVector gravityCompensation(const RigidBodyDynamics& dyn, const RobotState& s, const std::array<bool, kNumLegs>& contact) {
  const auto f = staticContactForces(dyn, s, contact);
  const Eigen::Matrix3d R = s.orientation.normalized().toRotationMatrix();
  std::array<Vec3, kNumLegs> push;
  for (int leg = 0; leg < kNumLegs; ++leg) push[leg] = -(R.transpose() * f[leg]);
  return staticTorques(model(), s.q, R.transpose() * kGravity, push);
}

void expectFrictionHolds(const WbcOutput& out, const std::array<bool, kNumLegs>& contact, double mu) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector3d& f = out.force[leg];
    if (!contact[leg]) {
      EXPECT_EQ(f.norm(), 0.0) << "swing leg " << leg;
      continue;
    }
    EXPECT_GE(f.z(), -1e-9) << "leg " << leg;
    EXPECT_GE(mu * f.z() - std::abs(f.x()), -1e-7) << "leg " << leg << " f " << f.transpose();
    EXPECT_GE(mu * f.z() - std::abs(f.y()), -1e-7) << "leg " << leg << " f " << f.transpose();
  }
}

}  // namespace

// The world-frame base acceleration maps (p̈ = R(v̇_B + ω_B × v_B), ω̇_W = R ω̇_B)
// against central differences of ṗ = R v_B and ω_W = R ω_B along v(t) = v + t v̇.
TEST(Wbc, BaseAccelerationFramesMatchFiniteDifferences) {
  Lcg rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    RobotState s = standingState();
    Eigen::Vector4d c;
    for (int k = 0; k < 4; ++k) c[k] = rng.uniform(-1.0, 1.0);
    s.orientation = Eigen::Quaterniond(c[0], c[1], c[2], c[3]).normalized();
    GenVector vdot;
    for (int i = 0; i < kNv; ++i) {
      s.v[i] = rng.uniform(-2.0, 2.0);
      vdot[i] = rng.uniform(-5.0, 5.0);
    }
    const double h = 1e-4;
    auto rates = [&](double t, Eigen::Vector3d& pdot, Eigen::Vector3d& w_world) {
      RobotState st;
      integrate(s, s.v + 0.5 * t * vdot, t, st);  // midpoint velocity: pose to O(t³)
      const Eigen::Matrix3d R = st.orientation.toRotationMatrix();
      const GenVector vt = s.v + t * vdot;
      pdot = R * vt.head<3>();
      w_world = R * vt.segment<3>(3);
    };
    Eigen::Vector3d pp, wp, pm, wm;
    rates(h, pp, wp);
    rates(-h, pm, wm);
    const Eigen::Vector3d a_fd = (pp - pm) / (2 * h), al_fd = (wp - wm) / (2 * h);
    const Eigen::Vector3d a = baseLinearAccelerationWorld(s, vdot), al = baseAngularAccelerationWorld(s, vdot);
    EXPECT_LT((a - a_fd).norm(), 1e-6 * (1 + a.norm())) << "trial " << trial;
    EXPECT_LT((al - al_fd).norm(), 1e-6 * (1 + al.norm())) << "trial " << trial;
    // The map is not trivially R v̇_B: the ω × v term is there.
    EXPECT_GT((a - s.orientation.toRotationMatrix() * vdot.head<3>()).norm(), 1e-2);
  }
}

TEST(Wbc, OrientationErrorIsTheRotationVector) {
  const Eigen::Quaterniond b(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d phi(0.3, -0.2, 0.5);
  const Eigen::Quaterniond a = Eigen::Quaterniond(Eigen::AngleAxisd(phi.norm(), phi.normalized())) * b;
  EXPECT_LT((orientationError(a, b) - phi).norm(), 1e-12);
  EXPECT_LT((orientationError(b, b)).norm(), 1e-15);
  // Sign of the quaternion does not matter.
  Eigen::Quaterniond an = a;
  an.coeffs() = -an.coeffs();
  EXPECT_LT((orientationError(an, b) - phi).norm(), 1e-12);
}

TEST(Wbc, StaticContactForcesBalanceTheWeight) {
  const RigidBodyDynamics dyn(model());
  const RobotState s = standingState();
  const Eigen::Vector3d c = dyn.centerOfMassWorld(s);
  const double mg = dyn.totalMass() * 9.81;
  for (int mask = 1; mask < 16; ++mask) {
    std::array<bool, kNumLegs> contact;
    for (int leg = 0; leg < kNumLegs; ++leg) contact[leg] = (mask >> leg) & 1;
    const auto f = staticContactForces(dyn, s, contact);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_GE(f[leg].z(), 0.0);
      EXPECT_EQ(f[leg].head<2>().norm(), 0.0);
      if (!contact[leg]) {
        EXPECT_EQ(f[leg].norm(), 0.0);
      }
      sum += f[leg];
      moment += (dyn.footPositionWorld(s, leg) - c).cross(f[leg]);
    }
    EXPECT_NEAR(sum.z(), mg, 1e-3) << "mask " << mask;
    const int ns = __builtin_popcount(mask);
    if (ns == 4) {
      EXPECT_LT(moment.norm(), 1e-6) << "mask " << mask;  // N·m, against ~50 N·m per foot
    }
  }
}

// 1. Standing at rest, reference = current state, statics forces.
TEST(Wbc, StandingAtRest) {
  WholeBodyController wbc(model());
  const RigidBodyDynamics& dyn = wbc.dynamics();
  const RobotState s = standingState();
  const WbcReference ref = holdReference(dyn, s, kAll);
  const WbcOutput out = wbc.compute(s, ref);
  ASSERT_EQ(out.qp_status, QpStatus::Optimal);
  ASSERT_EQ(out.status, WbcStatus::Ok);

  const GenVector r = eomResidual(dyn, s, out);
  std::printf("[standing] EOM residual %.3g (base rows %.3g), qp iterations %d\n", r.norm(), r.head<6>().norm(),
              out.qp_iterations);
  EXPECT_LT(r.norm(), 1e-8);
  double foot_acc = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) foot_acc = std::max(foot_acc, footAcceleration(dyn, s, out.vdot, leg).norm());
  EXPECT_LT(foot_acc, 1e-9);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& f : out.force) sum += f;
  const Eigen::Vector3d weight(0.0, 0.0, dyn.totalMass() * 9.81);
  std::printf("[standing] Σλ − mg = (%.3g %.3g %.3g) N, ‖v̇‖ = %.3g, max stance foot acc %.3g\n", (sum - weight).x(),
              (sum - weight).y(), (sum - weight).z(), out.vdot.norm(), foot_acc);
  EXPECT_LT((sum - weight).norm(), 0.05);
  EXPECT_NEAR(sum.z(), 380.628, 0.05);
  // The statics forces themselves carry the weight with zero moment.
  Eigen::Vector3d fsum = Eigen::Vector3d::Zero();
  for (const auto& f : ref.contact_force) fsum += f;
  EXPECT_LT((fsum - weight).norm(), 1e-9);

  std::array<Vec3, kNumLegs> push;
  const Eigen::Matrix3d R = s.orientation.toRotationMatrix();
  for (int leg = 0; leg < kNumLegs; ++leg) push[leg] = -(R.transpose() * ref.contact_force[leg]);
  const JointVector tau_static = staticTorques(model(), s.q, R.transpose() * kGravity, push);
  const double dtau = (out.torque - tau_static).cwiseAbs().maxCoeff();
  std::printf("[standing] max |τ − staticTorques| = %.3g N·m (|τ|max %.2f)\n", dtau, out.torque.cwiseAbs().maxCoeff());
  EXPECT_LT(dtau, 2.0);
  EXPECT_GT(out.torque.cwiseAbs().maxCoeff(), 5.0);  // the knees do carry load
  expectFrictionHolds(out, kAll, wbc.config().friction);
}

// Frames on a rotated, moving robot: a feasible world-frame base acceleration
// demand (PD terms zero: reference pose and velocity = measured) is achieved.
TEST(Wbc, TracksWorldFrameBaseAccelerationOnARotatedMovingBase) {
  WholeBodyController wbc(model());
  const RigidBodyDynamics& dyn = wbc.dynamics();
  RobotState s = standingState();
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(0.08, Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitX()));
  Lcg rng(3);
  for (int i = 0; i < 6; ++i) s.v[i] = rng.uniform(-0.4, 0.4);
  for (int i = 6; i < kNv; ++i) s.v[i] = rng.uniform(-0.5, 0.5);
  WbcReference ref = holdReference(dyn, s, kAll);
  const Eigen::Matrix3d R = s.orientation.toRotationMatrix();
  ref.base_velocity = R * s.v.head<3>();
  ref.base_angular_velocity = R * s.v.segment<3>(3);
  ref.base_acceleration = Eigen::Vector3d(0.8, -0.5, 0.6);
  ref.base_angular_acceleration = Eigen::Vector3d(0.3, -0.4, 0.5);
  ref.joint_position = s.q;
  ref.joint_velocity = s.v.tail<kNumJoints>();
  const WbcOutput out = wbc.compute(s, ref);
  ASSERT_EQ(out.status, WbcStatus::Ok);
  const Eigen::Vector3d a = baseLinearAccelerationWorld(s, out.vdot);
  const Eigen::Vector3d al = baseAngularAccelerationWorld(s, out.vdot);
  std::printf("[frames] base lin acc error %.3g m/s², ang acc error %.3g rad/s²\n", (a - ref.base_acceleration).norm(),
              (al - ref.base_angular_acceleration).norm());
  EXPECT_LT((a - ref.base_acceleration).norm(), 0.05);
  EXPECT_LT((al - ref.base_angular_acceleration).norm(), 0.05);
  // Using R v̇_B alone (forgetting ω × v) would be off by more than the tracking error.
  EXPECT_GT((R * out.vdot.head<3>() - ref.base_acceleration).norm(), 1.5 * (a - ref.base_acceleration).norm());
  EXPECT_LT(eomResidual(dyn, s, out).norm(), 1e-8);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_LT(footAcceleration(dyn, s, out.vdot, leg).norm(), 1e-9);
}

// 2. Two stance feet (diagonal), two swing feet with a desired acceleration.
TEST(Wbc, SwingFeetTrackTheirAcceleration) {
  WholeBodyController wbc(model());
  const RigidBodyDynamics& dyn = wbc.dynamics();
  RobotState s = standingState();
  Lcg rng(11);
  for (int i = 0; i < kNv; ++i) s.v[i] = rng.uniform(-0.2, 0.2);  // drift terms matter
  const std::array<bool, kNumLegs> contact = {true, false, false, true};  // LF + RH stance
  WbcReference ref = holdReference(dyn, s, contact);
  // Swing feet: reference position/velocity = current, so a_des = a_ref exactly.
  for (int leg : {1, 2}) {
    Eigen::Matrix<double, 3, kNv> J;
    dyn.footJacobianWorld(s, leg, J);
    ref.foot_velocity[leg] = J * s.v;
  }
  ref.foot_acceleration[1] = Eigen::Vector3d(1.5, 0.5, 4.0);
  ref.foot_acceleration[2] = Eigen::Vector3d(-1.0, -0.3, 3.0);
  const WbcOutput out = wbc.compute(s, ref);
  ASSERT_EQ(out.qp_status, QpStatus::Optimal);
  for (int leg : {1, 2}) {
    const Eigen::Vector3d a = footAcceleration(dyn, s, out.vdot, leg);
    std::printf("[swing] leg %d desired (%.2f %.2f %.2f) achieved (%.4f %.4f %.4f) error %.3g\n", leg,
                ref.foot_acceleration[leg].x(), ref.foot_acceleration[leg].y(), ref.foot_acceleration[leg].z(), a.x(),
                a.y(), a.z(), (a - ref.foot_acceleration[leg]).norm());
    EXPECT_LT((a - ref.foot_acceleration[leg]).norm(), 0.05 * ref.foot_acceleration[leg].norm());
  }
  for (int leg : {0, 3}) EXPECT_LT(footAcceleration(dyn, s, out.vdot, leg).norm(), 1e-9);
  EXPECT_LT(eomResidual(dyn, s, out).norm(), 1e-8);
  expectFrictionHolds(out, contact, wbc.config().friction);
  const JointVector tau = impliedTorque(dyn, s, out);
  EXPECT_LE((tau.cwiseAbs() - wbc.torqueLimit()).maxCoeff(), 1e-6);
  EXPECT_LT((tau - out.torque).cwiseAbs().maxCoeff(), 1e-6);
  // The swing demand is what drives the swing legs: without it they would not accelerate like this.
  WbcReference still = ref;
  still.foot_acceleration[1].setZero();
  still.foot_acceleration[2].setZero();
  const WbcOutput out0 = wbc.compute(s, still);
  EXPECT_GT((footAcceleration(dyn, s, out0.vdot, 1) - ref.foot_acceleration[1]).norm(), 3.0);
}

// 3. An absurd base acceleration: the torque limits become active, QP Optimal.
TEST(Wbc, AbsurdDemandHitsTorqueLimits) {
  WholeBodyController wbc(model());
  const RigidBodyDynamics& dyn = wbc.dynamics();
  const RobotState s = standingState();
  WbcReference ref = holdReference(dyn, s, kAll);
  ref.base_acceleration = Eigen::Vector3d(0.0, 0.0, 200.0);
  const WbcOutput out = wbc.compute(s, ref);
  ASSERT_EQ(out.qp_status, QpStatus::Optimal);
  ASSERT_EQ(out.status, WbcStatus::Ok);
  const JointVector tau = impliedTorque(dyn, s, out);
  const JointVector& lim = wbc.torqueLimit();
  EXPECT_DOUBLE_EQ(lim[2], 80.0);
  int at_limit = 0;
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_LE(std::abs(out.torque[i]), lim[i] + 1e-6) << i;
    EXPECT_LE(std::abs(tau[i]), lim[i] + 1e-6) << i;
    if (std::abs(tau[i]) >= lim[i] - 1e-6) ++at_limit;
  }
  const double a = baseLinearAccelerationWorld(s, out.vdot).z();
  std::printf("[absurd] %d joints at the limit, |τ|max %.6f, achieved base acc z %.2f m/s², %d iterations\n", at_limit,
              tau.cwiseAbs().maxCoeff(), a, out.qp_iterations);
  EXPECT_GE(at_limit, 1);
  EXPECT_GT(a, 2.0);      // it does push up as hard as it can ...
  EXPECT_LT(a, 200.0);    // ... but cannot reach the demand
  EXPECT_LT(eomResidual(dyn, s, out).norm(), 1e-6);
  expectFrictionHolds(out, kAll, wbc.config().friction);
}

// 4. Fallback: an infeasible QP (frictionless ground and near-limp joints, yet
// the stance feet must not accelerate), and non-finite inputs.
TEST(Wbc, FallbackOnInfeasibleQp) {
  WbcConfig cfg;
  cfg.friction = 0.0;
  cfg.torque_limit = JointVector::Constant(0.5);
  WholeBodyController wbc(model(), cfg);
  const RigidBodyDynamics& dyn = wbc.dynamics();
  const RobotState s = standingState();
  const WbcReference ref = holdReference(dyn, s, kAll);
  const WbcOutput out = wbc.compute(s, ref);
  std::printf("[fallback] qp status %s, %d iterations\n", toString(out.qp_status), out.qp_iterations);
  EXPECT_EQ(out.status, WbcStatus::Fallback);
  EXPECT_EQ(out.qp_status, QpStatus::Infeasible);
  EXPECT_TRUE(out.torque.allFinite());
  EXPECT_EQ(out.vdot.norm(), 0.0);
  const JointVector expected = gravityCompensation(dyn, s, kAll).cwiseMax(-0.5).cwiseMin(0.5);
  EXPECT_LT((out.torque - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_DOUBLE_EQ(out.torque.cwiseAbs().maxCoeff(), 0.5);

  // The same situation with friction is fine.
  WbcConfig ok = cfg;
  ok.friction = 0.6;
  ok.torque_limit.reset();
  WholeBodyController wbc_ok(model(), ok);
  EXPECT_EQ(wbc_ok.compute(s, ref).status, WbcStatus::Ok);
}

TEST(Wbc, FallbackOnNonFiniteInput) {
  WholeBodyController wbc(model());
  const RigidBodyDynamics& dyn = wbc.dynamics();
  const RobotState s = standingState();
  const std::array<bool, kNumLegs> contact = {true, true, true, false};
  const WbcReference ref = holdReference(dyn, s, contact);
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // NaN velocity: gravity compensation at the measured pose for the 3-foot stance.
  RobotState bad = s;
  bad.v[4] = nan;
  WbcOutput out = wbc.compute(bad, ref);
  EXPECT_EQ(out.status, WbcStatus::Fallback);
  EXPECT_EQ(out.qp_status, QpStatus::InvalidInput);
  ASSERT_TRUE(out.torque.allFinite());
  const JointVector g3 = gravityCompensation(dyn, s, contact);
  EXPECT_LT((out.torque - g3).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(g3.cwiseAbs().maxCoeff(), 5.0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& f : out.force) sum += f;
  EXPECT_NEAR(sum.z(), dyn.totalMass() * 9.81, 1e-6);
  EXPECT_EQ(out.force[3].norm(), 0.0);

  // NaN joint angle: the reference pose is used.
  bad = s;
  bad.q[1] = nan;
  out = wbc.compute(bad, ref);
  EXPECT_EQ(out.status, WbcStatus::Fallback);
  EXPECT_LT((out.torque - g3).cwiseAbs().maxCoeff(), 1e-12);

  // NaN in both: zero torques, still defined.
  WbcReference bad_ref = ref;
  bad_ref.joint_position[0] = nan;
  out = wbc.compute(bad, bad_ref);
  EXPECT_EQ(out.status, WbcStatus::Fallback);
  EXPECT_EQ(out.torque.norm(), 0.0);

  // NaN only in the reference: the QP rejects it.
  bad_ref = ref;
  bad_ref.base_acceleration.x() = nan;
  out = wbc.compute(s, bad_ref);
  EXPECT_EQ(out.status, WbcStatus::Fallback);
  EXPECT_EQ(out.qp_status, QpStatus::InvalidInput);
  EXPECT_LT((out.torque - g3).cwiseAbs().maxCoeff(), 1e-12);

  // And the controller is not poisoned afterwards.
  EXPECT_EQ(wbc.compute(s, ref).status, WbcStatus::Ok);
}

// No heap allocation in compute() after construction, for any contact set;
// the output depends only on the inputs (not on the call history).
TEST(Wbc, NoAllocationAndDeterministic) {
  WholeBodyController a(model());
  WholeBodyController b(model());
  const RigidBodyDynamics& dyn = a.dynamics();
  RobotState s = standingState();
  Lcg rng(5);
  for (int i = 0; i < kNv; ++i) s.v[i] = rng.uniform(-0.3, 0.3);
  std::array<WbcReference, 16> refs;
  for (int m = 0; m < 16; ++m) {
    std::array<bool, kNumLegs> c;
    for (int leg = 0; leg < kNumLegs; ++leg) c[leg] = (m >> leg) & 1;
    refs[m] = holdReference(dyn, s, c);
    refs[m].base_acceleration = Eigen::Vector3d(0.2, 0.1, 0.5);
  }
  // compute() itself must not allocate. engine/qp's DenseQpSolver currently
  // allocates temporaries inside solve() (see the report), so the count is
  // compared with a bare solve of the very same problem on a warmed solver.
  WbcOutput outs[16];
  long wbc_total = 0, qp_total = 0;
  for (int m = 0; m < 16; ++m) {
    allocation_counter::start();
    outs[m] = a.compute(s, refs[m]);
    const long wbc_allocs = allocation_counter::stop();
    const QpProblem copy = a.lastProblem();
    DenseQpSolver qs;
    QpResult qr;
    qs.solve(copy, qr, a.config().qp);  // sizes its workspaces
    allocation_counter::start();
    qs.solve(copy, qr, a.config().qp);
    const long qp_allocs = allocation_counter::stop();
    EXPECT_EQ(wbc_allocs, qp_allocs) << "contact mask " << m;
    EXPECT_EQ(qr.iterations, outs[m].qp_iterations);
    wbc_total += wbc_allocs;
    qp_total += qp_allocs;
  }
  std::printf("[alloc] 16 compute() calls: %ld heap allocations, %ld of them inside DenseQpSolver::solve\n", wbc_total,
              qp_total);
  // The fallback path (no QP) allocates nothing at all.
  {
    RobotState nan_state = s;
    nan_state.v[0] = std::numeric_limits<double>::quiet_NaN();
    allocation_counter::start();
    const WbcOutput fb = a.compute(nan_state, refs[15]);
    EXPECT_EQ(allocation_counter::stop(), 0);
    EXPECT_EQ(fb.status, WbcStatus::Fallback);
  }
  // The counter works: an allocation is seen.
  allocation_counter::start();
  void* volatile probe = std::malloc(64);
  const long probed = allocation_counter::stop();
  std::free(probe);
  EXPECT_EQ(probed, 1);
  int ok = 0;
  for (int m = 0; m < 16; ++m) ok += outs[m].status == WbcStatus::Ok;
  EXPECT_EQ(ok, 16);
  // b has a different history (reverse order, then a NaN) before the same call.
  for (int m = 15; m >= 0; --m) (void)b.compute(s, refs[m]);
  RobotState bad = s;
  bad.q[0] = std::numeric_limits<double>::quiet_NaN();
  (void)b.compute(bad, refs[15]);
  for (int m = 0; m < 16; ++m) {
    const WbcOutput o = b.compute(s, refs[m]);
    EXPECT_EQ(std::memcmp(o.torque.data(), outs[m].torque.data(), sizeof(double) * kNumJoints), 0) << m;
    EXPECT_EQ(std::memcmp(o.vdot.data(), outs[m].vdot.data(), sizeof(double) * kNv), 0) << m;
    EXPECT_EQ(o.qp_iterations, outs[m].qp_iterations);
  }
}

// ---- 5. closed loop against ODE -------------------------------------------------

namespace {

Scenario flatStand() {
  std::ostringstream t;
  t << "name: wbc_stand\nrobot: " << kUrdf << "\nduration: 3\nseed: 1\n"
    << "terrain:\n  friction: 0.8\n  features:\n    - {type: plane, height: 0.0}\n"
    << "initial: {base_position: [0, 0, " << kStandHeight << "], base_rpy_deg: [0, 0, 0], posture: stand}\n"
    << "commands: [{t: 0, base_height: " << kStandHeight << "}]\n";
  return parseScenario("inline.yaml", t.str());
}

RobotState measure(const World& w) {
  const BaseState b = w.base();
  RobotState s;
  s.position = b.position;
  s.orientation = b.orientation;
  s.q = w.jointPositions();
  const Eigen::Matrix3d R = b.orientation.toRotationMatrix();
  s.v.head<3>() = R.transpose() * b.linear_velocity;
  s.v.segment<3>(3) = R.transpose() * b.angular_velocity;
  s.v.tail<kNumJoints>() = w.jointVelocities();
  return s;
}

double tiltDeg(const RobotState& s) {
  const double c = std::clamp(s.orientation.toRotationMatrix()(2, 2), -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

struct LoopResult {
  double initial_height = 0, final_height = 0, final_tilt = 0, max_tilt = 0, min_height = 1e9, max_height_dev = 0;
  double max_lateral = 0, final_lateral = 0;
  int fallbacks = 0, cycles = 0, max_iterations = 0;
  bool trunk_contact = false, feet_down_at_end = false;
};

LoopResult runClosedLoop(double push_force_y, double push_start, double push_duration, bool use_wbc = true) {
  const Scenario sc = flatStand();
  const RobotModel m = loadRobotModel(sc.robot);
  World world(m, sc);
  WholeBodyController wbc(m);
  const RobotState s0 = measure(world);
  const WbcReference ref = holdReference(wbc.dynamics(), s0, kAll);
  const Time dt = periodFromRate(sc.timing.physics.rate_hz);
  const int substeps = static_cast<int>(periodFromRate(400.0) / dt);
  EXPECT_EQ(substeps, 5);
  LoopResult r;
  r.initial_height = s0.position.z();
  const int cycles = 3 * 400;
  Time t = 0;
  for (int k = 0; k < cycles; ++k) {
    const RobotState s = measure(world);
    const WbcOutput out = wbc.compute(s, ref);
    r.fallbacks += out.status != WbcStatus::Ok;
    r.max_iterations = std::max(r.max_iterations, out.qp_iterations);
    DriveCommand cmd;
    cmd.torque = use_wbc ? out.torque : JointVector::Zero();
    cmd.position = s.q;
    cmd.velocity = s.v.tail<kNumJoints>();
    cmd.kd = JointVector::Constant(1.0);
    for (int j = 0; j < substeps; ++j) {
      const double ts = toSeconds(t);
      const bool push = ts >= push_start && ts < push_start + push_duration;
      WorldEffects fx;
      if (push) fx.base_force = Eigen::Vector3d(0.0, push_force_y, 0.0);
      world.step(cmd, fx, dt);
      r.trunk_contact = r.trunk_contact || world.trunkContact();
      t += dt;
    }
    const RobotState after = measure(world);
    r.min_height = std::min(r.min_height, after.position.z());
    r.max_height_dev = std::max(r.max_height_dev, std::abs(after.position.z() - r.initial_height));
    r.max_tilt = std::max(r.max_tilt, tiltDeg(after));
    r.max_lateral = std::max(r.max_lateral, std::abs(after.position.y() - s0.position.y()));
    ++r.cycles;
  }
  const RobotState end = measure(world);
  r.final_height = end.position.z();
  r.final_tilt = tiltDeg(end);
  r.final_lateral = end.position.y() - s0.position.y();
  r.feet_down_at_end = true;
  for (bool c : world.footContact()) r.feet_down_at_end = r.feet_down_at_end && c;
  return r;
}

void print(const char* name, const LoopResult& r) {
  std::printf("[%s] %d cycles, %d fallbacks, max qp iterations %d; height %.6f -> %.6f (max dev %.3g, min %.6f); "
              "tilt final %.3g° max %.3g°; lateral max %.4g final %.3g m\n",
              name, r.cycles, r.fallbacks, r.max_iterations, r.initial_height, r.final_height, r.max_height_dev,
              r.min_height, r.final_tilt, r.max_tilt, r.max_lateral, r.final_lateral);
}

}  // namespace

TEST(WbcClosedLoop, StandsOnFlatGround) {
  const LoopResult r = runClosedLoop(0.0, 0.0, 0.0);
  print("closed loop", r);
  EXPECT_EQ(r.fallbacks, 0);
  EXPECT_NEAR(r.final_height, r.initial_height, 0.01);
  EXPECT_LT(r.max_height_dev, 0.01);
  EXPECT_LT(r.final_tilt, 2.0);
  EXPECT_FALSE(r.trunk_contact);
  EXPECT_TRUE(r.feet_down_at_end);
}

// The closed-loop checks can fail: without the WBC torques the robot collapses.
TEST(WbcClosedLoop, CollapsesWithoutTheController) {
  const LoopResult r = runClosedLoop(0.0, 0.0, 0.0, false);
  print("no wbc", r);
  EXPECT_GT(r.max_height_dev, 0.05);
}

TEST(WbcClosedLoop, RecoversFromALateralPush) {
  const LoopResult r = runClosedLoop(100.0, 1.0, 0.2);
  print("push", r);
  EXPECT_EQ(r.fallbacks, 0);
  EXPECT_NEAR(r.final_height, r.initial_height, 0.02);
  EXPECT_GT(r.min_height, r.initial_height - 0.05);  // never close to falling
  EXPECT_LT(r.max_tilt, 10.0);
  EXPECT_LT(r.final_tilt, 2.0);
  EXPECT_FALSE(r.trunk_contact);
  EXPECT_TRUE(r.feet_down_at_end);
  EXPECT_GT(r.max_lateral, 0.002);  // the push did move it ...
  EXPECT_LT(std::abs(r.final_lateral), 0.5 * r.max_lateral + 0.005);  // ... and it came back
}
