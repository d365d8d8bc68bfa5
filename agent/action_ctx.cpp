#include "agent/action_ctx.h"

#include <cstdlib>

#include "agent/exec_state.h"
#include "agent/executive.h"
#include "agent/executive_detail.h"
#include "agent/goal_classes.h"

namespace rcll::agent {

ExecState& ActionCtx::st() const { return ex.st_; }
const ExecConfig& ActionCtx::cfg() const { return ex.cfg_; }
LockService& ActionCtx::locks() const { return *ex.locks_; }
Ctx ActionCtx::ctx() const { return ex.ctx(now); }
std::string ActionCtx::p(const char* key) const { return detail::P(a.params, key); }
int ActionCtx::pi(const char* key) const { return detail::Pi(a.params, key); }
std::optional<domain::MachineState> ActionCtx::ms() const { return ex.st_.refbox.state_of(m()); }

void ActionCtx::set_state(ActionState s) { ex.set_state(a, s, now); }
void ActionCtx::finish(bool ok, const std::string& err) { ex.finish_action(g, a, ok, err, now, out); }

void ActionCtx::pending_timeout(double limit, const std::string& why) {
  if (now - a.state_since > limit) finish(false, why);
}

std::vector<std::string> ActionCtx::not_executable() const { return ex.not_executable(g.id, a, now); }
bool ActionCtx::executable(std::string* why) const { return ex.executable(g, a, now, why); }

bool ActionCtx::ready(double limit) {
  std::string why;
  if (a.state == ActionState::Pending && !executable(&why)) {
    pending_timeout(limit, "NOT-EXECUTABLE " + why);
    return false;
  }
  return true;
}

int ActionCtx::send_skill(int8_t skill) { return ex.send_skill(skill, a, out); }
void ActionCtx::send_reset() { ex.send_reset(a, now, out); }

}  // namespace rcll::agent
