// The refbox's publications on the bus -> 2019 messages on the TCP stream and the peers
// (gateway/README.md "What goes where"). Each message is encoded once and the same bytes go to
// every TCP client and, when they fit a datagram, to the public peer; the controllers' 4 Hz
// MachineInfo and RobotInfo frames are encoded again only when their content changed; nothing is
// encoded for the TCP stream while no client is connected.
#include <set>

#include "bus/channels.h"
#include "gateway/gateway_node_impl.h"
#include "gateway/translate.h"

namespace rcll::gateway {
namespace {
namespace pb = google::protobuf;

constexpr double kBeaconPeriod = 1.0;          // refbox beacon on the public peer
constexpr double kVersionPeriod = 0.5;         // VersionInfo 0.5 s, 10 times
constexpr int kVersionBurst = 10;
constexpr double kStreamMachinePeriod = 0.25;  // MachineInfo (all 14) to controllers
constexpr double kStreamRobotPeriod = 0.25;    // RobotInfo (with pose) to controllers

llsf_msgs::VersionInfo version() {
  llsf_msgs::VersionInfo v;
  v.set_version_major(2019);
  v.set_version_minor(0);
  v.set_version_micro(0);
  v.set_version_string("2019");
  return v;
}

// Steps `next` by `period` once `t` reached it (no catching up after a gap).
bool due(double t, double& next, double period) {
  if (t < next) return false;
  next += period;
  if (next <= t) next = t + period;
  return true;
}
}  // namespace

GatewayNode::Bytes GatewayNode::frame_of(const pb::Message& m, Channel ch) {
  uint16_t comp = 0, type = 0;
  Registry::instance().ids_of(m.GetDescriptor(), comp, type);
  const Cipher c = cipher_of(ch);
  static const Bytes none;
  const Bytes& key = c == Cipher::None ? none : key_bytes_[ch == Channel::TeamMagenta ? 1 : 0];
  return encode_frame(comp, type, m.SerializeAsString(), c, key, &iv_counter_);
}

void GatewayNode::send_plain(const pb::Message& m, bool tcp, const char* split_field) {
  if (frame_bytes(m.ByteSizeLong(), Cipher::None) > kMaxDatagramBytes) {
    send_udp_split(Channel::Public, m, split_field);
    if (tcp && tcp_->has_clients()) tcp_->broadcast(frame_of(m));
    return;
  }
  Bytes f = frame_of(m);
  if (tcp && tcp_->has_clients()) tcp_->broadcast(f);
  udp_->queue(Channel::Public, std::move(f));
}

void GatewayNode::send_udp(Channel ch, const pb::Message& m, const char* split_field) {
  if (frame_bytes(m.ByteSizeLong(), cipher_of(ch)) <= kMaxDatagramBytes)
    udp_->queue(ch, frame_of(m, ch));
  else
    send_udp_split(ch, m, split_field);
}

// `m` cut into several messages along its repeated field `field` so that each datagram holds at
// most 1024 bytes (MachineInfo, OrderInfo, RobotInfo); an element too big alone is dropped, counted.
void GatewayNode::send_udp_split(Channel ch, const pb::Message& m, const char* field) {
  const Cipher c = cipher_of(ch);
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
    if (frame_bytes(part->ByteSizeLong(), c) <= kMaxDatagramBytes) {
      ++in_part;
      continue;
    }
    r->RemoveLast(part.get(), f);
    if (in_part > 0) udp_->queue(ch, frame_of(*part, ch));
    r->ClearField(part.get(), f);
    r->AddMessage(part.get(), f)->CopyFrom(r->GetRepeatedMessage(m, f, i));
    in_part = 1;
    if (frame_bytes(part->ByteSizeLong(), c) > kMaxDatagramBytes) {  // one element alone is too big
      count("sent_dropped.oversize");
      r->ClearField(part.get(), f);
      in_part = 0;
    }
  }
  if (in_part > 0) udp_->queue(ch, frame_of(*part, ch));
}

void GatewayNode::on_bus(const bus::Message& m) {
  if (m.sender == domain::kNodeGateway) return;
  namespace c = bus::channel;
  if (c::kGameState.is(m.channel)) {
    on_game_state(m);
  } else if (c::kOrderInfo.is(m.channel)) {
    rcll::order_info_t o;
    if (m.decode(o)) send_plain(to_pb(o), true, "orders");
  } else if (c::kRobotInfo.is(m.channel)) {
    on_robot_info(m);
  } else if (c::kAttention.is(m.channel)) {
    rcll::attention_t a;
    if (tcp_->has_clients() && m.decode(a)) tcp_->broadcast(frame_of(to_pb(a)));
  } else if (c::kMachineInfoAll.is(m.channel)) {
    if (m.decode(all_machines_)) have_machines_ = true;
    machines_frame_.clear();
  } else {
    on_team_channel(m);
  }
}

void GatewayNode::on_game_state(const bus::Message& m) {
  rcll::game_state_t g{};
  if (!m.decode(g)) return;
  const bool names = g.team_cyan != gs_.team_cyan || g.team_magenta != gs_.team_magenta || !have_gs_;
  if (names || g.phase != gs_.phase) machines_frame_.clear(), robots_frame_.clear();
  gs_ = g;
  have_gs_ = true;
  if (names) update_crypto();
  send_plain(to_pb(g), true);
  if (g.phase == rcll::game_state_t::PHASE_POST_GAME && !final_stats_) {
    final_stats_ = true;
    publish_stats(true);
  }
}

void GatewayNode::on_robot_info(const bus::Message& m) {
  if (!m.decode(robots_)) return;
  robots_frame_.clear();
  for (auto& r : robots_.robots) {
    auto it = poses_.find({r.team, r.number});
    if (it == poses_.end()) continue;
    r.x = it->second[0];
    r.y = it->second[1];
    r.ori = it->second[2];
  }
  send_udp(Channel::Public, to_pb(robots_, false, gs_, [this](double s) { return wall_of(s); }), "robots");
}

void GatewayNode::on_team_channel(const bus::Message& m) {
  namespace c = bus::channel;
  const auto of_team = [&](domain::Team t) {
    return c::kMachineInfo.is(m.channel, t) || c::kRingInfo.is(m.channel, t) ||
           c::kMachineReportInfo.is(m.channel, t) || c::kBeacon.is(m.channel, t);
  };
  const domain::Team team = of_team(domain::Team::Magenta) ? domain::Team::Magenta : domain::Team::Cyan;
  const Channel ch = team == domain::Team::Magenta ? Channel::TeamMagenta : Channel::TeamCyan;
  if (c::kMachineInfo.is(m.channel, team)) {
    rcll::machine_info_t mi;
    if (m.decode(mi)) send_udp(ch, to_pb(mi, false, gs_.phase), "machines");
  } else if (c::kRingInfo.is(m.channel, team)) {
    rcll::ring_info_t ri;
    if (m.decode(ri)) send_udp(ch, to_pb(ri));
  } else if (c::kMachineReportInfo.is(m.channel, team)) {
    rcll::machine_report_info_t ri;
    if (m.decode(ri)) send_udp(ch, to_pb(ri));
  } else if (c::kBeacon.is(m.channel, team)) {
    rcll::beacon_t b;
    if (!m.decode(b)) return;
    poses_[{b.team, b.number}] = {b.x, b.y, b.ori};
    for (auto& r : robots_.robots)
      if (r.team == b.team && r.number == b.number) {
        r.x = b.x;
        r.y = b.y;
        r.ori = b.ori;
        robots_frame_.clear();
      }
  }
}

void GatewayNode::periodic() {
  const double t = sim();
  if (due(t, next_beacon_, kBeaconPeriod)) {
    llsf_msgs::BeaconSignal b;
    set_time(b.mutable_time(), now_wall());
    b.set_seq(beacon_seq_++);
    b.set_number(0);
    b.set_team_name("LLSF");
    b.set_peer_name("RefBox");
    send_udp(Channel::Public, b);
  }
  if (version_left_ > 0 && due(t, next_version_, kVersionPeriod)) {
    --version_left_;
    send_udp(Channel::Public, version());
  }
  if (tcp_->has_clients()) stream_periodic();
}

// The controllers' 4 Hz streams; their frames are encoded again only when the content changed
// (a lockstep run makes thousands of ticks per wall second).
void GatewayNode::stream_periodic() {
  const double t = sim();
  if (have_machines_ && due(t, next_stream_machines_, kStreamMachinePeriod)) {
    if (machines_frame_.empty()) machines_frame_ = frame_of(to_pb(all_machines_, true, gs_.phase));
    tcp_->broadcast(machines_frame_);
  }
  if (due(t, next_stream_robots_, kStreamRobotPeriod)) {
    if (robots_frame_.empty() || cfg_.realtime)  // realtime: last_seen and pose times move with the clock
      robots_frame_ = frame_of(to_pb(robots_, true, gs_, [this](double s) { return wall_of(s); }));
    tcp_->broadcast(robots_frame_);
  }
}

// On connect, as the refbox: VersionInfo, GameInfo (known teams), the current GameState.
void GatewayNode::greet(int id) {
  tcp_->send_to(id, frame_of(version()));
  llsf_msgs::GameInfo gi;
  std::set<std::string> teams;
  for (const auto& [n, k] : cfg_.crypto_keys) teams.insert(n);
  for (const auto& n : {cfg_.team_cyan, cfg_.team_magenta})
    if (!n.empty()) teams.insert(n);
  for (const auto& n : teams) gi.add_known_teams(n);
  tcp_->send_to(id, frame_of(gi));
  tcp_->send_to(id, frame_of(to_pb(gs_)));
}

}  // namespace rcll::gateway
