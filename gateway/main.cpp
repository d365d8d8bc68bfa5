// rcll-gateway: the 2019 refbox protocol (protobuf over TCP and UDP) for outside software, as a
// node on the game's bus. Started by rcll-bench in runs whose scenario has `gateway:`.
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "bus/exit_codes.h"
#include "bus/node_main.h"
#include "gateway/gateway_node.h"

int main(int argc, char** argv) {
  // --fds TCP,PUBLIC,CYAN,MAGENTA: sockets rcll-bench opened on the host's loopback
  // (bind: host-loopback); removed before the common flags are parsed.
  rcll::gateway::Sockets sockets;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--fds") == 0 && i + 1 < argc) {
      if (!rcll::gateway::from_arg(argv[i + 1], sockets)) {
        std::cerr << "rcll-gateway: --fds expects four open descriptors TCP,PUBLIC,CYAN,MAGENTA, got '" << argv[i + 1]
                  << "'\n";
        return rcll::kExitBadInput;
      }
      ++i;
      continue;
    }
    args.push_back(argv[i]);
  }
  const rcll::bus::NodeProgram program{
      "rcll-gateway", "rcll-gateway: the 2019 refbox protocol (protobuf_comm over TCP and UDP) as a bus node",
      rcll::domain::kNodeGateway,
      [sockets](const rcll::domain::Scenario& s, int) { return rcll::gateway::make_node(s, sockets); }};
  return rcll::bus::run_node_main(static_cast<int>(args.size()), args.data(), program);
}
