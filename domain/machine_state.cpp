#include "domain/machine_state.h"

#include <iterator>

#include "domain/enum_names.h"

namespace rcll::domain {

namespace {
// Names by value (the wire strings), in the enum's order.
constexpr const char* kStates[] = {"IDLE",      "PREPARED", "PROCESSING", "PROCESSED", "READY-AT-OUTPUT",
                                   "WAIT-IDLE", "BROKEN",   "DOWN"};
static_assert(std::size(kStates) == static_cast<std::size_t>(MachineState::Down) + 1);
}  // namespace

const char* to_string(MachineState s) { return name_at(kStates, s); }

std::optional<MachineState> machine_state_from_string(const std::string& s) {
  return value_at<MachineState>(kStates, s);
}

}  // namespace rcll::domain
