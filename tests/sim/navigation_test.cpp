#include <gtest/gtest.h>

#include <cmath>

#include "domain/layout_rules.h"
#include "sim_test_util.h"

namespace rcll::sim {
namespace {
using namespace test;

double min_machine_distance(const World& w, double x, double y) {
  double d = 1e9;
  for (const auto& [n, m] : w.machines()) {
    Obb b{m.pose.x, m.pose.y, m.pose.ori, domain::kMachineDepth / 2, domain::kMachineWidth / 2};
    d = std::min(d, b.distance(x, y));
  }
  return d;
}

// Sends a move to cyan robot 1 and steps until it stops running (at most max_s); returns the
// smallest distance the robot kept from any machine on the way.
double drive_cyan_1(Harness& h, SkillCommand c, double max_s) {
  c.team = domain::Team::Cyan;
  c.robot = 1;
  c.id = 1;
  h.tick({c});
  double dmin = 1e9;
  for (int i = 0; i < static_cast<int>(max_s * 10) && h.world.status(0).status == skill::kRunning; ++i) {
    h.tick();
    domain::Pose2 p = h.world.robot_pose(0);
    dmin = std::min(dmin, min_machine_distance(h.world, p.x, p.y));
  }
  return dmin;
}

// Tests that the distance to an oriented box is zero inside and Euclidean outside.
TEST(Obb, Distance) {
  Obb b{1, 1, M_PI / 2, 0.175, 0.35};
  EXPECT_EQ(b.distance(1, 1), 0.0);
  EXPECT_NEAR(b.distance(1, 1.175 + 0.5), 0.5, 1e-9);  // along local x (world y)
  EXPECT_NEAR(b.distance(1.35 + 0.2, 1), 0.2, 1e-9);
}

// Tests that a planned path keeps the robot radius plus clearance away from every machine.
TEST(Planner, PathAvoidsMachines) {
  Harness h(make_scenario("", 1));
  const auto& pl = h.world.planner();
  // from the cyan insertion area to the C-DS input (across the field)
  auto path = pl.plan(Vec2{4.5, 0.5}, Vec2{h.world.machine("C-DS")->side_pose[0].x, h.world.machine("C-DS")->side_pose[0].y});
  ASSERT_TRUE(path.has_value());
  Vec2 prev{4.5, 0.5};
  for (const auto& q : *path) {
    for (int k = 0; k <= 20; ++k) {
      double t = k / 20.0;
      double x = prev.x + t * (q.x - prev.x), y = prev.y + t * (q.y - prev.y);
      EXPECT_GT(min_machine_distance(h.world, x, y), 0.23 + 0.02) << x << "," << y;
    }
    prev = q;
  }
  EXPECT_LT(path->size(), 20u);  // shortcut by line of sight
}

// Tests that a goal inside a machine or outside the field has no path.
TEST(Planner, UnreachableGoal) {
  Harness h(make_scenario("", 1));
  const auto& pl = h.world.planner();
  EXPECT_FALSE(pl.plan(Vec2{4.5, 0.5}, Vec2{3.5, 3.5}).has_value());   // C-BS centre
  EXPECT_FALSE(pl.plan(Vec2{4.5, 0.5}, Vec2{7.5, 3.5}).has_value());   // outside
  EXPECT_FALSE(pl.free(3.5, 3.5));
  EXPECT_TRUE(pl.free(6.5, 3.5));
}

// Tests that discs (other robots) are avoided when given to the planner.
TEST(Planner, AvoidsDiscs) {
  Harness h(make_scenario("", 1));
  const auto& pl = h.world.planner();
  std::vector<Vec2> discs{{6.5, 4.5}};
  auto path = pl.plan(Vec2{6.5, 3.2}, Vec2{6.5, 5.8}, discs, 0.58);
  ASSERT_TRUE(path.has_value());
  Vec2 prev{6.5, 3.2};
  for (const auto& q : *path) {
    for (int k = 0; k <= 20; ++k) {
      double t = k / 20.0;
      EXPECT_GT(std::hypot(prev.x + t * (q.x - prev.x) - 6.5, prev.y + t * (q.y - prev.y) - 4.5), 0.5);
    }
    prev = q;
  }
  // the disc on the goal makes it unreachable
  EXPECT_FALSE(pl.plan(Vec2{6.5, 3.2}, Vec2{6.5, 4.5}, discs, 0.58).has_value());
}

// Tests that in generated layouts every machine side can be reached from both insertion areas.
TEST(Planner, AllSidesReachableInGeneratedLayouts) {
  SimConfig cfg = make_config("", 3, 3);
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    World w(cfg, domain::generate_layout(seed));
    for (const auto& [name, m] : w.machines())
      for (int side = 0; side < 2; ++side) {
        if (m.type == domain::MachineType::DS && side == 1) continue;
        for (double sx : {4.5, -4.5})
          EXPECT_TRUE(w.planner().plan(Vec2{sx, 0.5}, Vec2{m.side_pose[side].x, m.side_pose[side].y}).has_value())
              << "seed " << seed << " " << name << " side " << side + 1;
      }
  }
}

// Tests that a robot driving across the field to a machine never touches a machine.
TEST(Navigation, DriveNeverTouchesMachines) {
  Harness h(make_scenario("", 1));
  const double dmin = drive_cyan_1(h, move_to_machine("C-CS2", 1), 60);
  EXPECT_EQ(h.world.status(0).status, skill::kSucceeded) << h.world.status(0).reason;
  EXPECT_GT(dmin, 0.23 + 0.01);
}

// Tests that a machine side ringed by machines with ~0.7 m gaps (the 2019 game setup
// benchmark_013: six machines around the field centre) is reached through a gap that the
// normal clearance closes, without touching a machine.
TEST(Navigation, NarrowGapIntoRingedPocket) {
  const std::string text = R"(name: ring
seed: 1
teams:
  cyan: {name: A, robots: 1}
field:
  machines:
    C-BS: {zone: C_Z23, rotation: 90}
    C-CS1: {zone: C_Z14, rotation: 90}
    C-CS2: {zone: M_Z37, rotation: 180}
    C-DS: {zone: C_Z12, rotation: 270}
    C-RS1: {zone: C_Z73, rotation: 90}
    C-RS2: {zone: M_Z64, rotation: 270}
    C-SS: {zone: C_Z36, rotation: 180}
    M-BS: {zone: M_Z23, rotation: 90}
    M-CS1: {zone: M_Z14, rotation: 90}
    M-CS2: {zone: C_Z37, rotation: 0}
    M-DS: {zone: M_Z12, rotation: 270}
    M-RS1: {zone: M_Z73, rotation: 270}
    M-RS2: {zone: C_Z64, rotation: 270}
    M-SS: {zone: M_Z36, rotation: 0}
)";
  Harness h(domain::load_scenario_string(text, "ring.yaml", "."));
  const auto& cs1 = h.world.machines().at("C-CS1");
  const Vec2 goal{cs1.side_pose[1].x, cs1.side_pose[1].y};
  EXPECT_FALSE(h.world.planner().plan(Vec2{4.5, 0.5}, goal).has_value());  // closed at 0.07 m clearance
  const double dmin = drive_cyan_1(h, move_to_machine("C-CS1", 2), 90);
  EXPECT_EQ(h.world.status(0).status, skill::kSucceeded) << h.world.status(0).reason;
  EXPECT_GT(dmin, 0.23);
  EXPECT_LT(std::hypot(h.world.robot_pose(0).x - goal.x, h.world.robot_pose(0).y - goal.y), 0.1);
}

// Tests that two robots swapping places head-on both arrive without overlapping.
TEST(Navigation, HeadOnSwap) {
  Harness h(make_scenario("", 2));
  h.world.teleport(domain::Team::Cyan, 1, {6.5, 3.2, 0});
  h.world.teleport(domain::Team::Cyan, 2, {6.5, 5.8, 0});
  SkillCommand a = move_to_point(6.5, 5.8, 0), b = move_to_point(6.5, 3.2, 0);
  a.robot = 1;
  a.id = 1;
  b.robot = 2;
  b.id = 2;
  h.tick({a, b});
  double dmin = 1e9;
  for (int i = 0; i < 900; ++i) {
    if (h.world.status(0).status != skill::kRunning && h.world.status(1).status != skill::kRunning) break;
    h.tick();
    domain::Pose2 p = h.world.robot_pose(0), q = h.world.robot_pose(1);
    dmin = std::min(dmin, std::hypot(p.x - q.x, p.y - q.y));
  }
  EXPECT_EQ(h.world.status(0).status, skill::kSucceeded) << h.world.status(0).reason;
  EXPECT_EQ(h.world.status(1).status, skill::kSucceeded) << h.world.status(1).reason;
  EXPECT_GT(dmin, 2 * 0.23 - 0.01);
  EXPECT_NEAR(h.world.robot_pose(0).y, 5.8, 0.03);
  EXPECT_NEAR(h.world.robot_pose(1).y, 3.2, 0.03);
}

// Tests that a robot blocked by a standing robot waits, replans around it and arrives.
TEST(Navigation, ReplansAroundStandingRobot) {
  Harness h(make_scenario("", 2));
  h.world.teleport(domain::Team::Cyan, 1, {6.5, 3.2, M_PI / 2});
  h.world.teleport(domain::Team::Cyan, 2, {6.5, 4.5, 0});
  SkillStatus s = h.skill(move_to_point(6.5, 5.8, M_PI / 2), 60, 1);
  EXPECT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_NEAR(h.world.robot_pose(1).x, 6.5, 0.05);  // the standing robot was not pushed away
  EXPECT_NEAR(h.world.robot_pose(1).y, 4.5, 0.05);
}

// Tests that a move whose goal is occupied by another robot fails with a timeout reason.
TEST(Navigation, BlockedGoalTimesOut) {
  Harness h(make_scenario("  nav: {move_timeout_s: 8}\n", 2));
  h.world.teleport(domain::Team::Cyan, 2, {6.5, 4.5, 0});
  h.world.teleport(domain::Team::Cyan, 1, {6.5, 3.0, 0});
  SkillStatus s = h.skill(move_to_point(6.5, 4.5, 0), 30, 1);
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_NE(s.reason.find("timed out"), std::string::npos) << s.reason;
  EXPECT_LT(h.world.time(), 10.0);
}

// Tests that a robot placed overlapping a machine is pushed out by the contact solver.
TEST(Physics, RobotsCollideWithMachines) {
  Harness h(make_scenario("", 1));
  // C-BS stands at (3.5, 3.5) rotated 90 deg: its long side spans x 3.15..3.85 at y 3.325
  h.world.teleport(domain::Team::Cyan, 1, {3.5, 3.2, M_PI / 2});
  EXPECT_LT(min_machine_distance(h.world, 3.5, 3.2), 0.23);
  for (int i = 0; i < 20; ++i) h.tick();
  domain::Pose2 p = h.world.robot_pose(0);
  EXPECT_GT(min_machine_distance(h.world, p.x, p.y), 0.23 - 0.01);
}

// Tests that two overlapping robots are separated by the contact solver.
TEST(Physics, RobotsCollideWithEachOther) {
  Harness h(make_scenario("", 2));
  h.world.teleport(domain::Team::Cyan, 1, {6.3, 4.5, 0});
  h.world.teleport(domain::Team::Cyan, 2, {6.5, 4.5, 0});
  for (int i = 0; i < 20; ++i) h.tick();
  domain::Pose2 a = h.world.robot_pose(0), b = h.world.robot_pose(1);
  EXPECT_GT(std::hypot(a.x - b.x, a.y - b.y), 2 * 0.23 - 0.01);
}

// Tests that speed grows by at most max_accel per second and the turn rate stays within max_omega.
TEST(Physics, AccelerationAndTurnLimits) {
  Harness h(make_scenario("", 1));
  h.world.teleport(domain::Team::Cyan, 1, {6.5, 2.0, 0});
  h.tick({SkillCommand{domain::Team::Cyan, 1, 1, skill::kMoveToPoint, "", 1, 0, 6.5, 6.0, 3.0}});
  Vec2 v0 = h.world.robot_velocity(0);
  double vprev = std::hypot(v0.x, v0.y), dvmax = 0, wmax = 0;
  EXPECT_LE(vprev, 0.1 + 1e-3);
  for (int i = 0; i < 100; ++i) {
    h.tick();
    double w = 0;
    Vec2 v = h.world.robot_velocity(0, &w);
    double sp = std::hypot(v.x, v.y);
    dvmax = std::max(dvmax, std::fabs(sp - vprev));
    wmax = std::max(wmax, std::fabs(w));
    vprev = sp;
  }
  EXPECT_LE(dvmax, 1.0 * 0.1 + 1e-3);
  EXPECT_LE(wmax, 1.0 + 1e-3);
  EXPECT_GT(wmax, 0.9);
  EXPECT_EQ(h.world.status(0).status, skill::kSucceeded) << h.world.status(0).reason;
}

}  // namespace
}  // namespace rcll::sim
