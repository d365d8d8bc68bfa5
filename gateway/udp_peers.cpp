#include "gateway/udp_peers.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <utility>

namespace rcll::gateway {
namespace {
constexpr int kDatagramsPerTurn = 256;
constexpr std::size_t kMaxQueuedDatagrams = 512;  // per peer between two I/O turns
}  // namespace

UdpPeers::UdpPeers(const Config& c, const Sockets& s, IoSink& sink)
    : address_(c.address == "localhost" ? "127.0.0.1" : c.address), limits_(c.limits), sink_(sink) {
  peers_[0].ch = Channel::Public;
  peers_[0].fd = s.pub;
  peers_[0].spec = c.public_peer;
  peers_[1].ch = Channel::TeamCyan;
  peers_[1].fd = s.cyan;
  peers_[1].spec = c.cyan_peer;
  peers_[2].ch = Channel::TeamMagenta;
  peers_[2].fd = s.magenta;
  peers_[2].spec = c.magenta_peer;
}

UdpPeers::Peer& UdpPeers::peer(Channel ch) {
  return peers_[ch == Channel::TeamCyan ? 1 : ch == Channel::TeamMagenta ? 2 : 0];
}

void UdpPeers::set_crypto(Channel team, Cipher cipher, const std::string& key) {
  Peer& p = peer(team);
  p.expect = cipher;
  p.key = key;
}

void UdpPeers::queue(Channel ch, std::vector<uint8_t> frame) {
  Peer& p = peer(ch);
  if (p.queue.size() >= kMaxQueuedDatagrams) {
    sink_.counted("sent_dropped.queue_full");
    return;
  }
  p.queue.push_back(std::move(frame));
}

void UdpPeers::flush(SocketWriter::Batch& batch) {
  for (Peer& p : peers_) {
    if (p.queue.empty()) continue;
    SocketWriter::Datagrams d;
    d.fd = p.fd;
    d.to.sin_family = AF_INET;
    d.to.sin_port = htons(static_cast<uint16_t>(p.spec.send_port));
    inet_pton(AF_INET, address_.c_str(), &d.to.sin_addr);
    d.frames = std::exchange(p.queue, {});
    batch.udp.push_back(std::move(d));
  }
}

void UdpPeers::add_pollfds(std::vector<pollfd>& fds) const {
  for (const Peer& p : peers_) fds.push_back({p.fd, POLLIN, 0});
}

void UdpPeers::handle(const std::vector<pollfd>& fds, std::size_t first) {
  for (std::size_t i = 0; i < 3 && first + i < fds.size(); ++i)
    if (fds[first + i].revents & POLLIN) read(peers_[i]);
}

void UdpPeers::read(Peer& p) {
  uint8_t buf[2048];
  for (int k = 0; k < kDatagramsPerTurn; ++k) {
    sockaddr_in from{};
    socklen_t len = sizeof from;
    ssize_t n = ::recvfrom(p.fd, buf, sizeof buf, MSG_DONTWAIT | MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &len);
    if (n < 0) return;
    char ip[INET_ADDRSTRLEN] = "?";
    inet_ntop(AF_INET, &from.sin_addr, ip, sizeof ip);
    const int sport = ntohs(from.sin_port);
    // Self filter, as the upstream peer: our own datagrams (local address, our bound port).
    if (sport == p.spec.recv_port && (ntohl(from.sin_addr.s_addr) >> 24) == 127) {
      sink_.counted("ignored.self");
      continue;
    }
    check(p, buf, static_cast<std::size_t>(n), std::string(to_string(p.ch)) + " " + ip + ":" + std::to_string(sport));
  }
}

void UdpPeers::check(Peer& p, const uint8_t* buf, std::size_t n, const std::string& via) {
  const double w = mono_now();
  if (w - p.window >= 1.0) {
    p.window = w;
    p.datagrams = 0;
  }
  if (++p.datagrams > limits_.max_datagrams_per_s) {
    sink_.refused(via, "flood", "more than " + std::to_string(limits_.max_datagrams_per_s) + " datagrams/s on the " +
                                    to_string(p.ch) + " peer");
    return;
  }
  if (n > kMaxDatagramBytes) {
    sink_.refused(via, "oversize", std::to_string(n) + " bytes (a datagram holds at most 1024)");
    return;
  }
  Frame f;
  FrameError e = decode_datagram(buf, n, p.expect, p.key, f);
  if (e != FrameError::None) {
    std::string detail = std::to_string(n) + " bytes";
    if (e == FrameError::WrongCipher)
      detail += p.expect == Cipher::None ? ": encrypted datagram on a plain peer" : ": plain datagram on an encrypted team peer";
    sink_.refused(via, to_string(e), detail);
    return;
  }
  sink_.frame_in(p.ch, via, f);
}

}  // namespace rcll::gateway
