#pragma once
// The agent's world model: the shared fact store (synced among the team over WM_UPDATE), the
// refbox view (game state, orders, machines, ring costs) and the field geometry the agent
// derives from machine zones (side poses, waiting points). Times are simulated seconds.
#include <rcll/game_state_t.hpp>
#include <rcll/machine_t.hpp>
#include <rcll/order_t.hpp>
#include <rcll/wm_update_t.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "agent/fact.h"
#include "agent/find_ptr.h"
#include "domain/field.h"
#include "domain/game_setup.h"
#include "domain/machine_state.h"

namespace rcll::agent {

class FactStore;
/// Forgets a workpiece: its wp-usable, colour, wp-at, holding and wp-order facts.
void forget_workpiece(FactStore& wm, const Val& w);
/// Makes workpiece `w`'s colour facts exactly these (colour_facts(): none kept for *_NONE).
void set_colours(FactStore& wm, const Val& w, domain::BaseColor b, const Rings& rings, domain::CapColor c);

/// Facts shared by the team's agents, as typed atoms (fact.h). A local view over the team
/// replica (agent/coord WmSync: last writer wins by stamp, full dumps for rejoining agents):
/// local changes are visible at once and published on the next sync_step(). Keys from peers
/// that are no atom of ours (unknown predicate, wrong arity) stay in the replica but are not
/// facts here (counted in rejected()).
class FactStore {
 public:
  FactStore();
  ~FactStore();
  FactStore(FactStore&&) noexcept;
  FactStore& operator=(FactStore&&) noexcept;
  /// (Re)creates the replica for a team and robot; present facts are kept as local changes.
  void configure(int team, int self, double tick_s, bool rejoining);
  bool has(const Fact& f) const;
  void assert_fact(const Fact& f);
  void retract(const Fact& f);
  /// Present facts of predicate `p`, in key order.
  std::vector<Fact> query(Pred p) const;
  /// The first present fact of `p` whose argument `i` is `v`, or nullopt.
  std::optional<Fact> find(Pred p, int i, const Val& v) const;
  /// Retracts every fact of `p` about `subject` (its argument subject_arg(p)).
  void retract_all(Pred p, const Val& subject);
  /// Makes the facts of `p` about `subject` (argument subject_arg(p)) exactly `want` (none if
  /// nullopt), touching nothing that is already right.
  void set_only(Pred p, const Val& subject, const std::optional<Fact>& want);
  /// Applies peers' updates and returns what to publish (deltas, dumps, sync requests).
  std::vector<wm_update_t> sync_step(double now, const std::vector<wm_update_t>& received);
  /// Present facts' wire keys (key order).
  std::set<std::string> keys() const;
  /// Peer keys that were no atom of ours, so far.
  std::size_t rejected() const { return rejected_; }
  /// Forgets everything (SETUP flush).
  void clear();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::map<std::string, Fact> facts_;  // by wire key: the replica's order
  std::size_t rejected_ = 0;
};

/// One machine as the refbox reports it.
struct MachineView {
  std::string name;
  std::optional<domain::MachineType> type;    // parsed at ingest; nullopt until known (or not a type)
  std::optional<domain::MachineState> state;  // until known
  int zone = 0, rotation = 0;     // refbox zone code; degrees
  std::vector<int> ring_colors;   // RS: its two colours
  double state_since = 0;         // simulated seconds of the last state change
  bool has_pose() const { return zone != 0; }
};

/// What the refbox tells the team.
struct RefboxView {
  int state = 0, phase = 0;      // game_state_t STATE_* / PHASE_*
  double game_time = 0;          // seconds of the current phase (at game_time_at)
  double game_time_at = -1;      // simulated seconds the game_time was received
  std::map<int, order_t> orders;                 // active orders by id
  std::map<std::string, MachineView> machines;   // own machines by name
  std::map<int, int> ring_cost;                  // ring colour -> additional bases
  std::set<std::string> reported;                // own machines the refbox has an exploration report of
  /// Game time now (extrapolated while RUNNING).
  double game_time_now(double now) const {
    if (game_time_at < 0) return game_time;
    return state == game_state_t::STATE_RUNNING ? game_time + (now - game_time_at) : game_time;
  }
  const MachineView* machine(const std::string& m) const {
    return find_ptr(machines, m);
  }
  std::optional<domain::MachineState> state_of(const std::string& m) const {
    const MachineView* v = machine(m);
    return v ? v->state : std::nullopt;
  }
};

/// Where the robot is, in the domain's terms (at r loc side).
struct RobotPlace {
  std::string loc;   // machine or waiting point; "" unknown (the domain's START)
  std::string side;  // INPUT / OUTPUT at a machine, WAIT at a waiting point
  bool known() const { return !loc.empty(); }
  /// The place's name ("C-BS-INPUT", "WAIT-C-Z23"); "" unknown.
  std::string name() const { return loc.empty() ? "" : side == "WAIT" ? loc : loc + "-" + side; }
};

/// A named place a robot can be sent to: a machine side or a waiting point.
struct Place {
  std::string name;       // "C-BS-INPUT" or "WAIT-C-BS-INPUT" or "WAIT-C-Z23"
  domain::Pose2 pose;
};

/// Field geometry derived from machine zones: side poses and waiting points.
class Geometry {
 public:
  /// Recomputes from the known machine placements (own team's plus any other known ones).
  void update(const std::vector<domain::MachinePlacement>& machines, domain::Team team);
  std::optional<domain::Pose2> side_pose(const std::string& machine, const std::string& side) const;
  /// WAIT-<m>-<side>: the nearest free zone, facing the side. Robot k (1..3) queues at the
  /// k-th nearest one, so robots leaving a side never drive into one waiting for it.
  std::optional<Place> side_waitpoint(const std::string& machine, const std::string& side, int robot = 1) const;
  /// General waiting zones WAIT-<C|M>-Zxy (three, farthest from the machines).
  const std::vector<Place>& wait_zones() const { return zones_; }
  /// A place by name; for WAIT-<m>-<side> the variant of `robot` (see side_waitpoint).
  std::optional<Place> place(const std::string& name, int robot = 1) const;
  bool ready() const { return !placements_.empty(); }
  std::size_t version() const { return version_; }

 private:
  std::map<std::string, domain::MachinePlacement> placements_;
  std::map<std::string, Place> places_;
  std::vector<Place> zones_;
  std::size_t version_ = 0;
};

}  // namespace rcll::agent
