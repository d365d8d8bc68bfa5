#pragma once
// What the gateway's sockets (TcpServer, UdpPeers) report to the node that owns them: complete
// frames from outside, refusals (counted and logged by the node), connects and disconnects.
// The sockets never log or count themselves, so the game log has one writer.
#include <chrono>
#include <string>

#include "gateway/frame.h"
#include "gateway/protocol.h"

namespace rcll::gateway {

class IoSink {
 public:
  virtual ~IoSink() = default;
  /// A frame that passed framing, size, cipher and rate checks; `via` names the sender
  /// ("tcp#3", "public 127.0.0.1:4444").
  virtual void frame_in(Channel ch, const std::string& via, const Frame& f) = 0;
  /// A refused input: `kind` is the counted reason ("flood", "oversize", ...).
  virtual void refused(const std::string& via, const std::string& kind, const std::string& detail) = 0;
  /// Counted only (no log line): "ignored.self", "sent_dropped.queue_full".
  virtual void counted(const std::string& key) = 0;
  virtual void connected(int client_id) = 0;
  virtual void disconnected(int client_id) = 0;
};

/// Monotonic wall seconds: rate windows of outside input only, never game logic.
inline double mono_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace rcll::gateway
