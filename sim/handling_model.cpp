// The robotino-2019 profile in the world (sim/profile.h): driving limits, localisation hiccups,
// temporarily unreachable positions, handling durations and failure consequences, gripper
// decalibration, a get that opens the gripper first, stuck machine steps, jammed base dispenses,
// carriers a cap retrieval left tilted, inoperable robots and their human maintenance.
// Only called when cfg_.profile.active(); the ideal robot never reaches this file.
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "sim/geometry.h"
#include "sim/world.h"

namespace rcll::sim {

namespace {
double exponential(domain::Rng& rng, double rate) {
  if (!(rate > 0)) return std::numeric_limits<double>::infinity();
  return -std::log(1.0 - rng.uniform()) / rate;
}
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}
Handling handling_of(int8_t sk) {
  switch (sk) {
    case skill::kGetFromConveyor: return Handling::ConveyorGet;
    case skill::kGetFromShelf: return Handling::ShelfGet;
    case skill::kPutOnConveyor: return Handling::ConveyorPut;
    case skill::kPutOnSlide: return Handling::SlidePut;
    default: return Handling::Discard;
  }
}
}  // namespace

void World::init_profile() {
  const Profile& pf = cfg_.profile;
  for (auto& r : robots_) {
    const std::string who = std::string(domain::to_lower(r.team)) + "/" + std::to_string(r.number);
    std::vector<domain::Rng> s;
    for (const char* k : {"drive", "unreachable", "health", "gripper", "askew"})
      s.emplace_back(cfg_.seed, std::string("sim/profile/") + k + "/" + who);
    for (int h = 0; h < kHandlings; ++h)
      s.emplace_back(cfg_.seed, std::string("sim/profile/") + to_string(static_cast<Handling>(h)) + "/" + who);
    r.hiccup_at = exponential(s[kDrive], pf.hiccup_per_m);
    r.inop_at = exponential(s[kRobotHealth], pf.inoperable_per_h / 3600.0);
    prng_.push_back(std::move(s));
  }
  for (const auto& [name, m] : machines_) {
    pstuck_rng_.emplace(name, domain::Rng(cfg_.seed, "sim/profile/stuck/" + name));
    ptilt_rng_.emplace(name, domain::Rng(cfg_.seed, "sim/profile/tilt/" + name));
  }
}

double World::machine_distance(double x, double y) const {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& b : machine_boxes_) d = std::min(d, b.distance(x, y));
  return d;
}

void World::profile_start_drive(std::size_t i) {
  RobotState& r = robots_[i];
  const Profile& pf = cfg_.profile;
  r.unreachable.erase(std::remove_if(r.unreachable.begin(), r.unreachable.end(),
                                     [&](const RobotState::Blocked& b) { return b.until <= now_; }),
                      r.unreachable.end());
  for (const auto& b : r.unreachable)
    if (std::hypot(b.x - r.goal.x, b.y - r.goal.y) < 0.3) {  // still unreachable: the planner gives up
      r.unreachable_fail = now_ + pf.unreachable_detect_s;
      r.hold_until = std::max(r.hold_until, r.unreachable_fail);
      return;
    }
  auto& rng = prng_[i][kUnreachable];
  const bool f = rng.chance(pf.unreachable_p);
  const double frac = rng.uniform();
  if (f) {
    r.fail_at = frac * r.path_len;
    r.fail_unreachable = true;
  }
}

bool World::profile_drive_limits(std::size_t i, domain::Pose2 p, double& vmax) {
  RobotState& r = robots_[i];
  const Profile& pf = cfg_.profile;
  if (now_ < r.hold_until) return false;
  if (r.odo >= r.hiccup_at) {  // the localisation lost track: stop and relocalise
    auto& rng = prng_[i][kDrive];
    const double d = pf.hiccup.sample(rng);
    r.hold_until = now_ + d;
    r.hiccup_at = r.odo + exponential(rng, pf.hiccup_per_m);
    fault("robot", r.name, "hiccup", "relocalising for " + num(d) + " s");
    return false;
  }
  if (pf.near_machine_m > 0 && machine_distance(p.x, p.y) < pf.near_machine_m)
    vmax = std::min(vmax, pf.near_machine_speed);
  return true;
}

double World::profile_act_duration(std::size_t i, int8_t sk) {
  const Profile& pf = cfg_.profile;
  const Handling h = handling_of(sk);
  double d = pf.of(h).duration.sample(prng_[i][kHandling0 + static_cast<int>(h)]);
  if (sk != skill::kDiscard) d += pf.align.sample(prng_[i][kDrive]);  // fine alignment at the machine side
  return d;
}

void World::profile_end_act(std::size_t i) {
  RobotState& r = robots_[i];
  const SkillCommand c = r.cmd;
  const Profile& pf = cfg_.profile;
  r.phase = RobotState::Phase::None;
  const domain::Pose2 p = robot_pose(i);
  const Eigen::Vector2d drop_at = geom::ahead(p, geom::kDropAheadM);
  const double fx = drop_at.x(), fy = drop_at.y();
  const Handling h = handling_of(c.skill);
  const HandlingModel& hm = pf.of(h);
  const char* kind = to_string(h);

  double pfail = hm.p;
  if (now_ < r.decal_until) pfail = decalibrated_p(pfail, pf.decalibrated_factor);
  auto& rng = prng_[i][kHandling0 + static_cast<int>(h)];
  bool failed = rng.chance(pfail);
  Consequence cq = Consequence::Retry;
  if (failed) {
    double sum = 0;
    for (double x : hm.w) sum += x;
    double u = rng.uniform() * sum, acc = 0;
    for (int k = 0; k < kConsequences; ++k) {
      acc += hm.w[static_cast<std::size_t>(k)];
      if (u < acc) {
        cq = static_cast<Consequence>(k);
        break;
      }
    }
    if (now_ >= r.decal_until && prng_[i][kGripper].chance(hm.decalibrate_p)) {
      const double d = pf.decalibrated_for.sample(prng_[i][kGripper]);
      r.decal_until = now_ + d;
      fault("robot", r.name, "decalibrated", "gripper decalibrated for " + num(d) + " s", 0, c.machine);
    }
  }
  // a piece that sits askew in the gripper (a poor conveyor grasp): its conveyor put fails again
  // and again, the piece still held (or falling off), until one works or it is gone
  if (!failed && c.skill == skill::kPutOnConveyor && r.holding && r.holding == r.askew_wp &&
      !machines_.at(c.machine).wp[kSlotInput] && !machines_.at(c.machine).askew && prng_[i][kAskew].chance(pf.askew_put_p)) {
    failed = true;
    cq = prng_[i][kAskew].chance(pf.askew_drop_p) ? Consequence::Drop : Consequence::Retry;
    fault("robot", r.name, "askew", "put failed: the piece sits askew in the gripper", r.holding, c.machine);
  }
  if (c.skill == skill::kGetFromConveyor && c.side == 2) {
    MachineState& m = machines_.at(c.machine);
    if (m.tilted && m.tilted == m.wp[kSlotOutput]) {  // the gripper catches the tilted carrier's edge
      failed = true;
      cq = Consequence::Drop;
    }
    m.tilted = 0;
  }
  const std::string eff = to_string(cq);

  if (c.skill == skill::kDiscard) return finish_discard(i, kind, failed, cq == Consequence::Retry, eff, fx, fy);

  MachineState& m = machines_.at(c.machine);
  const HandlingFail f = !failed                       ? HandlingFail::None
                         : cq == Consequence::Retry    ? HandlingFail::Retry
                         : cq == Consequence::Drop     ? HandlingFail::Drop
                         : cq == Consequence::Misalign ? HandlingFail::Misalign
                         : cq == Consequence::Unseen   ? HandlingFail::Unseen
                                                       : HandlingFail::Undetected;
  if (c.skill == skill::kGetFromConveyor || c.skill == skill::kGetFromShelf) {
    int* src = c.skill == skill::kGetFromShelf ? &m.shelf[c.slot] : &m.wp[c.side == 1 ? kSlotInput : kSlotOutput];
    finish_get(i, m, src, f, kind, eff, fx, fy);
    r.askew_wp = 0;  // a new grasp: the piece sits as this one left it (only a fresh base can sit askew)
    if (c.skill == skill::kGetFromConveyor && m.type == domain::MachineType::BS && f == HandlingFail::None &&
        r.holding && prng_[i][kAskew].chance(pf.askew_grasp_p)) {
      r.askew_wp = r.holding;
      fault("robot", r.name, "askew", "grasped askew: the piece sits off-centre in the gripper", r.holding, c.machine);
    }
    return;
  }
  finish_put(i, m, f, kind, eff, fx, fy);
}

void World::profile_open_gripper(std::size_t i) {
  RobotState& r = robots_[i];
  const int id = r.holding;
  if (!id) return;
  // the get skills open the gripper before they approach: a piece still in it falls down
  const domain::Pose2 p = robot_pose(i);
  fault("robot", r.name, "gripper", "drop", id, "opened for a get with a piece still in the gripper");
  r.holding = 0;
  const Eigen::Vector2d drop_at = geom::ahead(p, geom::kDropAheadM);
  drop_to_floor(id, drop_at.x(), drop_at.y());
}

bool World::profile_stuck(MachineState& m, int8_t cmd) {
  const Profile& pf = cfg_.profile;
  const bool assembly = cmd == mps::kMountRing || cmd == mps::kRetrieveCap || cmd == mps::kMountCap;
  const bool conveyor = cmd == mps::kConveyorToMiddle || cmd == mps::kConveyorToOutput || cmd == mps::kDeliver ||
                        cmd == mps::kSsRetrieve;
  const double p = assembly                    ? pf.stuck_assembly_p
                   : cmd == mps::kDispenseBase ? pf.stuck_dispense_p
                   : conveyor                  ? pf.stuck_conveyor_p
                                               : 0.0;
  if (!(p > 0) || !pstuck_rng_.at(m.name).chance(p)) {
    if (cmd == mps::kRetrieveCap && pf.retrieve_tilt_p > 0 && ptilt_rng_.at(m.name).chance(pf.retrieve_tilt_p))
    {
      m.tilted = m.wp[kSlotInput] ? m.wp[kSlotInput] : m.wp[kSlotMiddle];
      fault("machine", m.name, "tilted", "the cap retrieval left the carrier tilted", m.tilted);
    }
    return false;
  }
  m.op_jammed = true;
  const int id = m.wp[kSlotInput] ? m.wp[kSlotInput] : m.wp[kSlotMiddle] ? m.wp[kSlotMiddle] : m.wp[kSlotOutput];
  fault("machine", m.name, "stuck",
        assembly                    ? "assembly step stuck"
        : cmd == mps::kDispenseBase ? "base jammed at the dispenser"
                                    : "workpiece stuck inside the machine",
        id);
  return true;
}

void World::profile_robot_health(double dt) {
  const Profile& pf = cfg_.profile;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    RobotState& r = robots_[i];
    switch (r.health) {
      case RobotState::Health::Ok:
        if (!r.active || r.status != skill::kRunning) break;
        r.run_s += dt;
        if (r.run_s < r.inop_at) break;
        finish_skill(i, false, "robot inoperable", skill_error::kOutOfOrder);
        r.active = false;
        r.back_at = std::numeric_limits<double>::infinity();  // not an outage: maintenance brings it back
        r.health = RobotState::Health::Inoperable;
        r.health_until = now_ + pf.maintenance_react.sample(prng_[i][kRobotHealth]);
        fault("robot", r.name, "inoperable", "stopped; the team calls for maintenance");
        break;
      case RobotState::Health::Inoperable: {
        if (now_ < r.health_until) break;
        if (r.holding) {  // the team member takes the piece off the gripper: out of the game
          const int id = r.holding;
          r.holding = 0;
          auto& w = wps_[id];
          w.at = at::kDiscarded;
          w.holder.clear();
          fault("robot", r.name, "maintenance", "workpiece taken off the robot", id);
        }
        b2Body* b = bodies_[i];
        b->SetTransform(b2Vec2(static_cast<float>(r.start.x), -1.5f), static_cast<float>(r.start.ori));
        b->SetLinearVelocity(b2Vec2(0, 0));
        b->SetAngularVelocity(0);
        b->SetEnabled(false);
        if (out_) out_->maintenance.push_back({r.team, r.number, true});
        if (r.maintenances < pf.max_maintenance) {
          ++r.maintenances;
          r.health = RobotState::Health::Maintenance;
          const double d = pf.maintenance.sample(prng_[i][kRobotHealth]);
          r.health_until = now_ + d;
          fault("robot", r.name, "maintenance",
                "taken out for maintenance " + std::to_string(r.maintenances) + " (" + num(d) + " s)");
        } else {
          r.health = RobotState::Health::Out;
          fault("robot", r.name, "maintenance", "taken out for good");
        }
        break;
      }
      case RobotState::Health::Maintenance: {
        if (now_ < r.health_until) break;
        b2Body* b = bodies_[i];
        b->SetEnabled(true);
        b->SetTransform(b2Vec2(static_cast<float>(r.start.x), static_cast<float>(r.start.y)),
                        static_cast<float>(r.start.ori));
        b->SetAwake(true);
        r.active = true;
        r.back_at = -1;
        if (out_) out_->maintenance.push_back({r.team, r.number, false});
        r.health = RobotState::Health::Ok;
        r.hold_until = -1;
        r.unreachable.clear();
        r.decal_until = -1;  // calibrated during maintenance
        r.inop_at = r.run_s + exponential(prng_[i][kRobotHealth], pf.inoperable_per_h / 3600.0);
        fault("robot", r.name, "reinserted", "back in the insertion area after maintenance");
        break;
      }
      case RobotState::Health::Out: break;
    }
  }
}

}  // namespace rcll::sim
