#pragma once
// The channels of a game in one table, each tied to its LCM type (who sends what and how often:
// lcmtypes/README.md). Nodes name channels only through this table, never as string literals:
// `out.publish(channel::kWorldState, msg)` does not compile unless msg is a world_state_t, and
// `channel::kBeacon.name(team)` spells "CYAN/BEACON" or "MAGENTA/BEACON" in one place.
// (Drake's LcmSubscriberSystem::Make<Message>(channel) habit; style.md.)
#include <string>
#include <vector>

#include <rcll/attention_t.hpp>
#include <rcll/beacon_t.hpp>
#include <rcll/bus_join_t.hpp>
#include <rcll/bus_packet_t.hpp>
#include <rcll/bus_tick_t.hpp>
#include <rcll/game_state_t.hpp>
#include <rcll/machine_info_t.hpp>
#include <rcll/machine_report_info_t.hpp>
#include <rcll/machine_report_t.hpp>
#include <rcll/mps_command_t.hpp>
#include <rcll/mps_sensor_t.hpp>
#include <rcll/mutex_t.hpp>
#include <rcll/order_info_t.hpp>
#include <rcll/prepare_machine_t.hpp>
#include <rcll/referee_command_t.hpp>
#include <rcll/report_event_t.hpp>
#include <rcll/reset_machine_t.hpp>
#include <rcll/ring_info_t.hpp>
#include <rcll/robot_info_t.hpp>
#include <rcll/robot_maintenance_t.hpp>
#include <rcll/robot_path_t.hpp>
#include <rcll/robot_view_t.hpp>
#include <rcll/skill_command_t.hpp>
#include <rcll/skill_status_t.hpp>
#include <rcll/wm_update_t.hpp>
#include <rcll/world_state_t.hpp>

#include "domain/types.h"

namespace rcll::bus {

/// A channel of one name for the whole game ("GAME_STATE"), carrying messages of type Msg.
template <class Msg>
struct Channel {
  using Type = Msg;
  const char* name;
  bool is(const std::string& channel) const { return channel == name; }
};

/// A channel per team ("CYAN/BEACON", "MAGENTA/BEACON"), carrying messages of type Msg.
template <class Msg>
struct TeamChannel {
  using Type = Msg;
  const char* suffix;  // "BEACON"
  std::string name(domain::Team team) const { return std::string(domain::to_string(team)) + "/" + suffix; }
  /// team as on the wire: 0 cyan, 1 magenta.
  std::string name(int team) const { return name(team == 1 ? domain::Team::Magenta : domain::Team::Cyan); }
  bool is(const std::string& channel, domain::Team team) const { return channel == name(team); }
  /// True for this channel of either team.
  bool is_any(const std::string& channel) const {
    return is(channel, domain::Team::Cyan) || is(channel, domain::Team::Magenta);
  }
};

namespace channel {
// Bus control: the physical LCM channels of the lockstep protocol (bus/participant, bus/master).
inline constexpr Channel<rcll::bus_tick_t> kTick{"RCLL_TICK"};
inline constexpr Channel<rcll::bus_packet_t> kPacket{"RCLL_PKT"};
inline constexpr Channel<rcll::bus_join_t> kJoin{"RCLL_JOIN"};

// The game: logical channels inside bus_msg_t, stored under these names in the game log.
inline constexpr Channel<rcll::game_state_t> kGameState{"GAME_STATE"};
inline constexpr Channel<rcll::order_info_t> kOrderInfo{"ORDER_INFO"};
inline constexpr Channel<rcll::robot_info_t> kRobotInfo{"ROBOT_INFO"};
inline constexpr Channel<rcll::attention_t> kAttention{"ATTENTION"};
inline constexpr Channel<rcll::mps_command_t> kMpsCommand{"MPS_COMMAND"};
inline constexpr Channel<rcll::mps_sensor_t> kMpsSensor{"MPS_SENSOR"};
inline constexpr Channel<rcll::world_state_t> kWorldState{"WORLD_STATE"};
inline constexpr Channel<rcll::robot_maintenance_t> kRobotMaintenance{"ROBOT_MAINTENANCE"};
inline constexpr Channel<rcll::report_event_t> kReport{"REPORT"};
inline constexpr Channel<rcll::referee_command_t> kReferee{"REFEREE"};
inline constexpr Channel<rcll::machine_info_t> kMachineInfoAll{"MACHINE_INFO_ALL"};

inline constexpr TeamChannel<rcll::machine_info_t> kMachineInfo{"MACHINE_INFO"};
inline constexpr TeamChannel<rcll::ring_info_t> kRingInfo{"RING_INFO"};
inline constexpr TeamChannel<rcll::beacon_t> kBeacon{"BEACON"};
inline constexpr TeamChannel<rcll::prepare_machine_t> kPrepareMachine{"PREPARE_MACHINE"};
inline constexpr TeamChannel<rcll::reset_machine_t> kResetMachine{"RESET_MACHINE"};
inline constexpr TeamChannel<rcll::machine_report_t> kMachineReport{"MACHINE_REPORT"};
inline constexpr TeamChannel<rcll::machine_report_info_t> kMachineReportInfo{"MACHINE_REPORT_INFO"};
inline constexpr TeamChannel<rcll::wm_update_t> kWmUpdate{"WM_UPDATE"};
inline constexpr TeamChannel<rcll::mutex_t> kMutex{"MUTEX"};
inline constexpr TeamChannel<rcll::skill_command_t> kSkillCommand{"SKILL_COMMAND"};
inline constexpr TeamChannel<rcll::skill_status_t> kSkillStatus{"SKILL_STATUS"};

// Log only (bus::log_only_channel): pictures for replays, no node subscribes.
inline constexpr Channel<rcll::robot_view_t> kViewRobot{"VIEW/ROBOT"};
inline constexpr Channel<rcll::robot_path_t> kViewPath{"VIEW/PATH"};

/// One row of the table: the name ("<TEAM>/BEACON" for a team channel) and the LCM type name.
struct Row {
  std::string name;
  std::string type;
};
/// Every channel above, in the order listed (for tests and `lcm-spy`-like tools).
std::vector<Row> all();
}  // namespace channel

}  // namespace rcll::bus
