// Driving in the world: the per-sub-step control of a driving robot that reads the Box2D bodies, runs the controller (sim/controller.h), handles arrival, blockers and
// deadlocks, injects move failures, and writes the velocity back.
#include <box2d/box2d.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/geometry.h"
#include "sim/world.h"

namespace rcll::sim {

namespace {
std::string target_text(const domain::Pose2& g) {
  return "target (" + nlohmann::json(g.x).dump() + ", " + nlohmann::json(g.y).dump() + ")";
}
}  // namespace

void World::control_robot(std::size_t i, double h) {
  RobotState& r = robots_[i];
  b2Body* b = bodies_[i];
  const b2Vec2 v = b->GetLinearVelocity();
  const control::Twist now{v.x, v.y, b->GetAngularVelocity()};
  control::Twist target;
  if (r.active && r.phase == RobotState::Phase::Drive && !r.path.empty())
    target = drive(i, h, std::hypot(v.x, v.y));  // (the speed as Box2D's floats give it)
  const control::VelocityCommand cmd = control::limit_acceleration(now, target, h, cfg_.robot, ctl_);
  if (cmd.write) {
    b->SetLinearVelocity(b2Vec2(static_cast<float>(cmd.v.vx), static_cast<float>(cmd.v.vy)));
    b->SetAngularVelocity(static_cast<float>(cmd.v.omega));
  }
}

control::Twist World::drive(std::size_t i, double h, double speed) {
  RobotState& r = robots_[i];
  const domain::Pose2 p = robot_pose(i);
  if (now_ - r.drive_start > cfg_.nav.move_timeout_s) {
    finish_skill(i, false, "move timed out after " + nlohmann::json(cfg_.nav.move_timeout_s).dump() + " s",
                 skill_error::kMoveTimeout);
    return {};
  }
  if (r.unreachable_fail >= 0 && now_ >= r.unreachable_fail) {
    fault("robot", r.name, "move", "unreachable", r.holding, "known unreachable position");
    finish_skill(i, false, target_text(r.goal) + " is unreachable for now (injected)", skill_error::kUnreachable);
    return {};
  }
  r.wp = control::next_waypoint(r.path, r.wp, Vec2{p.x, p.y}, ctl_);
  const Vec2 tgt = r.path[r.wp];
  const double dx = tgt.x - p.x, dy = tgt.y - p.y, d = std::hypot(dx, dy);
  const bool last = r.wp + 1 == r.path.size();
  const double dth = geom::normalize_angle(r.goal.ori - p.ori);
  if (r.detour && last && d < ctl_.detour_done_m) {  // out of the way: now head for the goal again
    r.detour = false;
    r.blocked_since = -1;
    if (!plan_path(i, false)) finish_skill(i, false, "unreachable target", skill_error::kUnreachable);
    return {};
  }
  if (last && d < ctl_.arrive_m && std::fabs(dth) < ctl_.arrive_rad) {
    arrive(i);
    return {};
  }
  const Vec2 u{d > ctl_.heading_eps_m ? dx / d : 0, d > ctl_.heading_eps_m ? dy / d : 0};
  std::vector<control::OtherRobot> others;
  for (std::size_t j = 0; j < robots_.size(); ++j) {
    const b2Vec2 q = bodies_[j]->GetPosition();
    others.push_back({Vec2{q.x, q.y}, robots_[j].phase == RobotState::Phase::Drive});
  }
  const control::Blocker blk = control::find_blocker(i, Vec2{p.x, p.y}, u, d, speed, others, cfg_.robot, ctl_);
  if (blk.blocked) {
    wait_for_blocker(i, blk);
    return {};
  }
  r.blocked_since = -1;
  double vmax = cfg_.robot.max_speed;
  const bool go = !cfg_.profile.active() || profile_drive_limits(i, p, vmax);
  control::Twist t =
      control::speed_profile(Vec2{p.x, p.y}, tgt, last ? nullptr : &r.path[r.wp + 1], d, u, dth, vmax, h, cfg_.robot, ctl_);
  if (!go) t = control::Twist{};
  r.travelled += speed * h;
  r.odo += speed * h;
  if (inject_move_failure(i, p)) t = control::Twist{};
  return t;
}

void World::arrive(std::size_t i) {
  RobotState& r = robots_[i];
  r.phase = RobotState::Phase::None;
  r.path.clear();
  if (r.cmd.skill == skill::kMoveToMachine || r.cmd.skill == skill::kMoveToPoint || r.cmd.skill == skill::kEnterField) {
    finish_skill(i, true);
  } else if (r.cmd.skill == skill::kExplore) {
    look_around(i);
    finish_skill(i, true);
  } else {
    begin_act(i);
  }
}

void World::wait_for_blocker(std::size_t i, const control::Blocker& blk) {
  RobotState& r = robots_[i];
  if (r.blocked_since < 0) r.blocked_since = now_;
  const double waited = now_ - r.blocked_since;
  const bool replan = blk.yield ? waited >= cfg_.nav.replan_after_s
                                : waited >= ctl_.non_yield_wait_factor * cfg_.nav.replan_after_s;
  if (replan && now_ >= r.next_replan) {
    r.next_replan = now_ + cfg_.nav.replan_after_s;
    const RobotState& o = robots_[blk.index];
    const bool beside = r.cmd.skill == skill::kExplore ||
                        (r.cmd.skill == skill::kMoveToPoint && cfg_.nav.wait_beside_taken_point);
    if (beside && !r.detour && move_look_out(i, blk.index)) return;
    if (!plan_path(i, true) && o.phase == RobotState::Phase::Drive && o.blocked_since >= 0)
      retreat(i, blk.index);  // a deadlock (e.g. each stands on the other's way out)
  }
}

// An EXPLORE blocked by a robot that stands on its look-out or drives to it: the free spot
// nearest the point beside the others (a look-out only needs to see the zone). The same for a
// MOVE_TO_POINT with nav.wait_beside_taken_point (a waiting position only asks to wait there).
bool World::move_look_out(std::size_t i, std::size_t blocker) {
  RobotState& r = robots_[i];
  const b2Vec2 q = bodies_[blocker]->GetPosition();
  const RobotState& o = robots_[blocker];
  const Vec2 goal{r.goal.x, r.goal.y};
  const bool on_it = geom::distance(Vec2{q.x, q.y}, goal) < keep_off_m();
  const bool for_it = o.phase == RobotState::Phase::Drive && geom::distance(Vec2{o.goal.x, o.goal.y}, goal) < keep_off_m();
  if (!on_it && !for_it) return false;
  auto spot = free_spot_beside_others(i, Vec2{r.cmd.x, r.cmd.y});
  if (!spot || geom::distance(*spot, goal) < 0.05) return false;
  const domain::Pose2 before = r.goal;
  r.goal = domain::Pose2{spot->x, spot->y, r.goal.ori};
  if (plan_path(i, false)) {
    r.blocked_since = -1;
    return true;
  }
  r.goal = before;
  return false;
}

bool World::inject_move_failure(std::size_t i, const domain::Pose2& p) {
  RobotState& r = robots_[i];
  if (r.fail_at < 0 || r.travelled < r.fail_at) return false;
  if (r.fail_unreachable) {
    const Profile& pf = cfg_.profile;
    r.unreachable.push_back({r.goal.x, r.goal.y, now_ + pf.unreachable_for.sample(prng_[i][kUnreachable])});
    fault("robot", r.name, "move", "unreachable", r.holding, "position unreachable for now");
    finish_skill(i, false, target_text(r.goal) + " is unreachable (injected)", skill_error::kUnreachable);
    return true;
  }
  const FailureSpec& fs = cfg_.failure(ActionClass::Move);
  const bool drop = fs.effect == FailEffect::Drop && r.holding;
  fault("robot", r.name, "move", drop ? "drop" : "retry", drop ? r.holding : 0);
  if (drop) {
    const Eigen::Vector2d f = geom::ahead(p, geom::kDropAheadM);
    drop_to_floor(r.holding, f.x(), f.y());
    r.holding = 0;
    finish_skill(i, false, "move failed, workpiece dropped (injected)", skill_error::kDropped);
  } else {
    finish_skill(i, false, "move failed (injected)", skill_error::kMoveFailed);
  }
  return true;
}

void World::retreat(std::size_t i, std::size_t j) {
  // the nearest free spot well away from j and the rest of j's way
  const RobotState& o = robots_[j];
  std::vector<Vec2> keep;
  b2Vec2 q = bodies_[j]->GetPosition();
  Vec2 prev{q.x, q.y};
  keep.push_back(prev);
  double len = 0;
  for (std::size_t k = o.wp; k < o.path.size() && len < 4.0; ++k) {
    Vec2 nx = o.path[k];
    double seg = geom::distance(nx, prev);
    for (double s = 0.15; s < seg; s += 0.15)
      keep.push_back(Vec2{prev.x + (nx.x - prev.x) * s / seg, prev.y + (nx.y - prev.y) * s / seg});
    keep.push_back(nx);
    len += seg;
    prev = nx;
  }
  domain::Pose2 p = robot_pose(i);
  auto spot = planner_->nearest_free(Vec2{p.x, p.y}, keep, keep_off_m());
  if (!spot) return;
  auto path = planner_->plan(Vec2{p.x, p.y}, *spot);
  if (!path) return;
  RobotState& r = robots_[i];
  r.path = std::move(*path);
  r.wp = 0;
  r.detour = true;
  r.blocked_since = -1;
}

}  // namespace rcll::sim
