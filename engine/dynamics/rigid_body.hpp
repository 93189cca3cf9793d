#pragma once
// Floating-base rigid-body dynamics of the robot model (Featherstone, "Rigid
// Body Dynamics Algorithms": RNEA, CRBA), shared by the whole-body controller
// and the MPC.
//
// Conventions (keep them; callers depend on them):
//  * Generalized position: base position p (world), base orientation R
//    (world <- base), joint angles q (12, canonical LF,RF,LH,RH x HAA,HFE,KFE).
//  * Generalized velocity v (18) = [v_B (3), ω_B (3), q̇ (12)]: v_B is the
//    velocity of the base-frame origin and ω_B the base angular velocity, both
//    expressed in the BASE frame (Pinocchio free-flyer, LOCAL convention).
//    So ṗ = R v_B and Ṙ = R [ω_B]×; v̇ is the time derivative of these
//    components, i.e. p̈ = R (v̇_B + ω_B × v_B).
//  * Equations of motion:  M(q) v̇ + h(q, v) = Sᵀ τ + Σ_i J_iᵀ f_i,
//    S = [0_{12x6} I_12], f_i a WORLD-frame force applied at foot point i and
//    J_i (3x18) the Jacobian of foot i's world-frame velocity, ṗ_i = J_i v.
//    The base rows of a generalized force are [force; moment about the base
//    origin], both in base axes.
//  * h contains Coriolis, centrifugal and gravity terms: at rest with the base
//    held, the joint rows of h are the torques that HOLD the legs against
//    gravity, h_joints = +staticTorques(model, q, Rᵀ g, {0}) (kinematics.hpp).
//  * Gravity g_world is passed explicitly; kGravity = (0, 0, -9.81).
//  * The orientation quaternion is normalised before use.
//
// The tree is built once from RobotModel: one body per revolute joint plus the
// base; links on fixed joints (feet, imu_link) are merged into their parent
// body. All working buffers live inside the object (mutable), so the const
// methods allocate nothing, and one object must not be used concurrently
// (each task owns its own; the MPC and perception may run on worker threads,
// engine/core/engine.hpp). Every result is a deterministic function of
// its inputs.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "engine/dynamics/spatial.hpp"
#include "engine/robot/robot_model.hpp"

namespace terrace {

constexpr int kNv = 18;
using GenVector = Eigen::Matrix<double, kNv, 1>;
using GenMatrix = Eigen::Matrix<double, kNv, kNv>;
inline const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

struct RobotState {  // the stack's view of the robot
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  JointVector q = JointVector::Zero();
  GenVector v = GenVector::Zero();
};

class RigidBodyDynamics {
 public:
  // Throws RobotModelError for a revolute joint outside the canonical 12.
  explicit RigidBodyDynamics(const RobotModel& model);

  // Joint-space inertia matrix by the composite-rigid-body algorithm; exactly symmetric.
  void massMatrix(const RobotState& s, GenMatrix& M) const;
  // h(q, v) = RNEA with v̇ = 0: Coriolis, centrifugal and gravity terms.
  void nonlinearEffects(const RobotState& s, const Eigen::Vector3d& g_world, GenVector& h) const;
  // RNEA: M v̇ + h (the generalized force, base rows included).
  void inverseDynamics(const RobotState& s, const GenVector& vdot, const Eigen::Vector3d& g_world,
                       GenVector& tau) const;
  // v̇ = M⁻¹ (Sᵀ τ − h), LDLT of M.
  void forwardDynamics(const RobotState& s, const JointVector& tau, const Eigen::Vector3d& g_world,
                       GenVector& vdot) const;

  Eigen::Vector3d footPositionWorld(const RobotState& s, int leg) const;
  // ṗ_foot,world = J v.
  void footJacobianWorld(const RobotState& s, int leg, Eigen::Matrix<double, 3, kNv>& J) const;
  // J̇ v, so that p̈_foot,world = J v̇ + J̇ v.
  Eigen::Vector3d footDriftWorld(const RobotState& s, int leg) const;

  double totalMass() const { return total_mass_; }
  Eigen::Vector3d centerOfMassWorld(const RobotState& s) const;
  // Whole-robot rotational inertia about the COM, base axes, at joint config q.
  Eigen::Matrix3d compositeInertiaBase(const JointVector& q) const;
  // Centre of mass in the base frame.
  Eigen::Vector3d comInBase(const JointVector& q) const;

  int numBodies() const { return static_cast<int>(bodies_.size()); }

 private:
  struct Body {
    int parent = -1;                        // body index, -1 for the base
    int joint = -1;                         // canonical joint index, -1 for the base
    Eigen::Matrix3d origin_R = Eigen::Matrix3d::Identity();  // joint frame in the parent body frame
    Eigen::Vector3d origin_p = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         // in the body (= joint) frame
    spatial::Inertia inertia;               // about the body origin, body axes (merged fixed children included)
  };
  struct Foot {
    int body = 0;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  // foot frame origin in the body frame
  };

  // Parent->child transforms X_[i] and base-frame poses (R_[i], p_[i]) for q.
  void updateKinematics(const JointVector& q) const;
  // RNEA core; vdot == nullptr means v̇ = 0.
  void rnea(const RobotState& s, const GenVector* vdot, const Eigen::Vector3d& g_world, GenVector& tau) const;
  // Composite inertias Ic_ (needs updateKinematics first).
  void composite() const;
  // Spatial velocities and (bias) accelerations with v̇ = 0, no gravity, into v_/a_.
  void velocitiesAndBias(const RobotState& s) const;

  std::vector<Body> bodies_;
  std::array<Foot, kNumLegs> feet_{};
  double total_mass_ = 0.0;

  // Working buffers, sized in the constructor.
  mutable std::vector<spatial::Transform> X_;
  mutable std::vector<Eigen::Matrix3d> R_;  // body orientation in the base frame
  mutable std::vector<Eigen::Vector3d> p_;  // body origin in the base frame
  mutable std::vector<spatial::Vec6> v_, a_, f_;
  mutable std::vector<spatial::Inertia> Ic_;
  mutable GenMatrix M_buf_ = GenMatrix::Zero();
  mutable GenVector h_buf_ = GenVector::Zero();
  mutable Eigen::LDLT<GenMatrix> ldlt_{kNv};
};

// Integrates the generalized position by v over dt: the base pose moves on
// SE(3) along the body twist (v_B, ω_B) held constant (T ← T exp(dt ξ), LOCAL
// convention), joints by q + dt q̇; the quaternion is normalised. out.v = s.v.
// `out` may alias `s`.
void integrate(const RobotState& s, const GenVector& v, double dt, RobotState& out);

}  // namespace terrace
