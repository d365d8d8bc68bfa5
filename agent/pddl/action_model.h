#pragma once
// The PDDL action model the executive uses during execution: ground an action of the domain
// with arguments, decide whether it is executable in a State, and compute / apply its effects.
// Effects on "sensed" predicates (RCLL: mps-state, location-locked) are not applied by
// apply(); they are returned separately so the executive can hold the action until the
// refbox/sim confirms them (SENSED-EFFECTS-WAIT), or drop them for non-waiting operators.
//
//   auto model = ActionModel(load_domain(rcll_domain_path()), rcll_model_config());
//   GroundAction a = model.ground("wp-get", {"R-1", "WP1", "C-BS", "OUTPUT"});
//   Check c = model.check(a, state);          // c.ok, c.unmet = {"at(R-1,C-BS,OUTPUT)", ...}
//   Effects e = model.effects(a, state);      // e.add/e.del (applied), e.sensed (held)
//   model.apply(e, state);                    // state := state - del + add
//   ... later, after refbox updates:  if (model.unconfirmed(e, state).empty()) -> FINAL
#include <map>
#include <set>
#include <string>
#include <vector>

#include "agent/pddl/pddl_domain.h"
#include "agent/pddl/state.h"

namespace rcll::agent::pddl {

struct ModelConfig {
  /// Predicates whose effects are sensed, not applied (RCLL: mps-state, location-locked).
  std::set<std::string> sensed_predicates;
  /// Operators that do not wait for their sensed effects (RCLL: wp-put, wp-get, prepare-*,
  /// location-unlock). Recorded for the executive (waits_for_sensed()).
  std::set<std::string> non_waiting_operators;
  /// Operators whose execution is the world's (refbox) doing; the executive marks them
  /// succeeded once executable (RCLL: bs-dispense, cs-*-cap, rs-mount-ring*, fulfill-order-*).
  std::set<std::string> exogenous_operators;
  /// If true, every argument must be a constant or an object of State::objects whose type
  /// fits the parameter; if false, unknown objects are accepted (known ones are still checked).
  bool strict_objects = true;
};

/// The RCLL configuration of the digest (section 4).
ModelConfig rcll_model_config();

/// An action of the domain with its arguments.
struct GroundAction {
  std::string name;
  std::vector<std::string> args;
  std::string str() const;  // "wp-get(R-1,WP1,C-BS,OUTPUT)"
};

/// Result of an executability check.
struct Check {
  bool ok = false;
  /// Human-readable reasons, deterministic order: typing problems ("argument 2 'X' of
  /// wp-get is not a workpiece"), then each unmet top-level precondition conjunct as a ground
  /// literal, e.g. "at(R-1,C-BS,OUTPUT)", "!mps-state(C-BS,BROKEN)", "(= C-BS C-CS1)".
  std::vector<std::string> unmet;
};

/// Effects of a ground action in a state (conditional effects evaluated in that state).
struct Effects {
  std::vector<Atom> add;          // non-sensed positive effects, sorted, unique
  std::vector<Atom> del;          // non-sensed negative effects, sorted, unique
  std::vector<Literal> sensed;    // effects on sensed predicates, sorted, unique
};

class ActionModel {
 public:
  ActionModel(Domain domain, ModelConfig config = {});

  const Domain& domain() const { return domain_; }
  const ModelConfig& config() const { return config_; }
  bool has_action(const std::string& name) const { return domain_.action(name) != nullptr; }

  /// Grounds an action. Throws std::invalid_argument for an unknown action or a wrong number
  /// of arguments (typing is checked by check()).
  GroundAction ground(const std::string& name, const std::vector<std::string>& args) const;
  /// Grounds by parameter name without '?', e.g. ground_named("wp-put", {{"r","R-1"},{"wp","WP1"},
  /// {"m","C-CS1"}}). Throws std::invalid_argument naming missing or unknown parameters.
  GroundAction ground_named(const std::string& name, const std::map<std::string, std::string>& params) const;
  /// Typing of the arguments and the precondition against `state`.
  Check check(const GroundAction& a, const State& state) const;
  bool executable(const GroundAction& a, const State& state) const { return check(a, state).ok; }
  /// Effects in `state`. Deletes are listed before adds are applied; an atom both added
  /// and deleted ends up added (PDDL semantics).
  Effects effects(const GroundAction& a, const State& state) const;
  /// state := (state - del) + add; sensed effects too if include_sensed.
  void apply(const Effects& e, State& state, bool include_sensed = false) const;
  /// The sensed effects of `e` that `state` does not show yet (empty: all confirmed, the action
  /// may leave SENSED-EFFECTS-WAIT). A positive literal is confirmed when the atom holds, a
  /// negative one when it does not.
  std::vector<Literal> unconfirmed(const Effects& e, const State& state) const;
  /// check, effects, apply in one go; returns false (state unchanged) if not executable.
  bool execute(const GroundAction& a, State& state, bool include_sensed = false) const;

  bool is_sensed(const std::string& predicate) const { return config_.sensed_predicates.count(predicate) > 0; }
  /// False for non-waiting operators: their sensed effects are not awaited.
  bool waits_for_sensed(const std::string& action) const { return config_.non_waiting_operators.count(action) == 0; }
  bool is_exogenous(const std::string& action) const { return config_.exogenous_operators.count(action) > 0; }
  /// Type of an object: a constant's declared type, else State::objects, else "".
  std::string type_of(const std::string& object, const State& state) const;

 private:
  const Domain domain_;
  const ModelConfig config_;
};

}  // namespace rcll::agent::pddl
