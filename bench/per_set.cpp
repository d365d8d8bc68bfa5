// `report --against` with several run_dir arguments: after the pooled comparison, each argument
// (a set of games, e.g. one fidelity-check) on its own, one column per set, so that a class that
// leans the same way on every set stands apart from one that only spreads between sets.
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "bench/paper_compare.h"

namespace rcll::bench {

std::string format_per_set(const std::vector<SetColumn>& sets) {
  if (sets.empty()) return "";
  std::ostringstream os;
  char b[256];
  os << "per set: each run_dir on its own (d-rate of each target class; * a miss: |d-rate| > 0.12 or\n"
        " t-ratio outside 0.75..1.33; spread: the highest set's failure rate minus the lowest's, over\n"
        " the sets with goals of the class)\n";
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
      std::snprintf(b, sizeof b, " %+6.2f%c", r.rate_delta, r.ok ? ' ' : '*');
      os << b;
    }
    if (with_goals >= 2) std::snprintf(b, sizeof b, " | %5.2f\n", hi - lo);
    else std::snprintf(b, sizeof b, " |\n");
    os << b;
  }
  std::snprintf(b, sizeof b, "%-17s |", "on target");
  os << b;
  for (const auto& s : sets) {
    const auto [ok, n] = classes_on_target(s.c);
    std::snprintf(b, sizeof b, " %6s ", (std::to_string(ok) + "/" + std::to_string(n)).c_str());
    os << b;
  }
  std::snprintf(b, sizeof b, " |\n%-17s |", "score mean");
  os << b;
  for (const auto& s : sets) {
    std::snprintf(b, sizeof b, " %6.1f ", s.c.score_mean);
    os << b;
  }
  os << " |\n";
  for (std::size_t i = 0; i < sets.size(); ++i) {
    std::snprintf(b, sizeof b, "S%zu = %s: %d run(s)\n", i + 1, sets[i].name.c_str(), sets[i].c.runs);
    os << b;
  }
  return os.str();
}

}  // namespace rcll::bench
