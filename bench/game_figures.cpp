// The game level of `report --against` (bench/paper_compare.h): the reference's `game:` section,
// the bench's score and C0 figures, the three game targets and their lines. A team's own file
// may leave any game figure out: the bench's is then shown without a verdict and the figure is
// not among the targets, instead of being judged against a zero nobody wrote.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "bench/paper_compare.h"
#include "bench/stats.h"
#include "domain/yaml_reader.h"

namespace rcll::bench {

namespace {
Verdict judge(bool ok) { return ok ? Verdict::Ok : Verdict::Miss; }

// a reference figure: its value, or "-" when the reference has none
std::string ref_cell(const std::optional<double>& v, const char* fmt) {
  if (!v) return "-";
  char b[32];
  std::snprintf(b, sizeof b, fmt, *v);
  return b;
}
}  // namespace

void read_reference_game(domain::YamlMap& root, Reference& r) {
  domain::YamlMap game = root.map_or_empty("game");
  auto score = [&game](const char* key) -> std::optional<double> {
    if (!game.has(key)) return std::nullopt;
    const double v = game.get<double>(key);
    if (!(v >= 0)) game.fail(key, "expected points per game >= 0");
    return v;
  };
  r.score_mean = score("score_mean");
  r.score_median = score("score_median");
  if (game.has("score_reldev")) {
    r.score_reldev = game.get<double>("score_reldev");
    // standard deviation / mean: above 3 (300 %) it is a percentage written as a number
    if (!(*r.score_reldev >= 0 && *r.score_reldev <= 3))
      game.fail("score_reldev", "expected a fraction in 0..3 (0.43 for 43 %)");
  }
  if (game.has("deliveries")) {
    domain::YamlMap d = game.map("deliveries");
    std::map<std::string, int> n;
    for (const char* c : {"C0", "C1", "C2", "C3"}) {
      n[c] = d.get<int>(c, 0);
      if (n[c] < 0) d.fail(c, "expected a count >= 0");
    }
    d.finish();
    r.deliveries = n;
  }
  if (game.has("c0_production_s")) {
    auto v = game.list<double>("c0_production_s");
    if (v.size() != 2 || !(v[0] >= 0) || !(v[1] >= v[0])) game.fail("c0_production_s", "expected [lo, hi] seconds, 0 <= lo <= hi");
    r.c0_range = {v[0], v[1]};
  }
  game.finish();
}

std::string reference_game_yaml(const Reference& r) {
  std::ostringstream os;
  char b[64];
  auto line = [&](const char* key, const std::optional<double>& v) {
    if (!v) return;
    std::snprintf(b, sizeof b, "  %s: %g\n", key, *v);
    os << b;
  };
  line("score_mean", r.score_mean);
  line("score_median", r.score_median);
  line("score_reldev", r.score_reldev);
  if (r.deliveries) {
    os << "  deliveries: {";
    bool first = true;
    for (const auto& [c, n] : *r.deliveries) {
      os << (first ? "" : ", ") << c << ": " << n;
      first = false;
    }
    os << "}\n";
  }
  if (r.c0_range) {
    std::snprintf(b, sizeof b, "  c0_production_s: [%g, %g]\n", r.c0_range->first, r.c0_range->second);
    os << b;
  }
  const std::string body = os.str();
  return body.empty() ? "" : "game:\n" + body;
}

void game_figures(const Reference& ref, Comparison& c) {
  if (!c.scores.empty()) {
    double sum = 0;
    for (double s : c.scores) sum += s;
    c.score_mean = sum / static_cast<double>(c.scores.size());
    c.score_median = stats::median(c.scores);
    double var = 0;
    for (double s : c.scores) var += (s - c.score_mean) * (s - c.score_mean);
    const double sd = c.scores.size() > 1 ? std::sqrt(var / static_cast<double>(c.scores.size() - 1)) : 0.0;
    c.score_reldev = c.score_mean != 0 ? sd / std::fabs(c.score_mean) : 0.0;
  }
  if (!c.c0_times.empty()) {
    c.c0_median = stats::median(c.c0_times);
    if (ref.c0_range) {
      int in = 0;
      for (double t : c.c0_times) in += t >= ref.c0_range->first && t <= ref.c0_range->second;
      c.c0_in_range = static_cast<double>(in) / static_cast<double>(c.c0_times.size());
    }
  }
}

GameTargets game_targets(const Comparison& c, const Reference& ref) {
  GameTargets t;
  if (ref.score_mean) t.score = judge(std::fabs(c.score_mean - *ref.score_mean) <= GameTargets::kScoreBand);
  if (ref.score_reldev) {
    // x / x is exactly 1, so against the paper the band is exactly the 0.30..0.60
    const double scale = *ref.score_reldev / GameTargets::kPaperReldev;
    t.reldev_lo = GameTargets::kReldevLo * scale;
    t.reldev_hi = GameTargets::kReldevHi * scale;
    t.reldev = judge(c.score_reldev >= t.reldev_lo && c.score_reldev <= t.reldev_hi);
  }
  if (ref.c0_range) t.c0 = judge(c.c0_in_range > 0.5);
  return t;
}

std::vector<DeliveryShare> delivery_shares(const Comparison& c, const Reference& ref) {
  int bench_total = 0, ref_total = 0;
  for (const auto& [k, n] : c.deliveries) bench_total += n;
  if (ref.deliveries)
    for (const auto& [k, n] : *ref.deliveries) ref_total += n;
  std::vector<DeliveryShare> out;
  for (const char* k : {"C0", "C1", "C2", "C3"}) {
    DeliveryShare d{k};
    d.bench = c.deliveries.count(k) ? c.deliveries.at(k) : 0;
    d.ref = ref.deliveries && ref.deliveries->count(k) ? ref.deliveries->at(k) : 0;
    d.per_team_game = c.team_games ? static_cast<double>(d.bench) / c.team_games : 0.0;
    d.bench_share = bench_total ? static_cast<double>(d.bench) / bench_total : 0.0;
    d.ref_share = ref_total ? static_cast<double>(d.ref) / ref_total : 0.0;
    out.push_back(d);
  }
  return out;
}

std::pair<int, int> targets_met(const Comparison& c, const Reference& ref) {
  const auto [ok, targets] = classes_on_target(c);
  const GameTargets g = game_targets(c, ref);
  return {ok + g.met(), targets + g.count()};
}

std::string format_game_figures(const Comparison& c, const Reference& ref) {
  std::ostringstream os;
  char b[320];
  const char* none = "no target (not in the reference)";
  os << "game figures        bench        " << ref.name << "\n";
  const GameTargets game = game_targets(c, ref);
  std::snprintf(b, sizeof b, "score mean          %7.1f      %7s   %s", c.score_mean, ref_cell(ref.score_mean, "%.1f").c_str(),
                game.score == Verdict::None ? none : game.score == Verdict::Ok ? "ok (within 30)" : "MISS (target within 30)");
  os << b;
  if (c.score_lo >= 0) {
    std::snprintf(b, sizeof b, "   bench 95 %% over games %.1f..%.1f", c.score_lo, c.score_hi);
    os << b;
  }
  os << "\n";
  std::snprintf(b, sizeof b, "score median        %7.1f      %7s\n", c.score_median, ref_cell(ref.score_median, "%.1f").c_str());
  os << b;
  char band[48];
  std::snprintf(band, sizeof band, "%.0f..%.0f %%)", 100 * game.reldev_lo, 100 * game.reldev_hi);
  std::snprintf(b, sizeof b, "relative deviation  %6.0f %%     %8s   %s%s\n", 100 * c.score_reldev,
                ref.score_reldev ? ref_cell(100 * *ref.score_reldev, "%.0f %%").c_str() : "-",
                game.reldev == Verdict::None ? none : game.reldev == Verdict::Ok ? "ok (" : "MISS (target ",
                game.reldev == Verdict::None ? "" : band);
  os << b;
  for (const DeliveryShare& d : delivery_shares(c, ref)) {
    if (ref.deliveries)
      std::snprintf(b, sizeof b, "deliveries %s       %5.2f/game %3.0f %%   %3d total %3.0f %%\n", d.complexity.c_str(),
                    d.per_team_game, 100.0 * d.bench_share, d.ref, 100.0 * d.ref_share);
    else
      std::snprintf(b, sizeof b, "deliveries %s       %5.2f/game %3.0f %%     -\n", d.complexity.c_str(), d.per_team_game,
                    100.0 * d.bench_share);
    os << b;
  }
  if (ref.c0_range) {
    const auto [lo, hi] = *ref.c0_range;
    std::snprintf(b, sizeof b, "C0 production       median %.0f s (%zu), %.0f %% in %.0f..%.0f s   mostly %.0f..%.0f s   %s\n",
                  c.c0_median, c.c0_times.size(), 100 * c.c0_in_range, lo, hi, lo, hi,
                  game.c0 == Verdict::Ok ? "ok" : "MISS (target: most in range)");
  } else {
    std::snprintf(b, sizeof b, "C0 production       median %.0f s (%zu)   -   %s\n", c.c0_median, c.c0_times.size(), none);
  }
  os << b;
  const auto [ok, targets] = classes_on_target(c);
  const auto [met, all] = targets_met(c, ref);
  std::snprintf(b, sizeof b, "targets met: %d of %d (goal classes %d of %d, game figures %d of %d)\n", met, all, ok, targets,
                game.met(), game.count());
  os << b;
  return os.str();
}

}  // namespace rcll::bench
