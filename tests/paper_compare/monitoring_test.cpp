// report --against's execution-monitoring block (bench/monitoring.cpp) on a hand-made game whose
// every record is here: which goals count as plans with a retry, which aborted actions count as
// stuck and which of those as machine steps, the per-goal rates, and the reference file's
// optional `monitoring:` (round trip, refusals, a reference without it).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "bench/paper_compare.h"
#include "tests/common/refusal.h"
#include "tests/common/scratch.h"

namespace rcll::bench {
namespace {

GoalRecord goal(const std::string& cls, const std::string& robot, double start, double end, GoalOutcome o) {
  GoalRecord g;
  g.cls = cls;
  g.robot = robot;
  g.start = start;
  g.end = end;
  g.outcome = o;
  return g;
}

ActionRecord action(const std::string& name, const std::string& robot, double start, double end, const std::string& failed = "") {
  ActionRecord a;
  a.name = name;
  a.robot = robot;
  a.start = start;
  a.end = end;
  a.outcome = failed.empty() ? ActionOutcome::Final : ActionOutcome::Failed;
  a.reason = failed;
  return a;
}

FaultRecord fault(const std::string& kind, const std::string& robot, double t) {
  FaultRecord f;
  f.kind = kind;
  f.effect = "retry";
  f.t = t;
  f.extra["robot"] = robot;
  return f;
}

// Four plans with a wp-get: C-R1's grasp failed once (a conveyor_get fault while it ran) and
// then worked, its goal finished; C-R2's wp-get failed its skill in the end (three tries), the
// goal failed; C-R3's wp-get saw no grasp fault of its own (one of another robot, one of a put);
// M-R1's grasp failed and the retry waited for a machine state that never came (stuck). M-R2's
// retried wp-get lies in a rejected goal, and C-R1's in a PROCESS-MPS its agent ran beside its
// plan too (not a plan of the robot's: not counted twice). Stuck besides: a jammed bs-dispense and a ring mount
// that timed out (machine steps); not stuck: a skill that ran too long, broken machines.
Report game() {
  Report r;
  r.goals = {goal("PRODUCE-C0", "C-R1", 100, 150, GoalOutcome::Completed),
             goal("DELIVER", "C-R2", 100, 150, GoalOutcome::Failed),
             goal("FILL-CAP", "C-R3", 100, 150, GoalOutcome::Completed),
             goal("CLEAR-MPS", "M-R1", 200, 260, GoalOutcome::Failed),
             goal("MOUNT-FIRST-RING", "M-R2", 300, 300, GoalOutcome::Rejected),
             goal("WAIT", "M-R3", 100, 105, GoalOutcome::Completed),
             goal("PROCESS-MPS", "C-R1", 105, 125, GoalOutcome::Completed)};  // beside C-R1's plan
  r.actions = {action("wp-get", "C-R1", 110, 120),
               action("wp-get", "C-R2", 110, 130, "SKILL-FAILED no workpiece at C-CS1 OUTPUT"),
               action("wp-get", "C-R3", 110, 120),
               action("wp-get", "M-R1", 201, 240, "NOT-EXECUTABLE mps-state(M-CS1,READY-AT-OUTPUT)"),
               action("wp-get", "M-R2", 290, 310),
               action("bs-dispense", "C-R1", 101, 108, "MACHINE-STUCK PROCESSING"),
               action("rs-mount-ring", "M-R3", 400, 460, "TIMEOUT"),
               action("wp-put", "C-R3", 121, 149, "SKILL-TIMEOUT"),
               action("prepare-bs", "M-R1", 250, 251, "MACHINE-BROKEN"),
               action("cs-mount-cap", "M-R1", 252, 253, "MACHINE-BROKEN")};
  r.faults = {fault("conveyor_get", "C-R1", 112), fault("conveyor_get", "C-R1", 145),  // the second outside its wp-get
              fault("conveyor_put", "C-R3", 115), fault("conveyor_get", "C-R2", 115), fault("conveyor_get", "M-R1", 205),
              fault("conveyor_get", "M-R2", 295), fault("shelf_get", "C-R3", 116)};
  return r;
}

// Tests the counts, the shares and the block beside the paper's 134 / 22 % and 422 / 83 %.
TEST(Monitoring, RetriedPlansAndStuckActions) {
  const Reference p = paper_reference();
  const Comparison c = compare({game()}, p);
  EXPECT_TRUE(c.monitoring.given);
  EXPECT_EQ(c.monitoring.retried_plans, 3) << "C-R1, C-R2, M-R1";
  EXPECT_EQ(c.retried_finished, 1) << "C-R1";
  EXPECT_NEAR(c.monitoring.retried_finished_share, 1.0 / 3, 1e-12);
  EXPECT_EQ(c.monitoring.stuck, 3) << "the NOT-EXECUTABLE wp-get, the jammed dispense, the ring mount";
  EXPECT_EQ(c.stuck_machine, 2);
  EXPECT_NEAR(c.monitoring.stuck_machine_share, 2.0 / 3, 1e-12);
  EXPECT_EQ(production_goals(c.rows, true), 4) << "finished and failed, WAIT left out";
  EXPECT_EQ(production_goals(c.rows, false), 1132) << "Figure 6 but WAIT, GO-WAIT and WAIT-FOR-MPS";
  const std::string t = format_comparison(c, p);
  EXPECT_NE(t.find("bench 4, paper 1132"), std::string::npos) << t;
  EXPECT_NE(t.find("plans with a wp-get retry      3, 0.75 per goal,  33 % of their goals finished   paper: 134, 0.12, 22 %"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("stuck actions aborted          3, 0.75 per goal,  67 % machine steps             paper: 422, 0.37, 83 %"),
            std::string::npos)
      << t;
  const nlohmann::json j = comparison_json(c, p)["monitoring"];
  EXPECT_EQ(j["bench"]["retried_plans"], 3);
  EXPECT_EQ(j["bench"]["stuck_actions"], 3);
  EXPECT_NEAR(j["bench"]["stuck_actions_per_goal"].get<double>(), 0.75, 1e-12);
  EXPECT_EQ(j["reference"]["stuck_actions"], 422);
  EXPECT_NEAR(j["reference"]["retried_finished_share"].get<double>(), 0.22, 1e-12);
  // a game without retries or stuck actions: no share ("-", null), not 0 %
  const Comparison quiet = compare({Report{}}, p);
  const std::string q = format_comparison(quiet, p);
  EXPECT_NE(q.find("plans with a wp-get retry      0, 0.00 per goal,     - of their goals finished"), std::string::npos) << q;
  EXPECT_TRUE(comparison_json(quiet, p)["monitoring"]["bench"]["stuck_machine_share"].is_null());
  // two games: summed
  const Comparison two = compare({game(), game()}, p);
  EXPECT_EQ(two.monitoring.retried_plans, 6);
  EXPECT_EQ(two.monitoring.stuck, 6);
  EXPECT_NEAR(two.monitoring.stuck_machine_share, 2.0 / 3, 1e-12);
}

// Tests the reference file's `monitoring:`: the paper's written and read back, its values
// checked (file:line and key), an unknown key refused, and a reference without it printing the
// bench's figures alone (null in the JSON).
TEST(Monitoring, ReferenceFileSection) {
  const auto dir = rcll_test::scratch_root();
  const std::string f = (dir / "rcll-monitoring-ref.yaml").string();
  std::ofstream(f) << reference_yaml(paper_reference());
  const Reference r = load_reference(f);
  EXPECT_TRUE(r.monitoring.given);
  EXPECT_EQ(r.monitoring.retried_plans, 134);
  EXPECT_DOUBLE_EQ(r.monitoring.retried_finished_share, 0.22);
  EXPECT_EQ(r.monitoring.stuck, 422);
  EXPECT_DOUBLE_EQ(r.monitoring.stuck_machine_share, 0.83);
  const std::string bad = (dir / "rcll-monitoring-bad.yaml").string();
  auto refusal = [&bad](const std::string& text) {
    std::ofstream(bad) << text;
    return rcll_test::refusal_of([&] { load_reference(bad); });
  };
  const std::string goals = "goals:\n  DELIVER: {finished: 3, time_finished: 200}\n";
  std::string m = refusal(goals + "monitoring:\n  retried_plans: 10\n  retried_finished_share: 1.5\n  stuck_actions: 4\n"
                                  "  stuck_machine_share: 0.5\n");
  EXPECT_NE(m.find("rcll-monitoring-bad.yaml:5:"), std::string::npos) << m;
  EXPECT_NE(m.find("key 'monitoring.retried_finished_share'"), std::string::npos) << m;
  m = refusal(goals + "monitoring:\n  retried_plans: 10\n  retried_finished_share: 0.5\n  stuck_actions: -4\n"
                      "  stuck_machine_share: 0.5\n");
  EXPECT_NE(m.find("key 'monitoring.stuck_actions'"), std::string::npos) << m;
  m = refusal(goals + "monitoring:\n  retried_plans: 10\n  retried_finished_share: 0.5\n  stuck_actions: 4\n"
                      "  stuck_machine_share: 0.5\n  stuck: 3\n");
  EXPECT_NE(m.find("key 'monitoring.stuck'"), std::string::npos) << "an unknown key: " << m;
  m = refusal(goals + "monitoring:\n  retried_plans: 10\n");
  EXPECT_NE(m.find("monitoring.retried_finished_share"), std::string::npos) << "a missing key: " << m;
  std::ofstream(bad) << goals;
  const Reference none = load_reference(bad);
  EXPECT_FALSE(none.monitoring.given);
  const Comparison c = compare({game()}, none);
  const std::string t = format_comparison(c, none);
  EXPECT_NE(t.find("plans with a wp-get retry      3"), std::string::npos) << t;
  EXPECT_EQ(t.find("paper: 134"), std::string::npos) << t;
  EXPECT_TRUE(comparison_json(c, none)["monitoring"]["reference"].is_null());
  EXPECT_EQ(reference_yaml(none).find("monitoring:"), std::string::npos);
  std::remove(f.c_str());
  std::remove(bad.c_str());
}

}  // namespace
}  // namespace rcll::bench
