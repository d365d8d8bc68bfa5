#pragma once
// The goal reasoning executive of one robot: a pure step function
//   Outputs Executive::step(const Inputs&, double now)
// over decoded bus messages and simulated time (seconds since the start of the run).
// It formulates the 2019 Carologistics goal trees (goal_classes.h), expands leaves with the
// plan library (plan_library.h), runs and monitors the actions (skills on the sim, prepare /
// reset messages to the refbox, locks with the peers) and keeps the shared world model.
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "agent/action.h"
#include "agent/exec_config.h"
#include "agent/exec_io.h"
#include "agent/exec_state.h"
#include "agent/goal.h"
#include "agent/locks.h"
#include "agent/pddl/state.h"
#include "agent/world_model.h"
#include "domain/game_setup.h"
#include "domain/random.h"
#include "domain/types.h"

namespace rcll::agent {

namespace pddl {
class ActionModel;
}
struct PddlView;
struct Ctx;

/// Production-tree leaf classes the special-role robot takes (the paper: starting an order,
/// continuing an order, preparing an empty CS; plus the final steps and idling): DELIVER,
/// PRODUCE-C0, MOUNT-FIRST-RING, MOUNT-NEXT-RING, PRODUCE-CX, FILL-CAP, DISCARD-UNKNOWN, WAIT,
/// GO-WAIT. Not: RESET-MPS, CLEAR-MPS, WAIT-FOR-MPS-PROCESS, GET-BASE-TO-FILL-RS,
/// GET-SHELF-TO-FILL-RS, FILL-RS.
bool is_production_critical_class(const std::string& cls);

/// The action model of a PDDL domain file ("" = the shipped one), parsed once per path and
/// shared. Throws domain::InputError (file:line:col) for a broken file, and for a domain that
/// lacks an operator the plan library uses.
std::shared_ptr<const pddl::ActionModel> action_model_for(const std::string& domain_file);

class Executive {
 public:
  explicit Executive(ExecConfig cfg, std::unique_ptr<LockService> locks = nullptr);
  Outputs step(const Inputs& in, double now);
  const ExecConfig& config() const { return cfg_; }
  const ExecState& state() const { return st_; }
  ExecState& mutable_state() { return st_; }  // tests
  /// The PDDL action model that decides executability and effects of every action.
  const pddl::ActionModel& action_model() const { return *model_; }
  /// Why `a` (an action of goal `goal_id`) may not run now: the domain's unmet preconditions
  /// in the projected state, or the executive's own timing conditions; empty if it may.
  std::vector<std::string> not_executable(int goal_id, const Action& a, double now) const;
  LockService& locks() { return *locks_; }
  /// The world model at `now` as formulation, plans and executors read it (the one place a Ctx is made).
  Ctx ctx(double now) const;
  std::string robot_name() const { return "R-" + std::to_string(cfg_.robot); }
  std::string team_prefix() const { return domain::team_prefix(cfg_.team); }
  int64_t stamp(double now) const { return static_cast<int64_t>(now * 10.0 + 0.5) * 8 + cfg_.robot; }

  // --- world-model queries used by goal classes, plans and executors (public for tests) ---
  bool all_own_machines_explored() const;
  /// The goal belongs to PRODUCTION-MAINTAIN or MPS-HANDLING-MAINTAIN.
  bool goal_is_production(const Goal& g) const;
  std::string held_wp() const;   // wp the robot holds, "" none
  bool holding() const { return !held_wp().empty(); }
  double dist_factor(const std::string& place) const;  // d = 1 - dist/16.124 in (0, 1]
  /// A team lock is held or requested by anyone we know of (including us).
  bool lock_taken(const std::string& name) const {
    return locks_->held_by_other(name) || locks_->state(name) == LockState::Acquired ||
           locks_->state(name) == LockState::Pending;
  }

 private:
  friend struct FormulateCtx;
  friend struct PlanCtx;
  friend struct ActionCtx;
  void ingest(const Inputs& in, double now, Outputs& out);
  void on_machine_broken(const std::string& m, double now);
  void abort_for_inactive_robot();
  void reconcile_gripper(double now);
  void report_machines(double now, Outputs& out);
  void adopt_unknown_outputs(double now);
  void finish_orphaned_handling(double now, double after_s);
  void maintain_roots(double now);
  void expand_roots(double now);
  void build_production_tree(int root, double now);
  void build_mps_handling(int root, double now);
  void leaf_transitions(double now, bool& changed);
  void acquire_resources(double now, bool& changed);
  void run_actions(double now, Outputs& out);
  void execute(Goal& g, std::vector<Action>& plan, Action& a, double now, Outputs& out);
  void finish_action(Goal& g, Action& a, bool ok, const std::string& err, double now, Outputs& out);
  void evaluate(double now, Outputs& out);
  void evaluate_simple(Goal& g, double now, Outputs& out);
  void evaluate_class(Goal& g, double now);
  void reevaluate_failure(const Action& failed);
  void release_goal_locks(int goal_id, double now);
  void release_retracted(double now);
  void process_deferred_unlocks(double now);
  void record_goal(const Goal& g, double now, Outputs& out);
  void record_action(const Action& a, double now, Outputs& out);
  bool executable(const Goal& g, const Action& a, double now, std::string* why = nullptr) const;
  /// Applies the domain effects of `a` (and the executive's bookkeeping); returns the sensed
  /// effects the world does not show yet.
  std::vector<pddl::Literal> apply_effects(const Goal& g, const Action& a, double now);
  std::vector<pddl::Literal> unconfirmed(const Goal& g, const Action& a, double now) const;
  /// The action as a ground operator and its projected state (pddl_bridge.h), with the goal's private atoms.
  PddlView view_of(int goal_id, const Action& a, double now) const;
  void set_state(Action& a, ActionState s, double now);
  int send_skill(int8_t skill, const Action& a, Outputs& out);
  void send_reset(Action& a, double now, Outputs& out);  // RESET_MACHINE for a reset-mps action

  const ExecConfig cfg_;
  std::shared_ptr<const pddl::ActionModel> model_;  // the shipped PDDL domain (shared, immutable)
  std::unique_ptr<LockService> locks_;
  ExecState st_;
  domain::Rng rng_;
};

}  // namespace rcll::agent
