#include "gateway/sockets.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace rcll::gateway {

void Sockets::close_all() {
  for (int* fd : {&tcp, &pub, &cyan, &magenta, &tcp6})
    if (*fd >= 0) {
      ::close(*fd);
      *fd = -1;
    }
}

namespace {
sockaddr_in loopback(const std::string& addr, int port) {
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, addr == "localhost" ? "127.0.0.1" : addr.c_str(), &sa.sin_addr);
  return sa;
}

int open_one(int type, const std::string& addr, int port, const char* what) {
  int fd = socket(AF_INET, type | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(std::string("socket(): ") + std::strerror(errno));
  int one = 1;
  if (type == SOCK_STREAM) setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in sa = loopback(addr, port);
  if (bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0 || (type == SOCK_STREAM && listen(fd, 16) != 0)) {
    int e = errno;
    ::close(fd);
    throw std::runtime_error(std::string("cannot bind the ") + what + " port " + addr + ":" + std::to_string(port) +
                             ": " + std::strerror(e));
  }
  return fd;
}
// The TCP listener on [::1] (IPV6_V6ONLY: the IPv4 one serves 127.0.0.1); -1 if the machine has
// no IPv6 loopback or the port is taken there (the IPv4 listener still serves).
int open_tcp6(const std::string& addr, int port) {
  if (addr != "127.0.0.1" && addr != "localhost") return -1;
  int fd = socket(AF_INET6, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  setsockopt(fd, IPPROTO_IPV6, IPV6_V6ONLY, &one, sizeof one);
  sockaddr_in6 sa{};
  sa.sin6_family = AF_INET6;
  sa.sin6_port = htons(static_cast<uint16_t>(port));
  sa.sin6_addr = in6addr_loopback;
  if (bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0 || listen(fd, 16) != 0) {
    int e = errno;
    ::close(fd);
    std::fprintf(stderr, "gateway: no TCP listener on [::1]:%d (%s): 127.0.0.1 only\n", port, std::strerror(e));
    return -1;
  }
  return fd;
}
}  // namespace

Sockets open_sockets(const Config& c) {
  Sockets s;
  try {
    s.tcp = open_one(SOCK_STREAM, c.address, c.server_port, "TCP server");
    s.pub = open_one(SOCK_DGRAM, c.address, c.public_peer.recv_port, "public peer");
    s.cyan = open_one(SOCK_DGRAM, c.address, c.cyan_peer.recv_port, "cyan peer");
    s.magenta = open_one(SOCK_DGRAM, c.address, c.magenta_peer.recv_port, "magenta peer");
    s.tcp6 = open_tcp6(c.address, c.server_port);
  } catch (...) {
    s.close_all();
    throw;
  }
  return s;
}

std::string to_arg(const Sockets& s) {
  std::string a = std::to_string(s.tcp) + "," + std::to_string(s.pub) + "," + std::to_string(s.cyan) + "," +
                  std::to_string(s.magenta);
  return s.tcp6 >= 0 ? a + "," + std::to_string(s.tcp6) : a;
}

bool from_arg(const std::string& arg, Sockets& s) {
  int a, b, c, d, e = -1;
  char tail;
  const auto commas = std::count(arg.begin(), arg.end(), ',');
  if (commas == 3) {
    if (std::sscanf(arg.c_str(), "%d,%d,%d,%d%c", &a, &b, &c, &d, &tail) != 4) return false;
  } else if (commas == 4) {
    if (std::sscanf(arg.c_str(), "%d,%d,%d,%d,%d%c", &a, &b, &c, &d, &e, &tail) != 5 || e < 3) return false;
  } else {
    return false;
  }
  if (a < 3 || b < 3 || c < 3 || d < 3) return false;
  s.tcp = a;
  s.pub = b;
  s.cyan = c;
  s.magenta = d;
  s.tcp6 = e;
  for (int fd : s.all()) {
    if (fcntl(fd, F_GETFD) < 0) return false;
    fcntl(fd, F_SETFD, FD_CLOEXEC);
    fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  }
  return true;
}

}  // namespace rcll::gateway
