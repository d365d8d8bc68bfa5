#pragma once
// The gateway's UDP peers (public, cyan, magenta): one socket each, bound to the peer's recv_port
// and sending to its send_port on the loopback address. Outgoing datagrams wait in a queue per
// peer (at most 512) until the node's next I/O turn and are then handed to the SocketWriter
// (writer.h), which sends them with one sendmmsg() per peer on its own thread.
// Incoming ones are read bounded (256 per peer and turn), filtered (our own datagrams), limited
// per wall second, checked for size and decoded with the peer's current cipher and key.
#include <poll.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "gateway/config.h"
#include "gateway/io_sink.h"
#include "gateway/sockets.h"
#include "gateway/writer.h"

namespace rcll::gateway {

class UdpPeers {
 public:
  /// The sockets stay owned by the caller.
  UdpPeers(const Config& cfg, const Sockets& sockets, IoSink& sink);

  /// What a team peer expects from now on (Cipher::None: plain); the key string as configured.
  void set_crypto(Channel team, Cipher cipher, const std::string& key_string);
  /// Queues one encoded frame (at most 1,024 bytes) for the peer.
  void queue(Channel ch, std::vector<uint8_t> frame);
  /// Moves every queued datagram into `batch` (for the writer).
  void flush(SocketWriter::Batch& batch);

  /// Appends the three sockets to `fds` (POLLIN) and handles them from `fds[first]` on.
  void add_pollfds(std::vector<pollfd>& fds) const;
  void handle(const std::vector<pollfd>& fds, std::size_t first);

 private:
  struct Peer {
    Channel ch = Channel::Public;
    int fd = -1;
    PeerSpec spec;
    Cipher expect = Cipher::None;
    std::string key;
    std::vector<std::vector<uint8_t>> queue;
    double window = 0;  // wall second of the rate window
    int datagrams = 0;
  };
  Peer& peer(Channel ch);
  void read(Peer& p);
  void check(Peer& p, const uint8_t* buf, std::size_t n, const std::string& via);

  std::string address_;
  Limits limits_;
  IoSink& sink_;
  Peer peers_[3];
};

}  // namespace rcll::gateway
