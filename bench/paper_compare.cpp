#include "bench/paper_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include "agent/goal_classes.h"
#include "bench/failure_causes.h"
#include "bench/json_file.h"
#include "bench/report_schema.h"
#include "bench/run_dir.h"
#include "bus/exit_codes.h"
#include "domain/error.h"
#include "domain/yaml_reader.h"

namespace rcll::bench {
namespace fs = std::filesystem;
using nlohmann::json;

Reference paper_reference() {
  Reference r;
  r.name = "paper";
  // Figure 6 of "Multi-Agent Goal Reasoning with the CLIPS Executive in the RCLL" (2019):
  // class, FIN, FAIL, TIME(FIN), TIME(FAIL) in seconds
  const struct {
    const char* cls;
    int fin, fail;
    double tf, tl;
  } rows[] = {
      {"FILL-CAP", 108, 113, 7152.17, 3474.16},      {"WAIT-FOR-MPS", 1700, 309, 4720.39, 317.3},
      {"CLEAR-MPS", 77, 69, 3119.99, 1779.71},       {"RESET-MPS", 63, 3, 155.81, 60.05},
      {"MOUNT-FIRST-RING", 61, 133, 5741.08, 3152.51}, {"MOUNT-NEXT-RING", 24, 13, 1944.87, 606.05},
      {"MOUNT-CAP", 17, 12, 1364.07, 533.24},        {"PRODUCE-C0", 43, 32, 3633.44, 1832.41},
      {"DELIVER", 38, 14, 3009.83, 960.09},          {"WAIT", 337, 0, 817.69, 0},
      {"GO-WAIT", 47, 371, 454.33, 200.48},          {"DISCARD", 39, 6, 324.61, 92.03},
      {"FILL-RS", 179, 88, 8576.59, 3326.4},
  };
  for (const auto& x : rows) {
    r.order.push_back(x.cls);
    r.goals[x.cls] = GoalTally{x.fin, x.fail, x.tf, x.tl};
  }
  r.targets = {"FILL-CAP", "CLEAR-MPS", "MOUNT-FIRST-RING", "MOUNT-NEXT-RING", "MOUNT-CAP",
               "PRODUCE-C0", "DELIVER", "FILL-RS", "DISCARD"};
  // section 7: 123 points per game on average, median 135, relative deviation 43 %;
  // Figure 5: 33 C0, 3 C1, 6 C2 deliveries; C0 deliveries took mostly 2.5 to 4 min
  r.score_mean = 123;
  r.score_median = 135;
  r.score_reldev = GameTargets::kPaperReldev;  // 0.43
  r.deliveries = std::map<std::string, int>{{"C0", 33}, {"C1", 3}, {"C2", 6}, {"C3", 0}};
  r.c0_range = {150.0, 240.0};
  // section 7 "Execution Monitoring": 134 plans with an action retry, 22 % of them succeeded;
  // 422 stuck actions aborted, 83 % of them machine assembly steps
  r.monitoring = {true, 134, 0.22, 422, 0.83};
  return r;
}

namespace {
bool ratio_on_target(double r) { return r >= 0.75 && r <= 1.33; }
bool delta_on_target(double d) { return std::fabs(d) <= 0.12 + 1e-12; }

// v with the fewest decimals (2..6) whose printed value is on v's side of the target
std::string on_its_side(double v, bool sign, bool (*inside)(double)) {
  char b[32] = "";
  for (int decimals = 2; decimals <= 6; ++decimals) {
    std::snprintf(b, sizeof b, sign ? "%+.*f" : "%.*f", decimals, v);
    if (inside(std::strtod(b, nullptr)) == inside(v)) break;
  }
  return b;
}
}  // namespace

bool on_target(double time_ratio, double rate_delta) { return ratio_on_target(time_ratio) && delta_on_target(rate_delta); }
std::string delta_text(double rate_delta) { return on_its_side(rate_delta, true, delta_on_target); }
std::string ratio_text(double time_ratio) { return on_its_side(time_ratio, false, ratio_on_target); }

double time_ratio(const GoalTally& bench, const GoalTally& ref) {
  return ref.mean_finished() > 0 && bench.finished ? bench.mean_finished() / ref.mean_finished() : 0;
}

std::string bench_class(const std::string& c) {
  if (c == "MOUNT-CAP") return "PRODUCE-CX";
  if (c == "DISCARD") return "DISCARD-UNKNOWN";
  if (c == "WAIT-FOR-MPS") return "WAIT-FOR-MPS-PROCESS";
  return c;
}

bool target_class(const std::string& cls) {
  // under the paper's name or the bench's (MOUNT-CAP or PRODUCE-CX) alike
  static const Reference paper = paper_reference();
  return std::any_of(paper.targets.begin(), paper.targets.end(),
                     [&cls](const std::string& t) { return bench_class(t) == bench_class(cls); });
}

GoalTally read_tally(domain::YamlMap& m) {
  GoalTally s;
  s.finished = m.get<int>("finished");
  s.failed = m.get<int>("failed", 0);
  s.t_finished = m.get<double>("time_finished");
  if (s.finished < 0) m.fail("finished", "expected a count >= 0");
  if (s.failed < 0) m.fail("failed", "expected a count >= 0");
  if (!(s.t_finished >= 0)) m.fail("time_finished", "expected summed seconds >= 0");
  if (m.has("time_failed")) {
    s.t_failed = m.get<double>("time_failed");
    if (!(s.t_failed >= 0)) m.fail("time_failed", "expected summed seconds >= 0");
  } else if (s.failed > 0) {
    s.t_failed = std::numeric_limits<double>::quiet_NaN();  // not given: the failed goals have no time ("-", null)
  }
  m.finish();
  return s;
}

Reference load_reference(const std::string& file) {
  using domain::YamlMap;
  YamlMap root = YamlMap::load_file(file);
  Reference r;
  r.name = file;
  YamlMap goals = root.map("goals");
  for (const auto& k : goals.keys()) {
    // a class the bench has no goal of would be compared with nothing: a typo, or another agent's name
    if (!agent::find_goal_class(bench_class(k))) {
      std::string known;
      for (const auto& [name, gc] : agent::goal_classes())
        if (!gc.bookkeeping) known += (known.empty() ? "" : ", ") + name;
      goals.fail(k, "no goal class of the bench is called that (paper names MOUNT-CAP, DISCARD and WAIT-FOR-MPS "
                    "stand for PRODUCE-CX, DISCARD-UNKNOWN and WAIT-FOR-MPS-PROCESS; the bench's: " + known + ")");
    }
    for (const auto& earlier : r.order)  // MOUNT-CAP and PRODUCE-CX are one class: two rows of it would be counted twice
      if (bench_class(earlier) == bench_class(k))
        goals.fail(k, "the same goal class as '" + earlier + "' (both are the bench's " + bench_class(k) + "): give it once");
    YamlMap g = goals.map(k);
    r.order.push_back(k);
    r.goals[k] = read_tally(g);
    if (r.goals[k].n() == 0) goals.fail(k, "a class without finished or failed goals has no rate or time to compare (leave it out)");
    if (target_class(k)) r.targets.push_back(k);
  }
  if (r.order.empty()) root.fail("goals", "expected at least one goal class");
  read_reference_game(root, r);
  read_reference_actions(root, r);
  read_reference_monitoring(root, r);
  root.finish();
  return r;
}

std::string tally_yaml(const std::string& name, const GoalTally& t) {
  char b[256];
  std::snprintf(b, sizeof b, "  %s: {finished: %d, failed: %d, time_finished: %.2f", name.c_str(), t.finished, t.failed,
                t.t_finished);
  std::string line = b;
  if (std::isfinite(t.t_failed)) {  // a file that gave no time for its failed goals gets none back
    std::snprintf(b, sizeof b, ", time_failed: %.2f", t.t_failed);
    line += b;
  }
  return line + "}\n";
}

std::string reference_yaml(const Reference& r) {
  std::ostringstream os;
  os << "# reference numbers for rcll-bench report --against FILE (" << r.name << ")\n# times: summed seconds per class\ngoals:\n";
  for (const auto& c : r.order) os << tally_yaml(c, r.goals.at(c));
  os << reference_game_yaml(r) << reference_actions_yaml(r) << reference_monitoring_yaml(r);
  return os.str();
}

namespace {
std::string team_of_robot(const std::string& robot) {
  if (robot.rfind("C-", 0) == 0) return "cyan";
  if (robot.rfind("M-", 0) == 0) return "magenta";
  return "";
}
}  // namespace

std::string robot_team(const GoalRecord& g) { return team_of_robot(g.robot.value_or("")); }

namespace {
// section 7 "Action Level" distinguishes three task types: moves (well below 10 %), conveyor
// belt operations and discards (around 15 %), CS shelf and RS slide operations (more than 35 %).
std::vector<Comparison::ActionRow> task_types() {
  return {{"move", 0, 0, 0, 0.0, 0.10}, {"conveyor+discard", 0, 0, 0, 0.10, 0.20}, {"shelf+slide", 0, 0, 0, 0.35, 1.0}};
}
std::vector<Comparison::ActionRow> task_skills() {
  return {{"conveyor", 0, 0, 0, 0, 1}, {"discard", 0, 0, 0, 0, 1}, {"shelf", 0, 0, 0, 0, 1}, {"slide", 0, 0, 0, 0, 1}};
}

// The task type (index into task_types()) and skill (index into task_skills(), -1 for a move)
// of an action; task -1 for actions the paper does not count (locks, prepares, waits).
std::pair<int, int> action_group(const std::string& a) {
  if (a == "move" || a == "go-wait") return {0, -1};
  if (a == "wp-get" || a == "wp-put") return {1, 0};
  if (a == "wp-discard") return {1, 1};
  if (a == "wp-get-shelf") return {2, 2};
  if (a == "wp-put-slide-cc") return {2, 3};
  return {-1, -1};
}

void add_action(Comparison::ActionRow& row, bool failed, double seconds) {
  ++row.n;
  row.failed += failed;
  row.time += seconds;
}

void count_actions(const Report& rep, Comparison& c) {
  for (const auto& a : rep.actions) {
    const auto [task, skill] = action_group(a.name);
    if (task < 0) continue;
    const bool failed = a.outcome == ActionOutcome::Failed;
    add_action(c.actions[static_cast<std::size_t>(task)], failed, a.end - a.start);
    if (skill >= 0) add_action(c.action_skills[static_cast<std::size_t>(skill)], failed, a.end - a.start);
  }
}

std::string order_param(const GoalRecord& g) {
  if (!g.params) return "";
  auto it = g.params->find("order");
  return it == g.params->end() ? "" : it->second;
}

void count_goals(const std::vector<GoalRecord>& goals, std::map<std::string, GoalTally>& bench,
                 std::set<std::string>& teams) {
  for (const auto& g : goals) {
    const std::string t = robot_team(g);
    if (!t.empty()) teams.insert(t);
    bench[g.cls].add(g);
  }
}

void count_deliveries(const Report& rep, Comparison& c, std::set<std::string>& teams) {
  for (const auto& p : rep.points)
    if (p.kind == "delivery") {
      std::string t = p.team;
      std::transform(t.begin(), t.end(), t.begin(), [](unsigned char ch) { return std::tolower(ch); });
      teams.insert(t);
      const auto cx = p.extra.find("complexity");
      ++c.deliveries[cx != p.extra.end() && cx->is_string() ? cx->get<std::string>() : "?"];
    }
}

// C0 production: the PRODUCE-C0 that made the piece (the last completed one of that order by the
// team before the delivery) to the completed DELIVER of the order
void c0_times(const std::vector<GoalRecord>& goals, const std::string& t, std::vector<double>& out) {
  for (const auto& d : goals) {
    if (d.cls != "DELIVER" || d.outcome != GoalOutcome::Completed || robot_team(d) != t) continue;
    const std::string order = order_param(d);
    double start = -1;
    for (const auto& p : goals)
      if (p.cls == "PRODUCE-C0" && p.outcome == GoalOutcome::Completed && robot_team(p) == t && p.params &&
          order_param(p) == order && p.start < d.end)
        start = std::max(start, p.start);
    if (start >= 0) out.push_back(d.end - start);
  }
}

using PerRun = std::vector<std::map<std::string, GoalTally>>;

void goal_rows(const Reference& ref, const std::map<std::string, GoalTally>& bench, const PerRun& per_run,
               Comparison& c) {
  for (const auto& cls : ref.order) {
    Comparison::Row row;
    row.cls = cls;
    row.ref = ref.goals.at(cls);
    auto it = bench.find(bench_class(cls));
    if (it != bench.end()) row.bench = it->second;
    row.target = std::find(ref.targets.begin(), ref.targets.end(), cls) != ref.targets.end();
    row.time_ratio = time_ratio(row.bench, row.ref);
    row.rate_delta = row.bench.failure_rate() - row.ref.failure_rate();
    row.ok = on_target(row.time_ratio, row.rate_delta);
    std::vector<GoalTally> runs;
    for (const auto& r : per_run) runs.push_back(r.count(bench_class(cls)) ? r.at(bench_class(cls)) : GoalTally{});
    std::tie(row.rate_lo, row.rate_hi) = rate_interval(runs);
    c.rows.push_back(row);
  }
}

}  // namespace

namespace {
// The 95 % percentile bootstrap interval of sum(num) / sum(den) over items drawn with
// replacement (fixed seed); {-1, -1} with fewer than two items or nothing in den.
std::pair<double, double> ratio_interval(const std::vector<std::pair<double, double>>& items, int resamples) {
  const std::size_t n = items.size();
  double total = 0;
  for (const auto& it : items) total += it.second;
  if (n < 2 || total <= 0 || resamples < 1) return {-1, -1};
  std::mt19937_64 rng(2019);  // fixed: the same runs give the same interval
  std::vector<double> ratios;
  ratios.reserve(static_cast<std::size_t>(resamples));
  for (int b = 0; b < resamples; ++b) {
    double num = 0, den = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& it = items[static_cast<std::size_t>(rng() % n)];
      num += it.first;
      den += it.second;
    }
    if (den > 0) ratios.push_back(num / den);
  }
  if (ratios.empty()) return {-1, -1};
  std::sort(ratios.begin(), ratios.end());
  const auto at = [&](double q) {
    const auto i = static_cast<std::size_t>(std::floor(q * static_cast<double>(ratios.size() - 1) + 0.5));
    return ratios[std::min(i, ratios.size() - 1)];
  };
  return {at(0.025), at(0.975)};
}
}  // namespace

std::pair<double, double> wilson_interval(int failed, int finished) {
  const double n = static_cast<double>(failed) + static_cast<double>(finished);
  if (failed < 0 || finished < 0 || n <= 0) return {-1, -1};
  constexpr double z = 1.959964;  // the normal 97.5 % quantile
  const double p = static_cast<double>(failed) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4 * n)) / (1 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::pair<double, double> rate_interval(const std::vector<GoalTally>& per_run, int resamples) {
  std::vector<std::pair<double, double>> items;
  for (const auto& g : per_run) items.emplace_back(g.failed, g.n());
  return ratio_interval(items, resamples);
}

Comparison compare(const std::vector<Report>& reports, const Reference& ref) {
  Comparison c;
  std::map<std::string, GoalTally> bench;
  PerRun per_run;
  std::vector<std::pair<double, double>> run_scores;
  c.actions = task_types();
  c.action_skills = task_skills();
  for (const auto& rep : reports) {
    ++c.runs;
    ++c.scenarios[rep.scenario];
    count_actions(rep, c);
    add_monitoring(rep, c);
    std::set<std::string> teams;
    const auto& goals = rep.goals;
    auto& run = per_run.emplace_back();
    count_goals(goals, run, teams);
    for (const auto& [cls, g] : run) bench[cls] += g;
    count_deliveries(rep, c, teams);
    auto& run_score = run_scores.emplace_back(0.0, 0.0);  // this run's points and team-games
    for (const auto& t : teams) {
      ++c.team_games;
      c.scores.push_back(t == "cyan" ? rep.score.cyan : t == "magenta" ? rep.score.magenta : 0);
      run_score.first += c.scores.back();
      run_score.second += 1;
      c0_times(goals, t, c.c0_times);
    }
  }
  goal_rows(ref, bench, per_run, c);
  game_figures(ref, c);
  c.action_refs = action_ref_rows(reports, ref);
  finish_monitoring(c);
  std::tie(c.score_lo, c.score_hi) = ratio_interval(run_scores, 2000);
  return c;
}

Reference reference_from_runs(const std::vector<Report>& reports, const std::string& name) {
  const Comparison c = compare(reports, paper_reference());  // its game figures and monitoring do not depend on the reference
  Reference r;
  r.name = name;
  std::map<std::string, GoalTally> tallies;
  std::set<std::string> teams;
  for (const auto& rep : reports) count_goals(rep.goals, tallies, teams);
  for (const auto& [cls, t] : tallies) {  // the bench's classes by their names; none without a goal
    const agent::GoalClass* gc = agent::find_goal_class(cls);
    if (!gc || gc->bookkeeping || t.n() == 0) continue;
    r.order.push_back(cls);
    r.goals[cls] = t;
    if (target_class(cls)) r.targets.push_back(cls);
  }
  if (!c.scores.empty()) {
    r.score_mean = c.score_mean;
    r.score_median = c.score_median;
    r.score_reldev = c.score_reldev;
  }
  std::map<std::string, int> d;
  for (const char* k : {"C0", "C1", "C2", "C3"}) d[k] = c.deliveries.count(k) ? c.deliveries.at(k) : 0;
  r.deliveries = d;
  // no C0 range: where "most" C0 productions should lie is a judgement, not a figure of the runs
  if (c.monitoring.retried_plans > 0 && c.monitoring.stuck > 0)  // (a share of none has no value)
    r.monitoring = {true, c.monitoring.retried_plans, c.monitoring.retried_finished_share, c.monitoring.stuck,
                    c.monitoring.stuck_machine_share};
  return r;
}

std::pair<int, int> classes_on_target(const Comparison& c) {
  int ok = 0, targets = 0;
  for (const auto& r : c.rows)
    if (r.target) {
      ++targets;
      ok += r.ok;
    }
  return {ok, targets};
}

namespace {
// One goal class's line of the table: counts, rates and times of bench and reference, the
// deltas and verdict, the bench's over-games interval and the reference's Wilson interval.
std::string goal_row(const Comparison::Row& r) {
  const char* mark = r.target ? (r.ok ? "ok" : "MISS") : "";
  std::string name = r.cls;
  if (bench_class(r.cls) != r.cls) name += "*";
  char interval[64] = "";
  const auto [ref_lo, ref_hi] = wilson_interval(r.ref.failed, r.ref.finished);
  if (r.rate_lo >= 0) std::snprintf(interval, sizeof interval, "%.2f..%.2f", r.rate_lo, r.rate_hi);
  else std::snprintf(interval, sizeof interval, "%10s", "");
  if (ref_lo >= 0)
    std::snprintf(interval + std::strlen(interval), sizeof interval - std::strlen(interval), "   %.2f..%.2f", ref_lo, ref_hi);
  char b[512], ref_all[16] = "      -";  // a reference without the failed goals' time has no mean of all
  if (std::isfinite(r.ref.mean_all())) std::snprintf(ref_all, sizeof ref_all, "%6.1fs", r.ref.mean_all());
  std::snprintf(b, sizeof b, "%-17s | %5d %5d %5.2f %6.1fs %6.1fs | %5d %5d %5.2f %6.1fs %7s | %6s %6s  %-5s %s\n",
                name.c_str(), r.bench.finished, r.bench.failed, r.bench.failure_rate(), r.bench.mean_finished(),
                r.bench.mean_all(), r.ref.finished, r.ref.failed, r.ref.failure_rate(), r.ref.mean_finished(),
                ref_all, ratio_text(r.time_ratio).c_str(), delta_text(r.rate_delta).c_str(), mark, interval);
  return b;
}
}  // namespace

std::string format_comparison(const Comparison& c, const Reference& ref) {
  std::ostringstream os;
  char b[512];
  std::snprintf(b, sizeof b, "bench: %d run(s), %d team-games   reference: %s\n", c.runs, c.team_games, ref.name.c_str());
  os << b;
  if (c.scenarios.size() > 1) {  // pooled games of different scenarios compare nothing in particular: say so
    std::string list;
    for (const auto& [name, n] : c.scenarios) list += (list.empty() ? "" : ", ") + name + " " + std::to_string(n);
    os << "note: the runs are of " << c.scenarios.size() << " scenarios (" << list << "), pooled into one bench column\n";
  }
  os << "\n";
  std::snprintf(b, sizeof b, "%-17s | %5s %5s %5s %7s %7s | %5s %5s %5s %7s %7s | %6s %6s %-6s %s\n", "goal class",
                "fin", "fail", "rate", "t(fin)", "t(all)", "fin", "fail", "rate", "t(fin)", "t(all)", "t-ratio",
                "d-rate", "target", "bench rate 95 %, reference 95 %");
  os << b;
  std::snprintf(b, sizeof b, "%-17s | %-33s | %-33s |\n", "", "bench", ref.name.c_str());
  os << b;
  for (const auto& r : c.rows) os << goal_row(r);
  os << "(* bench class: MOUNT-CAP = PRODUCE-CX, DISCARD = DISCARD-UNKNOWN, WAIT-FOR-MPS = WAIT-FOR-MPS-PROCESS;\n"
        " target: t-ratio of finished goals in 0.75..1.33 and |d-rate| <= 0.12;\n"
        " bench rate 95 %: its 2.5..97.5 % range when the runs are drawn again with replacement;\n"
        " reference 95 %: the Wilson interval of the reference's own rate for its goal count, how sure that rate is)\n";
  const auto [ok, targets] = classes_on_target(c);
  std::snprintf(b, sizeof b, "goal classes on target: %d of %d\n\n", ok, targets);
  os << b;

  os << "action level, the paper's task types (move = move + go-wait, conveyor = wp-get + wp-put)\n";
  for (const auto& a : c.actions) {
    std::snprintf(b, sizeof b, "  %-16s %5d actions, failure rate %.2f (paper: %s), mean %.1f s  %s\n", a.group.c_str(),
                  a.n, a.rate(), a.lo <= 0 ? "well below 0.10" : a.hi >= 1 ? "above 0.35" : "about 0.15",
                  a.n ? a.time / a.n : 0.0, a.ok() ? "ok" : "MISS");
    os << b;
  }
  os << "  of which (the paper gives no rate per skill):";
  for (const auto& a : c.action_skills) {
    std::snprintf(b, sizeof b, " %s %d, %.2f;", a.group.c_str(), a.n, a.rate());
    os << b;
  }
  os << "\n\n" << format_monitoring(c, ref) << format_action_refs(c, ref);
  os << format_game_figures(c, ref);
  return os.str();
}

int load_report_sets(const std::vector<std::string>& dirs, std::vector<Report>& reports, std::vector<std::size_t>& set_end) {
  std::vector<std::vector<std::string>> runs(dirs.size());  // per argument: its run directories
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const std::string& d = dirs[i];
    if (fs::exists(fs::path(d) / "report.json")) {
      runs[i].push_back(d);
      continue;
    }
    const std::vector<fs::path> inside = find_report_dirs(d);  // a batch's runs, at their depth
    if (inside.empty()) {
      std::fprintf(stderr, "rcll-bench: %s: no report.json in it or below it (a run or batch directory?)\n", d.c_str());
      return kExitBadInput;
    }
    for (const auto& p : inside) runs[i].push_back(p.string());
  }
  for (const auto& set : runs) {
    for (const auto& d : set) {
      const fs::path p = fs::path(d) / "report.json";
      std::ifstream in(p);
      json rep = json::parse(in, nullptr, false);
      if (rep.is_discarded() || !rep.is_object()) {
        std::fprintf(stderr, "rcll-bench: %s: not valid JSON\n", p.string().c_str());
        return kExitBadInput;
      }
      try {
        reports.push_back(records_from_json(rep));  // the records it counts, typed (one outcome spelling)
      } catch (const SchemaError& e) {
        std::fprintf(stderr, "rcll-bench: %s: %s\n", p.string().c_str(), e.what());
        return kExitBadInput;
      }
    }
    set_end.push_back(reports.size());
  }
  return kExitOk;
}

int report_against(const std::vector<std::string>& dirs, const std::string& against, bool causes,
                   const std::string& json_out) {
  Reference ref;
  try {
    ref = against == "paper" ? paper_reference() : load_reference(against);
  } catch (const domain::InputError& e) {
    std::fprintf(stderr, "rcll-bench: %s\n", e.what());
    return kExitBadInput;
  }
  std::vector<Report> reports;
  std::vector<std::size_t> set_end;  // reports[set_end[i-1], set_end[i]) came from dirs[i]
  if (int rc = load_report_sets(dirs, reports, set_end); rc != kExitOk) return rc;
  const Comparison pooled = compare(reports, ref);
  std::fputs(format_comparison(pooled, ref).c_str(), stdout);
  std::vector<SetColumn> sets;
  if (dirs.size() > 1) {  // several sets: each on its own too
    std::size_t from = 0;
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      const std::vector<Report> part(reports.begin() + static_cast<std::ptrdiff_t>(from),
                                     reports.begin() + static_cast<std::ptrdiff_t>(set_end[i]));
      sets.push_back({dirs[i], compare(part, ref)});
      from = set_end[i];
    }
    std::fputs(("\n" + format_per_set(sets, ref)).c_str(), stdout);
  }
  if (causes) {
    const int runs = static_cast<int>(reports.size());
    std::fputs(("\n" + format_failure_causes(failure_causes(reports, &ref), runs, &ref) +
                format_reset_causes(reset_causes(reports), runs, &ref))
                   .c_str(),
               stdout);
  }
  std::fflush(stdout);  // the tables stand before a --json error
  return write_json_file(json_out, against_json(pooled, sets, ref), "rcll-bench report") ? kExitOk : kExitBadInput;
}

}  // namespace rcll::bench
