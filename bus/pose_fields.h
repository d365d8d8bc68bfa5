#pragma once
// The pose fields every pose-carrying LCM message has (x, y in metres, ori in radians:
// beacon_t, robot_t, skill_command_t, skill_status_t, robot_pose_t, ...) as a domain::Pose2,
// both ways, so a node copies a pose in one line instead of three.
#include "domain/field.h"

namespace rcll::bus {

template <class Msg>
domain::Pose2 pose_of(const Msg& m) {
  return domain::Pose2{m.x, m.y, m.ori};
}

template <class Msg>
void set_pose(Msg& m, const domain::Pose2& p) {
  m.x = p.x;
  m.y = p.y;
  m.ori = p.ori;
}

}  // namespace rcll::bus
