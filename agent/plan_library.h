#pragma once
// The plan library: each simple goal class -> a parameterised action sequence
// (cx-agent-2019.md section 3.3, "Plan" column), plus the action registry that says how each
// action executes (skill on the sim, message to the refbox, lock, exogenous wait, local).
#include <map>
#include <string>
#include <vector>

#include "agent/goal.h"
#include "agent/goal_classes.h"
#include "domain/types.h"

namespace rcll::agent {

struct Action;

/// How an action is carried out.
enum class ActionKind {
  Skill,      // a skill_command_t to the sim; waits for skill_status_t
  Refbox,     // prepare / reset messages, resent, done when the machine state says so
  Lock,       // lock, unlock, location-lock, location-unlock (team mutexes)
  Exogenous,  // the machine does it; done when the refbox reports the result
  Local,      // world-model bookkeeping, beacons, waiting
};

struct ActionType {
  std::string name;
  ActionKind kind;
  int8_t skill = 0;     // skill_command_t constant for Skill actions
  std::string doc;
};

const std::map<std::string, ActionType>& action_types();
const ActionType* find_action_type(const std::string& name);

struct PlanEntry {
  std::string goal_class;
  std::string doc;  // the sequence, in the digest's notation
  std::function<std::vector<Action>(const Goal&, const Ctx&)> expand;
};

const std::map<std::string, PlanEntry>& plan_library();
/// The operator of the shipped PDDL domain (agent/pddl/rcll-domain.pddl) an action is an
/// instance of: rs-mount-ring -> rs-mount-ring<ring-pos>, fulfill-order -> fulfill-order-c<n>
/// (n = number of rings of the order, param "complexity"), others by name.
std::string pddl_operator(const std::string& action, const Params& params);

/// The look-outs (zone names) robot `robot` of `team_size` explores in EXPLORATION, in order.
std::vector<std::string> exploration_zones(domain::Team team, int robot, int team_size);

/// The plan for a goal (actions numbered from 1); empty if the class has no entry.
std::vector<Action> expand_plan(const Goal& g, const Ctx& c);

}  // namespace rcll::agent
