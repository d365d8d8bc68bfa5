#pragma once
// The executive's world seen through the shipped PDDL domain (agent/pddl/rcll-domain.pddl),
// and the way back. Before it dispatches an action the executive grounds it as a domain
// operator and projects the world about that action's objects into a pddl::State; the action
// model decides executability there, and the operator's effects are written back into the
// shared facts. See agent/README.md "PDDL in the loop".
//
// Projection (per action, only the objects among its arguments plus the robot itself). The
// shared facts are the domain's atoms (fact.h, fact_pddl.h): the facts about those objects are
// selected and added as they are; what is added here is what the shared facts do not hold:
//   from the facts   holding (the robot's and the piece's), wp-usable, wp-at (unless held),
//                    colours, wp-spawned-for, cs-buffered, rs-filled-with, spot-free
//   closed world     the colours a piece has no atom of (*_NONE), wp-unused (a spawned piece
//                    not yet usable), can-hold (no holding), mps-side-free (no wp-at there),
//                    rs-filled-with ZERO, the shelf's carriers (wp-on-shelf on every spot not free)
//   refbox           mps-type, mps-team, mps-state (sensed), rs-ring-spec (RingInfo), order-*
//   game setup       cs-color (the shelves), cs-can-perform (from the buffered cap)
//   robot / locks    self, at (the last place reached; START before any), entered-field /
//                    robot-waiting, locked, location-locked (sensed: the lock service)
//   private          the goal's own atoms: bs-prepared-*, cs-prepared-for, rs-prepared-color,
//                    ds-prepared-order, order-fulfilled, ss-* (kept per goal, dropped with it)
// Write-back: the facts of the workpieces and machines an effect touched become their atoms in
// the state after it (parsed back, fact_pddl.h state_facts()), less the closed world (no place
// for a held piece, no *_NONE colour, no ZERO slide); a piece neither usable nor anywhere is
// forgotten; at / entered-field update the robot; private atoms stay with the goal.
#include <set>
#include <string>

#include "agent/fact_pddl.h"  // the domain names of the typed values (pddl_base, ...)
#include "agent/goal_classes.h"
#include "agent/locks.h"
#include "agent/pddl/action_model.h"

namespace rcll::agent {

struct Action;

/// One action as a ground domain operator and the state it is judged in.
struct PddlView {
  pddl::GroundAction action;
  pddl::State state;
};

/// Grounds `a` (plan-library names and parameters -> domain operator and arguments, see
/// pddl_operator()) and projects the facts about its objects. Throws std::invalid_argument
/// when the action names something the domain cannot express (unknown operator, a colour
/// or number out of range).
PddlView pddl_view(const pddl::ActionModel& model, const Action& a, const Ctx& c, const LockService& locks,
                   const std::set<pddl::Atom>& private_atoms);

/// Where write_back() writes.
struct PddlSink {
  FactStore& wm;
  RobotPlace& at_place;
  bool& entered_field;
  std::set<pddl::Atom>& private_atoms;  // the goal's
};

/// Applies `e` (computed in `view.state`) to the executive: the non-sensed adds and deletes.
void write_back(const pddl::ActionModel& model, const PddlView& view, const pddl::Effects& e, PddlSink sink);

}  // namespace rcll::agent
