#pragma once
// Shared by test_qp and bench_qp: a seeded LCG and a whole-body-controller-like
// QP instance (30 variables, 12 equalities, 40 inequalities).
#include <cstdint>

#include "engine/qp/dense_qp.hpp"

namespace terrace::qptest {

// 64-bit LCG (Knuth's MMIX constants); top 53 bits → [0, 1).
struct Lcg {
  std::uint64_t state;
  explicit Lcg(std::uint64_t seed) : state(seed * 2862933555777941757ULL + 3037000493ULL) {}
  double uniform() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  }
  double sym() { return 2.0 * uniform() - 1.0; }  // [-1, 1)
  double range(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int below(int n) { return static_cast<int>(uniform() * n); }
};

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// Quadruped in trot: x = [q̈ (6 base + 12 joints); f (4 feet × 3)].
//  equalities (12): floating-base rows of M q̈ + h = Sᵀτ + J_cᵀ f (6), and
//                   no acceleration of the two stance feet J_c q̈ + J̇q̇ = 0 (6);
//  inequalities (40): friction pyramid μ f_z ± f_x ≥ 0, μ f_z ± f_y ≥ 0 per foot
//                   (16), and τ_min ≤ τ = M_j q̈ + h_j − J_cjᵀ f ≤ τ_max (24);
//  cost: weighted tracking of an aggressive desired q̈ plus a base-task term
//        and a small force regularisation.
// A feasible point (q̈₀, f₀) is chosen first and the bias terms are derived
// from it, so the instance is feasible by construction.
inline QpProblem makeWbcProblem(std::uint64_t seed, Eigen::VectorXd* feasible_point = nullptr) {
  Lcg rng(seed);
  constexpr int nq = 18, nf = 12, n = nq + nf, nj = 12;
  const double mass = 12.0, grav = 9.81, mu = 0.6;

  // Mass matrix: SPD, heavier base block.
  Eigen::MatrixXd B(nq, nq);
  for (int i = 0; i < nq; ++i)
    for (int j = 0; j < nq; ++j) B(i, j) = 0.3 * rng.sym();
  Eigen::MatrixXd M = B.transpose() * B;
  for (int i = 0; i < 3; ++i) M(i, i) += mass;
  for (int i = 3; i < 6; ++i) M(i, i) += 0.4;
  for (int i = 6; i < nq; ++i) M(i, i) += 0.05;
  M = 0.5 * (M + M.transpose()).eval();

  // Foot contact Jacobians (linear velocity of each foot), 12×18.
  Eigen::MatrixXd Jc = Eigen::MatrixXd::Zero(nf, nq);
  const double hx[4] = {0.2, 0.2, -0.2, -0.2}, hy[4] = {0.12, -0.12, 0.12, -0.12};
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector3d rfoot(hx[k], hy[k], -0.3);
    for (int i = 0; i < 3; ++i) rfoot[i] += 0.02 * rng.sym();
    Jc.block<3, 3>(3 * k, 0).setIdentity();
    Jc.block<3, 3>(3 * k, 3) = -skew(rfoot);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Jc(3 * k + i, 6 + 3 * k + j) = 0.3 * rng.sym() + (i == j ? 0.25 : 0.0);
  }

  // Feasible point: small accelerations, forces strictly inside the cones.
  Eigen::VectorXd qdd0(nq), f0(nf);
  for (int i = 0; i < nq; ++i) qdd0[i] = 0.5 * rng.sym();
  const bool stance[4] = {true, false, false, true};
  for (int k = 0; k < 4; ++k) {
    const double fz = stance[k] ? mass * grav / 2.0 * rng.range(0.8, 1.2) : rng.range(1.0, 5.0);
    for (int i = 0; i < 2; ++i) f0[3 * k + i] = 0.3 * mu * fz * rng.sym();
    f0[3 * k + 2] = fz;
  }
  Eigen::VectorXd x0(n);
  x0 << qdd0, f0;

  // Bias terms consistent with the feasible point.
  Eigen::VectorXd h(nq);
  for (int i = 6; i < nq; ++i) h[i] = 2.0 * rng.sym();
  h.head<6>() = Jc.leftCols<6>().transpose() * f0 - M.topRows<6>() * qdd0;
  const Eigen::VectorXd Jdqd = -(Jc * qdd0);  // J̇q̇ such that stance feet do not accelerate at x0

  QpProblem p;
  // Equalities.
  p.A_eq.setZero(12, n);
  p.b_eq.setZero(12);
  p.A_eq.block(0, 0, 6, nq) = M.topRows<6>();
  p.A_eq.block(0, nq, 6, nf) = -Jc.leftCols<6>().transpose();
  p.b_eq.head<6>() = -h.head<6>();
  int row = 6;
  for (int k = 0; k < 4; ++k) {
    if (!stance[k]) continue;
    p.A_eq.block(row, 0, 3, nq) = Jc.middleRows<3>(3 * k);
    p.b_eq.segment<3>(row) = -Jdqd.segment<3>(3 * k);
    row += 3;
  }

  // Inequalities.
  p.A_in.setZero(40, n);
  p.b_in.setZero(40);
  for (int k = 0; k < 4; ++k) {
    const int c = nq + 3 * k;
    const int r0 = 4 * k;
    p.A_in(r0 + 0, c + 2) = mu; p.A_in(r0 + 0, c + 0) = -1.0;
    p.A_in(r0 + 1, c + 2) = mu; p.A_in(r0 + 1, c + 0) = 1.0;
    p.A_in(r0 + 2, c + 2) = mu; p.A_in(r0 + 2, c + 1) = -1.0;
    p.A_in(r0 + 3, c + 2) = mu; p.A_in(r0 + 3, c + 1) = 1.0;
  }
  Eigen::MatrixXd T(nj, n);  // τ = T x + h_j
  T.leftCols(nq) = M.bottomRows(nj);
  T.rightCols(nf) = -Jc.rightCols(nj).transpose();
  const Eigen::VectorXd tau0 = T * x0 + h.tail(nj);
  for (int j = 0; j < nj; ++j) {
    const double lo = tau0[j] - rng.range(0.5, 3.0);
    const double hi = tau0[j] + rng.range(0.5, 3.0);
    p.A_in.row(16 + 2 * j) = T.row(j);              // τ ≥ lo
    p.b_in[16 + 2 * j] = lo - h[6 + j];
    p.A_in.row(17 + 2 * j) = -T.row(j);             // τ ≤ hi
    p.b_in[17 + 2 * j] = -(hi - h[6 + j]);
  }

  // Cost: ½‖W^{1/2}(q̈ − q̈_des)‖² + ½‖A_t q̈ − a_t‖² + ½ λ‖f‖².
  Eigen::VectorXd w(nq), qdd_des(nq);
  for (int i = 0; i < nq; ++i) {
    w[i] = rng.range(1.0, 10.0);
    qdd_des[i] = (i < 6 ? 4.0 : 20.0) * rng.sym();
  }
  Eigen::MatrixXd At(6, nq);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < nq; ++j) At(i, j) = (i == j ? 1.0 : 0.0) + 0.1 * rng.sym();
  Eigen::VectorXd at(6);
  for (int i = 0; i < 6; ++i) at[i] = 3.0 * rng.sym();
  p.H.setZero(n, n);
  p.g.setZero(n);
  p.H.topLeftCorner(nq, nq) = At.transpose() * At;
  p.H.topLeftCorner(nq, nq) = 0.5 * (p.H.topLeftCorner(nq, nq) + p.H.topLeftCorner(nq, nq).transpose()).eval();
  for (int i = 0; i < nq; ++i) p.H(i, i) += w[i];
  p.g.head(nq) = -(w.asDiagonal() * qdd_des) - At.transpose() * at;
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) p.H(nq + 3 * k + i, nq + 3 * k + i) = stance[k] ? 1e-3 : 1e-1;
  if (feasible_point) *feasible_point = x0;
  return p;
}

}  // namespace terrace::qptest
