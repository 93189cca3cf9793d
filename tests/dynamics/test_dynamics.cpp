// Floating-base rigid-body dynamics (engine/dynamics/rigid_body.hpp): the mass
// matrix against kinetic energy computed independently from the kinematics,
// RNEA against CRBA, free fall, gravity torques against staticTorques, foot
// Jacobians and drift against finite differences, and conservation of momentum
// and energy in free flight.
#include <gtest/gtest.h>

#include "engine/core/rng.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <vector>

#include "engine/dynamics/rigid_body.hpp"
#include "engine/robot/kinematics.hpp"

using namespace terrace;

namespace {

const std::string kUrdf = std::string(TERRACE_SOURCE_DIR) + "/scenarios/robots/quadruped.urdf";

const RobotModel& model() {
  static const RobotModel m = loadRobotModel(kUrdf);
  return m;
}

// The project's own seeded generator (engine/core/rng.hpp).
using Lcg = terrace::Rng;

RobotState randomState(Lcg& rng, double vel_scale = 1.0) {
  RobotState s;
  for (int k = 0; k < 3; ++k) s.position[k] = rng.uniform(-1.0, 1.0);
  Eigen::Vector4d c;
  for (int k = 0; k < 4; ++k) c[k] = rng.uniform(-1.0, 1.0);
  s.orientation = Eigen::Quaterniond(c[0], c[1], c[2], c[3]).normalized();
  for (int i = 0; i < kNumJoints; ++i) s.q[i] = rng.uniform(-1.2, 1.2);
  for (int i = 0; i < kNv; ++i) s.v[i] = vel_scale * rng.uniform(-1.0, 1.0);
  return s;
}

GenVector randomGen(Lcg& rng, double scale) {
  GenVector v;
  for (int i = 0; i < kNv; ++i) v[i] = scale * rng.uniform(-1.0, 1.0);
  return v;
}

// World-frame link poses straight from the kinematics module.
void worldLinkPoses(const RobotState& s, std::vector<Eigen::Isometry3d>& T) {
  linkPoses(model(), s.q, T);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = s.orientation.normalized().toRotationMatrix();
  base.translation() = s.position;
  for (auto& t : T) t = base * t;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& A) {  // of the antisymmetric part
  return 0.5 * Eigen::Vector3d(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1));
}

}  // namespace

TEST(RigidBody, TreeFromTheModel) {
  const RigidBodyDynamics dyn(model());
  EXPECT_EQ(dyn.numBodies(), 13);  // trunk + 12 leg links; feet and imu merged
  EXPECT_NEAR(dyn.totalMass(), 38.8, 1e-12);
  EXPECT_NEAR(dyn.totalMass(), model().total_mass, 1e-12);
}

// 1. M is symmetric positive definite.
TEST(RigidBody, MassMatrixSymmetricPositiveDefinite) {
  const RigidBodyDynamics dyn(model());
  Lcg rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const RobotState s = randomState(rng);
    GenMatrix M;
    dyn.massMatrix(s, M);
    EXPECT_EQ((M - M.transpose()).cwiseAbs().maxCoeff(), 0.0);
    const Eigen::SelfAdjointEigenSolver<GenMatrix> es(M);
    EXPECT_GT(es.eigenvalues().minCoeff(), 1e-6) << "trial " << trial;
    // The translational block is the total mass.
    EXPECT_LT((M.block<3, 3>(0, 0) - 38.8 * Eigen::Matrix3d::Identity()).norm(), 1e-12);
  }
}

// 2. ½ vᵀ M v equals the sum of link kinetic energies from finite-differenced link poses.
TEST(RigidBody, KineticEnergyMatchesLinkSum) {
  const RigidBodyDynamics dyn(model());
  const RobotModel& m = model();
  Lcg rng(2);
  constexpr double eps = 1e-5;
  for (int trial = 0; trial < 10; ++trial) {
    const RobotState s = randomState(rng, 2.0);
    GenMatrix M;
    dyn.massMatrix(s, M);
    const double ke_crba = 0.5 * s.v.dot(M * s.v);

    RobotState sp, sm;
    integrate(s, s.v, eps, sp);
    integrate(s, s.v, -eps, sm);
    std::vector<Eigen::Isometry3d> T, Tp, Tm;
    worldLinkPoses(s, T);
    worldLinkPoses(sp, Tp);
    worldLinkPoses(sm, Tm);
    double ke_links = 0.0;
    int massive = 0;
    for (std::size_t l = 0; l < m.links.size(); ++l) {
      const RobotLink& L = m.links[l];
      if (L.mass <= 0.0) continue;
      ++massive;
      const Eigen::Vector3d vc = (Tp[l] * L.com - Tm[l] * L.com) / (2.0 * eps);
      const Eigen::Vector3d w = vee(Tp[l].linear() * Tm[l].linear().transpose()) / (2.0 * eps);  // world
      const Eigen::Matrix3d Iw = T[l].linear() * L.inertia * T[l].linear().transpose();
      ke_links += 0.5 * L.mass * vc.squaredNorm() + 0.5 * w.dot(Iw * w);
    }
    EXPECT_EQ(massive, 13);
    EXPECT_GT(ke_crba, 0.1);
    EXPECT_NEAR(ke_crba, ke_links, 1e-6 * ke_links) << "trial " << trial;
  }
}

// 3. RNEA with v̇ equals M v̇ + h.
TEST(RigidBody, InverseDynamicsEqualsMassMatrixPlusBias) {
  const RigidBodyDynamics dyn(model());
  Lcg rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const RobotState s = randomState(rng, 3.0);
    const GenVector vdot = randomGen(rng, 10.0);
    Eigen::Vector3d g;
    g.x() = rng.uniform(-2, 2);
    g.y() = rng.uniform(-2, 2);
    g.z() = rng.uniform(-12, -5);
    GenMatrix M;
    GenVector h, tau;
    dyn.massMatrix(s, M);
    dyn.nonlinearEffects(s, g, h);
    dyn.inverseDynamics(s, vdot, g, tau);
    const GenVector expect = M * vdot + h;
    EXPECT_LT((tau - expect).norm(), 1e-10 * (1.0 + expect.norm())) << "trial " << trial;
  }
}

// Forward and inverse dynamics are inverses: ID(FD(τ)) = Sᵀ τ.
TEST(RigidBody, ForwardInverseRoundTrip) {
  const RigidBodyDynamics dyn(model());
  Lcg rng(33);
  for (int trial = 0; trial < 10; ++trial) {
    const RobotState s = randomState(rng, 2.0);
    JointVector tau;
    for (int i = 0; i < kNumJoints; ++i) tau[i] = rng.uniform(-40, 40);
    GenVector vdot, gen;
    dyn.forwardDynamics(s, tau, kGravity, vdot);
    dyn.inverseDynamics(s, vdot, kGravity, gen);
    EXPECT_LT(gen.head<6>().norm(), 1e-9);
    EXPECT_LT((gen.tail<kNumJoints>() - tau).norm(), 1e-9);
  }
}

// 4. Free fall from rest: everything accelerates with g, nothing rotates.
TEST(RigidBody, FreeFallFromRest) {
  const RigidBodyDynamics dyn(model());
  Lcg rng(4);
  for (int trial = 0; trial < 10; ++trial) {
    RobotState s = randomState(rng);
    s.v.setZero();
    GenVector vdot;
    dyn.forwardDynamics(s, JointVector::Zero(), kGravity, vdot);
    const Eigen::Vector3d g_base = s.orientation.toRotationMatrix().transpose() * kGravity;
    EXPECT_LT((vdot.head<3>() - g_base).norm(), 1e-10) << "trial " << trial;
    EXPECT_LT(vdot.tail<kNv - 3>().norm(), 1e-10) << "trial " << trial;
  }
}

// 5. At rest with the base held, the joint rows of h are the holding torques:
//    M·0 + h = Sᵀτ  =>  τ_hold = h_joints = +staticTorques(q, Rᵀ g, 0).
//    (staticTorques is documented as "the torques that hold the legs' weight",
//    i.e. −Σ J_comᵀ m g, which is exactly the gravity part of h.)
TEST(RigidBody, GravityTorquesMatchStaticTorques) {
  const RigidBodyDynamics dyn(model());
  Lcg rng(5);
  const std::array<Vec3, kNumLegs> no_push{};
  for (int trial = 0; trial < 10; ++trial) {
    RobotState s = randomState(rng);
    s.v.setZero();
    GenVector h;
    dyn.nonlinearEffects(s, kGravity, h);
    const Eigen::Vector3d g_base = s.orientation.toRotationMatrix().transpose() * kGravity;
    const JointVector st = staticTorques(model(), s.q, g_base, no_push);
    EXPECT_GT(st.norm(), 1.0);
    EXPECT_LT((h.tail<kNumJoints>() - st).norm(), 1e-10) << "trial " << trial;
    // Base rows: the weight of the whole robot, [−m Rᵀg; −c × m Rᵀg].
    const Eigen::Vector3d c = dyn.comInBase(s.q);
    EXPECT_LT((h.head<3>() + 38.8 * g_base).norm(), 1e-10);
    EXPECT_LT((h.segment<3>(3) + c.cross(38.8 * g_base)).norm(), 1e-10);
  }
}

// 6. Foot Jacobian and drift against finite differences along integrate().
TEST(RigidBody, FootJacobianAndDriftMatchFiniteDifferences) {
  const RigidBodyDynamics dyn(model());
  Lcg rng(6);
  constexpr double eps = 1e-5;
  for (int trial = 0; trial < 10; ++trial) {
    const RobotState s = randomState(rng, 2.0);
    RobotState sp, sm;
    integrate(s, s.v, eps, sp);
    integrate(s, s.v, -eps, sm);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      Eigen::Matrix<double, 3, kNv> J, Jp, Jm;
      dyn.footJacobianWorld(s, leg, J);
      dyn.footJacobianWorld(sp, leg, Jp);
      dyn.footJacobianWorld(sm, leg, Jm);
      const Eigen::Vector3d vel_fd = (dyn.footPositionWorld(sp, leg) - dyn.footPositionWorld(sm, leg)) / (2 * eps);
      const Eigen::Vector3d vel = J * s.v;
      EXPECT_LT((vel - vel_fd).norm(), 1e-5 * (1.0 + vel.norm())) << "trial " << trial << " leg " << leg;
      const Eigen::Vector3d drift_fd = (Jp * s.v - Jm * s.v) / (2 * eps);
      const Eigen::Vector3d drift = dyn.footDriftWorld(s, leg);
      EXPECT_GT(drift.norm(), 1e-3);
      EXPECT_LT((drift - drift_fd).norm(), 1e-5 * (1.0 + drift.norm())) << "trial " << trial << " leg " << leg;
    }
  }
}

// The world Jacobian agrees with the kinematics module's base-frame leg Jacobian and foot position.
TEST(RigidBody, FootJacobianAgreesWithKinematics) {
  const RigidBodyDynamics dyn(model());
  Lcg rng(66);
  for (int trial = 0; trial < 5; ++trial) {
    RobotState s = randomState(rng);
    const Eigen::Matrix3d R = s.orientation.toRotationMatrix();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      Eigen::Matrix<double, 3, kNv> J;
      dyn.footJacobianWorld(s, leg, J);
      EXPECT_LT((J.block<3, 3>(0, 6 + 3 * leg) - R * footJacobian(model(), s.q, leg)).norm(), 1e-12);
      EXPECT_LT((dyn.footPositionWorld(s, leg) - (s.position + R * footPosition(model(), s.q, leg))).norm(), 1e-12);
      // Columns of the other legs are zero.
      for (int other = 0; other < kNumLegs; ++other)
        if (other != leg) {
          EXPECT_EQ((J.block<3, 3>(0, 6 + 3 * other).norm()), 0.0);
        }
    }
  }
}

namespace {

// RK4 on the embedded state (p, quaternion coefficients, q, v):
// ṗ = R v_B, q̇uat = ½ quat ⊗ (0, ω_B), q̇ = q̇, v̇ = forwardDynamics.
struct Deriv {
  Eigen::Vector3d dp;
  Eigen::Vector4d dquat;  // (x, y, z, w) as Eigen's coeffs()
  JointVector dq;
  GenVector dv;
};

Deriv derivative(const RigidBodyDynamics& dyn, const RobotState& s, const Eigen::Vector3d& g) {
  Deriv d;
  d.dp = s.orientation.normalized().toRotationMatrix() * s.v.head<3>();
  const Eigen::Vector3d w = s.v.segment<3>(3);
  const Eigen::Quaterniond dq = s.orientation * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  d.dquat = 0.5 * dq.coeffs();
  d.dq = s.v.tail<kNumJoints>();
  dyn.forwardDynamics(s, JointVector::Zero(), g, d.dv);
  return d;
}

RobotState step(const RobotState& s, const Deriv& d, double h) {
  RobotState o;
  o.position = s.position + h * d.dp;
  o.orientation.coeffs() = s.orientation.coeffs() + h * d.dquat;
  o.q = s.q + h * d.dq;
  o.v = s.v + h * d.dv;
  return o;
}

RobotState rk4(const RigidBodyDynamics& dyn, const RobotState& s, double h, const Eigen::Vector3d& g) {
  const Deriv k1 = derivative(dyn, s, g);
  const Deriv k2 = derivative(dyn, step(s, k1, h / 2), g);
  const Deriv k3 = derivative(dyn, step(s, k2, h / 2), g);
  const Deriv k4 = derivative(dyn, step(s, k3, h), g);
  Deriv k;
  k.dp = (k1.dp + 2 * k2.dp + 2 * k3.dp + k4.dp) / 6;
  k.dquat = (k1.dquat + 2 * k2.dquat + 2 * k3.dquat + k4.dquat) / 6;
  k.dq = (k1.dq + 2 * k2.dq + 2 * k3.dq + k4.dq) / 6;
  k.dv = (k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv) / 6;
  RobotState o = step(s, k, h);
  o.orientation.normalize();
  return o;
}

struct Invariants {
  Eigen::Vector3d linear, angular;  // world frame, angular about the world origin
  double energy;
};

Invariants invariants(const RigidBodyDynamics& dyn, const RobotState& s) {
  GenMatrix M;
  dyn.massMatrix(s, M);
  const GenVector Mv = M * s.v;  // base rows: [linear; angular about the base origin], base axes
  const Eigen::Matrix3d R = s.orientation.toRotationMatrix();
  Invariants inv;
  inv.linear = R * Mv.head<3>();
  inv.angular = R * Mv.segment<3>(3) + s.position.cross(inv.linear);
  inv.energy = 0.5 * s.v.dot(Mv);
  return inv;
}

}  // namespace

// 7. Free flight (no gravity, no torques): momentum and energy are conserved.
TEST(RigidBody, FreeFlightConservesMomentumAndEnergy) {
  const RigidBodyDynamics dyn(model());
  Lcg rng(7);
  RobotState s = randomState(rng, 2.0);
  const Invariants i0 = invariants(dyn, s);
  ASSERT_GT(i0.linear.norm(), 1.0);
  ASSERT_GT(i0.angular.norm(), 1.0);
  const Eigen::Vector3d q0 = s.q.head<3>();
  for (int k = 0; k < 1000; ++k) s = rk4(dyn, s, 1e-4, Eigen::Vector3d::Zero());
  const Invariants i1 = invariants(dyn, s);
  EXPECT_GT((s.q.head<3>() - q0).norm(), 1e-3);  // it did move
  EXPECT_LT((i1.linear - i0.linear).norm() / i0.linear.norm(), 1e-6);
  EXPECT_LT((i1.angular - i0.angular).norm() / i0.angular.norm(), 1e-6);
  EXPECT_LT(std::abs(i1.energy - i0.energy) / i0.energy, 1e-6);
  std::printf("free flight drift: linear %.3e angular %.3e energy %.3e (relative)\n",
              (i1.linear - i0.linear).norm() / i0.linear.norm(),
              (i1.angular - i0.angular).norm() / i0.angular.norm(), std::abs(i1.energy - i0.energy) / i0.energy);
}

// With gravity on, energy (kinetic + potential) is conserved too, and the COM falls with g.
TEST(RigidBody, BallisticFlightConservesTotalEnergy) {
  const RigidBodyDynamics dyn(model());
  Lcg rng(77);
  RobotState s = randomState(rng, 2.0);
  auto total = [&](const RobotState& st) {
    return invariants(dyn, st).energy - dyn.totalMass() * kGravity.dot(dyn.centerOfMassWorld(st));
  };
  const double e0 = total(s);
  const Eigen::Vector3d c0 = dyn.centerOfMassWorld(s);
  const Eigen::Vector3d cv0 = invariants(dyn, s).linear / dyn.totalMass();
  constexpr int kSteps = 1000;
  constexpr double h = 1e-4;
  for (int k = 0; k < kSteps; ++k) s = rk4(dyn, s, h, kGravity);
  const double t = kSteps * h;
  EXPECT_LT(std::abs(total(s) - e0) / std::abs(e0), 1e-6);
  EXPECT_LT((dyn.centerOfMassWorld(s) - (c0 + cv0 * t + 0.5 * kGravity * t * t)).norm(), 1e-8);
}

// integrate() follows the body twist: constant v gives straight-line joint motion and
// a base pose T exp(t ξ) (two half steps equal one full step).
TEST(RigidBody, IntegrateIsTheExponentialMap) {
  Lcg rng(8);
  for (int trial = 0; trial < 5; ++trial) {
    const RobotState s = randomState(rng, 3.0);
    RobotState a, b;
    integrate(s, s.v, 0.2, a);
    integrate(s, s.v, 0.1, b);
    integrate(b, s.v, 0.1, b);  // aliasing allowed
    EXPECT_LT((a.position - b.position).norm(), 1e-12);
    EXPECT_LT(a.orientation.angularDistance(b.orientation), 1e-12);
    EXPECT_LT((a.q - b.q).norm(), 1e-12);
    EXPECT_NEAR(a.orientation.norm(), 1.0, 1e-15);
    // A pure rotation leaves the base origin where it is; a pure body-x velocity moves along R e_x.
    GenVector w = GenVector::Zero();
    w.segment<3>(3) = s.v.segment<3>(3);
    integrate(s, w, 0.3, a);
    EXPECT_LT((a.position - s.position).norm(), 1e-15);
    GenVector vx = GenVector::Zero();
    vx[0] = 2.0;
    integrate(s, vx, 0.5, a);
    EXPECT_LT((a.position - (s.position + s.orientation.toRotationMatrix().col(0))).norm(), 1e-14);
  }
}

// 8. Composite inertia at the nominal stance.
TEST(RigidBody, CompositeInertiaAtStance) {
  const RigidBodyDynamics dyn(model());
  const JointVector q = standingJoints(model(), 0.48);
  const Eigen::Matrix3d I = dyn.compositeInertiaBase(q);
  EXPECT_LT((I - I.transpose()).norm(), 1e-14);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  EXPECT_GT(I.trace(), model().links[0].inertia.trace());
  const Eigen::Vector3d c = dyn.comInBase(q);
  std::printf("stance COM in base: %.6f %.6f %.6f\n", c.x(), c.y(), c.z());
  // Left/right mirror symmetry puts the COM on the sagittal plane.
  EXPECT_LT(std::abs(c.y()), 1e-9);
  // Fore/aft there is no symmetry: all four knees point backwards (knee behind
  // the hip-foot line), so each thigh and shank hangs behind its hip. With the
  // feet below the HFE joints at 0.45 m the knee is sqrt(0.3² − 0.225²) = 0.198 m
  // behind the hip; thigh COM x = −0.099 (2 kg), shank COM x = −0.198·(1 − 0.13/0.3)
  // (0.6 kg): c_x = 4 (2·(−0.099) + 0.6·(−0.1123)) / 38.8 = −0.0274 m, not |x| < 1 cm.
  const double knee = std::sqrt(0.3 * 0.3 - 0.225 * 0.225);
  const double cx = 4.0 * (2.0 * (-0.5 * knee) + 0.6 * (-knee * (1.0 - 0.13 / 0.3))) / 38.8;
  EXPECT_NEAR(c.x(), cx, 1e-6);
  EXPECT_LT(std::abs(c.x()), 0.03);
  EXPECT_LT(c.z(), 0.0);  // the legs hang below the trunk
  // Independently from the link poses: COM and inertia about it.
  const RobotModel& m = model();
  std::vector<Eigen::Isometry3d> T;
  linkPoses(m, q, T);
  Eigen::Vector3d c_ref = Eigen::Vector3d::Zero();
  for (std::size_t l = 0; l < m.links.size(); ++l) c_ref += m.links[l].mass * (T[l] * m.links[l].com);
  c_ref /= m.total_mass;
  Eigen::Matrix3d I_ref = Eigen::Matrix3d::Zero();
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    const RobotLink& L = m.links[l];
    const Eigen::Vector3d d = T[l] * L.com - c_ref;
    I_ref += T[l].linear() * L.inertia * T[l].linear().transpose() +
             L.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  EXPECT_LT((c - c_ref).norm(), 1e-12);
  EXPECT_LT((I - I_ref).norm(), 1e-12);
  // The MPC model: with the whole robot moving as one body (q̇ = 0), M's base block is
  // that single rigid body's inertia.
  RobotState s;
  s.q = q;
  GenMatrix M;
  dyn.massMatrix(s, M);
  const Eigen::Matrix3d Sc = spatial::skew(c);
  EXPECT_LT((M.block<3, 3>(3, 3) - (I - 38.8 * Sc * Sc)).norm(), 1e-12);
}

// Determinism: the same inputs give bit-identical outputs, also after other calls.
TEST(RigidBody, BitIdenticalRepeats) {
  const RigidBodyDynamics dyn(model());
  Lcg rng(9);
  const RobotState s = randomState(rng, 2.0);
  GenVector a, b;
  dyn.forwardDynamics(s, JointVector::Constant(3.0), kGravity, a);
  const RobotState other = randomState(rng, 2.0);
  GenVector tmp;
  dyn.forwardDynamics(other, JointVector::Zero(), kGravity, tmp);
  dyn.forwardDynamics(s, JointVector::Constant(3.0), kGravity, b);
  EXPECT_EQ(a, b);
}
