#pragma once
// The action registry: every action a plan can contain, how it is carried out (its kind, the
// sim skill) and its executor, the code that advances it by one step (agent/exec_*.cpp).
#include <cstdint>
#include <map>
#include <string>

namespace rcll::agent {

struct ActionCtx;

/// How an action is carried out.
enum class ActionKind {
  Skill,      // a skill_command_t to the sim; waits for skill_status_t
  Refbox,     // prepare / reset messages, resent, done when the machine state says so
  Lock,       // lock, unlock, location-lock, location-unlock (team mutexes)
  Exogenous,  // the machine does it; done when the refbox reports the result
  Local,      // world-model bookkeeping, beacons, waiting
};

/// Advances an action by one step (from PENDING on); the action's state is its status.
using Executor = void (*)(ActionCtx&);

struct ActionType {
  std::string name;
  ActionKind kind;
  int8_t skill = 0;     // skill_command_t constant for Skill actions
  std::string doc;
  Executor step = nullptr;
  Executor while_sensed = nullptr;  // in SENSED-EFFECTS-WAIT (reset-mps: resend the reset)
};

const std::map<std::string, ActionType>& action_types();
const ActionType* find_action_type(const std::string& name);

}  // namespace rcll::agent
