#include "bus/participant.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <sstream>

#include "bus/exit_codes.h"
#include "bus/lcm_subscribe.h"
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

const char* const kDefaultBusUrl = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304";

std::string master_url(const std::string& url) {
  if (url.rfind("udpm://", 0) != 0) return url;
  std::size_t colon = url.find(':', 7);
  if (colon == std::string::npos) return url;
  std::size_t end = url.find_first_not_of("0123456789", colon + 1);
  int port = std::stoi(url.substr(colon + 1, end - colon - 1));
  return url.substr(0, colon + 1) + std::to_string(port + 1) + (end == std::string::npos ? "" : url.substr(end));
}

Participant::Participant(lcm::LCM& rx, lcm::LCM& tx, Node& node, ParticipantOptions opts)
    : rx_(rx), tx_(tx), node_(node), opts_(std::move(opts)) {
  sub_tick_ = subscribe_member<Participant, &Participant::on_tick>(rx_, kChanTick, this);
  sub_tick_->setQueueCapacity(10000);
}

Participant::~Participant() {
  if (sub_tick_) rx_.unsubscribe(sub_tick_);
}

void Participant::send_join() {
  rcll::bus_join_t j;
  j.node = static_cast<int16_t>(opts_.node_id);
  j.name = opts_.name;
  j.pid = static_cast<int32_t>(::getpid());
  tx_.publish(kChanJoin, &j);
}

void Participant::on_tick(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  rcll::bus_tick_t t;
  if (t.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
  if (t.tick <= stepped_tick_) return;
  int64_t k = t.tick;
  int part = t.part;
  ticks_[k][part] = std::move(t);
}

bool Participant::inputs_complete(int64_t tick) const {
  auto it = ticks_.find(tick);
  if (it == ticks_.end() || it->second.empty()) return false;
  int n = it->second.begin()->second.nparts;
  if (static_cast<int>(it->second.size()) != n) return false;
  for (int i = 0; i < n; ++i)
    if (!it->second.count(i)) return false;
  return true;
}

std::string Participant::waiting_for() const {
  if (ticks_.empty()) return "waiting for tick " + std::to_string(stepped_tick_ + 1) + " from the master";
  const auto& [k, parts] = *ticks_.begin();
  int n = parts.begin()->second.nparts;
  std::ostringstream os;
  os << "tick " << k << ": got " << parts.size() << " of " << n << " parts from the master (missing";
  for (int i = 0; i < n; ++i)
    if (!parts.count(i)) os << " " << i;
  os << ")";
  return os.str();
}

bool Participant::try_step() {
  if (finished_ || ticks_.empty()) return false;
  const int64_t k = ticks_.begin()->first;
  if (!inputs_complete(k)) return false;
  auto& parts = ticks_.begin()->second;
  const rcll::bus_tick_t& t = parts.begin()->second;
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
    seen_tick_ = k;
    stepped_tick_ = k;
    ticks_.erase(ticks_.begin());
    return true;
  }
  if (!admitted_) {
    if (k > 0 && seen_tick_ != k - 1)
      throw BusError(kExitBusError, opts_.name + ": admitted at tick " + std::to_string(k) +
                                        " without having heard tick " + std::to_string(k - 1));
    admitted_ = true;
  }
  do_step(parts);
  return true;
}

void Participant::do_step(std::map<int, rcll::bus_tick_t>& parts) {
  const rcll::bus_tick_t& head = parts.begin()->second;
  const int64_t k = head.tick;
  const int64_t time_us = head.time_us;
  std::vector<Message> inbox;
  const double sent_s = static_cast<double>(time_us - opts_.tick_us) * 1e-6;
  for (auto& [pi, part] : parts) {
    for (auto& p : part.pkts) {
      int s = p.sender;
      if (s == opts_.node_id) continue;
      for (auto& m : p.msgs) {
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
  ctx.time_us = time_us;
  ctx.tick_us = opts_.tick_us;
  outbox_.clear();
  node_.step(ctx, inbox, outbox_);
  last_ctx_ = ctx;
  publish_outputs(k);
  stepped_tick_ = k;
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
    m.seq = log_only_channel(chan) ? -1 - view_seq_++ : seq_++;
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
    if (tx_.publish(kChanPacket, &p) != 0)
      throw BusError(kExitBusError, opts_.name + ": LCM publish failed at tick " + std::to_string(tick));
  }
}

int Participant::run() {
  send_join();
  auto last_join = Clock::now();
  auto last_progress = Clock::now();
  while (!finished_) {
    int r = rx_.handleTimeout(50);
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
