#pragma once
// The NMPC: a multiple-shooting optimal control problem over the kinodynamic
// model, solved by SQP with a Gauss–Newton Hessian in real-time iteration (one
// iteration per MPC cycle, warm-started by shifting the previous solution).
//
//   min  Σ_k Σ_terms ℓ_term(x_k, u_k) dt + ½‖x_N − x_ref,N‖²_Q_N
//   s.t. x_{k+1} = F_RK2(x_k, u_k, dt),  x_0 = x̂
//        stance foot i: v_foot,i(x_k, u_k) = 0
//        swing foot i:  f_i = 0,  v_foot,i,z = ż_swing(t_k)   (+ w k (z_swing − z_foot,i) perceptive)
// with the contact modes from a ContactSchedule (the gait, adapted to measured
// contact when the scenario asks for touch-down from measurement).
//
// The stage terms (kStageTerms in sqp.cpp; docs/CONTROL.md has each formula):
//   blind      tracking ½‖x − x_ref‖²_Q + ½‖u − u_ref‖²_R, joint position and
//              velocity limit barriers, friction cone barrier about the contact
//              normal, foothold pull at a swing's last node
//   perceptive foothold region barrier (every node of a planned stance), swing
//              path over a climbed edge, swing foot SDF clearance, knee and
//              shank SDF clearance, body clearance
// Each perceptive term (and the terrain parts of the references: body height
// and pitch, swing heights, foothold targets, contact normals) is scaled or
// blended by the perceptive weight w ∈ [0, 1]: w = 0 is the blind problem
// exactly, and the degradation logic may ramp w at run time.
//
// Equalities (all involve u) are projected out per stage with a
// rank-revealing QR of Dᵀ (u = P_x x + P_u ũ + p_0; dependent rows dropped, so
// a singular leg Jacobian gives no NaN); the remaining QP is solved by a
// Riccati recursion; a backtracking line search on the ℓ1 merit function
// (cost + ν·(defects + equality violation)) picks the step or rejects it.
// Barriers are OCS2's relaxed log barrier with (μ, δ).
#include <vector>

#include "engine/core/worker.hpp"

#include "engine/mpc/gait.hpp"
#include "engine/mpc/kinodynamic_model.hpp"
#include "engine/mpc/perceived_terrain.hpp"

namespace terrace {

struct MpcCommand {
  double vx = 0.0, vy = 0.0, yaw_rate = 0.0;  // base frame [m/s], [rad/s]
  double height = 0.48;                       // trunk height [m]
  double heading_offset = 0.0;                // [rad] the reference heading's lead over the measured yaw (HeadingHold)
};

// The perceptive terms' parameters (at weight 1).
struct PerceptiveSettings {
  double foot_radius = 0.03;  // [m] the model's foot point is the foot sphere's centre
  // Footholds (seed §67.3): the chosen region's polygon as a relaxed barrier on
  // the foot's x-y at every node of the stance (OCS2: μ 0.1, δ 0.01 m).
  FootholdSelection selection;
  ShankCheck shank_check;  // its weights; hip, heading, link lengths, foot radius and start filled in per choice
  double foothold_mu = 0.1, foothold_delta = 0.01;
  // Swing (seed §67.6): apex max(higher end + swing.height, highest obstacle
  // on the step line + foot radius + swing_clearance), at most
  // max_swing_height above the higher end (tracked as SwingProfile says).
  double swing_clearance = 0.05, max_swing_height = 0.3;  // [m]
  // Swing path: where a swing crosses an edge (the highest terrain on its step
  // line above the lower foothold: full weight from path_rise up), the
  // foot's x-y follows start + σ(s) (target − start), σ = 3s² − 2s³, as a
  // soft cost ½ w ‖p_xy − path(s)‖² per unit time: it crosses the edge while
  // high, not while rising off the ground below it. On the level: no cost.
  double w_swing_path = 5000.0;  // [1/(m² s)]
  double path_rise = 0.1;        // [m]
  // Climbing an edge, the path's x-y waits (SqpSolver::fitPathToEdge): the
  // foot stays climb_edge_distance short of the edge until the height profile
  // is edge_margin above the terrain beyond it; the wait is at most
  // max_path_delay of the swing.
  double edge_margin = 0.02, climb_edge_distance = 0.02, max_path_delay = 0.4;  // [m], [1]
  // SDF clearance (seed §67.4; OCS2: μ 2.5, δ 5 mm): swing feet need
  // clearance − foot radius ≥ a bump from swing_margin_end at lift-off and
  // touch-down to swing_margin_mid at mid-swing; knees ≥ knee_radius always.
  // μ: a tenth of OCS2's 2.5 — with the column model's crude lower bound of
  // the distance the full barrier bent the knees off the stairs (stairs_10 fell).
  double swing_sdf_mu = 0.25, knee_sdf_mu = 0.25, sdf_delta = 0.005;
  double swing_margin_mid = 0.04, swing_margin_end = -0.02;  // [m]
  // Every leg at every node: the knee sphere (URDF r 0.04 at the KFE origin)
  // and points of the shank cylinder (r 0.025) at these fractions of the way
  // from the knee to the foot (the URDF's shank collision spans 0.13–0.8).
  double knee_radius = 0.04, shank_radius = 0.025;  // [m]
  // Stepping down more than descent_min_drop, the foothold lands at least
  // drop + descent_edge_margin past the edge behind it (SqpSolver::clearOfEdgeBehind).
  double descent_min_drop = 0.04, descent_edge_margin = 0.05;  // [m]
  std::array<double, 2> shank_points{0.4, 0.75};
  // Body (seed §67.5): trunk height over the terrain under the nominal feet,
  // pitch from the fore-aft slope; a soft cost w max(0, d − clearance)² on the
  // trunk's front, middle and rear underside points (base frame, yaw only).
  double w_body_clearance = 50.0, body_clearance = 0.08;  // [1/m² s], [m]
  double pitch_from_slope = 1.0;  // the trunk pitches by this fraction of the fore-aft terrain slope
  // Stepping down, the hind legs' knees (backward) trail their shanks across
  // the edge the feet leave unless the hind hips are high: where the terrain
  // under the front feet lies below that under the hind feet the trunk
  // pitches by descent_pitch_from_slope of the slope (1.0: the hind shanks
  // touched the edges; 1.4: the front hips so low that the front shanks
  // touched the last nosing; docs/history/BENCHMARKS-journal-2026.md).
  double descent_pitch_from_slope = 1.3;
  std::array<double, 3> body_points_x{-0.25, 0.0, 0.25};   // [m]
  double body_points_z = -0.1;                             // [m]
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
  PerceptiveSettings perceptive;
  // Line search
  double merit_penalty = 50.0;
  double alpha_min = 1.0 / 64;
  double armijo = 1e-4;
  // Convergence (the logged status the degradation logic uses), judged on the
  // head of the plan the MRT executes (head_nodes): the QP solved, a step was
  // accepted above α's floor, and the head's defects and equality residuals
  // are below converged_violation per node. Real-time iteration chases a
  // moving target, so the step itself never vanishes and is not part of it.
  int head_nodes = 4;
  double converged_violation = 0.05;
};

struct Trajectory {
  double t0 = 0.0;  // time of node 0 [s], gait clock
  std::vector<StateVector> x;  // N + 1
  std::vector<InputVector> u;  // N
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.t0, s.x, s.u);
  }
};

struct SqpStatus {
  double cost = 0, merit = 0;
  double defect = 0;        // Σ ‖x_{k+1} − F(x_k, u_k)‖₁ after the step
  double eq_violation = 0;  // Σ |equality residuals| after the step
  double step_norm = 0;     // max ‖δu_k‖∞ of the full step
  double alpha = 0;          // accepted step; 0 when rejected
  int line_search_steps = 0;
  bool converged = false;
  bool qp_ok = true;      // Riccati succeeded (H positive definite after regularisation)
  bool rejected = false;  // no trial met the sufficient decrease: the shifted previous plan is kept
  double head_violation = 0;  // defects + equality residuals over the first head_nodes nodes
};

// A leg's next planned touch-down (for /mpc/status).
struct PlannedFoothold {
  double time = 0;                  // gait time [s]
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // world, foot sphere centre
  int region = -1;                  // index into the regions of the terrain it was chosen from, -1 none
  bool held = false;                // the region was chosen before lift-off and is held
};

class SqpSolver {
 public:
  SqpSolver(const ModelParams& model, const MpcSettings& settings, const JointVector& nominal_joints);
  ~SqpSolver();
  SqpSolver(const SqpSolver&) = delete;
  SqpSolver& operator=(const SqpSolver&) = delete;

  int nodes() const { return n_; }
  // Split the per-node loops (linearisation, line-search evaluation) over two
  // threads: the same bits, sooner when a second core is free.
  void setSplitNodes(bool split) { nodes_.setSplit(split); }
  // The friction cone's μ for the next iterations (the supervisor lowers it while a foot slips).
  void setFriction(double mu) { s_.friction = mu; }
  // One real-time iteration at gait time t0 from the measured state, against
  // `terrain` (null: blind) with the perceptive terms at `perceptive_weight`.
  // `cut_short`: the solve runs out of its line-search trials before the
  // first (a deadline or an iteration cap: the mpc_nonconvergence fault): no
  // step is accepted, the shifted previous plan is kept and its residuals
  // decide the status, as for any rejected step.
  SqpStatus iterate(double t0, const StateVector& x_measured, const MpcCommand& cmd, const ContactSchedule& schedule,
                    const PerceivedTerrain* terrain = nullptr, double perceptive_weight = 0.0, bool cut_short = false);
  const Trajectory& solution() const { return traj_; }
  // Each leg's next touch-down as planned by the last iteration.
  const std::array<PlannedFoothold, kNumLegs>& footholds() const { return footholds_; }
  // Contact normal of each leg's current (or, swinging, next) stance, as used by the last iteration.
  const std::array<Eigen::Vector3d, kNumLegs>& contactNormals() const { return normals_; }
  // The warm start is the solver's whole state: saved in snapshots (engine/core/archive.hpp).
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("sqp");
    a(s.initialised_, s.traj_, s.legs_);
  }
  // Initial guess: standing still at the measured state with weight shared by the stance feet.
  void initialise(double t0, const StateVector& x_measured, const ContactSchedule& schedule);

 private:
  struct Stage;
  struct StageModel;
  struct Swing;
  struct LegNode;
  struct NodePlan;
  // What the solver remembers of each leg between iterations (saved in snapshots).
  struct LegMemory {
    bool swinging = false;                                  // at the last iteration
    Eigen::Vector3d lift_off = Eigen::Vector3d::Zero();     // foot when the current (or last) swing began
    bool has_region = false, has_planned = false;
    FootholdRegion region;   // held: chosen before lift-off, kept through the swing and the stance after it
    FootholdRegion planned;  // chosen in stance for the next touch-down
    template <class A, class S>
    static void fields(A& a, S& s) {
      a(s.swinging, s.lift_off, s.has_region, s.region, s.has_planned, s.planned);
    }
  };
  using StageTerm = double (SqpSolver::*)(const NodePlan&, const NodePoints&, const StateVector&, const InputVector&, StageModel*) const;
  static const StageTerm kStageTerms[];

  // The references, contact modes, swings and footholds of every node (once per iteration).
  void planNodes(double t0, const StateVector& x0, const MpcCommand& cmd, const ContactSchedule& schedule);
  void planSwings(double t0, const StateVector& x0, const MpcCommand& cmd, const ContactSchedule& schedule);
  // The region for a touch-down at `touch_down` (gait time) of a swing from
  // start_z: chooseFoothold with the hip and shank of the previous plan.
  FootholdChoice chooseFoothold(const Eigen::Vector2d& heuristic, double touch_down, double start_z, const StateVector& x0, int leg) const;
  // The swing path's delay for a climb (Swing::path_delay).
  void fitPathToEdge(Swing& sw) const;
  // A foothold in `region` moved forward along the step from `start` until the shank clears the edge it steps down from.
  Eigen::Vector2d clearOfEdgeBehind(const Eigen::Vector3d& start, const Eigen::Vector2d& xy, const FootholdRegion& region) const;
  // The heuristic foothold (Raibert + capture point) for a touch-down at t0 + tau.
  Eigen::Vector2d heuristicFoothold(double t0, double tau, const StateVector& x0, const MpcCommand& cmd, const ContactSchedule& schedule,
                                    int leg) const;
  void reference(double t0, double tau, const StateVector& x0, const MpcCommand& cmd, const ContactSchedule& schedule, StateVector& xr,
                 InputVector& ur) const;
  // Stage k's cost and equality violation (and, with `lq`, its Gauss–Newton
  // model and equalities), from one evaluation of the legs' points.
  double stage(int k, const StateVector& x, const InputVector& u, StageModel* lq, double& violation) const;
  double stageEqualities(int k, const NodePoints& kin, const InputVector& u, StageModel* lq) const;
  // The terms (kStageTerms).
  double trackingTerm(const NodePlan&, const NodePoints&, const StateVector&, const InputVector&, StageModel*) const;
  double jointLimitTerm(const NodePlan&, const NodePoints&, const StateVector&, const InputVector&, StageModel*) const;
  double frictionConeTerm(const NodePlan&, const NodePoints&, const StateVector&, const InputVector&, StageModel*) const;
  double footholdPullTerm(const NodePlan&, const NodePoints&, const StateVector&, const InputVector&, StageModel*) const;
  double footholdRegionTerm(const NodePlan&, const NodePoints&, const StateVector&, const InputVector&, StageModel*) const;
  double swingPathTerm(const NodePlan&, const NodePoints&, const StateVector&, const InputVector&, StageModel*) const;
  double swingClearanceTerm(const NodePlan&, const NodePoints&, const StateVector&, const InputVector&, StageModel*) const;
  double legClearanceTerm(const NodePlan&, const NodePoints&, const StateVector&, const InputVector&, StageModel*) const;
  double bodyClearanceTerm(const NodePlan&, const NodePoints&, const StateVector&, const InputVector&, StageModel*) const;
  // One point's SDF barrier B(clearance(y) − radius − margin), y = (1 − λ) knee + λ foot of `leg`, its model added to lq.
  double clearanceBarrier(const NodePoints& kin, int leg, double lambda, double radius, double margin, double mu,
                          StageModel* lq) const;
  double terminalCost(const StateVector& dx) const;
  // Cost, defects and equality violation (all nodes, and the head's) of a candidate trajectory.
  double evaluate(const Trajectory& tr, double& defect, double& eq, double* head = nullptr);
  // No step accepted: the current iterate kept, its residuals in the status.
  void reject(SqpStatus& status, double merit0);
  // Node k's model (stages_[k]: dynamics, cost and equalities, projected) and merit terms at traj_.
  void linearise(int k);
  void shift(double t0);

  ModelParams model_;
  MpcSettings s_;
  JointVector q_nominal_;
  StateVector wq_ = StateVector::Zero();  // diagonal state weight (per unit time)
  InputVector wr_ = InputVector::Zero();  // diagonal input weight
  std::array<Eigen::Vector3d, kNumLegs> nominal_foot_;  // foot under the hip at the nominal stance, base frame, from the COM
  int n_;
  Trajectory traj_;
  std::array<LegMemory, kNumLegs> legs_;
  // Per iteration (rebuilt by planNodes; not state).
  const PerceivedTerrain* terrain_ = nullptr;
  double w_ = 0.0;
  std::vector<NodePlan> plan_;                           // n + 1
  std::array<std::vector<Swing>, kNumLegs> swings_;
  std::array<PlannedFoothold, kNumLegs> footholds_;
  std::array<Eigen::Vector3d, kNumLegs> normals_;
  std::vector<Stage> stages_;                     // workspace, reused every iteration
  struct NodeMerit {
    double cost = 0, defect = 0, eq = 0;
  };
  std::vector<NodeMerit> merit_;  // per node, summed in node order
  SplitLoop nodes_;               // the per-node loops, over one or two threads
  std::vector<StateVector> dx_;
  std::vector<InputVector> du_;
  Trajectory trial_;
  bool initialised_ = false;
};

}  // namespace terrace
