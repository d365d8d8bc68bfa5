// report --causes (bench/failure_causes.h): a failed goal's reason as a cause, the causes of each
// class pooled over runs, and their text; on constructed goals and on the fixed recorded report.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "bench/failure_causes.h"

namespace rcll::bench {
namespace {

GoalRecord goal(const std::string& cls, bool failed, double seconds, const std::string& reason = "") {
  GoalRecord g;
  g.cls = cls;
  g.robot = "C-R1";
  g.start = 100;
  g.end = 100 + seconds;
  g.outcome = failed ? GoalOutcome::Failed : GoalOutcome::Completed;
  g.reason = reason;
  return g;
}

const ClassCauses& of(const std::vector<ClassCauses>& v, const std::string& cls) {
  for (const auto& c : v)
    if (c.cls == cls) return c;
  throw std::runtime_error("no class " + cls);
}

// Tests that numbers, team prefixes and workpiece names are folded and everything else is kept.
TEST(FailureCauses, NormalizeFoldsNumbersTeamsAndNames) {
  EXPECT_EQ(normalize_cause("move SKILL-FAILED target (-3.52, 4.1) is unreachable (injected)"),
            "move SKILL-FAILED target (N, N) is unreachable (injected)");
  EXPECT_EQ(normalize_cause("MACHINE-BROKEN M-BS"), "MACHINE-BROKEN BS");
  EXPECT_EQ(normalize_cause("MACHINE-BROKEN C-BS"), "MACHINE-BROKEN BS");
  EXPECT_EQ(normalize_cause("wp-get NOT-EXECUTABLE can-hold(R-1) wp-at(WP-C2-2bf0e6,C-RS2,OUTPUT)"),
            "wp-get NOT-EXECUTABLE can-hold(R-N) wp-at(WP,RS2,OUTPUT)");
  EXPECT_EQ(normalize_cause("wp-get-shelf SKILL-FAILED C-CS1 shelf slot 2 is empty"),
            "wp-get-shelf SKILL-FAILED CS1 shelf slot N is empty");
  EXPECT_EQ(normalize_cause("explore-zone SKILL-FAILED move timed out after 90.0 s"),
            "explore-zone SKILL-FAILED move timed out after N s");
  // a waiting point keeps its team letter (it names the point, not a machine of either team)
  EXPECT_EQ(normalize_cause("go-wait WAIT-C-RS2-INPUT#2"), "go-wait WAIT-C-RS2-INPUT#N");
  EXPECT_EQ(normalize_cause("C-XY is no machine, CS1 keeps its digit, 2bf0e6 too"),
            "C-XY is no machine, CS1 keeps its digit, 2bf0e6 too");
  EXPECT_EQ(normalize_cause(""), "(no reason given)");
}

// Tests the pooling: one row per cause over runs and teams, counts, seconds, the order of rows
// and of classes, with and without a reference.
TEST(FailureCauses, PooledOverRunsByCause) {
  Report a, b;
  a.goals = {goal("PRODUCE-C0", false, 80), goal("PRODUCE-C0", true, 60, "MACHINE-BROKEN C-BS"),
             goal("PRODUCE-C0", true, 30, "wp-put SKILL-FAILED conveyor_put failed (injected)"),
             goal("ZZZ", true, 5, "wait"), goal("ZZZ", true, 7, "wait"), goal("ZZZ", true, 9, "wait")};
  b.goals = {goal("PRODUCE-C0", true, 40, "MACHINE-BROKEN M-BS"), goal("PRODUCE-CX", true, 10, "x 1"),
             goal("PRODUCE-CX", false, 70), goal("FILL-CAP", false, 50)};
  GoalRecord rejected = goal("FILL-CAP", true, 3, "resource");
  rejected.outcome = GoalOutcome::Rejected;  // neither finished nor failed: not counted
  b.goals.push_back(rejected);

  const auto plain = failure_causes({a, b});
  ASSERT_EQ(plain.size(), 3u);  // FILL-CAP never failed
  EXPECT_EQ(plain[0].cls, "PRODUCE-C0");  // 3 failed, ahead of ZZZ's 3 by name; then PRODUCE-CX's 1
  EXPECT_EQ(plain[1].cls, "ZZZ");
  EXPECT_EQ(plain[2].cls, "PRODUCE-CX");
  const ClassCauses& c0 = of(plain, "PRODUCE-C0");
  EXPECT_EQ(c0.tally.finished, 1);
  EXPECT_EQ(c0.tally.failed, 3);
  ASSERT_EQ(c0.causes.size(), 2u);
  EXPECT_EQ(c0.causes[0].cause, "MACHINE-BROKEN BS");  // both teams' BS in one row
  EXPECT_EQ(c0.causes[0].goals, 2);
  EXPECT_DOUBLE_EQ(c0.causes[0].seconds, 100);
  EXPECT_EQ(c0.causes[1].goals, 1);
  EXPECT_EQ(of(plain, "ZZZ").causes.size(), 1u);
  EXPECT_EQ(of(plain, "ZZZ").causes[0].goals, 3);

  // with the paper: its order first (PRODUCE-CX is measured as its MOUNT-CAP, before PRODUCE-C0)
  const Reference paper = paper_reference();
  const auto ordered = failure_causes({a, b}, &paper);
  ASSERT_EQ(ordered.size(), 3u);
  EXPECT_EQ(ordered[0].cls, "PRODUCE-CX");
  EXPECT_EQ(ordered[1].cls, "PRODUCE-C0");
  EXPECT_EQ(ordered[2].cls, "ZZZ");  // not the paper's: after its classes
}

// Tests the text: shares of the class's goals, mean times (the reference's beside them), and the
// causes beyond `top` summed in one line.
TEST(FailureCauses, TextFoldsTheRestAndShowsTheReference) {
  Report a;
  a.goals = {goal("PRODUCE-C0", false, 80), goal("PRODUCE-C0", true, 60, "a"), goal("PRODUCE-C0", true, 20, "a"),
             goal("PRODUCE-C0", true, 30, "b"), goal("PRODUCE-C0", true, 10, "c 1"), goal("PRODUCE-C0", true, 50, "d")};
  const Reference paper = paper_reference();
  const std::string t = format_failure_causes(failure_causes({a}, &paper), 1, &paper, 2);
  EXPECT_NE(t.find("why goals failed, 1 run(s) pooled"), std::string::npos) << t;
  // 6 goals, 5 failed; 170 s / 5; the paper's failed PRODUCE-C0s: 1832.41 s / 32
  EXPECT_NE(t.find("PRODUCE-C0: 6 goals, 5 failed (0.83); a failed one took 34.0 s on average (paper: 57.3 s)"),
            std::string::npos) << t;
  EXPECT_NE(t.find("   0.33      2    40.0s  a\n"), std::string::npos) << t;
  // b, c N and d failed one goal each: by name, b is shown and the other two are summed
  EXPECT_NE(t.find("   0.17      1    30.0s  b\n"), std::string::npos) << t;
  EXPECT_EQ(t.find("  d\n"), std::string::npos) << t;
  EXPECT_NE(t.find("   0.33      2    30.0s  (2 more causes)\n"), std::string::npos) << t;
  EXPECT_NE(format_failure_causes({}, 3).find("no goal failed"), std::string::npos);
}

// Tests on the recorded robocup-2019 report that every failed goal lands in exactly one cause:
// per class the causes' goals add up to its failures and their seconds to its failed time. The
// fixture was trimmed of the goals' reasons, so each class has the one cause "(no reason given)".
TEST(FailureCauses, EveryFailedGoalHasOneCause) {
  std::ifstream in(std::string(RCLL_FIXTURES) + "/robocup-2019-seed1.json");
  const Report rep = records_from_json(nlohmann::json::parse(in));
  const auto classes = failure_causes({rep});
  ASSERT_FALSE(classes.empty());
  int failed = 0;
  for (const auto& g : rep.goals) failed += g.outcome == GoalOutcome::Failed;
  int counted = 0;
  for (const auto& c : classes) {
    int n = 0;
    double s = 0;
    for (const auto& r : c.causes) {
      n += r.goals;
      s += r.seconds;
      EXPECT_EQ(r.cause, "(no reason given)");
    }
    EXPECT_EQ(n, c.tally.failed) << c.cls;
    EXPECT_NEAR(s, c.tally.t_failed, 1e-6) << c.cls;
    counted += n;
  }
  EXPECT_EQ(counted, failed);
}

ActionRecord action(const std::string& robot, const std::string& name, double start, RecordParams params) {
  ActionRecord a;
  a.name = name;
  a.robot = robot;
  a.start = start;
  a.end = start + 1;
  a.params = std::move(params);
  return a;
}

// Tests the split of goals that may skip their pick-up: a goal whose robot went to its 'bs'
// (a waiting point of it, a location lock on it) fetched its base; one whose actions in its time
// name only the destination held it; another robot's visit, a visit before the goal and a class
// with no pick-up do not count; the text shows both parts.
TEST(FailureCauses, FetchedOrHeld) {
  Report r;
  auto g = [&](bool failed, double start, double seconds, const std::string& robot) {
    GoalRecord x = goal("PRODUCE-C0", failed, seconds, failed ? "x" : "");
    x.start = start;
    x.end = start + seconds;
    x.robot = robot;
    x.params = RecordParams{{"bs", "C-BS"}, {"mps", "C-CS1"}};
    return x;
  };
  r.goals = {g(true, 100, 60, "C-R1"),    // went to WAIT-C-BS-OUTPUT: fetched
             g(false, 200, 90, "C-R1"),   // location-lock on C-BS: fetched
             g(true, 300, 25, "C-R1"),    // only C-CS1 (and C-R2 at the BS): held
             g(false, 400, 40, "C-R1"),   // only C-CS1 (C-BS visited before the goal): held
             goal("FILL-CAP", true, 5, "y")};
  r.actions = {action("C-R1", "go-wait", 100.5, {{"point", "WAIT-C-BS-OUTPUT"}}),
               action("C-R1", "location-lock", 201, {{"m", "C-BS"}, {"side", "INPUT"}}),
               action("C-R2", "move", 301, {{"m", "C-BS"}, {"side", "OUTPUT"}}),
               action("C-R1", "wp-put", 310, {{"m", "C-CS1"}, {"wp", "WP-1"}}),
               action("C-R1", "lock", 395, {{"name", "C-BS"}}),
               action("C-R1", "go-wait", 401, {{"point", "WAIT-C-CS1-INPUT"}})};
  const auto classes = failure_causes({r});
  const ClassCauses& c0 = of(classes, "PRODUCE-C0");
  EXPECT_EQ(c0.fetched.finished, 1);
  EXPECT_EQ(c0.fetched.failed, 1);
  EXPECT_EQ(c0.held.finished, 1);
  EXPECT_EQ(c0.held.failed, 1);
  EXPECT_DOUBLE_EQ(c0.held.mean_failed(), 25);
  EXPECT_EQ(of(classes, "FILL-CAP").fetched.n() + of(classes, "FILL-CAP").held.n(), 0);
  const std::string text = format_failure_causes(classes, 1);
  EXPECT_NE(text.find("fetched its workpiece (went to its 'bs'): 2 goals, 1 failed (0.50), a failed one 60.0 s, a "
                      "finished one 90.0 s"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("held it already (skipped the pick-up): 2 goals, 1 failed (0.50), a failed one 25.0 s"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("FILL-CAP: 1 goals, 1 failed (1.00); a failed one took 5.0 s on average\n  fetched"),
            std::string::npos)
      << text;
  EXPECT_EQ(pickup_param("MOUNT-NEXT-RING"), "prev-rs");
  EXPECT_EQ(pickup_param("DELIVER"), "mps");
  EXPECT_EQ(pickup_param("FILL-RS"), "");
}

// Tests what a machine reset is put down to: the team's failed goal on that machine that ended
// last within the look-back (its robot or another of the team), not the other team's, not one that
// ended too early or after the reset began, not one on another machine; a reset with none is
// counted as such; rejected resets are not counted; the text gives the count and the paper's.
TEST(FailureCauses, ResetsPutDownToTheFailedGoalBefore) {
  auto g = [](const std::string& cls, const std::string& robot, double end, bool failed, const std::string& reason,
              RecordParams params) {
    GoalRecord x = goal(cls, failed, 10, reason);
    x.robot = robot;
    x.start = end - 10;
    x.end = end;
    x.params = std::move(params);
    return x;
  };
  auto reset = [&](const std::string& robot, double start, const std::string& m) {
    GoalRecord x = g("RESET-MPS", robot, start + 2, false, "", {{"m", m}});
    x.start = start;
    return x;
  };
  Report r;
  r.goals = {
      g("GET-BASE-TO-FILL-RS", "C-R1", 99.2, true, "bs-dispense MACHINE-STUCK PROCESSING", {{"bs", "C-BS"}}),
      g("PRODUCE-C0", "C-R2", 97.0, true, "MACHINE-BROKEN C-BS", {{"bs", "C-BS"}}),  // earlier: not it
      g("PRODUCE-C0", "M-R1", 99.5, true, "bs-dispense MACHINE-STUCK PROCESSING", {{"bs", "M-BS"}}),  // other team
      reset("C-R1", 100.0, "C-BS"),
      // another robot of the team failed on C-CS1 (named in the reason only); C-R3's own failure
      // was on C-RS1 and the one on C-CS1 after the reset began does not count
      g("CLEAR-MPS", "C-R2", 198.0, true, "wp-get SKILL-FAILED no workpiece at C-CS1 OUTPUT", {}),
      g("FILL-RS", "C-R3", 199.0, true, "x", {{"mps", "C-RS1"}}),
      g("CLEAR-MPS", "C-R1", 201.0, true, "wp-get SKILL-FAILED no workpiece at C-CS1 OUTPUT", {}),
      reset("C-R3", 200.0, "C-CS1"),
      // the only failure on C-CS2 ended more than the look-back before
      g("CLEAR-MPS", "C-R1", 300.0 - kResetLookbackS - 0.5, true, "y", {{"mps", "C-CS2"}}),
      reset("C-R1", 300.0, "C-CS2"),
      reset("M-R1", 100.0, "M-BS"),
  };
  GoalRecord rejected = reset("C-R2", 400.0, "C-BS");
  rejected.outcome = GoalOutcome::Rejected;
  r.goals.push_back(rejected);

  const ResetCauses rc = reset_causes({r});
  EXPECT_EQ(rc.resets, 4);
  std::map<std::string, int> by;
  for (const auto& row : rc.after) by[row.cause] = row.goals;
  ASSERT_EQ(by.size(), 4u);
  EXPECT_EQ(by["GET-BASE-TO-FILL-RS: bs-dispense MACHINE-STUCK PROCESSING"], 1);  // not C-R2's earlier one
  EXPECT_EQ(by["PRODUCE-C0: bs-dispense MACHINE-STUCK PROCESSING"], 1);           // M-R1's, for M-BS
  EXPECT_EQ(by["CLEAR-MPS: wp-get SKILL-FAILED no workpiece at CS1 OUTPUT"], 1);  // C-R2's, for C-R3's reset
  EXPECT_EQ(by[kNoResetCause], 1);                                                // C-CS2's
  EXPECT_DOUBLE_EQ(rc.after[0].seconds, 2.0);
  EXPECT_EQ(rc.team_games, 2);  // cyan and magenta ran goals
  EXPECT_EQ(reset_causes({r, Report{}}).resets, 4);
  EXPECT_EQ(reset_causes({r, Report{}}).team_games, 2);  // a run without goals adds no team-game

  // two teams' resets after the same cause fold into one row, the most frequent first
  Report twice = r;
  twice.goals.push_back(g("PRODUCE-C0", "C-R2", 499.0, true, "bs-dispense MACHINE-STUCK PROCESSING", {{"bs", "C-BS"}}));
  twice.goals.push_back(reset("C-R2", 500.0, "C-BS"));
  const ResetCauses rc2 = reset_causes({twice});
  ASSERT_FALSE(rc2.after.empty());
  EXPECT_EQ(rc2.after[0].cause, "PRODUCE-C0: bs-dispense MACHINE-STUCK PROCESSING");
  EXPECT_EQ(rc2.after[0].goals, 2);

  const Reference paper = paper_reference();
  const std::string t = format_reset_causes(rc2, 2, &paper, 2);
  EXPECT_NE(t.find("machine resets (RESET-MPS): 5 in 2 run(s) of 2 team-games, 2.5 per team-game (paper: 66 RESET-MPS goals in all)"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("   0.40       2  PRODUCE-C0: bs-dispense MACHINE-STUCK PROCESSING\n"), std::string::npos) << t;
  EXPECT_NE(t.find("   0.40       2  (2 more causes)\n"), std::string::npos) << t;
  EXPECT_EQ(format_reset_causes(ResetCauses{}, 1), "");
}

}  // namespace
}  // namespace rcll::bench
