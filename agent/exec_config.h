#pragma once
// The configuration of one robot's executive (what the scenario's `agent:` section and the
// command line set); const after construction.
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "domain/game_setup.h"
#include "domain/types.h"

namespace rcll::agent {

/// Configuration of one robot's executive; const after construction.
struct ExecConfig {
  domain::Team team = domain::Team::Cyan;
  int robot = 1;                          // 1..3
  std::string team_name = "Carologistics";
  uint64_t seed = 1;
  int team_size = 3;                      // robots of the team; 1 = no peers (locks granted at once)
  bool enable_bot = true;                 // false: the production selector has only NO-PROGRESS
  std::set<int> allowed_complexities{0, 1, 2, 3};  // 2019 used {C0, C2, C3} (+C1 after 540 s)
  bool c1_after_cutoff = false;           // 2019 gating: allow C1 only after 540 s
  std::string competitive_priority = "DEFAULT";  // DEFAULT, HIGH or LOW
  domain::Shelves shelves = domain::default_shelves();  // the game setup's shelf contents (field.shelves)
  std::vector<domain::MachinePlacement> layout;  // known layout (scenario), used until MACHINE_INFO has zones
  double enter_field_delay_s = 10;        // robot n waits (n-1) * this before entering the field
  bool report_bookkeeping = false;        // also record SEND-BEACON / EXPIRE-LOCKS goals
  bool refill_shelves = false;            // someone refills empty CS shelves (REFILL-SHELF); the bench's sim does not
  int special_role_robot = 0;             // 1..3: that robot formulates only production-critical leaves; 0 off
  std::string domain_file;                // PDDL domain to run with; "" = the shipped agent/pddl/rcll-domain.pddl
  /// Seconds every action of a plan waits after it is selected before it executes: the 2019 CX
  /// agent's own latency (world-model synchronisation, lock handling, execution monitoring between
  /// actions; the paper, section 7: about 23 % of goal time was not spent in actions). 0 = off.
  double action_latency_s = 0;
};

}  // namespace rcll::agent
