#pragma once
// Everything mutable of one robot's executive: goals, plans, the shared facts, the refbox's
// view, and what the robot knows of itself.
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
  bool holding_sensed = false;                   // gripper sensor
  double gripper_mismatch_since = -1;            // sensor and world model disagree since (s)
  bool robot_active = true;
  bool entered_field = false;
  int last_skill_status_id = 0;
  int skill_status = 0;                          // skill_status_t::IDLE..FAILED of last_skill_status_id
  std::string skill_reason;
  int8_t skill_error = 0;                        // skill_status_t::ERR_* of last_skill_status_id
  struct Seen {
    std::string machine;
    int zone = 0, rotation = 0;
  };
  std::vector<Seen> skill_seen;                  // EXPLORE of last_skill_status_id: machines in sight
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
