// The statistics compare.json reports: mean, sample standard deviation and the half-width of the 95%
// confidence interval of the mean, with Student's t quantile at n-1 degrees of freedom.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hexswarm/sim/report.hpp"

namespace hexswarm {
namespace {

std::vector<double> first_integers(int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(i);
  return v;
}

TEST(Statistics, ConfidenceIntervalUsesStudentsTForFewRuns) {
  const Stat s = describe({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_NEAR(s.std, std::sqrt(2.5), 1e-12);
  // t(0.975, 4) = 2.7764451 (tables of Student's t).
  EXPECT_NEAR(s.ci95, 2.7764451 * std::sqrt(2.5) / std::sqrt(5.0), 1e-6);
}

TEST(Statistics, ConfidenceIntervalUsesStudentsTBeyondThirtyRuns) {
  // 40 runs: t(0.975, 39) = 2.0226909, 3.2% above the normal 1.96 a cut-off table would use.
  const Stat s = describe(first_integers(40));
  const double sd = std::sqrt(40.0 * 41.0 / 12.0);
  EXPECT_NEAR(s.std, sd, 1e-9);
  EXPECT_NEAR(s.ci95, 2.0226909 * sd / std::sqrt(40.0), 1e-6);
  // 1,000 runs: t(0.975, 999) = 1.9623415.
  const Stat big = describe(first_integers(1000));
  EXPECT_NEAR(big.ci95 / (big.std / std::sqrt(1000.0)), 1.9623415, 1e-6);
}

TEST(Statistics, OneValueHasNoSpread) {
  const Stat s = describe({7});
  EXPECT_EQ(s.n, 1);
  EXPECT_DOUBLE_EQ(s.mean, 7);
  EXPECT_DOUBLE_EQ(s.ci95, 0);
}

}  // namespace
}  // namespace hexswarm
