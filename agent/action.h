#pragma once
// One step of a plan and its execution states (cx-agent-2019.md section 6).
#include <cstdint>
#include <string>
#include <vector>

#include "agent/goal.h"
#include "agent/pddl/state.h"

namespace rcll::agent {

/// Action states (cx-agent-2019.md section 6).
enum class ActionState {
  Formulated, Pending, Waiting, Running, ExecSucceeded, ExecFailed,
  SensedEffectsWait, SensedEffectsHold, EffectsApplied, Final, Failed
};
const char* to_string(ActionState s);

/// One step of a plan.
struct Action {
  int id = 0;                  // order in the plan, from 1
  std::string name;            // e.g. "wp-get"
  Params params;               // e.g. m=C-BS side=OUTPUT wp=WP-3
  ActionState state = ActionState::Formulated;
  double state_since = 0;      // simulated seconds
  double start = -1, end = -1; // pending .. final/failed
  int skill_id = 0;            // skill command id while a skill runs
  int retries = 0;             // wp-get re-tries so far
  double last_send = -1;       // prepare/reset/lock: last (re)send
  int64_t infos_at_send = 0;   // prepare: MACHINE_INFO count when it was last sent
  int baseline = 0;            // fulfill-order: deliveries seen when it started
  bool seen_busy = false;      // exogenous: machine left its idle state once
  std::vector<pddl::Literal> sensed;  // SENSED-EFFECTS-WAIT: the sensed effects not confirmed yet
  std::string error;
  int8_t skill_error = 0;      // the failed skill's skill_status_t::ERR_* (0 none): recovery branches on it
};

}  // namespace rcll::agent
