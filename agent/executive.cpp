#include "agent/executive.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "domain/error.h"

#include "agent/executive_detail.h"
#include "agent/goal_classes.h"
#include "agent/pddl/action_model.h"
#include "agent/pddl_bridge.h"
#include "agent/plan_library.h"

namespace rcll::agent {

using namespace detail;

const char* to_string(ActionState s) {
  switch (s) {
    case ActionState::Formulated: return "FORMULATED";
    case ActionState::Pending: return "PENDING";
    case ActionState::Waiting: return "WAITING";
    case ActionState::Running: return "RUNNING";
    case ActionState::ExecSucceeded: return "EXECUTION-SUCCEEDED";
    case ActionState::ExecFailed: return "EXECUTION-FAILED";
    case ActionState::SensedEffectsWait: return "SENSED-EFFECTS-WAIT";
    case ActionState::SensedEffectsHold: return "SENSED-EFFECTS-HOLD";
    case ActionState::EffectsApplied: return "EFFECTS-APPLIED";
    case ActionState::Final: return "FINAL";
    case ActionState::Failed: return "FAILED";
  }
  return "?";
}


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
  for (const auto& a : st_.wm.query("wp-held"))
    if (a.size() == 2 && a[1] == robot_name()) return a[0];
  return "";
}

double Executive::dist_factor(const std::string& place) const {
  auto p = st_.geometry.place(place, cfg_.robot);
  if (!p || !st_.pose_known) return 0.5;
  const double d = 1.0 - distance(st_.pose, p->pose) / 16.124;
  return std::clamp(d, 0.001, 1.0);
}

bool is_production_critical_class(const std::string& cls) {
  static const std::set<std::string> critical{"DELIVER",  "PRODUCE-C0",      "MOUNT-FIRST-RING", "MOUNT-NEXT-RING", "PRODUCE-CX",
                                              "FILL-CAP", "DISCARD-UNKNOWN", "WAIT",             "GO-WAIT"};
  return critical.count(cls) > 0;
}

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
      const std::string old = v.state;
      v.name = m.name;
      v.type = m.type;
      if (m.zone != v.zone || m.rotation != v.rotation) zones_changed = true;
      v.zone = m.zone;
      v.rotation = m.rotation;
      v.ring_colors.assign(m.ring_colors.begin(), m.ring_colors.end());
      if (m.state != old) {
        v.state = m.state;
        v.state_since = now;
        if (m.state == "BROKEN") on_machine_broken(m.name, now);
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
    st_.pose = domain::Pose2{s.x, s.y, s.ori};
    st_.pose_known = true;
    st_.holding_sensed = s.holding;
    st_.robot_active = s.active;
    st_.last_skill_status_id = s.id;
    st_.skill_status = s.status;
    st_.skill_reason = s.reason;
    st_.skill_error = s.error;
    st_.skill_seen.clear();
    const std::size_t n = std::min({s.seen_machine.size(), s.seen_zone.size(), s.seen_rotation.size()});
    for (std::size_t k = 0; k < n; ++k) st_.skill_seen.push_back({s.seen_machine[k], s.seen_zone[k], s.seen_rotation[k]});
  }
  for (auto& u : st_.wm.sync_step(now, in.wm_updates)) out.wm_updates.push_back(std::move(u));
  (void)out;
}

// ---------------------------------------------------------------------------------------------
// Goal formulation

void Executive::maintain_roots(double now) {
  std::set<std::string> roots;
  for (const auto& [id, g] : st_.goals.goals())
    if (g.parent == 0) roots.insert(g.cls);
  const int phase = st_.refbox.phase;
  const bool running = st_.refbox.state == game_state_t::STATE_RUNNING;
  const bool prod = phase == game_state_t::PHASE_PRODUCTION;
  auto maintain = [&](const char* cls, double freq, std::vector<std::string> req, bool retract_on_rejected) {
    if (roots.count(cls)) return;
    Goal g;
    g.cls = cls;
    g.type = GoalType::Maintain;
    g.sub = SubType::RunEndless;
    g.params["frequency"] = std::to_string(freq);
    if (retract_on_rejected) g.params["retract-on"] = "REJECTED";
    g.required = std::move(req);
    st_.goals.add(std::move(g), now);
  };
  maintain("BEACON-MAINTAIN", 1, {}, false);
  if (phase == game_state_t::PHASE_EXPLORATION || prod) maintain("LOCKEXPIRE-MAINTAIN", 5, {}, false);
  if (prod && !locks_->held_by_other("res:wp-spawn")) maintain("WP-SPAWN-MAINTAIN", 1, {"wp-spawn"}, true);
  if (prod && cfg_.refill_shelves && !locks_->held_by_other("res:refill-shelf")) maintain("REFILL-SHELF-MAINTAIN", 1, {"refill-shelf"}, true);
  if (prod && running && st_.entered_field) maintain("MPS-HANDLING-MAINTAIN", 1, {}, false);
  if (prod && running && st_.entered_field && st_.geometry.ready()) maintain("PRODUCTION-MAINTAIN", 1, {}, false);
  const bool expl = phase == game_state_t::PHASE_EXPLORATION;
  if (expl && running && st_.entered_field && !st_.exploration_done && !roots.count("EXPLORATION")) {
    Goal g;
    g.cls = "EXPLORATION";
    g.params["r"] = robot_name();
    st_.goals.add(std::move(g), now);
  }
  if (!expl)
    for (auto& [id, g] : st_.goals.goals())
      if (g.cls == "EXPLORATION" && g.mode == GoalMode::Dispatched && !g.meta.count("abort")) g.meta["abort"] = "EXPLORATION-OVER";
  if (!st_.entered_field && running && (prod || phase == game_state_t::PHASE_EXPLORATION) && !roots.count("ENTER-FIELD")) {
    Goal g;
    g.cls = "ENTER-FIELD";
    g.params["r"] = robot_name();
    st_.goals.add(std::move(g), now);
  }
  // root selection (simple-goal-select, goal-reasoner-select-root)
  for (auto& [id, g] : st_.goals.goals())
    if (g.parent == 0 && g.mode == GoalMode::Formulated) g.mode = GoalMode::Selected;
}

void Executive::expand_roots(double now) {
  std::vector<int> todo;
  for (const auto& [id, g] : st_.goals.goals())
    if (g.parent == 0 && g.sub == SubType::RunEndless && g.mode == GoalMode::Selected && st_.goals.children(id).empty())
      todo.push_back(id);
  Ctx c{*this, cfg_, st_, now, st_.refbox.game_time_now(now)};
  for (int id : todo) {
    const std::string cls = st_.goals.find(id)->cls;
    auto child = [&](const std::string& ccls, Params p, double prio = 0, std::vector<std::string> req = {}) {
      Goal g;
      g.cls = ccls;
      g.parent = id;
      g.params = std::move(p);
      g.priority = prio;
      g.required = std::move(req);
      st_.goals.add(std::move(g), now);
    };
    if (cls == "BEACON-MAINTAIN") child("SEND-BEACON", {});
    else if (cls == "LOCKEXPIRE-MAINTAIN") child("EXPIRE-LOCKS", {});
    else if (cls == "WP-SPAWN-MAINTAIN") {
      for (int r = 1; r <= cfg_.team_size; ++r) {
        const std::string rn = "R-" + std::to_string(r);
        bool has = false;
        for (const auto& a : st_.wm.query("spawned-for")) has |= a.size() == 2 && a[1] == rn;
        if (has) continue;
        char buf[32];
        std::snprintf(buf, sizeof buf, "WP-%c%d-%06llx", team_prefix()[0], r,
                      static_cast<unsigned long long>(rng_.next() & 0xffffff));
        child("SPAWN-WP", {{"robot", rn}, {"wp", buf}});
        break;
      }
    } else if (cls == "REFILL-SHELF-MAINTAIN") {
      for (const auto& cs : c.machines_of("CS"))
        if (c.shelf_slot(cs) < 0) {
          child("REFILL-SHELF", {{"mps", cs}});
          break;
        }
    } else if (cls == "MPS-HANDLING-MAINTAIN") {
      build_mps_handling(id, now);
    } else if (cls == "PRODUCTION-MAINTAIN") {
      if (st_.robot_active) build_production_tree(id, now);  // an inactive robot takes no production goals
    }
  }
}

void Executive::build_mps_handling(int root, double now) {
  Ctx c{*this, cfg_, st_, now, st_.refbox.game_time_now(now)};
  for (const auto& a : st_.wm.query("mps-handling")) {
    if (a.size() != 6) continue;
    const std::string& m = a[0];
    if (c.mstate(m) != "IDLE" || !c.side_free(m, "OUTPUT")) continue;
    if (a[1] == "RING" && c.rs_filled(m) < std::atoi(a[5].c_str())) continue;
    Goal g;
    g.cls = "PROCESS-MPS";
    g.parent = root;
    g.priority = 98;
    g.params = {{"m", m}, {"op", a[1]}, {"color", a[2]}, {"wp", a[3]}, {"ring-pos", a[4]}, {"cost", a[5]}};
    g.required = {m, m + "-INPUT", m + "-OUTPUT"};
    st_.goals.add(std::move(g), now);
    return;
  }
}

void Executive::build_production_tree(int root, double now) {
  Ctx c{*this, cfg_, st_, now, st_.refbox.game_time_now(now)};
  std::map<std::string, int> node_id;
  for (const auto& n : production_tree()) {
    if (!cfg_.enable_bot && n.name != "PRODUCTION-SELECTOR" && n.name != "NO-PROGRESS") continue;
    Goal g;
    g.cls = n.name;
    g.sub = SubType::RunOne;
    g.priority = n.priority;
    g.parent = n.parent.empty() ? root : node_id.at(n.parent);
    node_id[n.name] = st_.goals.add(std::move(g), now);
  }
  std::vector<int> leaves;
  const bool special = cfg_.special_role_robot != 0 && cfg_.special_role_robot == cfg_.robot;
  for (const auto& [name, gc] : goal_classes()) {
    if (gc.node.empty() || !gc.formulate) continue;
    if (special && !is_production_critical_class(name)) continue;  // special role: critical goals only
    std::vector<Candidate> cands;
    gc.formulate(c, cands);
    for (auto& cd : cands) {
      auto it = node_id.find(cd.node);
      if (it == node_id.end()) continue;
      cd.goal.parent = it->second;
      leaves.push_back(st_.goals.add(std::move(cd.goal), now));
    }
  }
  // reject rule 7: plain-MPS resources of goals outside URGENT clash with a mounting goal's MPS
  std::set<std::string> mounting_mps;
  for (int id : leaves) {
    const Goal& g = *st_.goals.find(id);
    if (!is_mounting_class(g.cls)) continue;
    for (const auto& r : g.required)
      for (const auto& [m, v] : st_.refbox.machines)
        if (r == m || r.rfind(m + "-", 0) == 0) mounting_mps.insert(m);
  }
  const int urgent = node_id.count("URGENT") ? node_id["URGENT"] : -1;
  for (int id : leaves) {
    Goal& g = *st_.goals.find(id);
    if (g.parent == urgent || is_mounting_class(g.cls)) continue;
    for (const auto& r : g.required)
      if (mounting_mps.count(r)) {
        g.mode = GoalMode::Retracted;
        g.outcome = GoalOutcome::Rejected;
        g.error = "MPS-RESERVED " + r;
      }
  }
  // reject rule 2: nodes without a FORMULATED child (bottom-up)
  const auto& tree = production_tree();
  for (auto it = tree.rbegin(); it != tree.rend(); ++it) {
    auto nit = node_id.find(it->name);
    if (nit == node_id.end()) continue;
    bool any = false;
    for (int ch : st_.goals.children(nit->second)) any |= st_.goals.find(ch)->mode == GoalMode::Formulated;
    if (!any) {
      Goal& n = *st_.goals.find(nit->second);
      n.mode = GoalMode::Retracted;
      n.outcome = GoalOutcome::Rejected;
      n.error = "NO-FORMULATED-SUBGOAL";
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Leaves: expand, commit, dispatch; resources

void Executive::leaf_transitions(double now, bool& changed) {
  Ctx c{*this, cfg_, st_, now, st_.refbox.game_time_now(now)};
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
        if (locks_->held_by_other("res:" + r) || locks_->state("res:" + r) == LockState::Acquired ||
            locks_->state("res:" + r) == LockState::Pending)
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
      for (const auto& r : missing) locks_->request("res:" + r, now);
      g.meta["res-requested"] = "1";
      changed = true;
      continue;
    }
    bool rejected = false;
    for (const auto& r : missing) {
      LockState s = locks_->state("res:" + r);
      if (s == LockState::None) s = locks_->request("res:" + r, now);
      if (s == LockState::Acquired) {
        g.acquired.push_back(r);
        changed = true;
      } else if (s == LockState::Rejected) {
        rejected = true;
      }
    }
    if (rejected) {
      for (const auto& r : g.required) locks_->release("res:" + r, now);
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
    if (p) {
      c.x = p->pose.x;
      c.y = p->pose.y;
      c.ori = p->pose.ori;
    }
  }
  out.skills.push_back(c);
  return c.id;
}

PddlView Executive::view_of(int goal_id, const Action& a, double now) const {
  static const std::set<pddl::Atom> none;
  const auto ga = st_.goal_atoms.find(goal_id);
  const Ctx c{*this, cfg_, st_, now, st_.refbox.game_time_now(now)};
  return pddl_view(*model_, a, c, *locks_, ga == st_.goal_atoms.end() ? none : ga->second);
}

std::vector<std::string> Executive::not_executable(int goal_id, const Action& a, double now) const {
  Ctx c{*this, cfg_, st_, now, st_.refbox.game_time_now(now)};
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
  const int64_t s = stamp(now);
  FactStore& wm = st_.wm;
  const std::string m = P(a.params, "m"), w = P(a.params, "wp");
  // the domain's effects, in the state of now (re-grounded: e.g. an RS slide may have changed)
  std::vector<pddl::Literal> pending;
  try {
    const PddlView v = view_of(g.id, a, now);
    const pddl::Effects e = model_->effects(v.action, v.state);
    write_back(*model_, v, e, PddlSink{wm, st_.at_place, st_.entered_field, st_.goal_atoms[g.id], s});
    if (model_->waits_for_sensed(v.action.name)) pending = model_->unconfirmed(e, v.state);
  } catch (const std::invalid_argument& e) {
    // the world changed so that the action can no longer be grounded (e.g. its order is gone):
    // it ran, but the domain cannot say what it did; the peers' facts and the sensors will
    std::fprintf(stderr, "agent R-%d: no effects for %s: %s\n", cfg_.robot, a.name.c_str(), e.what());
  }
  // the executive's own bookkeeping, outside the domain
  Ctx c{*this, cfg_, st_, now, st_.refbox.game_time_now(now)};
  if (a.name == "fulfill-order") {
    auto it = st_.refbox.orders.find(Pi(a.params, "order"));
    if (it != st_.refbox.orders.end()) {
      const int n = c.delivered(it->second);
      for (const auto& d : wm.query("delivered"))
        if (!d.empty() && d[0] == P(a.params, "order")) wm.retract(fact("delivered", d), s);
      wm.assert_fact(fact("delivered", {P(a.params, "order"), std::to_string(std::max(n, a.baseline + 1))}), s);
    }
  } else if (a.name == "request-cs-mount-cap" || a.name == "request-cs-retrieve-cap" || a.name == "request-rs-mount-ring") {
    const std::string op = a.name == "request-cs-mount-cap" ? "MOUNT_CAP" : a.name == "request-cs-retrieve-cap" ? "RETRIEVE_CAP" : "RING";
    const std::string pos = P(a.params, "ring-pos").empty() ? "0" : P(a.params, "ring-pos");
    const std::string cost = P(a.params, "cost").empty() ? "0" : P(a.params, "cost");
    wm.assert_fact(fact("mps-handling", {m, op, P(a.params, "color"), w, pos, cost}), s);
  } else if (a.name == "refill-shelf") {
    for (int slot = 0; slot < 3; ++slot) wm.retract(fact("shelf-taken", {m, std::to_string(slot)}), s);  // the whole shelf
  } else if (a.name == "explore-zone" && st_.last_skill_status_id == a.skill_id) {
    // exploration findings (synced): own machines in sight, with zone and rotation as seen
    for (const auto& x : st_.skill_seen) {
      if (x.machine.rfind(team_prefix() + "-", 0) != 0) continue;
      const std::string key = fact("explored", {x.machine, std::to_string(x.zone), std::to_string(x.rotation)});
      for (const auto& e : wm.query("explored"))
        if (!e.empty() && e[0] == x.machine && fact("explored", e) != key) wm.retract(fact("explored", e), s);
      if (!wm.has(key)) wm.assert_fact(key, s);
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
  if (!t) {
    finish_action(g, a, false, "UNKNOWN-ACTION", now, out);
    return;
  }
  const std::string m = P(a.params, "m");
  const std::string ms = st_.refbox.state_of(m);
  auto pending_timeout = [&](double limit, const std::string& why) {
    if (now - a.state_since > limit) finish_action(g, a, false, why, now, out);
  };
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
    } else if (a.name == "reset-mps" && now - a.last_send >= kResetResend - 1e-9) {
      send_reset(a, now, out);
    }
    return;
  }
  std::string why;
  switch (t->kind) {
    case ActionKind::Skill: {
      if (a.state == ActionState::Pending && a.name == "explore-zone" && all_own_machines_explored()) {
        finish_action(g, a, true, "", now, out);  // nothing left to find
        return;
      }
      if (a.state == ActionState::Pending) {
        if (a.name == "go-wait" && !st_.geometry.place(P(a.params, "point"))) {
          finish_action(g, a, true, "", now, out);  // nowhere known to wait: nothing to do
          return;
        }
        if (skill_running(st_.plans, &a)) {
          pending_timeout(kActionTimeout, "NOT-EXECUTABLE another skill runs");
          return;
        }
        if (!executable(g, a, now, &why)) {
          const bool busy_machine = a.name == "wp-put" && ms != "IDLE";  // incl. a product waiting at its output
          pending_timeout(busy_machine ? kBusyPutTimeout : kActionTimeout, "NOT-EXECUTABLE " + why);
          return;
        }
        a.skill_id = send_skill(t->skill, a, out);
        set_state(a, ActionState::Waiting, now);
        return;
      }
      const bool mine = st_.last_skill_status_id == a.skill_id;
      if (mine && st_.skill_status == skill_status_t::SUCCEEDED) {
        finish_action(g, a, true, "", now, out);
      } else if (mine && st_.skill_status == skill_status_t::FAILED) {
        if (a.name == "wp-get" && a.retries < kMaxRetriesPick) {
          ++a.retries;  // MAX-RETRIES-PICK: back to PENDING
          set_state(a, ActionState::Pending, now);
        } else if (a.name == "go-wait") {
          a.error = "SKILL-FAILED " + st_.skill_reason;  // waiting points are a courtesy: go on
          finish_action(g, a, true, "", now, out);
        } else {
          a.skill_error = st_.skill_error;
          finish_action(g, a, false, "SKILL-FAILED " + st_.skill_reason, now, out);
        }
      } else if (mine && st_.skill_status == skill_status_t::RUNNING) {
        if (a.state == ActionState::Waiting) set_state(a, ActionState::Running, now);
        else if (now - a.state_since > kSkillRunTimeout) {
          send_skill(skill_command_t::STOP, a, out);
          finish_action(g, a, false, "SKILL-TIMEOUT", now, out);
        }
      } else if (a.state == ActionState::Waiting && now - a.state_since > kSkillStartTimeout) {
        finish_action(g, a, false, "SKILL-NOT-STARTED", now, out);
      }
      return;
    }
    case ActionKind::Lock: {
      if (a.state == ActionState::Pending && !executable(g, a, now, &why)) {
        pending_timeout(kActionTimeout, "NOT-EXECUTABLE " + why);
        return;
      }
      if (a.name == "lock" || a.name == "location-lock") {
        std::string name = a.name == "lock" ? P(a.params, "name") : "loc:" + m + "-" + P(a.params, "side");
        st_.deferred_unlocks.erase(name);  // still ours: a pending deferred release must not free the new hold
        if (a.state == ActionState::Pending) set_state(a, ActionState::Running, now);
        if (a.last_send < 0 || now - a.last_send >= kLockRetry - 1e-9 || locks_->state(name) == LockState::Pending ||
            locks_->state(name) == LockState::Acquired) {
          if (locks_->state(name) == LockState::Rejected) locks_->release(name, now);
          LockState s = locks_->request(name, now);
          if (s != LockState::Pending) a.last_send = now;
          if (s == LockState::Acquired) {
            st_.goal_locks[g.id].insert(name);
            finish_action(g, a, true, "", now, out);
            return;
          }
          // BS side switching: while waiting for one BS side, take the other one if it is free
          if (s == LockState::Rejected && a.name == "location-lock" && domain::is_machine_name(m) &&
              domain::machine_type(m) == domain::MachineType::BS) {
            bool has_dispense = false;
            for (const auto& x : plan) has_dispense |= x.name == "bs-dispense";
            const std::string side = P(a.params, "side");
            const std::string other = side == "INPUT" ? "OUTPUT" : "INPUT";
            if (has_dispense && !lock_taken("loc:" + m + "-" + other) && st_.geometry.side_pose(m, other)) {
              locks_->release(name, now);
              const std::string from = m + "-" + side, to = m + "-" + other;
              for (auto& x : plan) {
                if (x.state != ActionState::Formulated && &x != &a) continue;
                for (auto& [k, v] : x.params) {
                  if (k == "side" && P(x.params, "m") == m && v == side) v = other;
                  if (v == "WAIT-" + from) v = "WAIT-" + to;
                }
              }
              g.params["bs-side"] = other;
              a.last_send = -1;
            }
          }
        }
        return;
      }
      if (a.name == "unlock") {
        const std::string name = P(a.params, "name");
        locks_->release(name, now);
        st_.goal_locks[g.id].erase(name);
        finish_action(g, a, true, "", now, out);
        return;
      }
      if (a.name == "location-unlock") {
        const std::string name = "loc:" + m + "-" + P(a.params, "side");
        auto sp = st_.geometry.side_pose(m, P(a.params, "side"));
        if (sp && st_.pose_known && distance(*sp, st_.pose) <= kUnlockDistance) st_.deferred_unlocks[name] = *sp;
        else locks_->release(name, now);
        st_.goal_locks[g.id].erase(name);
        finish_action(g, a, true, "", now, out);
        return;
      }
      return;
    }
    case ActionKind::Refbox: {
      if (a.name == "reset-mps") {
        if (ms != "BROKEN") {
          if (!executable(g, a, now, &why)) {
            pending_timeout(kActionTimeout, "NOT-EXECUTABLE " + why);
            return;
          }
          send_reset(a, now, out);
        }
        // sent: SENSED-EFFECTS-WAIT for mps-state BROKEN (resent every second, see above)
        finish_action(g, a, true, "", now, out);
        return;
      }
      if (a.state == ActionState::Pending) {
        if (ms == "BROKEN") {
          finish_action(g, a, false, "MACHINE-BROKEN", now, out);
          return;
        }
        const std::vector<std::string> unmet = not_executable(g.id, a, now);
        if (!unmet.empty()) {
          if (unmet.size() == 1 && unmet[0].rfind("delivery window", 0) == 0) {
            set_state(a, ActionState::Pending, now);  // waiting for the window (< 60 s, see DELIVER) is fine
            return;
          }
          for (const auto& x : unmet) why += " " + x;
          pending_timeout(kActionTimeout, "NOT-EXECUTABLE" + why);
          return;
        }
        set_state(a, ActionState::Running, now);
        a.last_send = -1;
      }
      if (ms == "PREPARED" || ms == "PROCESSING" || ms == "PROCESSED" || ms == "READY-AT-OUTPUT") {
        finish_action(g, a, true, "", now, out);
        return;
      }
      if (ms == "BROKEN") {
        finish_action(g, a, false, "MACHINE-BROKEN", now, out);
        return;
      }
      if (now - a.state_since > kRefboxAbort) {
        finish_action(g, a, false, "PREPARE-TIMEOUT", now, out);
        return;
      }
      // Resend only when two MACHINE_INFO since the last send still say IDLE: a prepare that
      // reaches a READY-AT-OUTPUT machine breaks it.
      if (ms == "IDLE" && (a.last_send < 0 || (now - a.last_send >= kPrepareResend - 1e-9 &&
                                               st_.machine_infos - a.infos_at_send >= 2))) {
        prepare_machine_t p{};
        p.team = static_cast<int8_t>(cfg_.team);
        p.machine = m;
        if (a.name == "prepare-bs") {
          p.bs_side = P(a.params, "side") == "OUTPUT" ? prepare_machine_t::SIDE_OUTPUT : prepare_machine_t::SIDE_INPUT;
          p.bs_color = static_cast<int8_t>(Pi(a.params, "color"));
        } else if (a.name == "prepare-cs") {
          p.cs_operation = P(a.params, "op") == "MOUNT_CAP" ? prepare_machine_t::CS_MOUNT_CAP : prepare_machine_t::CS_RETRIEVE_CAP;
        } else if (a.name == "prepare-rs") {
          p.rs_ring_color = static_cast<int8_t>(Pi(a.params, "color"));
        } else if (a.name == "prepare-ds") {
          p.ds_order_id = Pi(a.params, "order");
        }
        out.prepares.push_back(p);
        a.last_send = now;
        a.infos_at_send = st_.machine_infos;
      }
      return;
    }
    case ActionKind::Exogenous: {
      if (a.state == ActionState::Pending && a.last_send < 0) {
        a.last_send = now;
        auto it = st_.refbox.orders.find(Pi(a.params, "order"));
        Ctx c{*this, cfg_, st_, now, 0};
        a.baseline = it == st_.refbox.orders.end() ? 0 : c.delivered(it->second);
      }
      if (ms == "BROKEN") {
        finish_action(g, a, false, "MACHINE-BROKEN", now, out);
        return;
      }
      // a process takes at most ~25 s (cap or ring + conveyor legs): a machine that has shown the
      // same PREPARED/PROCESSING state for 45 s is stuck; failing here gets it reset (evaluate)
      // instead of waiting for the refbox to break it at 90 s
      if (const MachineView* mv = st_.refbox.machine(m);
          mv && (ms == "PREPARED" || ms == "PROCESSING") && now - std::max(mv->state_since, a.start) > kStuckAfter) {
        finish_action(g, a, false, "MACHINE-STUCK " + ms, now, out);
        return;
      }
      if (a.state == ActionState::Pending) {
        // the machine's process is under way once the domain says the operator applies
        if (!executable(g, a, now, &why)) {
          pending_timeout(kExogenousTimeout, "NOT-EXECUTABLE " + why);
          return;
        }
        set_state(a, ActionState::Running, now);
      }
      bool done = false;
      if (a.name == "fulfill-order") {
        auto it = st_.refbox.orders.find(Pi(a.params, "order"));
        Ctx c{*this, cfg_, st_, now, 0};
        if (it != st_.refbox.orders.end() && c.delivered(it->second) > a.baseline) done = true;
        if (ms == "PROCESSING") a.seen_busy = true;
        if (ms == "PROCESSED" || ms == "WAIT-IDLE" || (a.seen_busy && ms == "IDLE")) done = true;
      } else {
        done = ms == "READY-AT-OUTPUT";
      }
      if (done) finish_action(g, a, true, "", now, out);
      else if (now - a.start > kExogenousTimeout) finish_action(g, a, false, "TIMEOUT", now, out);
      return;
    }
    case ActionKind::Local: {
      if (a.state == ActionState::Pending && !executable(g, a, now, &why)) {
        pending_timeout(kActionTimeout, "NOT-EXECUTABLE " + why);
        return;
      }
      if (a.name == "wait") {
        if (a.state == ActionState::Pending) set_state(a, ActionState::Running, now);
        const double dur = P(a.params, "duration").empty() ? 5.0 : std::atof(P(a.params, "duration").c_str());
        if (now - a.state_since >= dur - 1e-9) finish_action(g, a, true, "", now, out);
        return;
      }
      if (a.name == "send-beacon") {
        beacon_t b{};
        b.team = static_cast<int8_t>(cfg_.team);
        b.number = cfg_.robot;
        b.team_name = cfg_.team_name;
        b.peer_name = robot_name();
        b.seq = st_.beacon_seq++;
        b.time = st_.refbox.game_time_now(now);
        b.x = st_.pose.x;
        b.y = st_.pose.y;
        b.ori = st_.pose.ori;
        for (const auto& [gid, og] : st_.goals.goals())
          if (og.sub == SubType::Simple && og.mode == GoalMode::Dispatched && og.cls != "SEND-BEACON" && og.cls != "EXPIRE-LOCKS" &&
              goal_is_production(og))
            b.task = og.cls + "#" + std::to_string(gid);
        out.beacons.push_back(b);
      } else if (a.name == "expire-locks") {
        locks_->expire(now, kLockMaxAge);
      }
      finish_action(g, a, true, "", now, out);
      return;
    }
  }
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
// Evaluation, records, release

void Executive::record_goal(const Goal& g, double now, Outputs& out) {
  nlohmann::json j;
  j["robot"] = team_prefix() + "-R" + std::to_string(cfg_.robot);
  j["class"] = g.cls;
  nlohmann::json p = nlohmann::json::object();
  for (const auto& [k, v] : g.params) p[k] = v;
  j["params"] = p;
  j["start"] = g.dispatched_at >= 0 ? g.dispatched_at : g.formulated_at;
  j["end"] = now;
  j["outcome"] = to_string(g.outcome);
  j["reason"] = g.error;
  report_event_t r;
  r.section = "goals";
  r.t = now;
  r.json = j.dump();
  out.reports.push_back(r);
}

void Executive::record_action(const Action& a, double now, Outputs& out) {
  if (a.name == "send-beacon" || a.name == "expire-locks") {
    if (!cfg_.report_bookkeeping) return;
  }
  nlohmann::json j;
  j["robot"] = team_prefix() + "-R" + std::to_string(cfg_.robot);
  j["name"] = a.name;
  nlohmann::json p = nlohmann::json::object();
  for (const auto& [k, v] : a.params) p[k] = v;
  j["params"] = p;
  j["start"] = a.start >= 0 ? a.start : now;
  j["end"] = now;
  j["outcome"] = a.state == ActionState::Final ? "FINAL" : "FAILED";
  j["reason"] = a.error;
  report_event_t r;
  r.section = "actions";
  r.t = now;
  r.json = j.dump();
  out.reports.push_back(r);
}

void Executive::evaluate(double now, Outputs& out) {
  const int64_t s = stamp(now);
  for (auto& [id, g] : st_.goals.goals()) {
    if (g.mode != GoalMode::Finished) continue;
    if (g.sub == SubType::Simple) {
      auto pit = st_.plans.find(id);
      // abort a running skill of a goal finished from outside (e.g. its parent finished)
      if (pit != st_.plans.end())
        for (auto& a : pit->second)
          if (is_skill(a) && (a.state == ActionState::Waiting || a.state == ActionState::Running)) {
            Action stop = a;
            send_skill(skill_command_t::STOP, stop, out);
            a.state = ActionState::Failed;
            a.error = "ABORTED";
            a.end = now;
            record_action(a, now, out);
          }
      const Action* failed = nullptr;
      if (pit != st_.plans.end())
        for (const auto& a : pit->second)
          if (a.state == ActionState::Failed) failed = &a;
      const std::string m = P(g.params, "m").empty() ? P(g.params, "mps") : P(g.params, "m");
      // class-specific evaluation
      if ((g.cls == "PRODUCE-C0" || g.cls == "MOUNT-FIRST-RING") && g.started && st_.wm.has(fact("wp", {P(g.params, "wp")}))) {
        bool bound = false;
        for (const auto& a : st_.wm.query("wp-order")) bound |= !a.empty() && a[0] == P(g.params, "wp");
        if (!bound) st_.wm.assert_fact(fact("wp-order", {P(g.params, "wp"), P(g.params, "order")}), s);
      }
      if (g.cls == "RESET-MPS") st_.wm.retract(fact("reset-mps", {m}), s);
      if (g.cls == "PROCESS-MPS" && g.outcome != GoalOutcome::Rejected) {
        for (const auto& a : st_.wm.query("mps-handling"))
          if (a.size() == 6 && a[0] == m && a[1] == P(g.params, "op") && a[3] == P(g.params, "wp"))
            st_.wm.retract(fact("mps-handling", a), s);
        if (g.outcome == GoalOutcome::Completed && P(g.params, "op") == "RING") {
          // keep-mps-side-free: the wp needs its next ring from this same RS
          Ctx c{*this, cfg_, st_, now, st_.refbox.game_time_now(now)};
          auto w = c.wp(P(g.params, "wp"));
          if (w && w->order) {
            auto it = st_.refbox.orders.find(w->order);
            const std::size_t k = w->rings.size();
            if (it != st_.refbox.orders.end() && k < static_cast<std::size_t>(it->second.nrings) &&
                c.rs_for_ring(it->second.ring_colors[k]) == m)
              st_.wm.assert_fact(fact("keep-free", {m}), s);
          }
        }
      }
      if ((g.cls == "MOUNT-NEXT-RING" || g.cls == "PRODUCE-CX") && g.outcome == GoalOutcome::Completed) {
        const std::string prev = g.cls == "PRODUCE-CX" ? P(g.params, "rs") : P(g.params, "prev-rs");
        if (!prev.empty()) st_.wm.retract(fact("keep-free", {prev}), s);
      }
      if (g.cls == "EXPLORATION") st_.exploration_done = true;
      if (g.cls == "ENTER-FIELD" && g.outcome == GoalOutcome::Failed) {
        st_.entered_field = true;  // a failed enter-field counts as done
        g.outcome = GoalOutcome::Completed;
      }
      // world-model re-evaluation after failures
      if (failed) {
        const std::string fm = P(failed->params, "m");
        if ((failed->name == "wp-put" || failed->name == "wp-put-slide-cc") && !st_.holding_sensed)
          forget_workpiece(st_.wm, P(failed->params, "wp"), s);
        else if (failed->name == "wp-get" && failed->error.rfind("SKILL-FAILED", 0) == 0)
          st_.wm.assert_fact(fact("reset-mps", {fm}), s);
        else if (failed->name == "wp-get-shelf" &&
                 (cfg_.refill_shelves || failed->skill_error == skill_status_t::ERR_SHELF_EMPTY))
          st_.wm.assert_fact(fact("shelf-taken", {fm, P(failed->params, "slot")}), s);  // try another spot
        else if (find_action_type(failed->name) && find_action_type(failed->name)->kind == ActionKind::Exogenous &&
                 st_.refbox.state_of(fm) != "BROKEN" && failed->name != "fulfill-order")
          st_.wm.assert_fact(fact("reset-mps", {fm}), s);
      }
      if (g.outcome == GoalOutcome::Failed || g.outcome == GoalOutcome::Rejected) {
        for (const auto& name : st_.goal_locks[id]) {
          // a robot out of order blocks the side it stands at: the side stays locked until it
          // is back and 0.5 m away (an active robot is released at once: the sim makes idle
          // robots yield, and holding the lock would keep peers out instead)
          if (!st_.robot_active && name.rfind("loc:", 0) == 0) {
            const std::string place = name.substr(4);
            const auto dash = place.rfind('-');
            auto sp = dash == std::string::npos ? std::nullopt
                                                : st_.geometry.side_pose(place.substr(0, dash), place.substr(dash + 1));
            if (sp && st_.pose_known && distance(*sp, st_.pose) <= kUnlockDistance) {
              st_.deferred_unlocks[name] = *sp;
              continue;
            }
          }
          locks_->release(name, now);
        }
      }
      st_.goal_locks.erase(id);
      const GoalClass* gc = find_goal_class(g.cls);
      const bool book = gc && gc->bookkeeping && !cfg_.report_bookkeeping;
      if (!book && (g.started || g.meta.count("res-requested"))) record_goal(g, now, out);
    }
    g.mode = GoalMode::Evaluated;
    if (g.parent == 0 && g.type == GoalType::Achieve) g.mode = GoalMode::Retracted;
  }
}

void Executive::release_retracted(double now) {
  for (auto& [id, g] : st_.goals.goals()) {
    if (g.mode != GoalMode::Retracted) continue;
    for (const auto& r : g.acquired) locks_->release("res:" + r, now);
    if (!g.acquired.empty() || g.meta.count("res-requested")) {
      for (const auto& r : g.required) locks_->release("res:" + r, now);
      g.meta.erase("res-requested");
    }
    g.acquired.clear();
  }
  for (auto it = st_.plans.begin(); it != st_.plans.end();) {
    const Goal* g = st_.goals.find(it->first);
    if (!g || g->mode == GoalMode::Retracted) {
      st_.goal_atoms.erase(it->first);
      it = st_.plans.erase(it);
    } else {
      it = std::next(it);
    }
  }
}

void Executive::process_deferred_unlocks(double now) {
  for (auto it = st_.deferred_unlocks.begin(); it != st_.deferred_unlocks.end();) {
    if (!st_.pose_known || distance(it->second, st_.pose) > kUnlockDistance) {
      locks_->release(it->first, now);
      it = st_.deferred_unlocks.erase(it);
    } else {
      ++it;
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
  if (!st_.robot_active) abort_for_inactive_robot();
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
