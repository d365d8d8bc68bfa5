// Robot skills: command checks, driving (plan + follow), and the handling actions at
// machines with their durations and injected failures.
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/geometry.h"
#include "sim/world.h"

namespace rcll::sim {

namespace {
bool is_move(int8_t s) {
  return s == skill::kMoveToMachine || s == skill::kMoveToPoint || s == skill::kEnterField || s == skill::kExplore;
}
std::string side_name(int s) { return s == side::kInput ? "INPUT" : "OUTPUT"; }
std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}
}  // namespace

double World::act_duration(int8_t sk) const {
  switch (sk) {
    case skill::kGetFromConveyor: return cfg_.dur.conveyor_get;
    case skill::kGetFromShelf: return cfg_.dur.shelf_get;
    case skill::kPutOnConveyor: return cfg_.dur.conveyor_put;
    case skill::kPutOnSlide: return cfg_.dur.slide_put;
    case skill::kDiscard: return cfg_.dur.discard;
  }
  return 0;
}

void World::finish_skill(std::size_t i, bool ok, const std::string& reason, int8_t error) {
  RobotState& r = robots_[i];
  r.status = ok ? skill::kSucceeded : skill::kFailed;
  r.reason = reason;
  r.error = ok ? skill_error::kNone : error;
  r.phase = RobotState::Phase::None;
  r.path.clear();
  r.fail_at = -1;
  r.detour = false;
  r.unreachable_fail = -1;
  r.fail_unreachable = false;
}

void World::on_skill_command(const SkillCommand& c) {
  const int ii = robot_index(c.team, c.robot);
  if (!c.reject.empty() || ii < 0) {
    SkillStatus rej;
    rej.team = c.team;
    rej.robot = c.robot;
    rej.id = c.id;
    rej.skill = c.skill;
    rej.status = skill::kFailed;
    rej.reason = !c.reject.empty() ? c.reject : "unknown robot " + robot_name(c.team, c.robot);
    rej.error = skill_error::kBadCommand;
    rej.active = false;
    out_->extra_statuses.push_back(rej);
    return;
  }
  const std::size_t i = static_cast<std::size_t>(ii);
  RobotState& r = robots_[i];
  if (r.status == skill::kRunning && c.id == r.cmd.id && c.skill == r.cmd.skill) return;  // repeated command
  if (!r.active) return reject_skill(i, c, skill_error::kOutOfOrder, "robot " + r.name + " is out of order");
  if (c.skill == skill::kStop) {
    if (r.status == skill::kRunning) {
      SkillStatus s = status(i);
      s.status = skill::kFailed;
      s.reason = "aborted by STOP";
      s.error = skill_error::kAborted;
      out_->extra_statuses.push_back(s);
    }
    r.cmd = c;
    finish_skill(i, true);
    return;
  }
  if (r.status == skill::kRunning)
    return reject_skill(i, c, skill_error::kBusy, "busy: skill " + std::to_string(r.cmd.id) + " is still running");

  r.cmd = c;
  r.status = skill::kRunning;
  r.reason.clear();
  r.error = skill_error::kNone;
  const MachineState* m = nullptr;
  const Refusal no = check_skill(i, m);
  if (no.error != skill_error::kNone) return finish_skill(i, false, no.reason, no.error);
  if (c.skill == skill::kDiscard) return begin_act(i);
  if (c.skill == skill::kEnterField) {
    const domain::Pose2 p = robot_pose(i);
    const bool in_insertion = std::fabs(p.x) > 4.0 - 0.05 && std::fabs(p.x) < 7.0 && p.y < 1.0;
    if (!in_insertion) return finish_skill(i, true);  // already in the field
  }
  drive_for_skill(i, m);
}

void World::reject_skill(std::size_t i, const SkillCommand& c, int8_t error, const std::string& why) {
  SkillStatus s = status(i);
  s.id = c.id;
  s.skill = c.skill;
  s.status = skill::kFailed;
  s.reason = why;
  s.error = error;
  out_->extra_statuses.push_back(s);
}

World::Refusal World::check_skill(std::size_t i, const MachineState*& m) {
  RobotState& r = robots_[i];
  const SkillCommand& c = r.cmd;
  const bool machine_skill = c.skill == skill::kMoveToMachine || c.skill == skill::kGetFromConveyor ||
                             c.skill == skill::kGetFromShelf || c.skill == skill::kPutOnConveyor ||
                             c.skill == skill::kPutOnSlide;
  if (machine_skill) {
    m = machine(c.machine);
    if (!m) return {skill_error::kBadCommand, "unknown machine '" + c.machine + "'"};
    if (c.skill == skill::kGetFromShelf || c.skill == skill::kPutOnSlide) r.cmd.side = side::kInput;
    if (c.side != side::kInput && c.side != side::kOutput) return {skill_error::kBadCommand, "bad side " + std::to_string(c.side) + " (1 input, 2 output)"};
    if (m->type == domain::MachineType::DS && c.side == side::kOutput) return {skill_error::kBadCommand, c.machine + " has no output side"};
  }
  // after profile_open_gripper, which may empty the gripper
  const auto gripper_full = [&r] {
    return Refusal{skill_error::kGripperFull, "gripper already holds workpiece " + std::to_string(r.holding)};
  };
  const Refusal empty{skill_error::kGripperEmpty, "gripper is empty"};
  const Refusal bad_target{skill_error::kBadCommand, "bad target: not a number"};
  switch (c.skill) {
    case skill::kMoveToMachine:
    case skill::kEnterField: return {};
    case skill::kMoveToPoint:
      if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.ori)) return bad_target;
      if (!planner_->free(c.x, c.y))
        return {skill_error::kUnreachable, "unreachable point (" + fmt(c.x) + ", " + fmt(c.y) +
                                               "): outside the field or too close to a machine"};
      return {};
    case skill::kExplore:
      if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.ori)) return bad_target;
      if (std::fabs(c.x) > domain::kFieldHalfWidth || c.y < 0 || c.y > domain::kFieldHeight)
        return {skill_error::kBadCommand, "explore point (" + fmt(c.x) + ", " + fmt(c.y) + ") is outside the field"};
      return {};
    case skill::kGetFromConveyor:
      if (cfg_.profile.active()) profile_open_gripper(i);  // robotino-2019: an undetected piece falls first
      return r.holding ? gripper_full() : Refusal{};
    case skill::kGetFromShelf:
      if (m->type != domain::MachineType::CS) return {skill_error::kBadCommand, c.machine + " has no shelf"};
      if (c.slot < 0 || c.slot > 2)
        return {skill_error::kBadCommand, "bad shelf slot " + std::to_string(c.slot) + " (0..2)"};
      if (cfg_.profile.active()) profile_open_gripper(i);
      return r.holding ? gripper_full() : Refusal{};
    case skill::kPutOnConveyor:
      if (!r.holding) return empty;
      if (c.side != side::kInput) return {skill_error::kBadCommand, "can only put on the input conveyor"};
      return {};
    case skill::kPutOnSlide:
      if (m->type != domain::MachineType::RS) return {skill_error::kBadCommand, c.machine + " has no slide"};
      return !r.holding ? empty : Refusal{};
    case skill::kDiscard: return !r.holding ? empty : Refusal{};
  }
  return {skill_error::kBadCommand, "unknown skill " + std::to_string(c.skill)};
}

void World::drive_for_skill(std::size_t i, const MachineState* m) {
  RobotState& r = robots_[i];
  const SkillCommand& c = r.cmd;
  domain::Pose2 goal;
  if (m) {
    goal = m->side_pose[c.side - 1];
  } else if (c.skill == skill::kMoveToPoint) {
    goal = domain::Pose2{c.x, c.y, c.ori};
  } else if (c.skill == skill::kExplore) {
    // a look-out near the point: the free cell nearest to it (machines may stand there), and
    // if another robot stands on that spot or drives to it, the free spot nearest to it beside
    // them (before, the robot pushed for the move timeout, 90 s, against one parked there:
    // about 1 robocup-2019 game in 3 lost half an exploration so)
    auto spot = planner_->nearest_free(Vec2{c.x, c.y});
    const std::vector<Vec2> others = others_and_goals(i);
    if (spot && std::any_of(others.begin(), others.end(), [&](Vec2 o) { return geom::distance(o, *spot) < keep_off_m(); }))
      if (auto beside = planner_->nearest_free(Vec2{c.x, c.y}, others, keep_off_m())) spot = beside;  // beside them
    if (!spot) return finish_skill(i, false, "no free spot near (" + fmt(c.x) + ", " + fmt(c.y) + ")",
                                  skill_error::kUnreachable);
    goal = domain::Pose2{spot->x, spot->y, c.ori};
    r.seen.clear();
  } else {  // ENTER_FIELD: the free spot nearest to just in front of the robot's start box
    auto spot = free_spot_beside_others(i, Vec2{r.start.x, 1.6});
    if (!spot) return finish_skill(i, false, "no free spot to enter the field", skill_error::kUnreachable);
    goal = domain::Pose2{spot->x, spot->y, M_PI / 2};
  }
  start_drive(i, goal);
}

std::optional<Vec2> World::free_spot_beside_others(std::size_t i, Vec2 p) const {
  return planner_->nearest_free(p, others_and_goals(i), keep_off_m());
}

std::vector<Vec2> World::others_and_goals(std::size_t i) const {
  std::vector<Vec2> others;
  for (std::size_t j = 0; j < robots_.size(); ++j) {
    if (j == i) continue;
    domain::Pose2 q = robot_pose(j);
    others.push_back(Vec2{q.x, q.y});
    if (robots_[j].phase == RobotState::Phase::Drive) others.push_back(Vec2{robots_[j].goal.x, robots_[j].goal.y});
  }
  return others;
}

void World::start_drive(std::size_t i, domain::Pose2 goal) {
  RobotState& r = robots_[i];
  r.goal = goal;
  r.goal.ori = geom::normalize_angle(goal.ori);
  r.phase = RobotState::Phase::Drive;
  r.drive_start = now_;
  r.blocked_since = -1;
  r.next_replan = now_;
  r.travelled = 0;
  r.fail_at = -1;
  if (!plan_path(i, false)) {
    finish_skill(i, false, "unreachable target (" + fmt(goal.x) + ", " + fmt(goal.y) + ")", skill_error::kUnreachable);
    return;
  }
  if (is_move(r.cmd.skill) && cfg_.profile.active()) {
    profile_start_drive(i);
  } else if (is_move(r.cmd.skill)) {
    auto& rng = rng_[i][static_cast<int>(ActionClass::Move)];
    bool f = rng.chance(cfg_.failure(ActionClass::Move).p);
    double frac = rng.uniform();
    if (f) r.fail_at = frac * r.path_len;
  }
}

void World::look_around(std::size_t i) {
  RobotState& r = robots_[i];
  r.seen.clear();
  const domain::Pose2 p = robot_pose(i);
  std::vector<std::pair<double, const MachineState*>> in_sight;
  for (const auto& [name, m] : machines_) {
    const double d = geom::distance(m.pose, p);
    if (d <= cfg_.nav.explore_range) in_sight.push_back({d, &m});
  }
  std::sort(in_sight.begin(), in_sight.end(),
            [](const auto& a, const auto& b) { return a.first != b.first ? a.first < b.first : a.second->name < b.second->name; });
  for (const auto& [d, m] : in_sight) r.seen.push_back(SkillStatus::Seen{m->name, m->zone_code, m->rotation});
}

bool World::plan_path(std::size_t i, bool around_robots) {
  RobotState& r = robots_[i];
  domain::Pose2 p = robot_pose(i);
  std::vector<Vec2> discs;
  if (around_robots)
    for (std::size_t j = 0; j < robots_.size(); ++j) {
      if (j == i) continue;
      b2Vec2 q = bodies_[j]->GetPosition();
      discs.push_back(Vec2{q.x, q.y});
    }
  auto path = planner_->plan(Vec2{p.x, p.y}, Vec2{r.goal.x, r.goal.y}, discs, 2 * cfg_.robot.radius + 0.12);
  // real layouts can ring a machine side with gaps of ~0.7 m that the normal clearance closes
  if (!path) path = tight_planner_->plan(Vec2{p.x, p.y}, Vec2{r.goal.x, r.goal.y}, discs, 2 * cfg_.robot.radius + 0.12);
  if (!path) return false;
  r.path = std::move(*path);
  r.wp = 0;
  r.detour = false;
  r.path_len = 0;
  Vec2 prev{p.x, p.y};
  for (const auto& q : r.path) {
    r.path_len += geom::distance(q, prev);
    prev = q;
  }
  return true;
}

void World::begin_act(std::size_t i) {
  RobotState& r = robots_[i];
  const SkillCommand& c = r.cmd;
  if (c.skill != skill::kDiscard) {
    const MachineState& m = machines_.at(c.machine);
    if (c.skill == skill::kGetFromConveyor) {
      int slot = c.side == side::kInput ? kSlotInput : kSlotOutput;
      if (!m.wp[slot]) return finish_skill(i, false, "no workpiece at " + c.machine + " " + side_name(c.side),
                                      skill_error::kNoWorkpiece);
    } else if (c.skill == skill::kGetFromShelf) {
      if (!m.shelf[c.slot]) return finish_skill(i, false, c.machine + " shelf slot " + std::to_string(c.slot) + " is empty",
                                         skill_error::kShelfEmpty);
    } else if (c.skill == skill::kPutOnConveyor) {
      if (m.wp[kSlotInput] || m.askew)
        return finish_skill(i, false, c.machine + " input conveyor is occupied", skill_error::kOccupied);
    }
  }
  r.phase = RobotState::Phase::Act;
  r.act_end = now_ + (cfg_.profile.active() ? profile_act_duration(i, c.skill) : act_duration(c.skill));
}

void World::end_act(std::size_t i) {
  if (cfg_.profile.active()) return profile_end_act(i);
  RobotState& r = robots_[i];
  const SkillCommand c = r.cmd;
  r.phase = RobotState::Phase::None;
  domain::Pose2 p = robot_pose(i);
  const Eigen::Vector2d drop_at = geom::ahead(p, geom::kDropAheadM);
  const double fx = drop_at.x(), fy = drop_at.y();

  ActionClass cls = ActionClass::Discard;
  switch (c.skill) {
    case skill::kGetFromConveyor: cls = ActionClass::ConveyorGet; break;
    case skill::kGetFromShelf: cls = ActionClass::ShelfGet; break;
    case skill::kPutOnConveyor: cls = ActionClass::ConveyorPut; break;
    case skill::kPutOnSlide: cls = ActionClass::SlidePut; break;
    default: break;
  }
  const FailureSpec& fs = cfg_.failure(cls);
  bool failed = rng_[i][static_cast<int>(cls)].chance(fs.p);
  const char* kind = to_string(cls);

  // (a drop or misplace on discard: the piece falls to the floor instead of the bin)
  if (c.skill == skill::kDiscard) return finish_discard(i, kind, failed, fs.effect == FailEffect::Retry, "retry", fx, fy);

  MachineState& m = machines_.at(c.machine);
  const HandlingFail f = !failed                            ? HandlingFail::None
                         : fs.effect == FailEffect::Retry ? HandlingFail::Retry
                         : fs.effect == FailEffect::Drop  ? HandlingFail::Drop
                                                          : HandlingFail::Misplace;
  if (c.skill == skill::kGetFromConveyor || c.skill == skill::kGetFromShelf) {
    int* src = c.skill == skill::kGetFromShelf ? &m.shelf[c.slot] : &m.wp[c.side == side::kInput ? kSlotInput : kSlotOutput];
    return finish_get(i, m, src, f, kind, to_string(fs.effect), fx, fy);
  }
  finish_put(i, m, f, kind, to_string(fs.effect), fx, fy);
}

void World::finish_discard(std::size_t i, const char* kind, bool failed, bool retry, const std::string& retry_effect,
                           double fx, double fy) {
  RobotState& r = robots_[i];
  const int id = r.holding;
  if (failed && retry) {
    fault("robot", r.name, kind, retry_effect, id);
    return finish_skill(i, false, "discard failed (injected)", skill_error::kHandlingFailed);
  }
  r.holding = 0;
  if (failed) {
    fault("robot", r.name, kind, "drop", id);
    drop_to_floor(id, fx, fy);
    return finish_skill(i, false, "workpiece fell to the floor (injected)", skill_error::kDropped);
  }
  auto& w = wps_[id];
  w.at = at::kDiscarded;
  w.holder.clear();
  finish_skill(i, true);
}

}  // namespace rcll::sim
