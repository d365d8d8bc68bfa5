#pragma once
// The goal reasoning executive of one robot: a pure step function
//   Outputs Executive::step(const Inputs&, double now)
// over decoded bus messages and simulated time (seconds since the start of the run).
// It formulates the 2019 Carologistics goal trees (goal_classes.h), expands leaves with the
// plan library (plan_library.h), runs and monitors the actions (skills on the sim, prepare /
// reset messages to the refbox, locks with the peers) and keeps the shared world model.
#include <rcll/beacon_t.hpp>
#include <rcll/game_state_t.hpp>
#include <rcll/machine_info_t.hpp>
#include <rcll/machine_report_info_t.hpp>
#include <rcll/machine_report_t.hpp>
#include <rcll/mutex_t.hpp>
#include <rcll/order_info_t.hpp>
#include <rcll/prepare_machine_t.hpp>
#include <rcll/report_event_t.hpp>
#include <rcll/reset_machine_t.hpp>
#include <rcll/ring_info_t.hpp>
#include <rcll/skill_command_t.hpp>
#include <rcll/skill_status_t.hpp>
#include <rcll/wm_update_t.hpp>

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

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
  std::map<std::string, int> cs_cap_color;        // CS name -> cap colour on its shelf (1 BLACK, 2 GREY)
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

/// Decoded messages of one step (only those the robot needs).
struct Inputs {
  std::vector<game_state_t> game_states;
  std::vector<order_info_t> order_infos;
  std::vector<machine_info_t> machine_infos;
  std::vector<ring_info_t> ring_infos;
  std::vector<skill_status_t> skill_status;   // any robot of the team; filtered by number
  std::vector<mutex_t> mutexes;
  std::vector<wm_update_t> wm_updates;
  std::vector<machine_report_info_t> report_infos;  // EXPLORATION: what the refbox has on record
};

struct Outputs {
  std::vector<beacon_t> beacons;
  std::vector<skill_command_t> skills;
  std::vector<prepare_machine_t> prepares;
  std::vector<reset_machine_t> resets;
  std::vector<mutex_t> mutexes;
  std::vector<wm_update_t> wm_updates;
  std::vector<report_event_t> reports;
  std::vector<machine_report_t> machine_reports;  // EXPLORATION: own machines found so far
};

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
};

/// Everything mutable of the executive, in one struct.
struct ExecState {
  GoalTree goals;
  std::map<int, std::vector<Action>> plans;     // goal id -> plan
  FactStore wm;                                  // shared facts
  RefboxView refbox;
  Geometry geometry;
  // self
  domain::Pose2 pose;
  bool pose_known = false;
  bool holding_sensed = false;                   // gripper sensor
  double gripper_mismatch_since = -1;            // sensor and world model disagree since (s)
  bool robot_active = true;
  bool entered_field = false;
  int last_skill_status_id = 0;
  int skill_status = 0;                          // skill_status_t::IDLE..FAILED of last_skill_status_id
  std::string skill_reason;
  struct Seen {
    std::string machine;
    int zone = 0, rotation = 0;
  };
  std::vector<Seen> skill_seen;                  // EXPLORE of last_skill_status_id: machines in sight
  bool exploration_done = false;                 // EXPLORATION goal finished (or every own machine found)
  double last_machine_report = -1;
  int next_skill_id = 1;
  std::string at_place;                          // last place reached ("" unknown)
  std::string held_seen;                         // wp held at held_since ("" none)
  double held_since = 0;                         // simulated seconds since we hold held_seen
  // beacons
  int64_t beacon_seq = 0;
  bool started = false;                          // first step done
  bool rejoining = false;                        // first step came mid-game (restart)
  // deferred location unlocks: lock name -> side pose
  std::map<std::string, domain::Pose2> deferred_unlocks;
  // per-goal plan-level locks taken by its actions (released if the goal fails)
  std::map<int, std::set<std::string>> goal_locks;
  // per-goal private PDDL atoms (bs-prepared-color, ds-prepared-order, ...; see pddl_bridge.h)
  std::map<int, std::set<pddl::Atom>> goal_atoms;
  int64_t machine_infos = 0;                     // MACHINE_INFO messages of our team received so far
  int last_phase = -1;
  double last_expire = -1;
  int64_t spawn_counter = 0;
};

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
  std::string robot_name() const { return "R-" + std::to_string(cfg_.robot); }
  std::string team_prefix() const { return domain::team_prefix(cfg_.team); }
  int64_t stamp(double now) const { return static_cast<int64_t>(now * 10.0 + 0.5) * 8 + cfg_.robot; }

  // --- world-model queries used by goal classes and plans (public for tests) ---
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
  void ingest(const Inputs& in, double now, Outputs& out);
  void on_machine_broken(const std::string& m, double now);
  void abort_for_inactive_robot();
  void reconcile_gripper(double now);
  bool all_own_machines_explored() const;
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
  bool goal_is_production(const Goal& g) const;

  const ExecConfig cfg_;
  std::shared_ptr<const pddl::ActionModel> model_;  // the shipped PDDL domain (shared, immutable)
  std::unique_ptr<LockService> locks_;
  ExecState st_;
  domain::Rng rng_;
};

}  // namespace rcll::agent
