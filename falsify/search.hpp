#pragma once
// The search under `terrace falsify`: the lowest value of an objective over
// the unit box [0, 1]^d, with a derivative-free optimizer (NLopt) — rounds
// of a global phase (DIRECT-L, randomized by the search seed, or CRS2 with
// local mutation), each a little longer, and a local refinement of the best
// point so far (BOBYQA; Nelder-Mead in one dimension), every point evaluated
// once — or uniform random sampling, the baseline it is measured against.
// The objective is told apart from the verdict: a point "fails" when the
// evaluator says so (a requirement's verdict), and the search can stop at
// the first failure (what the runs-to-first-failure benchmark counts).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace terrace {

struct Evaluation {
  double value = 0.0;  // minimized (a normalized robustness)
  bool fails = false;
};
using Objective = std::function<Evaluation(const std::vector<double>& unit_point)>;

struct SearchOptions {
  int budget = 50;                    // evaluations in all
  std::string algorithm = "direct";   // direct | crs | random
  std::uint64_t seed = 1;             // the search's own randomness (DIRECT-L's, CRS2's, random's)
  bool stop_at_failure = false;
};

struct SearchResult {
  std::vector<double> best;      // the unit point with the lowest value
  Evaluation best_value;
  int evaluations = 0;
  int first_failure = 0;         // 1-based evaluation of the first failing point; 0: none
};

// Throws std::invalid_argument for an unknown algorithm or a budget below 1.
SearchResult searchMinimum(std::size_t dimensions, const Objective& f, const SearchOptions& o);

}  // namespace terrace
