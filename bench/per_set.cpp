// `report --against` with several run_dir arguments: after the pooled comparison, each argument
// (a set of games, e.g. one fidelity-check) on its own, one column per set, so that a class that
// leans the same way on every set stands apart from one that only spreads between sets.
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "bench/paper_compare.h"

namespace rcll::bench {

namespace {
// The rows under the classes: classes on target, the game figures (a miss marked) and all
// targets met, per set, with the sums over the sets in the last column.
void summary_rows(std::ostringstream& os, const std::vector<SetColumn>& sets, const Reference& ref) {
  // one row of per-set cells (cell(k) for set k), then its end (the sum over the sets, or nothing)
  auto row = [&](const char* head, auto cell, const std::string& end) {
    char b[64];
    std::snprintf(b, sizeof b, "%-17s |", head);
    os << b;
    for (std::size_t k = 0; k < sets.size(); ++k) os << cell(k);
    os << " |" << end << "\n";
  };
  auto text = [](const std::string& t) {  // a cell, as wide as the d-rate cells above
    char c[64];
    std::snprintf(c, sizeof c, " %7s", t.c_str());
    return std::string(c);
  };
  // a figure's cell: its value, '*' when it misses its target
  auto figure = [&text](double v, int decimals, const char* unit, bool ok) {
    char c[32];
    std::snprintf(c, sizeof c, "%.*f%s", decimals, v, unit);
    return text(std::string(c) + (ok ? ' ' : '*'));
  };
  struct Verdicts {  // a set's targets, counted once
    int ok, n, met, all;
    GameTargets game;
  };
  std::vector<Verdicts> v;
  int classes_ok = 0, classes = 0, game_ok = 0, game_all = 0, all_ok = 0, all = 0;
  for (const auto& s : sets) {
    const auto [ok, n] = classes_on_target(s.c);
    const auto [met, targets] = targets_met(s.c, ref);
    v.push_back({ok, n, met, targets, game_targets(s.c, ref)});
    classes_ok += ok;
    classes += n;
    game_ok += v.back().game.met();
    game_all += v.back().game.count();
    all_ok += met;
    all += targets;
  }
  row("on target", [&](std::size_t k) { return text(std::to_string(v[k].ok) + "/" + std::to_string(v[k].n) + " "); },
      " " + std::to_string(classes_ok) + " of " + std::to_string(classes));
  // a figure the reference does not give is shown unmarked: nothing to miss
  row("score mean", [&](std::size_t k) { return figure(sets[k].c.score_mean, 1, "", v[k].game.score != Verdict::Miss); }, "");
  row("rel. deviation",
      [&](std::size_t k) { return figure(100 * sets[k].c.score_reldev, 0, " %", v[k].game.reldev != Verdict::Miss); }, "");
  if (ref.c0_range) {
    char c0_head[32];
    std::snprintf(c0_head, sizeof c0_head, "C0 in %.0f..%.0f s", ref.c0_range->first, ref.c0_range->second);
    row(c0_head, [&](std::size_t k) { return figure(100 * sets[k].c.c0_in_range, 0, " %", v[k].game.c0 != Verdict::Miss); }, "");
  } else {
    row("C0 median", [&](std::size_t k) { return figure(sets[k].c.c0_median, 0, " s", true); }, "");
  }
  row("targets met", [&](std::size_t k) { return text(std::to_string(v[k].met) + "/" + std::to_string(v[k].all) + " "); },
      " " + std::to_string(all_ok) + " of " + std::to_string(all) + " (game figures " + std::to_string(game_ok) + " of " +
          std::to_string(game_all) + ")");
}
}  // namespace

std::string format_per_set(const std::vector<SetColumn>& sets, const Reference& ref) {
  if (sets.empty()) return "";
  std::ostringstream os;
  char b[256];
  // the deviation's band is the reference's (game_targets): 30..60 % against the paper
  const GameTargets band = game_targets(sets[0].c, ref);
  char reldev[48] = "relative deviation not judged";
  if (band.reldev != Verdict::None)
    std::snprintf(reldev, sizeof reldev, "relative deviation %.0f..%.0f %%", 100 * band.reldev_lo, 100 * band.reldev_hi);
  os << "per set: each run_dir on its own (d-rate of each target class; * a miss: |d-rate| > 0.12 or\n"
        " t-ratio outside 0.75..1.33; spread: the highest set's failure rate minus the lowest's, over\n"
        " the sets with goals of the class; game figures, * a miss: score mean within 30 of the\n"
        " reference's, " << reldev << ", most C0 productions in range; last column: the sum)\n";
  std::snprintf(b, sizeof b, "%-17s |", "goal class");
  os << b;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    std::snprintf(b, sizeof b, " %6s ", ("S" + std::to_string(i + 1)).c_str());
    os << b;
  }
  os << " | spread\n";
  const Comparison& first = sets.front().c;
  for (std::size_t k = 0; k < first.rows.size(); ++k) {
    if (!first.rows[k].target) continue;
    std::snprintf(b, sizeof b, "%-17s |", first.rows[k].cls.c_str());
    os << b;
    double lo = 2, hi = -1;
    int with_goals = 0;
    for (const auto& s : sets) {
      const Comparison::Row& r = s.c.rows.at(k);  // every set is compared with the same reference
      if (r.bench.finished + r.bench.failed == 0) {
        os << "      - ";
        continue;
      }
      ++with_goals;
      lo = std::min(lo, r.bench.failure_rate());
      hi = std::max(hi, r.bench.failure_rate());
      std::snprintf(b, sizeof b, " %6s%c", delta_text(r.rate_delta).c_str(), r.ok ? ' ' : '*');
      os << b;
    }
    if (with_goals >= 2) std::snprintf(b, sizeof b, " | %5.2f\n", hi - lo);
    else std::snprintf(b, sizeof b, " |\n");
    os << b;
  }
  summary_rows(os, sets, ref);
  for (std::size_t i = 0; i < sets.size(); ++i) {
    std::snprintf(b, sizeof b, "S%zu = %s: %d run(s)\n", i + 1, sets[i].name.c_str(), sets[i].c.runs);
    os << b;
  }
  return os.str();
}

}  // namespace rcll::bench
