// Tests of terrace_qp (engine/qp/dense_qp.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "engine/qp/dense_qp.hpp"
#include "tests/qp/qp_test_util.hpp"

#include "tests/common/allocation_counter.hpp"

namespace terrace {
namespace {

using qptest::Lcg;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- KKT certificate ---------------------------------------------------------
::testing::AssertionResult kktHolds(const QpProblem& p, const QpResult& r, double statTol = 1e-8,
                                    double feasTol = 1e-8, double compTol = 1e-9) {
  if (r.status != QpStatus::Optimal)
    return ::testing::AssertionFailure() << "status " << toString(r.status);
  const long n = p.H.rows(), me = p.A_eq.rows(), mi = p.A_in.rows();
  if (r.x.size() != n || r.y_eq.size() != me || r.y_in.size() != mi)
    return ::testing::AssertionFailure() << "result sizes";
  const MatrixXd Ae = me ? p.A_eq : MatrixXd::Zero(0, n);
  const MatrixXd Ai = mi ? p.A_in : MatrixXd::Zero(0, n);
  const VectorXd res = p.H * r.x + p.g - Ae.transpose() * r.y_eq - Ai.transpose() * r.y_in;
  const VectorXd mag = p.H.cwiseAbs() * r.x.cwiseAbs() + p.g.cwiseAbs() +
                       Ae.transpose().cwiseAbs() * r.y_eq.cwiseAbs() + Ai.transpose().cwiseAbs() * r.y_in.cwiseAbs();
  const double scale = 1.0 + mag.lpNorm<Eigen::Infinity>();
  if (res.lpNorm<Eigen::Infinity>() > statTol * scale)
    return ::testing::AssertionFailure() << "stationarity " << res.lpNorm<Eigen::Infinity>() << " scale " << scale;
  const VectorXd rowMagE = Ae.cwiseAbs() * r.x.cwiseAbs();
  for (long i = 0; i < me; ++i) {
    const double e = Ae.row(i).dot(r.x) - p.b_eq[i];
    if (std::abs(e) > feasTol * (1.0 + rowMagE[i] + std::abs(p.b_eq[i])))
      return ::testing::AssertionFailure() << "equality " << i << " residual " << e;
  }
  const VectorXd rowMagI = Ai.cwiseAbs() * r.x.cwiseAbs();
  for (long i = 0; i < mi; ++i) {
    const double s = Ai.row(i).dot(r.x) - p.b_in[i];
    if (s < -feasTol * (1.0 + rowMagI[i] + std::abs(p.b_in[i])))
      return ::testing::AssertionFailure() << "inequality " << i << " violated by " << s;
    if (r.y_in[i] < -1e-12) return ::testing::AssertionFailure() << "y_in[" << i << "] = " << r.y_in[i];
    if (std::abs(r.y_in[i] * s) > compTol)
      return ::testing::AssertionFailure() << "complementarity " << i << ": y " << r.y_in[i] << " s " << s;
  }
  // Active set: ascending, exactly the constraints that may carry a multiplier.
  std::vector<char> act(static_cast<size_t>(mi), 0);
  for (size_t k = 0; k < r.active_set.size(); ++k) {
    const int i = r.active_set[k];
    if (i < 0 || i >= mi) return ::testing::AssertionFailure() << "active index out of range";
    if (k > 0 && r.active_set[k - 1] >= i) return ::testing::AssertionFailure() << "active set not ascending";
    act[static_cast<size_t>(i)] = 1;
  }
  for (long i = 0; i < mi; ++i)
    if (!act[static_cast<size_t>(i)] && r.y_in[i] != 0.0)
      return ::testing::AssertionFailure() << "multiplier on inactive " << i;
  const double obj = 0.5 * r.x.dot(p.H * r.x) + p.g.dot(r.x);
  if (std::abs(obj - r.objective) > 1e-10 * (1.0 + std::abs(obj)))
    return ::testing::AssertionFailure() << "objective " << r.objective << " vs " << obj;
  return ::testing::AssertionSuccess();
}

// ---- independent references ----------------------------------------------------
// Solves the equality-constrained QP with rows A x = b through the full KKT
// matrix [H −Aᵀ; A 0] [x; y] = [−g; b]; false if that matrix is singular.
bool kktSolve(const MatrixXd& H, const VectorXd& g, const MatrixXd& A, const VectorXd& b, VectorXd& x, VectorXd& y) {
  const long n = H.rows(), m = A.rows();
  MatrixXd K = MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = H;
  if (m) {
    K.topRightCorner(n, m) = -A.transpose();
    K.bottomLeftCorner(m, n) = A;
  }
  VectorXd rhs(n + m);
  rhs << -g, b;
  Eigen::FullPivLU<MatrixXd> lu(K);
  lu.setThreshold(1e-10);
  if (lu.rank() < n + m) return false;
  const VectorXd sol = lu.solve(rhs);
  x = sol.head(n);
  y = sol.tail(m);
  return true;
}

// Brute force over all subsets of inequalities treated as equalities: the
// minimum objective over the primal-feasible subset solutions is the optimum.
double bruteForce(const QpProblem& p, VectorXd& xBest) {
  const long n = p.H.rows(), me = p.A_eq.rows(), mi = p.A_in.rows();
  double best = std::numeric_limits<double>::infinity();
  for (long mask = 0; mask < (1L << mi); ++mask) {
    const long k = __builtin_popcountl(static_cast<unsigned long>(mask));
    if (me + k > n) continue;
    MatrixXd A(me + k, n);
    VectorXd b(me + k);
    if (me) {
      A.topRows(me) = p.A_eq;
      b.head(me) = p.b_eq;
    }
    long row = me;
    for (long i = 0; i < mi; ++i)
      if (mask & (1L << i)) {
        A.row(row) = p.A_in.row(i);
        b[row++] = p.b_in[i];
      }
    VectorXd x, y;
    if (!kktSolve(p.H, p.g, A, b, x, y)) continue;
    if (mi && ((p.A_in * x - p.b_in).array() < -1e-9).any()) continue;
    const double obj = 0.5 * x.dot(p.H * x) + p.g.dot(x);
    if (obj < best) {
      best = obj;
      xBest = x;
    }
  }
  return best;
}

// Random strictly convex problem that is feasible by construction: a point x0
// is chosen first; equalities pass through it, inequalities hold at it with a
// slack that is zero for a fraction `tight` of them (degenerate vertices).
QpProblem randomProblem(Lcg& rng, int n, int me, int mi, double tight = 0.3, VectorXd* point = nullptr) {
  QpProblem p;
  MatrixXd B(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) B(i, j) = rng.sym();
  p.H = B.transpose() * B;
  p.H = 0.5 * (p.H + p.H.transpose()).eval();
  p.H.diagonal().array() += rng.range(0.05, 1.0);
  p.g.resize(n);
  for (int i = 0; i < n; ++i) p.g[i] = 10.0 * rng.sym();
  VectorXd x0(n);
  for (int i = 0; i < n; ++i) x0[i] = rng.sym();
  p.A_eq.resize(me, n);
  for (int i = 0; i < me; ++i) {
    const double rowScale = std::pow(10.0, rng.sym());
    for (int j = 0; j < n; ++j) p.A_eq(i, j) = rowScale * rng.sym();
  }
  p.b_eq = p.A_eq * x0;
  p.A_in.resize(mi, n);
  p.b_in.resize(mi);
  for (int i = 0; i < mi; ++i) {
    const double rowScale = std::pow(10.0, rng.sym());
    for (int j = 0; j < n; ++j) p.A_in(i, j) = rowScale * rng.sym();
    const double slack = rng.uniform() < tight ? 0.0 : rng.range(0.0, 1.0);
    p.b_in[i] = p.A_in.row(i).dot(x0) - slack;
  }
  if (point) *point = x0;
  return p;
}

bool bitEqual(const VectorXd& a, const VectorXd& b) {
  // memcmp's pointers must not be null, even for no bytes (an empty vector's data() is).
  return a.size() == b.size() && (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0);
}

// ---- 1. small problems solved by hand -------------------------------------------
TEST(DenseQp, Unconstrained) {
  QpProblem p;
  p.H.resize(2, 2);
  p.H << 4, 1, 1, 2;
  p.g = VectorXd::Ones(2);
  DenseQpSolver s;
  const QpResult r = s.solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  // x = −H⁻¹ g = −(1/7)[2 −1; −1 4][1; 1] = (−1/7, −3/7); f = ½ gᵀx = −2/7.
  EXPECT_NEAR(r.x[0], -1.0 / 7.0, 1e-15);
  EXPECT_NEAR(r.x[1], -3.0 / 7.0, 1e-15);
  EXPECT_NEAR(r.objective, -2.0 / 7.0, 1e-15);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_TRUE(r.active_set.empty());
  EXPECT_TRUE(kktHolds(p, r));
}

TEST(DenseQp, OneEquality) {
  // min ½(x₁² + x₂²) s.t. x₁ + x₂ = 1  →  x = (½, ½), y = ½, f = ¼.
  QpProblem p;
  p.H = MatrixXd::Identity(2, 2);
  p.g = VectorXd::Zero(2);
  p.A_eq = MatrixXd::Ones(1, 2);
  p.b_eq = VectorXd::Ones(1);
  DenseQpSolver s;
  const QpResult r = s.solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x[0], 0.5, 1e-15);
  EXPECT_NEAR(r.x[1], 0.5, 1e-15);
  EXPECT_NEAR(r.y_eq[0], 0.5, 1e-15);
  EXPECT_NEAR(r.objective, 0.25, 1e-15);
  EXPECT_TRUE(kktHolds(p, r));
}

QpProblem box2d(double tx, double ty) {
  // min ½‖x − t‖²  s.t. −1 ≤ xᵢ ≤ 1, rows: x₁ ≥ −1, −x₁ ≥ −1, x₂ ≥ −1, −x₂ ≥ −1.
  QpProblem p;
  p.H = MatrixXd::Identity(2, 2);
  p.g = -Eigen::Vector2d(tx, ty);
  p.A_in.resize(4, 2);
  p.A_in << 1, 0, -1, 0, 0, 1, 0, -1;
  p.b_in = -VectorXd::Ones(4);
  return p;
}

TEST(DenseQp, BoxCorner) {
  const QpProblem p = box2d(2.0, -3.0);
  DenseQpSolver s;
  const QpResult r = s.solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x[0], 1.0, 1e-14);
  EXPECT_NEAR(r.x[1], -1.0, 1e-14);
  EXPECT_EQ(r.active_set, (std::vector<int>{1, 2}));
  // H x + g = (−1, 2) = 1·(−1, 0) + 2·(0, 1).
  EXPECT_NEAR(r.y_in[1], 1.0, 1e-14);
  EXPECT_NEAR(r.y_in[2], 2.0, 1e-14);
  EXPECT_EQ(r.y_in[0], 0.0);
  EXPECT_EQ(r.y_in[3], 0.0);
  EXPECT_NEAR(r.objective, -4.0, 1e-14);  // ½·2 − 2·1 + 3·(−1)
  EXPECT_TRUE(kktHolds(p, r));
}

TEST(DenseQp, UnconstrainedMinimumFeasible) {
  const QpProblem p = box2d(0.3, -0.2);
  DenseQpSolver s;
  const QpResult r = s.solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x[0], 0.3, 1e-15);
  EXPECT_NEAR(r.x[1], -0.2, 1e-15);
  EXPECT_TRUE(r.active_set.empty());
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.y_in, VectorXd::Zero(4));
  EXPECT_TRUE(kktHolds(p, r));
}

TEST(DenseQp, EqualityAndInequality) {
  // min ½‖x‖² s.t. x₁ + x₂ + x₃ = 3, x₁ ≤ 0.5  →  x = (0.5, 1.25, 1.25).
  QpProblem p;
  p.H = MatrixXd::Identity(3, 3);
  p.g = VectorXd::Zero(3);
  p.A_eq = MatrixXd::Ones(1, 3);
  p.b_eq = VectorXd::Constant(1, 3.0);
  p.A_in = Eigen::RowVector3d(-1, 0, 0);
  p.b_in = VectorXd::Constant(1, -0.5);
  DenseQpSolver s;
  const QpResult r = s.solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x[0], 0.5, 1e-14);
  EXPECT_NEAR(r.x[1], 1.25, 1e-14);
  EXPECT_NEAR(r.x[2], 1.25, 1e-14);
  EXPECT_NEAR(r.y_eq[0], 1.25, 1e-14);
  EXPECT_NEAR(r.y_in[0], 0.75, 1e-14);
  EXPECT_TRUE(kktHolds(p, r));
}

// ---- 2. random strictly convex problems ----------------------------------------
TEST(DenseQp, RandomProblemsSatisfyKkt) {
  Lcg rng(12345);
  DenseQpSolver s;
  int withActive = 0, total = 0, maxIter = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + rng.below(30);
    const int me = trial % 4 == 0 ? std::min(n, 12) : rng.below(std::min(n, 12) + 1);
    const int mi = trial % 4 == 1 ? 40 : rng.below(41);
    const QpProblem p = randomProblem(rng, n, me, mi, trial % 3 == 0 ? 0.6 : 0.2);
    const QpResult r = s.solve(p);
    ASSERT_TRUE(kktHolds(p, r)) << "trial " << trial << " n=" << n << " me=" << me << " mi=" << mi;
    ++total;
    if (!r.active_set.empty()) ++withActive;
    maxIter = std::max(maxIter, r.iterations);
  }
  // The instances must exercise the inequality machinery.
  EXPECT_GT(withActive, total / 2);
  EXPECT_GT(maxIter, 5);
}

TEST(DenseQp, FullSizeRandomProblems) {
  Lcg rng(777);
  DenseQpSolver s;
  for (int trial = 0; trial < 100; ++trial) {
    const QpProblem p = randomProblem(rng, 30, 12, 40, 0.3);
    const QpResult r = s.solve(p);
    ASSERT_TRUE(kktHolds(p, r)) << "trial " << trial;
    EXPECT_FALSE(r.active_set.empty()) << "trial " << trial;
  }
}

TEST(DenseQp, EqualityOnlyMatchesClosedForm) {
  Lcg rng(99);
  DenseQpSolver s;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + rng.below(30);
    const int me = rng.below(std::min(n, 12) + 1);
    const QpProblem p = randomProblem(rng, n, me, 0);
    const QpResult r = s.solve(p);
    ASSERT_TRUE(kktHolds(p, r)) << "trial " << trial;
    VectorXd x, y;
    ASSERT_TRUE(kktSolve(p.H, p.g, p.A_eq, p.b_eq, x, y));
    EXPECT_LE((r.x - x).lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + x.lpNorm<Eigen::Infinity>())) << "trial " << trial;
    EXPECT_LE((r.y_eq - y).lpNorm<Eigen::Infinity>(), 1e-8 * (1.0 + y.lpNorm<Eigen::Infinity>())) << "trial " << trial;
    const double obj = 0.5 * x.dot(p.H * x) + p.g.dot(x);
    EXPECT_NEAR(r.objective, obj, 1e-10 * (1.0 + std::abs(obj))) << "trial " << trial;
  }
}

TEST(DenseQp, SmallProblemsMatchBruteForce) {
  Lcg rng(2024);
  DenseQpSolver s;
  int active = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + rng.below(5);
    const int me = rng.below(std::min(n - 1, 2) + 1);
    const int mi = 1 + rng.below(7);
    const QpProblem p = randomProblem(rng, n, me, mi, 0.3);
    const QpResult r = s.solve(p);
    ASSERT_TRUE(kktHolds(p, r)) << "trial " << trial;
    VectorXd xb;
    const double best = bruteForce(p, xb);
    ASSERT_TRUE(std::isfinite(best)) << "trial " << trial;
    EXPECT_NEAR(r.objective, best, 1e-9 * (1.0 + std::abs(best))) << "trial " << trial;
    EXPECT_LE((r.x - xb).lpNorm<Eigen::Infinity>(), 1e-7 * (1.0 + xb.lpNorm<Eigen::Infinity>())) << "trial " << trial;
    if (!r.active_set.empty()) ++active;
  }
  EXPECT_GT(active, 100);
}

TEST(DenseQp, DegenerateRandomProblemsWithDuplicatedRows) {
  // Many constraints through the same point, plus exact and scaled copies of
  // inequality rows and duplicated (compatible) equality rows.
  Lcg rng(4242);
  DenseQpSolver s;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + rng.below(20);
    const int me = rng.below(std::min(n - 1, 6) + 1);
    const int mi = 1 + rng.below(25);
    QpProblem p = randomProblem(rng, n, me, mi, 0.7);
    const int dupIn = 1 + rng.below(mi);
    MatrixXd A(mi + dupIn, n);
    VectorXd b(mi + dupIn);
    A.topRows(mi) = p.A_in;
    b.head(mi) = p.b_in;
    for (int k = 0; k < dupIn; ++k) {
      const int src = rng.below(mi);
      const double scale = k % 2 ? 1.0 : rng.range(0.5, 4.0);
      A.row(mi + k) = scale * p.A_in.row(src);
      b[mi + k] = scale * p.b_in[src];
    }
    p.A_in = A;
    p.b_in = b;
    if (me > 0) {
      MatrixXd Ae(me + 1, n);
      VectorXd be(me + 1);
      Ae.topRows(me) = p.A_eq;
      be.head(me) = p.b_eq;
      const int src = rng.below(me);
      Ae.row(me) = -2.0 * p.A_eq.row(src);
      be[me] = -2.0 * p.b_eq[src];
      p.A_eq = Ae;
      p.b_eq = be;
    }
    const QpResult r = s.solve(p);
    ASSERT_TRUE(kktHolds(p, r)) << "trial " << trial << " n=" << n << " me=" << me << " mi=" << mi;
  }
}

// ---- 3. failure modes and degenerate inputs -----------------------------------
TEST(DenseQp, InfeasibleInequalities) {
  // x ≥ 1 and x ≤ 0.
  QpProblem p;
  p.H = MatrixXd::Identity(1, 1);
  p.g = VectorXd::Zero(1);
  p.A_in.resize(2, 1);
  p.A_in << 1, -1;
  p.b_in = Eigen::Vector2d(1.0, 0.0);
  DenseQpSolver s;
  EXPECT_EQ(s.solve(p).status, QpStatus::Infeasible);
  // Feasible again once the bounds overlap: x ≥ 1, x ≤ 2 → x = 1.
  p.b_in = Eigen::Vector2d(1.0, -2.0);
  const QpResult r = s.solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x[0], 1.0, 1e-15);
}

TEST(DenseQp, InfeasibleMixed) {
  // x₁ + x₂ = 1, x₁ ≥ 1, x₂ ≥ 1 (a polyhedron that is empty only jointly).
  QpProblem p;
  p.H = MatrixXd::Identity(2, 2);
  p.g = VectorXd::Zero(2);
  p.A_eq = MatrixXd::Ones(1, 2);
  p.b_eq = VectorXd::Ones(1);
  p.A_in = MatrixXd::Identity(2, 2);
  p.b_in = VectorXd::Ones(2);
  DenseQpSolver s;
  EXPECT_EQ(s.solve(p).status, QpStatus::Infeasible);
  // A zero inequality row 0 ≥ b: infeasible iff b > 0.
  QpProblem z = box2d(0.0, 0.0);
  z.A_in.conservativeResize(5, 2);
  z.A_in.row(4).setZero();
  z.b_in.conservativeResize(5);
  z.b_in[4] = 1e-3;
  EXPECT_EQ(s.solve(z).status, QpStatus::Infeasible);
  z.b_in[4] = -1.0;
  EXPECT_EQ(s.solve(z).status, QpStatus::Optimal);
}

TEST(DenseQp, HiddenInfeasibilityDetected) {
  // A feasible random problem plus one row that contradicts a positive
  // combination of its rows (Farkas): with c = Σ λᵢ aᵢ (λ ≥ 0 on inequalities,
  // any sign on equalities) every feasible x has cᵀx ≥ Σ λᵢ bᵢ, so adding
  // −cᵀx ≥ −(Σ λᵢ bᵢ) + δ makes it infeasible. The control −cᵀx ≥ −cᵀx₀ − δ
  // (x₀ the construction point) keeps it feasible.
  Lcg rng(606);
  DenseQpSolver s;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + rng.below(29);
    const int me = rng.below(std::min(n - 1, 12) + 1);
    const int mi = 2 + rng.below(39);
    VectorXd x0;
    QpProblem p = randomProblem(rng, n, me, mi, 0.3, &x0);
    VectorXd c = VectorXd::Zero(n);
    double beta = 0.0;
    for (int i = 0; i < mi; ++i)
      if (rng.uniform() < 0.3) {
        const double l = rng.range(0.1, 1.0);
        c += l * p.A_in.row(i).transpose();
        beta += l * p.b_in[i];
      }
    for (int i = 0; i < me; ++i) {
      const double l = rng.sym();
      c += l * p.A_eq.row(i).transpose();
      beta += l * p.b_eq[i];
    }
    if (c.norm() < 1e-3) continue;
    p.A_in.conservativeResize(mi + 1, n);
    p.b_in.conservativeResize(mi + 1);
    p.A_in.row(mi) = -c.transpose();
    const double delta = 1e-3 * (c.norm() + std::abs(beta));
    p.b_in[mi] = -beta + delta;
    EXPECT_EQ(s.solve(p).status, QpStatus::Infeasible) << "trial " << trial;
    p.b_in[mi] = -c.dot(x0) - delta;  // x0 satisfies it: feasible
    const QpResult r = s.solve(p);
    EXPECT_TRUE(kktHolds(p, r)) << "trial " << trial;
  }
}

TEST(DenseQp, IncompatibleEqualities) {
  QpProblem p;
  p.H = MatrixXd::Identity(3, 3);
  p.g = VectorXd::Zero(3);
  p.A_eq.resize(2, 3);
  p.A_eq << 1, 1, 0, 2, 2, 0;
  p.b_eq = Eigen::Vector2d(1.0, 3.0);
  DenseQpSolver s;
  EXPECT_EQ(s.solve(p).status, QpStatus::Infeasible);
  // More equalities than variables, inconsistent.
  p.A_eq.resize(4, 3);
  p.A_eq << 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1;
  p.b_eq = Eigen::Vector4d(1, 1, 1, 4);
  EXPECT_EQ(s.solve(p).status, QpStatus::Infeasible);
  // A zero equality row with a non-zero right-hand side.
  p.A_eq = MatrixXd::Zero(1, 3);
  p.b_eq = VectorXd::Ones(1);
  EXPECT_EQ(s.solve(p).status, QpStatus::Infeasible);
}

TEST(DenseQp, RedundantEqualities) {
  // x₁ + x₂ = 1 three times (one scaled) and x₁ − x₂ = 0 → x = (½, ½, 0).
  QpProblem p;
  p.H = MatrixXd::Identity(3, 3);
  p.g = Eigen::Vector3d(0, 0, 1);
  p.A_eq.resize(4, 3);
  p.A_eq << 1, 1, 0, 1, 1, 0, 1, -1, 0, 3, 3, 0;
  p.b_eq = Eigen::Vector4d(1, 1, 0, 3);
  DenseQpSolver s;
  const QpResult r = s.solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x[0], 0.5, 1e-14);
  EXPECT_NEAR(r.x[1], 0.5, 1e-14);
  EXPECT_NEAR(r.x[2], -1.0, 1e-14);
  EXPECT_TRUE(kktHolds(p, r));
  // As many independent equalities as variables, plus a redundant one.
  p.A_eq.resize(4, 3);
  p.A_eq << 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1;
  p.b_eq = Eigen::Vector4d(1, 2, 3, 6);
  const QpResult r2 = s.solve(p);
  ASSERT_EQ(r2.status, QpStatus::Optimal);
  EXPECT_NEAR(r2.x[0], 1.0, 1e-14);
  EXPECT_NEAR(r2.x[1], 2.0, 1e-14);
  EXPECT_NEAR(r2.x[2], 3.0, 1e-14);
  EXPECT_TRUE(kktHolds(p, r2));
}

TEST(DenseQp, DuplicatedInequalities) {
  // min ½‖x − (2, 2)‖² s.t. x₁ ≤ 1 (four copies, two scaled), x₁ + x₂ ≤ 2
  // (twice) → x = (1, 1), a degenerate vertex with six active rows.
  QpProblem p;
  p.H = MatrixXd::Identity(2, 2);
  p.g = -Eigen::Vector2d(2, 2);
  p.A_in.resize(6, 2);
  p.A_in << -1, 0, -1, 0, -2, 0, -1, -1, -0.5, 0, -1, -1;
  p.b_in.resize(6);
  p.b_in << -1, -1, -2, -2, -0.5, -2;
  DenseQpSolver s;
  const QpResult r = s.solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x[0], 1.0, 1e-14);
  EXPECT_NEAR(r.x[1], 1.0, 1e-14);
  EXPECT_NEAR(r.objective, -3.0, 1e-13);  // ½·2 − 4
  EXPECT_TRUE(kktHolds(p, r));
  // The same problem without the copies has the same x.
  QpProblem q = p;
  q.A_in = p.A_in.topRows(1);
  q.A_in.conservativeResize(2, 2);
  q.A_in.row(1) = p.A_in.row(3);
  q.b_in = Eigen::Vector2d(-1, -2);
  const QpResult rq = s.solve(q);
  ASSERT_EQ(rq.status, QpStatus::Optimal);
  EXPECT_NEAR((r.x - rq.x).norm(), 0.0, 1e-14);
}

TEST(DenseQp, NotConvex) {
  QpProblem p;
  p.H.resize(2, 2);
  p.H << 1, 2, 2, 1;  // eigenvalues 3, −1
  p.g = VectorXd::Zero(2);
  DenseQpSolver s;
  EXPECT_EQ(s.solve(p).status, QpStatus::NotConvex);
  p.H << 1, 1, 1, 1;  // positive semidefinite, singular
  EXPECT_EQ(s.solve(p).status, QpStatus::NotConvex);
  p.H << -1, 0, 0, -1;
  EXPECT_EQ(s.solve(p).status, QpStatus::NotConvex);
  p.H = MatrixXd::Zero(2, 2);
  EXPECT_EQ(s.solve(p).status, QpStatus::NotConvex);
  p.H << 1, 0, 0, 1e-20;  // numerically singular
  EXPECT_EQ(s.solve(p).status, QpStatus::NotConvex);
  p.H << 1, 0, 0, 1e-6;  // ill-conditioned but positive definite
  EXPECT_EQ(s.solve(p).status, QpStatus::Optimal);
}

TEST(DenseQp, InvalidInput) {
  const QpProblem good = box2d(2.0, -3.0);
  DenseQpSolver s;
  ASSERT_EQ(s.solve(good).status, QpStatus::Optimal);
  QpProblem p = good;
  p.g[1] = kNaN;
  EXPECT_EQ(s.solve(p).status, QpStatus::InvalidInput);
  p = good;
  p.H(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(s.solve(p).status, QpStatus::InvalidInput);
  p = good;
  p.A_in(2, 1) = kNaN;
  EXPECT_EQ(s.solve(p).status, QpStatus::InvalidInput);
  p = good;
  p.b_in[0] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(s.solve(p).status, QpStatus::InvalidInput);
  p = good;
  p.g = VectorXd::Zero(3);  // wrong size
  EXPECT_EQ(s.solve(p).status, QpStatus::InvalidInput);
  p = good;
  p.H = MatrixXd::Identity(2, 3);  // not square
  EXPECT_EQ(s.solve(p).status, QpStatus::InvalidInput);
  p = good;
  p.A_in = MatrixXd::Ones(4, 3);  // wrong column count
  EXPECT_EQ(s.solve(p).status, QpStatus::InvalidInput);
  p = good;
  p.b_in = VectorXd::Zero(3);  // rows ≠ rhs size
  EXPECT_EQ(s.solve(p).status, QpStatus::InvalidInput);
  p = good;
  p.A_eq = MatrixXd::Ones(1, 2);  // b_eq missing
  EXPECT_EQ(s.solve(p).status, QpStatus::InvalidInput);
  p = good;
  p.H(0, 1) = 0.5;  // not symmetric
  EXPECT_EQ(s.solve(p).status, QpStatus::InvalidInput);
  p = QpProblem{};  // empty
  EXPECT_EQ(s.solve(p).status, QpStatus::InvalidInput);
  // The solver is still usable afterwards.
  EXPECT_EQ(s.solve(good).status, QpStatus::Optimal);
}

TEST(DenseQp, IterationCap) {
  Lcg rng(5);
  const QpProblem p = randomProblem(rng, 20, 4, 40, 0.3);
  DenseQpSolver s;
  const QpResult full = s.solve(p);
  ASSERT_EQ(full.status, QpStatus::Optimal);
  ASSERT_GE(full.iterations, 3);
  QpOptions o;
  o.max_iterations = full.iterations - 1;
  const QpResult capped = s.solve(p, o);
  EXPECT_EQ(capped.status, QpStatus::MaxIterations);
  EXPECT_EQ(capped.iterations, full.iterations - 1);
  o.max_iterations = full.iterations;
  EXPECT_EQ(s.solve(p, o).status, QpStatus::Optimal);
}

TEST(DenseQp, ToString) {
  EXPECT_STREQ(toString(QpStatus::Optimal), "Optimal");
  EXPECT_STREQ(toString(QpStatus::Infeasible), "Infeasible");
  EXPECT_STREQ(toString(QpStatus::NotConvex), "NotConvex");
  EXPECT_STREQ(toString(QpStatus::MaxIterations), "MaxIterations");
  EXPECT_STREQ(toString(QpStatus::InvalidInput), "InvalidInput");
}

// ---- 4. determinism ------------------------------------------------------------
TEST(DenseQp, DeterministicBitIdentical) {
  Lcg rng(31337);
  std::vector<QpProblem> problems;
  problems.push_back(qptest::makeWbcProblem(1));
  for (int k = 0; k < 10; ++k) problems.push_back(randomProblem(rng, 5 + 2 * k, k, 4 * k, 0.4));
  DenseQpSolver reused;
  for (const QpProblem& p : problems) {
    const QpResult a = reused.solve(p);
    const QpResult b = reused.solve(p);
    ASSERT_EQ(a.status, QpStatus::Optimal);
    // A fresh solver, and one that just solved a problem of another size.
    DenseQpSolver fresh;
    const QpResult c = fresh.solve(p);
    DenseQpSolver other;
    (void)other.solve(problems[(&p - problems.data() + 1) % problems.size()]);
    const QpResult d = other.solve(p);
    for (const QpResult* r : {&b, &c, &d}) {
      EXPECT_EQ(r->status, a.status);
      EXPECT_TRUE(bitEqual(r->x, a.x));
      EXPECT_TRUE(bitEqual(r->y_eq, a.y_eq));
      EXPECT_TRUE(bitEqual(r->y_in, a.y_in));
      EXPECT_EQ(r->active_set, a.active_set);
      EXPECT_EQ(r->iterations, a.iterations);
      EXPECT_EQ(std::memcmp(&r->objective, &a.objective, sizeof(double)), 0);
    }
  }
}

// ---- 5. WBC-like instance ------------------------------------------------------
TEST(DenseQp, WbcLikeInstance) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    VectorXd x0;
    const QpProblem p = qptest::makeWbcProblem(seed, &x0);
    ASSERT_EQ(p.H.rows(), 30);
    ASSERT_EQ(p.A_eq.rows(), 12);
    ASSERT_EQ(p.A_in.rows(), 40);
    // The construction really is feasible at x0.
    ASSERT_LE((p.A_eq * x0 - p.b_eq).lpNorm<Eigen::Infinity>(), 1e-9);
    ASSERT_GE((p.A_in * x0 - p.b_in).minCoeff(), 0.0);
    DenseQpSolver s;
    const QpResult r = s.solve(p);
    ASSERT_TRUE(kktHolds(p, r)) << "seed " << seed;
    // Both kinds of inequality are exercised: friction (rows 0..15) and torque (16..39).
    int friction = 0, torque = 0;
    for (int i : r.active_set) (i < 16 ? friction : torque)++;
    EXPECT_GE(torque, 1) << "seed " << seed;
    if (seed == 1) {
      EXPECT_GE(friction, 1);
      std::printf("WBC seed 1: %d iterations, %zu active (%d friction, %d torque), objective %.6f\n",
                  r.iterations, r.active_set.size(), friction, torque, r.objective);
    }
    // Physical reading: forces inside the pyramids (hence f_z ≥ 0).
    for (int k = 0; k < 4; ++k) EXPECT_GE(r.x[18 + 3 * k + 2], -1e-9) << "seed " << seed;
  }
}

// ---- workspaces: no heap allocation on repeated solves of the same size ------------
TEST(DenseQp, RepeatedSolvesDoNotAllocate) {
  const QpProblem p = qptest::makeWbcProblem(3);
  Lcg rng(8);
  const QpProblem q = randomProblem(rng, 30, 12, 40, 0.3);
  DenseQpSolver s;
  QpResult out;
  s.solve(p, out);
  ASSERT_EQ(out.status, QpStatus::Optimal);
  s.solve(q, out);  // same sizes, different data; warms the result's capacity
  ASSERT_EQ(out.status, QpStatus::Optimal);
  // The counter itself works.
  allocation_counter::start();
  void* volatile probe = std::malloc(64);
  const long probed = allocation_counter::stop();
  std::free(probe);
  ASSERT_EQ(probed, 1);
  allocation_counter::start();
  s.solve(p, out);
  s.solve(q, out);
  s.solve(p, out);
  EXPECT_EQ(allocation_counter::stop(), 0);
  EXPECT_EQ(out.status, QpStatus::Optimal);
}

}  // namespace
}  // namespace terrace
