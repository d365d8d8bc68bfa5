// Executors of the lock actions: the team's mutexes (plan locks and location locks).
#include "agent/action_registry.h"
#include "agent/exec_state.h"
#include "agent/executive.h"
#include "agent/executive_detail.h"
#include "agent/executors.h"
#include "agent/lock_names.h"
#include "domain/geometry2d.h"

namespace rcll::agent::exec {

using namespace detail;

namespace {

/// BS side switching: while waiting for one BS side, a plan that dispenses there takes the
/// other side if it is free (the plan's later actions and waiting points follow).
void switch_bs_side(ActionCtx& c, const LockName& lock) {
  const std::string m = c.m();
  if (!domain::is_machine_name(m) || domain::machine_type(m) != domain::MachineType::BS) return;
  bool has_dispense = false;
  for (const auto& x : c.plan) has_dispense |= x.name == "bs-dispense";
  const std::string side = c.p("side");
  const std::string other = side == "INPUT" ? "OUTPUT" : "INPUT";
  if (!has_dispense || c.ex.lock_taken(LockName::location(m, other).name) || !c.st().geometry.side_pose(m, other)) return;
  c.locks().release(lock.name, c.now);
  const std::string from = m + "-" + side, to = m + "-" + other;
  for (auto& x : c.plan) {
    if (x.state != ActionState::Formulated && &x != &c.a) continue;
    for (auto& [k, v] : x.params) {
      if (k == "side" && P(x.params, "m") == m && v == side) v = other;
      if (v == "WAIT-" + from) v = "WAIT-" + to;
    }
  }
  c.g.params["bs-side"] = other;
  c.a.last_send = -1;
}

/// Asks for `lock` (again every 2 s, or while the answer is pending) until it is ours.
void acquire(ActionCtx& c, const LockName& lock, bool bs_switch) {
  if (!c.ready()) return;
  Action& a = c.a;
  LockService& locks = c.locks();
  const std::string& name = lock.name;
  c.st().deferred_unlocks.erase(name);  // still ours: a pending deferred release must not free the new hold
  if (a.state == ActionState::Pending) c.set_state(ActionState::Running);
  if (!(a.last_send < 0 || c.now - a.last_send >= kLockRetry - 1e-9 || locks.state(name) == LockState::Pending ||
        locks.state(name) == LockState::Acquired))
    return;
  if (locks.state(name) == LockState::Rejected) locks.release(name, c.now);
  const LockState s = locks.request(name, c.now);
  if (s != LockState::Pending) a.last_send = c.now;
  // the goal's from the request on: a goal that fails while the request is pending (its machine
  // broke, the robot went out of order) withdraws it; a grant arriving after the goal ended was
  // held and renewed by nobody's plan, keeping the team off that side for the rest of the game
  c.st().goal_locks[c.g.id].emplace(name, lock);
  if (s == LockState::Acquired) {
    c.finish(true);
    return;
  }
  if (s == LockState::Rejected && bs_switch) switch_bs_side(c, lock);
}

}  // namespace

void lock(ActionCtx& c) { acquire(c, LockName::plain(c.p("name")), false); }

void location_lock(ActionCtx& c) { acquire(c, LockName::location(c.m(), c.p("side")), true); }

void unlock(ActionCtx& c) {
  if (!c.ready()) return;
  const std::string name = c.p("name");
  c.locks().release(name, c.now);
  c.st().goal_locks[c.g.id].erase(name);
  c.finish(true);
}

void location_unlock(ActionCtx& c) {
  if (!c.ready()) return;
  ExecState& st = c.st();
  const std::string m = c.m();
  const std::string name = LockName::location(m, c.p("side")).name;
  auto sp = st.geometry.side_pose(m, c.p("side"));
  if (sp && st.pose_known && domain::geom::distance(*sp, st.pose) <= kUnlockDistance) st.deferred_unlocks[name] = *sp;
  else c.locks().release(name, c.now);
  st.goal_locks[c.g.id].erase(name);
  c.finish(true);
}

}  // namespace rcll::agent::exec
