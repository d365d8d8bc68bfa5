// Frames from outside -> refbox inputs on the bus, each only on the channel the 2019 refbox
// accepts it on (protocol.h channel_refusal); everything else is refused and counted.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "bus/channels.h"
#include "gateway/gateway_node_impl.h"
#include "gateway/translate.h"

namespace rcll::gateway {
namespace {
namespace pb = google::protobuf;
constexpr int kVersionBurst = 10;  // VersionInfo 10 more times after a new robot's first beacon
constexpr double kMaxClockOffset = 3;  // s: the 2019 refbox warns above this (rules digest, beacons)
constexpr double kWarnEvery = 10;      // s: a warning again at most this often per robot and kind
constexpr size_t kMaxWarned = 256;     // (kind, team, number) keys remembered; beyond it no more warnings
domain::Team bus_team_of(int team) { return team == 1 ? domain::Team::Magenta : domain::Team::Cyan; }
int team_of(Channel c) { return c == Channel::TeamCyan ? 0 : c == Channel::TeamMagenta ? 1 : -1; }
}  // namespace

void GatewayNode::frame_in(Channel ch, const std::string& via, const Frame& f) {
  auto msg = Registry::instance().make(f.comp_id, f.msg_type);
  if (!msg) {
    refused(via, "unknown message type",
            "(comp " + std::to_string(f.comp_id) + ", type " + std::to_string(f.msg_type) + ") is not a 2019 message");
    return;
  }
  const std::string type = msg->GetDescriptor()->name();
  if (!msg->ParsePartialFromString(f.protobuf) || !msg->IsInitialized()) {
    refused(via, "bad protobuf",
            type + ": " + std::to_string(f.protobuf.size()) + " bytes do not parse (missing required: " +
                msg->InitializationErrorString() + ")");
    return;
  }
  if (const std::string no = bench_refusal(msg->GetDescriptor()->full_name()); !no.empty()) {
    refused(via, "not taken by the bench", type + ": " + no);
    return;
  }
  const std::string why = channel_refusal(msg->GetDescriptor()->full_name(), ch);
  if (!why.empty()) {
    refused(via, "wrong channel", type + " on " + to_string(ch) + ": " + why);
    return;
  }
  std::string err;
  const int chan_team = team_of(ch);
  if (const auto* b = dynamic_cast<const llsf_msgs::BeaconSignal*>(msg.get())) {
    on_beacon(via, chan_team, *b);
  } else if (const auto* p = dynamic_cast<const llsf_msgs::PrepareMachine*>(msg.get())) {
    rcll::prepare_machine_t pm;
    from_pb(*p, pm, err);
    out_->publish(bus::channel::kPrepareMachine, bus_team_of(chan_team), pm);
    accepted(via, *msg);
  } else if (const auto* r = dynamic_cast<const llsf_msgs::ResetMachine*>(msg.get())) {
    rcll::reset_machine_t rm;
    from_pb(*r, rm, err);
    out_->publish(bus::channel::kResetMachine, bus_team_of(chan_team), rm);
    accepted(via, *msg);
  } else if (const auto* mr = dynamic_cast<const llsf_msgs::MachineReport*>(msg.get())) {
    on_report(via, chan_team, *mr);
  } else {
    on_controller(via, *msg);
  }
}

// On a team peer the robot is the peer's team's; on the public peer the beacon's team_color.
void GatewayNode::on_beacon(const std::string& via, int chan_team, const llsf_msgs::BeaconSignal& b) {
  if (b.team_name() == "LLSF" && b.peer_name() == "RefBox") {
    warn(via, "another refbox", -1, 0, "Another refbox is sending beacons (" + via + ")");
    refused(via, "bad beacon", "a refbox's beacon (team LLSF, peer RefBox): another refbox on the network");
    return;
  }
  const int team = b.has_team_color() ? static_cast<int>(b.team_color()) : chan_team;
  if (team < 0) {
    refused(via, "bad beacon", "BeaconSignal without team_color on the public peer");
    return;
  }
  const int bus_team = chan_team >= 0 ? chan_team : team;
  beacon_warnings(via, team, b);
  rcll::beacon_t bt;
  std::string err;
  from_pb(b, team, sim(), bt, err);
  if (known_robots_.insert({team, bt.number}).second) version_left_ += kVersionBurst;
  out_->publish(bus::channel::kBeacon, bus_team_of(bus_team), bt);
  accepted(via, b);
}

// The 2019 refbox's other beacon warnings (robot number 0 is the refbox's own): a beacon without
// team colour, and a robot clock more than 3 s off the refbox's (realtime games only: in lockstep
// the game's epoch is the run's start plus simulated seconds, which no outside clock follows).
void GatewayNode::beacon_warnings(const std::string& via, int team, const llsf_msgs::BeaconSignal& b) {
  const int number = static_cast<int>(std::min<uint32_t>(b.number(), 1000000));
  const std::string who = "Robot " + clean_text(b.peer_name(), 64) + " of " + clean_text(b.team_name(), 64);
  if (!b.has_team_color()) warn(via, "no team colour", team, number, who + " sends beacons without team colour");
  if (!cfg_.realtime) return;
  const double offset = static_cast<double>(b.time().sec()) + b.time().nsec() * 1e-9 - now_wall();
  if (std::isfinite(offset) && std::fabs(offset) > kMaxClockOffset) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f", offset);
    warn(via, "clock offset", team, number, who + " has a clock offset of " + buf + " s (more than 3 s)");
  }
}

// An AttentionMessage from the gateway to the controllers (TCP), as the refbox sends its
// warnings, and a line in the game log; at most every kWarnEvery s per (kind, team, robot).
void GatewayNode::warn(const std::string& via, const std::string& kind, int team, int number, const std::string& text) {
  const auto key = std::make_tuple(kind, team, number);
  auto it = next_warning_.find(key);
  if (it == next_warning_.end()) {
    if (next_warning_.size() >= kMaxWarned) return;
    it = next_warning_.emplace(key, 0.0).first;
  }
  if (sim() < it->second) return;
  it->second = sim() + kWarnEvery;
  rcll::attention_t a;
  a.team = static_cast<int8_t>(team);
  a.message = text;
  a.time_to_show = 5;
  if (tcp_->has_clients()) tcp_->broadcast(frame_of(to_pb(a)));
  count("warned." + kind);
  report("gateway", json{{"t", sim()}, {"dir", "out"}, {"via", via}, {"type", "AttentionMessage"}, {"result", "warning"},
                         {"reason", kind}, {"msg", text}});
}

void GatewayNode::on_report(const std::string& via, int chan_team, const llsf_msgs::MachineReport& r) {
  rcll::machine_report_t rep;
  std::string err;
  if (!from_pb(r, rep, err)) {
    refused(via, "bad report", err);
    return;
  }
  const int bus_team = chan_team >= 0 ? chan_team : static_cast<int>(r.team_color());
  out_->publish(bus::channel::kMachineReport, bus_team_of(bus_team), rep);
  accepted(via, r);
}

void GatewayNode::on_controller(const std::string& via, const pb::Message& m) {
  rcll::referee_command_t c;
  std::string err;
  if (!controller_command(m, c, err)) {
    refused(via, "wrong channel", err);
    return;
  }
  c.source = via;
  out_->publish(bus::channel::kReferee, c);
  accepted(via, m);
  if (c.command == rcll::referee_command_t::SET_GAME_PHASE) next_stats_ = 0;  // it may end the game: totals now
}

}  // namespace rcll::gateway
