// Executors of the refbox actions (prepare and reset messages) and of the machines' own work
// (exogenous: the machine does it, the refbox reports it).
#include <rcll/prepare_machine_t.hpp>
#include <rcll/reset_machine_t.hpp>

#include <algorithm>

#include "agent/action_registry.h"
#include "agent/exec_state.h"
#include "agent/executive.h"
#include "agent/executive_detail.h"
#include "agent/executors.h"
#include "agent/goal_classes.h"

namespace rcll::agent::exec {

using namespace detail;
using MS = domain::MachineState;

namespace {

/// PENDING: the machine must not be broken and the domain must allow the prepare (a DS waits
/// for the delivery window without a timeout). True once the action RUNs.
bool start_prepare(ActionCtx& c) {
  if (c.a.state != ActionState::Pending) return true;
  if (c.ms() == MS::Broken) {
    c.finish(false, "MACHINE-BROKEN");
    return false;
  }
  const std::vector<std::string> unmet = c.not_executable();
  if (!unmet.empty()) {
    if (unmet.size() == 1 && unmet[0].rfind("delivery window", 0) == 0) {
      c.set_state(ActionState::Pending);  // waiting for the window (< 60 s, see DELIVER) is fine
      return false;
    }
    std::string why;
    for (const auto& x : unmet) why += " " + x;
    c.pending_timeout(kActionTimeout, "NOT-EXECUTABLE" + why);
    return false;
  }
  c.set_state(ActionState::Running);
  c.a.last_send = -1;
  return true;
}

/// What a prepare instruction carries besides the machine: per machine type, the plan's
/// parameters the refbox needs (BS side and base colour, CS operation, RS ring colour, DS order).
void fill_instruction(const ActionCtx& c, prepare_machine_t& p) {
  switch (domain::machine_type(c.m())) {
    case domain::MachineType::BS:
      p.bs_side = c.p("side") == "OUTPUT" ? prepare_machine_t::SIDE_OUTPUT : prepare_machine_t::SIDE_INPUT;
      p.bs_color = static_cast<int8_t>(c.pi("color"));
      break;
    case domain::MachineType::CS:
      p.cs_operation = c.p("op") == "MOUNT_CAP" ? prepare_machine_t::CS_MOUNT_CAP : prepare_machine_t::CS_RETRIEVE_CAP;
      break;
    case domain::MachineType::RS: p.rs_ring_color = static_cast<int8_t>(c.pi("color")); break;
    case domain::MachineType::DS: p.ds_order_id = c.pi("order"); break;
    default: break;
  }
}

}  // namespace

/// Sends PREPARE_MACHINE until the machine shows it is prepared.
void prepare(ActionCtx& c) {
  if (!start_prepare(c)) return;
  const auto ms = c.ms();
  Action& a = c.a;
  if (ms == MS::Prepared || ms == MS::Processing || ms == MS::Processed || ms == MS::ReadyAtOutput) {
    c.finish(true);
    return;
  }
  if (ms == MS::Broken) {
    c.finish(false, "MACHINE-BROKEN");
    return;
  }
  if (c.now - a.state_since > kRefboxAbort) {
    c.finish(false, "PREPARE-TIMEOUT");
    return;
  }
  // Resend only when two MACHINE_INFO since the last send still say IDLE: a prepare that
  // reaches a READY-AT-OUTPUT machine breaks it.
  const int64_t infos = c.st().machine_infos;
  if (ms == MS::Idle &&
      (a.last_send < 0 || (c.now - a.last_send >= kPrepareResend - 1e-9 && infos - a.infos_at_send >= 2))) {
    prepare_machine_t p{};
    p.team = static_cast<int8_t>(c.cfg().team);
    p.machine = c.m();
    fill_instruction(c, p);
    c.out.prepares.push_back(p);
    a.last_send = c.now;
    a.infos_at_send = infos;
  }
}

namespace {

/// The refbox's delivery count of the action's order (0 unknown).
int delivered_now(ActionCtx& c) {
  const auto& orders = c.st().refbox.orders;
  auto it = orders.find(c.pi("order"));
  return it == orders.end() ? 0 : c.ctx().delivered(it->second);
}

/// Common to the machines' own work: the broken and stuck machine, and PENDING until the domain
/// says the operator applies. True if the action is RUNNING and not finished here.
bool process_running(ActionCtx& c) {
  Action& a = c.a;
  if (a.state == ActionState::Pending && a.last_send < 0) {
    a.last_send = c.now;
    a.baseline = delivered_now(c);
  }
  const auto ms = c.ms();
  if (ms == MS::Broken) {
    c.finish(false, "MACHINE-BROKEN");
    return false;
  }
  // a process takes at most ~25 s (cap or ring + conveyor legs): a machine that has shown the
  // same PREPARED/PROCESSING state for 45 s is stuck; failing here gets it reset (evaluate)
  // instead of waiting for the refbox to break it at 90 s
  if (const MachineView* mv = c.st().refbox.machine(c.m());
      mv && (ms == MS::Prepared || ms == MS::Processing) && c.now - std::max(mv->state_since, a.start) > kStuckAfter) {
    c.finish(false, std::string("MACHINE-STUCK ") + domain::to_string(*ms));
    return false;
  }
  // the machine's process is under way once the domain says the operator applies
  if (!c.ready(kExogenousTimeout)) return false;
  if (a.state == ActionState::Pending) c.set_state(ActionState::Running);
  return true;
}

void process_done(ActionCtx& c, bool done) {
  if (done) c.finish(true);
  else if (c.now - c.a.start > kExogenousTimeout) c.finish(false, "TIMEOUT");
}

}  // namespace

void reset_mps(ActionCtx& c) {
  if (c.ms() != MS::Broken) {
    if (!c.ready()) return;
    c.send_reset();
  }
  // sent: SENSED-EFFECTS-WAIT for mps-state BROKEN (resent every second, resend_reset)
  c.finish(true);
}

void resend_reset(ActionCtx& c) {
  if (c.now - c.a.last_send >= kResetResend - 1e-9) c.send_reset();
}

void machine_process(ActionCtx& c) {
  if (process_running(c)) process_done(c, c.ms() == MS::ReadyAtOutput);
}

void fulfill_order(ActionCtx& c) {
  if (!process_running(c)) return;
  const auto ms = c.ms();
  Action& a = c.a;
  bool done = delivered_now(c) > a.baseline;
  if (ms == MS::Processing) a.seen_busy = true;
  if (ms == MS::Processed || ms == MS::WaitIdle || (a.seen_busy && ms == MS::Idle)) done = true;
  process_done(c, done);
}

}  // namespace rcll::agent::exec
