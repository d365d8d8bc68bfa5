#include "bus/master.h"

#include <cerrno>

#include <lcm/lcm-cpp.hpp>

#include <iostream>
#include <thread>

#include "bus/exit_codes.h"
#include "bus/lcm_subscribe.h"
#include "bus/participant.h"
#include "domain/scenario.h"
#include "rcll/bus_tick_t.hpp"

namespace rcll::bus {
namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

Master::Master(lcm::LCM& rx, lcm::LCM& tx, MasterOptions opts) : rx_(rx), tx_(tx), opts_(std::move(opts)) {
  sub_join_ = subscribe_member<Master, &Master::on_join>(rx_, kChanJoin, this);
  sub_pkt_ = subscribe_member<Master, &Master::on_packet>(rx_, kChanPacket, this);
  sub_join_->setQueueCapacity(1000);
  sub_pkt_->setQueueCapacity(10000);
  if (!opts_.log_path.empty()) {
    log_ = std::make_unique<lcm::LogFile>(opts_.log_path, "w");
    if (!log_->good()) throw BusError(kExitBadInput, "cannot write the game log " + opts_.log_path);
  }
  join_started_ = Clock::now();
}

Master::~Master() {
  if (sub_join_) rx_.unsubscribe(sub_join_);
  if (sub_pkt_) rx_.unsubscribe(sub_pkt_);
}

void Master::on_join(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  rcll::bus_join_t j;
  if (j.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
  bool known = std::find(opts_.nodes.begin(), opts_.nodes.end(), j.node) != opts_.nodes.end();
  if (!known) {
    std::cerr << "bus master: ignoring join of unexpected node " << j.node << " (" << j.name << ")\n";
    return;
  }
  if (alive_.count(j.node) || admit_at_.count(j.node)) return;  // repeated join
  joined_.insert(j.node);
  if (stage_ == Stage::Running) {
    // A restart: scheduled ones are admitted at their tick (the outage the node is in now: a
    // node may be down several times, one outage after the other); others two ticks from now.
    int64_t at = tick_ + 2;
    for (const auto& o : opts_.outages)
      if (o.node == j.node && o.kill_tick <= tick_ + 1 && o.restart_tick > tick_) {
        at = std::max<int64_t>(o.restart_tick, tick_ + 2);
        break;
      }
    admit_at_[j.node] = at;
  }
}

void Master::on_packet(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  rcll::bus_packet_t p;
  if (p.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
  if (stage_ != Stage::Running || p.tick != tick_ || !alive_.count(p.sender)) return;
  int sender = p.sender, index = p.index;
  packets_[sender][index] = std::move(p);
}

bool Master::node_done(int node) const {
  auto it = packets_.find(node);
  if (it == packets_.end() || it->second.empty()) return false;
  const auto& last = it->second.rbegin()->second;
  if (!last.last) return false;
  return static_cast<int>(it->second.size()) == last.npackets;
}

void Master::publish_tick(bool stop) {
  rcll::bus_tick_t head;
  head.tick = tick_;
  head.time_us = tick_ * opts_.tick_us;
  head.nnodes = static_cast<int16_t>(opts_.nodes.size());
  for (int n : opts_.nodes) {
    head.node_ids.push_back(static_cast<int16_t>(n));
    head.alive.push_back(alive_.count(n) > 0);
    auto it = last_counts_.find(n);
    head.packets.push_back(it == last_counts_.end() ? 0 : it->second);
  }
  head.stop = stop;
  // Cut the relayed packets into parts that stay below the datagram limit.
  std::vector<rcll::bus_tick_t> parts(1, head);
  std::size_t bytes = 0;
  if (!stop) {
    for (auto& p : relay_) {
      std::size_t sz = static_cast<std::size_t>(p.getEncodedSize());
      if (bytes + sz > kMaxPacketBytes && !parts.back().pkts.empty()) {
        parts.push_back(head);
        bytes = 0;
      }
      parts.back().pkts.push_back(std::move(p));
      bytes += sz;
    }
  }
  relay_.clear();
  if (opts_.realtime && !stop) std::this_thread::sleep_until(start_wall_ + std::chrono::microseconds(head.time_us));
  for (std::size_t i = 0; i < parts.size(); ++i) {
    parts[i].part = static_cast<int16_t>(i);
    parts[i].nparts = static_cast<int16_t>(parts.size());
    parts[i].npkts = static_cast<int32_t>(parts[i].pkts.size());
    if (tx_.publish(kChanTick, &parts[i]) != 0) throw BusError(kExitBusError, "bus master: LCM publish failed");
  }
  tick_started_ = Clock::now();
}

void Master::write_log(int64_t tick, int64_t time_us) {
  if (!log_) return;
  for (auto& [sender, pkts] : packets_) {
    for (auto& [index, p] : pkts) {
      for (auto& m : p.msgs) {
        lcm::LogEvent ev;
        ev.eventnum = static_cast<int64_t>(eventnum_++);
        ev.timestamp = time_us;
        ev.channel = m.channel;
        ev.datalen = m.datalen;
        ev.data = m.data.data();
        if (log_->writeEvent(&ev) != 0) throw BusError(kExitBusError, "bus master: writing the game log failed");
      }
    }
  }
  result_.log_events = eventnum_;
  (void)tick;
}

void Master::stop_game(int exit_code, const std::string& reason) {
  if (finished_) return;
  result_.exit_code = exit_code;
  result_.stop_reason = reason;
  ++tick_;
  publish_tick(true);
  finished_ = true;
  stage_ = Stage::Done;
  result_.ticks = tick_;
  result_.sim_time_us = tick_ * opts_.tick_us;
  if (log_) log_.reset();  // flush and close
}

void Master::finish_tick() {
  const int64_t k = tick_;
  write_log(k, k * opts_.tick_us);
  last_counts_.clear();
  relay_.clear();
  for (auto& [sender, pkts] : packets_) {
    last_counts_[sender] = static_cast<int32_t>(pkts.size());
    if (!pkts.empty() && pkts.rbegin()->second.request_stop && !stop_requested_) {
      stop_requested_ = true;
      stop_requester_ = domain::node_name(sender);
    }
    for (auto& [index, p] : pkts) relay_.push_back(std::move(p));
  }
  packets_.clear();
  if (on_progress) on_progress(k, k * opts_.tick_us);
  if (stop_requested_) return stop_game(kExitOk, "stop requested by " + stop_requester_);
  if (opts_.max_ticks > 0 && k + 1 >= opts_.max_ticks) return stop_game(kExitOk, "maximum game length reached");

  const int64_t next = k + 1;
  std::vector<int> killed;
  for (std::size_t oi = 0; oi < opts_.outages.size(); ++oi) {
    const auto& o = opts_.outages[oi];
    if (o.kill_tick == next && alive_.count(o.node)) {
      alive_.erase(o.node);
      last_counts_.erase(o.node);
      killed.push_back(o.node);
      // What it sent in its last tick still reaches the others.
    }
    // Start the process early so it has joined when its tick comes.
    if (o.restart_tick > 0 && next >= std::max(o.kill_tick + 1, o.restart_tick - opts_.restart_lead_ticks) &&
        !restart_called_.count(oi) && next > o.kill_tick) {
      restart_called_.insert(oi);
      if (on_restart) on_restart(o.node);
    }
    // The restarted node must have joined before tick restart_tick-1 goes out, so that it
    // hears every packet of that tick.
    if (o.restart_tick > 0 && next == o.restart_tick - 1 && !joined_.count(o.node) && !admit_at_.count(o.node)) {
      auto wait_start = Clock::now();
      while (!joined_.count(o.node) && !admit_at_.count(o.node)) {
        rx_.handleTimeout(20);
        if (seconds_since(wait_start) > opts_.join_timeout_s)
          return stop_game(kExitComponentDied, domain::node_name(o.node) + " did not rejoin after its restart");
      }
    }
  }
  for (auto it = admit_at_.begin(); it != admit_at_.end();) {
    if (it->second <= next) {
      alive_.insert(it->first);
      joined_.erase(it->first);
      it = admit_at_.erase(it);
    } else {
      ++it;
    }
  }
  tick_ = next;
  publish_tick(false);
  for (int n : killed)
    if (on_kill) on_kill(n);
}

void Master::declare_dead(int node, const std::string& reason) {
  if (!alive_.count(node) || finished_) return;
  alive_.erase(node);
  packets_.erase(node);
  result_.deaths[node] = reason;
  std::cerr << "bus master: " << domain::node_name(node) << " declared dead at tick " << tick_ << ": " << reason
            << "\n";
  if (opts_.critical.count(node))
    stop_game(kExitComponentDied, domain::node_name(node) + " died: " + reason);
}

void Master::check_timeouts() {
  if (stage_ == Stage::Joining) {
    if (seconds_since(join_started_) > opts_.join_timeout_s) {
      std::string missing;
      for (int n : opts_.nodes)
        if (!joined_.count(n)) missing += " " + domain::node_name(n);
      stage_ = Stage::Done;
      finished_ = true;
      result_.exit_code = kExitComponentDied;
      result_.stop_reason = "nodes did not join within " + std::to_string(static_cast<int>(opts_.join_timeout_s)) +
                            " s:" + missing;
    }
    return;
  }
  if (stage_ != Stage::Running) return;
  if (process_gone && seconds_since(last_process_check_) > 0.02) {
    last_process_check_ = Clock::now();
    std::vector<int> alive(alive_.begin(), alive_.end());
    for (int n : alive) {
      std::string why = process_gone(n);
      if (!why.empty()) declare_dead(n, why);
      if (finished_) return;
    }
  }
  if (seconds_since(tick_started_) > opts_.dead_timeout_s) {
    std::vector<int> alive(alive_.begin(), alive_.end());
    for (int n : alive)
      if (!node_done(n))
        declare_dead(n, "silent for " + std::to_string(static_cast<int>(opts_.dead_timeout_s)) + " s at tick " +
                            std::to_string(tick_));
  }
}

bool Master::pump() {
  if (finished_) return false;
  if (stage_ == Stage::Joining) {
    for (int n : opts_.nodes)
      if (!joined_.count(n)) return false;
    alive_ = joined_;
    joined_.clear();
    stage_ = Stage::Running;
    tick_ = 0;
    start_wall_ = Clock::now();
    publish_tick(false);
    return true;
  }
  for (int n : alive_)
    if (!node_done(n)) return false;
  finish_tick();
  return true;
}

MasterResult Master::run() {
  while (!finished_) {
    int r = rx_.handleTimeout(10);
    // A signal interrupting the wait is not a bus error: the owner's hooks (on_progress,
    // process_gone) see the signal and stop the game with their own code.
    if (r < 0 && errno != EINTR) throw BusError(kExitBusError, "bus master: LCM receive failed");
    while (pump()) {
    }
    check_timeouts();
  }
  return result_;
}

}  // namespace rcll::bus
