#pragma once
// rcll-gateway, bus node 8: to the outside world what the 2019 refbox is (refbox-protocol-2019.md).
// It mirrors the refbox's publications onto the TCP stream and the UDP peers as 2019 protobuf
// frames, and turns what outside software sends into refbox inputs on the bus:
//   TCP  -> REFEREE (referee_command_t)          SetTeamName, SetGamePhase, SetGameState, ...
//   peer -> <TEAM>/BEACON, <TEAM>/MACHINE_REPORT  (public or team peer)
//   team peer -> <TEAM>/PREPARE_MACHINE, <TEAM>/RESET_MACHINE
// Every received message goes to the game log (REPORT section "gateway"); every refused one is
// counted (section "gateway_stats", the last entry holds the totals) and logged rate-limited.
// Sockets are polled without blocking inside step(), so the gateway never stalls the lockstep.
#include <memory>

#include "bus/node.h"
#include "domain/scenario.h"
#include "gateway/config.h"
#include "gateway/sockets.h"

namespace rcll::gateway {

/// Checks the scenario's `gateway:` section (throws domain::InputError); no-op without one.
void validate_config(const domain::Scenario& scenario);
/// The node; `sockets` already open (bind: host-loopback, opened by rcll-bench) or, if all -1,
/// opened by the node in the current network namespace.
std::unique_ptr<bus::Node> make_node(const domain::Scenario& scenario, Sockets sockets = {});

}  // namespace rcll::gateway
