#pragma once
// The NMPC: a multiple-shooting optimal control problem over the kinodynamic
// model, solved by SQP with a Gauss–Newton Hessian in real-time iteration (one
// iteration per MPC cycle, warm-started by shifting the previous solution).
//
//   min  Σ_k ½‖x_k − x_ref,k‖²_Q + ½‖u_k − u_ref,k‖²_R + Σ_stance B(h_friction) + ½‖x_N − x_ref,N‖²_Q_N
//        + Σ_joints B(q − q_min) + B(q_max − q) + B(q̇_max − q̇) + B(q̇ + q̇_max)
//   s.t. x_{k+1} = F_RK2(x_k, u_k, dt),  x_0 = x̂
//        stance foot i: v_foot,i(x_k, u_k) = 0
//        swing foot i:  f_i = 0,  v_foot,i,z = ż_swing(t_k)
//
// Equalities (all involve u with full row rank) are projected out per stage
// (u = P_x x + P_u ũ + p_0 from a QR of Dᵀ); the remaining QP is solved by a
// Riccati recursion; a backtracking line search on the ℓ1 merit function
// (cost + ν·(defects + equality violation)) picks the step. The friction cone
// h = μ f_z − sqrt(f_x² + f_y² + ε²) ≥ 0 enters as OCS2's relaxed log barrier
// with (μ_B, δ). Each cost and constraint is a term of the stage, so perceptive
// terms of a later issue are added beside them with their own weights.
#include <vector>

#include "engine/mpc/gait.hpp"
#include "engine/mpc/kinodynamic_model.hpp"

namespace terrace {

class ArchiveWriter;
class ArchiveReader;

struct MpcCommand {
  double vx = 0.0, vy = 0.0, yaw_rate = 0.0;  // base frame [m/s], [rad/s]
  double height = 0.48;                       // trunk height [m]
};

struct MpcSettings {
  double horizon = 1.0;  // [s]
  double dt = 0.015;     // [s]
  // Diagonal weights of the state (v_W, ω_B, p_W, θ, q) and input (f, q̇) deviation.
  double w_lin_vel = 20, w_ang_vel = 5, w_pos_xy = 50, w_height = 500, w_yaw = 50, w_tilt = 300, w_joint = 0.5;
  double w_force = 1e-3, w_joint_vel = 2.0;
  double terminal_scale = 10.0;
  // Foothold (Raibert / inverted pendulum): at a swing's last node the foot is
  // pulled toward hip + v_ref T_stance / 2 + k_capture (v − v_ref) sqrt(h / g).
  double w_foothold = 300.0, k_capture = 1.0;
  double friction = 0.7;                              // μ used by the MPC
  double barrier_mu = 0.1, barrier_delta = 5.0, cone_eps = 5.0;  // OCS2's friction-cone barrier parameters
  double joint_limit_mu = 0.1, joint_limit_delta = 0.01;          // joint position limits (OCS2's values)
  double joint_velocity_mu = 0.1, joint_velocity_delta = 0.1;     // joint velocity limits
  SwingProfile swing;
  // Line search
  double merit_penalty = 50.0;
  double alpha_min = 1.0 / 64;
  double armijo = 1e-4;
  // Convergence (the logged status the degradation logic uses): a usable step
  // (α ≥ converged_alpha) and dynamics defects and equality residuals below
  // converged_violation per node. Real-time iteration chases a moving target,
  // so the step itself never vanishes and is not part of the test.
  double converged_alpha = 0.25, converged_violation = 0.05;
};

struct Trajectory {
  double t0 = 0.0;  // time of node 0 [s], gait clock
  std::vector<StateVector> x;  // N + 1
  std::vector<InputVector> u;  // N
};

struct SqpStatus {
  double cost = 0, merit = 0;
  double defect = 0;        // Σ ‖x_{k+1} − F(x_k, u_k)‖₁ after the step
  double eq_violation = 0;  // Σ |equality residuals| after the step
  double step_norm = 0;     // max ‖δu_k‖∞ of the full step
  double alpha = 0;
  int line_search_steps = 0;
  bool converged = false;
  bool qp_ok = true;  // Riccati succeeded (H positive definite after regularisation)
};

class SqpSolver {
 public:
  SqpSolver(const ModelParams& model, const MpcSettings& settings, const JointVector& nominal_joints);
  ~SqpSolver();
  SqpSolver(const SqpSolver&) = delete;
  SqpSolver& operator=(const SqpSolver&) = delete;

  int nodes() const { return n_; }
  // One real-time iteration at gait time t0 from the measured state.
  SqpStatus iterate(double t0, const StateVector& x_measured, const MpcCommand& cmd, const Gait& gait);
  const Trajectory& solution() const { return traj_; }
  // The warm start is the solver's whole state: saved in snapshots.
  void save(ArchiveWriter& out) const;
  void load(ArchiveReader& in);
  // Initial guess: standing still at the measured state with weight shared by the stance feet.
  void initialise(double t0, const StateVector& x_measured, const Gait& gait);

  // The reference the costs track at gait time t0 + tau, anchored at the measured state x0.
  void reference(double t0, double tau, const StateVector& x0, const MpcCommand& cmd, const Gait& gait, StateVector& xr,
                 InputVector& ur) const;

 private:
  struct Stage;
  // Joint position and velocity limit barriers: value, and (when the pointers
  // are given) their Gauss–Newton gradient and diagonal Hessian added in.
  double jointLimitBarriers(const StateVector& x, const InputVector& u, StateVector* q, StateMatrix* Q, InputVector* r,
                            Eigen::Matrix<double, kNu, kNu>* R) const;
  // True and the xy target when node time t is the last node of a swing of `leg`.
  bool footholdTarget(double t0, double tau, const StateVector& x0, const MpcCommand& cmd, const Gait& gait, int leg,
                      Eigen::Vector2d& target) const;
  // ½‖dx‖²_Q dt + ½‖du‖²_R dt of one stage, and the terminal ½‖dx‖²_{Q_N}.
  double trackingCost(const StateVector& dx, const InputVector& du) const;
  double terminalCost(const StateVector& dx) const;
  // Cost, defects and equality violation of a candidate trajectory.
  double evaluate(const Trajectory& tr, const StateVector& x0, const MpcCommand& cmd, const Gait& gait, double& defect,
                  double& eq) const;
  void shift(double t0);

  ModelParams model_;
  MpcSettings s_;
  JointVector q_nominal_;
  StateVector wq_ = StateVector::Zero();  // diagonal state weight (per unit time)
  InputVector wr_ = InputVector::Zero();  // diagonal input weight
  std::array<Eigen::Vector3d, kNumLegs> nominal_foot_;  // foot under the hip at the nominal stance, base frame, from the COM
  int n_;
  Trajectory traj_;
  std::vector<Stage> stages_;                     // workspace, reused every iteration
  std::vector<StateVector> dx_;
  std::vector<InputVector> du_;
  Trajectory trial_;
  bool initialised_ = false;
};

}  // namespace terrace
