#pragma once
// The plan library: each simple goal class -> a parameterised action sequence
// (cx-agent-2019.md section 3.3, "Plan" column); the actions they are made of are in the
// action registry (action_registry.h).
#include <map>
#include <string>
#include <vector>

#include "agent/action_registry.h"
#include "agent/goal.h"
#include "agent/goal_classes.h"
#include "domain/types.h"

namespace rcll::agent {

struct Action;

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
