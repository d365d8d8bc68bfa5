// The drive controller's pure parts. The expressions keep their operation order: the game logs
// are golden, and -ffp-contract=off alone does not make a reordered sum give the same bits.
#include "sim/controller.h"

#include <algorithm>

#include "sim/geometry.h"

namespace rcll::sim::control {

std::size_t next_waypoint(const std::vector<Vec2>& path, std::size_t wp, Vec2 p, const ControllerParams& c) {
  while (wp + 1 < path.size() && geom::distance(path[wp], p) < c.waypoint_reached_m) ++wp;
  return wp;
}

Blocker find_blocker(std::size_t self, Vec2 p, Vec2 u, double d, double speed, const std::vector<OtherRobot>& robots,
                     const RobotParams& robot, const ControllerParams& c) {
  Blocker b;
  if (!(d > c.heading_eps_m)) return b;
  const double look = std::min(d, c.look_base_m + c.look_brake_factor * speed * speed / (2 * robot.max_accel));
  const Eigen::Vector2d at = geom::xy(p), dir = geom::xy(u);
  for (std::size_t j = 0; j < robots.size(); ++j) {
    if (j == self) continue;
    const Eigen::Vector2d o = geom::xy(robots[j].pos) - at;
    const double along = o.dot(dir);
    if (along <= 0) continue;
    const double closest = geom::length(o - std::min(along, look) * dir);  // nearest on the look-ahead
    if (closest < 2 * robot.radius + c.blocker_gap_m && closest < geom::length(o) - c.closing_min_m) {
      if (!b.blocked) b.index = j;
      b.blocked = true;
      if (j < self || !robots[j].driving) b.yield = true;
    }
  }
  return b;
}

Twist speed_profile(Vec2 p, Vec2 tgt, const Vec2* next, double d, Vec2 u, double dth, double vmax, double h,
                    const RobotParams& robot, const ControllerParams& c) {
  double vstop;
  if (!next) {
    vstop = std::min(std::sqrt(2 * robot.max_accel * c.brake_share * d), c.last_step_share * d / h);
  } else {
    const double a1 = geom::bearing(geom::xy(p), geom::xy(tgt)), a2 = geom::bearing(geom::xy(tgt), geom::xy(*next));
    const double turn = std::fabs(geom::normalize_angle(a2 - a1));
    const double vc =
        turn < c.straight_rad ? vmax : std::max(c.corner_min_speed, vmax * (1.0 - turn / c.corner_stop_rad));
    vstop = std::sqrt(vc * vc + 2 * robot.max_accel * c.brake_share * d);
  }
  const double sp = std::min(vmax, vstop);
  Twist t;
  t.vx = u.x * sp;
  t.vy = u.y * sp;
  const double wstop =
      std::min(std::sqrt(2 * robot.max_alpha * c.brake_share * std::fabs(dth)), c.last_step_share * std::fabs(dth) / h);
  t.omega = std::copysign(std::min(robot.max_omega, wstop), dth);
  return t;
}

VelocityCommand limit_acceleration(Twist now, Twist target, double h, const RobotParams& robot,
                                   const ControllerParams& c) {
  Eigen::Vector2d dv(target.vx - now.vx, target.vy - now.vy);
  const double n = geom::length(dv), amax = robot.max_accel * h;
  if (n > amax) dv *= amax / n;
  VelocityCommand cmd;
  cmd.v.vx = now.vx + dv.x();
  cmd.v.vy = now.vy + dv.y();
  const double dw = std::clamp(target.omega - now.omega, -robot.max_alpha * h, robot.max_alpha * h);
  cmd.v.omega = now.omega + dw;
  const bool moving =
      std::fabs(cmd.v.vx) > c.still_eps || std::fabs(cmd.v.vy) > c.still_eps || std::fabs(cmd.v.omega) > c.still_eps;
  cmd.write = moving || now.vx != 0 || now.vy != 0 || now.omega != 0;
  if (!moving) cmd.v = Twist{};
  return cmd;
}

}  // namespace rcll::sim::control
