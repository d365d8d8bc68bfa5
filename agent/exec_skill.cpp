// Executors of the skill actions: the robot's own work on the sim (skill_command_t out,
// skill_status_t back), with the per-action variations of the 2019 agent.
#include <rcll/skill_command_t.hpp>
#include <rcll/skill_status_t.hpp>

#include "agent/action_registry.h"
#include "agent/exec_state.h"
#include "agent/executive.h"
#include "agent/executive_detail.h"
#include "agent/executors.h"

namespace rcll::agent::exec {

using namespace detail;

namespace {

/// PENDING: one skill at a time, the domain's preconditions (waiting up to `limit` s); then
/// the command goes out and the action WAITs for its status.
void start(ActionCtx& c, double limit) {
  if (skill_running(c.st().plans, &c.a)) {
    c.pending_timeout(kActionTimeout, "NOT-EXECUTABLE another skill runs");
    return;
  }
  if (!c.ready(limit)) return;
  c.a.skill_id = c.send_skill(find_action_type(c.a.name)->skill);
  c.set_state(ActionState::Waiting);
}

enum class OnFailure { Fail, Retry, Accept, RetryThenAccept };

/// WAITING / RUNNING: follows the skill's status (of this command only).
void follow(ActionCtx& c, OnFailure on_failure) {
  const ExecState& st = c.st();
  Action& a = c.a;
  const bool mine = st.skill.id == a.skill_id;
  if (mine && st.skill.status == skill_status_t::SUCCEEDED) {
    c.finish(true);
  } else if (mine && st.skill.status == skill_status_t::FAILED) {
    // RetryThenAccept: only a passing failure (not a 90 s move blocked by other robots, which
    // trying again would repeat)
    const bool passing = st.skill.error == skill_status_t::ERR_UNREACHABLE || st.skill.error == skill_status_t::ERR_MOVE_FAILED;
    const bool retry = on_failure == OnFailure::Retry ? a.retries < kMaxRetriesPick  // MAX-RETRIES-PICK
                       : on_failure == OnFailure::RetryThenAccept && passing && a.retries < kMaxRetriesGoWaitBeforeLock;
    if (retry) {
      ++a.retries;  // back to PENDING
      c.set_state(ActionState::Pending);
    } else if (on_failure == OnFailure::Accept || on_failure == OnFailure::RetryThenAccept) {
      a.error = "SKILL-FAILED " + st.skill.reason;
      c.finish(true);
    } else {
      a.skill_error = st.skill.error;
      c.finish(false, "SKILL-FAILED " + st.skill.reason);
    }
  } else if (mine && st.skill.status == skill_status_t::RUNNING) {
    if (a.state == ActionState::Waiting) c.set_state(ActionState::Running);
    else if (c.now - a.state_since > kSkillRunTimeout) {
      c.send_skill(skill_command_t::STOP);
      c.finish(false, "SKILL-TIMEOUT");
    }
  } else if (a.state == ActionState::Waiting && c.now - a.state_since > kSkillStartTimeout) {
    c.finish(false, "SKILL-NOT-STARTED");
  }
}

void run(ActionCtx& c, double limit, OnFailure on_failure) {
  if (c.a.state == ActionState::Pending) start(c, limit);
  else follow(c, on_failure);
}

}  // namespace

void skill(ActionCtx& c) { run(c, kActionTimeout, OnFailure::Fail); }

void wp_get(ActionCtx& c) { run(c, kActionTimeout, OnFailure::Retry); }

void wp_put(ActionCtx& c) {
  // a busy machine (incl. a product waiting at its output) may take its time
  run(c, c.ms() != domain::MachineState::Idle ? kBusyPutTimeout : kActionTimeout, OnFailure::Fail);
}

void go_wait(ActionCtx& c) {
  if (c.a.state == ActionState::Pending && !c.st().geometry.place(c.p("point"))) {
    c.finish(true);  // nowhere known to wait: nothing to do
    return;
  }
  // waiting points are a courtesy: go on, but not before a location lock, where a robot that
  // stopped short of its waiting point may wait for the lock on the holder's way to the side
  bool lock_next = false;
  for (std::size_t k = 0; k + 1 < c.plan.size(); ++k)
    if (&c.plan[k] == &c.a) lock_next = c.plan[k + 1].name == "location-lock";
  run(c, kActionTimeout, lock_next ? OnFailure::RetryThenAccept : OnFailure::Accept);
}

void explore_zone(ActionCtx& c) {
  if (c.a.state == ActionState::Pending && c.ex.all_own_machines_explored()) {
    c.finish(true);  // nothing left to find
    return;
  }
  skill(c);
}

}  // namespace rcll::agent::exec
