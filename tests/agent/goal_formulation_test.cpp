// Goal formulation: each goal class's formulate() on a world model set up by hand.
#include <gtest/gtest.h>

#include "agent/executive.h"
#include "agent/goal_classes.h"
#include "fact_helper.h"
#include "fake_world.h"

namespace rcll::agent {
namespace {

using test::F;

struct Formulation : ::testing::Test {
  Executive ex{test::single_robot_config()};
  ExecState& st() { return ex.mutable_state(); }
  void machine(const std::string& n, const char* type, domain::MachineState s) {
    MachineView& v = st().refbox.machines[n];
    v.name = n;
    v.type = domain::machine_type_from_string(type);
    v.state = s;
  }
  std::vector<Candidate> formulate(const char* cls) {
    std::vector<Candidate> out;
    find_goal_class(cls)->formulate(ex.ctx(100), out);
    return out;
  }
};

// Tests that the refbox's machine types are parsed once at ingest into domain::MachineType and
// that machines_of() answers by type, in name order.
TEST(MachineTypes, ParsedAtIngest) {
  test::FakeWorld w;
  Executive ex{test::single_robot_config()};
  w.run(ex, 0.5);
  const auto& ms = ex.state().refbox.machines;
  ASSERT_TRUE(ms.count("C-RS1"));
  EXPECT_EQ(ms.at("C-RS1").type, domain::MachineType::RS);
  EXPECT_EQ(ms.at("C-DS").type, domain::MachineType::DS);
  const Ctx c = ex.ctx(w.now);
  EXPECT_EQ(c.machines_of(domain::MachineType::CS), (std::vector<std::string>{"C-CS1", "C-CS2"}));
  EXPECT_EQ(c.machines_of(domain::MachineType::RS), (std::vector<std::string>{"C-RS1", "C-RS2"}));
}

// Tests that the workpiece view reads the typed facts: colours as domain/ enums, place, holder
// and order, in name order, and that a piece without wp(w) is no workpiece.
TEST_F(Formulation, WorkpieceViewIsTyped) {
  for (const char* k : {"wp-usable(WP-B)", "wp-base-color(WP-B,BASE_BLACK)", "wp-ring1-color(WP-B,RING_ORANGE)",
                        "wp-ring2-color(WP-B,RING_BLUE)", "wp-cap-color(WP-B,CAP_BLACK)", "wp-at(WP-B,C-RS1,OUTPUT)",
                        "wp-order(WP-B,4)", "wp-usable(WP-A)", "wp-base-color(WP-A,BASE_CLEAR)", "wp-cap-color(WP-A,CAP_GREY)",
                        "holding(R-1,WP-A)", "wp-base-color(WP-GHOST,BASE_RED)"})
    st().wm.assert_fact(F(k));
  st().wm.assert_fact(F("cs-buffered(C-CS2,CAP_GREY)"));
  const Ctx c = ex.ctx(100);
  const auto ws = c.workpieces();
  ASSERT_EQ(ws.size(), 2u);
  EXPECT_EQ(ws[0].id, "WP-A");
  EXPECT_EQ(ws[0].base, domain::BaseColor::Clear);
  EXPECT_EQ(ws[0].cap, domain::CapColor::Grey);
  EXPECT_EQ(ws[0].held_by, "R-1");
  EXPECT_EQ(ws[1].id, "WP-B");
  EXPECT_EQ(ws[1].base, domain::BaseColor::Black);
  EXPECT_EQ(ws[1].rings, (Rings{domain::RingColor::Orange, domain::RingColor::Blue}));
  EXPECT_EQ(ws[1].cap, domain::CapColor::Black);
  EXPECT_EQ(ws[1].machine, "C-RS1");
  EXPECT_EQ(ws[1].side, domain::Side::Output);
  EXPECT_EQ(ws[1].order, 4);
  EXPECT_FALSE(c.wp("WP-GHOST"));
  EXPECT_EQ(c.cs_buffered("C-CS2"), domain::CapColor::Grey);
  EXPECT_EQ(c.cs_buffered("C-CS1"), domain::CapColor::None);
  EXPECT_TRUE(c.cap_available(domain::CapColor::Grey));  // buffered in C-CS2, and the carrier WP-A
  EXPECT_EQ(code(domain::CapColor::Grey), "2");
}

// Tests that WAIT is formulated only where the robot stands at its wait zone: a go-wait whose
// move failed on the way is accepted and names the zone as the robot's place, but the robot's
// pose is elsewhere; then GO-WAIT to that zone is formulated again instead (paper-failures
// seed 38: a robot WAITed in front of C-RS1's output, two 90 s move timeouts of a teammate).
TEST_F(Formulation, WaitOnlyWhereTheRobotStands) {
  st().geometry.update({domain::MachinePlacement{"C-BS", *domain::zone_from_name("C_Z44"), 90, 0}}, domain::Team::Cyan);
  ASSERT_FALSE(st().geometry.wait_zones().empty());
  const Place z = st().geometry.wait_zones().front();
  st().at_place = RobotPlace{z.name, "WAIT"};
  st().pose = z.pose;
  st().pose_known = true;
  auto names = [&](const char* cls) {
    std::vector<std::string> out;
    for (const auto& c : formulate(cls)) out.push_back(c.goal.params.at("point"));
    return out;
  };
  auto has = [](const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); };
  EXPECT_EQ(names("WAIT"), std::vector<std::string>{z.name});
  EXPECT_FALSE(has(names("GO-WAIT"), z.name));
  st().pose.x += 0.3;  // pushed a little: still there
  EXPECT_EQ(names("WAIT"), std::vector<std::string>{z.name});
  st().pose.x += 1.2;  // the go-wait's move failed 1.5 m short
  EXPECT_TRUE(names("WAIT").empty());
  EXPECT_TRUE(has(names("GO-WAIT"), z.name));
}

TEST_F(Formulation, ResetMpsFromTheSyncedRequest) {
  EXPECT_TRUE(formulate("RESET-MPS").empty());
  st().wm.assert_fact(F("reset-mps(C-CS2)"));
  auto c = formulate("RESET-MPS");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].node, "URGENT");
  EXPECT_EQ(c[0].goal.cls, "RESET-MPS");
  EXPECT_DOUBLE_EQ(c[0].goal.priority, 98);
  EXPECT_EQ(c[0].goal.params.at("m"), "C-CS2");
  EXPECT_EQ(c[0].goal.required, std::vector<std::string>{"C-CS2"});
}

TEST_F(Formulation, ClearMpsOnlyAtAMachineReadyAtOutput) {
  st().wm.assert_fact(F("wp-usable(CC-1)"));
  st().wm.assert_fact(F("wp-base-color(CC-1,BASE_CLEAR)"));  // a carrier whose cap was retrieved
  st().wm.assert_fact(F("wp-at(CC-1,C-CS1,OUTPUT)"));
  machine("C-CS1", "CS", domain::MachineState::Processing);
  EXPECT_TRUE(formulate("CLEAR-MPS").empty());
  machine("C-CS1", "CS", domain::MachineState::ReadyAtOutput);
  auto c = formulate("CLEAR-MPS");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].node, "CLEAR");
  EXPECT_DOUBLE_EQ(c[0].goal.priority, 70);  // CLEAR-MPS-CS, input free
  EXPECT_EQ(c[0].goal.params.at("side"), "OUTPUT");
  EXPECT_EQ(c[0].goal.required, (std::vector<std::string>{"C-CS1-OUTPUT", "CC-1"}));
  st().wm.assert_fact(F("wp-at(WP-9,C-CS1,INPUT)"));  // the input is occupied: one more
  EXPECT_DOUBLE_EQ(formulate("CLEAR-MPS")[0].goal.priority, 71);
  st().wm.assert_fact(F("wp-usable(WP-H)"));
  st().wm.assert_fact(F("holding(R-1,WP-H)"));  // a robot with something in the gripper clears nothing
  EXPECT_TRUE(formulate("CLEAR-MPS").empty());
}

TEST_F(Formulation, FillRsSkipsBrokenAndFullRingStations) {
  st().wm.assert_fact(F("wp-usable(WP-B)"));
  st().wm.assert_fact(F("wp-base-color(WP-B,BASE_RED)"));
  st().wm.assert_fact(F("holding(R-1,WP-B)"));
  machine("C-RS1", "RS", domain::MachineState::Broken);
  st().refbox.machines["C-RS1"].ring_colors = {1, 2};
  st().refbox.ring_cost = {{1, 2}, {2, 0}};
  order_t o{};
  o.id = 1;
  o.complexity = 1;
  o.nrings = 1;
  o.ring_colors = {1, 0, 0};
  o.quantity_requested = 1;
  o.delivery_period_end = 1000;
  st().refbox.orders[1] = o;
  EXPECT_TRUE(formulate("FILL-RS").empty());
  machine("C-RS1", "RS", domain::MachineState::Idle);
  auto c = formulate("FILL-RS");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].goal.params.at("mps"), "C-RS1");
  EXPECT_EQ(c[0].goal.params.at("rs-before"), "0");
  st().wm.assert_fact(F("rs-filled-with(C-RS1,THREE)"));
  EXPECT_TRUE(formulate("FILL-RS").empty());
}

}  // namespace
}  // namespace rcll::agent
