#pragma once
// Dense strictly convex QP solver: Goldfarb–Idnani dual active-set method.
//
//   minimise ½ xᵀ H x + gᵀ x   subject to   A_eq x = b_eq,   A_in x ≥ b_in
//
// H must be symmetric positive definite (strictly convex problem). The method
// factors H = L Lᵀ once, starts from the unconstrained minimum -H⁻¹g, adds the
// equalities (never dropped) and then repeatedly adds the most violated
// inequality with a combined primal/dual step, dropping a working-set
// inequality whose multiplier reaches zero. The factor J = L⁻ᵀ Q and the upper
// triangular R (Jᵀ N_active = [R; 0]) are updated with Givens rotations, as in
// Goldfarb & Idnani (1983), "A numerically stable dual method for solving
// strictly convex quadratic programs", Math. Programming 27.
//
// Deterministic: no threads, no clocks, no randomness, no unordered
// containers; ties are broken by the lowest constraint index.
#include <Eigen/Dense>

#include <vector>

namespace terrace {

struct QpProblem {
  Eigen::MatrixXd H;  // n×n, symmetric positive definite
  Eigen::VectorXd g;  // n
  Eigen::MatrixXd A_eq;  // m_eq×n (may have 0 rows; a 0×0 matrix is accepted as "none")
  Eigen::VectorXd b_eq;  // m_eq
  Eigen::MatrixXd A_in;  // m_in×n (may have 0 rows; a 0×0 matrix is accepted as "none")
  Eigen::VectorXd b_in;  // m_in
};

enum class QpStatus { Optimal, Infeasible, NotConvex, MaxIterations, InvalidInput };
const char* toString(QpStatus);

struct QpOptions {
  // Cap on the steps of the inequality phase (each addition or drop of an
  // inequality counts as one iteration; adding the equalities does not count).
  int max_iterations = 200;
  // Inequality i counts as violated when  (A_in x - b_in)_i < -tol * scale_i
  // with scale_i = ‖A_in,i‖·(1 + ‖x‖∞) + |b_in,i|  (relative, row-scale
  // invariant). The same test decides whether a linearly dependent equality is
  // compatible with the earlier ones.
  double feasibility_tolerance = 1e-9;
  // A constraint whose normal n satisfies ‖J₂ᵀ n‖ ≤ tol·‖Jᵀ n‖ is treated as
  // linearly dependent on the working set (H-metric): no primal step is taken
  // along it (dependent equalities are skipped when compatible, Infeasible
  // otherwise; dependent inequalities take a pure dual step).
  double dependency_tolerance = 1e-10;
};

struct QpResult {
  QpStatus status = QpStatus::InvalidInput;
  Eigen::VectorXd x;           // the solution when Optimal; unspecified otherwise
  Eigen::VectorXd y_eq, y_in;  // multipliers (y_in ≥ 0) of the KKT system H x + g = A_eqᵀ y_eq + A_inᵀ y_in
  int iterations = 0;
  double objective = 0.0;      // ½ xᵀ H x + gᵀ x at x (when Optimal)
  std::vector<int> active_set; // indices of active inequalities at the solution (working set), ascending
};

// Reusable solver. It keeps its workspaces, so repeated solves of problems of
// the same size do not allocate (with the in-place overload below and a reused
// QpResult, a solve performs no heap allocation at all).
class DenseQpSolver {
 public:
  QpResult solve(const QpProblem& p, const QpOptions& o = {});
  // Same as above, writing into `out` and reusing its storage.
  void solve(const QpProblem& p, QpResult& out, const QpOptions& o = {});

 private:
  QpStatus run(const QpProblem& p, const QpOptions& o, QpResult& out);
  // Adds the constraint whose transformed normal is d_ (= Jᵀ n) to the working set.
  void addToWorkingSet(int code);
  // Removes working-set position pos (an inequality) and re-triangularises R.
  void dropFromWorkingSet(int pos);
  // Recomputes x and the working-set multipliers from the current factors.
  void polish(const QpProblem& p);
  double rhs(const QpProblem& p, int code) const;

  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd J_;    // n×n, J = L⁻ᵀ Q
  Eigen::MatrixXd R_;    // n×n, leading q×q block upper triangular
  Eigen::MatrixXd NeT_;  // n×m_eq, equality normals as columns
  Eigen::MatrixXd NiT_;  // n×m_in, inequality normals as columns
  Eigen::VectorXd normEq_, normIn_;  // row norms
  Eigen::VectorXd x_, d_, z_, r_, u_, s_, tmp_, tmp2_;
  std::vector<int> work_;       // working set: code k < m_eq = equality k, m_eq + i = inequality i
  std::vector<char> inWork_;    // per inequality: in the working set
  int q_ = 0;                   // working-set size
  int n_ = 0, me_ = 0, mi_ = 0;
};

}  // namespace terrace
