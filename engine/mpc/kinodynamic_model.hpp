#pragma once
// The MPC's model (OCS2's switched kinodynamic model for legged robots): a
// single rigid body for the whole robot, driven by the four contact forces,
// with kinematic legs whose joint velocities are inputs.
//
//   x (24) = [ v_W (3)  COM linear velocity, world
//              ω_B (3)  base angular velocity, base frame
//              p_W (3)  COM position, world
//              θ   (3)  base orientation, ZYX Euler (yaw, pitch, roll)
//              q  (12)  joint angles ]
//   u (24) = [ f_1..f_4 (12) contact forces on the feet, world frame
//              q̇ (12)  joint velocities ]
//
//   v̇_W = (1/m) Σ f_i + g
//   ω̇_B = I⁻¹ ( Σ r_i × (Rᵀ f_i) − ω_B × I ω_B ),   r_i = foot_i(q) − c  (base frame)
//   ṗ_W = v_W
//   θ̇   = E(θ)⁻¹ ω_B
//   q̇   = u_q
//
// m, I (about the COM, base axes) and c (the COM in the base frame) are the
// whole robot's at the nominal stance, from the URDF through RigidBodyDynamics.
// Derivatives: closed form (docs/CONTROL.md) for the rigid-body block, the
// legs (legKinematics) and the feet, combined by the chain rule; no finite
// differences. The tests check them against ceres::Jet and central differences.
#include <Eigen/Core>
#include <array>

#include "engine/mpc/leg_chain.hpp"

namespace terrace {

constexpr int kNx = 24;
constexpr int kNu = 24;
using StateVector = Eigen::Matrix<double, kNx, 1>;
using InputVector = Eigen::Matrix<double, kNu, 1>;
using StateMatrix = Eigen::Matrix<double, kNx, kNx>;
using InputMatrix = Eigen::Matrix<double, kNx, kNu>;

namespace sx {  // state indices
constexpr int v = 0, w = 3, p = 6, theta = 9, q = 12;
}
namespace su {  // input indices
constexpr int f = 0, qd = 12;
}

struct ModelParams {
  double mass = 0.0;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the COM, base axes
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // COM in the base frame
  std::array<LegChain, kNumLegs> legs;
  double gravity = 9.81;
  JointVector joint_lower = JointVector::Zero(), joint_upper = JointVector::Zero();  // URDF position limits [rad]
  JointVector joint_velocity_limit = JointVector::Zero();                           // [rad/s]
};

// Mass properties at joint angles q_nominal, and the leg chains.
ModelParams modelParams(const RobotModel& model, const JointVector& q_nominal);

// Rotation world <- base of ZYX Euler angles (yaw, pitch, roll).
Eigen::Matrix3d rotationZyx(const Eigen::Vector3d& theta);
// Inverse: ZYX Euler angles (yaw, pitch, roll) of a rotation.
Eigen::Vector3d eulerZyx(const Eigen::Matrix3d& R);

// ẋ = f(x, u), and its Jacobians.
void flowMap(const ModelParams& m, const StateVector& x, const InputVector& u, StateVector& xdot);
void flowMapLinearization(const ModelParams& m, const StateVector& x, const InputVector& u, StateVector& xdot, StateMatrix& Fx,
                          InputMatrix& Fu);

// One explicit RK2 (Heun) step of length dt, and its Jacobians A = ∂x⁺/∂x, B = ∂x⁺/∂u.
void rk2Step(const ModelParams& m, const StateVector& x, const InputVector& u, double dt, StateVector& x_next);
void rk2Linearization(const ModelParams& m, const StateVector& x, const InputVector& u, double dt, StateVector& x_next,
                      StateMatrix& A, InputMatrix& B);

// The points of one leg the MPC's costs and constraints use, at one (x, u),
// world frame: the foot (sphere centre), the knee (KFE origin) and the foot's
// velocity v_W + R (ω_B × r + J q̇). Positions depend on p, θ and the leg's
// joints only, so their Jacobians are kept on those nine state entries
// (columns: p, θ, q_leg — see scatter); the velocity's are full.
struct LegPoints {
  static constexpr int kCols = 9;
  Eigen::Vector3d foot, knee, foot_velocity;
  Eigen::Matrix<double, 3, kCols> J_foot, J_knee;  // when computed with derivatives
  Eigen::Matrix<double, 3, kNx> C_velocity;         // ∂v/∂x
  Eigen::Matrix<double, 3, kNu> D_velocity;         // ∂v/∂u
};
// Every leg's points at (x, u), with derivatives or without.
using NodePoints = std::array<LegPoints, kNumLegs>;
void legPoints(const ModelParams& m, const StateVector& x, const InputVector& u, bool derivatives, NodePoints& out);
// A compact position Jacobian (3 × 9) of `leg` as the full 3 × 24 one.
Eigen::Matrix<double, 3, kNx> scatter(const Eigen::Matrix<double, 3, LegPoints::kCols>& J, int leg);

// One point's position (and full Jacobian when Jx is given), for callers outside the solver's hot path.
Eigen::Vector3d footPositionWorld(const ModelParams& m, const StateVector& x, int leg, Eigen::Matrix<double, 3, kNx>* Jx = nullptr);
// World-frame velocity of foot `leg`, and its Jacobians when C, D are given.
Eigen::Vector3d footVelocityWorld(const ModelParams& m, const StateVector& x, const InputVector& u, int leg,
                                  Eigen::Matrix<double, 3, kNx>* C = nullptr, Eigen::Matrix<double, 3, kNu>* D = nullptr);

}  // namespace terrace
