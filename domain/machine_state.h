#pragma once
// The states of an MPS as the refbox reports them in MachineInfo (rcll-rules-2019.md section 3;
// refbox-protocol-2019.md: the `state` string of Machine). The refbox keeps its own copy of the
// state machine; this is the vocabulary the other components parse the wire strings into.
#include <cstdint>
#include <optional>
#include <string>

namespace rcll::domain {

enum class MachineState : int8_t { Idle, Prepared, Processing, Processed, ReadyAtOutput, WaitIdle, Broken, Down };

const char* to_string(MachineState s);  // "IDLE", "READY-AT-OUTPUT", ... (the wire strings)
/// The state of a wire string; nullopt for anything else (including "").
std::optional<MachineState> machine_state_from_string(const std::string& s);

}  // namespace rcll::domain
