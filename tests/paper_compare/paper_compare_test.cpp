// report --against paper on a fixed recorded report: fixtures/robocup-2019-seed1.json is the
// report.json of a robocup-2019 game (seed 1, benchmark_001 setup, an earlier calibration round),
// trimmed to the goals, deliveries, skill actions and scores the comparison reads. The expected
// numbers were counted from the file independently, with a short python script, when it was made.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "bench/failure_causes.h"
#include "bench/paper_compare.h"
#include "domain/error.h"
#include "tests/common/refusal.h"
#include "tests/common/scratch.h"

namespace rcll::bench {
namespace {

Report fixture() {
  std::ifstream in(std::string(RCLL_FIXTURES) + "/robocup-2019-seed1.json");
  return records_from_json(nlohmann::json::parse(in));
}

const Comparison::Row& row(const Comparison& c, const std::string& cls) {
  for (const auto& r : c.rows)
    if (r.cls == cls) return r;
  throw std::runtime_error("no row " + cls);
}

// Tests that the paper's Figure 6 is reproduced as printed (counts, rates, mean times).
TEST(PaperCompare, PaperReferenceIsFigure6) {
  Reference p = paper_reference();
  EXPECT_EQ(p.order.size(), 13u);
  EXPECT_EQ(p.goals.at("FILL-CAP").finished, 108);
  EXPECT_NEAR(p.goals.at("FILL-CAP").failure_rate(), 0.51, 0.005);
  EXPECT_NEAR(p.goals.at("MOUNT-FIRST-RING").failure_rate(), 0.69, 0.005);
  EXPECT_NEAR(p.goals.at("GO-WAIT").failure_rate(), 0.89, 0.005);
  EXPECT_NEAR(p.goals.at("DISCARD").mean_all(), 9.26, 0.01);  // sums / count (Figure 6 prints avg 11.83)
  EXPECT_NEAR(p.goals.at("DELIVER").mean_finished(), 79.21, 0.01);
  EXPECT_EQ(p.targets.size(), 9u);
  EXPECT_EQ(bench_class("MOUNT-CAP"), "PRODUCE-CX");
  EXPECT_EQ(bench_class("DISCARD"), "DISCARD-UNKNOWN");
  EXPECT_EQ(bench_class("FILL-CAP"), "FILL-CAP");
}

// Tests the goal-class rows, the game figures and the action groups of one recorded run.
TEST(PaperCompare, OneRecordedRun) {
  Reference p = paper_reference();
  Comparison c = compare({fixture()}, p);
  EXPECT_EQ(c.runs, 1);
  EXPECT_EQ(c.team_games, 2);
  const auto& fc = row(c, "FILL-CAP");
  EXPECT_EQ(fc.bench.finished, 9);
  EXPECT_EQ(fc.bench.failed, 7);
  EXPECT_NEAR(fc.bench.mean_finished(), 568.4 / 9, 1e-6);
  EXPECT_NEAR(fc.rate_delta, 7.0 / 16 - 113.0 / 221, 1e-9);
  EXPECT_NEAR(fc.time_ratio, (568.4 / 9) / (7152.17 / 108), 1e-6);
  EXPECT_TRUE(fc.target);
  EXPECT_TRUE(fc.ok);  // ratio 0.95, delta -0.07
  const auto& cap = row(c, "MOUNT-CAP");  // measured on PRODUCE-CX
  EXPECT_EQ(cap.bench.finished, 1);
  EXPECT_EQ(cap.bench.failed, 2);
  EXPECT_FALSE(cap.ok);  // failure rate 0.67 vs 0.41
  const auto& dis = row(c, "DISCARD");
  EXPECT_EQ(dis.bench.finished, 8);
  EXPECT_EQ(dis.bench.failed, 1);
  EXPECT_FALSE(row(c, "WAIT").target);
  EXPECT_EQ(row(c, "PRODUCE-C0").bench.finished, 6);
  EXPECT_EQ(row(c, "PRODUCE-C0").bench.failed, 0);
  // game figures: cyan 127, magenta 175
  ASSERT_EQ(c.scores.size(), 2u);
  EXPECT_DOUBLE_EQ(c.score_mean, 151);
  EXPECT_DOUBLE_EQ(c.score_median, 151);
  EXPECT_NEAR(c.score_reldev, 33.941125 / 151, 1e-6);
  EXPECT_EQ(c.deliveries["C0"], 5);
  EXPECT_EQ(c.deliveries["C1"], 1);
  ASSERT_EQ(c.c0_times.size(), 5u);
  EXPECT_NEAR(c.c0_in_range, 0.2, 1e-9);  // only 226.8 s of 241.2, 226.8, 277.2, 241.6, 243.8
  EXPECT_EQ(c.actions[0].group, "move");
  EXPECT_EQ(c.actions[0].n, 272);
  EXPECT_EQ(c.actions[0].failed, 8);
  // the paper's three task types judge pooled skills: conveyor+discard, shelf+slide
  ASSERT_EQ(c.actions.size(), 3u);
  ASSERT_EQ(c.action_skills.size(), 4u);
  EXPECT_EQ(c.actions[1].group, "conveyor+discard");
  EXPECT_EQ(c.actions[1].n, c.action_skills[0].n + c.action_skills[1].n);
  EXPECT_EQ(c.actions[1].failed, c.action_skills[0].failed + c.action_skills[1].failed);
  EXPECT_EQ(c.actions[2].group, "shelf+slide");
  EXPECT_EQ(c.actions[2].n, c.action_skills[2].n + c.action_skills[3].n);
  EXPECT_GT(c.action_skills[0].n, 0);
  std::string text = format_comparison(c, p);
  EXPECT_NE(text.find("MOUNT-CAP*"), std::string::npos);
  EXPECT_NE(text.find("score mean            151.0        123.0"), std::string::npos) << text;
  EXPECT_NE(text.find("goal classes on target:"), std::string::npos);
  // score 151 within 30 of 123; relative deviation 22 % and 20 % of the C0s in range miss
  const auto [ok, targets] = classes_on_target(c);
  EXPECT_NE(text.find("targets met: " + std::to_string(ok + 1) + " of " + std::to_string(targets + 3) + " (goal classes " +
                      std::to_string(ok) + " of " + std::to_string(targets) + ", game figures 1 of 3)"),
            std::string::npos)
      << text;
  // the paper's own uncertainty beside each class: MOUNT-CAP 12 failed of 29 -> Wilson 0.26..0.59
  const std::size_t mc = text.find("MOUNT-CAP*");
  ASSERT_NE(mc, std::string::npos);
  const std::string mc_row = text.substr(mc, text.find('\n', mc) - mc);
  EXPECT_NE(mc_row.find("0.26..0.59"), std::string::npos) << mc_row;
}

// Tests the bootstrap interval of a pooled failure rate: none for one run, a point for identical
// runs, inside the per-run extremes and around the pooled rate for unlike runs, the same twice.
TEST(PaperCompare, RateIntervalOverGames) {
  GoalTally low, high, empty;
  low.finished = 8, low.failed = 2;    // 0.2
  high.finished = 2, high.failed = 8;  // 0.8
  EXPECT_EQ(rate_interval({low}), std::make_pair(-1.0, -1.0));
  EXPECT_EQ(rate_interval({empty, empty}), std::make_pair(-1.0, -1.0));
  const auto same = rate_interval({low, low, low});
  EXPECT_DOUBLE_EQ(same.first, 0.2);
  EXPECT_DOUBLE_EQ(same.second, 0.2);
  std::vector<GoalTally> mixed;
  for (int i = 0; i < 10; ++i) mixed.push_back(i % 2 ? high : low);
  const auto [lo, hi] = rate_interval(mixed);
  EXPECT_GE(lo, 0.2);
  EXPECT_LE(hi, 0.8);
  EXPECT_LT(lo, 0.45);  // the pooled rate 0.5 inside, with room: 10 runs of 0.2 and 0.8 spread wide
  EXPECT_GT(hi, 0.55);
  EXPECT_EQ(rate_interval(mixed), std::make_pair(lo, hi));
  // one run's goals do not make an interval; two runs do
  const Reference p = paper_reference();
  const Comparison one_run = compare({fixture()}, p);
  EXPECT_LT(row(one_run, "FILL-CAP").rate_lo, 0);
  const Comparison two_runs = compare({fixture(), fixture()}, p);
  const auto& two = row(two_runs, "FILL-CAP");
  EXPECT_DOUBLE_EQ(two.rate_lo, two.bench.failure_rate());
  EXPECT_DOUBLE_EQ(two.rate_hi, two.bench.failure_rate());
  // the score mean's interval: none for one run, the mean itself for identical runs
  EXPECT_LT(one_run.score_lo, 0);
  EXPECT_DOUBLE_EQ(two_runs.score_lo, 151);
  EXPECT_DOUBLE_EQ(two_runs.score_hi, 151);
  EXPECT_NE(format_comparison(two_runs, p).find("95 % over games 151.0..151.0"), std::string::npos);
}

// Tests that many runs pool their goals and count one team-game per team and run.
// Tests the Wilson interval against hand-computed values: 12 of 29 (the paper's MOUNT-CAP),
// 0 of 10 (lower bound 0, not negative), 10 of 10 (upper bound 1), and no goals.
TEST(PaperCompare, WilsonIntervalOfReferenceRates) {
  auto [lo, hi] = wilson_interval(12, 17);
  EXPECT_NEAR(lo, 0.2550, 0.001);
  EXPECT_NEAR(hi, 0.5926, 0.001);
  std::tie(lo, hi) = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 0.2775, 0.001);
  std::tie(lo, hi) = wilson_interval(10, 0);
  EXPECT_NEAR(lo, 0.7225, 0.001);
  EXPECT_DOUBLE_EQ(hi, 1.0);
  EXPECT_EQ(wilson_interval(0, 0), std::make_pair(-1.0, -1.0));
}

TEST(PaperCompare, ManyRunsPool) {
  Comparison one = compare({fixture()}, paper_reference());
  Comparison two = compare({fixture(), fixture()}, paper_reference());
  EXPECT_EQ(two.runs, 2);
  EXPECT_EQ(two.team_games, 4);
  EXPECT_EQ(row(two, "FILL-CAP").bench.finished, 18);
  EXPECT_NEAR(row(two, "FILL-CAP").bench.mean_finished(), row(one, "FILL-CAP").bench.mean_finished(), 1e-9);
  EXPECT_EQ(two.deliveries["C0"], 10);
  EXPECT_DOUBLE_EQ(two.score_mean, 151);
}

// Tests that a team's own numbers in the reference format load back as written, and that a
// bad file names file, line and key.
TEST(PaperCompare, ReferenceFileRoundTripAndErrors) {
  const auto dir = rcll_test::scratch_root();
  const std::string f = (dir / "rcll-paper-ref-test.yaml").string();
  std::ofstream(f) << reference_yaml(paper_reference());
  Reference r = load_reference(f);
  EXPECT_EQ(r.order, paper_reference().order);
  EXPECT_EQ(r.goals.at("FILL-RS").failed, 88);
  EXPECT_NEAR(r.goals.at("FILL-RS").t_finished, 8576.59, 1e-9);
  EXPECT_EQ(r.score_median, std::optional<double>(135));
  ASSERT_TRUE(r.c0_range);
  EXPECT_DOUBLE_EQ(r.c0_range->second, 240);
  EXPECT_EQ(r.targets.size(), 9u);
  const std::string bad = (dir / "rcll-paper-ref-bad.yaml").string();
  auto refusal = [&bad](const std::string& text) {  // "" when it loaded
    std::ofstream(bad) << text;
    return rcll_test::refusal_of([&] { load_reference(bad); });
  };
  std::string m = refusal("goals:\n  FILL-CAP: {finished: -3, time_finished: 10}\n");
  EXPECT_NE(m.find("rcll-paper-ref-bad.yaml:2:"), std::string::npos) << "a negative count: " << m;
  EXPECT_NE(m.find("goals.FILL-CAP.finished"), std::string::npos) << m;
  // a class the bench has none of (a typo here) was taken and compared with nothing
  m = refusal("goals:\n  FILL-CAP: {finished: 3, time_finished: 10}\n  PRODUCE-CO: {finished: 1, time_finished: 9}\n");
  EXPECT_NE(m.find("rcll-paper-ref-bad.yaml:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("key 'goals.PRODUCE-CO': no goal class of the bench is called that"), std::string::npos) << m;
  EXPECT_NE(m.find("PRODUCE-C0"), std::string::npos) << "names the known classes: " << m;
  // nothing to compare: no class at all, a class without goals; a deviation written in per cent
  m = refusal("goals: {}\n");
  EXPECT_NE(m.find("key 'goals': expected at least one goal class"), std::string::npos) << m;
  m = refusal("goals:\n  FILL-CAP: {finished: 3, time_finished: 10}\n  DELIVER: {finished: 0, failed: 0, time_finished: 0}\n");
  EXPECT_NE(m.find("rcll-paper-ref-bad.yaml:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("key 'goals.DELIVER': a class without finished or failed goals"), std::string::npos) << m;
  m = refusal("goals:\n  FILL-CAP: {finished: 3, time_finished: 10}\ngame:\n  score_reldev: 43\n");
  EXPECT_NE(m.find("rcll-paper-ref-bad.yaml:4:"), std::string::npos) << m;
  EXPECT_NE(m.find("key 'game.score_reldev': expected a fraction in 0..3 (0.43 for 43 %)"), std::string::npos) << m;
  std::ofstream(bad) << "goals:\n  MOUNT-CAP: {finished: 3, time_finished: 10}\n  DISCARD: {finished: 1, time_finished: 9}\n";
  EXPECT_EQ(load_reference(bad).goals.size(), 2u) << "the paper's names of bench classes are taken";
  EXPECT_EQ(load_reference(bad).targets, (std::vector<std::string>{"MOUNT-CAP", "DISCARD"}));
  // the same classes under the bench's names are the same targets; a class outside the nine is none
  std::ofstream(bad) << "goals:\n  PRODUCE-CX: {finished: 3, time_finished: 10}\n  DISCARD-UNKNOWN: {finished: 1, time_finished: 9}\n"
                        "  GET-BASE-TO-FILL-RS: {finished: 2, time_finished: 90}\n";
  EXPECT_EQ(load_reference(bad).targets, (std::vector<std::string>{"PRODUCE-CX", "DISCARD-UNKNOWN"}));
  m = refusal("goals:\n  MOUNT-CAP: {finished: 3, time_finished: 10}\n  PRODUCE-CX: {finished: 3, time_finished: 10}\n");
  EXPECT_NE(m.find("rcll-paper-ref-bad.yaml:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("key 'goals.PRODUCE-CX': the same goal class as 'MOUNT-CAP'"), std::string::npos) << m;
  std::remove(f.c_str());
  std::remove(bad.c_str());
}

// Tests a team's own action numbers (`actions:`): each compared with the bench's successful and
// failed actions of that name (counted from the fixture independently: wp-get 35 / 1 in 711.0 s,
// move 81 / 8 in 450.6 s), written back by reference_yaml, an unknown action refused with the
// list of the bench's, and no action table against the paper (it has no numbers per action).
TEST(PaperCompare, ReferenceActionsFromATeamsLogs) {
  const auto dir = rcll_test::scratch_root();
  const std::string f = (dir / "rcll-ref-actions.yaml").string();
  std::ofstream(f) << "goals:\n  FILL-CAP: {finished: 10, failed: 10, time_finished: 600, time_failed: 300}\n"
                      "actions:\n  wp-get: {finished: 40, failed: 10, time_finished: 800}\n"
                      "  move: {finished: 100, failed: 2, time_finished: 500, time_failed: 9}\n";
  const Reference ref = load_reference(f);
  ASSERT_EQ(ref.action_order, (std::vector<std::string>{"wp-get", "move"}));
  EXPECT_DOUBLE_EQ(ref.actions.at("move").t_failed, 9);
  const Comparison c = compare({fixture()}, ref);
  ASSERT_EQ(c.action_refs.size(), 2u);
  const auto& get = c.action_refs[0];
  EXPECT_EQ(get.bench.finished, 35);
  EXPECT_EQ(get.bench.failed, 1);
  EXPECT_NEAR(get.time_ratio, (711.0 / 35) / 20.0, 1e-9);
  EXPECT_NEAR(get.rate_delta, 1.0 / 36 - 0.2, 1e-9);
  EXPECT_FALSE(get.ok) << "the bench's wp-get fails 0.17 less than the team's";
  const auto& move = c.action_refs[1];
  EXPECT_EQ(move.bench.finished, 81);
  EXPECT_EQ(move.bench.failed, 8);
  EXPECT_NEAR(move.time_ratio, (450.6 / 81) / 5.0, 1e-9);
  EXPECT_TRUE(move.ok);
  const std::string text = format_comparison(c, ref);
  EXPECT_NE(text.find("actions beside " + f), std::string::npos) << text;
  EXPECT_NE(text.find("wp-get            |    35     1  0.03   20.3s |    40    10  0.20   20.0s |   1.02  -0.17  off"),
            std::string::npos) << text;
  // the file format keeps them
  const std::string back = (dir / "rcll-ref-actions-back.yaml").string();
  std::ofstream(back) << reference_yaml(ref);
  EXPECT_EQ(load_reference(back).actions.at("wp-get").failed, 10);
  // the paper has none: no table, and its file has no actions section
  EXPECT_EQ(format_comparison(compare({fixture()}, paper_reference()), paper_reference()).find("actions beside"),
            std::string::npos);
  EXPECT_EQ(reference_yaml(paper_reference()).find("\nactions:"), std::string::npos);
  // an action the bench does not have, and a negative count, are refused with file, line, key
  std::ofstream(f) << "goals:\n  FILL-CAP: {finished: 1, time_finished: 6}\nactions:\n  wp-grab: {finished: 4, time_finished: 40}\n";
  std::string m = rcll_test::refusal_of([&] { load_reference(f); });
  EXPECT_NE(m.find("rcll-ref-actions.yaml:4:"), std::string::npos) << m;
  EXPECT_NE(m.find("key 'actions.wp-grab': no action of the bench is called that"), std::string::npos) << m;
  EXPECT_NE(m.find("wp-get-shelf"), std::string::npos) << "names the bench's actions: " << m;
  std::ofstream(f) << "goals:\n  FILL-CAP: {finished: 1, time_finished: 6}\nactions:\n  move: {finished: 4, failed: -1, time_finished: 40}\n";
  m = rcll_test::refusal_of([&] { load_reference(f); });
  EXPECT_NE(m.find("key 'actions.move.failed': expected a count >= 0"), std::string::npos) << m;
  std::remove(f.c_str());
  std::remove(back.c_str());
}

}  // namespace
}  // namespace rcll::bench

namespace rcll::bench {
namespace {
// The three game-level targets at their edges: score mean within 30 of the reference's (both
// sides), relative deviation 30..60 % inclusive, over half of the C0 productions in range.
TEST(PaperCompare, GameTargetsAtTheirEdges) {
  const Reference p = paper_reference();  // score mean 123
  Comparison c;
  c.score_mean = 93;
  c.score_reldev = 0.30;
  c.c0_in_range = 0.51;
  GameTargets g = game_targets(c, p);
  EXPECT_EQ(g.score, Verdict::Ok);
  EXPECT_EQ(g.reldev, Verdict::Ok);
  EXPECT_EQ(g.c0, Verdict::Ok);
  EXPECT_EQ(g.count(), 3);
  EXPECT_EQ(g.met(), 3);
  c.score_mean = 153;
  c.score_reldev = 0.60;
  EXPECT_EQ(game_targets(c, p).score, Verdict::Ok);
  EXPECT_EQ(game_targets(c, p).reldev, Verdict::Ok);
  c.score_mean = 92.9;
  EXPECT_EQ(game_targets(c, p).score, Verdict::Miss);
  c.score_mean = 153.1;
  EXPECT_EQ(game_targets(c, p).score, Verdict::Miss);
  c.score_reldev = 0.61;
  EXPECT_EQ(game_targets(c, p).reldev, Verdict::Miss);
  c.score_reldev = 0.29;
  EXPECT_EQ(game_targets(c, p).reldev, Verdict::Miss);
  c.c0_in_range = 0.5;  // half is not most
  EXPECT_EQ(game_targets(c, p).c0, Verdict::Miss);
  c.c0_in_range = 0;  // no C0 delivered
  EXPECT_EQ(game_targets(c, p).met(), 0);
}

// Tests a reference class with failed goals but no time_failed: the failed goals have no time
// (they were taken as 0 s: the class's mean time of all goals and the causes' "a failed one took"
// were the finished ones' diluted by zeros): "-" in the table, null in the JSON, nothing in the
// causes, and the file written back has no time_failed either.
TEST(PaperCompare, FailedTimesTheReferenceLeavesOut) {
  const auto dir = rcll_test::scratch_root();
  const std::string f = (dir / "rcll-ref-no-failed-time.yaml").string();
  std::ofstream(f) << "goals:\n  FILL-CAP: {finished: 108, failed: 113, time_finished: 7152.17}\n"
                      "  DELIVER: {finished: 38, time_finished: 3009.83}\n";
  const Reference ref = load_reference(f);
  EXPECT_TRUE(std::isnan(ref.goals.at("FILL-CAP").t_failed));
  EXPECT_EQ(ref.goals.at("DELIVER").t_failed, 0) << "no failed goals: nothing is missing";
  const Comparison c = compare({fixture()}, ref);
  EXPECT_TRUE(row(c, "FILL-CAP").ok) << "the finished goals' time and the rate are all the target needs";
  const std::string t = format_comparison(c, ref);
  EXPECT_NE(t.find("|   108   113  0.51   66.2s       - |"), std::string::npos) << t;
  EXPECT_EQ(t.find("nan"), std::string::npos) << t;
  const nlohmann::json j = comparison_json(c, ref);
  int found = 0;
  for (const auto& cls : j["classes"])
    if (cls["class"] == "FILL-CAP") {
      ++found;
      EXPECT_TRUE(cls["reference"]["time_all_mean_s"].is_null()) << cls.dump();
      EXPECT_TRUE(cls["reference"]["time_failed_total_s"].is_null()) << cls.dump();
    }
  EXPECT_EQ(found, 1) << j["classes"].dump();
  const std::string causes = format_failure_causes(failure_causes({fixture()}, &ref), 1, &ref);
  const auto at = causes.find("\nFILL-CAP: ");
  ASSERT_NE(at, std::string::npos) << causes;
  EXPECT_EQ(causes.substr(at, causes.find('\n', at + 1) - at).find(f), std::string::npos) << "no reference time: " << causes;
  const std::string back = reference_yaml(ref);
  EXPECT_NE(back.find("  FILL-CAP: {finished: 108, failed: 113, time_finished: 7152.17}\n"), std::string::npos) << back;
  std::remove(f.c_str());
}

// Tests a reference made of the bench's own runs: its classes are the runs' (bench names, none
// without a finished or failed goal, no bookkeeping), the runs held against it meet every target
// it sets (t-ratio 1, d-rate 0, the same score), it has no C0 range to judge, and its file loads
// back as written.
TEST(PaperCompare, ReferenceFromRuns) {
  const std::vector<Report> runs{fixture(), fixture()};
  const Reference own = reference_from_runs(runs, "runs: fixture");
  ASSERT_FALSE(own.order.empty());
  EXPECT_NE(std::find(own.order.begin(), own.order.end(), "PRODUCE-CX"), own.order.end()) << "bench names";
  for (const auto& cls : own.order) EXPECT_GT(own.goals.at(cls).n(), 0) << cls;
  EXPECT_EQ(own.goals.at("FILL-CAP").finished, 18) << "the fixture's 9, twice";
  EXPECT_EQ(own.goals.at("FILL-CAP").failed, 14);
  EXPECT_FALSE(own.c0_range);
  ASSERT_TRUE(own.score_mean);
  const Comparison self = compare(runs, own);
  const auto [met, all] = targets_met(self, own);
  EXPECT_EQ(met, all) << format_comparison(self, own);
  EXPECT_EQ(all, static_cast<int>(own.targets.size()) + 2) << "the classes, the score mean and the deviation";
  const auto dir = rcll_test::scratch_root();
  const std::string f = (dir / "rcll-own-ref.yaml").string();
  std::ofstream(f) << reference_yaml(own);
  const Reference back = load_reference(f);
  EXPECT_EQ(back.order, own.order);
  EXPECT_EQ(back.targets, own.targets);
  EXPECT_EQ(back.goals.at("FILL-CAP").failed, 14);
  EXPECT_NEAR(*back.score_reldev, *own.score_reldev, 1e-5);
  EXPECT_EQ(*back.deliveries, *own.deliveries);
  std::remove(f.c_str());
}

// Tests that runs of different scenarios pooled into one comparison are named in a note (one
// scenario: no note).
TEST(PaperCompare, PooledScenariosAreNamed) {
  const Reference p = paper_reference();
  Report other = fixture();
  const std::string own = other.scenario;
  other.scenario = "default";
  EXPECT_EQ(format_comparison(compare({fixture(), fixture()}, p), p).find("note: the runs are of"), std::string::npos);
  const std::string t = format_comparison(compare({fixture(), other, fixture()}, p), p);
  EXPECT_NE(t.find("note: the runs are of 2 scenarios (default 1, " + own + " 2), pooled into one bench column"),
            std::string::npos) << t;
}

// Tests a team's reference that gives some game figures or none: a figure it leaves out is shown
// ("-"), not judged and not among the targets (it was judged against 0: "score mean 0.0 MISS",
// "0 % in 0..0 s MISS", and a deviation of 0 % "ok (30..60 %)"); the deviation's band follows the
// reference's own deviation (the 30..60 % around the paper's 43 %); the file written back
// keeps what was given; a negative score is refused with file, line and key.
TEST(PaperCompare, GameFiguresTheReferenceLeavesOut) {
  const auto dir = rcll_test::scratch_root();
  const std::string f = (dir / "rcll-ref-no-game.yaml").string();
  std::ofstream(f) << "goals:\n  FILL-CAP: {finished: 10, failed: 10, time_finished: 600, time_failed: 300}\n";
  const Reference none = load_reference(f);
  EXPECT_FALSE(none.score_mean || none.score_median || none.score_reldev || none.deliveries || none.c0_range);
  const Comparison c = compare({fixture()}, none);
  EXPECT_GT(c.c0_times.size(), 0u) << "the fixture has C0 productions to show";
  const GameTargets g = game_targets(c, none);
  EXPECT_EQ(g.count(), 0);
  EXPECT_EQ(g.met(), 0);
  const auto [classes_ok, classes] = classes_on_target(c);
  EXPECT_EQ(targets_met(c, none), std::make_pair(classes_ok, classes)) << "only the classes are targets";
  const std::string t = format_comparison(c, none);
  EXPECT_NE(t.find("      -   no target (not in the reference)"), std::string::npos) << t;
  EXPECT_EQ(t.find("MISS (target within 30)"), std::string::npos) << t;
  EXPECT_EQ(t.find("0..0 s"), std::string::npos) << t;
  EXPECT_EQ(t.find("ok (30..60 %)"), std::string::npos) << t;
  char c0[64];
  std::snprintf(c0, sizeof c0, "C0 production       median %.0f s (%zu)   -   no target", c.c0_median, c.c0_times.size());
  EXPECT_NE(t.find(c0), std::string::npos) << t;
  EXPECT_NE(t.find("game figures 0 of 0)"), std::string::npos) << t;
  const nlohmann::json j = comparison_json(c, none);
  EXPECT_TRUE(j["game"]["score_mean"]["ok"].is_null()) << j["game"].dump();
  EXPECT_TRUE(j["game"]["score_mean"]["reference"].is_null());
  EXPECT_TRUE(j["game"]["c0_production"]["reference_range_s"].is_null());
  EXPECT_TRUE(j["game"]["deliveries"]["C0"]["reference"].is_null());
  EXPECT_EQ(j["targets"]["game_figures"], 0);
  EXPECT_EQ(reference_yaml(none).find("game:"), std::string::npos) << reference_yaml(none);
  const std::string per_set = format_per_set({{"a", c}}, none);
  EXPECT_NE(per_set.find("relative deviation not judged"), std::string::npos) << per_set;
  EXPECT_EQ(per_set.find("C0 in "), std::string::npos) << per_set;
  EXPECT_NE(per_set.find("\nC0 median"), std::string::npos) << per_set;
  // a team with a steadier score: 20 %, so its band is 14..28 %, not the paper's 30..60 %
  std::ofstream(f) << "goals:\n  FILL-CAP: {finished: 10, failed: 10, time_finished: 600}\ngame:\n  score_reldev: 0.20\n";
  const Reference steady = load_reference(f);
  Comparison s;
  s.score_reldev = 0.25;
  GameTargets gs = game_targets(s, steady);
  EXPECT_EQ(gs.reldev, Verdict::Ok);
  EXPECT_EQ(gs.score, Verdict::None);
  EXPECT_EQ(gs.count(), 1);
  EXPECT_NEAR(gs.reldev_lo, 0.20 * 30 / 43, 1e-12);
  EXPECT_NEAR(gs.reldev_hi, 0.20 * 60 / 43, 1e-12);
  s.score_reldev = 0.35;
  EXPECT_EQ(game_targets(s, steady).reldev, Verdict::Miss) << "inside the paper's band, outside the team's";
  EXPECT_EQ(game_targets(s, paper_reference()).reldev, Verdict::Ok);
  EXPECT_NE(format_comparison(compare({fixture()}, steady), steady).find("14..28 %)"), std::string::npos);
  std::ofstream back_file(dir / "rcll-ref-back.yaml");
  back_file << reference_yaml(steady);
  back_file.close();
  const Reference back = load_reference((dir / "rcll-ref-back.yaml").string());
  EXPECT_EQ(back.score_reldev, std::optional<double>(0.20));
  EXPECT_FALSE(back.score_mean || back.c0_range || back.deliveries);
  std::ofstream(f) << "goals:\n  FILL-CAP: {finished: 1, time_finished: 60}\ngame:\n  score_mean: -5\n";
  const std::string m = rcll_test::refusal_of([&] { load_reference(f); });
  EXPECT_NE(m.find("rcll-ref-no-game.yaml:4:"), std::string::npos) << m;
  EXPECT_NE(m.find("key 'game.score_mean'"), std::string::npos) << m;
  std::remove(f.c_str());
  std::filesystem::remove(dir / "rcll-ref-back.yaml");
}

// Tests the per-set table of `report --against` with several run_dirs: set 1 is the fixture,
// set 2 the fixture twice with every FILL-CAP failed and no PRODUCE-CX goal. Each column is that set's own comparison
// (FILL-CAP -0.07 on target, then +0.49 a miss), the spread is the difference of the two sets'
// rates (1 - 7/16), a class without goals in a set shows '-' (and no spread: one set has it), and the on-target counts and score
// means are per set.
TEST(PaperCompare, PerSetColumns) {
  std::ifstream in(std::string(RCLL_FIXTURES) + "/robocup-2019-seed1.json");
  nlohmann::json j = nlohmann::json::parse(in);
  nlohmann::json all_failed = j;
  nlohmann::json kept = nlohmann::json::array();
  for (auto g : all_failed["goals"]) {
    if (g["class"] == "PRODUCE-CX") continue;  // set 2 has no MOUNT-CAP goal at all
    if (g["class"] == "FILL-CAP") g["outcome"] = "FAILED";
    kept.push_back(g);
  }
  all_failed["goals"] = kept;
  const Reference p = paper_reference();
  const Comparison one = compare({records_from_json(j)}, p);
  const Comparison two = compare({records_from_json(all_failed), records_from_json(all_failed)}, p);
  const std::string t = format_per_set({{"set-a", one}, {"set-b", two}}, p);
  auto line = [&t](const std::string& head) {
    const auto at = t.find("\n" + head);
    return at == std::string::npos ? std::string() : t.substr(at + 1, t.find('\n', at + 1) - at - 1);
  };
  EXPECT_NE(line("goal class").find("S1"), std::string::npos) << t;
  const std::string fc = line("FILL-CAP");
  EXPECT_NE(fc.find("-0.07 "), std::string::npos) << fc;
  EXPECT_NE(fc.find("+0.49*"), std::string::npos) << fc;
  char spread[16];
  std::snprintf(spread, sizeof spread, "| %5.2f", 1.0 - 7.0 / 16);
  EXPECT_NE(fc.find(spread), std::string::npos) << fc;
  const std::string cap = line("MOUNT-CAP");
  EXPECT_NE(cap.find("      - "), std::string::npos) << "set 2 has none: " << cap;
  EXPECT_EQ(cap.back(), '|') << "no spread over one set: " << cap;
  int ok_one = 0, ok_two = 0, n = 0;
  for (std::size_t k = 0; k < one.rows.size(); ++k)
    if (one.rows[k].target) {
      ++n;
      ok_one += one.rows[k].ok;
      ok_two += two.rows[k].ok;
    }
  EXPECT_LT(ok_two, ok_one);
  const std::string on = line("on target");
  EXPECT_NE(on.find(std::to_string(ok_one) + "/" + std::to_string(n)), std::string::npos) << on;
  EXPECT_NE(on.find(std::to_string(ok_two) + "/" + std::to_string(n)), std::string::npos) << on;
  char score[32];
  std::snprintf(score, sizeof score, "%.1f", one.score_mean);
  EXPECT_NE(line("score mean").find(score), std::string::npos) << t;
  // the game figures per set, a miss marked, and all targets met per set and summed
  const GameTargets g1 = game_targets(one, p), g2 = game_targets(two, p);
  char cell[32];
  std::snprintf(cell, sizeof cell, "%.0f %%%c", 100 * one.score_reldev, g1.reldev == Verdict::Ok ? ' ' : '*');
  EXPECT_NE(line("rel. deviation").find(cell), std::string::npos) << t;
  std::snprintf(cell, sizeof cell, "%.0f %%%c", 100 * two.c0_in_range, g2.c0 == Verdict::Ok ? ' ' : '*');
  EXPECT_NE(line("C0 in 150..240 s").find(cell), std::string::npos) << t;
  const std::string met = line("targets met");
  EXPECT_NE(met.find(std::to_string(ok_one + g1.met()) + "/" + std::to_string(n + 3)), std::string::npos) << met;
  EXPECT_NE(met.find(std::to_string(ok_two + g2.met()) + "/" + std::to_string(n + 3)), std::string::npos) << met;
  EXPECT_NE(met.find("| " + std::to_string(ok_one + ok_two + g1.met() + g2.met()) + " of " + std::to_string(2 * n + 6) +
                     " (game figures " + std::to_string(g1.met() + g2.met()) + " of 6)"),
            std::string::npos)
      << met;
  EXPECT_NE(line("on target").find("| " + std::to_string(ok_one + ok_two) + " of " + std::to_string(2 * n)), std::string::npos)
      << t;
  EXPECT_NE(t.find("S1 = set-a: 1 run(s)"), std::string::npos) << t;
  EXPECT_NE(t.find("S2 = set-b: 2 run(s)"), std::string::npos) << t;
  EXPECT_EQ(format_per_set({}, p), "");
}

// Tests that `report --against --json` carries the numbers the tables print, from the same
// comparison: one recorded run (a class on target, a class measured on its bench name, a class
// without a target, the reference's Wilson interval, no over-games interval for one run, the game
// figures and their verdicts, the targets met), a run without goals (time ratios without data are
// null, not 0), and two sets (each set's own comparison, the targets met summed).
TEST(PaperCompare, JsonCarriesTheTablesNumbers) {
  const Reference p = paper_reference();
  const Comparison c = compare({fixture()}, p);
  const nlohmann::json j = comparison_json(c, p);
  EXPECT_EQ(j["runs"], 1);
  EXPECT_EQ(j["team_games"], 2);
  auto cls = [](const nlohmann::json& cmp, const std::string& name) {
    for (const auto& x : cmp["classes"])
      if (x["class"] == name) return x;
    throw std::runtime_error("no class " + name);
  };
  ASSERT_EQ(j["classes"].size(), c.rows.size());
  const auto fc = cls(j, "FILL-CAP");
  const auto& fr = row(c, "FILL-CAP");
  EXPECT_EQ(fc["bench"]["finished"], 9);
  EXPECT_EQ(fc["bench"]["failed"], 7);
  EXPECT_NEAR(fc["bench"]["time_finished_mean_s"].get<double>(), 568.4 / 9, 1e-6);
  EXPECT_EQ(fc["reference"]["finished"], 108);
  EXPECT_NEAR(fc["time_ratio"].get<double>(), fr.time_ratio, 1e-12);
  EXPECT_NEAR(fc["rate_delta"].get<double>(), 7.0 / 16 - 113.0 / 221, 1e-9);
  EXPECT_EQ(fc["target"], true);
  EXPECT_EQ(fc["ok"], true);
  EXPECT_TRUE(fc["bench"]["failure_rate_95"].is_null()) << "one run: no interval over games";
  const auto [lo, hi] = wilson_interval(113, 108);
  EXPECT_NEAR(fc["reference"]["failure_rate_95"][0].get<double>(), lo, 1e-12);
  EXPECT_NEAR(fc["reference"]["failure_rate_95"][1].get<double>(), hi, 1e-12);
  EXPECT_EQ(cls(j, "MOUNT-CAP")["bench_class"], "PRODUCE-CX");
  EXPECT_EQ(cls(j, "MOUNT-CAP")["bench"]["finished"], row(c, "MOUNT-CAP").bench.finished);
  EXPECT_EQ(cls(j, "WAIT")["target"], false);
  EXPECT_FALSE(cls(j, "WAIT").contains("ok")) << "a class without a target has no verdict";
  const auto [met, all] = targets_met(c, p);
  const auto [ok, n] = classes_on_target(c);
  EXPECT_EQ(j["targets"]["met"], met);
  EXPECT_EQ(j["targets"]["of"], all);
  EXPECT_EQ(j["targets"]["classes_on_target"], ok);
  EXPECT_EQ(j["targets"]["classes"], n);
  const GameTargets g = game_targets(c, p);
  EXPECT_NEAR(j["game"]["score_mean"]["bench"].get<double>(), c.score_mean, 1e-12);
  EXPECT_EQ(j["game"]["score_mean"]["reference"], 123.0);
  ASSERT_EQ(g.count(), 3) << "the paper gives every game figure";
  EXPECT_EQ(j["game"]["score_mean"]["ok"], g.score == Verdict::Ok);
  EXPECT_EQ(j["game"]["relative_deviation"]["ok"], g.reldev == Verdict::Ok);
  EXPECT_EQ(j["game"]["relative_deviation"]["target_range"], nlohmann::json::array({0.30, 0.60}));
  EXPECT_EQ(j["game"]["c0_production"]["ok"], g.c0 == Verdict::Ok);
  EXPECT_EQ(j["game"]["c0_production"]["productions"], c.c0_times.size());
  EXPECT_EQ(j["game"]["deliveries"]["C0"]["reference"], 33);
  EXPECT_EQ(j["game"]["deliveries"]["C0"]["bench"], c.deliveries.count("C0") ? c.deliveries.at("C0") : 0);
  ASSERT_EQ(j["task_types"].size(), 3u);
  EXPECT_EQ(j["task_types"][0]["group"], "move");
  EXPECT_EQ(j["task_types"][0]["actions"], c.actions[0].n);
  EXPECT_EQ(j["task_types"][0]["ok"], c.actions[0].ok());
  EXPECT_FALSE(j["skills"][0].contains("ok")) << "the skills are for reading, not judged";
  EXPECT_FALSE(j.contains("reference_actions")) << "the paper has no actions of its own";

  const nlohmann::json none = comparison_json(compare({}, p), p);
  EXPECT_TRUE(cls(none, "FILL-CAP")["time_ratio"].is_null());
  EXPECT_NEAR(cls(none, "FILL-CAP")["rate_delta"].get<double>(), -113.0 / 221, 1e-9);
  EXPECT_EQ(cls(none, "FILL-CAP")["ok"], false);

  const Comparison two = compare({fixture(), fixture()}, p);
  const nlohmann::json a = against_json(two, {{"set-a", c}, {"set-b", c}}, p);
  EXPECT_EQ(a["reference"], "paper");
  EXPECT_EQ(a["pooled"]["runs"], 2);
  ASSERT_EQ(a["sets"].size(), 2u);
  EXPECT_EQ(a["sets"][1]["name"], "set-b");
  EXPECT_EQ(a["sets"][1]["runs"], 1);
  EXPECT_EQ(a["sets_targets"]["met"], 2 * met);
  EXPECT_EQ(a["sets_targets"]["of"], 2 * all);
  EXPECT_FALSE(against_json(c, {}, p).contains("sets"));
}

// Tests that a d-rate or t-ratio just outside its target is printed with the decimals that show
// it (-0.124, not -0.12 beside a MISS), the rest with two, in the table as in the helpers: the
// fixture's FILL-CAP (7 of 16 failed, 63.2 s) against a reference failing 0.5615 of its goals.
TEST(PaperCompare, EdgeValuesPrintOnTheirSide) {
  EXPECT_EQ(delta_text(-0.124), "-0.124");
  EXPECT_EQ(delta_text(0.1204), "+0.1204");
  EXPECT_EQ(delta_text(-0.12), "-0.12");
  EXPECT_EQ(delta_text(0.05), "+0.05");
  EXPECT_EQ(ratio_text(1.334), "1.334");
  EXPECT_EQ(ratio_text(0.7499), "0.7499");
  EXPECT_EQ(ratio_text(1.0), "1.00");
  EXPECT_EQ(ratio_text(0), "0.00");
  const auto dir = rcll_test::scratch_root();
  const std::string f = (dir / "rcll-edge-ref.yaml").string();
  std::ofstream(f) << "goals:\n  FILL-CAP: {finished: 4385, failed: 5615, time_finished: " << 4385 * (568.4 / 9) << "}\n";
  const Reference ref = load_reference(f);
  const Comparison c = compare({fixture()}, ref);
  EXPECT_FALSE(row(c, "FILL-CAP").ok);
  const std::string t = format_comparison(c, ref);
  EXPECT_NE(t.find("  1.00 -0.124  MISS"), std::string::npos) << t;
  EXPECT_NE(format_per_set({{"a", c}}, ref).find("-0.124*"), std::string::npos) << format_per_set({{"a", c}}, ref);
  std::remove(f.c_str());
}
}  // namespace
}  // namespace rcll::bench
