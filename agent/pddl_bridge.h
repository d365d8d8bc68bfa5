#pragma once
// The executive's world seen through the shipped PDDL domain (agent/pddl/rcll-domain.pddl),
// and the way back. The executive keeps its world in its own terms (the team's shared facts,
// the refbox view, its locks); before it dispatches an action it grounds the action as a
// domain operator and projects the facts about that action's objects into a pddl::State; the
// action model decides executability there, and the operator's effects are written back
// into the executive's facts. See agent/README.md "PDDL in the loop".
//
// Projection (per action, only the objects among its arguments plus the robot itself):
//   robot      self, at (from the last place reached; START before any), can-hold, holding,
//              entered-field / robot-waiting
//   machine    mps-type, mps-team, mps-state (sensed: the refbox), mps-side-free (no wp-at),
//              locked (own team lock), location-locked (sensed: the lock service), cs-buffered,
//              cs-can-perform, cs-color, rs-ring-spec (RingInfo), rs-filled-with, shelf spots
//              (spot-free / wp-on-shelf; the carrier of the action's slot is the action's cc)
//   workpiece  wp-usable, wp-at / holding, wp-base/ring1..3/cap-color, or for a spawned one
//              wp-spawned-for, wp-unused and *_NONE colours
//   order      order-complexity, -base/-ring1..3/-cap-color, order-gate (OrderInfo)
//   private    the goal's own atoms: bs-prepared-*, cs-prepared-for, rs-prepared-color,
//              ds-prepared-order, order-fulfilled, ss-* (kept per goal, dropped with it)
// Write-back: workpieces touched by an effect get their wp / wp-col / wp-at / wp-held facts
// rewritten (gone when neither usable nor anywhere); cs-buffered, rs-filled, shelf-taken,
// spawned-for likewise; at / entered-field update the robot; private atoms stay with the goal.
#include <set>
#include <string>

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

/// Name mappings used by the projection (exposed for tests).
std::string pddl_base(int c);   // 0 BASE_NONE, 1 BASE_RED .. 4 BASE_CLEAR
std::string pddl_ring(int c);   // 0 RING_NONE, 1 RING_BLUE .. 4 RING_YELLOW
std::string pddl_cap(int c);    // 0 CAP_NONE, 1 CAP_BLACK, 2 CAP_GREY
std::string pddl_num(int n);    // 0 ZERO .. 3 THREE
std::string pddl_order(int id);  // "O3"

}  // namespace rcll::agent
