// Frames from outside -> refbox inputs on the bus, each only on the channel the 2019 refbox
// accepts it on (protocol.h channel_refusal); everything else is refused and counted.
#include "bus/channels.h"
#include "gateway/gateway_node_impl.h"
#include "gateway/translate.h"

namespace rcll::gateway {
namespace {
namespace pb = google::protobuf;
constexpr int kVersionBurst = 10;  // VersionInfo 10 more times after a new robot's first beacon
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
  const int team = b.has_team_color() ? static_cast<int>(b.team_color()) : chan_team;
  if (team < 0) {
    refused(via, "bad beacon", "BeaconSignal without team_color on the public peer");
    return;
  }
  const int bus_team = chan_team >= 0 ? chan_team : team;
  rcll::beacon_t bt;
  std::string err;
  from_pb(b, team, sim(), bt, err);
  if (known_robots_.insert({team, bt.number}).second) version_left_ += kVersionBurst;
  out_->publish(bus::channel::kBeacon, bus_team_of(bus_team), bt);
  accepted(via, b);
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
