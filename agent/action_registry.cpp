#include "agent/action_registry.h"

#include <rcll/skill_command_t.hpp>

#include "agent/executors.h"
#include "agent/find_ptr.h"

namespace rcll::agent {

const std::map<std::string, ActionType>& action_types() {
  static const std::map<std::string, ActionType> reg = [] {
    std::map<std::string, ActionType> r;
    auto add = [&](const char* n, ActionKind k, int8_t skill, Executor step, const char* doc) {
      r[n] = ActionType{n, k, skill, doc, step, nullptr};
    };
    using S = skill_command_t;
    add("move", ActionKind::Skill, S::MOVE_TO_MACHINE, exec::skill, "drive in front of machine side (m, side)");
    add("go-wait", ActionKind::Skill, S::MOVE_TO_POINT, exec::go_wait, "drive to a waiting point (point)");
    add("wp-get", ActionKind::Skill, S::GET_FROM_CONVEYOR, exec::wp_get, "take wp from the conveyor at (m, side); retried twice");
    add("wp-get-shelf", ActionKind::Skill, S::GET_FROM_SHELF, exec::skill, "take the cap carrier cc from shelf slot of m");
    add("wp-put", ActionKind::Skill, S::PUT_ON_CONVEYOR, exec::wp_put, "put the held wp on the input conveyor of m");
    add("wp-put-slide-cc", ActionKind::Skill, S::PUT_ON_SLIDE, exec::skill, "put the held wp on the slide of RS m (+1 base)");
    add("wp-discard", ActionKind::Skill, S::DISCARD, exec::skill, "drop the held wp");
    add("enter-field", ActionKind::Skill, S::ENTER_FIELD, exec::skill, "leave the insertion area");
    add("explore-zone", ActionKind::Skill, S::EXPLORE, exec::explore_zone, "look around near the centre of zone (zone); machines in sight are recorded");
    add("lock", ActionKind::Lock, 0, exec::lock, "team mutex <name>; retried every 2 s");
    add("unlock", ActionKind::Lock, 0, exec::unlock, "release mutex <name>");
    add("location-lock", ActionKind::Lock, 0, exec::location_lock, "team mutex loc:<m>-<side>; retried every 2 s");
    add("location-unlock", ActionKind::Lock, 0, exec::location_unlock, "release loc:<m>-<side> once the robot is 0.5 m away");
    add("prepare-bs", ActionKind::Refbox, 0, exec::prepare, "PREPARE_MACHINE BS (side, base colour)");
    add("prepare-cs", ActionKind::Refbox, 0, exec::prepare, "PREPARE_MACHINE CS (RETRIEVE_CAP / MOUNT_CAP)");
    add("prepare-rs", ActionKind::Refbox, 0, exec::prepare, "PREPARE_MACHINE RS (ring colour)");
    add("prepare-ds", ActionKind::Refbox, 0, exec::prepare, "PREPARE_MACHINE DS (order id)");
    add("reset-mps", ActionKind::Refbox, 0, exec::reset_mps, "RESET_MACHINE m; waits (sensed) for BROKEN");
    add("bs-dispense", ActionKind::Exogenous, 0, exec::machine_process, "BS puts a base at side: READY-AT-OUTPUT");
    add("cs-retrieve-cap", ActionKind::Exogenous, 0, exec::machine_process, "CS takes the cap off cc: READY-AT-OUTPUT, cap buffered");
    add("cs-mount-cap", ActionKind::Exogenous, 0, exec::machine_process, "CS mounts the buffered cap: READY-AT-OUTPUT");
    add("rs-mount-ring", ActionKind::Exogenous, 0, exec::machine_process, "RS mounts ring ring-pos: READY-AT-OUTPUT, slide bases used");
    add("fulfill-order", ActionKind::Exogenous, 0, exec::fulfill_order, "DS delivers: our delivered count of the order grows");
    add("request-cs-mount-cap", ActionKind::Local, 0, exec::local, "asserts mps-handling MOUNT_CAP (PROCESS-MPS does it)");
    add("request-cs-retrieve-cap", ActionKind::Local, 0, exec::local, "asserts mps-handling RETRIEVE_CAP");
    add("request-rs-mount-ring", ActionKind::Local, 0, exec::local, "asserts mps-handling RING");
    add("send-beacon", ActionKind::Local, 0, exec::send_beacon, "publish the beacon");
    add("expire-locks", ActionKind::Local, 0, exec::expire_locks, "expire team locks older than 30 s");
    add("spawn-wp", ActionKind::Local, 0, exec::local, "assert wp-spawned-for(wp, robot)");
    add("refill-shelf", ActionKind::Local, 0, exec::local, "mark the shelf of m full again");
    add("wait", ActionKind::Local, 0, exec::wait, "wait duration seconds (default 5)");
    r["reset-mps"].while_sensed = exec::resend_reset;
    return r;
  }();
  return reg;
}

const ActionType* find_action_type(const std::string& name) {
  return find_ptr(action_types(), name);
}

}  // namespace rcll::agent
