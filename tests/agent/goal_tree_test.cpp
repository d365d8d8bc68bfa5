// Tests of the goal lifecycle and the compound-goal rules of GoalTree (cx-agent-2019.md 1-2).
#include <gtest/gtest.h>

#include <set>

#include "agent/goal.h"

namespace rcll::agent {
namespace {

bool all_dispatchable(const Goal&) { return true; }

// Tests that modes, outcomes and sub-types have the names records and logs use, and that the
// goal tree's lookup answers nullptr for an unknown id.
TEST(GoalNames, RecordStrings) {
  EXPECT_STREQ(to_string(GoalMode::Formulated), "FORMULATED");
  EXPECT_STREQ(to_string(GoalMode::Dispatched), "DISPATCHED");
  EXPECT_STREQ(to_string(GoalMode::Retracted), "RETRACTED");
  EXPECT_STREQ(to_string(GoalOutcome::Unknown), "UNKNOWN");
  EXPECT_STREQ(to_string(GoalOutcome::Rejected), "REJECTED");
  EXPECT_STREQ(to_string(SubType::Simple), "SIMPLE");
  EXPECT_STREQ(to_string(SubType::RunOne), "RUN-ONE-OF-SUBGOALS");
  EXPECT_STREQ(to_string(SubType::RunEndless), "RUN-ENDLESS");
  EXPECT_STREQ(to_string(static_cast<GoalMode>(99)), "?");
  GoalTree t;
  const int id = t.add(Goal{}, 0);
  EXPECT_NE(t.find(id), nullptr);
  EXPECT_EQ(t.find(id + 1), nullptr);
  EXPECT_EQ(static_cast<const GoalTree&>(t).find(id + 1), nullptr);
}

struct TreeFixture : ::testing::Test {
  GoalTree t;
  double now = 0;
  int add(const std::string& cls, SubType sub, int parent, double prio = 0, Params p = {}) {
    Goal g;
    g.cls = cls;
    g.sub = sub;
    g.parent = parent;
    g.priority = prio;
    g.params = std::move(p);
    return t.add(g, now);
  }
  void step() { t.step(now, all_dispatchable); }
  GoalMode mode(int id) { return t.find(id)->mode; }
  GoalOutcome outcome(int id) { return t.find(id)->outcome; }
  // The "user" of a leaf: the leaf that the parent selected finishes with `o` and is evaluated.
  void finish_leaf(int id, GoalOutcome o, const std::string& err = "") {
    ASSERT_EQ(mode(id), GoalMode::Selected) << t.find(id)->cls;
    t.find(id)->mode = GoalMode::Dispatched;
    t.finish(id, o, err, now);
    t.find(id)->mode = GoalMode::Evaluated;
    step();
  }
  // Evaluates a finished root (the agent's generic evaluation).
  void evaluate(int id) {
    ASSERT_EQ(mode(id), GoalMode::Finished);
    t.find(id)->mode = GoalMode::Evaluated;
    step();
  }
};

// Tests that RUN-ONE commits to the highest-priority child and completes with it.
TEST_F(TreeFixture, RunOnePicksHighestPriorityAndCompletes) {
  int root = add("ROOT", SubType::RunOne, 0);
  int a = add("A", SubType::Simple, root, 1);
  int b = add("B", SubType::Simple, root, 5);
  t.find(root)->mode = GoalMode::Selected;
  step();
  EXPECT_EQ(mode(root), GoalMode::Dispatched);
  EXPECT_EQ(t.find(root)->committed_to, b);
  EXPECT_EQ(mode(b), GoalMode::Selected);
  EXPECT_EQ(mode(a), GoalMode::Formulated);
  finish_leaf(b, GoalOutcome::Completed);
  EXPECT_EQ(mode(root), GoalMode::Finished);
  EXPECT_EQ(outcome(root), GoalOutcome::Completed);
  EXPECT_EQ(mode(b), GoalMode::Retracted);
  // the unfinished sibling is dropped with the parent
  EXPECT_EQ(mode(a), GoalMode::Retracted);
}

// Tests that a REJECTED child makes RUN-ONE backtrack to the next child.
TEST_F(TreeFixture, RunOneBacktracksOnRejection) {
  int root = add("ROOT", SubType::RunOne, 0);
  int a = add("A", SubType::Simple, root, 2);
  int b = add("B", SubType::Simple, root, 1);
  t.find(root)->mode = GoalMode::Selected;
  step();
  finish_leaf(a, GoalOutcome::Rejected, "RESOURCE-LOCKED");
  EXPECT_EQ(mode(root), GoalMode::Dispatched);
  EXPECT_EQ(t.find(root)->committed_to, b);
  finish_leaf(b, GoalOutcome::Completed);
  EXPECT_EQ(outcome(root), GoalOutcome::Completed);
}

// Tests that RUN-ONE is REJECTED when all its children were rejected (fawkes #86 done right).
TEST_F(TreeFixture, RunOneRejectedWhenAllChildrenRejected) {
  int root = add("ROOT", SubType::RunOne, 0);
  int a = add("A", SubType::Simple, root, 2);
  int b = add("B", SubType::Simple, root, 1);
  t.find(root)->mode = GoalMode::Selected;
  step();
  finish_leaf(a, GoalOutcome::Rejected);
  finish_leaf(b, GoalOutcome::Rejected);
  EXPECT_EQ(mode(root), GoalMode::Finished);
  EXPECT_EQ(outcome(root), GoalOutcome::Rejected);
}

// Tests that a FAILED child fails RUN-ONE without trying further children.
TEST_F(TreeFixture, RunOneFailsOnChildFailure) {
  int root = add("ROOT", SubType::RunOne, 0);
  int a = add("A", SubType::Simple, root, 2);
  add("B", SubType::Simple, root, 1);
  t.find(root)->mode = GoalMode::Selected;
  step();
  finish_leaf(a, GoalOutcome::Failed, "SKILL-FAILED");
  EXPECT_EQ(outcome(root), GoalOutcome::Failed);
  EXPECT_EQ(t.find(root)->error, "SKILL-FAILED");
}

// Tests that rejection backtracks through nested RUN-ONE nodes to the next inner node.
TEST_F(TreeFixture, NestedRunOneBacktracking) {
  int root = add("ROOT", SubType::RunOne, 0);
  int n1 = add("N1", SubType::RunOne, root, 2);
  int n2 = add("N2", SubType::RunOne, root, 1);
  int a = add("A", SubType::Simple, n1, 1);
  int b = add("B", SubType::Simple, n2, 1);
  t.find(root)->mode = GoalMode::Selected;
  step();
  EXPECT_EQ(mode(n1), GoalMode::Dispatched);
  finish_leaf(a, GoalOutcome::Rejected);
  // N1 has no children left: REJECTED, evaluated by the agent, then ROOT tries N2
  EXPECT_EQ(outcome(n1), GoalOutcome::Rejected);
  evaluate(n1);
  EXPECT_EQ(mode(n2), GoalMode::Dispatched);
  finish_leaf(b, GoalOutcome::Completed);
  evaluate(n2);
  EXPECT_EQ(outcome(root), GoalOutcome::Completed);
}

// Tests that RUN-ALL runs every child in priority order and completes after the last.
TEST_F(TreeFixture, RunAllRunsEveryChild) {
  int root = add("ROOT", SubType::RunAll, 0);
  int a = add("A", SubType::Simple, root, 3);
  int b = add("B", SubType::Simple, root, 2);
  int c = add("C", SubType::Simple, root, 1);
  t.find(root)->mode = GoalMode::Selected;
  step();
  finish_leaf(a, GoalOutcome::Completed);
  EXPECT_EQ(t.find(root)->committed_to, b);
  finish_leaf(b, GoalOutcome::Completed);
  finish_leaf(c, GoalOutcome::Completed);
  EXPECT_EQ(outcome(root), GoalOutcome::Completed);
}

// Tests that RUN-ALL fails on a failed child and is rejected on a rejected one.
TEST_F(TreeFixture, RunAllFailsAndRejects) {
  int r1 = add("R1", SubType::RunAll, 0);
  int a = add("A", SubType::Simple, r1, 2);
  add("B", SubType::Simple, r1, 1);
  int r2 = add("R2", SubType::RunAll, 0);
  int c = add("C", SubType::Simple, r2, 2);
  t.find(r1)->mode = GoalMode::Selected;
  t.find(r2)->mode = GoalMode::Selected;
  step();
  finish_leaf(a, GoalOutcome::Failed);
  finish_leaf(c, GoalOutcome::Rejected);
  EXPECT_EQ(outcome(r1), GoalOutcome::Failed);
  EXPECT_EQ(outcome(r2), GoalOutcome::Rejected);
}

// Tests that TRY-ALL moves on after failures and completes with the first success.
TEST_F(TreeFixture, TryAllCompletesWithFirstSuccess) {
  int root = add("ROOT", SubType::TryAll, 0);
  int a = add("A", SubType::Simple, root, 3);
  int b = add("B", SubType::Simple, root, 2);
  add("C", SubType::Simple, root, 1);
  t.find(root)->mode = GoalMode::Selected;
  step();
  finish_leaf(a, GoalOutcome::Failed);
  finish_leaf(b, GoalOutcome::Completed);
  EXPECT_EQ(outcome(root), GoalOutcome::Completed);
}

// Tests that TRY-ALL fails if all children failed or were rejected with at least one failure, else is rejected.
TEST_F(TreeFixture, TryAllFailsOrRejectsWhenExhausted) {
  int r1 = add("R1", SubType::TryAll, 0);
  int a = add("A", SubType::Simple, r1, 2);
  int b = add("B", SubType::Simple, r1, 1);
  int r2 = add("R2", SubType::TryAll, 0);
  int c = add("C", SubType::Simple, r2, 1);
  t.find(r1)->mode = GoalMode::Selected;
  t.find(r2)->mode = GoalMode::Selected;
  step();
  finish_leaf(a, GoalOutcome::Rejected);
  finish_leaf(b, GoalOutcome::Failed);
  finish_leaf(c, GoalOutcome::Rejected);
  EXPECT_EQ(outcome(r1), GoalOutcome::Failed);
  EXPECT_EQ(outcome(r2), GoalOutcome::Rejected);
}

// Tests that RETRY resets the same child until max-tries and counts tries in meta num-tries.
TEST_F(TreeFixture, RetryResetsChildUpToMaxTries) {
  int root = add("ROOT", SubType::Retry, 0, 0, {{"max-tries", "3"}});
  int a = add("A", SubType::Simple, root, 1);
  t.find(root)->mode = GoalMode::Selected;
  step();
  finish_leaf(a, GoalOutcome::Failed);
  EXPECT_EQ(mode(root), GoalMode::Dispatched);
  EXPECT_EQ(t.find(root)->meta["num-tries"], "2");
  finish_leaf(a, GoalOutcome::Failed);
  EXPECT_EQ(t.find(root)->meta["num-tries"], "3");
  finish_leaf(a, GoalOutcome::Failed);
  EXPECT_EQ(mode(root), GoalMode::Finished);
  EXPECT_EQ(outcome(root), GoalOutcome::Failed);
}

// Tests that RETRY completes as soon as a try completes.
TEST_F(TreeFixture, RetryCompletesOnSuccess) {
  int root = add("ROOT", SubType::Retry, 0, 0, {{"max-tries", "3"}});
  int a = add("A", SubType::Simple, root, 1);
  t.find(root)->mode = GoalMode::Selected;
  step();
  finish_leaf(a, GoalOutcome::Rejected);
  finish_leaf(a, GoalOutcome::Completed);
  EXPECT_EQ(outcome(root), GoalOutcome::Completed);
  EXPECT_EQ(t.find(root)->meta["num-tries"], "2");
}

// Tests that RETRY and TIMEOUT fail with INVALID-PARAMETERS / TOO-MANY-SUBGOALS when misused.
TEST_F(TreeFixture, RetryAndTimeoutMisuse) {
  int r1 = add("R1", SubType::Retry, 0);
  add("A", SubType::Simple, r1, 1);
  int r2 = add("R2", SubType::Timeout, 0, 0, {{"timeout", "5"}});
  add("B", SubType::Simple, r2, 1);
  add("C", SubType::Simple, r2, 1);
  t.find(r1)->mode = GoalMode::Selected;
  t.find(r2)->mode = GoalMode::Selected;
  step();
  EXPECT_EQ(t.find(r1)->error, "INVALID-PARAMETERS");
  EXPECT_EQ(t.find(r2)->error, "TOO-MANY-SUBGOALS");
}

// Tests that TIMEOUT forces the child to FINISHED/FAILED with error TIMEOUT after T seconds.
TEST_F(TreeFixture, TimeoutFailsChild) {
  int root = add("ROOT", SubType::Timeout, 0, 0, {{"timeout", "10"}});
  int a = add("A", SubType::Simple, root, 1);
  t.find(root)->mode = GoalMode::Selected;
  step();
  t.find(a)->mode = GoalMode::Dispatched;
  now = 5;
  step();
  EXPECT_EQ(mode(a), GoalMode::Dispatched);
  now = 10.5;
  step();
  EXPECT_EQ(mode(a), GoalMode::Finished);
  EXPECT_EQ(t.find(a)->error, "TIMEOUT");
  t.find(a)->mode = GoalMode::Evaluated;
  step();
  EXPECT_EQ(outcome(root), GoalOutcome::Failed);
  EXPECT_EQ(t.find(root)->error, "TIMEOUT");
}

// Tests that a RUN-ENDLESS root takes its child's outcome and is re-formulated after its period.
TEST_F(TreeFixture, RunEndlessReformulatesAfterPeriod) {
  Goal g;
  g.cls = "M";
  g.type = GoalType::Maintain;
  g.sub = SubType::RunEndless;
  g.params["frequency"] = "1";
  int root = t.add(g, now);
  t.find(root)->mode = GoalMode::Selected;
  int a = add("A", SubType::Simple, root, 0);
  step();
  EXPECT_EQ(mode(root), GoalMode::Dispatched);
  now = 0.3;
  finish_leaf(a, GoalOutcome::Completed);
  EXPECT_EQ(outcome(root), GoalOutcome::Completed);
  evaluate(root);
  EXPECT_EQ(mode(root), GoalMode::Evaluated);
  EXPECT_TRUE(t.children(root).empty());
  now = 1.0;
  step();
  EXPECT_EQ(mode(root), GoalMode::Formulated);
  EXPECT_EQ(outcome(root), GoalOutcome::Unknown);
}

// Tests that a RUN-ENDLESS root with retract-on REJECTED is retracted (and removed) after a rejection.
TEST_F(TreeFixture, RunEndlessRetractOnRejected) {
  Goal g;
  g.cls = "M";
  g.type = GoalType::Maintain;
  g.sub = SubType::RunEndless;
  g.params["frequency"] = "1";
  g.params["retract-on"] = "REJECTED";
  int root = t.add(g, now);
  t.find(root)->mode = GoalMode::Committed;  // its own resource was rejected
  t.finish(root, GoalOutcome::Rejected, "RESOURCE-LOCKED", now);
  evaluate(root);
  EXPECT_EQ(t.find(root), nullptr);
}

// Tests that finishing a parent finishes its running children and drops its formulated ones.
TEST_F(TreeFixture, FinishedParentFinishesChildren) {
  int root = add("ROOT", SubType::RunOne, 0);
  int a = add("A", SubType::Simple, root, 2);
  int b = add("B", SubType::Simple, root, 1);
  t.find(root)->mode = GoalMode::Selected;
  step();
  t.find(a)->mode = GoalMode::Dispatched;
  t.finish(root, GoalOutcome::Failed, "TEST", now);
  EXPECT_EQ(mode(a), GoalMode::Finished);
  EXPECT_EQ(outcome(a), GoalOutcome::Failed);
  EXPECT_EQ(mode(b), GoalMode::Retracted);
}

// Tests that a compound goal waits in COMMITTED until its resources are held.
TEST_F(TreeFixture, DispatchWaitsForResources) {
  int root = add("ROOT", SubType::RunOne, 0);
  add("A", SubType::Simple, root, 1);
  t.find(root)->mode = GoalMode::Selected;
  t.step(now, [](const Goal&) { return false; });
  EXPECT_EQ(mode(root), GoalMode::Committed);
  step();
  EXPECT_EQ(mode(root), GoalMode::Dispatched);
}

// Tests that the children index matches a full scan (same children, same order) through
// adds, retries (erasing a child's subtree) and root removal.
TEST_F(TreeFixture, ChildrenIndexMatchesScan) {
  auto check = [&] {
    std::set<int> ids{0};
    for (const auto& [id, g] : t.goals()) { ids.insert(id); ids.insert(g.parent); }
    for (int id : ids) EXPECT_EQ(t.children(id), t.children_by_scan(id)) << id;
  };
  int root = add("ROOT", SubType::Retry, 0, 0, {{"max-tries", "3"}});
  int mid = add("MID", SubType::RunAll, root);
  add("A", SubType::Simple, mid, 1);
  add("B", SubType::Simple, mid, 5);
  add("C", SubType::Simple, mid, 1);
  check();
  t.find(root)->mode = GoalMode::Selected;
  step();
  check();
  t.erase_subtree(mid);
  check();
  int other = add("OTHER", SubType::RunOne, 0);
  add("D", SubType::Simple, other);
  add("E", SubType::Simple, 99);  // orphan
  check();
  t.erase_subtree(99);
  check();
  t.erase_subtree(root);
  t.erase_subtree(other);
  check();
  EXPECT_TRUE(t.goals().empty());
}

}  // namespace
}  // namespace rcll::agent
