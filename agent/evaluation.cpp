// Evaluation of finished goals (class rules, world-model re-evaluation after failures, the
// release of their locks), the REPORT records, and the release of retracted goals' resources.
// Members of Executive (executive.h).
#include <nlohmann/json.hpp>
#include <rcll/skill_status_t.hpp>

#include "agent/executive.h"
#include "agent/executive_detail.h"
#include "agent/goal_classes.h"
#include "agent/lock_names.h"
#include "domain/geometry2d.h"
#include "domain/report_records.h"

namespace rcll::agent {

using namespace detail;
using MS = domain::MachineState;

namespace {

/// One REPORT record of a goal or an action (section "goals" / "actions", domain/report_records.h).
template <class R>
report_event_t record(const char* section, R rec, const Params& params, double now) {
  rec.params = domain::RecordParams(params.begin(), params.end());
  rec.end = now;
  report_event_t r;
  r.section = section;
  r.t = now;
  r.json = domain::dump_report(domain::to_json(rec));
  return r;
}

}  // namespace

void Executive::record_goal(const Goal& g, double now, Outputs& out) {
  domain::GoalRecord r;
  r.robot = team_prefix() + "-R" + std::to_string(cfg_.robot);
  r.cls = g.cls;
  r.start = g.dispatched_at >= 0 ? g.dispatched_at : g.formulated_at;
  r.outcome = g.outcome;
  r.reason = g.error;
  out.reports.push_back(record("goals", std::move(r), g.params, now));
}

void Executive::record_action(const Action& a, double now, Outputs& out) {
  if ((a.name == "send-beacon" || a.name == "expire-locks") && !cfg_.report_bookkeeping) return;
  domain::ActionRecord r;
  r.robot = team_prefix() + "-R" + std::to_string(cfg_.robot);
  r.name = a.name;
  r.start = a.start >= 0 ? a.start : now;
  r.outcome = a.state == ActionState::Final ? domain::ActionOutcome::Final : domain::ActionOutcome::Failed;
  r.reason = a.error;
  out.reports.push_back(record("actions", std::move(r), a.params, now));
}

void Executive::evaluate(double now, Outputs& out) {
  for (auto& [id, g] : st_.goals.goals()) {
    if (g.mode != GoalMode::Finished) continue;
    if (g.sub == SubType::Simple) evaluate_simple(g, now, out);
    g.mode = GoalMode::Evaluated;
    if (g.parent == 0 && g.type == GoalType::Achieve) g.mode = GoalMode::Retracted;
  }
}

void Executive::evaluate_simple(Goal& g, double now, Outputs& out) {
  const int id = g.id;
  auto pit = st_.plans.find(id);
  // abort a running skill of a goal finished from outside (e.g. its parent finished)
  if (pit != st_.plans.end())
    for (auto& a : pit->second)
      if (is_skill(a) && (a.state == ActionState::Waiting || a.state == ActionState::Running)) {
        Action stop = a;
        send_skill(skill_command_t::STOP, stop, out);
        a.state = ActionState::Failed;
        a.error = "ABORTED";
        a.end = now;
        record_action(a, now, out);
      }
  const Action* failed = nullptr;
  if (pit != st_.plans.end())
    for (const auto& a : pit->second)
      if (a.state == ActionState::Failed) failed = &a;
  evaluate_class(g, now);
  if (failed) reevaluate_failure(*failed);
  if (g.outcome == GoalOutcome::Failed || g.outcome == GoalOutcome::Rejected) release_goal_locks(id, now);
  st_.goal_locks.erase(id);
  const GoalClass* gc = find_goal_class(g.cls);
  const bool book = gc && gc->bookkeeping && !cfg_.report_bookkeeping;
  if (!book && (g.started || g.meta.count("res-requested"))) record_goal(g, now, out);
}

// The goal classes' own evaluation rules (cx-agent-2019.md section 5).
void Executive::evaluate_class(Goal& g, double now) {
  const std::string m = P(g.params, "m").empty() ? P(g.params, "mps") : P(g.params, "m");
  if ((g.cls == "PRODUCE-C0" || g.cls == "MOUNT-FIRST-RING") && g.started && st_.wm.has({Pred::WpUsable, {P(g.params, "wp")}})) {
    if (!st_.wm.find(Pred::WpOrder, 0, P(g.params, "wp")))
      st_.wm.assert_fact({Pred::WpOrder, {P(g.params, "wp"), Val::number(P(g.params, "order"))}});
  }
  if (g.cls == "RESET-MPS") st_.wm.retract({Pred::ResetMps, {m}});
  if (g.cls == "PROCESS-MPS" && g.outcome != GoalOutcome::Rejected) {
    for (const auto& a : st_.wm.query(Pred::MpsHandling))
      if (a.is(0, m) && a.is(1, P(g.params, "op")) && a.is(3, P(g.params, "wp"))) st_.wm.retract(a);
    if (g.outcome == GoalOutcome::Completed && P(g.params, "op") == "RING") {
      // keep-mps-side-free: the wp needs its next ring from this same RS
      Ctx c = ctx(now);
      auto w = c.wp(P(g.params, "wp"));
      if (w && w->order) {
        auto it = st_.refbox.orders.find(w->order);
        const std::size_t k = w->rings.size();
        if (it != st_.refbox.orders.end() && k < static_cast<std::size_t>(it->second.nrings) &&
            c.rs_for_ring(it->second.ring_colors[k]) == m)
          st_.wm.assert_fact({Pred::KeepFree, {m}});
      }
    }
  }
  if ((g.cls == "MOUNT-NEXT-RING" || g.cls == "PRODUCE-CX") && g.outcome == GoalOutcome::Completed) {
    const std::string prev = g.cls == "PRODUCE-CX" ? P(g.params, "rs") : P(g.params, "prev-rs");
    if (!prev.empty()) st_.wm.retract({Pred::KeepFree, {prev}});
  }
  if (g.cls == "EXPLORATION") st_.exploration_done = true;
  if (g.cls == "ENTER-FIELD" && g.outcome == GoalOutcome::Failed) {
    st_.entered_field = true;  // a failed enter-field counts as done
    g.outcome = GoalOutcome::Completed;
  }
}

// World-model re-evaluation after a failed action.
void Executive::reevaluate_failure(const Action& failed) {
  const std::string fm = P(failed.params, "m");
  // The refbox says the machine's output was emptied (a piece taken goes READY-AT-OUTPUT ->
  // WAIT-IDLE -> IDLE): a get that waited there for a piece we still believe in failed because
  // the piece is gone (it fell, or is in a gripper that did not detect it).
  auto output_gone = [&](const std::string& m) {
    const auto s = st_.refbox.state_of(m);
    return s && (*s == MS::Idle || *s == MS::WaitIdle);
  };
  if ((failed.name == "wp-put" || failed.name == "wp-put-slide-cc") && !st_.skill.holding)
    forget_workpiece(st_.wm, P(failed.params, "wp"));
  else if (failed.name == "wp-get" && failed.error.rfind("SKILL-FAILED", 0) == 0)
    st_.wm.assert_fact({Pred::ResetMps, {fm}});
  else if (failed.name == "wp-get" && output_gone(fm))
    forget_workpiece(st_.wm, P(failed.params, "wp"));  // not there: the output is free again
  else if (failed.name == "wp-get-shelf" &&
           (cfg_.refill_shelves || failed.skill_error == skill_status_t::ERR_SHELF_EMPTY))
    st_.wm.assert_fact({Pred::SpotFree, {fm, Val::spot(Val::number(P(failed.params, "slot")).v)}});  // try another spot
  else if (find_action_type(failed.name) && find_action_type(failed.name)->kind == ActionKind::Exogenous &&
           st_.refbox.state_of(fm) != MS::Broken && failed.name != "fulfill-order")
    st_.wm.assert_fact({Pred::ResetMps, {fm}});
}

// The plan-level locks of a failed goal.
void Executive::release_goal_locks(int id, double now) {
  for (const auto& [name, lock] : st_.goal_locks[id]) {
    // a robot out of order blocks the side it stands at: the side stays locked until it
    // is back and 0.5 m away (an active robot is released at once: the sim makes idle
    // robots yield, and holding the lock would keep peers out instead)
    if (!st_.skill.active && lock.is_location()) {
      auto sp = st_.geometry.side_pose(lock.machine, lock.side);
      if (sp && st_.pose_known && domain::geom::distance(*sp, st_.pose) <= kUnlockDistance) {
        st_.deferred_unlocks[name] = *sp;
        continue;
      }
    }
    locks_->release(name, now);
  }
}

void Executive::release_retracted(double now) {
  for (auto& [id, g] : st_.goals.goals()) {
    if (g.mode != GoalMode::Retracted) continue;
    for (const auto& r : g.acquired) locks_->release(resource_lock(r), now);
    if (!g.acquired.empty() || g.meta.count("res-requested")) {
      for (const auto& r : g.required) locks_->release(resource_lock(r), now);
      g.meta.erase("res-requested");
    }
    g.acquired.clear();
  }
  for (auto it = st_.plans.begin(); it != st_.plans.end();) {
    const Goal* g = st_.goals.find(it->first);
    if (!g || g->mode == GoalMode::Retracted) {
      st_.goal_atoms.erase(it->first);
      it = st_.plans.erase(it);
    } else {
      it = std::next(it);
    }
  }
}

void Executive::process_deferred_unlocks(double now) {
  for (auto it = st_.deferred_unlocks.begin(); it != st_.deferred_unlocks.end();) {
    if (!st_.pose_known || domain::geom::distance(it->second, st_.pose) > kUnlockDistance) {
      locks_->release(it->first, now);
      it = st_.deferred_unlocks.erase(it);
    } else {
      ++it;
    }
  }
}


}  // namespace rcll::agent
