// Tests of the plan library expansions, the goal-class registry and plan adaptation.
#include <gtest/gtest.h>

#include "agent/executive.h"
#include "agent/goal_classes.h"
#include "agent/plan_library.h"
#include "fact_helper.h"
#include "fake_world.h"

namespace rcll::agent {
namespace {

std::vector<std::string> names(const std::vector<Action>& v) {
  std::vector<std::string> n;
  for (const auto& a : v) n.push_back(a.name);
  return n;
}

struct PlanFixture : ::testing::Test {
  test::FakeWorld w;
  Executive ex{test::single_robot_config()};
  void SetUp() override { w.run(ex, 0.5); }
  Ctx ctx() { return Ctx{ex, ex.config(), ex.state(), w.now, w.now}; }
  Goal goal(const std::string& cls, Params p) {
    Goal g;
    g.cls = cls;
    g.params = std::move(p);
    return g;
  }
};

// Tests that DELIVER from a CS output expands to pick-up, transport, put, prepare, fulfil.
TEST_F(PlanFixture, DeliverFromMachine) {
  auto plan = expand_plan(goal("DELIVER", {{"mps", "C-CS1"}, {"ds", "C-DS"}, {"order", "3"}, {"wp", "WP1"}}), ctx());
  std::vector<std::string> want{"go-wait", "location-lock", "move", "lock", "wp-get", "unlock", "location-unlock", "go-wait",
                                "go-wait", "location-lock", "move", "lock", "wp-put", "prepare-ds", "fulfill-order", "unlock",
                                "location-unlock", "go-wait"};
  EXPECT_EQ(names(plan), want);
  EXPECT_EQ(plan[0].id, 1);
  EXPECT_EQ(plan[0].params.at("point"), "WAIT-C-CS1-OUTPUT");
  EXPECT_EQ(plan[7].params.at("point"), "WAIT-C-DS-INPUT");
  EXPECT_EQ(plan[13].params.at("order"), "3");
}

// Tests that DELIVER skips the pick-up prefix when the robot already holds the workpiece.
TEST_F(PlanFixture, DeliverWhenHoldingSkipsPrefix) {
  ex.mutable_state().wm.assert_fact(test::F("wp-usable(WP1)"));
  ex.mutable_state().wm.assert_fact(test::F("holding(R-1,WP1)"));
  auto plan = expand_plan(goal("DELIVER", {{"mps", "C-CS1"}, {"ds", "C-DS"}, {"order", "3"}, {"wp", "WP1"}}), ctx());
  std::vector<std::string> want{"go-wait", "location-lock", "move", "lock", "wp-put", "prepare-ds", "fulfill-order", "unlock",
                                "location-unlock", "go-wait"};
  EXPECT_EQ(names(plan), want);
}

// Tests that PRODUCE-C0 starts with getting a base (GB) when not holding one.
TEST_F(PlanFixture, ProduceC0WithBaseFetch) {
  auto plan = expand_plan(goal("PRODUCE-C0", {{"bs", "C-BS"}, {"bs-side", "OUTPUT"}, {"bs-color", "1"}, {"mps", "C-CS1"},
                                              {"cs-color", "2"}, {"order", "1"}, {"wp", "WP1"}}),
                          ctx());
  std::vector<std::string> want{"go-wait", "location-lock", "move", "lock", "prepare-bs", "bs-dispense", "wp-get", "unlock",
                                "location-unlock", "go-wait", "go-wait", "location-lock", "move", "wp-put",
                                "request-cs-mount-cap", "location-unlock", "go-wait"};
  EXPECT_EQ(names(plan), want);
  EXPECT_EQ(plan[4].params.at("side"), "OUTPUT");
  EXPECT_EQ(plan[4].params.at("color"), "1");
}

// Tests the plans of FILL-CAP, FILL-RS, MOUNT-NEXT-RING and PROCESS-MPS.
TEST_F(PlanFixture, OtherPlans) {
  EXPECT_EQ(names(expand_plan(goal("FILL-CAP", {{"mps", "C-CS2"}, {"cc", "CC1"}, {"slot", "0"}, {"cap-color", "1"}}), ctx())),
            (std::vector<std::string>{"go-wait", "location-lock", "move", "wp-get-shelf", "wp-put", "request-cs-retrieve-cap",
                                      "location-unlock", "go-wait"}));
  EXPECT_EQ(names(expand_plan(goal("FILL-RS", {{"mps", "C-RS1"}, {"wp", "WP1"}}), ctx())),
            (std::vector<std::string>{"go-wait", "location-lock", "move", "wp-put-slide-cc", "location-unlock", "go-wait"}));
  EXPECT_EQ(names(expand_plan(goal("MOUNT-NEXT-RING", {{"mps", "C-RS2"}, {"prev-rs", "C-RS1"}, {"wp", "WP1"}}), ctx())),
            (std::vector<std::string>{"go-wait", "location-lock", "move", "wp-get", "location-unlock", "go-wait", "go-wait",
                                      "location-lock", "move", "wp-put", "request-rs-mount-ring", "location-unlock",
                                      "go-wait"}));
  EXPECT_EQ(names(expand_plan(goal("PROCESS-MPS", {{"m", "C-CS1"}, {"op", "MOUNT_CAP"}, {"wp", "WP1"}}), ctx())),
            (std::vector<std::string>{"lock", "prepare-cs", "cs-mount-cap", "unlock"}));
  EXPECT_EQ(names(expand_plan(goal("PROCESS-MPS", {{"m", "C-RS1"}, {"op", "RING"}, {"wp", "WP1"}}), ctx())),
            (std::vector<std::string>{"lock", "prepare-rs", "rs-mount-ring", "unlock"}));
  EXPECT_EQ(names(expand_plan(goal("DISCARD-UNKNOWN", {{"wp", "WP1"}}), ctx())), (std::vector<std::string>{"wp-discard"}));
}

// Tests that FILL-CAP with a held cap carrier (after a failed put) skips the shelf.
TEST_F(PlanFixture, FillCapWhenHoldingCarrier) {
  ex.mutable_state().wm.assert_fact(test::F("wp-usable(CC1)"));
  ex.mutable_state().wm.assert_fact(test::F("wp-base-color(CC1,BASE_CLEAR)"));
  ex.mutable_state().wm.assert_fact(test::F("wp-cap-color(CC1,CAP_BLACK)"));
  ex.mutable_state().wm.assert_fact(test::F("holding(R-1,CC1)"));
  EXPECT_EQ(names(expand_plan(goal("FILL-CAP", {{"mps", "C-CS2"}, {"cc", "CC1"}, {"slot", ""}, {"cap-color", "1"}}), ctx())),
            (std::vector<std::string>{"go-wait", "location-lock", "move", "wp-put", "request-cs-retrieve-cap",
                                      "location-unlock", "go-wait"}));
}

// Tests that every production leaf class is registered with documentation and a plan.
// Tests that WAIT-FOR-MPS-PROCESS waits only where the robot stands at its zone: a go-wait whose
// move failed on the way is accepted and names the zone as the robot's place, but the robot
// stands elsewhere; then the plan goes there (go-wait) instead of waiting where it stopped
// (robocup-2019 real setup 69: 150 s in front of the other team's RS input, whose robot's move
// there timed out).
TEST_F(PlanFixture, WaitForProcessWaitsOnlyWhereTheRobotStands) {
  ExecState& st = ex.mutable_state();
  ASSERT_FALSE(st.geometry.wait_zones().empty());
  const Place z = st.geometry.wait_zones().front();
  st.at_place = RobotPlace{z.name, "WAIT"};
  st.pose = z.pose;
  st.pose_known = true;
  const Goal g = goal("WAIT-FOR-MPS-PROCESS", {{"robot", "R-1"}, {"pos", z.name}});
  EXPECT_EQ(names(expand_plan(g, ctx())), std::vector<std::string>{"wait"});
  st.pose.x += 0.3;  // pushed a little: still there
  EXPECT_EQ(names(expand_plan(g, ctx())), std::vector<std::string>{"wait"});
  st.pose.x += 2.7;  // the go-wait's move failed 3 m short
  auto plan = expand_plan(g, ctx());
  ASSERT_EQ(names(plan), std::vector<std::string>{"go-wait"});
  EXPECT_EQ(plan[0].params.at("point"), z.name);
  st.pose = z.pose;
  st.at_place = RobotPlace{"C-BS", "INPUT"};  // elsewhere by its place
  EXPECT_EQ(names(expand_plan(g, ctx())), std::vector<std::string>{"go-wait"});
  st.at_place = RobotPlace{z.name, "WAIT"};
  st.pose_known = false;  // no pose yet: the place decides
  EXPECT_EQ(names(expand_plan(g, ctx())), std::vector<std::string>{"wait"});
}

TEST(GoalClasses, RegistryIsComplete) {
  for (const char* c : {"RESET-MPS", "CLEAR-MPS", "DELIVER", "PRODUCE-C0", "MOUNT-FIRST-RING", "MOUNT-NEXT-RING",
                        "PRODUCE-CX", "FILL-CAP", "WAIT-FOR-MPS-PROCESS", "GET-BASE-TO-FILL-RS", "GET-SHELF-TO-FILL-RS",
                        "FILL-RS", "DISCARD-UNKNOWN", "WAIT", "GO-WAIT", "PROCESS-MPS", "SEND-BEACON", "EXPIRE-LOCKS",
                        "SPAWN-WP", "REFILL-SHELF", "ENTER-FIELD"}) {
    const GoalClass* gc = find_goal_class(c);
    ASSERT_NE(gc, nullptr) << c;
    EXPECT_FALSE(gc->doc.empty()) << c;
    EXPECT_TRUE(plan_library().count(c)) << c;
  }
  for (const auto& [n, e] : plan_library()) EXPECT_FALSE(e.doc.empty()) << n;
  for (const auto& [n, t] : action_types()) EXPECT_FALSE(t.doc.empty()) << n;
}

// Tests that the production tree table has the 2019 shape and priorities.
TEST(GoalClasses, ProductionTreeTable) {
  std::map<std::string, TreeNode> t;
  for (const auto& n : production_tree()) t[n.name] = n;
  EXPECT_EQ(t.at("URGENT").priority, 4);
  EXPECT_EQ(t.at("FULFILL-ORDERS").priority, 3);
  EXPECT_EQ(t.at("PREPARE-RESOURCES").priority, 2);
  EXPECT_EQ(t.at("NO-PROGRESS").priority, 1);
  EXPECT_EQ(t.at("DELIVER-PRODUCTS").parent, "FULFILL-ORDERS");
  EXPECT_EQ(t.at("CLEAR").parent, "PREPARE-RESOURCES");
  EXPECT_EQ(t.at("PREPARE-RINGS").priority, 1);
}

// A lock service in which one named lock is always held by another robot.
class OneLockTaken : public LockService {
 public:
  explicit OneLockTaken(std::string taken) : taken_(std::move(taken)) {}
  LockState request(const std::string& n, double) override {
    s_[n] = n == taken_ ? LockState::Rejected : LockState::Acquired;
    return s_[n];
  }
  LockState state(const std::string& n) const override {
    auto it = s_.find(n);
    return it == s_.end() ? LockState::None : it->second;
  }
  void release(const std::string& n, double) override { s_.erase(n); }
  bool held_by_other(const std::string& n) const override { return n == taken_; }
  void expire(double, double) override {}
  void step(const std::vector<mutex_t>&, double, std::vector<mutex_t>&) override {}
  void flush() override { s_.clear(); }

 private:
  std::string taken_;
  std::map<std::string, LockState> s_;
};

// Tests that a plan waiting for a taken BS side switches to the other BS side (plan adaptation).
TEST(PlanAdaptation, BsSideSwitch) {
  test::FakeWorld w;
  w.add_order(1, 0, 1, 2);
  Executive ex(test::single_robot_config(), std::make_unique<OneLockTaken>("loc:C-BS-OUTPUT"));
  for (int i = 0; i < 3000 && w.delivered(1) == 0; ++i) w.run(ex, w.now + 0.1);
  bool prepared_input = false, moved_input = false, moved_output = false;
  for (const auto& p : w.prepare_log)
    if (p.machine == "C-BS") prepared_input |= p.bs_side == prepare_machine_t::SIDE_INPUT;
  for (const auto& c : w.skill_log)
    if (c.skill == skill_command_t::MOVE_TO_MACHINE && c.machine == "C-BS") {
      moved_input |= c.side == skill_command_t::SIDE_INPUT;
      moved_output |= c.side == skill_command_t::SIDE_OUTPUT;
    }
  EXPECT_TRUE(prepared_input);
  EXPECT_TRUE(moved_input);
  EXPECT_FALSE(moved_output);
  EXPECT_EQ(w.delivered(1), 1);
}

}  // namespace
}  // namespace rcll::agent
