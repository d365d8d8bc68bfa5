#pragma once
// Statistics for batches of games: descriptive summaries with a 95 % confidence interval of
// the mean, and two-sample tests suited to game scores (Welch's t, Mann-Whitney U) plus their
// paired forms (paired t, Wilcoxon signed-rank) for batches that share seeds and layouts.
// All p-values are two-sided. Known-value tests: tests/bench/stats_test.cpp (R's outputs on
// the `sleep` data set).
#include <string>
#include <vector>

namespace rcll::bench::stats {

struct Summary {
  int n = 0;
  double mean = 0, median = 0, stdev = 0;  // stdev: sample standard deviation (n - 1)
  double min = 0, max = 0;
  double ci_lo = 0, ci_hi = 0;             // 95 % interval of the mean (Student t); = mean when n < 2
};
Summary summarize(const std::vector<double>& v);
/// The median (the mean of the middle two for an even count); 0 for none.
double median(std::vector<double> v);

double normal_cdf(double z);
/// Regularized incomplete beta function I_x(a, b), a, b > 0, 0 <= x <= 1.
double incomplete_beta(double a, double b, double x);
/// Student t distribution with df > 0 degrees of freedom (df may be fractional, as in Welch).
double t_cdf(double t, double df);
double t_quantile(double p, double df);  // 0 < p < 1

struct Test {
  std::string name;          // "Welch t", "paired t", "Mann-Whitney U", "Wilcoxon signed-rank"
  double statistic = 0;      // t, U of the first sample (R's W), or V (sum of positive ranks of a - b)
  double df = 0;             // t tests only
  double p = 1;              // two-sided
  double diff = 0;           // mean(b) - mean(a) (paired: mean of b - a)
  double ci_lo = 0, ci_hi = 0;  // 95 % (1 - alpha) interval of diff (t tests; = diff for the rank tests)
};

/// Welch's unequal-variances t test of mean(b) - mean(a), with a (1 - alpha) interval.
Test welch(const std::vector<double>& a, const std::vector<double>& b, double alpha = 0.05);
/// The same from moments only (a summary.json holds n, mean and stdev).
Test welch_moments(int na, double ma, double sa, int nb, double mb, double sb, double alpha = 0.05);
/// Paired t test of b - a (a[i] and b[i] are the same seed and layout).
Test paired_t(const std::vector<double>& a, const std::vector<double>& b, double alpha = 0.05);
/// Mann-Whitney U (Wilcoxon rank-sum): normal approximation with tie and continuity correction.
Test mann_whitney(const std::vector<double>& a, const std::vector<double>& b);
/// Wilcoxon signed-rank test of a - b (zero differences dropped): normal approximation with
/// tie and continuity correction.
Test wilcoxon_signed_rank(const std::vector<double>& a, const std::vector<double>& b);
/// Holm's step-down adjustment of p values tested together (R's p.adjust(p, "holm")): the k-th
/// smallest is multiplied by (m - k + 1), kept at least the previous adjusted one and at most 1;
/// a family-wise error of at most alpha when each adjusted p is held against alpha. A p that is
/// not a number counts as 1. In the order given.
std::vector<double> holm_adjust(const std::vector<double>& p);

}  // namespace rcll::bench::stats
