// A reference's own action numbers (`actions:` of a reference file, from a team's skill logs):
// per action of the bench, the successful and failed ones with their summed seconds, set beside
// the bench's. The paper gives no numbers per action (only its task types' rates, which
// format_comparison judges), so its reference has none and prints no such table.
#include <cstdio>
#include <sstream>

#include "agent/action_registry.h"
#include "bench/paper_compare.h"

namespace rcll::bench {

void read_reference_actions(domain::YamlMap& root, Reference& r) {
  if (!root.has("actions")) {
    root.touch("actions");
    return;
  }
  domain::YamlMap actions = root.map("actions");
  for (const auto& k : actions.keys()) {
    // an action the bench never runs would be compared with nothing: a typo, or another agent's name
    if (!agent::find_action_type(k)) {
      std::string known;
      for (const auto& [name, type] : agent::action_types()) known += (known.empty() ? "" : ", ") + name;
      actions.fail(k, "no action of the bench is called that (the bench's: " + known + ")");
    }
    domain::YamlMap a = actions.map(k);
    r.action_order.push_back(k);
    r.actions[k] = read_tally(a);
  }
  actions.finish();
}

std::vector<Comparison::ActionRefRow> action_ref_rows(const std::vector<Report>& reports, const Reference& ref) {
  std::map<std::string, GoalTally> bench;
  for (const auto& rep : reports)
    for (const auto& a : rep.actions) {
      if (!ref.actions.count(a.name)) continue;
      GoalTally& t = bench[a.name];
      if (a.outcome == ActionOutcome::Final) {
        ++t.finished;
        t.t_finished += a.end - a.start;
      } else {
        ++t.failed;
        t.t_failed += a.end - a.start;
      }
    }
  std::vector<Comparison::ActionRefRow> rows;
  for (const auto& name : ref.action_order) {
    Comparison::ActionRefRow row{name, bench[name], ref.actions.at(name)};
    row.time_ratio = time_ratio(row.bench, row.ref);
    row.rate_delta = row.bench.failure_rate() - row.ref.failure_rate();
    row.ok = row.bench.n() > 0 && row.ref.n() > 0 && on_target(row.time_ratio, row.rate_delta);
    rows.push_back(row);
  }
  return rows;
}

std::string format_action_refs(const Comparison& c, const Reference& ref) {
  if (c.action_refs.empty()) return "";
  std::ostringstream os;
  char b[512];
  os << "actions beside " << ref.name << " (done: executed successfully; t(done): their mean time)\n";
  std::snprintf(b, sizeof b, "%-17s | %5s %5s %5s %7s | %5s %5s %5s %7s | %6s %6s %-5s %s\n", "action", "done", "fail",
                "rate", "t(done)", "done", "fail", "rate", "t(done)", "t-ratio", "d-rate", "", "reference 95 %");
  os << b;
  for (const auto& r : c.action_refs) {
    const auto [lo, hi] = wilson_interval(r.ref.failed, r.ref.finished);
    char interval[32] = "";
    if (lo >= 0) std::snprintf(interval, sizeof interval, "%.2f..%.2f", lo, hi);
    std::snprintf(b, sizeof b, "%-17s | %5d %5d %5.2f %6.1fs | %5d %5d %5.2f %6.1fs | %6s %6s  %-5s %s\n",
                  r.action.c_str(), r.bench.finished, r.bench.failed, r.bench.failure_rate(), r.bench.mean_finished(),
                  r.ref.finished, r.ref.failed, r.ref.failure_rate(), r.ref.mean_finished(), ratio_text(r.time_ratio).c_str(),
                  delta_text(r.rate_delta).c_str(), r.ok ? "ok" : "off", interval);
    os << b;
  }
  os << "(ok: t-ratio in 0.75..1.33 and |d-rate| <= 0.12, as for a goal class; reference 95 %: the Wilson interval "
        "of its rate; the actions are not part of the verdict or the exit code)\n\n";
  return os.str();
}

std::string reference_actions_yaml(const Reference& r) {
  if (r.action_order.empty()) return "";
  std::ostringstream os;
  os << "actions:\n";
  for (const auto& k : r.action_order) os << tally_yaml(k, r.actions.at(k));
  return os.str();
}

}  // namespace rcll::bench
