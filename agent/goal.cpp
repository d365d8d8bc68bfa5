#include "agent/goal.h"

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <utility>

#include "agent/find_ptr.h"
#include "domain/enum_names.h"

namespace rcll::agent {

namespace {
// The names in declaration order (goal.h): the strings of records and logs.
constexpr const char* kModeNames[] = {"FORMULATED", "SELECTED", "EXPANDED", "COMMITTED",
                                      "DISPATCHED", "FINISHED", "EVALUATED", "RETRACTED"};
constexpr const char* kSubTypeNames[] = {"SIMPLE",        "RUN-ONE-OF-SUBGOALS", "RUN-ALL-OF-SUBGOALS", "TRY-ALL-OF-SUBGOALS",
                                         "RETRY-SUBGOAL", "TIMEOUT-SUBGOAL",     "RUN-ENDLESS"};
static_assert(std::size(kModeNames) == static_cast<std::size_t>(GoalMode::Retracted) + 1);
static_assert(std::size(kSubTypeNames) == static_cast<std::size_t>(SubType::RunEndless) + 1);
}  // namespace

const char* to_string(GoalMode m) { return domain::name_at(kModeNames, m); }
const char* to_string(SubType s) { return domain::name_at(kSubTypeNames, s); }

int GoalTree::add(Goal g, double now) {
  g.id = next_id_++;
  g.order = next_order_++;
  g.mode = GoalMode::Formulated;
  g.outcome = GoalOutcome::Unknown;
  g.formulated_at = now;
  g.last_formulated = now;
  const int id = g.id;
  kids_[g.parent].emplace(g.order, id);
  goals_[id] = std::move(g);
  return id;
}

Goal* GoalTree::find(int id) { return find_ptr(goals_, id); }
const Goal* GoalTree::find(int id) const { return find_ptr(goals_, id); }

std::vector<int> GoalTree::children(int id) const {
  auto it = kids_.find(id);
  if (it == kids_.end()) return {};
  std::vector<int> out;
  out.reserve(it->second.size());
  for (const auto& p : it->second) out.push_back(p.second);
  return out;
}

std::vector<int> GoalTree::children_by_scan(int id) const {
  std::vector<std::pair<int, int>> v;
  for (const auto& [gid, g] : goals_)
    if (g.parent == id) v.emplace_back(g.order, gid);
  std::sort(v.begin(), v.end());
  std::vector<int> out;
  for (auto& p : v) out.push_back(p.second);
  return out;
}

void GoalTree::erase_subtree(int id) {
  for (int c : children(id)) erase_subtree(c);
  kids_.erase(id);
  auto it = goals_.find(id);
  if (it == goals_.end()) return;
  auto pk = kids_.find(it->second.parent);
  if (pk != kids_.end()) {
    pk->second.erase({it->second.order, id});
    if (pk->second.empty()) kids_.erase(pk);
  }
  goals_.erase(it);
}

void GoalTree::finish(int id, GoalOutcome o, const std::string& error, double now) {
  Goal* g = find(id);
  if (!g) return;
  if (g->mode < GoalMode::Finished) {
    g->mode = GoalMode::Finished;
    g->outcome = o;
    g->error = error;
    g->finished_at = now;
  }
  // goal-reasoner-finish-sub-goals-of-finished-parent
  for (int c : children(id)) {
    Goal* cg = find(c);
    if (cg && cg->mode < GoalMode::Finished) {
      if (cg->mode == GoalMode::Formulated) {
        cg->mode = GoalMode::Retracted;
        cg->outcome = GoalOutcome::Rejected;
        cg->error = "PARENT-FINISHED";
        for (int gc : children(c)) finish(gc, GoalOutcome::Rejected, "PARENT-FINISHED", now);
      } else {
        finish(c, GoalOutcome::Failed, "PARENT-FINISHED", now);
      }
    }
  }
}

namespace {
double param_num(const Goal& g, const char* key, double def) {
  auto it = g.params.find(key);
  if (it == g.params.end()) return def;
  char* end = nullptr;
  double v = std::strtod(it->second.c_str(), &end);
  return (end && *end == '\0') ? v : def;
}
bool has_num(const Goal& g, const char* key) {
  auto it = g.params.find(key);
  if (it == g.params.end()) return false;
  char* end = nullptr;
  std::strtod(it->second.c_str(), &end);
  return end && *end == '\0' && !it->second.empty();
}
}  // namespace

void GoalTree::commit_next(Goal& g, double now) {
  int best = 0;
  double best_prio = 0;
  int best_order = 0;
  int n_children = 0;
  bool any_active = false, any_failed = false, all_rejected = true, all_completed = true;
  for (int c : children(g.id)) {
    const Goal& cg = goals_.at(c);
    ++n_children;
    if (cg.mode == GoalMode::Formulated && cg.type == GoalType::Achieve) {
      if (!best || cg.priority > best_prio || (cg.priority == best_prio && cg.order < best_order)) {
        best = c;
        best_prio = cg.priority;
        best_order = cg.order;
      }
    }
    if (cg.mode != GoalMode::Formulated && cg.mode != GoalMode::Retracted) any_active = true;
    if (cg.outcome == GoalOutcome::Failed) any_failed = true;
    if (cg.outcome != GoalOutcome::Rejected) all_rejected = false;
    if (cg.outcome != GoalOutcome::Completed) all_completed = false;
  }
  if (best) {
    // the child itself becomes SELECTED when the parent dispatches
    g.committed_to = best;
    g.mode = GoalMode::Committed;
    if (g.sub == SubType::Retry) {
      int n = g.meta.count("num-tries") ? std::atoi(g.meta["num-tries"].c_str()) : 0;
      g.meta["num-tries"] = std::to_string(n + 1);
    }
    return;
  }
  if (any_active) return;
  if (g.sub == SubType::RunEndless) {
    // The executive creates the children of a RUN-ENDLESS root when it selects it.
    if (n_children > 0) finish(g.id, GoalOutcome::Failed, all_rejected ? "ALL-SUBGOALS-REJECTED" : "NO-SUBGOALS", now);
    return;
  }
  // How the compound goal ends now that no child is active: (outcome, reason).
  using End = std::pair<GoalOutcome, const char*>;
  End end{GoalOutcome::Failed, "NO-SUBGOALS"};
  if (n_children > 0 && g.sub == SubType::RunOne)
    end = all_rejected ? End{GoalOutcome::Rejected, "ALL-SUBGOALS-REJECTED"}
                       : End{GoalOutcome::Failed, "NO-SUBGOAL-COMPLETED"};
  else if (n_children > 0 && g.sub == SubType::RunAll)
    end = all_completed ? End{GoalOutcome::Completed, ""} : End{GoalOutcome::Failed, "SUBGOAL-NOT-COMPLETED"};
  else if (n_children > 0 && g.sub == SubType::TryAll)
    end = any_failed ? End{GoalOutcome::Failed, "ALL-SUBGOALS-FAILED"}
                     : End{GoalOutcome::Rejected, "ALL-SUBGOALS-REJECTED"};
  finish(g.id, end.first, end.second, now);
}

void GoalTree::react_to_child(Goal& g, Goal& child, double now) {
  g.committed_to = 0;
  const GoalOutcome o = child.outcome;
  switch (g.sub) {
    case SubType::RunOne:
      if (o == GoalOutcome::Rejected) g.mode = GoalMode::Expanded;  // backtracking: next child
      else finish(g.id, o, child.error, now);
      break;
    case SubType::RunAll:
      if (o == GoalOutcome::Completed) g.mode = GoalMode::Expanded;
      else finish(g.id, o, child.error, now);
      break;
    case SubType::TryAll:
      if (o == GoalOutcome::Completed) finish(g.id, o, "", now);
      else g.mode = GoalMode::Expanded;
      break;
    case SubType::Retry: {
      const int tries = g.meta.count("num-tries") ? std::atoi(g.meta["num-tries"].c_str()) : 0;
      const int max_tries = static_cast<int>(param_num(g, "max-tries", 1));
      if (o == GoalOutcome::Completed || tries >= max_tries) {
        finish(g.id, o, child.error, now);
      } else {
        // reset the same child (and its subtree) for another try
        for (int c : children(child.id)) erase_subtree(c);
        child.mode = GoalMode::Formulated;
        child.outcome = GoalOutcome::Unknown;
        child.error.clear();
        child.started = false;
        child.dispatched_at = child.finished_at = -1;
        g.mode = GoalMode::Expanded;
      }
      break;
    }
    case SubType::Timeout:
      finish(g.id, o, child.error, now);
      break;
    case SubType::RunEndless:
      if (o == GoalOutcome::Rejected) finish(g.id, GoalOutcome::Failed, "ALL-SUBGOALS-REJECTED", now);
      else finish(g.id, o, child.error, now);
      break;
    case SubType::Simple:
      break;
  }
}

bool GoalTree::step_once(double now, const std::vector<int>& dispatchable) {
  bool changed = false;
  std::vector<int> ids;
  for (auto& [id, g] : goals_) ids.push_back(id);
  for (int id : ids) {
    Goal* gp = find(id);
    if (!gp) continue;
    Goal& g = *gp;
    // Roots in RETRACTED with nothing held are removed.
    if (g.parent == 0 && g.mode == GoalMode::Retracted && g.acquired.empty()) {
      erase_subtree(id);
      changed = true;
      continue;
    }
    if (g.sub == SubType::Simple) continue;
    const std::vector<int> kids = children(id);
    // EVALUATED children are retracted by their parent.
    for (int c : kids) {
      Goal& cg = goals_.at(c);
      if (cg.mode == GoalMode::Evaluated) {
        cg.mode = GoalMode::Retracted;
        changed = true;
      }
    }
    switch (g.mode) {
      case GoalMode::Selected:
        changed |= step_selected(g, kids, now);
        break;
      case GoalMode::Expanded: {
        const GoalMode before = g.mode;
        commit_next(g, now);
        changed |= g.mode != before;
        break;
      }
      case GoalMode::Committed:
        if (std::find(dispatchable.begin(), dispatchable.end(), id) != dispatchable.end()) {
          g.mode = GoalMode::Dispatched;
          g.dispatched_at = now;
          if (Goal* cg = find(g.committed_to)) cg->mode = GoalMode::Selected;
          changed = true;
        }
        break;
      case GoalMode::Dispatched:
        changed |= step_dispatched(g, now);
        break;
      case GoalMode::Evaluated:
        if (g.sub == SubType::RunEndless) changed |= step_endless_evaluated(g, kids, now);
        break;
      default:
        break;
    }
  }
  return changed;
}

bool GoalTree::step_selected(Goal& g, const std::vector<int>& kids, double now) {
  if ((g.sub == SubType::Retry || g.sub == SubType::Timeout) && kids.size() > 1) {
    finish(g.id, GoalOutcome::Failed, "TOO-MANY-SUBGOALS", now);
    return true;
  }
  if ((g.sub == SubType::Retry && !has_num(g, "max-tries")) || (g.sub == SubType::Timeout && !has_num(g, "timeout"))) {
    finish(g.id, GoalOutcome::Failed, "INVALID-PARAMETERS", now);
    return true;
  }
  if (!kids.empty()) {
    g.mode = GoalMode::Expanded;  // expanded = has children; commit_next decides what they mean
    return true;
  }
  if (g.sub != SubType::RunEndless) {
    finish(g.id, GoalOutcome::Failed, "NO-SUBGOALS", now);
    return true;
  }
  return false;
}

bool GoalTree::step_dispatched(Goal& g, double now) {
  Goal* cg = find(g.committed_to);
  if (!cg) {
    g.mode = GoalMode::Expanded;
    return true;
  }
  if (g.sub == SubType::Timeout && cg->mode < GoalMode::Finished && now - g.dispatched_at > param_num(g, "timeout", 0)) {
    finish(cg->id, GoalOutcome::Failed, "TIMEOUT", now);
    return true;
  }
  if (cg->mode == GoalMode::Retracted && cg->acquired.empty()) {
    react_to_child(g, *cg, now);
    return true;
  }
  return false;
}

// RUN-ENDLESS, evaluated: its children go once released, then it is formulated again after
// `frequency` seconds (or retracted on the `retract-on` outcome).
bool GoalTree::step_endless_evaluated(Goal& g, const std::vector<int>& kids, double now) {
  if (!kids.empty()) {
    bool releasing = false;
    for (int c : kids) releasing |= !goals_.at(c).acquired.empty() || goals_.at(c).mode != GoalMode::Retracted;
    if (releasing) return false;
    for (int c : kids) erase_subtree(c);
    return true;
  }
  auto ro = g.params.find("retract-on");
  if (ro != g.params.end() && ro->second == to_string(g.outcome)) {
    g.mode = GoalMode::Retracted;
    return true;
  }
  if (now - g.last_formulated >= param_num(g, "frequency", 1.0) - 1e-9) {
    g.mode = GoalMode::Formulated;
    g.outcome = GoalOutcome::Unknown;
    g.error.clear();
    g.committed_to = 0;
    g.last_formulated = now;
    return true;
  }
  return false;
}

}  // namespace rcll::agent
