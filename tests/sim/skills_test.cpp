#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_util.h"

namespace rcll::sim {
namespace {
using namespace test;
using domain::BaseColor;
using domain::Team;

// Dispenses a base at the C-BS output and waits for it.
int dispense(Harness& h, BaseColor col = BaseColor::Red) {
  h.tick({}, {h.mps("C-BS", mps::kDispenseBase, static_cast<int>(col), 2)});
  h.run(5);
  return h.world.machine("C-BS")->wp[kSlotOutput];
}

// Tests that GET_FROM_CONVEYOR takes the grasp time and moves the output workpiece into the gripper.
TEST(Skills, GetFromConveyor) {
  Harness h(make_scenario("", 1));
  int id = dispense(h);
  ASSERT_EQ(id, 1001);
  EXPECT_TRUE(h.world.machine("C-BS")->ready);
  ASSERT_EQ(h.skill(move_to_machine("C-BS", 2)).status, skill::kSucceeded);
  double t0 = h.world.time();
  SkillStatus s = h.skill(machine_skill(skill::kGetFromConveyor, "C-BS", 2));
  ASSERT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_NEAR(h.world.time() - t0, 10.0, 0.25);  // default grasp 10 s
  EXPECT_TRUE(s.holding);
  EXPECT_EQ(h.world.robots()[0].holding, id);
  const Workpiece* w = h.world.workpiece(id);
  EXPECT_EQ(w->at, at::kGripper);
  EXPECT_EQ(w->holder, "C-R1");
  EXPECT_EQ(h.world.machine("C-BS")->wp[kSlotOutput], 0);
  EXPECT_FALSE(h.world.machine("C-BS")->ready);
  // the held workpiece follows the robot
  domain::Pose2 p = h.world.robot_pose(0);
  EXPECT_NEAR(std::hypot(w->x - p.x, w->y - p.y), 0.26, 0.01);
}

// Tests that a machine skill far from the machine drives there first.
TEST(Skills, MachineSkillDrivesFirst) {
  Harness h(make_scenario("", 1));
  dispense(h);
  SkillStatus s = h.skill(machine_skill(skill::kGetFromConveyor, "C-BS", 2));
  ASSERT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_NEAR(s.x, h.world.machine("C-BS")->side_pose[1].x, 0.03);
}

// Tests that a get from an empty conveyor fails with a reason and the gripper stays empty.
TEST(Skills, GetFromEmptyConveyorFails) {
  Harness h(make_scenario("", 1));
  SkillStatus s = h.skill(machine_skill(skill::kGetFromConveyor, "C-BS", 2));
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_NE(s.reason.find("no workpiece"), std::string::npos) << s.reason;
  EXPECT_EQ(s.error, skill_error::kNoWorkpiece);
  EXPECT_FALSE(s.holding);
}

// Tests that GET_FROM_SHELF takes a slot's cap carrier once; the emptied slot then fails.
TEST(Skills, GetFromShelf) {
  Harness h(make_scenario("", 1));
  const MachineState* cs = h.world.machine("C-CS2");
  int id = cs->shelf[1];
  ASSERT_NE(id, 0);
  EXPECT_EQ(domain::base_of_barcode(id), BaseColor::Clear);
  EXPECT_EQ(h.world.workpiece(id)->cap, domain::CapColor::Black);  // CS2 default: black caps
  EXPECT_EQ(h.world.workpiece(h.world.machine("C-CS1")->shelf[0])->cap, domain::CapColor::Grey);
  SkillStatus s = h.skill(machine_skill(skill::kGetFromShelf, "C-CS2", 1, 1));
  ASSERT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_EQ(h.world.robots()[0].holding, id);
  EXPECT_EQ(cs->shelf[1], 0);
  EXPECT_EQ(h.world.workpiece(id)->at, at::kGripper);
  // drop it and try the same slot again
  ASSERT_EQ(h.skill(SkillCommand{Team::Cyan, 1, 0, skill::kDiscard}).status, skill::kSucceeded);
  s = h.skill(machine_skill(skill::kGetFromShelf, "C-CS2", 1, 1));
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_NE(s.reason.find("empty"), std::string::npos) << s.reason;
  EXPECT_EQ(s.error, skill_error::kShelfEmpty);
}

// Tests that PUT_ON_CONVEYOR makes the held piece the input workpiece; an occupied input refuses one.
TEST(Skills, PutOnConveyor) {
  Harness h(make_scenario("", 1));
  h.world.give_workpiece(Team::Cyan, 1, BaseColor::Black);
  int id = h.world.robots()[0].holding;
  EXPECT_EQ(domain::base_of_barcode(id), BaseColor::Black);
  SkillStatus s = h.skill(machine_skill(skill::kPutOnConveyor, "C-RS1", 1));
  ASSERT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_FALSE(s.holding);
  EXPECT_EQ(h.world.machine("C-RS1")->wp[kSlotInput], id);
  EXPECT_EQ(h.world.workpiece(id)->at, at::kMachine);
  EXPECT_EQ(h.world.workpiece(id)->holder, "C-RS1");
  h.world.give_workpiece(Team::Cyan, 1, BaseColor::Red);
  s = h.skill(machine_skill(skill::kPutOnConveyor, "C-RS1", 1));
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_NE(s.reason.find("occupied"), std::string::npos) << s.reason;
  EXPECT_EQ(s.error, skill_error::kOccupied);
  EXPECT_TRUE(s.holding);
}

// Tests that PUT_ON_SLIDE adds the workpiece to the RS slide and counts it.
TEST(Skills, PutOnSlide) {
  Harness h(make_scenario("", 1));
  h.world.give_workpiece(Team::Cyan, 1, BaseColor::Silver);
  int id = h.world.robots()[0].holding;
  SkillStatus s = h.skill(machine_skill(skill::kPutOnSlide, "C-RS1", 1));
  ASSERT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_EQ(h.world.machine("C-RS1")->slide_count, 1);
  EXPECT_EQ(h.world.workpiece(id)->at, at::kSlide);
  // not an RS: refused at once
  h.world.give_workpiece(Team::Cyan, 1, BaseColor::Silver);
  s = h.skill(machine_skill(skill::kPutOnSlide, "C-BS", 1));
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_NE(s.reason.find("no slide"), std::string::npos);
}

// Tests that DISCARD removes the held workpiece from the game where the robot stands.
TEST(Skills, Discard) {
  Harness h(make_scenario("", 1));
  h.world.give_workpiece(Team::Cyan, 1, BaseColor::Red);
  int id = h.world.robots()[0].holding;
  double t0 = h.world.time();
  SkillStatus s = h.skill(SkillCommand{Team::Cyan, 1, 0, skill::kDiscard});
  ASSERT_EQ(s.status, skill::kSucceeded);
  EXPECT_NEAR(h.world.time() - t0, 2.0, 0.15);
  EXPECT_FALSE(s.holding);
  EXPECT_EQ(h.world.workpiece(id)->at, at::kDiscarded);
  s = h.skill(SkillCommand{Team::Cyan, 1, 0, skill::kDiscard});
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_EQ(s.reason, "gripper is empty");
  EXPECT_EQ(s.error, skill_error::kGripperEmpty);
}

// Tests that ENTER_FIELD takes each robot out of the insertion area to a distinct free spot.
TEST(Skills, EnterField) {
  Harness h(make_scenario("", 3));
  std::vector<SkillCommand> cmds;
  for (int r = 1; r <= 3; ++r) cmds.push_back(SkillCommand{Team::Cyan, r, 100 + r, skill::kEnterField});
  h.tick(cmds);
  for (int i = 0; i < 300; ++i) h.tick();
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(h.world.status(i).status, skill::kSucceeded) << h.world.status(i).reason;
    EXPECT_GT(h.world.robot_pose(i).y, 1.0 + 0.23);
    EXPECT_TRUE(h.world.planner().free(h.world.robot_pose(i).x, h.world.robot_pose(i).y));
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GT(std::hypot(h.world.robot_pose(i).x - h.world.robot_pose(j).x,
                           h.world.robot_pose(i).y - h.world.robot_pose(j).y),
                0.5);
  }
}

// Tests that ENTER_FIELD for a robot already in the field succeeds at once without moving it.
TEST(Skills, EnterFieldWhenInField) {
  Harness h(make_scenario("", 1));
  h.world.teleport(Team::Cyan, 1, {6.5, 3.5, 0});
  SkillStatus s = h.skill(SkillCommand{Team::Cyan, 1, 0, skill::kEnterField});
  EXPECT_EQ(s.status, skill::kSucceeded);
  EXPECT_NEAR(s.x, 6.5, 1e-3);
  EXPECT_NEAR(s.y, 3.5, 1e-3);
}

// Tests that a second skill while one runs is refused with a reason, and the first goes on.
TEST(Skills, BusyRobotRefusesSecondSkill) {
  Harness h(make_scenario("", 1));
  h.tick({SkillCommand{Team::Cyan, 1, 1, skill::kMoveToPoint, "", 1, 0, 6.5, 3.5, 0}});
  h.tick({SkillCommand{Team::Cyan, 1, 2, skill::kMoveToPoint, "", 1, 0, 6.5, 4.5, 0}});
  ASSERT_EQ(h.extra.size(), 1u);
  EXPECT_EQ(h.extra[0].id, 2);
  EXPECT_EQ(h.extra[0].status, skill::kFailed);
  EXPECT_NE(h.extra[0].reason.find("busy"), std::string::npos);
  EXPECT_EQ(h.extra[0].error, skill_error::kBusy);
  EXPECT_EQ(h.world.status(0).id, 1);
  EXPECT_EQ(h.world.status(0).status, skill::kRunning);
  // the same command again (a repeat) is ignored silently
  h.tick({SkillCommand{Team::Cyan, 1, 1, skill::kMoveToPoint, "", 1, 0, 6.5, 3.5, 0}});
  EXPECT_EQ(h.extra.size(), 1u);
}

// Tests that STOP aborts a running skill, reporting it FAILED, and the robot comes to rest.
TEST(Skills, StopAborts) {
  Harness h(make_scenario("", 1));
  h.tick({SkillCommand{Team::Cyan, 1, 1, skill::kMoveToPoint, "", 1, 0, 6.5, 3.5, 0}});
  h.run(1.5);
  h.tick({SkillCommand{Team::Cyan, 1, 2, skill::kStop}});
  ASSERT_EQ(h.extra.size(), 1u);
  EXPECT_EQ(h.extra[0].id, 1);
  EXPECT_EQ(h.extra[0].reason, "aborted by STOP");
  EXPECT_EQ(h.extra[0].error, skill_error::kAborted);
  EXPECT_EQ(h.world.status(0).id, 2);
  EXPECT_EQ(h.world.status(0).status, skill::kSucceeded);
  h.run(2);
  Vec2 v = h.world.robot_velocity(0);
  EXPECT_LT(std::hypot(v.x, v.y), 1e-3);
}

// Tests that bad skill commands (unknown names, bad sides/slots, NaN, full gripper) fail with reasons.
TEST(Skills, BadCommandsFail) {
  Harness h(make_scenario("", 1));
  auto expect_fail = [&](SkillCommand c, const std::string& part) {
    SkillStatus s = h.skill(c);
    EXPECT_EQ(s.status, skill::kFailed);
    EXPECT_NE(s.reason.find(part), std::string::npos) << s.reason;
    EXPECT_NE(s.error, skill_error::kNone) << s.reason;
  };
  expect_fail(move_to_machine("C-XX", 1), "unknown machine");
  expect_fail(SkillCommand{Team::Cyan, 1, 0, 42}, "unknown skill");
  expect_fail(move_to_point(3.5, 3.5, 0), "unreachable");
  expect_fail(move_to_point(9, 3, 0), "unreachable");
  expect_fail(move_to_point(std::nan(""), 3, 0), "not a number");
  expect_fail(machine_skill(skill::kGetFromShelf, "C-BS", 1, 0), "no shelf");
  expect_fail(machine_skill(skill::kGetFromShelf, "C-CS1", 1, 5), "bad shelf slot");
  expect_fail(move_to_machine("C-DS", 2), "no output side");
  expect_fail(move_to_machine("C-BS", 7), "bad side");
  expect_fail(machine_skill(skill::kPutOnConveyor, "C-BS", 1), "gripper is empty");
  h.world.give_workpiece(Team::Cyan, 1, BaseColor::Red);
  expect_fail(machine_skill(skill::kGetFromConveyor, "C-BS", 2), "already holds");
  expect_fail(machine_skill(skill::kPutOnConveyor, "C-BS", 2), "input conveyor");
}

}  // namespace
}  // namespace rcll::sim

namespace rcll::sim {
namespace {
using namespace test;

// Tests EXPLORE: the robot drives near the point and reports the machines within 2 m with their
// layout zone and rotation, nearest first; a point on a machine is replaced by a free spot.
TEST(Skills, ExploreReportsMachinesInSight) {
  Harness h(make_scenario("", 1));
  const auto& bs = h.world.machines().at("C-BS");  // C_Z44, 90 deg in the default layout
  SkillCommand c;
  c.skill = skill::kExplore;
  c.x = bs.pose.x;  // on the machine itself
  c.y = bs.pose.y - 1.2;
  SkillStatus s = h.skill(c);
  ASSERT_EQ(s.status, skill::kSucceeded) << s.reason;
  ASSERT_FALSE(s.seen.empty());
  bool found = false;
  for (const auto& m : s.seen) {
    const auto& mm = h.world.machines().at(m.machine);
    EXPECT_LE(std::hypot(mm.pose.x - s.x, mm.pose.y - s.y), 2.0 + 1e-9) << m.machine;
    if (m.machine == "C-BS") {
      found = true;
      EXPECT_EQ(m.zone, domain::zone_from_name("C_Z44")->code());
      EXPECT_EQ(m.rotation, 90);
    }
  }
  EXPECT_TRUE(found);
  for (std::size_t k = 1; k < s.seen.size(); ++k) {
    const auto& a = h.world.machines().at(s.seen[k - 1].machine);
    const auto& b = h.world.machines().at(s.seen[k].machine);
    EXPECT_LE(std::hypot(a.pose.x - s.x, a.pose.y - s.y), std::hypot(b.pose.x - s.x, b.pose.y - s.y) + 1e-9);
  }
  // a point on a machine: the robot looks out from the nearest free spot
  c.x = bs.pose.x;
  c.y = bs.pose.y;
  s = h.skill(c);
  EXPECT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_TRUE(h.world.planner().free(s.x, s.y));
  // outside the field
  c.x = 9;
  s = h.skill(c);
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_NE(s.reason.find("outside the field"), std::string::npos) << s.reason;
  EXPECT_TRUE(s.seen.empty());
}

// Tests that EXPLORE looks out from beside a robot parked on its spot: before, it pushed against
// it for the whole move timeout (90 s) and failed (robocup-2019: a robot idle after its own
// exploration on a look-out of the other team).
TEST(Skills, ExploreLooksOutBesideAParkedRobot) {
  Harness h(make_scenario("", 2));
  const double x = 2.5, y = 2.5;  // C_Z33, free in this layout
  ASSERT_TRUE(h.world.planner().free(x, y));
  SkillStatus parked = h.skill(move_to_point(x, y, 0), 120, 2);
  ASSERT_EQ(parked.status, skill::kSucceeded) << parked.reason;
  SkillCommand c;
  c.skill = skill::kExplore;
  c.x = x;
  c.y = y;
  const double t0 = h.world.time();
  SkillStatus s = h.skill(c, 120, 1);
  ASSERT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_LT(h.world.time() - t0, 60.0);
  const auto p1 = h.world.robot_pose(h.index(domain::Team::Cyan, 1));
  const auto p2 = h.world.robot_pose(h.index(domain::Team::Cyan, 2));
  EXPECT_GE(std::hypot(p1.x - p2.x, p1.y - p2.y), 2 * 0.23);
  EXPECT_LE(std::hypot(p1.x - x, p1.y - y), 1.0);  // still a look-out near the point
  EXPECT_LE(std::hypot(p2.x - x, p2.y - y), 0.2);  // the parked robot was not pushed away
}

// Tests that an EXPLORE whose look-out another robot takes while it drives there (robot 2 parks
// on it first) looks out from beside it instead of waiting for the 90 s move timeout.
TEST(Skills, ExploreMovesItsLookOutWhenARobotParksOnIt) {
  Harness h(make_scenario("", 2));
  const double x = 2.5, y = 4.5;  // C_Z35, free in this layout
  ASSERT_TRUE(h.world.planner().free(x, y));
  ASSERT_TRUE(h.world.planner().free(x, y - 1.5));
  ASSERT_EQ(h.skill(move_to_point(x, y - 1.5, 0), 120, 2).status, skill::kSucceeded);
  SkillCommand e;
  e.skill = skill::kExplore;
  e.x = x;
  e.y = y;
  e.team = domain::Team::Cyan;
  e.robot = 1;
  e.id = h.next_id++;
  SkillCommand m = move_to_point(x, y, 0);
  m.team = domain::Team::Cyan;
  m.robot = 2;
  m.id = h.next_id++;
  h.tick({e});  // robot 1 picks the free look-out (x, y) ...
  h.tick({m});  // ... and robot 2, 1.5 m from it, takes it first
  const int r1 = h.index(domain::Team::Cyan, 1), r2 = h.index(domain::Team::Cyan, 2);
  const double t0 = h.world.time();
  for (int k = 0; k < 1200 && h.world.status(r1).status == skill::kRunning; ++k) h.tick();
  ASSERT_EQ(h.world.status(r2).status, skill::kSucceeded) << h.world.status(r2).reason;
  ASSERT_EQ(h.world.status(r1).status, skill::kSucceeded) << h.world.status(r1).reason;
  EXPECT_LT(h.world.time() - t0, 60.0);
  const auto p1 = h.world.robot_pose(r1), p2 = h.world.robot_pose(r2);
  EXPECT_LE(std::hypot(p2.x - x, p2.y - y), 0.2);
  EXPECT_GE(std::hypot(p1.x - p2.x, p1.y - p2.y), 2 * 0.23);
  EXPECT_LE(std::hypot(p1.x - x, p1.y - y), 1.0);
}

// Tests sim.nav.wait_beside_taken_point: a go-wait (MOVE_TO_POINT) to a point another robot
// stands on ends beside it, within 1 m and without pushing it; without the option it pushes
// for the whole move timeout and fails (robocup-2019: the waiting points of neighbouring machine
// sides can be one zone, where a robot of the team already waits).
TEST(Skills, GoWaitWaitsBesideARobotOnItsPoint) {
  for (bool beside : {true, false}) {
    Harness h(make_scenario(beside ? "  nav: {wait_beside_taken_point: true}\n" : "", 2));
    const double x = 2.5, y = 2.5;  // C_Z33, free in this layout
    ASSERT_TRUE(h.world.planner().free(x, y));
    ASSERT_EQ(h.skill(move_to_point(x, y, 0), 120, 2).status, skill::kSucceeded);
    const double t0 = h.world.time();
    SkillStatus s = h.skill(move_to_point(x, y, 0), 120, 1);
    const auto p1 = h.world.robot_pose(h.index(domain::Team::Cyan, 1));
    const auto p2 = h.world.robot_pose(h.index(domain::Team::Cyan, 2));
    EXPECT_LE(std::hypot(p2.x - x, p2.y - y), 0.2);  // the robot on the point was not pushed away
    if (beside) {
      ASSERT_EQ(s.status, skill::kSucceeded) << s.reason;
      EXPECT_LT(h.world.time() - t0, 60.0);
      EXPECT_GE(std::hypot(p1.x - p2.x, p1.y - p2.y), 2 * 0.23);
      EXPECT_LE(std::hypot(p1.x - x, p1.y - y), 1.0);
    } else {
      EXPECT_EQ(s.status, skill::kFailed);
      EXPECT_EQ(s.error, skill_error::kMoveTimeout) << s.reason;
      EXPECT_GE(h.world.time() - t0, 90.0);
    }
  }
}

}  // namespace
}  // namespace rcll::sim

namespace rcll::sim {
namespace {
using namespace test;

// Tests sim.shelf_refill_s: the field crew puts three new carriers (the shelf's cap colour) on
// a CS shelf that has been empty that long; without it the shelf stays empty.
TEST(Skills, EmptyShelfIsRefilled) {
  for (double refill : {0.0, 20.0}) {
    Harness h(make_scenario(refill > 0 ? "  shelf_refill_s: 20\n" : "", 1));
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(h.skill(machine_skill(skill::kGetFromShelf, "C-CS1", 1, k)).status, skill::kSucceeded);
      SkillCommand d;
      d.skill = skill::kDiscard;
      ASSERT_EQ(h.skill(d).status, skill::kSucceeded);
    }
    const auto& cs = h.world.machines().at("C-CS1");
    ASSERT_EQ(cs.shelf[0] + cs.shelf[1] + cs.shelf[2], 0);
    // it ran empty during the last grasp (shelf_get 10 s) and the discard (2 s) before now
    const double seen_empty = h.world.time();
    double refilled = -1;
    for (int i = 0; i < 400 && refilled < 0; ++i) {
      h.tick();
      if (cs.shelf[0]) refilled = h.world.time();
    }
    if (refill > 0) {
      ASSERT_GT(refilled, 0);
      EXPECT_GT(refilled - seen_empty, 20.0 - 12.5);
      EXPECT_LE(refilled - seen_empty, 20.0 + 0.15);
      for (int k = 0; k < 3; ++k) {
        ASSERT_NE(cs.shelf[k], 0);
        EXPECT_EQ(h.world.workpieces().at(cs.shelf[k]).cap, domain::CapColor::Grey);  // CS1 default
        EXPECT_EQ(h.world.workpieces().at(cs.shelf[k]).base, domain::BaseColor::Clear);
      }
      EXPECT_EQ(h.skill(machine_skill(skill::kGetFromShelf, "C-CS1", 1, 0)).status, skill::kSucceeded);
    } else {
      EXPECT_LT(refilled, 0) << "no field crew: the shelf stays empty";
    }
  }
}

}  // namespace
}  // namespace rcll::sim
