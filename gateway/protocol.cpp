#include "gateway/protocol.h"

#include <set>

#include "AttentionMessage.pb.h"
#include "BeaconSignal.pb.h"
#include "GameInfo.pb.h"
#include "GameState.pb.h"
#include "MachineCommands.pb.h"
#include "MachineInfo.pb.h"
#include "MachineInstructions.pb.h"
#include "MachineReport.pb.h"
#include "OrderInfo.pb.h"
#include "RingInfo.pb.h"
#include "RobotCommands.pb.h"
#include "RobotInfo.pb.h"
#include "SimTimeSync.pb.h"
#include "VersionInfo.pb.h"
#include "WorkpieceInfo.pb.h"

namespace rcll::gateway {

const char* to_string(Channel c) {
  switch (c) {
    case Channel::Stream: return "tcp";
    case Channel::Public: return "public";
    case Channel::TeamCyan: return "cyan";
    case Channel::TeamMagenta: return "magenta";
  }
  return "?";
}

bool comp_type_of(const google::protobuf::Descriptor* d, uint16_t& comp, uint16_t& type) {
  const auto* e = d->FindEnumTypeByName("CompType");
  if (!e) return false;
  const auto* c = e->FindValueByName("COMP_ID");
  const auto* t = e->FindValueByName("MSG_TYPE");
  if (!c || !t) return false;
  comp = static_cast<uint16_t>(c->number());
  type = static_cast<uint16_t>(t->number());
  return true;
}

const Registry& Registry::instance() {
  static const Registry r;
  return r;
}

Registry::Registry() {
  using namespace llsf_msgs;
  const google::protobuf::Message* all[] = {
      &BeaconSignal::default_instance(),     &AttentionMessage::default_instance(),
      &VersionInfo::default_instance(),      &LightSpec::default_instance(),
      &Machine::default_instance(),          &MachineInfo::default_instance(),
      &SetMachineState::default_instance(),  &MachineAddBase::default_instance(),
      &SetMachineLights::default_instance(), &GameState::default_instance(),
      &SetGameState::default_instance(),     &SetGamePhase::default_instance(),
      &RandomizeField::default_instance(),   &RobotInfo::default_instance(),
      &Robot::default_instance(),            &OrderInfo::default_instance(),
      &Order::default_instance(),            &SetOrderDelivered::default_instance(),
      &UnconfirmedDelivery::default_instance(), &ConfirmDelivery::default_instance(),
      &MachineReportEntry::default_instance(), &MachineReport::default_instance(),
      &MachineReportInfo::default_instance(), &GameInfo::default_instance(),
      &SetTeamName::default_instance(),      &SetRobotMaintenance::default_instance(),
      &PrepareMachine::default_instance(),   &ResetMachine::default_instance(),
      &RingInfo::default_instance(),         &Workpiece::default_instance(),
      &WorkpieceInfo::default_instance(),    &WorkpieceAddRing::default_instance(),
      &SimTimeSync::default_instance(),
  };
  for (const auto* m : all) {
    uint16_t c = 0, t = 0;
    if (!comp_type_of(m->GetDescriptor(), c, t)) continue;
    types_[{c, t}] = m;
    ids_[m->GetDescriptor()->full_name()] = {c, t};
  }
}

bool Registry::ids_of(const google::protobuf::Descriptor* d, uint16_t& comp, uint16_t& type) const {
  auto it = ids_.find(d->full_name());
  if (it == ids_.end()) return comp_type_of(d, comp, type);
  comp = it->second.first;
  type = it->second.second;
  return true;
}

std::unique_ptr<google::protobuf::Message> Registry::make(uint16_t comp, uint16_t type) const {
  auto it = types_.find({comp, type});
  if (it == types_.end()) return nullptr;
  return std::unique_ptr<google::protobuf::Message>(it->second->New());
}

std::string channel_refusal(const std::string& n, Channel c) {
  static const std::set<std::string> controller = {
      "llsf_msgs.SetTeamName",     "llsf_msgs.SetGameState",     "llsf_msgs.SetGamePhase",
      "llsf_msgs.RandomizeField",  "llsf_msgs.SetMachineState",  "llsf_msgs.MachineAddBase",
      "llsf_msgs.SetMachineLights", "llsf_msgs.SetOrderDelivered", "llsf_msgs.ConfirmDelivery",
      "llsf_msgs.SetRobotMaintenance"};
  const bool team = c == Channel::TeamCyan || c == Channel::TeamMagenta;
  if (controller.count(n)) return c == Channel::Stream ? "" : "illegal on a peer: controller messages only over TCP";
  if (n == "llsf_msgs.BeaconSignal") return c == Channel::Stream ? "beacons are accepted on the peers only" : "";
  if (n == "llsf_msgs.PrepareMachine" || n == "llsf_msgs.ResetMachine")
    return team ? "" : "accepted on the team's own (encrypted) peer only";
  if (n == "llsf_msgs.MachineReport") return "";  // any channel, the team comes from team_color
  return "not accepted by the refbox (it only sends this type)";
}

std::string bench_refusal(const std::string& n) {
  if (n == "llsf_msgs.Workpiece" || n == "llsf_msgs.WorkpieceAddRing")
    return "the bench's machines scan every workpiece themselves (the sim is the field): an outside scan would "
           "report a piece the sim does not have";
  if (n == "llsf_msgs.SimTimeSync") return "the bench's lockstep clock is the game's time: an outside simulator cannot set it";
  return "";
}

}  // namespace rcll::gateway
