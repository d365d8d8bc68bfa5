#include "gateway/sockets.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace rcll::gateway {

void Sockets::close_all() {
  for (int* fd : {&tcp, &pub, &cyan, &magenta})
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
}  // namespace

Sockets open_sockets(const Config& c) {
  Sockets s;
  try {
    s.tcp = open_one(SOCK_STREAM, c.address, c.server_port, "TCP server");
    s.pub = open_one(SOCK_DGRAM, c.address, c.public_peer.recv_port, "public peer");
    s.cyan = open_one(SOCK_DGRAM, c.address, c.cyan_peer.recv_port, "cyan peer");
    s.magenta = open_one(SOCK_DGRAM, c.address, c.magenta_peer.recv_port, "magenta peer");
  } catch (...) {
    s.close_all();
    throw;
  }
  return s;
}

std::string to_arg(const Sockets& s) {
  return std::to_string(s.tcp) + "," + std::to_string(s.pub) + "," + std::to_string(s.cyan) + "," +
         std::to_string(s.magenta);
}

bool from_arg(const std::string& arg, Sockets& s) {
  int a, b, c, d;
  char tail;
  if (std::sscanf(arg.c_str(), "%d,%d,%d,%d%c", &a, &b, &c, &d, &tail) != 4) return false;
  if (a < 3 || b < 3 || c < 3 || d < 3) return false;
  s.tcp = a;
  s.pub = b;
  s.cyan = c;
  s.magenta = d;
  for (int fd : s.all()) {
    if (fcntl(fd, F_GETFD) < 0) return false;
    fcntl(fd, F_SETFD, FD_CLOEXEC);
    fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  }
  return true;
}

}  // namespace rcll::gateway
