#include "gateway/client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "gateway/protocol.h"

namespace rcll::gateway {
namespace {
sockaddr_in addr_of(const std::string& host, int port) {
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(static_cast<uint16_t>(port));
  if (inet_pton(AF_INET, host == "localhost" ? "127.0.0.1" : host.c_str(), &sa.sin_addr) != 1)
    throw std::runtime_error("not an IPv4 address: " + host);
  return sa;
}
double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

void decode_message(Received& r) {
  r.msg = Registry::instance().make(r.frame.comp_id, r.frame.msg_type);
  if (!r.msg) {
    r.error = "unknown (comp " + std::to_string(r.frame.comp_id) + ", type " + std::to_string(r.frame.msg_type) + ")";
    return;
  }
  if (!r.msg->ParsePartialFromString(r.frame.protobuf) || !r.msg->IsInitialized()) {
    r.error = "bad protobuf for " + r.msg->GetDescriptor()->name();
    r.msg.reset();
  }
}

std::vector<uint8_t> frame_message(const google::protobuf::Message& m, Cipher c, const std::vector<uint8_t>& key,
                                   uint64_t* ctr) {
  uint16_t comp = 0, type = 0;
  if (!comp_type_of(m.GetDescriptor(), comp, type))
    throw std::runtime_error(m.GetDescriptor()->name() + " has no CompType (not a framed message)");
  return encode_frame(comp, type, m.SerializeAsString(), c, key, ctr);
}

TcpClient::TcpClient(const std::string& host, int port, double timeout_s) {
  sockaddr_in sa = addr_of(host, port);
  double until = now_s() + timeout_s;
  while (true) {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0) break;
    int e = errno;
    ::close(fd_);
    fd_ = -1;
    if (now_s() > until)
      throw std::runtime_error("cannot connect to " + host + ":" + std::to_string(port) + ": " + std::strerror(e));
    ::usleep(50000);
  }
  int one = 1;
  setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}
TcpClient::~TcpClient() {
  if (fd_ >= 0) ::close(fd_);
}

void TcpClient::send(const google::protobuf::Message& m) { send_raw(frame_message(m)); }

void TcpClient::send_raw(const std::vector<uint8_t>& b) {
  std::size_t off = 0;
  while (off < b.size()) {
    ssize_t n = ::send(fd_, b.data() + off, b.size() - off, MSG_NOSIGNAL);
    if (n <= 0) throw std::runtime_error(std::string("send: ") + std::strerror(errno));
    off += static_cast<std::size_t>(n);
  }
}

bool TcpClient::poll(double timeout_s, std::vector<Received>& out) {
  double until = now_s() + timeout_s;
  bool got = false;
  while (true) {
    double left = until - now_s();
    pollfd p{fd_, POLLIN, 0};
    int rc = ::poll(&p, 1, got ? 0 : std::max(0, static_cast<int>(left * 1000)));
    if (rc <= 0) return true;
    uint8_t buf[65536];
    ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n <= 0) return false;
    reader_.feed(buf, static_cast<std::size_t>(n));
    Frame f;
    while (reader_.next(f)) {
      Received r;
      r.frame = f;
      decode_message(r);
      out.push_back(std::move(r));
      got = true;
    }
    if (reader_.error() != FrameError::None) return false;
    if (now_s() > until) return true;
  }
}

PeerClient::PeerClient(const std::string& host, int bind_port, int send_port) : host_(host), send_port_(send_port) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in sa = addr_of(host, bind_port);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
    int e = errno;
    ::close(fd_);
    throw std::runtime_error("cannot bind UDP " + host + ":" + std::to_string(bind_port) + ": " + std::strerror(e));
  }
}
PeerClient::~PeerClient() {
  if (fd_ >= 0) ::close(fd_);
}

void PeerClient::set_crypto(Cipher c, const std::string& key_string) {
  cipher_ = c;
  key_string_ = key_string;
  key_ = c == Cipher::None ? std::vector<uint8_t>{} : derive_key(key_string, c);
}

void PeerClient::send(const google::protobuf::Message& m) { send_raw(frame_message(m, cipher_, key_, &iv_counter_)); }

void PeerClient::send_raw(const std::vector<uint8_t>& b) {
  sockaddr_in to = addr_of(host_, send_port_);
  if (::sendto(fd_, b.data(), b.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to) < 0)
    throw std::runtime_error(std::string("sendto: ") + std::strerror(errno));
}

void PeerClient::poll(double timeout_s, std::vector<Received>& out) {
  double until = now_s() + timeout_s;
  while (true) {
    double left = until - now_s();
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, std::max(0, static_cast<int>(left * 1000))) <= 0) return;
    uint8_t buf[4096];
    ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n < 0) return;
    Received r;
    FrameError e = decode_datagram(buf, static_cast<std::size_t>(n), cipher_, key_string_, r.frame);
    if (e != FrameError::None) r.error = to_string(e);
    else decode_message(r);
    out.push_back(std::move(r));
    if (now_s() > until) return;
  }
}

}  // namespace rcll::gateway
