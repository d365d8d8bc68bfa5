#pragma once
// The gateway node's class, shared by its implementation files (not for other components):
//   gateway_node.cpp  the step, the I/O turn, the game-log lines and counters, team-peer crypto
//   outbound.cpp      the refbox's publications -> 2019 messages, encoded once per period
//   inbound.cpp       frames from outside -> refbox inputs on the bus
// Sockets: tcp_server.h (controllers), udp_peers.h (peers).
#include <google/protobuf/message.h>

#include <array>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "bus/node.h"
#include "gateway/config.h"
#include "gateway/io_sink.h"
#include "gateway/sockets.h"
#include "gateway/tcp_server.h"
#include "gateway/udp_peers.h"
#include "gateway/writer.h"
#include "rcll/game_state_t.hpp"
#include "rcll/machine_info_t.hpp"
#include "rcll/robot_info_t.hpp"

namespace llsf_msgs {
class BeaconSignal;
class MachineReport;
}  // namespace llsf_msgs

namespace rcll::gateway {

class GatewayNode : public bus::Node, private IoSink {
 public:
  GatewayNode(Config c, Sockets s);
  ~GatewayNode() override;
  bool wants(const std::string& channel) const override;
  void step(const bus::StepContext& ctx, const std::vector<bus::Message>& inbox, bus::Outbox& out) override;

 private:
  using json = nlohmann::json;
  using Bytes = std::vector<uint8_t>;
  // ---- time ----
  double sim() const { return ctx_.t(); }
  double wall_of(double sim_s) const { return wall_offset_ + sim_s; }
  double now_wall() const;
  bool waiting_for_referee() const;
  void io_turn(bool poll_only);
  // ---- game log and counters (gateway_node.cpp) ----
  void report(const std::string& section, const json& j);
  void count(const std::string& key);
  void accepted(const std::string& via, const google::protobuf::Message& m);
  void publish_stats(bool final);
  void update_crypto();
  Cipher cipher_of(Channel c) const;
  // IoSink
  void frame_in(Channel ch, const std::string& via, const Frame& f) override;
  void refused(const std::string& via, const std::string& kind, const std::string& detail) override;
  void counted(const std::string& key) override { count(key); }
  void connected(int client_id) override;
  void disconnected(int client_id) override;
  // ---- outbound (outbound.cpp) ----
  void on_bus(const bus::Message& m);
  void on_game_state(const bus::Message& m);
  void on_robot_info(const bus::Message& m);
  void on_team_channel(const bus::Message& m);
  void periodic();
  void stream_periodic();
  /// Sends `m` on the TCP stream (if `tcp`) and the public peer, encoded once.
  void send_plain(const google::protobuf::Message& m, bool tcp, const char* split_field = nullptr);
  void send_udp(Channel ch, const google::protobuf::Message& m, const char* split_field = nullptr);
  void send_udp_split(Channel ch, const google::protobuf::Message& m, const char* field);
  /// One frame of `m`, encrypted as the channel is (the TCP stream and the public peer: plain).
  Bytes frame_of(const google::protobuf::Message& m, Channel ch = Channel::Stream);
  void greet(int client_id);
  // ---- inbound (inbound.cpp) ----
  void on_beacon(const std::string& via, int chan_team, const llsf_msgs::BeaconSignal& b);
  void beacon_warnings(const std::string& via, int team, const llsf_msgs::BeaconSignal& b);
  void warn(const std::string& via, const std::string& kind, int team, int number, const std::string& text);
  void on_report(const std::string& via, int chan_team, const llsf_msgs::MachineReport& r);
  void on_controller(const std::string& via, const google::protobuf::Message& m);

  const Config cfg_;
  Sockets sock_;
  std::unique_ptr<SocketWriter> writer_;
  std::unique_ptr<TcpServer> tcp_;
  std::unique_ptr<UdpPeers> udp_;
  bus::StepContext ctx_;
  bus::Outbox* out_ = nullptr;
  double wall_offset_ = 0;  // epoch seconds at simulated time 0
  rcll::game_state_t gs_{};
  bool have_gs_ = false;
  rcll::robot_info_t robots_{};
  rcll::machine_info_t all_machines_{};
  bool have_machines_ = false;
  Bytes machines_frame_, robots_frame_;  // cached TCP frames (empty: encode again)
  std::map<std::pair<int, int>, std::array<double, 3>> poses_;
  std::set<std::pair<int, int>> known_robots_;
  std::map<std::tuple<std::string, int, int>, double> next_warning_;  // (kind, team, number) -> sim s
  bool crypto_on_[2] = {false, false};
  std::string key_[2];
  Bytes key_bytes_[2];
  uint64_t iv_counter_ = 0x5eedULL;
  double last_io_ = -1e9;
  long connections_ = 0;
  double next_beacon_ = 0, next_version_ = 0, next_stream_machines_ = 0, next_stream_robots_ = 0, next_stats_ = 0;
  int version_left_;
  uint64_t beacon_seq_ = 0;
  std::map<std::string, long> counts_;
  bool stats_dirty_ = false, final_stats_ = false;
  struct Limiter {
    bool logged = false;
    double last = 0;
    long suppressed = 0;
  };
  std::map<std::string, Limiter> limiter_;
};

}  // namespace rcll::gateway
