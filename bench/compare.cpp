#include "bench/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "bus/exit_codes.h"

namespace rcll::bench {
namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::string> Side::labels() const {
  std::set<std::string> l;
  if (moments_only) {
    for (auto& [k, v] : summary["scenarios"].items()) l.insert(k);
  } else {
    for (const auto& r : rows) l.insert(r.label);
  }
  return {l.begin(), l.end()};
}

Side load_side(const std::string& path) {
  Side s;
  s.path = path;
  fs::path p(path);
  if (!fs::exists(p)) throw std::runtime_error(path + ": no such file or directory");
  if (fs::is_regular_file(p) && p.extension() == ".json") {
    std::ifstream in(p);
    s.summary = json::parse(in, nullptr, false);
    if (s.summary.is_discarded() || !s.summary.is_object() || !s.summary.contains("scenarios") ||
        !s.summary["scenarios"].is_object())
      throw std::runtime_error(path + ": not a summary.json of rcll-bench (no 'scenarios' object)");
    s.moments_only = true;
    return s;
  }
  if (fs::is_regular_file(p)) {
    s.rows = read_results_csv(path);
    return s;
  }
  if (fs::exists(p / "results.csv")) {
    s.rows = read_results_csv((p / "results.csv").string());
    return s;
  }
  collect({path}, s.rows, s.gaps);
  for (const auto& g : s.gaps) std::fprintf(stderr, "rcll-bench compare: gap: %s: %s\n", g.dir.c_str(), g.why.c_str());
  if (s.rows.empty()) throw std::runtime_error(path + ": no games (no results.csv, summary.json or run directories)");
  return s;
}

std::string verdict_at(double p, double diff, int direction, double alpha) {
  if (!(p < alpha) || diff == 0) return "no significant change";
  if (direction == 0) return "changed";
  return (diff > 0) == (direction > 0) ? "better" : "worse";
}

std::string verdict_of(const stats::Test& t, int direction, double alpha) { return verdict_at(t.p, t.diff, direction, alpha); }

MetricComparison compare_metric(const std::vector<const GameRow*>& a, const std::vector<const GameRow*>& b,
                                const std::string& metric, double alpha) {
  MetricComparison c;
  c.metric = metric;
  c.direction = metric_direction(metric);
  auto val = [&](const GameRow* r) {
    auto it = r->metrics.find(metric);
    return it == r->metrics.end() ? 0.0 : it->second;
  };
  std::map<std::string, double> ka, kb;
  std::vector<double> va, vb;
  for (const auto* r : a) {
    va.push_back(val(r));
    ka[r->key()] = val(r);
  }
  for (const auto* r : b) {
    vb.push_back(val(r));
    kb[r->key()] = val(r);
  }
  c.na = static_cast<int>(va.size());
  c.nb = static_cast<int>(vb.size());
  c.mean_a = stats::summarize(va).mean;
  c.mean_b = stats::summarize(vb).mean;
  bool same_keys = ka.size() == va.size() && kb.size() == vb.size() && ka.size() >= 2 && ka.size() == kb.size() &&
                   std::equal(ka.begin(), ka.end(), kb.begin(), [](auto& x, auto& y) { return x.first == y.first; });
  if (same_keys) {
    std::vector<double> pa, pb;
    for (const auto& [k, v] : ka) {
      pa.push_back(v);
      pb.push_back(kb[k]);
    }
    c.paired = true;
    c.test = stats::paired_t(pa, pb, alpha);
    c.rank = stats::wilcoxon_signed_rank(pa, pb);
  } else {
    c.test = stats::welch(va, vb, alpha);
    c.rank = stats::mann_whitney(va, vb);
  }
  c.p_adjusted = c.test.p;
  c.verdict = verdict_of(c.test, c.direction, alpha);
  return c;
}

namespace {
bool default_metric(const std::string& m) {
  return m.rfind("score_", 0) == 0 || m.rfind("deliveries_", 0) == 0 || m == "goal_failures" || m == "action_failures";
}
bool wanted(const std::string& m, const CompareOptions& o) {
  if (!o.metrics.empty()) return std::find(o.metrics.begin(), o.metrics.end(), m) != o.metrics.end();
  return o.all_metrics || default_metric(m);
}
int metric_rank(const std::string& m) {
  static const char* order[] = {"score_", "deliveries_", "goal_failures", "action_failures", "points_", "faults."};
  for (int i = 0; i < 6; ++i)
    if (m.rfind(order[i], 0) == 0) return i;
  return 6;
}
void sort_metrics(std::vector<std::string>& v) {
  std::stable_sort(v.begin(), v.end(), [](const std::string& a, const std::string& b) {
    int ra = metric_rank(a), rb = metric_rank(b);
    return ra != rb ? ra < rb : a < b;
  });
}
}  // namespace

namespace {
// Moments of every metric of one scenario (label) of a side: from its summary when it has only
// moments, else rebuilt from its game rows.
std::map<std::string, stats::Summary> side_moments(const Side& s, const std::string& label) {
  std::map<std::string, stats::Summary> m;
  if (s.moments_only) {
    for (auto& [k, v] : s.summary["scenarios"][label]["metrics"].items()) {
      stats::Summary q;
      q.n = v.value("n", 0);
      q.mean = v.value("mean", 0.0);
      q.stdev = v.value("stdev", 0.0);
      m[k] = q;
    }
    return m;
  }
  std::set<std::string> names;
  std::vector<const GameRow*> ok;
  for (const auto& r : s.rows)
    if (r.label == label && r.ok()) ok.push_back(&r);
  for (const auto* r : ok)
    for (const auto& [k, v] : r->metrics) names.insert(k);
  for (const auto& k : names) {
    std::vector<double> v;
    for (const auto* r : ok) v.push_back(r->metrics.count(k) ? r->metrics.at(k) : 0.0);
    m[k] = stats::summarize(v);
  }
  return m;
}

// Moments on at least one side: Welch's test from n/mean/stdev of both.
void compare_moments(const Side& a, const Side& b, const std::string& x, const std::string& y,
                     const CompareOptions& o, std::vector<MetricComparison>& out) {
  auto ma = side_moments(a, x), mb = side_moments(b, y);
  std::vector<std::string> names;
  for (const auto& [k, v] : ma)
    if (mb.count(k) && wanted(k, o)) names.push_back(k);
  sort_metrics(names);
  for (const auto& k : names) {
    MetricComparison c;
    c.label_a = x;
    c.label_b = y;
    c.metric = k;
    c.direction = metric_direction(k);
    c.na = ma[k].n;
    c.nb = mb[k].n;
    c.mean_a = ma[k].mean;
    c.mean_b = mb[k].mean;
    c.test = stats::welch_moments(c.na, c.mean_a, ma[k].stdev, c.nb, c.mean_b, mb[k].stdev, o.alpha);
    c.p_adjusted = c.test.p;
    c.verdict = verdict_of(c.test, c.direction, o.alpha);
    out.push_back(c);
  }
}

// Game rows on both sides: each metric compared game by game (paired where possible).
void compare_rows(const Side& a, const Side& b, const std::string& x, const std::string& y, const CompareOptions& o,
                  std::vector<MetricComparison>& out) {
  std::vector<const GameRow*> ra, rb;
  std::set<std::string> names;
  for (const auto& r : a.rows)
    if (r.label == x && r.ok()) {
      ra.push_back(&r);
      for (const auto& [k, v] : r.metrics) names.insert(k);
    }
  for (const auto& r : b.rows)
    if (r.label == y && r.ok()) {
      rb.push_back(&r);
      for (const auto& [k, v] : r.metrics) names.insert(k);
    }
  std::vector<std::string> ms;
  for (const auto& k : names)
    if (wanted(k, o)) ms.push_back(k);
  sort_metrics(ms);
  for (const auto& k : ms) {
    MetricComparison c = compare_metric(ra, rb, k, o.alpha);
    c.label_a = x;
    c.label_b = y;
    out.push_back(c);
  }
}
}  // namespace

bool same_values(const MetricComparison& c) { return c.test.diff == 0 && c.test.ci_lo == 0 && c.test.ci_hi == 0; }

std::vector<MetricComparison> compare_sides(const Side& a, const Side& b, const CompareOptions& o) {
  std::vector<std::pair<std::string, std::string>> pairs;
  auto la = a.labels(), lb = b.labels();
  for (const auto& l : la)
    if (std::find(lb.begin(), lb.end(), l) != lb.end()) pairs.push_back({l, l});
  if (pairs.empty() && la.size() == 1 && lb.size() == 1) pairs.push_back({la[0], lb[0]});
  if (pairs.empty())
    throw std::runtime_error("no scenario in common between " + a.path + " and " + b.path +
                             " (compare matches scenarios by name; each side has several)");
  std::vector<MetricComparison> out;
  for (const auto& [x, y] : pairs) {
    if (a.moments_only || b.moments_only)
      compare_moments(a, b, x, y, o, out);
    else
      compare_rows(a, b, x, y, o, out);
  }
  if (o.holm) {  // the comparisons made here are one family: the verdicts on the adjusted p
    std::vector<double> p;
    std::vector<std::size_t> family;
    for (std::size_t i = 0; i < out.size(); ++i)
      if (!same_values(out[i])) {
        family.push_back(i);
        p.push_back(out[i].test.p);
      }
    const std::vector<double> adj = stats::holm_adjust(p);
    for (std::size_t k = 0; k < family.size(); ++k) {
      MetricComparison& c = out[family[k]];
      c.p_adjusted = adj[k];
      c.verdict = verdict_at(adj[k], c.test.diff, c.direction, o.alpha);
    }
  }
  // a metric asked for by name that neither scenario has on both sides (a typo) is no empty table
  for (const auto& m : o.metrics)
    if (std::none_of(out.begin(), out.end(), [&m](const MetricComparison& c) { return c.metric == m; }))
      throw std::runtime_error("--metrics " + m + ": no such metric on both sides (" + a.path + ", " + b.path +
                               "); expected " + kMetricNames + " as in their results.csv");
  return out;
}

std::string compare_table(const std::vector<MetricComparison>& cs, const Side& a, const Side& b, const CompareOptions& o) {
  std::string t;
  char line[512];
  bool paired = !cs.empty() && std::all_of(cs.begin(), cs.end(), [](const auto& c) { return c.paired; });
  bool moments = a.moments_only || b.moments_only;
  std::snprintf(line, sizeof line, "A: %s\nB: %s\n", a.path.c_str(), b.path.c_str());
  t += line;
  if (moments)
    t += "from summaries (moments only): Welch's t";
  else if (paired)
    t += "paired by layout and seed: paired t test, Wilcoxon signed-rank as the rank test";
  else
    t += "unpaired: Welch's t test, Mann-Whitney U as the rank test";
  std::snprintf(line, sizeof line, "; difference = B - A, 95%% CI; alpha %.3g\n", o.alpha);
  t += line;
  const auto same = static_cast<std::size_t>(std::count_if(cs.begin(), cs.end(), same_values));
  char left_out[96] = "";
  if (same)
    std::snprintf(left_out, sizeof left_out, "; %zu with the same values on both sides cannot differ and are left out", same);
  if (o.holm)
    std::snprintf(line, sizeof line,
                  "verdict: p adj, Holm-adjusted over the %zu comparisons%s; against alpha (--correction none: each p alone)\n\n",
                  cs.size() - same, left_out);
  else
    std::snprintf(line, sizeof line, "verdict: each p alone against alpha (--correction none: no adjustment for the %zu comparisons)\n\n",
                  cs.size());
  t += line;
  std::size_t wl = 8, wm = 6;
  for (const auto& c : cs) {
    wl = std::max(wl, (c.label_a == c.label_b ? c.label_a : c.label_a + " / " + c.label_b).size());
    wm = std::max(wm, c.metric.size());
  }
  std::snprintf(line, sizeof line, "%-*s  %-*s %5s %5s %9s %9s %9s  %-21s %8s %8s %8s  %s\n", static_cast<int>(wl),
                "scenario", static_cast<int>(wm), "metric", "n A", "n B", "mean A", "mean B", "B - A", "95% CI",
                "p", "p rank", "p adj", "verdict");
  t += line;
  for (const auto& c : cs) {
    std::string lab = c.label_a == c.label_b ? c.label_a : c.label_a + " / " + c.label_b;
    char ci[64], pr[32];
    std::snprintf(ci, sizeof ci, "[%.2f, %.2f]", c.test.ci_lo, c.test.ci_hi);
    if (c.rank.name.empty())
      std::snprintf(pr, sizeof pr, "-");
    else
      std::snprintf(pr, sizeof pr, "%.4f", c.rank.p);
    std::snprintf(line, sizeof line, "%-*s  %-*s %5d %5d %9.2f %9.2f %+9.2f  %-21s %8.4f %8s %8.4f  %s\n",
                  static_cast<int>(wl), lab.c_str(), static_cast<int>(wm), c.metric.c_str(), c.na, c.nb, c.mean_a,
                  c.mean_b, c.test.diff, ci, c.test.p, pr, c.p_adjusted, c.verdict.c_str());
    t += line;
  }
  return t;
}

json compare_json(const std::vector<MetricComparison>& cs, const Side& a, const Side& b, const CompareOptions& o) {
  json j;
  j["a"] = a.path;
  j["b"] = b.path;
  j["alpha"] = o.alpha;
  j["correction"] = o.holm ? "holm" : "none";
  j["difference"] = "B - A";
  json arr = json::array();
  auto test_json = [](const stats::Test& t) {
    json x = {{"test", t.name}, {"statistic", std::isfinite(t.statistic) ? json(t.statistic) : json(nullptr)},
              {"p", t.p}};
    if (t.df > 0) x["df"] = t.df;
    return x;
  };
  for (const auto& c : cs) {
    json m = {{"scenario_a", c.label_a}, {"scenario_b", c.label_b}, {"metric", c.metric}, {"n_a", c.na},
              {"n_b", c.nb}, {"mean_a", c.mean_a}, {"mean_b", c.mean_b}, {"diff", c.test.diff},
              {"ci95", {c.test.ci_lo, c.test.ci_hi}}, {"paired", c.paired}, {"test", test_json(c.test)},
              {"direction", c.direction > 0 ? "higher is better" : c.direction < 0 ? "lower is better" : "neutral"},
              {"p_adjusted", c.p_adjusted}, {"verdict", c.verdict}};
    if (!c.rank.name.empty()) m["rank_test"] = test_json(c.rank);
    arr.push_back(m);
  }
  j["metrics"] = arr;
  return j;
}

int cmd_compare(const std::string& pa, const std::string& pb, const CompareOptions& o, const std::string& json_out) {
  try {
    Side a = load_side(pa), b = load_side(pb);
    auto cs = compare_sides(a, b, o);
    std::fputs(compare_table(cs, a, b, o).c_str(), stdout);
    if (!json_out.empty()) {
      std::ofstream f(json_out);
      if (!f) throw std::runtime_error(json_out + ": cannot write");
      f << compare_json(cs, a, b, o).dump(2) << "\n";
    }
    int worse = 0;
    for (const auto& c : cs) worse += c.verdict == "worse";
    if (!a.gaps.empty() || !b.gaps.empty())
      std::printf("note: %zu run directories could not be read (named above); compared the rest\n",
                  a.gaps.size() + b.gaps.size());
    return worse ? kExitFailure : kExitOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcll-bench compare: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace rcll::bench
