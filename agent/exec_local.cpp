// Executors of the local actions: waiting, the beacon, lock expiry and the world-model
// bookkeeping whose effects the domain (and Executive::apply_effects) write.
#include <rcll/beacon_t.hpp>

#include <cstdlib>

#include "agent/action_registry.h"
#include "agent/exec_config.h"
#include "agent/exec_state.h"
#include "agent/executive.h"
#include "agent/executive_detail.h"
#include "agent/executors.h"
#include "bus/pose_fields.h"

namespace rcll::agent::exec {

using namespace detail;

void wait(ActionCtx& c) {
  if (!c.ready()) return;
  if (c.a.state == ActionState::Pending) c.set_state(ActionState::Running);
  const double dur = c.p("duration").empty() ? 5.0 : std::atof(c.p("duration").c_str());
  if (c.now - c.a.state_since >= dur - 1e-9) c.finish(true);
}

void send_beacon(ActionCtx& c) {
  if (!c.ready()) return;
  ExecState& st = c.st();
  const ExecConfig& cfg = c.cfg();
  beacon_t b{};
  b.team = static_cast<int8_t>(cfg.team);
  b.number = cfg.robot;
  b.team_name = cfg.team_name;
  b.peer_name = c.ex.robot_name();
  b.seq = st.beacon_seq++;
  b.time = st.refbox.game_time_now(c.now);
  bus::set_pose(b, st.pose);
  for (const auto& [gid, og] : st.goals.goals())
    if (og.sub == SubType::Simple && og.mode == GoalMode::Dispatched && og.cls != "SEND-BEACON" && og.cls != "EXPIRE-LOCKS" &&
        c.ex.goal_is_production(og))
      b.task = og.cls + "#" + std::to_string(gid);
  c.out.beacons.push_back(b);
  c.finish(true);
}

void expire_locks(ActionCtx& c) {
  if (!c.ready()) return;
  c.locks().expire(c.now, kLockMaxAge);
  c.finish(true);
}

void local(ActionCtx& c) {
  if (c.ready()) c.finish(true);
}

}  // namespace rcll::agent::exec
