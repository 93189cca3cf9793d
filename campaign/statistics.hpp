#pragma once
// How much a pass rate says: exact (Clopper–Pearson) confidence intervals for a
// binomial proportion, and how many cases a claim needs. Every pass rate a
// campaign prints, reports or writes to JUnit carries its 95 % interval.
#include <cstddef>
#include <string>
#include <vector>

namespace terrace {

struct Interval {
  double lo = 0.0, hi = 1.0;
};

// Two-sided exact interval for `passed` of `cases` at `confidence` (0.95): the
// p whose binomial tails put (1 - confidence) / 2 on each side. 0 cases: [0, 1].
Interval clopperPearson(std::size_t passed, std::size_t cases, double confidence = 0.95);
// Wilson's score interval, the same inputs (narrower; not exact).
Interval wilson(std::size_t passed, std::size_t cases, double confidence = 0.95);
// One-sided exact lower bound on the pass rate: passed of cases, at confidence.
double lowerBound(std::size_t passed, std::size_t cases, double confidence);
// The fewest cases such that `failures` failures among them still show a pass rate
// of at least `target` at `confidence` (one-sided): 299 for 0.99 at 0.95 with none failing.
std::size_t casesNeeded(double target, double confidence, std::size_t failures = 0);

// The q-quantile (0: min, 0.5: median, 1: max) of a sample, the nearest rank
// among the sorted values (a value the sample holds); NaN for an empty one.
double quantile(std::vector<double> v, double q);

// "83 % [68, 93]": a rate and its 95 % interval, in percent.
std::string rateWithInterval(std::size_t passed, std::size_t cases);

}  // namespace terrace
