#pragma once
// What the executive reads and writes in one step: decoded bus messages in, messages out.
#include <rcll/beacon_t.hpp>
#include <rcll/game_state_t.hpp>
#include <rcll/machine_info_t.hpp>
#include <rcll/machine_report_info_t.hpp>
#include <rcll/machine_report_t.hpp>
#include <rcll/mutex_t.hpp>
#include <rcll/order_info_t.hpp>
#include <rcll/prepare_machine_t.hpp>
#include <rcll/report_event_t.hpp>
#include <rcll/reset_machine_t.hpp>
#include <rcll/ring_info_t.hpp>
#include <rcll/skill_command_t.hpp>
#include <rcll/skill_status_t.hpp>
#include <rcll/wm_update_t.hpp>

#include <vector>

namespace rcll::agent {

/// Decoded messages of one step (only those the robot needs).
struct Inputs {
  std::vector<game_state_t> game_states;
  std::vector<order_info_t> order_infos;
  std::vector<machine_info_t> machine_infos;
  std::vector<ring_info_t> ring_infos;
  std::vector<skill_status_t> skill_status;   // any robot of the team; filtered by number
  std::vector<mutex_t> mutexes;
  std::vector<wm_update_t> wm_updates;
  std::vector<machine_report_info_t> report_infos;  // EXPLORATION: what the refbox has on record
};

struct Outputs {
  std::vector<beacon_t> beacons;
  std::vector<skill_command_t> skills;
  std::vector<prepare_machine_t> prepares;
  std::vector<reset_machine_t> resets;
  std::vector<mutex_t> mutexes;
  std::vector<wm_update_t> wm_updates;
  std::vector<report_event_t> reports;
  std::vector<machine_report_t> machine_reports;  // EXPLORATION: own machines found so far
};

}  // namespace rcll::agent
