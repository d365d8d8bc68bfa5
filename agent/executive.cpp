#include "agent/executive.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <mutex>

#include "domain/enum_names.h"
#include "domain/error.h"
#include "domain/geometry2d.h"

#include "agent/action_ctx.h"
#include "agent/executive_detail.h"
#include "agent/goal_classes.h"
#include "agent/lock_names.h"
#include "agent/pddl/action_model.h"
#include "agent/pddl_bridge.h"
#include "agent/plan_library.h"
#include "bus/pose_fields.h"

namespace rcll::agent {

using namespace detail;
using MS = domain::MachineState;

namespace {
// The names in declaration order (action.h): the CX's action states, in records and logs.
constexpr const char* kActionStateNames[] = {
    "FORMULATED",          "PENDING",          "WAITING",         "RUNNING", "EXECUTION-SUCCEEDED", "EXECUTION-FAILED",
    "SENSED-EFFECTS-WAIT", "SENSED-EFFECTS-HOLD", "EFFECTS-APPLIED", "FINAL",   "FAILED"};
static_assert(std::size(kActionStateNames) == static_cast<std::size_t>(ActionState::Failed) + 1);
}  // namespace

const char* to_string(ActionState s) { return domain::name_at(kActionStateNames, s); }

std::shared_ptr<const pddl::ActionModel> action_model_for(const std::string& domain_file) {
  static std::mutex mu;
  static std::map<std::string, std::shared_ptr<const pddl::ActionModel>> cache;
  const std::string path = domain_file.empty() ? pddl::rcll_domain_path() : domain_file;
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(path);
  if (it != cache.end()) return it->second;
  auto m = std::make_shared<const pddl::ActionModel>(pddl::load_domain(path), pddl::rcll_model_config());
  for (const auto& [name, t] : action_types())
    for (const char* n : {"0", "1", "2", "3"}) {
      const std::string op = pddl_operator(name, {{"ring-pos", n[0] == '0' ? "1" : n}, {"complexity", n}});
      if (!m->has_action(op))
        throw domain::InputError(path + ": the domain has no operator '" + op + "', which the plan library's action '" +
                                 name + "' needs");
    }
  cache[path] = m;
  return m;
}

Executive::Executive(ExecConfig cfg, std::unique_ptr<LockService> locks)
    : cfg_(std::move(cfg)), model_(action_model_for(cfg_.domain_file)), locks_(std::move(locks)), rng_(cfg_.seed, std::string("agent/") + domain::to_lower(cfg_.team) + "/" + std::to_string(cfg_.robot)) {
  if (!locks_) {
    PeerLocks::Config lc;
    lc.team = static_cast<int8_t>(cfg_.team);
    lc.robot = cfg_.robot;
    lc.has_peers = cfg_.team_size > 1;
    locks_ = std::make_unique<PeerLocks>(lc);
  }
  if (!cfg_.layout.empty()) st_.geometry.update(cfg_.layout, cfg_.team);
}

std::string Executive::held_wp() const {
  auto f = st_.wm.find(Pred::Holding, 0, robot_name());
  return f ? f->name(1) : "";
}

double Executive::dist_factor(const std::string& place) const {
  auto p = st_.geometry.place(place, cfg_.robot);
  if (!p || !st_.pose_known) return 0.5;
  const double d = 1.0 - domain::geom::distance(st_.pose, p->pose) / 16.124;
  return std::clamp(d, 0.001, 1.0);
}

Ctx Executive::ctx(double now) const { return Ctx{*this, cfg_, st_, now, st_.refbox.game_time_now(now)}; }

bool Executive::goal_is_production(const Goal& g) const {
  const Goal* cur = &g;
  while (cur->parent) {
    const Goal* p = st_.goals.find(cur->parent);
    if (!p) break;
    cur = p;
  }
  return cur->cls == "PRODUCTION-MAINTAIN" || cur->cls == "MPS-HANDLING-MAINTAIN";
}

// ---------------------------------------------------------------------------------------------
// Inputs

void Executive::ingest(const Inputs& in, double now, Outputs& out) {
  const int8_t team = static_cast<int8_t>(cfg_.team);
  for (const auto& g : in.game_states) {
    st_.refbox.state = g.state;
    st_.refbox.phase = g.phase;
    st_.refbox.game_time = g.game_time;
    st_.refbox.game_time_at = now;
  }
  if (st_.refbox.phase != st_.last_phase) {
    if (st_.refbox.phase == game_state_t::PHASE_SETUP) {
      st_.wm.clear();
      locks_->flush();
    }
    st_.last_phase = st_.refbox.phase;
  }
  for (const auto& oi : in.order_infos) {
    st_.refbox.orders.clear();
    for (const auto& o : oi.orders) st_.refbox.orders[o.id] = o;
  }
  bool zones_changed = false;
  for (const auto& mi : in.machine_infos) {
    if (mi.team != team) continue;
    ++st_.machine_infos;
    for (const auto& m : mi.machines) {
      if (m.team != team) continue;
      MachineView& v = st_.refbox.machines[m.name];
      v.name = m.name;
      v.type = domain::machine_type_from_string(m.type);
      if (m.zone != v.zone || m.rotation != v.rotation) zones_changed = true;
      v.zone = m.zone;
      v.rotation = m.rotation;
      v.ring_colors.assign(m.ring_colors.begin(), m.ring_colors.end());
      const auto state = domain::machine_state_from_string(m.state);  // parsed once, here
      if (state != v.state) {
        v.state = state;
        v.state_since = now;
        if (state == MS::Broken) on_machine_broken(m.name, now);
      }
    }
  }
  if (zones_changed) {
    std::map<std::string, domain::MachinePlacement> pl;
    for (const auto& m : cfg_.layout) pl[m.name] = m;
    for (const auto& [n, v] : st_.refbox.machines) {
      auto z = domain::zone_from_code(v.zone);
      if (!z) continue;
      domain::MachinePlacement p;
      p.name = n;
      p.zone = *z;
      p.rotation = v.rotation;
      pl[n] = p;
    }
    std::vector<domain::MachinePlacement> list;
    for (auto& [n, p] : pl) list.push_back(p);
    st_.geometry.update(list, cfg_.team);
  }
  for (const auto& rr : in.report_infos)
    if (rr.team == team) st_.refbox.reported = std::set<std::string>(rr.reported_machines.begin(), rr.reported_machines.end());
  for (const auto& ri : in.ring_infos)
    for (int i = 0; i < ri.nrings; ++i) st_.refbox.ring_cost[ri.ring_colors[i]] = ri.raw_material[i];
  for (const auto& s : in.skill_status) {
    if (s.team != team || s.robot != cfg_.robot) continue;
    st_.pose = bus::pose_of(s);
    st_.pose_known = true;
    st_.skill = s;
    st_.skill_seen.clear();
    const std::size_t n = std::min({s.seen_machine.size(), s.seen_zone.size(), s.seen_rotation.size()});
    for (std::size_t k = 0; k < n; ++k) st_.skill_seen.push_back({s.seen_machine[k], s.seen_zone[k], s.seen_rotation[k]});
  }
  for (auto& u : st_.wm.sync_step(now, in.wm_updates)) out.wm_updates.push_back(std::move(u));
  (void)out;
}

// ---------------------------------------------------------------------------------------------
// Leaves: expand, commit, dispatch; resources

void Executive::leaf_transitions(double now, bool& changed) {
  Ctx c = ctx(now);
  bool production_dispatched = false;
  for (auto& [id, g] : st_.goals.goals()) {
    if (g.sub != SubType::Simple) continue;
    if (g.mode == GoalMode::Selected) {
      std::vector<Action> plan = expand_plan(g, c);
      std::string bad;
      for (const auto& a : plan)
        if (!model_->has_action(pddl_operator(a.name, a.params))) bad = pddl_operator(a.name, a.params);
      if (plan.empty() || !bad.empty()) {
        st_.goals.finish(id, GoalOutcome::Failed, plan.empty() ? "NO-PLAN" : "NO-PDDL-OPERATOR " + bad, now);
      } else {
        for (auto& a : plan) a.state_since = now;
        st_.plans[id] = std::move(plan);
        g.mode = GoalMode::Committed;  // EXPANDED, then simple-goal-commit
      }
      changed = true;
    }
    if (g.mode == GoalMode::Committed) {
      bool all = true;
      for (const auto& r : g.required) all &= std::find(g.acquired.begin(), g.acquired.end(), r) != g.acquired.end();
      if (all) {
        g.mode = GoalMode::Dispatched;
        g.dispatched_at = now;
        g.started = true;
        changed = true;
      }
    }
    if (g.mode == GoalMode::Dispatched && goal_is_production(g)) {
      const Goal* root = &g;
      while (root->parent) root = st_.goals.find(root->parent);
      if (root->cls == "PRODUCTION-MAINTAIN") production_dispatched = true;
    }
  }
  if (production_dispatched) {
    // reject rule 4: one production leaf per cycle
    for (auto& [id, g] : st_.goals.goals()) {
      if (g.mode != GoalMode::Formulated || g.parent == 0) continue;
      const Goal* root = &g;
      while (root->parent) root = st_.goals.find(root->parent);
      if (root->cls != "PRODUCTION-MAINTAIN") continue;
      g.mode = GoalMode::Retracted;
      g.outcome = GoalOutcome::Rejected;
      g.error = "OTHER-GOAL-DISPATCHED";
      changed = true;
    }
  }
}

void Executive::acquire_resources(double now, bool& changed) {
  for (auto& [id, g] : st_.goals.goals()) {
    if (g.mode != GoalMode::Committed || g.required.empty()) continue;
    std::vector<std::string> missing;
    for (const auto& r : g.required)
      if (std::find(g.acquired.begin(), g.acquired.end(), r) == g.acquired.end()) missing.push_back(r);
    if (missing.empty()) continue;
    if (g.meta["res-requested"] != "1") {
      bool reject = false;
      for (const auto& r : missing) {
        if (locks_->held_by_other(resource_lock(r)) || locks_->state(resource_lock(r)) == LockState::Acquired ||
            locks_->state(resource_lock(r)) == LockState::Pending)
          reject = true;
        for (const auto& [oid, o] : st_.goals.goals()) {
          if (oid == id) continue;
          if (std::find(o.acquired.begin(), o.acquired.end(), r) != o.acquired.end()) reject = true;
        }
      }
      if (reject) {
        st_.goals.finish(id, GoalOutcome::Rejected, "RESOURCE-LOCKED", now);
        changed = true;
        continue;
      }
      for (const auto& r : missing) locks_->request(resource_lock(r), now);
      g.meta["res-requested"] = "1";
      changed = true;
      continue;
    }
    bool rejected = false;
    for (const auto& r : missing) {
      LockState s = locks_->state(resource_lock(r));
      if (s == LockState::None) s = locks_->request(resource_lock(r), now);
      if (s == LockState::Acquired) {
        g.acquired.push_back(r);
        changed = true;
      } else if (s == LockState::Rejected) {
        rejected = true;
      }
    }
    if (rejected) {
      for (const auto& r : g.required) locks_->release(resource_lock(r), now);
      g.acquired.clear();
      g.meta.erase("res-requested");
      st_.goals.finish(id, GoalOutcome::Rejected, "RESOURCE-LOCKED", now);
      changed = true;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Actions

void Executive::set_state(Action& a, ActionState s, double now) {
  a.state = s;
  a.state_since = now;
}

void Executive::send_reset(Action& a, double now, Outputs& out) {
  reset_machine_t r{};
  r.team = static_cast<int8_t>(cfg_.team);
  r.machine = P(a.params, "m");
  out.resets.push_back(r);
  a.last_send = now;
}

int Executive::send_skill(int8_t skill, const Action& a, Outputs& out) {
  skill_command_t c{};
  c.team = static_cast<int8_t>(cfg_.team);
  c.robot = cfg_.robot;
  c.id = st_.next_skill_id++;
  c.skill = skill;
  c.machine = P(a.params, "m");
  const std::string side = P(a.params, "side");
  c.side = side == "OUTPUT" ? skill_command_t::SIDE_OUTPUT : skill_command_t::SIDE_INPUT;
  if (skill == skill_command_t::PUT_ON_CONVEYOR || skill == skill_command_t::PUT_ON_SLIDE) c.side = skill_command_t::SIDE_INPUT;
  c.slot = Pi(a.params, "slot");
  if (skill == skill_command_t::EXPLORE) {
    if (auto z = domain::zone_from_name(P(a.params, "zone"))) {
      c.x = z->cx();
      c.y = z->cy();
    }
  }
  if (skill == skill_command_t::MOVE_TO_POINT) {
    auto p = st_.geometry.place(P(a.params, "point"), cfg_.robot);
    if (p) bus::set_pose(c, p->pose);
  }
  out.skills.push_back(c);
  return c.id;
}

PddlView Executive::view_of(int goal_id, const Action& a, double now) const {
  static const std::set<pddl::Atom> none;
  const auto ga = st_.goal_atoms.find(goal_id);
  const Ctx c = ctx(now);
  return pddl_view(*model_, a, c, *locks_, ga == st_.goal_atoms.end() ? none : ga->second);
}

std::vector<std::string> Executive::not_executable(int goal_id, const Action& a, double now) const {
  Ctx c = ctx(now);
  std::vector<std::string> why;
  try {
    const PddlView v = view_of(goal_id, a, now);
    why = model_->check(v.action, v.state).unmet;
  } catch (const std::invalid_argument& e) {
    why.push_back(e.what());
  }
  // what the domain does not say: deliver inside the window (the DS needs a few seconds, a
  // delivery before the window scores nothing)
  if (a.name == "prepare-ds") {
    auto it = st_.refbox.orders.find(Pi(a.params, "order"));
    if (it != st_.refbox.orders.end() && c.game_time + 1.0 < it->second.delivery_period_begin)
      why.push_back("delivery window opens at " + std::to_string(it->second.delivery_period_begin));
  }
  return why;
}

bool Executive::executable(const Goal& g, const Action& a, double now, std::string* why) const {
  const std::vector<std::string> v = not_executable(g.id, a, now);
  if (why) {
    why->clear();
    for (const auto& x : v) *why += (why->empty() ? "" : " ") + x;
  }
  return v.empty();
}


std::vector<pddl::Literal> Executive::unconfirmed(const Goal& g, const Action& a, double now) const {
  try {
    const PddlView v = view_of(g.id, a, now);
    pddl::Effects e;
    e.sensed = a.sensed;
    return model_->unconfirmed(e, v.state);
  } catch (const std::invalid_argument&) {
    return a.sensed;  // cannot judge now: keep waiting (the 30 s timeout applies)
  }
}

std::vector<pddl::Literal> Executive::apply_effects(const Goal& g, const Action& a, double now) {
  FactStore& wm = st_.wm;
  const std::string m = P(a.params, "m"), w = P(a.params, "wp");
  // the domain's effects, in the state of now (re-grounded: e.g. an RS slide may have changed)
  std::vector<pddl::Literal> pending;
  try {
    const PddlView v = view_of(g.id, a, now);
    const pddl::Effects e = model_->effects(v.action, v.state);
    write_back(*model_, v, e, PddlSink{wm, st_.at_place, st_.entered_field, st_.goal_atoms[g.id]});
    if (model_->waits_for_sensed(v.action.name)) pending = model_->unconfirmed(e, v.state);
  } catch (const std::invalid_argument& e) {
    // the world changed so that the action can no longer be grounded (e.g. its order is gone):
    // it ran, but the domain cannot say what it did; the peers' facts and the sensors will
    std::fprintf(stderr, "agent R-%d: no effects for %s: %s\n", cfg_.robot, a.name.c_str(), e.what());
  }
  // the executive's own bookkeeping, outside the domain
  Ctx c = ctx(now);
  if (a.name == "fulfill-order") {
    auto it = st_.refbox.orders.find(Pi(a.params, "order"));
    if (it != st_.refbox.orders.end()) {
      const int n = c.delivered(it->second);
      const Val order = Val::number(P(a.params, "order"));
      wm.retract_all(Pred::Delivered, order);
      wm.assert_fact({Pred::Delivered, {order, std::max(n, a.baseline + 1)}});
    }
  } else if (a.name == "request-cs-mount-cap" || a.name == "request-cs-retrieve-cap" || a.name == "request-rs-mount-ring") {
    const std::string op = a.name == "request-cs-mount-cap" ? "MOUNT_CAP" : a.name == "request-cs-retrieve-cap" ? "RETRIEVE_CAP" : "RING";
    const Val pos = P(a.params, "ring-pos").empty() ? Val(0) : Val::number(P(a.params, "ring-pos"));
    const Val cost = P(a.params, "cost").empty() ? Val(0) : Val::number(P(a.params, "cost"));
    wm.assert_fact({Pred::MpsHandling, {m, op, Val::number(P(a.params, "color")), w, pos, cost}});
  } else if (a.name == "refill-shelf") {
    for (int slot = 0; slot < 3; ++slot) wm.retract({Pred::SpotFree, {m, Val::spot(slot)}});  // the whole shelf
  } else if (a.name == "explore-zone" && st_.skill.id == a.skill_id) {
    // exploration findings (synced): own machines in sight, with zone and rotation as seen
    for (const auto& x : st_.skill_seen) {
      if (x.machine.rfind(team_prefix() + "-", 0) != 0) continue;
      wm.set_only(Pred::Explored, x.machine, Fact{Pred::Explored, {x.machine, x.zone, x.rotation}});
    }
  }
  return pending;
}

void Executive::finish_action(Goal& g, Action& a, bool ok, const std::string& err, double now, Outputs& out) {
  if (ok) {
    set_state(a, ActionState::ExecSucceeded, now);
    a.sensed = apply_effects(g, a, now);
    if (!a.sensed.empty()) {
      set_state(a, ActionState::SensedEffectsWait, now);  // FINAL once the world shows them
      return;
    }
    set_state(a, ActionState::Final, now);
  } else {
    set_state(a, ActionState::Failed, now);
    a.error = err;
  }
  a.end = now;
  record_action(a, now, out);
}

void Executive::execute(Goal& g, std::vector<Action>& plan, Action& a, double now, Outputs& out) {
  const ActionType* t = find_action_type(a.name);
  if (!t || !t->step) {
    finish_action(g, a, false, "UNKNOWN-ACTION", now, out);
    return;
  }
  ActionCtx c{*this, g, plan, a, now, out};
  if (a.state == ActionState::SensedEffectsWait && !a.sensed.empty()) {
    // executed; FINAL once the refbox / lock service shows the sensed effects
    a.sensed = unconfirmed(g, a, now);
    if (a.sensed.empty()) {
      set_state(a, ActionState::Final, now);
      a.end = now;
      record_action(a, now, out);
    } else if (now - a.state_since > kActionTimeout) {
      std::string what;
      for (const auto& l : a.sensed) what += " " + l.str();
      finish_action(g, a, false, "SENSED-EFFECTS-TIMEOUT" + what, now, out);
    } else if (t->while_sensed) {
      t->while_sensed(c);
    }
    return;
  }
  t->step(c);
}

void Executive::run_actions(double now, Outputs& out) {
  const bool running = st_.refbox.state == game_state_t::STATE_RUNNING;
  std::vector<int> ids;
  for (const auto& [id, g] : st_.goals.goals())
    if (g.sub == SubType::Simple && g.mode == GoalMode::Dispatched) ids.push_back(id);
  for (int id : ids) {
    Goal* gp = st_.goals.find(id);
    if (!gp) continue;
    Goal& g = *gp;
    auto pit = st_.plans.find(id);
    if (pit == st_.plans.end()) {
      st_.goals.finish(id, GoalOutcome::Failed, "NO-PLAN", now);
      continue;
    }
    std::vector<Action>& plan = pit->second;
    const bool needs_running = goal_is_production(g) || g.cls == "EXPLORATION";
    for (int guard = 0; guard < 16; ++guard) {
      Action* cur = nullptr;
      for (auto& a : plan)
        if (a.state != ActionState::Final) {
          cur = &a;
          break;
        }
      if (!cur) {
        st_.goals.finish(id, GoalOutcome::Completed, "", now);
        break;
      }
      if (cur->state == ActionState::Failed) {
        st_.goals.finish(id, GoalOutcome::Failed, cur->name + " " + cur->error, now);
        break;
      }
      const bool skill_active = is_skill(*cur) && (cur->state == ActionState::Waiting || cur->state == ActionState::Running);
      if (g.meta.count("abort") && !skill_active) {
        if (cur->state != ActionState::Formulated) {
          cur->state = ActionState::Failed;
          cur->error = g.meta["abort"];
          cur->end = now;
          record_action(*cur, now, out);
        }
        st_.goals.finish(id, GoalOutcome::Failed, g.meta["abort"], now);
        break;
      }
      if (cur->state == ActionState::Formulated) {
        if (needs_running && !running) break;  // paused: select nothing new
        set_state(*cur, ActionState::Pending, now);
        cur->start = now;
      }
      // the 2019 agent's coordination latency between actions (off by default)
      if (cfg_.action_latency_s > 0 && cur->state == ActionState::Pending && now - cur->start < cfg_.action_latency_s - 1e-9)
        break;
      const ActionState before = cur->state;
      const int skill_sent = static_cast<int>(out.skills.size());
      execute(g, plan, *cur, now, out);
      if (cur->state != ActionState::Final && cur->state != ActionState::Failed && cur->state == before) break;
      if (static_cast<int>(out.skills.size()) != skill_sent && cur->state != ActionState::Final) break;
    }
  }
}

// ---------------------------------------------------------------------------------------------

Outputs Executive::step(const Inputs& in, double now) {
  Outputs out;
  if (!st_.started) {
    st_.started = true;
    st_.next_skill_id = static_cast<int>(now * 10) + 1;  // stays unique across restarts
    st_.rejoining = now > 1.0;                             // started mid-game: rebuild from peers
    st_.wm.configure(static_cast<int>(cfg_.team), cfg_.robot, 0.1, st_.rejoining);
  }
  ingest(in, now, out);
  if (!st_.skill.active) abort_for_inactive_robot();
  locks_->step(in.mutexes, now, out.mutexes);
  adopt_unknown_outputs(now);
  reconcile_gripper(now);
  maintain_roots(now);
  auto can_dispatch = [](const Goal& g) {
    for (const auto& r : g.required)
      if (std::find(g.acquired.begin(), g.acquired.end(), r) == g.acquired.end()) return false;
    return true;
  };
  for (int round = 0; round < 6; ++round) {
    bool changed = false;
    expand_roots(now);
    st_.goals.step(now, can_dispatch);
    leaf_transitions(now, changed);
    acquire_resources(now, changed);
    st_.goals.step(now, can_dispatch);
    run_actions(now, out);
    evaluate(now, out);
    release_retracted(now);
    st_.goals.step(now, can_dispatch);
    if (!changed && round > 1) break;
  }
  process_deferred_unlocks(now);
  report_machines(now, out);
  if (held_wp() != st_.held_seen) {
    st_.held_seen = held_wp();
    st_.held_since = now;
  }
  locks_->step({}, now, out.mutexes);
  for (auto& u : st_.wm.sync_step(now, {})) out.wm_updates.push_back(std::move(u));
  return out;
}

}  // namespace rcll::agent
