#pragma once
// Whole-body controller (400 Hz): one weighted QP per control cycle that turns
// the MPC's plan (base trajectory, contact forces, swing-foot trajectories)
// into feed-forward joint torques consistent with the full rigid-body dynamics.
//
// Decision variables z = [v̇ (18); λ_i (3) for each stance foot, in leg order]
// (n = 18 + 3·n_stance). v̇ is the derivative of the generalized velocity in the
// convention of engine/dynamics/rigid_body.hpp (v = [v_B, ω_B, q̇], base part in
// BASE axes); λ_i is the WORLD-frame force the ground exerts on foot i.
//
//   minimise  Σ_t w_t ‖J_t v̇ + J̇_t v − a_t,des‖² + w_f Σ_i ‖λ_i − λ_i,MPC‖² + ε ‖z‖²
//   s.t.      (M v̇ + h − Σ J_iᵀ λ_i)_base = 0                      (6 rows)
//             J_i v̇ + J̇_i v = 0                      stance feet   (3 rows each)
//             |λx| ≤ μ λz, |λy| ≤ μ λz, λz ≥ 0        stance feet   (5 rows each)
//             −τ_max ≤ τ(z) = (M v̇ + h − Σ J_iᵀ λ_i)_joints ≤ τ_max   (24 rows)
//
// Tasks (all world frame, a_des = a_ref + Kp (p_ref − p) + Kd (v_ref − v)):
//  * base linear acceleration of the base origin: p̈ = R (v̇_B + ω_B × v_B),
//    i.e. J = [R 0 0], J̇v = R (ω_B × v_B);
//  * base angular acceleration: ω_W = R ω_B, ω̇_W = Ṙ ω_B + R ω̇_B = R ω̇_B
//    (Ṙ ω_B = R [ω_B]× ω_B = 0), i.e. J = [0 R 0], J̇v = 0; the orientation error
//    is the rotation vector of R_ref Rᵀ;
//  * each swing foot: J_i v̇ + J̇_i v (footJacobianWorld / footDriftWorld);
//  * joint posture (weak): q̈_des = Kp (q_ref − q) + Kd (q̇_ref − q̇).
// Friction: the inner pyramid of the cone about each stance foot's contact
// normal (the MPC's, from the chosen plane; vertical on flat ground).
//
// When the QP returns anything but Optimal (or the inputs are not finite) the
// output is the defined safe fallback: gravity compensation for the stance at
// rest, τ = (h(q, 0) − Σ J_iᵀ f_i)_joints (= staticTorques with those forces)
// with the weight distributed over the stance feet by staticContactForces,
// clamped to the torque limits, v̇ = 0, status Fallback,
// and the QP's status for logging. If even that is not finite (NaN pose in both
// the measurement and the reference) the torques are zero.
//
// Determinism and cost: fixed-size Eigen work, one QP problem/solver per
// stance-foot count (0..4) pre-sized and warmed up in the constructor, so the
// controller's own code performs no heap allocation in compute() (NOTE: as of
// this writing DenseQpSolver::solve itself makes two small temporary
// allocations per solve, an engine/qp issue; tests/wbc pins the count to
// exactly the solver's); the QP has a fixed iteration cap. The
// controller keeps no state between calls besides these buffers: the output is
// a deterministic function of (model, config, measured, ref).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>

#include "engine/dynamics/rigid_body.hpp"
#include "engine/qp/dense_qp.hpp"
#include "engine/robot/robot_model.hpp"

namespace terrace {

struct WbcReference {  // what the MPC plan asks for at this instant (world frame unless stated)
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();      // of the base origin
  Eigen::Vector3d base_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_acceleration = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();  // world <- base
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();      // world
  Eigen::Vector3d base_angular_acceleration = Eigen::Vector3d::Zero();  // world
  std::array<bool, kNumLegs> contact{};
  std::array<Eigen::Vector3d, kNumLegs> foot_position{};      // used for swing feet
  std::array<Eigen::Vector3d, kNumLegs> foot_velocity{};
  std::array<Eigen::Vector3d, kNumLegs> foot_acceleration{};
  std::array<Eigen::Vector3d, kNumLegs> contact_force{};      // MPC forces on the robot (stance feet)
  std::array<Eigen::Vector3d, kNumLegs> contact_normal{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(),
                                                       Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()};  // unit
  JointVector joint_position = JointVector::Zero();            // for the joint posture task
  JointVector joint_velocity = JointVector::Zero();
  double friction_scale = 1.0;  // the pyramid's μ as a share of the configured one (the plan's)
};

struct WbcConfig {
  // Task weights (cost per (m/s²)², (rad/s²)², N²).
  double w_base_linear = 100.0;
  double w_base_angular = 100.0;
  double w_swing_foot = 100.0;
  double w_posture = 0.01;     // weak: only shapes the redundant directions
  double w_force = 1e-3;       // ‖λ − λ_MPC‖²: the base tasks win over the MPC forces
  double epsilon = 1e-6;       // ε ‖z‖²: makes H strictly positive definite
  // PD gains on the reference (per world axis for the base).
  Eigen::Vector3d kp_base_linear = Eigen::Vector3d(100.0, 100.0, 100.0);   // [1/s²]
  Eigen::Vector3d kd_base_linear = Eigen::Vector3d(20.0, 20.0, 20.0);      // [1/s]
  Eigen::Vector3d kp_base_angular = Eigen::Vector3d(100.0, 100.0, 100.0);
  Eigen::Vector3d kd_base_angular = Eigen::Vector3d(20.0, 20.0, 20.0);
  double kp_swing = 400.0, kd_swing = 40.0;
  double kp_posture = 50.0, kd_posture = 10.0;
  // Contact: friction coefficient of the (inner) pyramid and minimum normal force.
  double friction = 0.6;
  double min_normal_force = 0.0;  // [N]
  double max_normal_force = 0.0;  // [N] λ·n ≤ this (the safety layer's contact-force limit); 0: none
  // |τ_i| ≤ torque_limit_i; unset: the model's effort limits (RobotJoint::effort).
  std::optional<JointVector> torque_limit;
  Eigen::Vector3d gravity = kGravity;
  QpOptions qp;  // iteration cap (fixed) and tolerances
};

enum class WbcStatus { Ok, Fallback };
const char* toString(WbcStatus);

struct WbcOutput {
  JointVector torque = JointVector::Zero();   // feed-forward torques for the drives
  GenVector vdot = GenVector::Zero();         // the QP's generalized accelerations (0 on fallback)
  std::array<Eigen::Vector3d, kNumLegs> force{};  // world-frame ground forces on the feet (0 for swing)
  WbcStatus status = WbcStatus::Fallback;
  QpStatus qp_status = QpStatus::InvalidInput;
  int qp_iterations = 0;
  std::uint32_t force_limited = 0;  // bit l: leg l's normal force at max_normal_force
};

class WholeBodyController {
 public:
  WholeBodyController(const RobotModel& model, const WbcConfig& config = {});

  // One control cycle; buffers are sized in the constructor (see the note above on allocation).
  WbcOutput compute(const RobotState& measured, const WbcReference& ref);

  const WbcConfig& config() const { return config_; }
  const JointVector& torqueLimit() const { return tau_max_; }
  const RigidBodyDynamics& dynamics() const { return dyn_; }
  // The QP of the last compute() that reached the solver (for logging and tests).
  const QpProblem& lastProblem() const { return slots_[last_slot_].problem; }

 private:
  struct Slot {  // one per stance-foot count
    QpProblem problem;
    QpResult result;
    DenseQpSolver solver;
  };
  void fallback(const RobotState& measured, const WbcReference& ref, WbcOutput& out) const;

  const RobotModel& model_;
  WbcConfig config_;
  RigidBodyDynamics dyn_;
  JointVector tau_max_ = JointVector::Zero();
  std::array<Slot, kNumLegs + 1> slots_;
  int last_slot_ = 0;
  // Per-call work (fixed size).
  GenMatrix M_ = GenMatrix::Zero();
  GenVector h_ = GenVector::Zero();
  std::array<Eigen::Matrix<double, 3, kNv>, kNumLegs> J_{};
  std::array<Eigen::Vector3d, kNumLegs> drift_{};
};

// Vertical (world z) ground forces on the stance feet that hold the robot still
// in state s: Σ f = −m g and zero moment about the centre of mass, the
// minimum-norm solution, least squares on the moment when the stance cannot
// balance it (one foot, a line not through the COM); a foot that would have to
// pull gets 0 and the others are re-solved. Swing feet get 0.
std::array<Eigen::Vector3d, kNumLegs> staticContactForces(const RigidBodyDynamics& dyn, const RobotState& s,
                                                          const std::array<bool, kNumLegs>& contact,
                                                          const Eigen::Vector3d& g_world = kGravity);

// World-frame base accelerations for generalized velocity v and its derivative
// v̇ (the task maps above): p̈ = R (v̇_B + ω_B × v_B), ω̇_W = R ω̇_B.
Eigen::Vector3d baseLinearAccelerationWorld(const RobotState& s, const GenVector& vdot);
Eigen::Vector3d baseAngularAccelerationWorld(const RobotState& s, const GenVector& vdot);

// Rotation vector of R_a R_bᵀ (the world-frame rotation taking b to a), angle in [0, π].
Eigen::Vector3d orientationError(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

}  // namespace terrace
