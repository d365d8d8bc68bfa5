// `report --against ... --json FILE`: the numbers of the printed comparison as JSON, for tools
// (a CI job that holds a profile to its targets, a notebook that plots the sets). The same
// Comparison the tables print from, so the two cannot disagree.
#include <cmath>

#include "bench/paper_compare.h"

namespace rcll::bench {

namespace {
using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
// an interval, or null where there is none (fewer than two runs, no goals: {-1, -1})
json interval(double lo, double hi) { return lo >= 0 ? json::array({number(lo), number(hi)}) : json(nullptr); }

json tally_json(const GoalTally& t) {
  return {{"finished", t.finished},
          {"failed", t.failed},
          {"failure_rate", number(t.failure_rate())},
          {"time_finished_mean_s", number(t.mean_finished())},
          {"time_all_mean_s", number(t.mean_all())},
          {"time_finished_total_s", number(t.t_finished)},
          {"time_failed_total_s", number(t.t_failed)}};
}

json class_json(const Comparison::Row& r) {
  json bench = tally_json(r.bench);
  bench["failure_rate_95"] = interval(r.rate_lo, r.rate_hi);
  json ref = tally_json(r.ref);
  const auto [ref_lo, ref_hi] = wilson_interval(r.ref.failed, r.ref.finished);
  ref["failure_rate_95"] = interval(ref_lo, ref_hi);
  json j{{"class", r.cls},       {"bench_class", bench_class(r.cls)},
         {"bench", bench},       {"reference", ref},
         {"target", r.target},   {"time_ratio", r.time_ratio > 0 ? number(r.time_ratio) : json(nullptr)},
         {"rate_delta", number(r.rate_delta)}};
  if (r.target) j["ok"] = r.ok;
  return j;
}

json action_json(const Comparison::ActionRow& a, bool judged) {
  json j{{"group", a.group},
         {"actions", a.n},
         {"failed", a.failed},
         {"failure_rate", number(a.rate())},
         {"time_mean_s", number(a.n ? a.time / a.n : 0.0)}};
  if (judged) {
    j["reference_range"] = json::array({a.lo, a.hi});
    j["ok"] = a.ok();
  }
  return j;
}

json action_ref_json(const Comparison::ActionRefRow& a) {
  return {{"action", a.action},
          {"bench", tally_json(a.bench)},
          {"reference", tally_json(a.ref)},
          {"time_ratio", a.time_ratio > 0 ? number(a.time_ratio) : json(nullptr)},
          {"rate_delta", number(a.rate_delta)},
          {"ok", a.ok}};
}

// a game target's verdict: true, false, or null where the reference gives no figure to judge by
json verdict_json(Verdict v) { return v == Verdict::None ? json(nullptr) : json(v == Verdict::Ok); }
json optional_json(const std::optional<double>& v) { return v ? number(*v) : json(nullptr); }

json game_json(const Comparison& c, const Reference& ref) {
  const GameTargets t = game_targets(c, ref);
  json deliveries = json::object();
  for (const DeliveryShare& d : delivery_shares(c, ref))
    deliveries[d.complexity] = {{"bench", d.bench},
                                {"bench_per_team_game", number(d.per_team_game)},
                                {"bench_share", number(d.bench_share)},
                                {"reference", ref.deliveries ? json(d.ref) : json(nullptr)},
                                {"reference_share", ref.deliveries ? number(d.ref_share) : json(nullptr)}};
  json reldev{{"bench", number(c.score_reldev)}, {"reference", optional_json(ref.score_reldev)}, {"ok", verdict_json(t.reldev)}};
  if (t.reldev != Verdict::None) reldev["target_range"] = json::array({number(t.reldev_lo), number(t.reldev_hi)});
  return {{"score_mean", {{"bench", number(c.score_mean)}, {"reference", optional_json(ref.score_mean)},
                          {"bench_95", interval(c.score_lo, c.score_hi)}, {"ok", verdict_json(t.score)}}},
          {"score_median", {{"bench", number(c.score_median)}, {"reference", optional_json(ref.score_median)}}},
          {"relative_deviation", reldev},
          {"deliveries", deliveries},
          {"c0_production", {{"productions", c.c0_times.size()},
                             {"median_s", number(c.c0_median)},
                             {"share_in_range", ref.c0_range ? number(c.c0_in_range) : json(nullptr)},
                             {"reference_range_s", ref.c0_range ? json::array({ref.c0_range->first, ref.c0_range->second})
                                                                : json(nullptr)},
                             {"ok", verdict_json(t.c0)}}}};
}

json monitoring_json(const Comparison& c, const Reference& ref) {
  auto side = [&c](const Monitoring& m, bool bench) {
    return json{{"retried_plans", m.retried_plans},
                {"retried_plans_per_goal", number(per_production_goal(c.rows, m.retried_plans, bench))},
                {"retried_finished_share", m.retried_plans ? number(m.retried_finished_share) : json(nullptr)},
                {"stuck_actions", m.stuck},
                {"stuck_actions_per_goal", number(per_production_goal(c.rows, m.stuck, bench))},
                {"stuck_machine_share", m.stuck ? number(m.stuck_machine_share) : json(nullptr)},
                {"production_goals", production_goals(c.rows, bench)}};
  };
  return {{"bench", side(c.monitoring, true)}, {"reference", ref.monitoring.given ? side(ref.monitoring, false) : json(nullptr)}};
}

json targets_json(const Comparison& c, const Reference& ref) {
  const auto [ok, classes] = classes_on_target(c);
  const auto [met, all] = targets_met(c, ref);
  return {{"met", met},
          {"of", all},
          {"classes_on_target", ok},
          {"classes", classes},
          {"game_figures_met", game_targets(c, ref).met()},
          {"game_figures", game_targets(c, ref).count()}};
}
}  // namespace

nlohmann::json comparison_json(const Comparison& c, const Reference& ref) {
  json classes = json::array(), actions = json::array(), skills = json::array(), refs = json::array();
  for (const auto& r : c.rows) classes.push_back(class_json(r));
  for (const auto& a : c.actions) actions.push_back(action_json(a, true));
  for (const auto& a : c.action_skills) skills.push_back(action_json(a, false));
  for (const auto& a : c.action_refs) refs.push_back(action_ref_json(a));
  json j{{"runs", c.runs},         {"team_games", c.team_games}, {"classes", classes},
         {"task_types", actions},  {"skills", skills},           {"game", game_json(c, ref)},
         {"monitoring", monitoring_json(c, ref)},
         {"targets", targets_json(c, ref)}};
  if (!refs.empty()) j["reference_actions"] = refs;
  return j;
}

nlohmann::json against_json(const Comparison& pooled, const std::vector<SetColumn>& sets, const Reference& ref) {
  json j{{"reference", ref.name}, {"pooled", comparison_json(pooled, ref)}};
  if (sets.empty()) return j;
  json arr = json::array();
  int met = 0, all = 0, classes_ok = 0, classes = 0;
  for (const auto& s : sets) {
    json one = comparison_json(s.c, ref);
    one["name"] = s.name;
    met += one["targets"]["met"].get<int>();
    all += one["targets"]["of"].get<int>();
    classes_ok += one["targets"]["classes_on_target"].get<int>();
    classes += one["targets"]["classes"].get<int>();
    arr.push_back(std::move(one));
  }
  j["sets"] = std::move(arr);
  j["sets_targets"] = {{"met", met}, {"of", all}, {"classes_on_target", classes_ok}, {"classes", classes}};
  return j;
}

}  // namespace rcll::bench
