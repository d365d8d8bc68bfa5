#pragma once
// The gateway's TCP side: the listening socket's clients (controllers, the shell, observers).
// Non-blocking throughout: accept, bounded reads (64 KB per client and turn), frames per second
// limited per connection. Output is collected per client and handed, once per I/O turn, to the
// SocketWriter (writer.h), which sends it on its own thread; a client that does not read (4 MB
// backlog) or whose connection failed is dropped at the next turn.
#include <poll.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "gateway/config.h"
#include "gateway/io_sink.h"
#include "gateway/writer.h"

namespace rcll::gateway {

class TcpServer {
 public:
  /// `listen_fds`: bound, listening, non-blocking (owned by the caller; 127.0.0.1 and maybe
  /// [::1]). `writer` outlives the server's use of it (the node stops it before destroying the server).
  TcpServer(std::vector<int> listen_fds, const Limits& limits, IoSink& sink, SocketWriter& writer);
  ~TcpServer();  // closes the clients' sockets
  TcpServer(const TcpServer&) = delete;
  TcpServer& operator=(const TcpServer&) = delete;

  bool has_clients() const { return !clients_.empty(); }
  std::size_t clients() const { return clients_.size(); }
  /// Queues one encoded frame for every client / for one client.
  void broadcast(const std::vector<uint8_t>& frame);
  void send_to(int client_id, const std::vector<uint8_t>& frame);

  /// Appends the listeners and every client to `fds` (POLLIN).
  void add_pollfds(std::vector<pollfd>& fds) const;
  /// Handles what poll() reported for the entries add_pollfds() appended, from `fds[first]` on.
  void handle(const std::vector<pollfd>& fds, std::size_t first);
  /// Moves the collected output into `batch` (for the writer).
  void flush(SocketWriter::Batch& batch);
  /// Drops the clients the writer reported (closed connection, or more than 4 MB unread).
  void on_failures(const std::vector<std::pair<int, SocketWriter::Failure>>& failures);
  long frames_sent() const { return sent_; }

 private:
  struct Client {
    int fd = -1;
    int id = 0;
    StreamReader reader;
    std::vector<uint8_t> out;  // since the last flush
    double window = 0;  // wall second of the rate window
    int frames = 0;
  };
  void accept_all(int listen_fd);
  bool read(Client& c);  // false: close the connection
  void deliver(Client& c, const std::string& via);
  void drop(int id);

  std::vector<int> listen_fds_;
  Limits limits_;
  IoSink& sink_;
  SocketWriter& writer_;
  std::map<int, Client> clients_;
  int next_id_ = 0;
  long sent_ = 0;
};

}  // namespace rcll::gateway
