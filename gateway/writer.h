#pragma once
// The gateway's socket writes on a thread of their own, so that the kernel's work for every
// TCP segment and datagram (on loopback the receiver's side runs in the sender's context too)
// stays off the lockstep's tick path. The node hands over, once per I/O turn, the bytes each TCP
// client is to get and the datagrams of each peer; the writer sends them without blocking and
// keeps what a client has not taken yet (its backlog). Nothing the writer does reaches the game:
// failures come back to the node at its next I/O turn (take_failures), so a run without outside
// software stays byte-identical.
#include <netinet/in.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace rcll::gateway {

class SocketWriter {
 public:
  struct Datagrams {
    int fd = -1;
    sockaddr_in to{};
    std::vector<std::vector<uint8_t>> frames;
  };
  struct Batch {
    std::vector<std::pair<int, std::vector<uint8_t>>> tcp;  // client fd -> bytes to append
    std::vector<Datagrams> udp;
    bool empty() const { return tcp.empty() && udp.empty(); }
  };
  enum class Failure { Closed, Slow };  // the peer closed / reset; more than `max_backlog` unread

  explicit SocketWriter(std::size_t max_backlog);
  ~SocketWriter();  // sends what is queued (once, without blocking), then stops; closes no client
  SocketWriter(const SocketWriter&) = delete;
  SocketWriter& operator=(const SocketWriter&) = delete;

  void submit(Batch b);
  /// Client fds that failed since the last call.
  std::vector<std::pair<int, Failure>> take_failures();
  /// The client is gone: its backlog is dropped and the writer closes `fd` (so the number is not
  /// reused while bytes for it may still be queued).
  void close_client(int fd);
  long datagrams_sent() const { return udp_sent_.load(); }

 private:
  void run();
  void write_all(Batch& b);
  void write_tcp();
  void close(const std::vector<int>& fds);

  const std::size_t max_backlog_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<Batch> queue_;                        // guarded by mu_
  std::vector<int> to_close_;                       // guarded by mu_
  std::vector<std::pair<int, Failure>> failures_;   // guarded by mu_
  bool stop_ = false;                               // guarded by mu_
  std::map<int, std::vector<uint8_t>> backlog_;     // writer thread only
  std::map<int, std::size_t> backlog_pos_;          // writer thread only
  std::atomic<long> udp_sent_{0};
  std::thread thread_;
};

}  // namespace rcll::gateway
