// The falsification search on the toy disc of tests/falsify (a disc of radius
// 0.05 around (0.83, 0.21): uniform sampling hits it with 0.8 % per draw):
// runs to the first failure per algorithm over search seeds 1-5, budget 2000.
//   make bench && build/release/bench_search
#include <cmath>
#include <cstdio>

#include "falsify/search.hpp"

int main() {
  using namespace terrace;
  const auto disc = [](const std::vector<double>& x) {
    const double d = std::hypot(x[0] - 0.83, x[1] - 0.21) - 0.05;
    return Evaluation{d, d < 0};
  };
  for (const char* algorithm : {"direct", "crs", "random"}) {
    std::printf("%-7s", algorithm);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      SearchOptions o;
      o.algorithm = algorithm;
      o.seed = seed;
      o.budget = 2000;
      o.stop_at_failure = true;
      std::printf(" %d", searchMinimum(2, disc, o).first_failure);
    }
    std::printf("\n");
  }
}
