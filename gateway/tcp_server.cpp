#include "gateway/tcp_server.h"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <utility>

namespace rcll::gateway {
namespace {
constexpr std::size_t kReadPerTurn = 64 * 1024;
constexpr int kAcceptsPerTurn = 16;
std::string via_of(int id) { return "tcp#" + std::to_string(id); }
}  // namespace

TcpServer::TcpServer(std::vector<int> listen_fds, const Limits& limits, IoSink& sink, SocketWriter& writer)
    : listen_fds_(std::move(listen_fds)), limits_(limits), sink_(sink), writer_(writer) {}

TcpServer::~TcpServer() {
  for (auto& [id, c] : clients_) ::close(c.fd);
}

void TcpServer::broadcast(const std::vector<uint8_t>& f) {
  for (auto& [id, c] : clients_) {
    c.out.insert(c.out.end(), f.begin(), f.end());
    ++sent_;
  }
}

void TcpServer::send_to(int id, const std::vector<uint8_t>& f) {
  auto it = clients_.find(id);
  if (it == clients_.end()) return;
  it->second.out.insert(it->second.out.end(), f.begin(), f.end());
  ++sent_;
}

void TcpServer::add_pollfds(std::vector<pollfd>& fds) const {
  for (int l : listen_fds_) fds.push_back({l, POLLIN, 0});
  for (const auto& [id, c] : clients_) fds.push_back({c.fd, POLLIN, 0});
}

void TcpServer::handle(const std::vector<pollfd>& fds, std::size_t first) {
  if (first >= fds.size()) return;
  const std::size_t clients_first = first + listen_fds_.size();
  std::vector<int> incoming;
  for (std::size_t i = first; i < clients_first && i < fds.size(); ++i)
    if (fds[i].revents & POLLIN) incoming.push_back(fds[i].fd);
  std::vector<int> gone;
  for (std::size_t i = clients_first; i < fds.size(); ++i) {
    if (!fds[i].revents) continue;
    for (auto& [id, c] : clients_)
      if (c.fd == fds[i].fd && !read(c)) gone.push_back(id);
  }
  for (int id : gone) drop(id);
  for (int l : incoming) accept_all(l);  // after the reads: the new clients are not in `fds`
}

void TcpServer::accept_all(int listen_fd) {
  for (int k = 0; k < kAcceptsPerTurn; ++k) {
    sockaddr_storage from{};
    socklen_t len = sizeof from;
    int fd = ::accept4(listen_fd, reinterpret_cast<sockaddr*>(&from), &len, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;
    const int id = ++next_id_;
    if (static_cast<int>(clients_.size()) >= limits_.max_connections) {
      ::close(fd);
      sink_.refused(via_of(id), "too many connections",
                    "already " + std::to_string(clients_.size()) + " clients (gateway.limits.max_connections)");
      continue;
    }
    Client& c = clients_[id];
    c.fd = fd;
    c.id = id;
    sink_.connected(id);
  }
}

void TcpServer::drop(int id) {
  auto it = clients_.find(id);
  if (it == clients_.end()) return;
  writer_.close_client(it->second.fd);
  clients_.erase(it);
  sink_.disconnected(id);
}

bool TcpServer::read(Client& c) {
  const std::string via = via_of(c.id);
  uint8_t buf[16384];
  std::size_t total = 0;
  while (total < kReadPerTurn) {
    ssize_t n = ::recv(c.fd, buf, sizeof buf, MSG_DONTWAIT);
    if (n == 0) {
      if (c.reader.buffered() > 0 && c.reader.error() == FrameError::None)
        sink_.refused(via, "truncated frame", std::to_string(c.reader.buffered()) + " bytes of an unfinished frame at close");
      return false;
    }
    if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
    total += static_cast<std::size_t>(n);
    c.reader.feed(buf, static_cast<std::size_t>(n));
    deliver(c, via);
    if (c.reader.error() != FrameError::None) {
      sink_.refused(via, to_string(c.reader.error()),
                    "unrecoverable stream error; connection closed (payload limit " +
                        std::to_string(kMaxStreamPayloadBytes) + " bytes)");
      return false;
    }
  }
  return true;
}

void TcpServer::deliver(Client& c, const std::string& via) {
  Frame f;
  while (c.reader.next(f)) {
    const double w = mono_now();
    if (w - c.window >= 1.0) {
      c.window = w;
      c.frames = 0;
    }
    if (++c.frames > limits_.max_frames_per_s) {
      sink_.refused(via, "flood", "more than " + std::to_string(limits_.max_frames_per_s) + " frames/s on one connection");
      continue;
    }
    sink_.frame_in(Channel::Stream, via, f);
  }
}

void TcpServer::flush(SocketWriter::Batch& batch) {
  for (auto& [id, c] : clients_)
    if (!c.out.empty()) batch.tcp.emplace_back(c.fd, std::exchange(c.out, {}));
}

void TcpServer::on_failures(const std::vector<std::pair<int, SocketWriter::Failure>>& failures) {
  for (const auto& [fd, why] : failures) {
    int id = -1;
    for (const auto& [i, c] : clients_)
      if (c.fd == fd) id = i;
    if (id < 0) continue;  // dropped already
    if (why == SocketWriter::Failure::Slow)
      sink_.refused(via_of(id), "slow client", "more than 4 MB unread; connection closed");
    drop(id);
  }
}

}  // namespace rcll::gateway
