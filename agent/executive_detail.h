#pragma once
// Internal to the executive's translation units (executive.cpp, world_rules.cpp): the
// monitoring numbers and small helpers they share. Not part of the agent's interface.
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "agent/executive.h"
#include "agent/plan_library.h"

namespace rcll::agent::detail {

// Monitoring numbers (cx-agent-2019.md section 7).
constexpr double kActionTimeout = 30;       // PENDING / SENSED-EFFECTS-WAIT
constexpr double kBusyPutTimeout = 120;     // wp-put waiting at a busy machine
constexpr double kExogenousTimeout = 90;    // machine processing (the refbox breaks a machine after 90 s)
constexpr double kStuckAfter = 45;          // a machine PREPARED/PROCESSING this long on our piece is stuck (~2x the longest process)
constexpr double kSkillStartTimeout = 5;
constexpr double kSkillRunTimeout = 180;    // safety net, the CX has none
constexpr double kLockRetry = 2;
constexpr double kPrepareResend = 3;        // see report: never resend before a fresh MACHINE_INFO
constexpr double kResetResend = 1;
constexpr double kRefboxAbort = 30;
constexpr double kUnlockDistance = 0.5;
constexpr int kMaxRetriesPick = 2;
// a go-wait to the waiting point of a side the plan locks next is tried again this often before
// the robot waits for the lock where it stopped (there it may stand on the holder's way in)
constexpr int kMaxRetriesGoWaitBeforeLock = 3;
constexpr double kLockMaxAge = 30;

inline std::string P(const Params& p, const char* k) {
  auto it = p.find(k);
  return it == p.end() ? "" : it->second;
}
inline int Pi(const Params& p, const char* k) { return std::atoi(P(p, k).c_str()); }

inline bool is_skill(const Action& a) {
  const ActionType* t = find_action_type(a.name);
  return t && t->kind == ActionKind::Skill;
}

/// True if a skill action of any plan other than `except` is WAITING or RUNNING (one skill at a time).
inline bool skill_running(const std::map<int, std::vector<Action>>& plans, const Action* except = nullptr) {
  for (const auto& [gid, pl] : plans)
    for (const auto& x : pl)
      if (&x != except && is_skill(x) && (x.state == ActionState::Waiting || x.state == ActionState::Running)) return true;
  return false;
}

}  // namespace rcll::agent::detail
