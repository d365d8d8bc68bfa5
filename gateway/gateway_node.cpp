#include "gateway/gateway_node.h"

#include <chrono>
#include <cstdio>

#include "domain/error.h"
#include "domain/report_records.h"
#include "bus/channels.h"
#include "gateway/gateway_node_impl.h"
#include "gateway/translate.h"
#include "rcll/report_event_t.hpp"

namespace rcll::gateway {
namespace {
namespace pb = google::protobuf;

// Lockstep: socket work at most every 10 ms of wall time. A lockstep game makes thousands of
// ticks per wall second; outside software needs the data, not a syscall per tick, and a few big
// writes cost the game far less than many small ones (scripts/bench-gateway). Realtime runs do it
// every tick.
constexpr double kIoPeriodWall = 0.010;
constexpr int kVersionBurst = 10;  // VersionInfo 10 times (refbox-protocol-2019.md)
constexpr std::size_t kMaxClientBacklog = 4 << 20;  // a TCP client that reads slower is dropped

double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string short_text(const pb::Message& m) {
  const std::string s = m.ShortDebugString();
  return clean_text(s, 300) + (s.size() > 300 ? "..." : "");  // never cut inside a character
}
}  // namespace

GatewayNode::GatewayNode(Config c, Sockets s) : cfg_(std::move(c)), sock_(s), version_left_(kVersionBurst) {
  if (sock_.tcp < 0) sock_ = open_sockets(cfg_);
  IoSink& sink = *this;
  writer_ = std::make_unique<SocketWriter>(kMaxClientBacklog);
  tcp_ = std::make_unique<TcpServer>(sock_.listeners(), cfg_.limits, sink, *writer_);
  udp_ = std::make_unique<UdpPeers>(cfg_, sock_, sink);
  wall_offset_ = wall_now();
  gs_.phase = rcll::game_state_t::PHASE_PRE_GAME;
  gs_.state = rcll::game_state_t::STATE_WAIT_START;
  std::fprintf(stderr, "gateway: TCP %s:%d%s, public peer %d->%d, cyan %d->%d, magenta %d->%d (%s)\n",
               cfg_.address.c_str(), cfg_.server_port, sock_.tcp6 >= 0 ? " and [::1]" : "", cfg_.public_peer.recv_port, cfg_.public_peer.send_port,
               cfg_.cyan_peer.recv_port, cfg_.cyan_peer.send_port, cfg_.magenta_peer.recv_port,
               cfg_.magenta_peer.send_port, cfg_.host_loopback ? "host loopback" : "this network namespace");
}

GatewayNode::~GatewayNode() {
  writer_.reset();  // sends what is queued, then stops; the server closes its clients after
  tcp_.reset();
  sock_.close_all();
}

// Called by the bus for every message of every tick: no allocation.
bool GatewayNode::wants(const std::string& ch) const {
  namespace c = bus::channel;
  static const std::set<std::string, std::less<>> wanted = [] {
    std::set<std::string, std::less<>> s = {c::kGameState.name, c::kOrderInfo.name, c::kRobotInfo.name,
                                            c::kAttention.name, c::kMachineInfoAll.name};
    for (auto t : {domain::Team::Cyan, domain::Team::Magenta})
      for (const std::string& n : {c::kMachineInfo.name(t), c::kRingInfo.name(t), c::kMachineReportInfo.name(t),
                                   c::kBeacon.name(t)})
        s.insert(n);
    return s;
  }();
  return wanted.count(ch) > 0;
}

void GatewayNode::step(const bus::StepContext& ctx, const std::vector<bus::Message>& inbox, bus::Outbox& out) {
  ctx_ = ctx;
  out_ = &out;
  // Realtime: simulated time runs with the wall clock; its offset is measured each step, so
  // epoch times stay true even after a wait before the start. Lockstep: the start time plus
  // simulated seconds.
  if (cfg_.realtime) wall_offset_ = wall_now() - sim();
  for (const auto& m : inbox) on_bus(m);
  const double now = mono_now();
  const bool io = cfg_.realtime || now - last_io_ >= kIoPeriodWall || waiting_for_referee();
  if (io) {
    last_io_ = now;
    io_turn(true);
  }
  periodic();
  if (io) io_turn(false);
  publish_stats(false);
  out_ = nullptr;
}

double GatewayNode::now_wall() const { return cfg_.realtime ? wall_now() : wall_of(sim()); }

bool GatewayNode::waiting_for_referee() const {
  return !cfg_.realtime && cfg_.referee_external && gs_.phase == rcll::game_state_t::PHASE_PRE_GAME;
}

// poll_only: read what came in (accepts, frames); else hand what is queued to the writer.
void GatewayNode::io_turn(bool poll_only) {
  if (!poll_only) {
    SocketWriter::Batch b;
    tcp_->flush(b);
    udp_->flush(b);
    writer_->submit(std::move(b));
    return;
  }
  tcp_->on_failures(writer_->take_failures());
  // Waiting for an outside referee in a lockstep run: give the controller time instead of
  // spinning through PRE_GAME ticks (the game time does not move before it starts anyway).
  const int timeout_ms = waiting_for_referee() ? 20 : 0;
  std::vector<pollfd> fds;
  udp_->add_pollfds(fds);
  const std::size_t tcp_first = fds.size();
  tcp_->add_pollfds(fds);
  if (::poll(fds.data(), fds.size(), timeout_ms) <= 0) return;
  udp_->handle(fds, 0);
  tcp_->handle(fds, tcp_first);
}

// ---- game log and counters ----

void GatewayNode::report(const std::string& section, const json& j) {
  if (!out_) return;
  rcll::report_event_t r{};
  r.section = section;
  r.t = sim();
  r.json = domain::dump_report(j);  // text from outside: never a throw
  out_->publish(bus::channel::kReport, r);
}

void GatewayNode::count(const std::string& k) {
  ++counts_[k];
  stats_dirty_ = true;
}

void GatewayNode::accepted(const std::string& via, const pb::Message& m) {
  const std::string type = m.GetDescriptor()->name();
  count("received." + type);
  report("gateway", json{{"t", sim()}, {"dir", "in"}, {"via", via}, {"type", type}, {"result", "accepted"},
                         {"msg", short_text(m)}});
}

// A refused input: counted always; logged (game log and stderr) at most once per wall second per
// kind, with the number suppressed since.
void GatewayNode::refused(const std::string& via, const std::string& kind, const std::string& detail) {
  count("rejected." + kind);
  auto& rl = limiter_[kind];
  const double now = mono_now();
  if (rl.logged && now - rl.last < 1.0) {
    ++rl.suppressed;
    return;
  }
  json j{{"t", sim()}, {"dir", "in"}, {"via", via}, {"result", "rejected"}, {"reason", kind}, {"detail", detail},
         {"count", counts_["rejected." + kind]}};
  if (rl.suppressed) j["suppressed"] = rl.suppressed;
  report("gateway", j);
  std::fprintf(stderr, "gateway: rejected (%s) from %s: %s%s\n", kind.c_str(), via.c_str(), detail.c_str(),
               rl.suppressed ? (" (" + std::to_string(rl.suppressed) + " more suppressed)").c_str() : "");
  rl.logged = true;
  rl.last = now;
  rl.suppressed = 0;
}

void GatewayNode::publish_stats(bool final) {
  if (!stats_dirty_ && !final) return;
  if (!final && sim() < next_stats_) return;
  json rec = json::object(), rej = json::object(), warned = json::object();
  for (const auto& [k, v] : counts_) {
    if (k.rfind("received.", 0) == 0) rec[k.substr(9)] = v;
    if (k.rfind("rejected.", 0) == 0) rej[k.substr(9)] = v;
    if (k.rfind("warned.", 0) == 0) warned[k.substr(7)] = v;
  }
  json j{{"t", sim()}, {"received", rec}, {"rejected", rej}, {"connections", connections_}};
  if (!warned.empty()) j["warned"] = warned;  // absent until a first warning: older reports read the same
  if (final)
    j["sent"] = json{{"tcp_frames", tcp_->frames_sent()}, {"udp_datagrams", writer_->datagrams_sent()}, {"final", true}};
  report("gateway_stats", j);
  stats_dirty_ = false;
  next_stats_ = sim() + 1.0;
}

void GatewayNode::connected(int id) {
  ++connections_;
  stats_dirty_ = true;
  report("gateway", json{{"t", sim()}, {"event", "connected"}, {"via", "tcp#" + std::to_string(id)}});
  greet(id);
}

void GatewayNode::disconnected(int id) {
  report("gateway", json{{"t", sim()}, {"event", "disconnected"}, {"via", "tcp#" + std::to_string(id)}});
}

// ---- team-peer crypto ----

Cipher GatewayNode::cipher_of(Channel c) const {
  const int t = c == Channel::TeamCyan ? 0 : c == Channel::TeamMagenta ? 1 : -1;
  return t >= 0 && crypto_on_[t] ? cfg_.cipher : Cipher::None;
}

void GatewayNode::update_crypto() {
  for (int t = 0; t < 2; ++t) {
    const PeerSpec& p = t == 0 ? cfg_.cyan_peer : cfg_.magenta_peer;
    const std::string name = t == 1 ? gs_.team_magenta : gs_.team_cyan;
    const std::string key = cfg_.key_of(name);
    const bool on = p.crypto && !key.empty();
    if (on == crypto_on_[t] && key == key_[t]) continue;
    crypto_on_[t] = on;
    key_[t] = key;
    key_bytes_[t] = on ? derive_key(key, cfg_.cipher) : Bytes{};
    udp_->set_crypto(t == 0 ? Channel::TeamCyan : Channel::TeamMagenta, on ? cfg_.cipher : Cipher::None, key);
    report("gateway", json{{"t", sim()}, {"event", "team peer crypto"}, {"team", t == 0 ? "cyan" : "magenta"},
                           {"team_name", name}, {"cipher", on ? cipher_name(cfg_.cipher) : "none"}});
  }
}

void validate_config(const domain::Scenario& s) {
  if (s.has_gateway()) (void)read_config(s);
}

std::unique_ptr<bus::Node> make_node(const domain::Scenario& s, Sockets sockets) {
  if (!s.has_gateway())
    throw domain::InputError(domain::format_location(s.file, 0, 0, "gateway", "the scenario has no gateway section"));
  Config c = read_config(s);
  try {
    return std::make_unique<GatewayNode>(c, sockets);
  } catch (const std::runtime_error& e) {
    throw domain::InputError(domain::format_location(s.file, 0, 0, "gateway", std::string(e.what()) +
                                                                              "; expected free loopback ports"));
  }
}

}  // namespace rcll::gateway
