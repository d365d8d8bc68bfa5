// Statistics against known values: exact closed forms of the t distribution, and R 4.x output
// on the classic `sleep` data set (Student 1908): t.test and wilcox.test.
#include "bench/stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace st = rcll::bench::stats;

namespace {
// extra sleep (hours) of the ten patients under drug 1 and drug 2
const std::vector<double> kDrug1 = {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
const std::vector<double> kDrug2 = {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};
}  // namespace

// Tests that the t CDF matches its closed forms for 1 (Cauchy) and 2 degrees of freedom.
TEST(Stats, TCdfClosedForms) {
  for (double t : {-3.0, -0.5, 0.0, 0.7, 2.0, 10.0}) {
    EXPECT_NEAR(st::t_cdf(t, 1), 0.5 + std::atan(t) / M_PI, 1e-12) << t;
    EXPECT_NEAR(st::t_cdf(t, 2), 0.5 + t / (2 * std::sqrt(2 + t * t)), 1e-12) << t;
  }
}

// Tests the t quantiles used for 95 % intervals against the printed tables.
TEST(Stats, TQuantiles) {
  EXPECT_NEAR(st::t_quantile(0.975, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(st::t_quantile(0.975, 9), 2.2621572, 1e-6);
  EXPECT_NEAR(st::t_quantile(0.975, 30), 2.0422725, 1e-6);
  EXPECT_NEAR(st::t_quantile(0.025, 9), -2.2621572, 1e-6);
  EXPECT_NEAR(st::t_quantile(0.975, 1e6), 1.959966, 1e-5);
}

// Tests the descriptive summary and its 95 % interval on drug 1 of the sleep data.
TEST(Stats, Summary) {
  st::Summary s = st::summarize(kDrug1);
  EXPECT_EQ(s.n, 10);
  EXPECT_NEAR(s.mean, 0.75, 1e-12);
  EXPECT_NEAR(s.median, 0.35, 1e-12);
  EXPECT_NEAR(s.stdev, 1.789010, 5e-7);
  EXPECT_EQ(s.min, -1.6);
  EXPECT_EQ(s.max, 3.7);
  // R: t.test(x)$conf.int = -0.5297804 2.0297804
  EXPECT_NEAR(s.ci_lo, -0.5297804, 1e-6);
  EXPECT_NEAR(s.ci_hi, 2.0297804, 1e-6);
  st::Summary one = st::summarize({5});
  EXPECT_EQ(one.ci_lo, 5);
  EXPECT_EQ(one.ci_hi, 5);
}

// Tests Welch's t on the sleep data: R gives t = -1.8608, df = 17.776, p = 0.07939,
// CI of mean(x) - mean(y) = [-3.3654832, 0.2054832] (here the sign is flipped: b - a).
TEST(Stats, WelchSleep) {
  st::Test t = st::welch(kDrug1, kDrug2);
  EXPECT_NEAR(t.statistic, 1.8608, 5e-5);
  EXPECT_NEAR(t.df, 17.776, 5e-4);
  EXPECT_NEAR(t.p, 0.07939, 5e-6);
  EXPECT_NEAR(t.diff, 1.58, 1e-12);
  EXPECT_NEAR(t.ci_lo, -0.2054832, 1e-6);
  EXPECT_NEAR(t.ci_hi, 3.3654832, 1e-6);
  st::Test m = st::welch_moments(10, 0.75, st::summarize(kDrug1).stdev, 10, 2.33, st::summarize(kDrug2).stdev);
  EXPECT_NEAR(m.p, t.p, 1e-9);
}

// Tests the paired t test: R gives t = -4.0621, df = 9, p = 0.002833, CI [-2.4598858, -0.7001142].
TEST(Stats, PairedSleep) {
  st::Test t = st::paired_t(kDrug1, kDrug2);
  EXPECT_NEAR(t.statistic, 4.0621, 5e-5);
  EXPECT_DOUBLE_EQ(t.df, 9);
  EXPECT_NEAR(t.p, 0.002833, 5e-7);
  EXPECT_NEAR(t.ci_lo, 0.7001142, 1e-6);
  EXPECT_NEAR(t.ci_hi, 2.4598858, 1e-6);
}

// Tests Mann-Whitney U with ties: R's wilcox.test(x, y) gives W = 25.5, p = 0.06933.
TEST(Stats, MannWhitneySleep) {
  st::Test t = st::mann_whitney(kDrug1, kDrug2);
  EXPECT_DOUBLE_EQ(t.statistic, 25.5);
  EXPECT_NEAR(t.p, 0.06933, 5e-6);
}

// Tests the Wilcoxon signed-rank test with ties and a zero difference: R's
// wilcox.test(x, y, paired = TRUE) gives V = 0, p = 0.009091.
TEST(Stats, WilcoxonSleep) {
  st::Test t = st::wilcoxon_signed_rank(kDrug1, kDrug2);
  EXPECT_DOUBLE_EQ(t.statistic, 0);
  EXPECT_NEAR(t.p, 0.009091, 5e-7);
}

// Tests that identical deterministic games give p = 1 and a constant shift gives p = 0.
TEST(Stats, DegenerateSamples) {
  std::vector<double> a = {300, 310, 320}, b = {300, 310, 320}, c = {290, 300, 310};
  EXPECT_EQ(st::paired_t(a, b).p, 1.0);
  EXPECT_EQ(st::paired_t(a, c).p, 0.0);
  EXPECT_EQ(st::paired_t(a, c).diff, -10);
  EXPECT_EQ(st::welch({5, 5}, {5, 5}).p, 1.0);
  EXPECT_EQ(st::welch({5, 5}, {6, 6}).p, 0.0);
  EXPECT_EQ(st::mann_whitney({1, 1}, {1, 1}).p, 1.0);
  EXPECT_EQ(st::wilcoxon_signed_rank(a, b).p, 1.0);
}

// Tests Holm's adjustment against R 4.x: p.adjust(c(0.01, 0.04, 0.03, 0.005), "holm") is
// 0.03 0.06 0.06 0.02 (the step-down keeps 0.04 at the 0.06 before it); large products stop at 1;
// a p that is not a number counts as 1 (one more test of the family).
TEST(Stats, HolmAdjustAsR) {
  const std::vector<double> adj = st::holm_adjust({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adj.size(), 4u);
  EXPECT_NEAR(adj[0], 0.03, 1e-12);
  EXPECT_NEAR(adj[1], 0.06, 1e-12);
  EXPECT_NEAR(adj[2], 0.06, 1e-12);
  EXPECT_NEAR(adj[3], 0.02, 1e-12);
  const std::vector<double> big = st::holm_adjust({0.5, 0.3, std::nan("")});  // (R would drop the NaN)
  ASSERT_EQ(big.size(), 3u);
  EXPECT_DOUBLE_EQ(big[0], 1.0);
  EXPECT_NEAR(big[1], 0.9, 1e-12);
  EXPECT_DOUBLE_EQ(big[2], 1.0);
  EXPECT_TRUE(st::holm_adjust({}).empty());
  EXPECT_EQ(st::holm_adjust({0.02}), std::vector<double>{0.02});
}
