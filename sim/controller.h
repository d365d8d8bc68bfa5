#pragma once
// The robot's drive controller, as pure functions of what the robot knows in one physics
// sub-step: which waypoint to head for, whether a robot blocks the way, the speed profile
// towards the waypoint, and the acceleration limits on the velocity sent to the body.
// No Box2D, no World, no randomness: World::control_robot (sim/driving.cpp) reads the bodies,
// calls these, and writes the result back; fault injection stays there.
#include <cmath>
#include <cstddef>
#include <vector>

#include "sim/config.h"
#include "sim/navigation.h"

namespace rcll::sim::control {

/// The controller's tuning. None of these is a measured value of a real robot: they were chosen
/// by hand when the ideal robot was written (a 0.1 m planner grid, a 1 m/s disc robot of
/// radius 0.23 m) and tuned until robots crossed the default field without bumping or
/// oscillating. The golden game logs depend on every bit of them: change one only in a commit
/// that updates the log hashes. The robot's kinematic limits are in RobotParams (sim.robot).
struct ControllerParams {
  // path following
  double waypoint_reached_m = 0.15;  // a waypoint this close counts as passed (1.5 grid cells); never the last
  double detour_done_m = 0.05;       // a detour (backing out of a deadlock) ends this close to its last point
  double arrive_m = 0.02;            // arrived: this close to the goal position ...
  double arrive_rad = 0.03;          // ... and facing the goal orientation within this
  double heading_eps_m = 1e-9;       // closer to the waypoint than this: no heading, no blocker test
  // blocker detection
  double look_base_m = 0.45;         // look-ahead for robots on the way: this ...
  double look_brake_factor = 1.5;    // ... plus this times the braking distance v^2 / (2 max_accel)
  double blocker_gap_m = 0.04;       // blocked when the way passes closer than 2 radius + this to a robot ...
  double closing_min_m = 0.05;       // ... and comes at least this much closer than the robot is now
  double non_yield_wait_factor = 3;  // a robot that need not give way waits this times nav.replan_after_s
  // speed profile
  double brake_share = 0.8;          // brake with this share of max_accel / max_alpha (a margin)
  double last_step_share = 0.5;      // never plan to cover more than this share of the rest in one sub-step
  double straight_rad = 0.15;        // a turn at the waypoint below this: pass it at full speed
  double corner_stop_rad = M_PI / 2; // the corner speed falls linearly to corner_min_speed at this turn
  double corner_min_speed = 0.2;     // m/s: the slowest a robot passes a corner of its path
  // velocity command
  double still_eps = 1e-6;           // |v| and |omega| below this: the robot stands (its body may sleep)
};

/// A velocity in the field frame: m/s, m/s, rad/s.
struct Twist {
  double vx = 0, vy = 0, omega = 0;
};

/// The index of the waypoint to head for from p: skips, from wp on, every waypoint closer than
/// waypoint_reached_m, but never the last one.
std::size_t next_waypoint(const std::vector<Vec2>& path, std::size_t wp, Vec2 p, const ControllerParams& c);

/// Another robot as the controller sees it.
struct OtherRobot {
  Vec2 pos;              // centre, m
  bool driving = false;  // it has a drive phase (a standing one is an obstacle to plan around)
};

struct Blocker {
  bool blocked = false;    // a robot comes too close on the way to the waypoint
  bool yield = false;      // among those: one of higher priority (lower index) or a standing one
  std::size_t index = 0;   // the first robot found blocking (index into `robots`)
};

/// Robot `self` at p heads along the unit vector u for d metres at `speed` m/s: is a robot in
/// the way within the look-ahead? `robots` holds every robot, self included (skipped);
/// robots behind are ignored, and so are those the way hardly closes in on (sliding past, or
/// backing out of a contact).
Blocker find_blocker(std::size_t self, Vec2 p, Vec2 u, double d, double speed, const std::vector<OtherRobot>& robots,
                     const RobotParams& robot, const ControllerParams& c);

/// The velocity that drives from p towards waypoint `tgt` (d metres away, unit vector u) and
/// turns by dth (rad) towards the goal orientation: full speed vmax, slowed so that the robot
/// can stop at the last waypoint (`next` null) or pass a corner towards `next` at a speed
/// that falls with the turn; the rotation is braked the same way. h: the sub-step, s.
Twist speed_profile(Vec2 p, Vec2 tgt, const Vec2* next, double d, Vec2 u, double dth, double vmax, double h,
                    const RobotParams& robot, const ControllerParams& c);

/// The velocity to send to the body: from `now` towards `target` within max_accel and
/// max_alpha over h seconds; tiny results become exactly 0.
struct VelocityCommand {
  Twist v;
  bool write = false;  // false: robot stands and stays standing (leave the body alone, it may sleep)
};
VelocityCommand limit_acceleration(Twist now, Twist target, double h, const RobotParams& robot,
                                   const ControllerParams& c);

}  // namespace rcll::sim::control
