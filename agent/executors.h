#pragma once
// The executors of the action registry (action_registry.h), one per kind of action; each
// advances its action by one step. Internal to the agent.
#include "agent/action_ctx.h"

namespace rcll::agent::exec {

// skills (exec_skill.cpp)
void skill(ActionCtx& c);        // send the action's skill once executable, follow its status
void wp_get(ActionCtx& c);       // a failed get is re-tried twice (MAX-RETRIES-PICK)
void wp_put(ActionCtx& c);       // waits up to 120 s at a busy machine
void go_wait(ActionCtx& c);      // nowhere known to wait or a failed drive: done anyway
void explore_zone(ActionCtx& c); // nothing left to find: done at once
// locks (exec_lock.cpp)
void lock(ActionCtx& c);
void location_lock(ActionCtx& c);  // at the BS: takes the other side if it is free
void unlock(ActionCtx& c);
void location_unlock(ActionCtx& c);  // deferred while the robot stands at the side
// refbox messages (exec_refbox.cpp)
void prepare(ActionCtx& c);  // the machine's type says what the instruction carries
void reset_mps(ActionCtx& c);
void resend_reset(ActionCtx& c);
// the machines' own work (exec_refbox.cpp)
void machine_process(ActionCtx& c);  // done once the machine is READY-AT-OUTPUT
void fulfill_order(ActionCtx& c);    // done once the delivery counts
// local (exec_local.cpp)
void wait(ActionCtx& c);
void send_beacon(ActionCtx& c);
void expire_locks(ActionCtx& c);
void local(ActionCtx& c);  // bookkeeping only: its effects are the domain's (and apply_effects')

}  // namespace rcll::agent::exec
