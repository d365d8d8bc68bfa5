#include "bus/channels.h"

namespace rcll::bus::channel {
namespace {
template <class M>
Row row(const Channel<M>& c) {
  return {c.name, M::getTypeName()};
}
template <class M>
Row row(const TeamChannel<M>& c) {
  return {std::string("<TEAM>/") + c.suffix, M::getTypeName()};
}
}  // namespace

std::vector<Row> all() {
  return {row(kTick),         row(kPacket),          row(kJoin),           row(kGameState),
          row(kOrderInfo),    row(kRobotInfo),       row(kAttention),      row(kMpsCommand),
          row(kMpsSensor),    row(kWorldState),      row(kRobotMaintenance), row(kReport),
          row(kReferee),      row(kMachineInfoAll),  row(kMachineInfo),    row(kRingInfo),
          row(kBeacon),       row(kPrepareMachine),  row(kResetMachine),   row(kMachineReport),
          row(kMachineReportInfo), row(kWmUpdate),   row(kMutex),          row(kSkillCommand),
          row(kSkillStatus),  row(kViewRobot),       row(kViewPath)};
}

}  // namespace rcll::bus::channel
