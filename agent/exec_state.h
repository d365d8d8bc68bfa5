#pragma once
// Everything mutable of one robot's executive: goals, plans, the shared facts, the refbox's
// view, and what the robot knows of itself.
#include <rcll/skill_status_t.hpp>

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "agent/action.h"
#include "agent/goal.h"
#include "agent/lock_names.h"
#include "agent/pddl/state.h"
#include "agent/world_model.h"
#include "domain/types.h"

namespace rcll::agent {

/// What the executive knows of its robot's skills before the sim says anything: no command,
/// the robot active.
inline rcll::skill_status_t no_skill_status() {
  rcll::skill_status_t s{};
  s.active = true;
  return s;
}

/// Everything mutable of the executive, in one struct.
struct ExecState {
  GoalTree goals;
  std::map<int, std::vector<Action>> plans;     // goal id -> plan
  FactStore wm;                                  // shared facts
  RefboxView refbox;
  Geometry geometry;
  // self
  domain::Pose2 pose;
  bool pose_known = false;
  double gripper_mismatch_since = -1;            // sensor and world model disagree since (s)
  bool entered_field = false;
  /// The sim's last skill_status_t about this robot: the command it is about (id; 0 before
  /// any), its status and error, the gripper sensor (holding), whether the robot is active.
  rcll::skill_status_t skill = no_skill_status();
  struct Seen {
    std::string machine;
    int zone = 0, rotation = 0;
  };
  std::vector<Seen> skill_seen;                  // EXPLORE of skill.id: machines in sight
  bool exploration_done = false;                 // EXPLORATION goal finished (or every own machine found)
  double last_machine_report = -1;
  int next_skill_id = 1;
  RobotPlace at_place;                           // last place reached (unknown before the first)
  std::string held_seen;                         // wp held at held_since ("" none)
  double held_since = 0;                         // simulated seconds since we hold held_seen
  // beacons
  int64_t beacon_seq = 0;
  bool started = false;                          // first step done
  bool rejoining = false;                        // first step came mid-game (restart)
  // deferred location unlocks: lock name -> side pose
  std::map<std::string, domain::Pose2> deferred_unlocks;
  // per-goal plan-level locks taken by its actions (released if the goal fails)
  std::map<int, std::map<std::string, LockName>> goal_locks;  // by wire name
  // per-goal private PDDL atoms (bs-prepared-color, ds-prepared-order, ...; see pddl_bridge.h)
  std::map<int, std::set<pddl::Atom>> goal_atoms;
  int64_t machine_infos = 0;                     // MACHINE_INFO messages of our team received so far
  int last_phase = -1;
  double last_expire = -1;
  int64_t spawn_counter = 0;
};

}  // namespace rcll::agent
