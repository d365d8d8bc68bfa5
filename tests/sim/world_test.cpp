#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_util.h"

namespace rcll::sim {
namespace {
using namespace test;

// Tests that robots start in their team's insertion area, facing the field, and stand still.
TEST(World, RobotsStartInInsertionArea) {
  Harness h(make_scenario("", 3, 3));
  ASSERT_EQ(h.world.robots().size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    domain::Pose2 p = h.world.robot_pose(i);
    bool cyan = h.world.robots()[i].team == domain::Team::Cyan;
    EXPECT_GE(cyan ? p.x : -p.x, 4.0);
    EXPECT_LE(cyan ? p.x : -p.x, 7.0);
    EXPECT_GT(p.y, 0.0);
    EXPECT_LT(p.y, 1.0);
  }
  h.run(2);
  EXPECT_NEAR(h.world.robot_pose(0).x, 4.5, 1e-4);
  EXPECT_NEAR(h.world.robot_pose(0).y, 0.5, 1e-4);
}

// Tests that the 14 machines stand at their zone centres with their layout rotation.
TEST(World, MachinesAtZoneCentres) {
  Harness h(make_scenario());
  ASSERT_EQ(h.world.machines().size(), 14u);
  const MachineState* bs = h.world.machine("C-BS");
  ASSERT_NE(bs, nullptr);
  EXPECT_NEAR(bs->pose.x, 3.5, 1e-9);
  EXPECT_NEAR(bs->pose.y, 3.5, 1e-9);
  EXPECT_NEAR(bs->pose.ori, M_PI / 2, 1e-9);
  // input side faces the rotation: C-BS input is north of it
  EXPECT_GT(bs->side_pose[0].y, bs->pose.y + 0.5);
  EXPECT_LT(bs->side_pose[1].y, bs->pose.y - 0.5);
}

// Tests that MOVE_TO_POINT reaches the target pose within tolerance and respects the speed limit.
TEST(World, MoveToPointArrives) {
  Harness h(make_scenario("", 1));
  SkillCommand c = move_to_point(6.5, 3.5, 0.0);
  c.team = domain::Team::Cyan;
  c.robot = 1;
  c.id = 7;
  h.tick({c});
  double vmax = 0;
  int ticks = 0;
  while (h.world.status(0).status == skill::kRunning && ticks < 600) {
    h.tick();
    Vec2 v = h.world.robot_velocity(0);
    vmax = std::max(vmax, std::hypot(v.x, v.y));
    ++ticks;
  }
  SkillStatus s = h.world.status(0);
  EXPECT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_EQ(s.id, 7);
  EXPECT_NEAR(s.x, 6.5, 0.03);
  EXPECT_NEAR(s.y, 3.5, 0.03);
  EXPECT_NEAR(s.ori, 0.0, 0.05);
  EXPECT_LE(vmax, 1.0 + 1e-3);
  // about 3.4 m: more than 3.4 s at 1 m/s, far less than the timeout
  EXPECT_GT(ticks, 34);
  EXPECT_LT(ticks, 150);
}

// Tests that MOVE_TO_MACHINE stops at the side pose given by domain::machine_side_pose.
TEST(World, MoveToMachineSide) {
  Harness h(make_scenario("", 1));
  SkillStatus s = h.skill(move_to_machine("C-BS", 2));
  ASSERT_EQ(s.status, skill::kSucceeded) << s.reason;
  const auto& sp = h.world.machine("C-BS")->side_pose[1];
  EXPECT_NEAR(s.x, sp.x, 0.03);
  EXPECT_NEAR(s.y, sp.y, 0.03);
  EXPECT_NEAR(std::remainder(s.ori - sp.ori, 2 * M_PI), 0.0, 0.05);
}

}  // namespace
}  // namespace rcll::sim
