#pragma once
// What an action's executor (action_registry.h) sees of one step: the action, its goal and
// plan, the executive's state and services, the step's time and outputs. The executive makes
// one per step of an action (Executive::execute) and owns the lifecycle around the executor:
// the sensed-effects wait, the records, the timeouts' bookkeeping, the plan loop.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agent/action.h"
#include "agent/exec_io.h"
#include "domain/machine_state.h"

namespace rcll::agent {

class Executive;
class LockService;
struct ExecConfig;
struct ExecState;
struct Ctx;

struct ActionCtx {
  Executive& ex;
  Goal& g;
  std::vector<Action>& plan;
  Action& a;
  double now;
  Outputs& out;

  ExecState& st() const;
  const ExecConfig& cfg() const;
  LockService& locks() const;
  Ctx ctx() const;  // the world model now
  std::string p(const char* key) const;  // the action's parameter, "" absent
  int pi(const char* key) const;         // as a number (0 absent)
  std::string m() const { return p("m"); }
  std::optional<domain::MachineState> ms() const;  // the refbox state of m

  void set_state(ActionState s);
  /// EXECUTION-SUCCEEDED (its effects applied) or FAILED with `err`.
  void finish(bool ok, const std::string& err = "");
  /// Fails with `why` once the action has been in its state longer than `limit` seconds.
  void pending_timeout(double limit, const std::string& why);
  /// The domain's (and the executive's) unmet conditions now; empty if it may run.
  std::vector<std::string> not_executable() const;
  bool executable(std::string* why) const;
  /// PENDING with unmet preconditions: waits (failing after `limit` s). True if the action may go on.
  bool ready(double limit = 30);
  int send_skill(int8_t skill);  // returns the command id
  void send_reset();
};

}  // namespace rcll::agent
