#pragma once
// A node's side of the lockstep bus: waits for `tick k` and for every packet the other nodes
// sent in tick k-1, hands the messages to the Node in canonical order (sender, seq) after
// network faults, runs its step and publishes the outputs, the last packet being its `done`.
//
// Event-driven: LCM handlers only buffer; try_step() does the work. run() drives it with a
// blocking loop (multi-process); the in-process runner calls try_step() from its own pump.
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bus/channels.h"
#include "bus/faults.h"
#include "bus/node.h"
#include "rcll/bus_packet_t.hpp"
#include "rcll/bus_tick_t.hpp"

namespace rcll::bus {

// The physical channels of the lockstep protocol (the table: bus/channels.h).
constexpr const char* kChanTick = channel::kTick.name;
constexpr const char* kChanPacket = channel::kPacket.name;
constexpr const char* kChanJoin = channel::kJoin.name;
/// Packets are cut well below LCM's 64 KB fragmentation limit (platform.md).
constexpr std::size_t kMaxPacketBytes = 48 * 1024;

/// The default bus URL of a game (inside the private namespace) and the URL of the group the
/// nodes send to the master on (the same host, port + 1; memq:// stays memq://).
extern const char* const kDefaultBusUrl;
std::string master_url(const std::string& bus_url);

class BusError : public std::runtime_error {
 public:
  BusError(int code, const std::string& what) : std::runtime_error(what), code_(code) {}
  int code() const { return code_; }
 private:
  int code_;
};

struct ParticipantOptions {
  int node_id = 0;
  std::string name;             // "agent-cyan-2"
  int tick_us = 100000;
  FaultConfig faults;
  double loss_timeout_s = 5;    // wall seconds to wait for a missing packet before failing
  double master_timeout_s = 30; // wall seconds without a tick before giving up on the master
};

class Participant {
 public:
  /// `rx` receives the master's ticks, `tx` carries joins and packets to the master
  /// (two udpm groups in a game; the same memq instance in-process).
  Participant(lcm::LCM& rx, lcm::LCM& tx, Node& node, ParticipantOptions opts);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// Announce ourselves to the master (sent again by run() until admitted).
  void send_join();
  /// Steps if the current tick's inputs are complete; true if a step ran.
  bool try_step();
  /// Blocking loop for a process: returns an exit code (bus/exit_codes.h).
  int run();

  bool finished() const { return finished_; }
  bool admitted() const { return admitted_; }
  int64_t last_stepped_tick() const { return stepped_tick_; }
  /// Human readable description of what the node waits for (for timeouts).
  std::string waiting_for() const;

 private:
  void on_tick(const lcm::ReceiveBuffer* rbuf, const std::string& chan);
  bool inputs_complete(int64_t tick) const;
  void do_step(std::map<int, rcll::bus_tick_t>& parts);
  void publish_outputs(int64_t tick);

  lcm::LCM& rx_;
  lcm::LCM& tx_;
  Node& node_;
  ParticipantOptions opts_;
  lcm::Subscription* sub_tick_ = nullptr;

  std::map<int64_t, std::map<int, rcll::bus_tick_t>> ticks_;  // tick -> part -> received part
  std::map<int64_t, std::vector<Message>> delayed_;  // delivery tick -> messages
  int64_t stepped_tick_ = -1;   // last tick processed (stepped or skipped)
  int64_t seen_tick_ = -1;
  bool admitted_ = false;
  bool finished_ = false;
  bool removed_ = false;        // master declared us not alive after we were
  int32_t seq_ = 0;
  int32_t view_seq_ = 0;        // log-only channels count apart: -1, -2, ...
  Outbox outbox_;
  StepContext last_ctx_;
};

}  // namespace rcll::bus
