#include "refbox/refbox_node.h"

#include "bus/channels.h"
#include "refbox/game.h"

namespace rcll::refbox {
namespace {

std::optional<Team> channel_team(const std::string& ch, std::string& rest) {
  for (Team t : {Team::Cyan, Team::Magenta}) {
    std::string p = std::string(domain::to_string(t)) + "/";
    if (ch.compare(0, p.size(), p) == 0) {
      rest = ch.substr(p.size());
      return t;
    }
  }
  return std::nullopt;
}

/// The refbox on the bus: decodes the inbox into Inputs, steps the Game, publishes Outputs.
class RefboxNode : public bus::Node {
 public:
  explicit RefboxNode(Config c) : game_(std::move(c)) {}

  bool wants(const std::string& ch) const override {
    if (bus::channel::kMpsSensor.is(ch) || bus::channel::kReferee.is(ch) || bus::channel::kRobotMaintenance.is(ch)) return true;
    std::string rest;
    if (!channel_team(ch, rest)) return false;
    return rest == bus::channel::kBeacon.suffix || rest == bus::channel::kPrepareMachine.suffix || rest == bus::channel::kResetMachine.suffix ||
           rest == bus::channel::kMachineReport.suffix;
  }

  void step(const bus::StepContext& ctx, const std::vector<bus::Message>& inbox, bus::Outbox& out) override {
    Inputs in;
    for (const auto& m : inbox) {
      if (bus::channel::kMpsSensor.is(m.channel)) {
        rcll::mps_sensor_t s;
        if (m.decode(s)) in.sensors.push_back(s);
        else in.garbled.emplace_back(-1, "MPS_SENSOR from node " + std::to_string(m.sender));
        continue;
      }
      if (bus::channel::kReferee.is(m.channel)) {
        rcll::referee_command_t c;
        if (m.decode(c)) in.referee.push_back(c);
        else in.garbled.emplace_back(-1, "REFEREE from node " + std::to_string(m.sender));
        continue;
      }
      if (bus::channel::kRobotMaintenance.is(m.channel)) {
        rcll::robot_maintenance_t s;
        if (m.decode(s)) in.maintenance.push_back(s);
        else in.garbled.emplace_back(-1, "ROBOT_MAINTENANCE from node " + std::to_string(m.sender));
        continue;
      }
      std::string rest;
      auto t = channel_team(m.channel, rest);
      if (!t) continue;
      bool ok = true;
      if (rest == bus::channel::kBeacon.suffix) ok = decode_into(m, *t, in.beacons);
      else if (rest == bus::channel::kPrepareMachine.suffix) ok = decode_into(m, *t, in.prepares);
      else if (rest == bus::channel::kResetMachine.suffix) ok = decode_into(m, *t, in.resets);
      else if (rest == bus::channel::kMachineReport.suffix) ok = decode_into(m, *t, in.reports);
      if (!ok) in.garbled.emplace_back(static_cast<int>(*t), m.channel + " from node " + std::to_string(m.sender));
    }
    Outputs o = game_.step(in, ctx.t());
    for (const auto& p : o.pubs) std::visit([&](const auto& msg) { out.publish(p.channel, msg); }, p.msg);
    if (o.stop) out.request_stop();
  }

 private:
  template <class T>
  static bool decode_into(const bus::Message& m, Team t, std::vector<Inputs::FromTeam<T>>& v) {
    T msg;
    if (!m.decode(msg)) return false;
    v.push_back({t, msg});
    return true;
  }
  Game game_;
};

}  // namespace

void validate_config(const domain::Scenario& scenario) { (void)read_config(scenario); }

std::unique_ptr<bus::Node> make_node(const domain::Scenario& scenario, int) {
  return std::make_unique<RefboxNode>(read_config(scenario));
}

}  // namespace rcll::refbox
