#include "gateway/gateway_node.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "bus/channels.h"
#include "domain/error.h"
#include "gateway/frame.h"
#include "gateway/protocol.h"
#include "gateway/translate.h"
#include "rcll/report_event_t.hpp"

namespace rcll::gateway {
namespace {
using nlohmann::json;
namespace pb = google::protobuf;

constexpr double kGameStatePeriod = 1.0;     // net.clp: GameState 1 s (mirrored from the refbox)
constexpr double kBeaconPeriod = 1.0;        // refbox beacon on the public peer
constexpr double kVersionPeriod = 0.5;       // VersionInfo 0.5 s, 10 times
constexpr int kVersionBurst = 10;
constexpr double kStreamMachinePeriod = 0.25;  // MachineInfo (all 14) to controllers
constexpr double kStreamRobotPeriod = 0.25;    // RobotInfo (with pose) to controllers
constexpr std::size_t kMaxClientOutBytes = 4 << 20;  // a client that reads slower than this is dropped
constexpr std::size_t kReadPerStep = 64 * 1024;
constexpr int kDatagramsPerStep = 256;
constexpr double kIoPeriodWall = 0.002;       // lockstep: socket work at most every 2 ms of wall time
constexpr std::size_t kMaxQueuedDatagrams = 512;  // per peer between two I/O turns

double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
double mono_now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

struct Client {
  int fd = -1;
  int id = 0;
  StreamReader reader;
  std::vector<uint8_t> out;
  std::size_t out_pos = 0;
  double window = 0;  // wall second of the rate window
  int frames = 0;
};

std::string short_text(const pb::Message& m) {
  std::string s = m.ShortDebugString();
  if (s.size() > 300) s = s.substr(0, 300) + "...";
  return s;
}

std::string short_type(const pb::Message& m) { return m.GetDescriptor()->name(); }

class GatewayNode : public bus::Node {
 public:
  GatewayNode(Config c, Sockets s) : cfg_(std::move(c)), sock_(s) {
    if (sock_.tcp < 0) sock_ = open_sockets(cfg_);
    wall_offset_ = wall_now();
    gs_.phase = rcll::game_state_t::PHASE_PRE_GAME;
    gs_.state = rcll::game_state_t::STATE_WAIT_START;
    std::fprintf(stderr, "gateway: TCP %s:%d, public peer %d->%d, cyan %d->%d, magenta %d->%d (%s)\n",
                 cfg_.address.c_str(), cfg_.server_port, cfg_.public_peer.recv_port, cfg_.public_peer.send_port,
                 cfg_.cyan_peer.recv_port, cfg_.cyan_peer.send_port, cfg_.magenta_peer.recv_port,
                 cfg_.magenta_peer.send_port, cfg_.host_loopback ? "host loopback" : "this network namespace");
  }
  ~GatewayNode() override {
    for (auto& [id, c] : clients_) ::close(c.fd);
    sock_.close_all();
  }

  bool wants(const std::string& ch) const override {
    namespace c = bus::channel;
    return c::kGameState.is(ch) || c::kOrderInfo.is(ch) || c::kRobotInfo.is(ch) || c::kAttention.is(ch) ||
           c::kMachineInfoAll.is(ch) || c::kMachineInfo.is_any(ch) || c::kRingInfo.is_any(ch) ||
           c::kMachineReportInfo.is_any(ch) || c::kBeacon.is_any(ch);
  }

  void step(const bus::StepContext& ctx, const std::vector<bus::Message>& inbox, bus::Outbox& out) override {
    ctx_ = ctx;
    out_ = &out;
    // Realtime: simulated time runs with the wall clock; its offset is measured each step, so
    // epoch times stay true even after a wait before the start. Lockstep: the start time plus
    // simulated seconds.
    if (cfg_.realtime) wall_offset_ = wall_now() - sim();
    for (const auto& m : inbox) on_bus(m);
    // Socket work (poll, TCP flush, UDP sends) at most every kIoPeriodWall of wall time: a lockstep
    // run makes thousands of ticks per second, and outside software only needs the data, not a
    // syscall per tick. In realtime runs every tick does it.
    const double now = mono_now();
    const bool io = cfg_.realtime || now - last_io_ >= kIoPeriodWall || waiting_for_referee();
    if (io) {
      last_io_ = now;
      poll_io();
    }
    periodic();
    if (io) {
      flush_clients();
      flush_udp();
    }
    publish_stats(false);
    out_ = nullptr;
  }

 private:
  // ---- time ----
  double sim() const { return ctx_.t(); }
  double wall_of(double sim_s) const { return wall_offset_ + sim_s; }
  double now_wall() const { return cfg_.realtime ? wall_now() : wall_of(sim()); }

  // ---- log and counters ----
  void report(const std::string& section, const json& j) {
    if (!out_) return;
    rcll::report_event_t r{};
    r.section = section;
    r.t = sim();
    r.json = j.dump();
    out_->publish(bus::channel::kReport, r);
  }
  void count(const std::string& k) {
    ++counts_[k];
    stats_dirty_ = true;
  }
  void accepted(const std::string& via, const pb::Message& m) {
    count("received." + short_type(m));
    report("gateway", json{{"t", sim()}, {"dir", "in"}, {"via", via}, {"type", short_type(m)}, {"result", "accepted"},
                           {"msg", short_text(m)}});
  }
  // A refused input: counted always; logged (game log and stderr) at most once per wall second
  // per kind, with the number suppressed since.
  void rejected(const std::string& via, const std::string& kind, const std::string& detail) {
    count("rejected." + kind);
    auto& rl = limiter_[kind];
    double now = mono_now();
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
  void publish_stats(bool final) {
    if (!stats_dirty_ && !final) return;
    if (!final && sim() < next_stats_) return;
    json rec = json::object(), rej = json::object();
    for (const auto& [k, v] : counts_) {
      if (k.rfind("received.", 0) == 0) rec[k.substr(9)] = v;
      if (k.rfind("rejected.", 0) == 0) rej[k.substr(9)] = v;
    }
    json j{{"t", sim()}, {"received", rec}, {"rejected", rej}, {"connections", connections_}};
    if (final) j["sent"] = json{{"tcp_frames", sent_tcp_}, {"udp_datagrams", sent_udp_}, {"final", true}};
    report("gateway_stats", j);
    stats_dirty_ = false;
    next_stats_ = sim() + 1.0;
  }

  // ---- channels ----
  const PeerSpec& peer_of(Channel c) const {
    return c == Channel::Public ? cfg_.public_peer : c == Channel::TeamCyan ? cfg_.cyan_peer : cfg_.magenta_peer;
  }
  int fd_of(Channel c) const { return c == Channel::Public ? sock_.pub : c == Channel::TeamCyan ? sock_.cyan : sock_.magenta; }
  int team_of(Channel c) const { return c == Channel::TeamCyan ? 0 : c == Channel::TeamMagenta ? 1 : -1; }
  Cipher cipher_of(Channel c) const {
    int t = team_of(c);
    return t >= 0 && crypto_on_[t] ? cfg_.cipher : Cipher::None;
  }
  std::string team_name(int t) const { return t == 1 ? gs_.team_magenta : gs_.team_cyan; }

  void update_crypto() {
    for (int t = 0; t < 2; ++t) {
      const PeerSpec& p = t == 0 ? cfg_.cyan_peer : cfg_.magenta_peer;
      std::string key = cfg_.key_of(team_name(t));
      bool on = p.crypto && !key.empty();
      if (on != crypto_on_[t] || key != key_[t]) {
        crypto_on_[t] = on;
        key_[t] = key;
        key_bytes_[t] = on ? derive_key(key, cfg_.cipher) : std::vector<uint8_t>{};
        report("gateway", json{{"t", sim()}, {"event", "team peer crypto"}, {"team", t == 0 ? "cyan" : "magenta"},
                               {"team_name", team_name(t)}, {"cipher", on ? cipher_name(cfg_.cipher) : "none"}});
      }
    }
  }

  static std::vector<uint8_t> frame_of(const pb::Message& m, Cipher c = Cipher::None,
                                       const std::vector<uint8_t>& key = {}, uint64_t* ctr = nullptr) {
    uint16_t comp = 0, type = 0;
    comp_type_of(m.GetDescriptor(), comp, type);
    return encode_frame(comp, type, m.SerializeAsString(), c, key, ctr);
  }

  void send_tcp(const pb::Message& m) {
    if (clients_.empty()) return;
    send_tcp_frame(frame_of(m));
  }
  void send_tcp_frame(const std::vector<uint8_t>& f) {
    for (auto& [id, c] : clients_) {
      c.out.insert(c.out.end(), f.begin(), f.end());
      ++sent_tcp_;
    }
  }
  void send_tcp_one(Client& c, const pb::Message& m) {
    std::vector<uint8_t> f = frame_of(m);
    c.out.insert(c.out.end(), f.begin(), f.end());
    ++sent_tcp_;
  }

  // Datagrams wait in a per-peer queue until the next I/O turn, then go out with one sendmmsg.
  void send_udp_frame(Channel ch, const std::vector<uint8_t>& f) {
    auto& q = udp_queue_[static_cast<int>(ch)];
    if (q.size() >= kMaxQueuedDatagrams) {
      count("sent_dropped.queue_full");
      return;
    }
    q.push_back(f);
  }
  void flush_udp() {
    for (auto& [chi, q] : udp_queue_) {
      if (q.empty()) continue;
      const Channel ch = static_cast<Channel>(chi);
      sockaddr_in to{};
      to.sin_family = AF_INET;
      to.sin_port = htons(static_cast<uint16_t>(peer_of(ch).send_port));
      inet_pton(AF_INET, cfg_.address == "localhost" ? "127.0.0.1" : cfg_.address.c_str(), &to.sin_addr);
      std::vector<mmsghdr> hdr(q.size());
      std::vector<iovec> iov(q.size());
      for (std::size_t i = 0; i < q.size(); ++i) {
        iov[i] = {q[i].data(), q[i].size()};
        hdr[i] = {};
        hdr[i].msg_hdr.msg_name = &to;
        hdr[i].msg_hdr.msg_namelen = sizeof to;
        hdr[i].msg_hdr.msg_iov = &iov[i];
        hdr[i].msg_hdr.msg_iovlen = 1;
      }
      int n = ::sendmmsg(fd_of(ch), hdr.data(), static_cast<unsigned>(hdr.size()), MSG_DONTWAIT);
      if (n > 0) sent_udp_ += n;
      q.clear();
    }
  }
  bool waiting_for_referee() const {
    return !cfg_.realtime && cfg_.referee_external && gs_.phase == rcll::game_state_t::PHASE_PRE_GAME;
  }

  // Sends `m` on a peer, cut into several messages along its repeated field `field` when one
  // datagram would exceed 1024 bytes (MachineInfo, OrderInfo, RobotInfo).
  void send_udp(Channel ch, const pb::Message& m, const char* field = nullptr) {
    Cipher c = cipher_of(ch);
    int t = team_of(ch);
    static const std::vector<uint8_t> none;
    const auto& key = t >= 0 ? key_bytes_[t] : none;
    if (frame_bytes(m.ByteSizeLong(), c) <= kMaxDatagramBytes) {
      send_udp_frame(ch, frame_of(m, c, key, &iv_counter_));
      return;
    }
    const pb::FieldDescriptor* f = field ? m.GetDescriptor()->FindFieldByName(field) : nullptr;
    if (!f || !f->is_repeated() || f->cpp_type() != pb::FieldDescriptor::CPPTYPE_MESSAGE) {
      count("sent_dropped.oversize");
      return;
    }
    const pb::Reflection* r = m.GetReflection();
    std::unique_ptr<pb::Message> part(m.New());
    part->CopyFrom(m);
    r->ClearField(part.get(), f);
    const int n = r->FieldSize(m, f);
    int in_part = 0;
    for (int i = 0; i < n; ++i) {
      r->AddMessage(part.get(), f)->CopyFrom(r->GetRepeatedMessage(m, f, i));
      ++in_part;
      if (frame_bytes(part->ByteSizeLong(), c) <= kMaxDatagramBytes) continue;
      r->RemoveLast(part.get(), f);
      --in_part;
      if (in_part > 0) send_udp_frame(ch, frame_of(*part, c, key, &iv_counter_));
      r->ClearField(part.get(), f);
      in_part = 0;
      r->AddMessage(part.get(), f)->CopyFrom(r->GetRepeatedMessage(m, f, i));
      ++in_part;
      if (frame_bytes(part->ByteSizeLong(), c) > kMaxDatagramBytes) {  // one element alone is too big
        count("sent_dropped.oversize");
        r->ClearField(part.get(), f);
        in_part = 0;
      }
    }
    if (in_part > 0) send_udp_frame(ch, frame_of(*part, c, key, &iv_counter_));
  }

  // ---- the bus side ----
  void on_bus(const bus::Message& m) {
    if (m.sender == domain::kNodeGateway) return;
    if (bus::channel::kGameState.is(m.channel)) {
      rcll::game_state_t g;
      if (!m.decode(g)) return;
      bool names = g.team_cyan != gs_.team_cyan || g.team_magenta != gs_.team_magenta || !have_gs_;
      if (names || g.phase != gs_.phase) machines_frame_.clear(), robots_frame_.clear();
      gs_ = g;
      have_gs_ = true;
      if (names) update_crypto();
      auto p = to_pb(g);
      send_udp(Channel::Public, p);
      send_tcp(p);
      if (g.phase == rcll::game_state_t::PHASE_POST_GAME && !final_stats_) {
        final_stats_ = true;
        publish_stats(true);
      }
    } else if (bus::channel::kOrderInfo.is(m.channel)) {
      rcll::order_info_t o;
      if (!m.decode(o)) return;
      auto p = to_pb(o);
      send_udp(Channel::Public, p, "orders");
      send_tcp(p);
    } else if (bus::channel::kRobotInfo.is(m.channel)) {
      if (!m.decode(robots_)) return;
      robots_frame_.clear();
      for (auto& r : robots_.robots) {
        auto it = poses_.find({r.team, r.number});
        if (it != poses_.end()) {
          r.x = it->second[0];
          r.y = it->second[1];
          r.ori = it->second[2];
        }
      }
      send_udp(Channel::Public, to_pb(robots_, false, gs_, [this](double s) { return wall_of(s); }), "robots");
    } else if (bus::channel::kAttention.is(m.channel)) {
      rcll::attention_t a;
      if (m.decode(a)) send_tcp(to_pb(a));
    } else if (bus::channel::kMachineInfoAll.is(m.channel)) {
      if (m.decode(all_machines_)) have_machines_ = true;
      machines_frame_.clear();
    } else {
      bool magenta = m.channel.rfind("MAGENTA/", 0) == 0;
      Channel ch = magenta ? Channel::TeamMagenta : Channel::TeamCyan;
      std::string rest = m.channel.substr(magenta ? 8 : 5);
      if (rest == bus::channel::kMachineInfo.suffix) {
        rcll::machine_info_t mi;
        if (m.decode(mi)) send_udp(ch, to_pb(mi, false, gs_.phase), "machines");
      } else if (rest == bus::channel::kRingInfo.suffix) {
        rcll::ring_info_t ri;
        if (m.decode(ri)) send_udp(ch, to_pb(ri));
      } else if (rest == bus::channel::kMachineReportInfo.suffix) {
        rcll::machine_report_info_t ri;
        if (m.decode(ri)) send_udp(ch, to_pb(ri));
      } else if (rest == bus::channel::kBeacon.suffix) {
        rcll::beacon_t b;
        if (m.decode(b)) {
          poses_[{b.team, b.number}] = {b.x, b.y, b.ori};
          robots_frame_.clear();
          for (auto& r : robots_.robots)
            if (r.team == b.team && r.number == b.number) {
              r.x = b.x;
              r.y = b.y;
              r.ori = b.ori;
            }
        }
      }
    }
  }

  void periodic() {
    const double t = sim();
    auto due = [&](double& next, double period) {
      if (t < next) return false;
      next += period;
      if (next <= t) next = t + period;
      return true;
    };
    if (due(next_beacon_, kBeaconPeriod)) {
      llsf_msgs::BeaconSignal b;
      set_time(b.mutable_time(), now_wall());
      b.set_seq(beacon_seq_++);
      b.set_number(0);
      b.set_team_name("LLSF");
      b.set_peer_name("RefBox");
      send_udp(Channel::Public, b);
    }
    if (version_left_ > 0 && due(next_version_, kVersionPeriod)) {
      --version_left_;
      send_udp(Channel::Public, version());
    }
    if (!clients_.empty()) {
      // The frames are encoded again only when their content changed (4 Hz each, thousands of
      // times per wall second in a lockstep run).
      if (have_machines_ && due(next_stream_machines_, kStreamMachinePeriod)) {
        if (machines_frame_.empty()) machines_frame_ = frame_of(to_pb(all_machines_, true, gs_.phase));
        send_tcp_frame(machines_frame_);
      }
      if (due(next_stream_robots_, kStreamRobotPeriod)) {
        if (robots_frame_.empty() || cfg_.realtime)  // realtime: last_seen and pose times move with the clock
          robots_frame_ = frame_of(to_pb(robots_, true, gs_, [this](double s) { return wall_of(s); }));
        send_tcp_frame(robots_frame_);
      }
    }
  }

  static llsf_msgs::VersionInfo version() {
    llsf_msgs::VersionInfo v;
    v.set_version_major(2019);
    v.set_version_minor(0);
    v.set_version_micro(0);
    v.set_version_string("2019");
    return v;
  }

  // ---- sockets ----
  void poll_io() {
    // Waiting for an outside referee in a lockstep run: give the controller time instead of
    // spinning through PRE_GAME ticks (the game time does not move before it starts anyway).
    int timeout_ms = waiting_for_referee() ? 20 : 0;
    std::vector<pollfd> fds = {{sock_.tcp, POLLIN, 0}, {sock_.pub, POLLIN, 0}, {sock_.cyan, POLLIN, 0}, {sock_.magenta, POLLIN, 0}};
    for (auto& [id, c] : clients_) fds.push_back({c.fd, POLLIN, 0});
    if (::poll(fds.data(), fds.size(), timeout_ms) <= 0) return;
    if (fds[0].revents & POLLIN) accept_clients();
    if (fds[1].revents & POLLIN) read_peer(Channel::Public);
    if (fds[2].revents & POLLIN) read_peer(Channel::TeamCyan);
    if (fds[3].revents & POLLIN) read_peer(Channel::TeamMagenta);
    std::vector<int> gone;
    for (std::size_t i = 4; i < fds.size(); ++i) {
      if (!fds[i].revents) continue;
      for (auto& [id, c] : clients_)
        if (c.fd == fds[i].fd && !read_client(c)) gone.push_back(id);
    }
    for (int id : gone) drop_client(id);
  }

  void accept_clients() {
    for (int k = 0; k < 16; ++k) {
      sockaddr_in from{};
      socklen_t len = sizeof from;
      int fd = ::accept4(sock_.tcp, reinterpret_cast<sockaddr*>(&from), &len, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) return;
      int id = ++client_ids_;
      std::string via = "tcp#" + std::to_string(id);
      if (static_cast<int>(clients_.size()) >= cfg_.limits.max_connections) {
        ::close(fd);
        rejected(via, "too many connections",
                 "already " + std::to_string(clients_.size()) + " clients (gateway.limits.max_connections)");
        continue;
      }
      ++connections_;
      stats_dirty_ = true;
      Client& c = clients_[id];
      c.fd = fd;
      c.id = id;
      report("gateway", json{{"t", sim()}, {"event", "connected"}, {"via", via}});
      send_tcp_one(c, version());
      llsf_msgs::GameInfo gi;
      std::set<std::string> teams;
      for (const auto& [n, k] : cfg_.crypto_keys) teams.insert(n);
      for (const auto& n : {cfg_.team_cyan, cfg_.team_magenta})
        if (!n.empty()) teams.insert(n);
      for (const auto& n : teams) gi.add_known_teams(n);
      send_tcp_one(c, gi);
      send_tcp_one(c, to_pb(gs_));
    }
  }

  void drop_client(int id) {
    auto it = clients_.find(id);
    if (it == clients_.end()) return;
    ::close(it->second.fd);
    report("gateway", json{{"t", sim()}, {"event", "disconnected"}, {"via", "tcp#" + std::to_string(id)}});
    clients_.erase(it);
  }

  // false: the connection is to be closed
  bool read_client(Client& c) {
    const std::string via = "tcp#" + std::to_string(c.id);
    uint8_t buf[16384];
    std::size_t total = 0;
    while (total < kReadPerStep) {
      ssize_t n = ::recv(c.fd, buf, sizeof buf, MSG_DONTWAIT);
      if (n == 0) {
        if (c.reader.buffered() > 0 && c.reader.error() == FrameError::None)
          rejected(via, "truncated frame", std::to_string(c.reader.buffered()) + " bytes of an unfinished frame at close");
        return false;
      }
      if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) break;
        return false;
      }
      total += static_cast<std::size_t>(n);
      c.reader.feed(buf, static_cast<std::size_t>(n));
      Frame f;
      while (c.reader.next(f)) {
        double w = mono_now();
        if (w - c.window >= 1.0) {
          c.window = w;
          c.frames = 0;
        }
        if (++c.frames > cfg_.limits.max_frames_per_s) {
          rejected(via, "flood", "more than " + std::to_string(cfg_.limits.max_frames_per_s) + " frames/s on one connection");
          continue;
        }
        on_frame(Channel::Stream, via, f);
      }
      if (c.reader.error() != FrameError::None) {
        rejected(via, to_string(c.reader.error()),
                 "unrecoverable stream error; connection closed (payload limit " + std::to_string(kMaxStreamPayloadBytes) + " bytes)");
        return false;
      }
    }
    return true;
  }

  void flush_clients() {
    std::vector<int> gone;
    for (auto& [id, c] : clients_) {
      while (c.out_pos < c.out.size()) {
        ssize_t n = ::send(c.fd, c.out.data() + c.out_pos, c.out.size() - c.out_pos, MSG_DONTWAIT | MSG_NOSIGNAL);
        if (n <= 0) {
          if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) break;
          gone.push_back(id);
          break;
        }
        c.out_pos += static_cast<std::size_t>(n);
      }
      if (c.out_pos == c.out.size()) {
        c.out.clear();
        c.out_pos = 0;
      } else if (c.out.size() - c.out_pos > kMaxClientOutBytes) {
        rejected("tcp#" + std::to_string(id), "slow client", "more than 4 MB unread; connection closed");
        gone.push_back(id);
      }
    }
    for (int id : gone) drop_client(id);
  }

  void read_peer(Channel ch) {
    const PeerSpec& p = peer_of(ch);
    uint8_t buf[2048];
    auto& win = peer_window_[static_cast<int>(ch)];
    for (int k = 0; k < kDatagramsPerStep; ++k) {
      sockaddr_in from{};
      socklen_t len = sizeof from;
      ssize_t n = ::recvfrom(fd_of(ch), buf, sizeof buf, MSG_DONTWAIT | MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &len);
      if (n < 0) return;
      char ip[INET_ADDRSTRLEN] = "?";
      inet_ntop(AF_INET, &from.sin_addr, ip, sizeof ip);
      const int sport = ntohs(from.sin_port);
      const std::string via = std::string(to_string(ch)) + " " + ip + ":" + std::to_string(sport);
      // Self filter, as the upstream peer: our own datagrams (local address, our bound port).
      if (sport == p.recv_port && (ntohl(from.sin_addr.s_addr) >> 24) == 127) {
        count("ignored.self");
        continue;
      }
      const double w = mono_now();
      if (w - win.first >= 1.0) win = {w, 0};
      if (++win.second > cfg_.limits.max_datagrams_per_s) {
        rejected(via, "flood", "more than " + std::to_string(cfg_.limits.max_datagrams_per_s) + " datagrams/s on the " +
                                   to_string(ch) + " peer");
        continue;
      }
      if (static_cast<std::size_t>(n) > kMaxDatagramBytes) {
        rejected(via, "oversize", std::to_string(n) + " bytes (a datagram holds at most 1024)");
        continue;
      }
      Frame f;
      int t = team_of(ch);
      FrameError e = decode_datagram(buf, static_cast<std::size_t>(n), cipher_of(ch), t >= 0 ? key_[t] : std::string(), f);
      if (e != FrameError::None) {
        std::string detail = std::to_string(n) + " bytes";
        if (e == FrameError::WrongCipher)
          detail += cipher_of(ch) == Cipher::None ? ": encrypted datagram on a plain peer" : ": plain datagram on an encrypted team peer";
        rejected(via, to_string(e), detail);
        continue;
      }
      on_frame(ch, via, f);
    }
  }

  // ---- messages from outside ----
  void on_frame(Channel ch, const std::string& via, const Frame& f) {
    auto msg = Registry::instance().make(f.comp_id, f.msg_type);
    if (!msg) {
      rejected(via, "unknown message type",
               "(comp " + std::to_string(f.comp_id) + ", type " + std::to_string(f.msg_type) + ") is not a 2019 message");
      return;
    }
    if (!msg->ParsePartialFromString(f.protobuf) || !msg->IsInitialized()) {
      rejected(via, "bad protobuf",
               short_type(*msg) + ": " + std::to_string(f.protobuf.size()) + " bytes do not parse (missing required: " +
                   msg->InitializationErrorString() + ")");
      return;
    }
    const std::string name = msg->GetDescriptor()->full_name();
    std::string why = channel_refusal(name, ch);
    if (!why.empty()) {
      rejected(via, "wrong channel", short_type(*msg) + " on " + to_string(ch) + ": " + why);
      return;
    }
    std::string err;
    const int chan_team = team_of(ch);
    if (const auto* b = dynamic_cast<const llsf_msgs::BeaconSignal*>(msg.get())) {
      int team = b->has_team_color() ? static_cast<int>(b->team_color()) : chan_team;
      if (team < 0) {
        rejected(via, "bad beacon", "BeaconSignal without team_color on the public peer");
        return;
      }
      int bus_team = chan_team >= 0 ? chan_team : team;
      rcll::beacon_t bt;
      from_pb(*b, team, sim(), bt, err);
      if (!known_robots_.count({team, bt.number})) {
        known_robots_.insert({team, bt.number});
        version_left_ += kVersionBurst;
      }
      out_->publish(bus::channel::kBeacon.name(bus_team), bt);
      accepted(via, *msg);
    } else if (const auto* p = dynamic_cast<const llsf_msgs::PrepareMachine*>(msg.get())) {
      rcll::prepare_machine_t pm;
      from_pb(*p, pm, err);
      out_->publish(bus::channel::kPrepareMachine.name(chan_team), pm);
      accepted(via, *msg);
    } else if (const auto* r = dynamic_cast<const llsf_msgs::ResetMachine*>(msg.get())) {
      rcll::reset_machine_t rm;
      from_pb(*r, rm, err);
      out_->publish(bus::channel::kResetMachine.name(chan_team), rm);
      accepted(via, *msg);
    } else if (const auto* mr = dynamic_cast<const llsf_msgs::MachineReport*>(msg.get())) {
      rcll::machine_report_t rep;
      if (!from_pb(*mr, rep, err)) {
        rejected(via, "bad report", err);
        return;
      }
      int bus_team = chan_team >= 0 ? chan_team : static_cast<int>(mr->team_color());
      out_->publish(bus::channel::kMachineReport.name(bus_team), rep);
      accepted(via, *msg);
    } else {
      rcll::referee_command_t c;
      if (!controller_command(*msg, c, err)) {
        rejected(via, "wrong channel", err);
        return;
      }
      c.source = via;
      out_->publish(bus::channel::kReferee, c);
      accepted(via, *msg);
      if (c.command == rcll::referee_command_t::SET_GAME_PHASE) next_stats_ = 0;  // it may end the game: totals now
    }
  }

  const Config cfg_;
  Sockets sock_;
  bus::StepContext ctx_;
  bus::Outbox* out_ = nullptr;
  double wall_offset_ = 0;  // epoch seconds at simulated time 0
  rcll::game_state_t gs_{};
  bool have_gs_ = false;
  rcll::robot_info_t robots_{};
  rcll::machine_info_t all_machines_{};
  bool have_machines_ = false;
  std::vector<uint8_t> machines_frame_, robots_frame_;  // cached TCP frames ("" = encode again)
  std::map<std::pair<int, int>, std::array<double, 3>> poses_;
  std::set<std::pair<int, int>> known_robots_;
  bool crypto_on_[2] = {false, false};
  std::string key_[2];
  std::vector<uint8_t> key_bytes_[2];
  uint64_t iv_counter_ = 0x5eedULL;
  std::map<int, Client> clients_;
  std::map<int, std::vector<std::vector<uint8_t>>> udp_queue_;
  double last_io_ = -1e9;
  int client_ids_ = 0;
  long connections_ = 0;
  std::map<int, std::pair<double, int>> peer_window_;
  double next_beacon_ = 0, next_version_ = 0, next_stream_machines_ = 0, next_stream_robots_ = 0, next_stats_ = 0;
  int version_left_ = kVersionBurst;
  uint64_t beacon_seq_ = 0;
  long sent_tcp_ = 0, sent_udp_ = 0;
  std::map<std::string, long> counts_;
  bool stats_dirty_ = false, final_stats_ = false;
  struct Limiter {
    bool logged = false;
    double last = 0;
    long suppressed = 0;
  };
  std::map<std::string, Limiter> limiter_;
};

}  // namespace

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
