// The statistics compare.json reports: mean, sample standard deviation and the half-width of the 95%
// confidence interval of the mean, with Student's t quantile at n-1 degrees of freedom.
#include "hexswarm/io/report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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

RunResult with_coverage(const std::vector<double>& fractions, int ticks_per_step = 1) {
  RunResult r;
  r.ticks_per_step = ticks_per_step;
  for (std::size_t t = 0; t < fractions.size(); ++t) r.coverage.push_back({static_cast<Tick>(t), fractions[t], 1, 1.0});
  return r;
}

TEST(CoverageBands, MeanLowestAndHighestRunPerStepAFinishedRunStayingAtItsEnd) {
  // Strategy 0: a run done at step 2 and one at step 4; strategy 1: one run.
  const std::vector<std::vector<RunResult>> runs = {
      {with_coverage({0, 0.5, 1.0}), with_coverage({0, 0.25, 0.5, 0.75, 1.0})}, {with_coverage({0, 0.1, 0.2})}};
  const auto bands = coverage_bands(runs);
  ASSERT_EQ(bands.size(), 2U);
  const std::vector<double> mean0 = {0, 0.375, 0.75, 0.875, 1.0}, low0 = {0, 0.25, 0.5, 0.75, 1.0},
                            high0 = {0, 0.5, 1.0, 1.0, 1.0};
  EXPECT_EQ(bands[0].mean, mean0);
  EXPECT_EQ(bands[0].low, low0);
  EXPECT_EQ(bands[0].high, high0);
  // Every band runs to the longest run's end.
  const std::vector<double> one = {0, 0.1, 0.2, 0.2, 0.2};
  EXPECT_EQ(bands[1].mean, one);
  EXPECT_EQ(bands[1].low, one);
  EXPECT_EQ(bands[1].high, one);
}

TEST(CoverageBands, SampledOncePerGridStepAtTheMotionLevel) {
  // 2 ticks per step: samples at ticks 0, 2, 4 are steps 0, 1, 2.
  const auto bands = coverage_bands({{with_coverage({0, 0.1, 0.3, 0.6, 1.0}, 2)}});
  const std::vector<double> expected = {0, 0.3, 1.0};
  EXPECT_EQ(bands[0].mean, expected);
}

}  // namespace
}  // namespace hexswarm
