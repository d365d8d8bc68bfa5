#pragma once
// The goal classes of the 2019 RCLL agent (cx-agent-2019.md section 3) and the read-only
// view of the world they are formulated from.
//
// Every class is registered by name with its documentation, the production-tree node it is
// formulated under, and a formulation function. The production tree itself (nodes and their
// priorities) is one table: production_tree().
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agent/goal.h"
#include "agent/world_model.h"

namespace rcll::agent {

class Executive;
struct ExecConfig;
struct ExecState;

/// A workpiece as the shared world model knows it.
struct WorkpieceView {
  std::string id;              // "WP-..." (bases) or "CC-..." (cap carriers)
  domain::BaseColor base = domain::BaseColor::None;  // CLEAR: a cap carrier
  Rings rings;                                       // mounted rings, first first
  domain::CapColor cap = domain::CapColor::None;
  std::string machine;         // where it is ("" if held)
  std::optional<domain::Side> side;  // the machine's side it is at (none if held)
  std::string held_by;         // robot name "R-2", "" if not held
  int order = 0;               // bound order, 0 none
};

/// An order's colours in the domain's types (order_t keeps the refbox's codes).
inline domain::BaseColor base_of(const order_t& o) { return static_cast<domain::BaseColor>(o.base_color); }
inline domain::CapColor cap_of(const order_t& o) { return static_cast<domain::CapColor>(o.cap_color); }
inline domain::RingColor ring_of(const order_t& o, int i) {
  return static_cast<domain::RingColor>(o.ring_colors[static_cast<std::size_t>(i)]);
}
/// A colour's code as plan parameters and the refbox messages keep it ("2").
template <class Colour>
std::string code(Colour c) {
  return std::to_string(static_cast<int>(c));
}

/// What formulation and plan expansion read: the executive's world model at one instant.
struct Ctx {
  const Executive& ex;
  const ExecConfig& cfg;
  const ExecState& st;
  double now;        // simulated seconds
  double game_time;  // production seconds

  std::string robot() const;                       // "R-1"
  std::string mname(const char* type, int index = 0) const;  // "C-BS", "C-CS1"
  std::vector<std::string> machines_of(domain::MachineType type) const;  // known own machines of a type
  std::optional<domain::MachineState> mstate(const std::string& m) const;  // refbox state, nullopt unknown
  bool usable(const std::string& m) const;         // known and neither BROKEN nor DOWN
  bool side_free(const std::string& m, domain::Side side) const;  // no wp there
  bool handling_pending(const std::string& m) const;  // an mps-handling request waits
  domain::CapColor cs_buffered(const std::string& m) const;  // cap colour buffered, None none
  domain::CapColor cs_color(const std::string& m) const;     // cap colour on its shelf
  int rs_filled(const std::string& m) const;       // unused bases on the slide
  int shelf_slot(const std::string& m) const;      // a slot with a cap carrier, -1 none
  int ring_cost(int color) const;                  // additional bases, 0 if unknown
  std::string rs_for_ring(int color) const;        // own RS that mounts the colour, "" none
  std::vector<WorkpieceView> workpieces() const;
  std::optional<WorkpieceView> wp(const std::string& id) const;
  std::string held() const;                        // wp held by this robot, "" none
  std::string spawned() const;                     // wp spawned for this robot, "" none
  bool order_started(int order) const;             // a wp is bound to it
  int delivered(const order_t& o) const;           // by our team (refbox count or our own record)
  bool order_open(int order) const;                // active and not yet delivered often enough
  /// The uncapped workpieces bound to an open order, each with its order (workpieces() order).
  std::vector<std::pair<WorkpieceView, const order_t*>> open_products() const;
  bool order_allowed(const order_t& o) const;
  bool bs_usable() const;
  /// A cap of this colour can still be had: buffered in a CS or a carrier on a shelf of its colour.
  bool cap_available(domain::CapColor color) const;
  double d(const std::string& place) const;        // distance factor (0, 1]
  /// The robot stands at the waiting place `name`: its last place is it, and its pose is within
  /// 0.5 m of it. A go-wait whose move failed on the way is accepted (waiting points are a
  /// courtesy) and leaves the place named without the robot there; waiting then would stand
  /// wherever it stopped, perhaps in front of a machine side a robot needs (paper-failures
  /// seed 38: two 90 s move timeouts; robocup-2019 real setup 69: a robot waited for a process
  /// 3 m from its zone, in front of the other team's RS input, for 150 s).
  bool stands_at(const std::string& name) const;
};

/// One formulated goal and the tree node it goes under.
struct Candidate {
  Goal goal;
  std::string node;  // e.g. "INTERMEDEATE-STEPS", "URGENT"
};

struct GoalClass {
  std::string name;     // "DELIVER"
  std::string doc;      // what it achieves, when it is formulated, its priority
  std::string node;     // default tree node ("" for roots and maintain children)
  std::function<void(const Ctx&, std::vector<Candidate>&)> formulate;
  bool bookkeeping = false;  // periodic maintenance leaf, not recorded by default
};

/// All goal classes by name.
const std::map<std::string, GoalClass>& goal_classes();
const GoalClass* find_goal_class(const std::string& name);

/// One inner node of the production tree (all RUN-ONE).
struct TreeNode {
  std::string name;
  std::string parent;  // "" = child of PRODUCTION-MAINTAIN
  double priority;     // higher first among siblings
};
/// The 2019 production tree, parents before children.
const std::vector<TreeNode>& production_tree();

/// Classes whose FORMULATED goals drop same-MPS goals outside URGENT (reject rule 7).
bool is_mounting_class(const std::string& cls);

}  // namespace rcll::agent
