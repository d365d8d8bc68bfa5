#include "bus/participant.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <sstream>

#include "bus/exit_codes.h"
#include "rcll/bus_join_t.hpp"

namespace rcll::bus {
namespace {
using Clock = std::chrono::steady_clock;  // liveness only, never logic
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int index_of(const rcll::bus_tick_t& t, int node) {
  for (int i = 0; i < t.nnodes; ++i)
    if (t.node_ids[static_cast<std::size_t>(i)] == node) return i;
  return -1;
}
}  // namespace

Participant::Participant(lcm::LCM& lcm, Node& node, ParticipantOptions opts)
    : lcm_(lcm), node_(node), opts_(std::move(opts)) {
  sub_tick_ = lcm_.subscribe(kChanTick, &Participant::on_tick, this);
  sub_pkt_ = lcm_.subscribe(kChanPacket, &Participant::on_packet, this);
  sub_tick_->setQueueCapacity(1000);
  sub_pkt_->setQueueCapacity(10000);
}

Participant::~Participant() {
  if (sub_tick_) lcm_.unsubscribe(sub_tick_);
  if (sub_pkt_) lcm_.unsubscribe(sub_pkt_);
}

void Participant::send_join() {
  rcll::bus_join_t j;
  j.node = static_cast<int16_t>(opts_.node_id);
  j.name = opts_.name;
  j.pid = static_cast<int32_t>(::getpid());
  lcm_.publish(kChanJoin, &j);
}

void Participant::on_tick(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  rcll::bus_tick_t t;
  if (t.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
  if (t.tick <= stepped_tick_) return;
  ticks_[t.tick] = std::move(t);
}

void Participant::on_packet(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  rcll::bus_packet_t p;
  if (p.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
  if (p.sender == opts_.node_id) return;
  if (p.tick + 1 <= stepped_tick_) return;  // consumed already
  int64_t tick = p.tick;
  int sender = p.sender, index = p.index;
  packets_[tick][sender][index] = std::move(p);
}

bool Participant::inputs_complete(const rcll::bus_tick_t& t) const {
  if (t.tick == 0) return true;
  auto it = packets_.find(t.tick - 1);
  for (int i = 0; i < t.nnodes; ++i) {
    int s = t.node_ids[static_cast<std::size_t>(i)];
    int n = t.packets[static_cast<std::size_t>(i)];
    if (s == opts_.node_id || n == 0) continue;
    if (it == packets_.end()) return false;
    auto ps = it->second.find(s);
    if (ps == it->second.end() || static_cast<int>(ps->second.size()) < n) return false;
    for (int k = 0; k < n; ++k)
      if (!ps->second.count(k)) return false;
  }
  return true;
}

std::string Participant::waiting_for() const {
  if (ticks_.empty()) return "waiting for tick " + std::to_string(stepped_tick_ + 1) + " from the master";
  const auto& t = ticks_.begin()->second;
  std::ostringstream os;
  os << "tick " << t.tick << ": missing packets of tick " << t.tick - 1 << " from";
  auto it = packets_.find(t.tick - 1);
  for (int i = 0; i < t.nnodes; ++i) {
    int s = t.node_ids[static_cast<std::size_t>(i)];
    int n = t.packets[static_cast<std::size_t>(i)];
    if (s == opts_.node_id || n == 0) continue;
    int have = 0;
    if (it != packets_.end() && it->second.count(s)) have = static_cast<int>(it->second.at(s).size());
    if (have < n) os << " " << domain::node_name(s) << " (expected " << n << ", got " << have << ")";
  }
  return os.str();
}

bool Participant::try_step() {
  if (finished_ || ticks_.empty()) return false;
  const rcll::bus_tick_t& t = ticks_.begin()->second;
  int idx = index_of(t, opts_.node_id);
  bool alive = idx >= 0 && t.alive[static_cast<std::size_t>(idx)];
  if (t.stop) {
    if (admitted_) node_.finish(last_ctx_);
    finished_ = true;
    return true;
  }
  if (!alive) {
    if (admitted_) {
      removed_ = true;
      finished_ = true;
      return true;
    }
    seen_tick_ = t.tick;
    stepped_tick_ = t.tick;
    packets_.erase(packets_.begin(), packets_.lower_bound(t.tick));
    ticks_.erase(ticks_.begin());
    return true;
  }
  if (!admitted_) {
    if (t.tick > 0 && seen_tick_ != t.tick - 1)
      throw BusError(kExitBusError, opts_.name + ": admitted at tick " + std::to_string(t.tick) +
                                        " without having heard tick " + std::to_string(t.tick - 1));
    admitted_ = true;
  }
  if (!inputs_complete(t)) return false;
  do_step(t);
  return true;
}

void Participant::do_step(const rcll::bus_tick_t& t) {
  const int64_t k = t.tick;
  std::vector<Message> inbox;
  auto pit = packets_.find(k - 1);
  if (k > 0 && pit != packets_.end()) {
    const double sent_s = static_cast<double>(t.time_us - opts_.tick_us) * 1e-6;
    for (int i = 0; i < t.nnodes; ++i) {
      int s = t.node_ids[static_cast<std::size_t>(i)];
      int n = t.packets[static_cast<std::size_t>(i)];
      if (s == opts_.node_id || n == 0) continue;
      auto& ps = pit->second[s];
      for (int pi = 0; pi < n; ++pi) {
        for (auto& m : ps[pi].msgs) {
          int fate = opts_.faults.fate(s, opts_.node_id, k - 1, m.seq, sent_s);
          if (fate < 0) continue;
          Message msg{static_cast<int16_t>(s), m.seq, k - 1, std::move(m.channel), std::move(m.data)};
          if (fate > 0)
            delayed_[k + fate].push_back(std::move(msg));
          else if (node_.wants(msg.channel))
            inbox.push_back(std::move(msg));
        }
      }
    }
  }
  auto dit = delayed_.find(k);
  if (dit != delayed_.end()) {
    for (auto& m : dit->second)
      if (node_.wants(m.channel)) inbox.push_back(std::move(m));
    delayed_.erase(dit);
    std::stable_sort(inbox.begin(), inbox.end(), [](const Message& a, const Message& b) {
      return std::tie(a.sender, a.sent_tick, a.seq) < std::tie(b.sender, b.sent_tick, b.seq);
    });
  }
  StepContext ctx;
  ctx.tick = k;
  ctx.time_us = t.time_us;
  ctx.tick_us = opts_.tick_us;
  outbox_.clear();
  node_.step(ctx, inbox, outbox_);
  last_ctx_ = ctx;
  publish_outputs(k);
  stepped_tick_ = k;
  packets_.erase(packets_.begin(), packets_.upper_bound(k - 1));
  ticks_.erase(ticks_.begin());
}

void Participant::publish_outputs(int64_t tick) {
  std::vector<rcll::bus_packet_t> pkts(1);
  std::size_t bytes = 0;
  for (auto& [chan, data] : outbox_.items()) {
    std::size_t sz = data.size() + chan.size() + 16;
    if (sz > kMaxPacketBytes)
      throw BusError(kExitInternal, opts_.name + ": message on " + chan + " is " + std::to_string(data.size()) +
                                        " bytes, more than a bus packet holds");
    if (bytes + sz > kMaxPacketBytes && !pkts.back().msgs.empty()) {
      pkts.emplace_back();
      bytes = 0;
    }
    rcll::bus_msg_t m;
    m.channel = chan;
    m.seq = seq_++;
    m.datalen = static_cast<int32_t>(data.size());
    m.data = std::move(data);
    pkts.back().msgs.push_back(std::move(m));
    bytes += sz;
  }
  for (std::size_t i = 0; i < pkts.size(); ++i) {
    auto& p = pkts[i];
    p.sender = static_cast<int16_t>(opts_.node_id);
    p.tick = tick;
    p.index = static_cast<int32_t>(i);
    p.last = i + 1 == pkts.size();
    p.npackets = p.last ? static_cast<int32_t>(pkts.size()) : 0;
    p.request_stop = p.last && outbox_.stop_requested();
    p.nmsgs = static_cast<int32_t>(p.msgs.size());
    if (lcm_.publish(kChanPacket, &p) != 0)
      throw BusError(kExitBusError, opts_.name + ": LCM publish failed at tick " + std::to_string(tick));
  }
}

int Participant::run() {
  send_join();
  auto last_join = Clock::now();
  auto last_progress = Clock::now();
  while (!finished_) {
    int r = lcm_.handleTimeout(50);
    if (r < 0) throw BusError(kExitBusError, opts_.name + ": LCM receive failed");
    bool progressed = false;
    while (try_step()) progressed = true;
    if (progressed) last_progress = Clock::now();
    if (!admitted_ && seconds_since(last_join) > 0.2) {
      send_join();
      last_join = Clock::now();
    }
    double idle = seconds_since(last_progress);
    if (!ticks_.empty() && admitted_ && idle > opts_.loss_timeout_s)
      throw BusError(kExitBusError, opts_.name + ": lost message: " + waiting_for() + " after " +
                                        std::to_string(static_cast<int>(idle)) + " s");
    if (idle > opts_.master_timeout_s)
      throw BusError(kExitBusError, opts_.name + ": the bus master is silent (" + waiting_for() + ") for " +
                                        std::to_string(static_cast<int>(idle)) + " s");
  }
  if (removed_) {
    std::cerr << opts_.name << ": the master declared this node dead at tick " << stepped_tick_ + 1 << "\n";
    return kExitComponentDied;
  }
  return kExitOk;
}

}  // namespace rcll::bus
