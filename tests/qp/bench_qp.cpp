// bench_qp: times DenseQpSolver on the WBC-like instance (30 variables,
// 12 equalities, 40 inequalities). Not a ctest test; the wall clock is fine here.
//   bench_qp [solves=20000]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/qp/dense_qp.hpp"
#include "tests/qp/qp_test_util.hpp"

using namespace terrace;

namespace {

struct Stats { double median, p99, min, max; };

Stats stats(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  const size_t n = us.size();
  return {us[n / 2], us[std::min(n - 1, (n * 99) / 100)], us.front(), us.back()};
}

template <class F>
Stats timeIt(int solves, F&& f) {
  std::vector<double> us(static_cast<size_t>(solves));
  for (int i = 0; i < solves; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f(i);
    const auto t1 = std::chrono::steady_clock::now();
    us[static_cast<size_t>(i)] = std::chrono::duration<double, std::micro>(t1 - t0).count();
  }
  return stats(std::move(us));
}

void print(const char* what, const Stats& s) {
  std::printf("%-44s median %7.2f us   p99 %7.2f us   min %7.2f us   max %8.2f us\n", what, s.median, s.p99, s.min,
              s.max);
}

}  // namespace

int main(int argc, char** argv) {
  const int solves = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20000;
  const QpProblem p = qptest::makeWbcProblem(1);
  DenseQpSolver solver;
  QpResult out;
  solver.solve(p, out);
  if (out.status != QpStatus::Optimal) {
    std::printf("unexpected status %s\n", toString(out.status));
    return 1;
  }
  std::printf("WBC-like instance: n=%ld, m_eq=%ld, m_in=%ld; %d iterations, %zu active inequalities\n",
              static_cast<long>(p.H.rows()), static_cast<long>(p.A_eq.rows()), static_cast<long>(p.A_in.rows()),
              out.iterations, out.active_set.size());
  for (int i = 0; i < 1000; ++i) solver.solve(p, out);  // warm up

  volatile double sink = 0.0;
  print("same instance, solve(p, out) (no allocation)", timeIt(solves, [&](int) {
          solver.solve(p, out);
          sink = sink + out.x[0];
        }));
  print("same instance, solve(p) (returns QpResult)", timeIt(solves, [&](int) {
          const QpResult r = solver.solve(p);
          sink = sink + r.x[0];
        }));

  // 64 different seeds (different active sets), cycled.
  std::vector<QpProblem> set;
  int minIt = 1 << 30, maxIt = 0;
  for (std::uint64_t s = 1; s <= 64; ++s) {
    set.push_back(qptest::makeWbcProblem(s));
    solver.solve(set.back(), out);
    minIt = std::min(minIt, out.iterations);
    maxIt = std::max(maxIt, out.iterations);
  }
  std::printf("64 instances: iterations %d..%d\n", minIt, maxIt);
  print("64 instances cycled, solve(p, out)", timeIt(solves, [&](int i) {
          solver.solve(set[static_cast<size_t>(i % 64)], out);
          sink = sink + out.x[0];
        }));
  return 0;
}
