#pragma once
// Goals and goal trees of the executive (cx-agent-2019.md sections 1 and 2).
//
// A Goal is a value in a GoalTree (ids are integers, never pointers). The tree applies the
// automatic compound-goal rules (RUN-ONE, RUN-ALL, TRY-ALL, RETRY, TIMEOUT, RUN-ENDLESS) in
// step(); what the "user" (the agent) does for leaves — select, expand, commit, dispatch,
// finish, evaluate — is done by the Executive through the same public fields.
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "domain/report_records.h"

namespace rcll::agent {

enum class GoalMode { Formulated, Selected, Expanded, Committed, Dispatched, Finished, Evaluated, Retracted };
using domain::GoalOutcome;  // COMPLETED, FAILED, REJECTED, UNKNOWN: the outcome its record reports
enum class GoalType { Achieve, Maintain };
/// How a goal's children are run. Simple goals are leaves and get a plan.
enum class SubType { Simple, RunOne, RunAll, TryAll, Retry, Timeout, RunEndless };

const char* to_string(GoalMode m);
const char* to_string(SubType s);

using Params = std::map<std::string, std::string>;  // parameter name -> value (ordered)

struct Goal {
  int id = 0;
  std::string cls;                  // goal class, e.g. "DELIVER" (see goal_classes.h)
  GoalType type = GoalType::Achieve;
  SubType sub = SubType::Simple;
  int parent = 0;                   // 0: root
  GoalMode mode = GoalMode::Formulated;
  GoalOutcome outcome = GoalOutcome::Unknown;
  std::string error;                // first word is the reason, e.g. "TIMEOUT"
  double priority = 0;              // higher is preferred
  Params params;                    // class parameters; compounds: "max-tries", "timeout", "frequency", "retract-on"
  Params meta;                      // bookkeeping: "num-tries", ...
  std::vector<std::string> required;   // resources to hold before dispatch (mutex names without prefix)
  std::vector<std::string> acquired;   // resources held
  int committed_to = 0;             // compound: the child it runs now
  int order = 0;                    // creation counter, tie-break among equal priorities (earlier first)
  // times in simulated seconds; -1 = not yet
  double formulated_at = -1, dispatched_at = -1, finished_at = -1, last_formulated = -1;
  bool started = false;             // a leaf that was dispatched (for records)
};

/// Store of goals plus the automatic compound rules. Mutable state only.
class GoalTree {
 public:
  /// Adds a goal in FORMULATED; returns its id.
  int add(Goal g, double now);
  Goal* find(int id);
  const Goal* find(int id) const;
  const std::map<int, Goal>& goals() const { return goals_; }
  /// Mutable access to the goals. A goal's `parent` and `order` are fixed by add(): do not
  /// change them afterwards (the children index is keyed on them), nor insert/erase here.
  std::map<int, Goal>& goals() { return goals_; }
  std::vector<int> children(int id) const;  // in creation order (O(children), from an index)
  /// children() computed by scanning every goal (the index's reference; tests).
  std::vector<int> children_by_scan(int id) const;
  /// Removes a goal and all its descendants.
  void erase_subtree(int id);
  /// Sets FINISHED with outcome and error (also forces unfinished descendants to FINISHED/FAILED).
  void finish(int id, GoalOutcome o, const std::string& error, double now);

  /// Applies the compound-goal rules until nothing changes. `can_dispatch(goal)` says whether a
  /// COMMITTED goal holds its required resources (the executive acquires them).
  template <class CanDispatch>
  void step(double now, CanDispatch&& can_dispatch);

  /// One pass of the rules; true if something changed.
  bool step_once(double now, const std::vector<int>& dispatchable);

 private:
  void react_to_child(Goal& g, Goal& child, double now);
  void commit_next(Goal& g, double now);
  bool step_selected(Goal& g, const std::vector<int>& kids, double now);
  bool step_dispatched(Goal& g, double now);
  bool step_endless_evaluated(Goal& g, const std::vector<int>& kids, double now);
  std::map<int, Goal> goals_;
  // parent id -> its children as (order, id), i.e. in creation order; kept by add/erase_subtree
  std::map<int, std::set<std::pair<int, int>>> kids_;
  int next_id_ = 1;
  int next_order_ = 0;
};

template <class CanDispatch>
void GoalTree::step(double now, CanDispatch&& can_dispatch) {
  for (int guard = 0; guard < 200; ++guard) {
    std::vector<int> ok;
    for (auto& [id, g] : goals_)
      if (g.mode == GoalMode::Committed && g.sub != SubType::Simple && can_dispatch(g)) ok.push_back(id);
    if (!step_once(now, ok)) break;
  }
}

}  // namespace rcll::agent
