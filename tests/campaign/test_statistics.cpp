// The interval maths against published values (Clopper & Pearson 1934, as tabulated
// by Brown, Cai & DasGupta 2001; the success-run reliability tables).
#include <gtest/gtest.h>

#include "campaign/statistics.hpp"

using namespace terrace;

TEST(Statistics, ClopperPearsonMatchesPublishedIntervals) {
  struct Row {
    std::size_t passed, cases;
    double lo, hi;
  };
  for (const Row& r : {Row{0, 10, 0.0, 0.3085}, Row{10, 10, 0.6915, 1.0}, Row{5, 10, 0.1871, 0.8129}, Row{1, 10, 0.0025, 0.4450},
                       Row{0, 30, 0.0, 0.1157}, Row{30, 30, 0.8843, 1.0}}) {
    const Interval i = clopperPearson(r.passed, r.cases);
    EXPECT_NEAR(i.lo, r.lo, 1e-4) << r.passed << "/" << r.cases;
    EXPECT_NEAR(i.hi, r.hi, 1e-4) << r.passed << "/" << r.cases;
  }
  EXPECT_EQ(clopperPearson(0, 0).lo, 0.0);
  EXPECT_EQ(clopperPearson(0, 0).hi, 1.0);
}

TEST(Statistics, WilsonMatchesPublishedIntervals) {
  Interval i = wilson(5, 10);
  EXPECT_NEAR(i.lo, 0.2366, 1e-4);
  EXPECT_NEAR(i.hi, 0.7634, 1e-4);
  i = wilson(0, 10);
  EXPECT_NEAR(i.lo, 0.0, 1e-12);
  EXPECT_NEAR(i.hi, 0.2775, 1e-4);
}

TEST(Statistics, TenPassingSeedsBoundTheFailureRateOnlyBelow26Percent) {
  // One-sided 95 %: 1 - 0.05^(1/10).
  EXPECT_NEAR(1.0 - lowerBound(10, 10, 0.95), 0.2589, 1e-4);
}

TEST(Statistics, CasesAClaimNeedsAsInTheReliabilityTables) {
  EXPECT_EQ(casesNeeded(0.99, 0.95), 299u);
  EXPECT_EQ(casesNeeded(0.99, 0.95, 1), 473u);
  EXPECT_EQ(casesNeeded(0.99, 0.95, 2), 628u);
  EXPECT_EQ(casesNeeded(0.95, 0.95), 59u);
  EXPECT_EQ(casesNeeded(0.90, 0.90), 22u);
  EXPECT_EQ(casesNeeded(1.0, 0.95), 0u);  // no finite campaign shows a certain pass rate
}

TEST(Statistics, RateWithIntervalInPercent) {
  EXPECT_EQ(rateWithInterval(5, 10), "50 % [19, 81]");
  EXPECT_EQ(rateWithInterval(0, 0), "-");
}
