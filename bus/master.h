#pragma once
// The bus master: the clock and the barrier of the lockstep bus, and the game log writer.
// It admits nodes (join), publishes `tick k` with each node's packet count of tick k-1, waits
// until every live node said `done k`, writes tick k's messages to the log in canonical order
// with simulated timestamps, and declares silent nodes dead (wall-clock timeout).
// Scheduled kills and restarts (scenario `restarts`) happen at exact ticks.
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "rcll/bus_join_t.hpp"
#include "rcll/bus_packet_t.hpp"

namespace lcm { class LogFile; }

namespace rcll::bus {

struct ScheduledOutage {
  int node = 0;
  int64_t kill_tick = 0;      // the node takes no part from this tick on
  int64_t restart_tick = -1;  // the node takes part again from this tick (-1: never)
};

struct MasterOptions {
  std::vector<int> nodes;          // node ids expected at the start, ascending
  std::set<int> critical;          // the game cannot go on without these (sim, refbox)
  int tick_us = 100000;
  int64_t max_ticks = 0;           // hard stop (0: none)
  double dead_timeout_s = 10;      // wall seconds without done before a node is declared dead
  double join_timeout_s = 30;      // wall seconds to wait for the nodes to join
  bool realtime = false;           // pace ticks with the wall clock
  std::string log_path;            // game.lcmlog ("" = no log)
  std::vector<ScheduledOutage> outages;
  int restart_lead_ticks = 20;     // how early a scheduled restart is started (process mode)
};

struct MasterResult {
  int exit_code = 0;               // bus/exit_codes.h
  int64_t ticks = 0;               // ticks completed
  int64_t sim_time_us = 0;         // simulated time at the end
  std::string stop_reason;         // "stop requested by refbox", "max ticks", "sim died: ..."
  std::map<int, std::string> deaths;  // node -> why it was declared dead
  uint64_t log_events = 0;
};

class Master {
 public:
  /// `rx` receives joins and packets from the nodes, `tx` carries the ticks to them (two udpm
  /// groups in a game; the same memq instance in-process).
  Master(lcm::LCM& rx, lcm::LCM& tx, MasterOptions opts);
  ~Master();

  /// Hooks for the supervisor (process mode) or the in-process runner.
  std::function<void(int node)> on_kill;     // a scheduled kill is due now
  std::function<void(int node)> on_restart;  // start the node again (it will join)
  std::function<void(int64_t tick, int64_t time_us)> on_progress;  // after each tick
  /// Asked while waiting: a non-empty answer means the node's process is gone (reason).
  std::function<std::string(int node)> process_gone;

  /// Event API (in-process): call pump() after LCM handlers ran; true when something advanced.
  bool pump();
  bool finished() const { return finished_; }
  /// Blocking loop (process mode).
  MasterResult run();
  /// Declares a node dead now (e.g. its process exited).
  void declare_dead(int node, const std::string& reason);
  MasterResult result() const { return result_; }

 private:
  void on_join(const lcm::ReceiveBuffer* rbuf, const std::string& chan);
  void on_packet(const lcm::ReceiveBuffer* rbuf, const std::string& chan);
  bool node_done(int node) const;
  void publish_tick(bool stop);
  void finish_tick();
  void check_timeouts();
  void stop_game(int exit_code, const std::string& reason);
  void write_log(int64_t tick, int64_t time_us);

  lcm::LCM& rx_;
  lcm::LCM& tx_;
  MasterOptions opts_;
  lcm::Subscription* sub_join_ = nullptr;
  lcm::Subscription* sub_pkt_ = nullptr;
  std::unique_ptr<lcm::LogFile> log_;

  enum class Stage { Joining, Running, Done } stage_ = Stage::Joining;
  std::set<int> joined_;            // join received and not consumed
  std::set<int> alive_;             // take part in the current tick
  std::map<int, int64_t> admit_at_; // node -> tick it becomes alive
  std::set<std::size_t> restart_called_;  // outages (index into opts_.outages) whose restart was started
  int64_t tick_ = -1;               // current tick (published, waiting for done)
  std::map<int, std::map<int, rcll::bus_packet_t>> packets_;  // current tick: sender -> index -> packet
  std::map<int, int32_t> last_counts_;  // packets per node of the previous tick
  std::vector<rcll::bus_packet_t> relay_;  // the previous tick's packets, relayed with the next tick
  bool stop_requested_ = false;
  std::string stop_requester_;
  bool finished_ = false;
  MasterResult result_;
  uint64_t eventnum_ = 0;
  std::chrono::steady_clock::time_point tick_started_, start_wall_, join_started_, last_process_check_;
};

}  // namespace rcll::bus
