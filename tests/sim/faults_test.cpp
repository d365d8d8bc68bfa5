#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sim_test_util.h"

namespace rcll::sim {
namespace {
using namespace test;
using domain::BaseColor;
using domain::Team;

int dispense(Harness& h) {
  h.tick({}, {h.mps("C-BS", mps::kDispenseBase, 1, 2)});
  h.run(5);
  return h.world.machine("C-BS")->wp[kSlotOutput];
}

nlohmann::json last_fault(const Harness& h) {
  EXPECT_FALSE(h.faults.empty());
  return h.faults.empty() ? nlohmann::json() : nlohmann::json::parse(h.faults.back().json);
}

// Tests that a retryable grasp failure changes nothing and is reported as a sorted JSON fault.
TEST(Faults, RetryableGraspChangesNothing) {
  Harness h(make_scenario("  failures: {conveyor_get: {p: 1.0, effect: retry}}\n", 1));
  int id = dispense(h);
  SkillStatus s = h.skill(machine_skill(skill::kGetFromConveyor, "C-BS", 2));
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_NE(s.reason.find("injected"), std::string::npos);
  EXPECT_EQ(s.error, skill_error::kHandlingFailed);
  EXPECT_FALSE(s.holding);
  EXPECT_EQ(h.world.machine("C-BS")->wp[kSlotOutput], id);
  EXPECT_TRUE(h.world.machine("C-BS")->ready);
  ASSERT_EQ(h.faults.size(), 1u);
  auto j = last_fault(h);
  EXPECT_EQ(j["robot"], "C-R1");
  EXPECT_EQ(j["kind"], "conveyor_get");
  EXPECT_EQ(j["effect"], "retry");
  EXPECT_EQ(j["workpiece"], id);
  EXPECT_NEAR(j["t"].get<double>(), h.faults.back().t, 1e-9);
  EXPECT_EQ(h.faults.back().json.find("{\"detail\""), 0u);  // keys sorted
}

// Tests that a dropped workpiece lands on the floor, is lost for the machine and the gripper.
TEST(Faults, DropLosesWorkpiece) {
  Harness h(make_scenario("  failures: {conveyor_get: {p: 1.0, effect: drop}}\n", 1));
  int id = dispense(h);
  SkillStatus s = h.skill(machine_skill(skill::kGetFromConveyor, "C-BS", 2));
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_FALSE(s.holding);
  EXPECT_EQ(h.world.workpiece(id)->at, at::kFloor);
  EXPECT_EQ(h.world.machine("C-BS")->wp[kSlotOutput], 0);
  EXPECT_FALSE(h.world.machine("C-BS")->ready);
  EXPECT_EQ(last_fault(h)["effect"], "drop");
}

// Tests that a misplaced put succeeds for the robot but jams the machine's next operation until RESET.
TEST(Faults, MisplacedPutJamsNextOperation) {
  Harness h(make_scenario("  failures: {conveyor_put: {p: 1.0, effect: misplace}}\n", 1));
  h.world.give_workpiece(Team::Cyan, 1, BaseColor::Red);
  SkillStatus s = h.skill(machine_skill(skill::kPutOnConveyor, "C-RS1", 1));
  EXPECT_EQ(s.status, skill::kSucceeded);
  EXPECT_EQ(last_fault(h)["effect"], "misplace");
  auto c = h.mps("C-RS1", mps::kConveyorToMiddle);
  h.tick({}, {c});
  h.run(30);
  EXPECT_TRUE(h.world.machine("C-RS1")->busy());
  EXPECT_NE(h.world.machine("C-RS1")->last_command_id, c.id);
  auto j = last_fault(h);
  EXPECT_EQ(j["machine"], "C-RS1");
  EXPECT_EQ(j["kind"], "jam");
  h.tick({}, {h.mps("C-RS1", mps::kReset)});
  EXPECT_FALSE(h.world.machine("C-RS1")->busy());
  // after the reset the machine works again
  h.world.spawn_workpiece(BaseColor::Red, "C-RS1", kSlotInput);
  h.tick({}, {h.mps("C-RS1", mps::kConveyorToMiddle)});
  h.run(3);
  EXPECT_NE(h.world.machine("C-RS1")->wp[kSlotMiddle], 0);
}

// Tests that a scheduled stuck workpiece blocks the first conveyor move at or after its time.
TEST(Faults, StuckWorkpiece) {
  Harness h(make_scenario("  machine_faults: [{machine: C-RS1, at_s: 2}]\n", 1));
  h.world.spawn_workpiece(BaseColor::Red, "C-RS1", kSlotInput);
  h.tick({}, {h.mps("C-RS1", mps::kConveyorToMiddle)});  // t = 0: before the fault
  h.run(3);
  EXPECT_FALSE(h.world.machine("C-RS1")->busy());
  h.tick({}, {h.mps("C-RS1", mps::kConveyorToOutput)});
  h.run(20);
  EXPECT_TRUE(h.world.machine("C-RS1")->busy());
  EXPECT_EQ(h.world.machine("C-RS1")->wp[kSlotOutput], 0);
  auto j = last_fault(h);
  EXPECT_EQ(j["kind"], "stuck");
  EXPECT_EQ(j["machine"], "C-RS1");
}

// Tests that an outage stops the robot, fails its skill, refuses commands, and ends after its duration.
TEST(Faults, RobotOutage) {
  Harness h(make_scenario("  outages: [{robot: C-R1, at_s: 1.0, for_s: 5}, {robot: C-R2, at_s: 1.0}]\n", 2));
  h.tick({SkillCommand{Team::Cyan, 1, 1, skill::kMoveToPoint, "", 1, 0, 6.5, 5.5, 0}});
  h.run(1.5);
  EXPECT_FALSE(h.world.status(0).active);
  EXPECT_EQ(h.world.status(0).status, skill::kFailed);
  EXPECT_EQ(h.world.status(0).reason, "robot out of order");
  EXPECT_EQ(h.world.status(0).error, skill_error::kOutOfOrder);
  h.run(1);
  Vec2 v = h.world.robot_velocity(0);
  EXPECT_LT(std::hypot(v.x, v.y), 1e-3);
  h.tick({SkillCommand{Team::Cyan, 1, 2, skill::kEnterField}});
  ASSERT_FALSE(h.extra.empty());
  EXPECT_NE(h.extra.back().reason.find("out of order"), std::string::npos);
  EXPECT_EQ(h.extra.back().error, skill_error::kOutOfOrder);
  h.run(4);
  EXPECT_TRUE(h.world.status(0).active);
  EXPECT_FALSE(h.world.status(1).active);  // for good
  h.run(100);
  EXPECT_FALSE(h.world.status(1).active);
  int outages = 0;
  for (const auto& f : h.faults) outages += nlohmann::json::parse(f.json)["kind"] == "outage";
  EXPECT_EQ(outages, 2);
}

// Tests that an injected move failure stops the robot on the way with a reason.
TEST(Faults, MoveFailure) {
  Harness h(make_scenario("  failures: {move: {p: 1.0}}\n", 1));
  SkillStatus s = h.skill(move_to_point(6.5, 5.5, 0));
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_EQ(s.reason, "move failed (injected)");
  EXPECT_EQ(s.error, skill_error::kMoveFailed);
  EXPECT_GT(std::hypot(s.x - 6.5, s.y - 5.5), 0.02);
  EXPECT_EQ(last_fault(h)["kind"], "move");
}

// Tests that failures follow their probability from a stream that is fixed by the seed.
TEST(Faults, ProbabilityAndSeeding) {
  auto run = [](uint64_t seed) {
    Harness h(make_scenario("  failures: {discard: {p: 0.35, effect: retry}}\n  durations: {discard: 0}\n", 1, 0, seed));
    std::vector<bool> fails;
    for (int k = 0; k < 200; ++k) {
      if (!h.world.robots()[0].holding) h.world.give_workpiece(Team::Cyan, 1, BaseColor::Red);
      fails.push_back(h.skill(SkillCommand{Team::Cyan, 1, 0, skill::kDiscard}).status == skill::kFailed);
    }
    return fails;
  };
  auto a = run(7), b = run(7), c = run(8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  int n = 0;
  for (bool f : a) n += f;
  EXPECT_GT(n, 45);
  EXPECT_LT(n, 100);
}

// Tests that a failing robot does not change another robot's random stream.
TEST(Faults, StreamsPerRobot) {
  auto fails_of_r2 = [](bool r1_acts) {
    Harness h(make_scenario("  failures: {discard: {p: 0.5}}\n  durations: {discard: 0}\n", 2));
    std::vector<bool> out;
    for (int k = 0; k < 30; ++k) {
      if (r1_acts) {
        h.world.give_workpiece(Team::Cyan, 1, BaseColor::Red);
        h.skill(SkillCommand{Team::Cyan, 1, 0, skill::kDiscard}, 10, 1);
      }
      if (!h.world.robots()[1].holding) h.world.give_workpiece(Team::Cyan, 2, BaseColor::Red);
      out.push_back(h.skill(SkillCommand{Team::Cyan, 2, 0, skill::kDiscard}, 10, 2).status == skill::kFailed);
    }
    return out;
  };
  EXPECT_EQ(fails_of_r2(true), fails_of_r2(false));
}

}  // namespace
}  // namespace rcll::sim
