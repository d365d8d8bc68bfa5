#pragma once
// The gateway's TCP side: the listening socket's clients (controllers, the shell, observers).
// Non-blocking throughout: accept, bounded reads (64 KB per client and turn), frames per second
// limited per connection, and an output backlog per client that is written when the node says
// so (one send() per client and I/O turn) and drops a client that does not read (4 MB).
#include <poll.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "gateway/config.h"
#include "gateway/io_sink.h"

namespace rcll::gateway {

class TcpServer {
 public:
  /// `listen_fd`: bound, listening, non-blocking (owned by the caller).
  TcpServer(int listen_fd, const Limits& limits, IoSink& sink);
  ~TcpServer();  // closes the clients' sockets
  TcpServer(const TcpServer&) = delete;
  TcpServer& operator=(const TcpServer&) = delete;

  bool has_clients() const { return !clients_.empty(); }
  std::size_t clients() const { return clients_.size(); }
  /// Queues one encoded frame for every client / for one client.
  void broadcast(const std::vector<uint8_t>& frame);
  void send_to(int client_id, const std::vector<uint8_t>& frame);

  /// Appends the listener and every client to `fds` (POLLIN).
  void add_pollfds(std::vector<pollfd>& fds) const;
  /// Handles what poll() reported for the entries add_pollfds() appended, from `fds[first]` on.
  void handle(const std::vector<pollfd>& fds, std::size_t first);
  /// Writes the queued output (never blocks); drops clients that closed or do not read.
  void flush();
  long frames_sent() const { return sent_; }

 private:
  struct Client {
    int fd = -1;
    int id = 0;
    StreamReader reader;
    std::vector<uint8_t> out;
    std::size_t out_pos = 0;
    double window = 0;  // wall second of the rate window
    int frames = 0;
  };
  void accept_all();
  bool read(Client& c);  // false: close the connection
  void deliver(Client& c, const std::string& via);
  void drop(int id);

  int listen_fd_;
  Limits limits_;
  IoSink& sink_;
  std::map<int, Client> clients_;
  int next_id_ = 0;
  long sent_ = 0;
};

}  // namespace rcll::gateway
