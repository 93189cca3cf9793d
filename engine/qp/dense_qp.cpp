#include "engine/qp/dense_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace terrace {

const char* toString(QpStatus s) {
  switch (s) {
    case QpStatus::Optimal: return "Optimal";
    case QpStatus::Infeasible: return "Infeasible";
    case QpStatus::NotConvex: return "NotConvex";
    case QpStatus::MaxIterations: return "MaxIterations";
    case QpStatus::InvalidInput: return "InvalidInput";
  }
  return "Unknown";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Length of (a, b) without overflow/underflow for extreme magnitudes.
inline double pairNorm(double a, double b) {
  const double h = std::sqrt(a * a + b * b);
  if (h > 1e-150 && h < 1e150) return h;
  return std::hypot(a, b);
}

// Plane rotation of two contiguous vectors: a ← c a + s b, b ← c b − s a.
inline void rotate(double* a, double* b, int n, double c, double s) {
  for (int k = 0; k < n; ++k) {
    const double ta = a[k];
    const double tb = b[k];
    a[k] = c * ta + s * tb;
    b[k] = c * tb - s * ta;
  }
}

// A matrix with zero rows may come with any column count (0×0 = "none").
bool constraintShapeOk(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, Eigen::Index n) {
  if (A.rows() != b.size()) return false;
  return A.rows() == 0 || A.cols() == n;
}

}  // namespace

QpResult DenseQpSolver::solve(const QpProblem& p, const QpOptions& o) {
  QpResult out;
  solve(p, out, o);
  return out;
}

void DenseQpSolver::solve(const QpProblem& p, QpResult& out, const QpOptions& o) {
  out.iterations = 0;
  out.objective = 0.0;
  out.active_set.clear();
  out.status = run(p, o, out);
}

double DenseQpSolver::rhs(const QpProblem& p, int code) const {
  return code < me_ ? p.b_eq[code] : p.b_in[code - me_];
}

void DenseQpSolver::addToWorkingSet(int code) {
  const int n = n_;
  const int q = q_;
  // Rotate d₂ = d[q..n) onto its first entry, from the bottom up; apply the
  // same rotations to the columns of J so that d = Jᵀ n stays true.
  for (int j = n - 1; j > q; --j) {
    const double b = d_[j];
    if (b == 0.0) continue;
    const double a = d_[j - 1];
    const double h = pairNorm(a, b);
    const double c = a / h;
    const double s = b / h;
    d_[j - 1] = h;
    d_[j] = 0.0;
    rotate(J_.col(j - 1).data(), J_.col(j).data(), n, c, s);
  }
  if (d_[q] < 0.0) {  // keep the diagonal of R positive
    d_[q] = -d_[q];
    J_.col(q) = -J_.col(q);
  }
  R_.col(q).head(q + 1) = d_.head(q + 1);
  work_[q] = code;
  q_ = q + 1;
  if (code >= me_) inWork_[code - me_] = 1;
}

void DenseQpSolver::dropFromWorkingSet(int pos) {
  const int n = n_;
  inWork_[work_[pos] - me_] = 0;
  for (int j = pos; j < q_ - 1; ++j) {
    work_[j] = work_[j + 1];
    u_[j] = u_[j + 1];
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
  }
  R_.col(q_ - 1).setZero();
  --q_;
  const int q = q_;
  // R is now upper Hessenberg in columns pos..q-1: zero the subdiagonal.
  for (int j = pos; j < q; ++j) {
    const double b = R_(j + 1, j);
    if (b == 0.0) continue;
    const double a = R_(j, j);
    const double h = pairNorm(a, b);
    const double c = a / h;
    const double s = b / h;
    R_(j, j) = h;
    R_(j + 1, j) = 0.0;
    for (int k = j + 1; k < q; ++k) {
      const double ta = R_(j, k);
      const double tb = R_(j + 1, k);
      R_(j, k) = c * ta + s * tb;
      R_(j + 1, k) = c * tb - s * ta;
    }
    rotate(J_.col(j).data(), J_.col(j + 1).data(), n, c, s);
  }
}

// With N the working-set normals (Jᵀ N = [R; 0]) and b_A their right-hand
// sides, the equality-constrained minimiser and its multipliers are
//   x = J₁ R⁻ᵀ b_A − J₂ J₂ᵀ g,   u = R⁻¹ (R⁻ᵀ b_A + J₁ᵀ g).
// Recomputing them removes the drift accumulated by the incremental steps.
void DenseQpSolver::polish(const QpProblem& p) {
  const int n = n_;
  const int q = q_;
  if (q < n) {
    tmp2_.head(n - q).noalias() = J_.rightCols(n - q).transpose() * p.g;
    x_.noalias() = J_.rightCols(n - q) * tmp2_.head(n - q);
    x_ = -x_;  // negate in place: -(A*b) under noalias would allocate a temporary
  } else {
    x_.setZero();
  }
  if (q == 0) return;
  for (int j = 0; j < q; ++j) tmp_[j] = rhs(p, work_[j]);
  const auto Rq = R_.topLeftCorner(q, q);
  Rq.transpose().triangularView<Eigen::Lower>().solveInPlace(tmp_.head(q));
  x_.noalias() += J_.leftCols(q) * tmp_.head(q);
  u_.head(q) = tmp_.head(q);
  u_.head(q).noalias() += J_.leftCols(q).transpose() * p.g;
  Rq.triangularView<Eigen::Upper>().solveInPlace(u_.head(q));
  for (int j = 0; j < q; ++j)
    if (work_[j] >= me_ && !(u_[j] > 0.0)) u_[j] = 0.0;
}

QpStatus DenseQpSolver::run(const QpProblem& p, const QpOptions& o, QpResult& out) {
  using Eigen::Index;
  const Index n = p.H.rows();
  // ---- validation -------------------------------------------------------
  if (n == 0 || p.H.cols() != n || p.g.size() != n || !constraintShapeOk(p.A_eq, p.b_eq, n) ||
      !constraintShapeOk(p.A_in, p.b_in, n))
    return QpStatus::InvalidInput;
  if (!p.H.allFinite() || !p.g.allFinite() || !p.A_eq.allFinite() || !p.b_eq.allFinite() ||
      !p.A_in.allFinite() || !p.b_in.allFinite())
    return QpStatus::InvalidInput;
  {
    const double hmax = p.H.cwiseAbs().maxCoeff();
    for (Index j = 0; j < n; ++j)
      for (Index i = j + 1; i < n; ++i)
        if (std::abs(p.H(i, j) - p.H(j, i)) > 1e-10 * hmax) return QpStatus::InvalidInput;
  }
  const double tol = o.feasibility_tolerance;
  const double dep = o.dependency_tolerance;
  if (!(tol >= 0.0) || !(dep >= 0.0) || o.max_iterations < 0) return QpStatus::InvalidInput;

  n_ = static_cast<int>(n);
  me_ = static_cast<int>(p.A_eq.rows());
  mi_ = static_cast<int>(p.A_in.rows());
  const int me = me_, mi = mi_;
  out.x.setZero(n);
  out.y_eq.setZero(me);
  out.y_in.setZero(mi);

  // ---- factorisation: H = L Lᵀ, J = L⁻ᵀ ------------------------------------
  llt_.compute(p.H);
  if (llt_.info() != Eigen::Success) return QpStatus::NotConvex;
  {
    const auto& L = llt_.matrixLLT();
    double minPivot = kInf, maxDiag = 0.0;
    for (Index i = 0; i < n; ++i) {
      minPivot = std::min(minPivot, L(i, i) * L(i, i));
      maxDiag = std::max(maxDiag, p.H(i, i));
    }
    // Numerically singular: not strictly convex (no silent regularisation).
    if (!(minPivot > static_cast<double>(n) * std::numeric_limits<double>::epsilon() * maxDiag))
      return QpStatus::NotConvex;
  }
  J_.setIdentity(n, n);
  llt_.matrixU().solveInPlace(J_);
  R_.setZero(n, n);

  NeT_ = p.A_eq.transpose();
  NiT_ = p.A_in.transpose();
  normEq_.resize(me);
  for (int k = 0; k < me; ++k) normEq_[k] = NeT_.col(k).norm();
  normIn_.resize(mi);
  for (int i = 0; i < mi; ++i) normIn_[i] = NiT_.col(i).norm();

  x_.resize(n);
  d_.resize(n);
  z_.resize(n);
  r_.resize(n);
  u_.setZero(n);
  s_.resize(mi);
  tmp_.resize(n);
  tmp2_.resize(n);
  work_.resize(static_cast<size_t>(n));
  inWork_.assign(static_cast<size_t>(mi), 0);
  q_ = 0;

  // Inequalities with a zero row: 0 ≥ b.
  for (int i = 0; i < mi; ++i) {
    if (normIn_[i] == 0.0) {
      if (p.b_in[i] > 0.0) return QpStatus::Infeasible;
      inWork_[i] = 2;  // never selected
    }
  }

  // Unconstrained minimum x = −H⁻¹ g = −J Jᵀ g.
  tmp_.noalias() = J_.transpose() * p.g;
  x_.noalias() = J_ * tmp_;
  x_ = -x_;  // negate in place: -(A*b) under noalias would allocate a temporary

  // Computes d = Jᵀ n, z = J₂ d₂, r = R⁻¹ d₁; returns ‖d₂‖² or −1 when the
  // normal is linearly dependent on the working set.
  auto directions = [&](const auto& normal) -> double {
    const int q = q_;
    d_.noalias() = J_.transpose() * normal;
    double d2sq = -1.0;
    if (q < n_) {
      const double s2 = d_.tail(n_ - q).squaredNorm();
      const double all = d_.squaredNorm();
      if (s2 > dep * dep * all && s2 > 0.0) {
        d2sq = s2;
        z_.noalias() = J_.rightCols(n_ - q) * d_.tail(n_ - q);
      }
    }
    if (q > 0) {
      r_.head(q) = d_.head(q);
      R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r_.head(q));
    }
    return d2sq;
  };

  // ---- equalities: added first, never dropped -----------------------------
  for (int k = 0; k < me; ++k) {
    const auto normal = NeT_.col(k);
    const double d2sq = directions(normal);
    const double res = normal.dot(x_) - p.b_eq[k];
    if (d2sq < 0.0) {  // dependent on earlier equalities: compatible or not
      const double scale = normEq_[k] * (1.0 + x_.lpNorm<Eigen::Infinity>()) + std::abs(p.b_eq[k]);
      if (std::abs(res) > tol * scale) return QpStatus::Infeasible;
      continue;  // redundant: multiplier 0
    }
    const double t = -res / d2sq;
    x_ += t * z_;
    const int q = q_;
    if (q > 0) u_.head(q) -= t * r_.head(q);
    addToWorkingSet(k);
    u_[q] = t;
  }

  // ---- inequalities: dual active-set iterations ---------------------------
  auto fill = [&]() {
    out.x = x_;
    for (int j = 0; j < q_; ++j) {
      const int c = work_[j];
      if (c < me) out.y_eq[c] = u_[j];
      else {
        out.y_in[c - me] = u_[j];
        out.active_set.push_back(c - me);
      }
    }
    std::sort(out.active_set.begin(), out.active_set.end());
  };

  // Most violated inequality (normalised by the row norm); −1 if none.
  auto selectViolated = [&]() -> int {
    if (mi == 0) return -1;
    s_.noalias() = NiT_.transpose() * x_;
    s_ -= p.b_in;
    const double xinf = x_.lpNorm<Eigen::Infinity>();
    int best = -1;
    double bestV = 0.0;
    for (int i = 0; i < mi; ++i) {
      if (inWork_[i] != 0) continue;
      const double si = s_[i];
      if (!(si < -tol * (normIn_[i] * (1.0 + xinf) + std::abs(p.b_in[i])))) continue;
      const double v = si / normIn_[i];
      if (best < 0 || v < bestV) {  // strict: lowest index wins ties
        best = i;
        bestV = v;
      }
    }
    return best;
  };

  int iterations = 0;
  bool polished = false;
  for (;;) {
    int ip = selectViolated();
    if (ip < 0) {
      if (polished) break;
      polish(p);
      polished = true;
      ip = selectViolated();
      if (ip < 0) break;
    }
    polished = false;
    const auto normal = NiT_.col(ip);
    double sp = s_[ip];
    double up = 0.0;  // multiplier of the candidate constraint
    for (;;) {
      if (iterations >= o.max_iterations) {
        out.iterations = iterations;
        fill();
        return QpStatus::MaxIterations;
      }
      const double d2sq = directions(normal);
      const int q = q_;
      // Partial (dual) step: largest step keeping working-set inequality
      // multipliers ≥ 0; the blocking one (lowest position on ties) is dropped.
      double t1 = kInf;
      int l = -1;
      for (int j = 0; j < q; ++j) {
        if (work_[j] < me || !(r_[j] > 0.0)) continue;
        const double tj = std::max(u_[j], 0.0) / r_[j];
        if (tj < t1) {
          t1 = tj;
          l = j;
        }
      }
      // Full (primal) step: makes the candidate active.
      const double t2 = d2sq > 0.0 ? -sp / d2sq : kInf;
      const double t = std::min(t1, t2);
      if (t == kInf) {  // dual unbounded: primal infeasible
        out.iterations = iterations;
        return QpStatus::Infeasible;
      }
      ++iterations;
      if (q > 0) u_.head(q) -= t * r_.head(q);
      up += t;
      if (d2sq > 0.0) x_ += t * z_;
      if (d2sq > 0.0 && t2 <= t1) {  // full step: add the candidate
        addToWorkingSet(me + ip);
        u_[q] = up;
        break;
      }
      dropFromWorkingSet(l);
      sp = normal.dot(x_) - p.b_in[ip];
    }
  }

  out.iterations = iterations;
  fill();
  tmp_.noalias() = p.H * x_;
  out.objective = 0.5 * x_.dot(tmp_) + p.g.dot(x_);
  return QpStatus::Optimal;
}

}  // namespace terrace
