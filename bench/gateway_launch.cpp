#include "bench/gateway_launch.h"

#include <stdexcept>

#include "domain/error.h"
#include "gateway/config.h"

namespace rcll::bench {

GatewayPlan gateway_plan(const domain::Scenario& s) {
  GatewayPlan p;
  if (!s.has_gateway()) return p;
  gateway::Config c = gateway::read_config(s);
  p.enabled = true;
  p.host_loopback = c.host_loopback;
  p.realtime = c.realtime;
  p.external_referee = c.referee_external;
  return p;
}

void gateway_preflight(const domain::Scenario& s, bool inproc) {
  if (!s.has_gateway()) return;
  gateway::Config c = gateway::read_config(s);
  if (c.host_loopback || inproc) gateway::check_ports_free(s, c);
}

gateway::Sockets open_host_sockets(const domain::Scenario& s) {
  gateway::Config c = gateway::read_config(s);
  try {
    return gateway::open_sockets(c);
  } catch (const std::runtime_error& e) {
    throw domain::InputError(domain::format_location(s.file, 0, 0, "gateway", std::string(e.what()) +
                                                                              "; expected free ports on the host's loopback"));
  }
}

}  // namespace rcll::bench
