// The falsification search on toy problems whose failing region is known: a
// small disc off the box's centre (where DIRECT starts) that uniform sampling
// hits with a probability of 0.8 % per draw.
#include <gtest/gtest.h>

#include <cmath>

#include "falsify/search.hpp"

using namespace terrace;

namespace {

// Fails inside the disc of radius 0.05 around (0.83, 0.21); the value is the distance to it.
Evaluation disc(const std::vector<double>& x) {
  const double d = std::hypot(x[0] - 0.83, x[1] - 0.21) - 0.05;
  return {d, d < 0};
}

SearchOptions options(const std::string& algorithm, std::uint64_t seed, int budget) {
  SearchOptions o;
  o.algorithm = algorithm;
  o.seed = seed;
  o.budget = budget;
  o.stop_at_failure = true;
  return o;
}

}  // namespace

TEST(Search, DirectFindsASmallFailingRegionWithinItsBudget) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const SearchResult r = searchMinimum(2, disc, options("direct", seed, 80));
    ASSERT_GT(r.first_failure, 0) << "seed " << seed << ": no failure in 80 evaluations; best " << r.best_value.value;
    EXPECT_EQ(r.evaluations, r.first_failure) << "it stops at the first failure";
    EXPECT_TRUE(r.best_value.fails);
    EXPECT_LT(std::hypot(r.best[0] - 0.83, r.best[1] - 0.21), 0.05);
  }
}

TEST(Search, CrsFindsItToo) {
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) found += searchMinimum(2, disc, options("crs", seed, 150)).first_failure > 0;
  EXPECT_EQ(found, 5);
}

TEST(Search, TheFullBudgetRefinesTheMinimum) {
  SearchOptions o = options("direct", 3, 120);
  o.stop_at_failure = false;
  const SearchResult r = searchMinimum(2, disc, o);
  EXPECT_EQ(r.evaluations, 120);
  EXPECT_LT(r.best_value.value, -0.045);  // near the disc's centre: its value is -0.05
}

TEST(Search, RandomSamplingIsTheSeededBaseline) {
  const SearchResult a = searchMinimum(2, disc, options("random", 7, 40)), b = searchMinimum(2, disc, options("random", 7, 40));
  EXPECT_EQ(a.best, b.best);  // a seed reproduces its search
  EXPECT_EQ(a.evaluations, b.evaluations);
  const SearchResult c = searchMinimum(2, disc, options("random", 8, 40));
  EXPECT_NE(a.best, c.best);
}

TEST(Search, OneDimensionAndBadOptions) {
  const auto line = [](const std::vector<double>& x) { return Evaluation{std::fabs(x[0] - 0.9) - 0.01, std::fabs(x[0] - 0.9) < 0.01}; };
  EXPECT_GT(searchMinimum(1, line, options("direct", 1, 60)).first_failure, 0);
  EXPECT_THROW(searchMinimum(2, disc, options("simulated-annealing", 1, 10)), std::invalid_argument);
  EXPECT_THROW(searchMinimum(2, disc, options("direct", 1, 0)), std::invalid_argument);
  EXPECT_THROW(searchMinimum(0, disc, options("direct", 1, 10)), std::invalid_argument);
}
