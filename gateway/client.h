#pragma once
// A small 2019 refbox protocol client (TCP controller and UDP peer), written from the digest:
// what `rcll-bench proto` and the end-to-end tests use to talk to rcll-gateway (or a real refbox).
#include <google/protobuf/message.h>

#include <memory>
#include <string>
#include <vector>

#include "gateway/frame.h"

namespace rcll::gateway {

/// A decoded message, or the frame that could not be decoded.
struct Received {
  std::unique_ptr<google::protobuf::Message> msg;  // null if unknown type or bad protobuf
  Frame frame;
  std::string error;                                // why msg is null
};

class TcpClient {
 public:
  /// Connects to host:port (throws std::runtime_error).
  TcpClient(const std::string& host, int port, double timeout_s = 3);
  ~TcpClient();
  void send(const google::protobuf::Message& m);
  void send_raw(const std::vector<uint8_t>& bytes);
  /// Waits up to timeout_s for data and returns what complete frames arrived; false once the
  /// server closed the connection.
  bool poll(double timeout_s, std::vector<Received>& out);
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  StreamReader reader_;
};

class PeerClient {
 public:
  /// Binds `bind_port` on host (the tools' side: the refbox's send port) and sends to `send_port`.
  PeerClient(const std::string& host, int bind_port, int send_port);
  ~PeerClient();
  /// Switches to encrypted mode (Cipher::None: plain).
  void set_crypto(Cipher c, const std::string& key_string);
  void send(const google::protobuf::Message& m);
  void send_raw(const std::vector<uint8_t>& bytes);
  /// Datagrams that arrive within timeout_s (decoded in the current mode; errors reported).
  void poll(double timeout_s, std::vector<Received>& out);

 private:
  int fd_ = -1;
  std::string host_;
  int send_port_ = 0;
  Cipher cipher_ = Cipher::None;
  std::string key_string_;
  std::vector<uint8_t> key_;
  uint64_t iv_counter_ = 1;
};

/// Decodes a frame's protobuf by (comp, type); fills r.msg or r.error.
void decode_message(Received& r);
/// The encoded frame of m (plain, or encrypted with key).
std::vector<uint8_t> frame_message(const google::protobuf::Message& m, Cipher c = Cipher::None,
                                   const std::vector<uint8_t>& key = {}, uint64_t* ctr = nullptr);

}  // namespace rcll::gateway
