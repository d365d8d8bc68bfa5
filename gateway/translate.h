#pragma once
// Between the bus (LCM types of lcmtypes/) and the 2019 protobuf messages. Pure functions.
// Times: `wall_of(sim_s)` maps a simulated run time onto the wall clock (the run's start time plus
// simulated seconds), so lockstep runs carry plausible epoch times too.
#include <functional>
#include <string>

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
#include "VersionInfo.pb.h"
#include "rcll/attention_t.hpp"
#include "rcll/beacon_t.hpp"
#include "rcll/game_state_t.hpp"
#include "rcll/machine_info_t.hpp"
#include "rcll/machine_report_info_t.hpp"
#include "rcll/machine_report_t.hpp"
#include "rcll/order_info_t.hpp"
#include "rcll/prepare_machine_t.hpp"
#include "rcll/referee_command_t.hpp"
#include "rcll/reset_machine_t.hpp"
#include "rcll/ring_info_t.hpp"
#include "rcll/robot_info_t.hpp"

namespace rcll::gateway {

void set_time(llsf_msgs::Time* t, double epoch_s);
double time_of(const llsf_msgs::Time& t);

llsf_msgs::GameState to_pb(const rcll::game_state_t& g);
llsf_msgs::OrderInfo to_pb(const rcll::order_info_t& o);
llsf_msgs::RingInfo to_pb(const rcll::ring_info_t& r);
llsf_msgs::MachineReportInfo to_pb(const rcll::machine_report_info_t& r);
llsf_msgs::AttentionMessage to_pb(const rcll::attention_t& a);
/// `restricted`: the controllers' view (lights, loaded_with); team peers get the team fields only.
/// `phase`: game_state_t PHASE_*; on team peers the state is "" outside PRODUCTION.
llsf_msgs::MachineInfo to_pb(const rcll::machine_info_t& m, bool restricted, int phase);
/// `with_pose`: TCP (0.25 s) yes, public peer no. Team names from the game state.
llsf_msgs::RobotInfo to_pb(const rcll::robot_info_t& r, bool with_pose, const rcll::game_state_t& gs,
                           const std::function<double(double)>& wall_of);

/// Inbound: false and `err` set if the message cannot be a refbox input (e.g. unknown machine type).
/// Text from outside made safe for the game log, JSON and the bus: at most `max` bytes, cut at a
/// character boundary; bytes that are not valid UTF-8 and control characters become '?'.
std::string clean_text(const std::string& s, std::size_t max);

bool from_pb(const llsf_msgs::BeaconSignal& b, int team, double sim_s, rcll::beacon_t& out, std::string& err);
bool from_pb(const llsf_msgs::PrepareMachine& p, rcll::prepare_machine_t& out, std::string& err);
bool from_pb(const llsf_msgs::ResetMachine& r, rcll::reset_machine_t& out, std::string& err);
bool from_pb(const llsf_msgs::MachineReport& r, rcll::machine_report_t& out, std::string& err);
/// The controller messages (type by name) -> a referee command.
bool controller_command(const google::protobuf::Message& m, rcll::referee_command_t& out, std::string& err);

}  // namespace rcll::gateway
