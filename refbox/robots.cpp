// Robots: beacons, lost robots, maintenance (rcll-rules-2019.md section 7).
#include <algorithm>

#include "refbox/game.h"
#include "bus/pose_fields.h"

namespace rcll::refbox {
using domain::Phase;
using nlohmann::json;

void Game::on_beacon(const Inputs::FromTeam<rcll::beacon_t>& b) {
  if (b.msg.team != static_cast<int8_t>(b.channel_team)) {
    attention(static_cast<int>(b.channel_team), "Beacon of robot " + std::to_string(b.msg.number) + " on the wrong team channel ignored");
    return;
  }
  auto key = std::make_pair(static_cast<int>(b.channel_team), b.msg.number);
  auto it = st_.robots.find(key);
  if (it == st_.robots.end()) {
    Robot r;
    r.team = b.channel_team;
    r.number = b.msg.number;
    r.name = b.msg.peer_name;
    r.team_name = b.msg.team_name;
    it = st_.robots.emplace(key, r).first;
    if (b.msg.number <= 0) attention(key.first, "Robot " + b.msg.peer_name + " sends robot number 0");
    report("robots", json{{"t", st_.game_time}, {"event", "registered"}, {"team", domain::to_string(r.team)},
                          {"number", r.number}, {"name", r.name}});
  }
  Robot& r = it->second;
  if (r.lost) attention(key.first, "Robot " + r.name + " is back", 3);
  r.lost = false;
  r.last_seen = st_.now;
  r.pose = bus::pose_of(b.msg);
}

// The field crew's SetRobotMaintenance: the same rules as a scheduled maintenance.
void Game::on_maintenance(const rcll::robot_maintenance_t& m) {
  if (m.team != 0 && m.team != 1) return attention(-1, "ROBOT_MAINTENANCE for an unknown team ignored");
  auto it = st_.robots.find({static_cast<int>(m.team), m.robot});
  if (it == st_.robots.end())
    return attention(m.team, "ROBOT_MAINTENANCE for unregistered robot " + std::to_string(m.robot) + " ignored");
  Robot& r = it->second;
  if (r.state == rcll::robot_t::DISQUALIFIED) return;
  if (!m.maintenance) {
    if (r.state != rcll::robot_t::MAINTENANCE) return;
    r.state = rcll::robot_t::ACTIVE;
    report("robots", json{{"t", st_.game_time}, {"event", "maintenance-end"}, {"team", domain::to_string(r.team)},
                          {"number", r.number}});
    return;
  }
  if (r.state == rcll::robot_t::MAINTENANCE) return;
  report("robots", json{{"t", st_.game_time}, {"event", "maintenance"}, {"team", domain::to_string(r.team)},
                        {"number", r.number}, {"cycle", r.maint_cycles + 1}});
  start_maintenance(r);
}

bool Game::start_maintenance(Robot& r) {
  ++r.maint_cycles;
  if (r.maint_cycles > cfg_.robot.maintenance_max_cycles) {
    r.state = rcll::robot_t::DISQUALIFIED;
    attention(static_cast<int>(r.team), "Robot " + r.name + " disqualified: third maintenance");
    return false;
  }
  r.state = rcll::robot_t::MAINTENANCE;
  r.maint_start = st_.now;
  r.maint_warned = false;
  award(r.team, cfg_.scoring.maintenance[static_cast<std::size_t>(std::min(r.maint_cycles, 2) - 1)], "maintenance",
        json{{"robot", r.number}, {"cycle", r.maint_cycles}});
  return true;
}

void Game::update_robots() {
  for (auto it = st_.robots.begin(); it != st_.robots.end();) {
    Robot& r = it->second;
    double since = st_.now - r.last_seen;
    if (!r.lost && since > cfg_.robot.lost_after_s) {
      r.lost = true;
      attention(static_cast<int>(r.team), "Robot " + r.name + " lost");
    }
    if (since > cfg_.robot.removed_after_s) {
      it = st_.robots.erase(it);
      continue;
    }
    ++it;
  }
  // scheduled maintenance (production seconds)
  double pt = st_.phase == Phase::Production ? st_.game_time : -1;
  for (std::size_t i = 0; i < cfg_.maintenance.size(); ++i) {
    const auto& ms = cfg_.maintenance[i];
    auto it = st_.robots.find({static_cast<int>(ms.team), ms.robot});
    if (it == st_.robots.end()) continue;
    Robot& r = it->second;
    if (!st_.maint_done.count(2 * i) && pt >= ms.at_s) {
      st_.maint_done.insert(2 * i);
      if (r.state == rcll::robot_t::DISQUALIFIED) continue;
      if (r.state == rcll::robot_t::MAINTENANCE) {
        // already out (the field crew's or the referee's maintenance): not another cycle, and
        // its end is not this schedule's either (as the referee's SetRobotMaintenance)
        st_.maint_done.insert(2 * i + 1);
        attention(static_cast<int>(r.team), "Robot " + r.name + ": scheduled maintenance skipped, already in maintenance");
        continue;
      }
      if (!start_maintenance(r)) continue;
    }
    if (st_.maint_done.count(2 * i) && !st_.maint_done.count(2 * i + 1) && r.state == rcll::robot_t::MAINTENANCE &&
        pt >= ms.at_s + ms.duration_s) {
      st_.maint_done.insert(2 * i + 1);
      r.state = rcll::robot_t::ACTIVE;
    }
  }
  for (auto& [k, r] : st_.robots) {
    if (r.state != rcll::robot_t::MAINTENANCE) continue;
    double in = st_.now - r.maint_start;
    if (!r.maint_warned && in > cfg_.robot.maintenance_warn_s) {
      r.maint_warned = true;
      attention(static_cast<int>(r.team), "Robot " + r.name + ": maintenance ends in 30 s");
    }
    if (in > cfg_.robot.maintenance_max_s) {
      r.state = rcll::robot_t::DISQUALIFIED;
      attention(static_cast<int>(r.team), "Robot " + r.name + " disqualified: maintenance too long");
    }
  }
}

}  // namespace rcll::refbox
