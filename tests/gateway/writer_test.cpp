// The gateway's socket writer: bytes arrive in order, a client that does not read is reported
// as slow, a closed connection as closed, and datagrams go out on their peer's socket.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "gateway/writer.h"

namespace rcll::gateway {
namespace {

template <class F>
bool wait_for(F pred) {
  for (int i = 0; i < 300; ++i) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Tests that two batches for one client arrive complete and in order.
TEST(SocketWriter, BytesArriveInOrder) {
  int sv[2];
  ASSERT_EQ(socketpair(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK, 0, sv), 0);
  SocketWriter w(1 << 20);
  SocketWriter::Batch a, b;
  a.tcp.push_back({sv[0], {1, 2, 3}});
  b.tcp.push_back({sv[0], {4, 5}});
  w.submit(std::move(a));
  w.submit(std::move(b));
  std::vector<uint8_t> got;
  ASSERT_TRUE(wait_for([&] {
    uint8_t buf[16];
    ssize_t n = ::recv(sv[1], buf, sizeof buf, MSG_DONTWAIT);
    if (n > 0) got.insert(got.end(), buf, buf + n);
    return got.size() >= 5;
  }));
  EXPECT_EQ(got, (std::vector<uint8_t>{1, 2, 3, 4, 5}));
  EXPECT_TRUE(w.take_failures().empty());
  w.close_client(sv[0]);
  ::close(sv[1]);
}

// Tests that a client that reads nothing is reported slow once its backlog passes the limit,
// and a client whose peer closed is reported closed.
TEST(SocketWriter, SlowAndClosedClients) {
  int slow[2], gone[2];
  ASSERT_EQ(socketpair(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK, 0, slow), 0);
  ASSERT_EQ(socketpair(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK, 0, gone), 0);
  int small = 4096;
  setsockopt(slow[0], SOL_SOCKET, SO_SNDBUF, &small, sizeof small);
  ::close(gone[1]);
  SocketWriter w(64 * 1024);
  SocketWriter::Batch b;
  b.tcp.push_back({slow[0], std::vector<uint8_t>(1 << 20, 7)});
  b.tcp.push_back({gone[0], std::vector<uint8_t>(100, 1)});
  w.submit(std::move(b));
  std::vector<std::pair<int, SocketWriter::Failure>> f;
  ASSERT_TRUE(wait_for([&] {
    auto more = w.take_failures();
    f.insert(f.end(), more.begin(), more.end());
    return f.size() >= 2;
  }));
  bool saw_slow = false, saw_closed = false;
  for (const auto& [fd, why] : f) {
    if (fd == slow[0] && why == SocketWriter::Failure::Slow) saw_slow = true;
    if (fd == gone[0] && why == SocketWriter::Failure::Closed) saw_closed = true;
  }
  EXPECT_TRUE(saw_slow);
  EXPECT_TRUE(saw_closed);
  w.close_client(slow[0]);
  w.close_client(gone[0]);
  ::close(slow[1]);
}

// Tests that queued datagrams are sent to the peer's address, one datagram per frame.
TEST(SocketWriter, Datagrams) {
  int rx = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0), tx = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(bind(rx, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  socklen_t len = sizeof a;
  getsockname(rx, reinterpret_cast<sockaddr*>(&a), &len);
  {
    SocketWriter w(1024);
    SocketWriter::Batch b;
    b.udp.push_back({tx, a, {{1, 2}, {3, 4, 5}}});
    w.submit(std::move(b));
  }  // the destructor sends what is queued
  std::vector<ssize_t> sizes;
  wait_for([&] {
    uint8_t buf[64];
    ssize_t n = ::recv(rx, buf, sizeof buf, MSG_DONTWAIT);
    if (n > 0) sizes.push_back(n);
    return sizes.size() >= 2;
  });
  EXPECT_EQ(sizes, (std::vector<ssize_t>{2, 3}));
  ::close(rx);
  ::close(tx);
}

}  // namespace
}  // namespace rcll::gateway
