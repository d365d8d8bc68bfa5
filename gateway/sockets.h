#pragma once
// The gateway's sockets: the TCP listener and one UDP socket per peer (bound to the peer's
// recv_port, also used to send to send_port). Loopback addresses only (config.h checks).
// rcll-bench may open them in the host's network namespace and hand the descriptors to
// rcll-gateway inside the game's namespace (bind: host-loopback).
#include <string>
#include <vector>

#include "gateway/config.h"

namespace rcll::gateway {

struct Sockets {
  int tcp = -1;       // listening, non-blocking
  int pub = -1;       // UDP, non-blocking
  int cyan = -1;
  int magenta = -1;
  std::vector<int> all() const { return {tcp, pub, cyan, magenta}; }
  void close_all();
};

/// Opens every socket of `c` (throws std::runtime_error naming the port and the error).
Sockets open_sockets(const Config& c);
/// "3,4,5,6" and back (the --fds argument of rcll-gateway).
std::string to_arg(const Sockets& s);
bool from_arg(const std::string& arg, Sockets& s);

}  // namespace rcll::gateway
