#pragma once
// What a component implements to live on the lockstep bus: a step function over
// (tick, simulated time, the messages of the previous tick) -> messages of this tick.
// The same Node runs unchanged multi-process (udpm) and in-process (memq).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bus/channels.h"

namespace rcll::bus {

/// One application message, as delivered to a node.
struct Message {
  int16_t sender = 0;          // node id (0 sim, 1 refbox, 2..7 agents)
  int32_t seq = 0;             // sender's sequence number
  int64_t sent_tick = 0;       // tick in which it was sent
  std::string channel;         // logical channel, see lcmtypes/README.md
  std::vector<uint8_t> data;   // LCM encoding of the channel's type

  /// Decodes into an LCM type; false if the bytes are not a T (wrong type or corrupt).
  template <class T>
  bool decode(T& out) const {
    return out.decode(data.data(), 0, static_cast<int>(data.size())) == static_cast<int>(data.size());
  }
};

/// Log-only channels ("VIEW/..."): pictures for replays (what a robot does, where it drives).
/// No node subscribes to them; they are numbered apart (negative sequence numbers), so adding
/// them leaves the sequence numbers, and hence the seeded network faults, of the game's own
/// messages unchanged.
inline bool log_only_channel(const std::string& channel) { return channel.rfind("VIEW/", 0) == 0; }

/// Collects what a node publishes during one step.
class Outbox {
 public:
  template <class T>
  void publish(const std::string& channel, const T& msg) {
    std::vector<uint8_t> buf(static_cast<std::size_t>(msg.getEncodedSize()));
    msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
    items_.emplace_back(channel, std::move(buf));
  }
  /// Publishes on a channel of the table (bus/channels.h); msg must be the channel's type.
  template <class T>
  void publish(const Channel<T>& channel, const T& msg) {
    publish(std::string(channel.name), msg);
  }
  template <class T>
  void publish(const TeamChannel<T>& channel, domain::Team team, const T& msg) {
    publish(channel.name(team), msg);
  }
  void publish_raw(const std::string& channel, std::vector<uint8_t> data) {
    items_.emplace_back(channel, std::move(data));
  }
  /// Ask the master to end the game after this tick (the refbox does so at POST_GAME).
  void request_stop() { stop_ = true; }

  bool stop_requested() const { return stop_; }
  std::vector<std::pair<std::string, std::vector<uint8_t>>>& items() { return items_; }
  void clear() { items_.clear(); stop_ = false; }

 private:
  std::vector<std::pair<std::string, std::vector<uint8_t>>> items_;
  bool stop_ = false;
};

/// Time of a step. Simulated only: no logic reads the wall clock.
struct StepContext {
  int64_t tick = 0;      // k, from 0
  int64_t time_us = 0;   // simulated time at the start of tick k
  int tick_us = 100000;  // tick period
  double t() const { return static_cast<double>(time_us) * 1e-6; }  // seconds
  double dt() const { return static_cast<double>(tick_us) * 1e-6; }
};

class Node {
 public:
  virtual ~Node() = default;
  /// Runs one tick. `inbox` holds the messages other nodes sent in earlier ticks (normally
  /// tick k-1; later if the network delays them), in canonical order (sender, seq),
  /// filtered by wants().
  virtual void step(const StepContext& ctx, const std::vector<Message>& inbox, Outbox& out) = 0;
  /// Channel filter: messages on other channels are never delivered to this node.
  virtual bool wants(const std::string& channel) const { return true; }
  /// Called once when the game ends normally (after the last step).
  virtual void finish(const StepContext& ctx) {}
};

}  // namespace rcll::bus
