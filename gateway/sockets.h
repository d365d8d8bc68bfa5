#pragma once
// The gateway's sockets: the TCP listener and one UDP socket per peer (bound to the peer's
// recv_port, also used to send to send_port). Loopback addresses only (config.h checks). The
// TCP server listens on the IPv6 loopback [::1] as well when the address is 127.0.0.1 or
// localhost (the 2019 refbox listens dual-stack, and clients resolving "localhost" may try ::1
// first); a machine without IPv6 loopback gets the IPv4 listener only.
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
  int tcp6 = -1;      // listening on [::1], non-blocking; -1 if none
  std::vector<int> all() const {
    std::vector<int> v{tcp, pub, cyan, magenta};
    if (tcp6 >= 0) v.push_back(tcp6);
    return v;
  }
  std::vector<int> listeners() const { return tcp6 >= 0 ? std::vector<int>{tcp, tcp6} : std::vector<int>{tcp}; }
  void close_all();
};

/// Opens every socket of `c` (throws std::runtime_error naming the port and the error).
Sockets open_sockets(const Config& c);
/// "3,4,5,6[,7]" and back (the --fds argument of rcll-gateway; the fifth is the [::1] listener).
std::string to_arg(const Sockets& s);
bool from_arg(const std::string& arg, Sockets& s);

}  // namespace rcll::gateway
