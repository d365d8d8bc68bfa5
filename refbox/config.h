#pragma once
// The refbox's configuration: the scenario's game fields plus its `refbox:` section.
// Const after construction (read_config); the game keeps its mutable state elsewhere.
//
// Scenario `refbox:` keys (all optional):
//   rules: code | rulebook        "code" (default) follows the 2019 refbox code, "rulebook" the
//                                 2019 rulebook where they differ (prepare timeout 30 s)
//   prepare_timeout_s: 45         PREPARED without a workpiece -> BROKEN (overrides `rules`)
//   processing_timeout_s: 90      PROCESSING/PROCESSED -> BROKEN
//   broken_s: 30                  BROKEN -> IDLE
//   wait_idle_s: 5                WAIT-IDLE -> IDLE
//   down_times: true              one RS and one CS go DOWN once in production
//   prepare_timeout_during_down: true   2019 bug kept: the prepare clock runs on while DOWN
//   workpiece_tracking: true      track pieces through barcodes
//   fail_safe: true               an untracked step turns tracking off; points paid at delivery
//   auto_confirm: true            confirm deliveries automatically (else they stay unconfirmed)
//   breaks:                       scheduled machine breaks (the controller's SetMachineState BROKEN)
//     - {machine: C-RS1, at_s: 300}                          at_s in production seconds
//   maintenance:                  scheduled robot maintenance (the referee's SetRobotMaintenance)
//     - {team: cyan, robot: 2, at_s: 100, duration_s: 60}   at_s in production seconds
#include <cstdint>
#include <string>
#include <vector>

#include "domain/game_setup.h"
#include "domain/scenario.h"
#include "domain/types.h"
#include "refbox/rules.h"

namespace rcll::refbox {

struct MaintenanceSpec {
  domain::Team team = domain::Team::Cyan;
  int robot = 1;            // robot number
  double at_s = 0;          // production seconds when it enters maintenance
  double duration_s = 60;   // seconds until it returns
};

struct BreakSpec {
  std::string machine;      // e.g. "C-RS1"
  double at_s = 0;          // production seconds
};

struct Config {
  uint64_t seed = 1;
  // phase lengths, seconds (0 skips the phase)
  double setup_s = 300, exploration_s = 180, production_s = 1020, overtime_s = 300;
  std::string team_cyan, team_magenta;  // "" if the team does not play
  domain::FieldLayout layout;           // machine placement (may be empty: zones unknown)
  domain::GameSetup setup;              // refbox report: orders / rings given if non-empty
  MachineTimings machine;
  RobotTimings robot;
  Periods periods;
  ScoringTable scoring;
  bool down_times = true;
  bool tracking = true;
  bool fail_safe = true;
  bool auto_confirm = true;
  std::vector<MaintenanceSpec> maintenance;
  std::vector<BreakSpec> breaks;
  bool gateway = false;             // the scenario has `gateway:`: MACHINE_INFO_ALL is published
  bool external_referee = false;    // `gateway.referee: external`: PRE_GAME until a controller starts the game
  double post_game_s = 0;           // run seconds in POST_GAME before the stop (gateway games: outside software sees it)

  bool plays(domain::Team t) const;  // team has a name (or nobody has: training, both listed)
};

/// Reads the scenario (strictly: unknown `refbox:` keys throw domain::InputError).
Config read_config(const domain::Scenario& scenario);

}  // namespace rcll::refbox
