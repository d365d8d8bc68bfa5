#pragma once
// Adapters from the executive's small interfaces to agent/coord: the majority mutexes of
// coord::MutexManager behind LockService.
#include <memory>

#include "agent/exec_config.h"
#include "agent/locks.h"

namespace rcll::agent {

/// LockService over coord::MutexManager (created at the first step, so that an agent started
/// mid-game joins as `rejoining` and grants no votes until old promises have expired).
std::unique_ptr<LockService> make_coord_locks(const ExecConfig& cfg);

}  // namespace rcll::agent
