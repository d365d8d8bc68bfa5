// The executive's world-model rules outside the goal lifecycle: a robot out of order, machine
// outputs nobody knows of, processes orphaned by a dead agent, the gripper sensor, broken
// machines, and the exploration reports. Members of Executive (executive.h).
#include <algorithm>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "agent/executive.h"
#include "agent/executive_detail.h"
#include "agent/goal_classes.h"
#include "agent/pddl/action_model.h"
#include "agent/pddl_bridge.h"
#include "domain/geometry2d.h"

namespace rcll::agent {

using namespace detail;
using MS = domain::MachineState;

// The robot is out of order (sim outage): production goals that still need it to move or
// handle something fail, so their locks and resources go to the peers; goals whose robot part
// is done (e.g. a DELIVER waiting for the DS) go on.
void Executive::abort_for_inactive_robot() {
  for (auto& [id, g] : st_.goals.goals()) {
    if (g.sub != SubType::Simple || g.mode != GoalMode::Dispatched || g.meta.count("abort") || !goal_is_production(g)) continue;
    auto it = st_.plans.find(id);
    if (it == st_.plans.end()) continue;
    for (const auto& a : it->second)
      if (a.state != ActionState::Final && is_skill(a)) {
        g.meta["abort"] = "ROBOT-INACTIVE";
        break;
      }
  }
}

// A machine that has been READY-AT-OUTPUT for a while with no workpiece we know of there (e.g.
// the robot that fetched it died before it could tell the team) gets an unknown workpiece at
// its output, so CLEAR-MPS takes it away; the digest's "create a wp" rule, done right.
void Executive::adopt_unknown_outputs(double now) {
  constexpr double kUnknownAfterS = 20;
  finish_orphaned_handling(now, kUnknownAfterS);
  for (const auto& [m, v] : st_.refbox.machines) {
    const std::string w = "WP-UNK-" + m;
    if (v.state != MS::ReadyAtOutput) {
      if (st_.wm.has({Pred::WpUsable, {w}}) && st_.wm.has({Pred::WpAt, {w, m, domain::Side::Output}})) forget_workpiece(st_.wm, w);
      continue;
    }
    if (v.type == domain::MachineType::DS || now - v.state_since < kUnknownAfterS || lock_taken(m)) continue;
    // the name is in use (e.g. held by the robot that just took it while the refbox still
    // says READY-AT-OUTPUT): adopting it again would make the model forget it is held
    if (st_.wm.has({Pred::WpUsable, {w}}) || st_.wm.find(Pred::WpAt, 1, m)) continue;
    st_.wm.assert_fact({Pred::WpUsable, {w}});
    st_.wm.assert_fact({Pred::WpAt, {w, m, domain::Side::Output}});
  }
}

// A machine process whose PROCESS-MPS goal died with its agent (killed after the prepare):
// the machine has been READY-AT-OUTPUT for a while, nobody holds its lock and the handling
// request is still there. The process has happened, so its domain effects (cs-retrieve-cap,
// cs-mount-cap, rs-mount-ring: the piece at the output, the cap buffered, the ring on, the
// slide used) are applied as the dead goal would have, with the prepare it had made.
void Executive::finish_orphaned_handling(double now, double after_s) {
  for (const auto& h : st_.wm.query(Pred::MpsHandling)) {
    const std::string& m = h.name(0);
    const MachineView* v = st_.refbox.machine(m);
    if (!v || v->state != MS::ReadyAtOutput || now - v->state_since < after_s || lock_taken(m)) continue;
    if (!st_.wm.has({Pred::WpAt, {h.obj(3), m, domain::Side::Input}})) continue;
    bool mine = false;  // a goal of ours on it is alive: not orphaned
    for (const auto& [id, g] : st_.goals.goals()) mine |= g.cls == "PROCESS-MPS" && g.mode <= GoalMode::Dispatched && g.params.count("m") && g.params.at("m") == m;
    if (mine) continue;
    Action a;
    const std::string& op = h.name(1);
    a.params = {{"m", m},
                {"wp", h.name(3)},
                {"color", std::to_string(h.num(2))},
                {"ring-pos", std::to_string(h.num(4))},
                {"cost", std::to_string(h.num(5))}};
    std::set<pddl::Atom> prepared;
    try {
      if (op == "RING") {
        a.name = "rs-mount-ring";
        prepared.insert(pddl::Atom{"rs-prepared-color", {m, pddl_ring(h.num(2))}});
      } else {
        a.name = op == "MOUNT_CAP" ? "cs-mount-cap" : "cs-retrieve-cap";
        prepared.insert(pddl::Atom{"cs-prepared-for", {m, op}});
      }
      PddlView view = pddl_view(*model_, a, ctx(now), *locks_, prepared);
      const pddl::Effects e = model_->effects(view.action, view.state);
      write_back(*model_, view, e, PddlSink{st_.wm, st_.at_place, st_.entered_field, prepared});
    } catch (const std::invalid_argument&) {
      // a handling the domain cannot express: leave it to the WP-UNK rule below
    }
    st_.wm.retract(h);
  }
}

bool Executive::all_own_machines_explored() const {
  std::set<std::string> explored;
  for (const auto& e : st_.wm.query(Pred::Explored)) explored.insert(e.name(0));
  for (const auto& [n, v] : st_.refbox.machines)
    if (!explored.count(n)) return false;
  return !st_.refbox.machines.empty();
}

// EXPLORATION: every second, the own machines found so far that the refbox has no report of yet
// (MACHINE_REPORT_INFO) go to it; its first report of a machine counts, so nothing is re-sent.
void Executive::report_machines(double now, Outputs& out) {
  if (st_.refbox.phase != game_state_t::PHASE_EXPLORATION || st_.refbox.state != game_state_t::STATE_RUNNING) return;
  if (st_.last_machine_report >= 0 && now - st_.last_machine_report < 1.0 - 1e-9) return;
  machine_report_t r{};
  r.team = static_cast<int8_t>(cfg_.team);
  for (const auto& e : st_.wm.query(Pred::Explored)) {
    if (st_.refbox.reported.count(e.name(0))) continue;
    r.machine.push_back(e.name(0));
    r.zone.push_back(e.num(1));
    r.rotation.push_back(e.num(2));
  }
  r.nentries = static_cast<int32_t>(r.machine.size());
  if (r.nentries == 0) return;
  out.machine_reports.push_back(r);
  st_.last_machine_report = now;
}

// The gripper sensor is the truth about the robot's own hand. A piece in the gripper the world
// model does not know is the one last known at the machine side the robot stands at (a get that
// finished while this agent was down), else it becomes WP-UNK-R-<n>, which DISCARD-UNKNOWN
// drops; a piece the model thinks held while the gripper has been empty for a while (it fell)
// is forgotten. Judged only while no skill of ours runs (gets and puts change the sensor
// before they report).
void Executive::reconcile_gripper(double now) {
  constexpr double kMismatchS = 3;
  const std::string held = held_wp();
  const bool mismatch = st_.pose_known && !skill_running(st_.plans) && st_.skill.holding != !held.empty();
  if (!mismatch) {
    st_.gripper_mismatch_since = -1;
    return;
  }
  if (st_.gripper_mismatch_since < 0) st_.gripper_mismatch_since = now;
  if (now - st_.gripper_mismatch_since < kMismatchS - 1e-9) return;
  if (held.empty()) {
    // most likely the piece last known at the machine side the robot stands at (e.g. a get
    // that finished while this agent was down): that one is in the gripper now
    for (const auto& a : st_.wm.query(Pred::WpAt)) {
      auto sp = st_.geometry.side_pose(a.name(1), domain::to_string(a.side(2)));
      if (!sp || domain::geom::distance(*sp, st_.pose) > kUnlockDistance) continue;
      st_.wm.retract(a);
      st_.wm.assert_fact({Pred::Holding, {robot_name(), a.obj(0)}});
      st_.gripper_mismatch_since = -1;
      return;
    }
    const std::string w = "WP-UNK-" + robot_name();
    st_.wm.assert_fact({Pred::WpUsable, {w}});
    st_.wm.assert_fact({Pred::Holding, {robot_name(), w}});  // no colours: none known
  } else {
    forget_workpiece(st_.wm, held);
  }
  st_.gripper_mismatch_since = -1;
}

void Executive::on_machine_broken(const std::string& m, double now) {
  // abort dispatched goals that still need the machine; reject goals not yet dispatched
  for (auto& [id, g] : st_.goals.goals()) {
    if (g.sub != SubType::Simple) continue;
    bool names_m = false;
    for (const auto& [k, v] : g.params) names_m |= v == m;
    if (g.mode == GoalMode::Dispatched) {
      auto it = st_.plans.find(id);
      if (it == st_.plans.end()) continue;
      for (const auto& a : it->second)
        if (a.state != ActionState::Final)
          for (const auto& [k, v] : a.params)
            if (v == m && a.name != "reset-mps") g.meta["abort"] = "MACHINE-BROKEN " + m;
    } else if (g.mode < GoalMode::Dispatched && names_m && g.cls != "RESET-MPS") {
      st_.goals.finish(id, GoalOutcome::Rejected, "MACHINE-BROKEN " + m, now);
    }
  }
  // the refbox resets the machine: whatever was there is gone
  for (Pred p : {Pred::MpsHandling, Pred::CsBuffered, Pred::RsFilledWith}) st_.wm.retract_all(p, m);
  st_.wm.retract({Pred::ResetMps, {m}});
  st_.wm.retract({Pred::KeepFree, {m}});
  std::vector<Obj> gone;
  const Obj mo(m);
  for (const auto& a : st_.wm.query(Pred::WpAt))
    if (a.obj(1) == mo) gone.push_back(a.obj(0));
  for (const auto& w : gone) forget_workpiece(st_.wm, w);
}

}  // namespace rcll::agent
