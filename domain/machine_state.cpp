#include "domain/machine_state.h"

namespace rcll::domain {

namespace {
constexpr MachineState kAll[] = {MachineState::Idle,      MachineState::Prepared,      MachineState::Processing,
                                 MachineState::Processed, MachineState::ReadyAtOutput, MachineState::WaitIdle,
                                 MachineState::Broken,    MachineState::Down};
}  // namespace

const char* to_string(MachineState s) {
  switch (s) {
    case MachineState::Idle: return "IDLE";
    case MachineState::Prepared: return "PREPARED";
    case MachineState::Processing: return "PROCESSING";
    case MachineState::Processed: return "PROCESSED";
    case MachineState::ReadyAtOutput: return "READY-AT-OUTPUT";
    case MachineState::WaitIdle: return "WAIT-IDLE";
    case MachineState::Broken: return "BROKEN";
    case MachineState::Down: return "DOWN";
  }
  return "?";
}

std::optional<MachineState> machine_state_from_string(const std::string& s) {
  for (MachineState m : kAll)
    if (s == to_string(m)) return m;
  return std::nullopt;
}

}  // namespace rcll::domain
