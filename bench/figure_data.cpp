#include "bench/figure_data.h"

#include <utility>

namespace rcll::bench {

namespace {
bool dispatched(const GoalRecord& g) { return g.outcome == GoalOutcome::Completed || g.outcome == GoalOutcome::Failed; }
std::string param(const GoalRecord& g, const char* k) {
  if (!g.params) return "";
  auto it = g.params->find(k);
  return it == g.params->end() ? "" : it->second;
}
std::string team_of(const GoalRecord& g) { return g.robot.value_or("").substr(0, 1); }  // "C-R1" -> "C"
}  // namespace

std::vector<render::ProductionTime> production_times(const Report& r) {
  std::map<std::string, int> complexity;  // order id -> complexity
  for (const auto& o : r.orders)
    if (o.complexity.size() == 2 && o.complexity[0] == 'C') complexity[std::to_string(o.id)] = o.complexity[1] - '0';
  std::map<std::pair<std::string, std::string>, double> first_start;  // (team, workpiece) -> s
  for (const auto& g : r.goals) {
    const std::string wp = param(g, "wp");
    if (wp.empty() || !dispatched(g)) continue;
    const auto key = std::make_pair(team_of(g), wp);
    auto it = first_start.find(key);
    if (it == first_start.end() || g.start < it->second) first_start[key] = g.start;
  }
  std::vector<render::ProductionTime> out;
  for (const auto& g : r.goals) {
    if (g.cls != "DELIVER" || g.outcome != GoalOutcome::Completed) continue;
    auto c = complexity.find(param(g, "order"));
    auto f = first_start.find({team_of(g), param(g, "wp")});
    if (c == complexity.end() || f == first_start.end()) continue;
    out.push_back({c->second, g.end - f->second});
  }
  return out;
}

std::map<std::string, render::ClassTotals> class_totals(const std::vector<Report>& reports) {
  std::map<std::string, GoalTally> all;
  for (const auto& r : reports)
    for (const auto& g : r.goals) all[g.cls].add(g);  // in the reports' order: the same sums
  std::map<std::string, render::ClassTotals> out;
  for (const auto& [cls, t] : all)
    if (t.n() > 0) out[cls] = render::ClassTotals{t.finished, t.failed, t.t_finished, t.t_failed};
  return out;
}

render::Schedule goal_schedule(const Report& r) {
  render::Schedule s{r.scenario, r.seed, r.sim_seconds, {}};
  for (const auto& g : r.goals)
    if (dispatched(g)) s.goals.push_back({g.robot.value_or(""), g.cls, g.start, g.end, g.outcome == GoalOutcome::Failed});
  return s;
}

std::vector<render::ActionTime> action_times(const Report& r) {
  std::vector<render::ActionTime> out;
  for (const auto& a : r.actions)
    if (a.outcome == ActionOutcome::Final) out.push_back({a.name, a.end - a.start});
  return out;
}

}  // namespace rcll::bench
