#include "bench/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace rcll::bench::stats {

namespace {
double median_of_sorted(const std::vector<double>& w) {
  return w.size() % 2 ? w[w.size() / 2] : 0.5 * (w[w.size() / 2 - 1] + w[w.size() / 2]);
}
double mean_of(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
double var_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  double m = mean_of(v), s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return s / static_cast<double>(v.size() - 1);
}
// Continued fraction of the incomplete beta function (modified Lentz).
double beta_cf(double a, double b, double x) {
  const double tiny = 1e-300, eps = 1e-15;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double f = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + num * d;
    c = 1.0 + num / c;
    if (std::fabs(d) < tiny) d = tiny;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    f *= c * d;
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + num * d;
    c = 1.0 + num / c;
    if (std::fabs(d) < tiny) d = tiny;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double step = c * d;
    f *= step;
    if (std::fabs(step - 1.0) < eps) break;
  }
  return f;
}
// Sample ranks 1..n, ties given their mean rank; also sum over tie groups of (t^3 - t).
std::vector<double> ranks(const std::vector<double>& v, double* tie_term) {
  std::vector<std::size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](std::size_t i, std::size_t j) { return v[i] < v[j]; });
  std::vector<double> r(v.size());
  double ties = 0;
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j + 1 < idx.size() && v[idx[j + 1]] == v[idx[i]]) ++j;
    const double avg = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) r[idx[k]] = avg;
    const double t = static_cast<double>(j - i + 1);
    ties += t * t * t - t;
    i = j + 1;
  }
  if (tie_term) *tie_term = ties;
  return r;
}
double two_sided_normal(double z) { return std::min(1.0, 2.0 * normal_cdf(-std::fabs(z))); }
// A t test outcome from diff, its standard error and df; a zero standard error means every
// game gave the same difference: no doubt left either way.
Test t_result(const char* name, double diff, double se, double df, double alpha) {
  Test t;
  t.name = name;
  t.diff = diff;
  t.df = df;
  if (se <= 0 || !(df > 0)) {
    t.statistic = diff == 0 ? 0 : (diff > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity());
    t.p = diff == 0 ? 1.0 : 0.0;
    t.ci_lo = t.ci_hi = diff;
    return t;
  }
  t.statistic = diff / se;
  t.p = std::min(1.0, 2.0 * t_cdf(-std::fabs(t.statistic), df));
  const double q = t_quantile(1.0 - alpha / 2.0, df);
  t.ci_lo = diff - q * se;
  t.ci_hi = diff + q * se;
  return t;
}
}  // namespace

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return median_of_sorted(v);
}

Summary summarize(const std::vector<double>& v) {
  Summary s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  std::vector<double> w = v;
  std::sort(w.begin(), w.end());
  s.mean = mean_of(w);
  s.median = median_of_sorted(w);
  s.stdev = std::sqrt(var_of(w));
  s.min = w.front();
  s.max = w.back();
  s.ci_lo = s.ci_hi = s.mean;
  if (s.n >= 2) {
    const double h = t_quantile(0.975, s.n - 1) * s.stdev / std::sqrt(static_cast<double>(s.n));
    s.ci_lo = s.mean - h;
    s.ci_hi = s.mean + h;
  }
  return s;
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double incomplete_beta(double a, double b, double x) {
  if (x <= 0) return 0.0;
  if (x >= 1) return 1.0;
  const double lbeta = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b);
  const double front = std::exp(lbeta + a * std::log(x) + b * std::log1p(-x));
  // The continued fraction converges fast for x < (a + 1) / (a + b + 2); use the symmetry otherwise.
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_cf(a, b, x) / a;
  return 1.0 - front * beta_cf(b, a, 1.0 - x) / b;
}

double t_cdf(double t, double df) {
  if (!(df > 0)) throw std::invalid_argument("t_cdf: df must be > 0");
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  const double tail = 0.5 * incomplete_beta(0.5 * df, 0.5, df / (df + t * t));
  return t > 0 ? 1.0 - tail : tail;
}

double t_quantile(double p, double df) {
  if (!(p > 0 && p < 1)) throw std::invalid_argument("t_quantile: p must be in (0, 1)");
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -t_quantile(1.0 - p, df);
  double lo = 0, hi = 1;
  while (t_cdf(hi, df) < p && hi < 1e12) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (t_cdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Test welch_moments(int na, double ma, double sa, int nb, double mb, double sb, double alpha) {
  if (na < 2 || nb < 2) {
    Test t;
    t.name = "Welch t";
    t.diff = mb - ma;
    t.ci_lo = t.ci_hi = t.diff;
    t.p = 1.0;  // nothing can be concluded from one game
    return t;
  }
  const double va = sa * sa / na, vb = sb * sb / nb;
  const double se = std::sqrt(va + vb);
  const double df = (va + vb) * (va + vb) / (va * va / (na - 1) + vb * vb / (nb - 1));
  return t_result("Welch t", mb - ma, se, se > 0 ? df : 1.0, alpha);
}

Test welch(const std::vector<double>& a, const std::vector<double>& b, double alpha) {
  return welch_moments(static_cast<int>(a.size()), mean_of(a), std::sqrt(var_of(a)), static_cast<int>(b.size()),
                       mean_of(b), std::sqrt(var_of(b)), alpha);
}

Test paired_t(const std::vector<double>& a, const std::vector<double>& b, double alpha) {
  if (a.size() != b.size()) throw std::invalid_argument("paired_t: samples of different sizes");
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = b[i] - a[i];
  const double n = static_cast<double>(d.size());
  if (d.size() < 2) {
    Test t;
    t.name = "paired t";
    t.diff = mean_of(d);
    t.ci_lo = t.ci_hi = t.diff;
    t.p = 1.0;
    return t;
  }
  return t_result("paired t", mean_of(d), std::sqrt(var_of(d) / n), n - 1, alpha);
}

Test mann_whitney(const std::vector<double>& a, const std::vector<double>& b) {
  Test t;
  t.name = "Mann-Whitney U";
  t.diff = mean_of(b) - mean_of(a);
  t.ci_lo = t.ci_hi = t.diff;
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  if (a.empty() || b.empty()) return t;
  std::vector<double> all = a;
  all.insert(all.end(), b.begin(), b.end());
  double ties = 0;
  std::vector<double> r = ranks(all, &ties);
  double ra = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ra += r[i];
  t.statistic = ra - na * (na + 1) / 2.0;
  const double n = na + nb;
  const double mu = na * nb / 2.0;
  const double var = na * nb / 12.0 * ((n + 1) - ties / (n * (n - 1)));
  if (var <= 0) return t;  // every game equal: p = 1
  const double dev = t.statistic - mu;
  const double cc = dev > 0 ? 0.5 : (dev < 0 ? -0.5 : 0.0);
  t.p = two_sided_normal((dev - cc) / std::sqrt(var));
  return t;
}

Test wilcoxon_signed_rank(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("wilcoxon_signed_rank: samples of different sizes");
  Test t;
  t.name = "Wilcoxon signed-rank";
  std::vector<double> d, absd;
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sum += b[i] - a[i];
    const double x = a[i] - b[i];
    if (x != 0) {
      d.push_back(x);
      absd.push_back(std::fabs(x));
    }
  }
  t.diff = a.empty() ? 0 : sum / static_cast<double>(a.size());
  t.ci_lo = t.ci_hi = t.diff;
  if (d.empty()) return t;
  double ties = 0;
  std::vector<double> r = ranks(absd, &ties);
  double v = 0;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (d[i] > 0) v += r[i];
  t.statistic = v;
  const double n = static_cast<double>(d.size());
  const double mu = n * (n + 1) / 4.0;
  const double var = n * (n + 1) * (2 * n + 1) / 24.0 - ties / 48.0;
  if (var <= 0) return t;
  const double dev = v - mu;
  const double cc = dev > 0 ? 0.5 : (dev < 0 ? -0.5 : 0.0);
  t.p = two_sided_normal((dev - cc) / std::sqrt(var));
  return t;
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  for (std::size_t i = 0; i < m; ++i) order[i] = i;
  auto value = [&p](std::size_t i) { return std::isfinite(p[i]) ? std::clamp(p[i], 0.0, 1.0) : 1.0; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return value(x) < value(y); });
  std::vector<double> adj(m, 1.0);
  double running = 0;
  for (std::size_t k = 0; k < m; ++k) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - k) * value(order[k])));
    adj[order[k]] = running;
  }
  return adj;
}

}  // namespace rcll::bench::stats
