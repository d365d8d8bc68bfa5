#include "sim/controller.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rcll::sim::control {
namespace {

const RobotParams kRobot{};  // radius 0.23, 1 m/s, 1 rad/s, 1 m/s^2, 2 rad/s^2
const ControllerParams kCtl{};

// Tests that waypoints within waypoint_reached_m are skipped, but never the last one.
TEST(Controller, NextWaypointSkipsReachedButNotTheLast) {
  const std::vector<Vec2> path{{0.1, 0}, {0.2, 0}, {1.0, 0}, {1.05, 0}};
  EXPECT_EQ(next_waypoint(path, 0, Vec2{0.1, 0}, kCtl), 2u);   // 0 and 1 are within 0.15 m
  EXPECT_EQ(next_waypoint(path, 0, Vec2{-0.5, 0}, kCtl), 0u);  // none reached yet
  EXPECT_EQ(next_waypoint(path, 2, Vec2{1.04, 0}, kCtl), 3u);  // stops at the last one
  EXPECT_EQ(next_waypoint(path, 3, Vec2{1.05, 0}, kCtl), 3u);
  ControllerParams wide = kCtl;
  wide.waypoint_reached_m = 1.0;
  EXPECT_EQ(next_waypoint(path, 0, Vec2{0.1, 0}, wide), 3u);
}

// Tests that a robot on the way ahead blocks, one behind or beside the way does not, and who yields.
TEST(Controller, FindBlockerAheadOnly) {
  const Vec2 p{0, 0}, u{1, 0};
  // robot 1 (self) heads +x for 2 m; robot 0 stands 0.8 m ahead
  std::vector<OtherRobot> robots{{{0.8, 0}, false}, {p, true}};
  Blocker b = find_blocker(1, p, u, 2.0, 0.0, robots, kRobot, kCtl);
  EXPECT_TRUE(b.blocked);
  EXPECT_TRUE(b.yield);  // standing, and of higher priority
  EXPECT_EQ(b.index, 0u);
  // the same robot behind: no blocker
  robots[0].pos = Vec2{-0.8, 0};
  EXPECT_FALSE(find_blocker(1, p, u, 2.0, 0.0, robots, kRobot, kCtl).blocked);
  // beside the way, farther than 2 radius + gap from it
  robots[0].pos = Vec2{0.8, 2 * kRobot.radius + kCtl.blocker_gap_m + 0.01};
  EXPECT_FALSE(find_blocker(1, p, u, 2.0, 0.0, robots, kRobot, kCtl).blocked);
  // ahead, but beyond the look-ahead of a standing robot (0.45 m) and the waypoint is far
  robots[0].pos = Vec2{1.5, 0};
  EXPECT_FALSE(find_blocker(1, p, u, 2.0, 0.0, robots, kRobot, kCtl).blocked);
  // at 1 m/s the look-ahead grows by 1.5 * v^2 / (2 a) = 0.75 m: now it blocks
  EXPECT_TRUE(find_blocker(1, p, u, 2.0, 1.0, robots, kRobot, kCtl).blocked);
  // no heading (at the waypoint): nothing blocks
  robots[0].pos = Vec2{0.3, 0};
  EXPECT_FALSE(find_blocker(1, p, u, 0.0, 0.0, robots, kRobot, kCtl).blocked);
}

// Tests that a driving robot of lower priority (higher index) does not make this one yield.
TEST(Controller, FindBlockerPriority) {
  const Vec2 p{0, 0}, u{0, 1};
  std::vector<OtherRobot> robots{{p, true}, {{0, 0.6}, true}};
  Blocker b = find_blocker(0, p, u, 3.0, 0.0, robots, kRobot, kCtl);
  EXPECT_TRUE(b.blocked);
  EXPECT_FALSE(b.yield);
  EXPECT_EQ(b.index, 1u);
  robots[1].driving = false;  // standing: an obstacle to plan around
  EXPECT_TRUE(find_blocker(0, p, u, 3.0, 0.0, robots, kRobot, kCtl).yield);
}

// Tests the speed profile: full speed far from a stop, braking near the last waypoint, slower before sharp corners.
TEST(Controller, SpeedProfile) {
  const Vec2 p{0, 0}, tgt{5, 0}, u{1, 0};
  const double h = 0.025;
  Twist far = speed_profile(p, tgt, nullptr, 5.0, u, 0.0, 1.0, h, kRobot, kCtl);
  EXPECT_DOUBLE_EQ(far.vx, 1.0);
  EXPECT_DOUBLE_EQ(far.vy, 0.0);
  EXPECT_EQ(far.omega, 0.0);
  // 0.1 m before the stop: sqrt(2 * 1 * 0.8 * 0.1) = 0.4 m/s
  Twist near = speed_profile(p, Vec2{0.1, 0}, nullptr, 0.1, u, 0.0, 1.0, h, kRobot, kCtl);
  EXPECT_NEAR(near.vx, std::sqrt(0.16), 1e-12);
  // a very short rest: at most half of it in one sub-step
  Twist tiny = speed_profile(p, Vec2{0.001, 0}, nullptr, 0.001, u, 0.0, 1.0, h, kRobot, kCtl);
  EXPECT_NEAR(tiny.vx, 0.5 * 0.001 / h, 1e-12);
  // a waypoint 0.1 m ahead with a straight continuation: no slow-down
  const Vec2 straight{1, 0}, square{0.1, 1}, back{-1, 0};
  EXPECT_DOUBLE_EQ(speed_profile(p, Vec2{0.1, 0}, &straight, 0.1, u, 0.0, 1.0, h, kRobot, kCtl).vx, 1.0);
  // a right-angle corner: the corner speed is corner_min_speed, plus what 0.1 m of braking allows
  const double vc = kCtl.corner_min_speed;
  EXPECT_NEAR(speed_profile(p, Vec2{0.1, 0}, &square, 0.1, u, 0.0, 1.0, h, kRobot, kCtl).vx,
              std::sqrt(vc * vc + 2 * 0.8 * 0.1), 1e-12);
  EXPECT_NEAR(speed_profile(p, Vec2{0.1, 0}, &back, 0.1, u, 0.0, 1.0, h, kRobot, kCtl).vx,
              std::sqrt(vc * vc + 2 * 0.8 * 0.1), 1e-12);
  // turning: the sign follows dth, the magnitude is capped by max_omega
  EXPECT_DOUBLE_EQ(speed_profile(p, tgt, nullptr, 5.0, u, 2.0, 1.0, h, kRobot, kCtl).omega, 1.0);
  EXPECT_DOUBLE_EQ(speed_profile(p, tgt, nullptr, 5.0, u, -2.0, 1.0, h, kRobot, kCtl).omega, -1.0);
}

// Tests that the acceleration limits bound the change per sub-step and that a standing robot is left alone.
TEST(Controller, LimitAcceleration) {
  const double h = 0.025;
  VelocityCommand c = limit_acceleration(Twist{}, Twist{1, 0, 1}, h, kRobot, kCtl);
  EXPECT_TRUE(c.write);
  EXPECT_NEAR(c.v.vx, kRobot.max_accel * h, 1e-15);
  EXPECT_NEAR(c.v.omega, kRobot.max_alpha * h, 1e-15);
  // diagonal: the limit is on the norm of the change
  c = limit_acceleration(Twist{}, Twist{1, 1, 0}, h, kRobot, kCtl);
  EXPECT_NEAR(std::hypot(c.v.vx, c.v.vy), kRobot.max_accel * h, 1e-15);
  // a small change is taken whole
  c = limit_acceleration(Twist{0.5, 0, 0}, Twist{0.51, 0, 0}, h, kRobot, kCtl);
  EXPECT_DOUBLE_EQ(c.v.vx, 0.51);
  // standing and told to stand: nothing to write
  EXPECT_FALSE(limit_acceleration(Twist{}, Twist{}, h, kRobot, kCtl).write);
  // almost stopped: snapped to exactly 0 and written once
  c = limit_acceleration(Twist{1e-7, 0, 0}, Twist{}, h, kRobot, kCtl);
  EXPECT_TRUE(c.write);
  EXPECT_EQ(c.v.vx, 0.0);
}

}  // namespace
}  // namespace rcll::sim::control
