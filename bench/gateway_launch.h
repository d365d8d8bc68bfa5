#pragma once
// rcll-bench's side of rcll-gateway (scenarios with `gateway:`): node list, pacing, the checks
// before the game starts (ports in use), and the host-loopback sockets opened in the host's
// network namespace and handed to the gateway process inside the game's namespace.
#include <string>
#include <vector>

#include "domain/scenario.h"
#include "gateway/sockets.h"

namespace rcll::bench {

struct GatewayPlan {
  bool enabled = false;
  bool host_loopback = false;
  bool realtime = false;         // gateway.realtime
  bool external_referee = false;
};

/// What the scenario asks for (throws domain::InputError on a bad `gateway:` section).
GatewayPlan gateway_plan(const domain::Scenario& s);
/// Before any process starts: the ports must be free where they will be bound (the host's
/// loopback for bind: host-loopback and in-process runs). Throws domain::InputError.
void gateway_preflight(const domain::Scenario& s, bool inproc);
/// Opens the gateway's sockets in the current (host) namespace; throws domain::InputError.
gateway::Sockets open_host_sockets(const domain::Scenario& s);

}  // namespace rcll::bench
