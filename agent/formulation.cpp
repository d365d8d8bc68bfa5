// Goal formulation: the root goals the executive maintains, their expansion (the production
// tree formulated in one go, PROCESS-MPS for a synced handling request), the reject rules of the
// production tree. Members of Executive (executive.h).
#include <cstdio>

#include "agent/executive.h"
#include "agent/executive_detail.h"
#include "agent/goal_classes.h"

namespace rcll::agent {

using namespace detail;
using MS = domain::MachineState;
using MT = domain::MachineType;

bool is_production_critical_class(const std::string& cls) {
  static const std::set<std::string> critical{"DELIVER",  "PRODUCE-C0",      "MOUNT-FIRST-RING", "MOUNT-NEXT-RING", "PRODUCE-CX",
                                              "FILL-CAP", "DISCARD-UNKNOWN", "WAIT",             "GO-WAIT"};
  return critical.count(cls) > 0;
}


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
  Ctx c = ctx(now);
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
        if (st_.wm.find(Pred::WpSpawnedFor, 1, rn)) continue;
        char buf[32];
        std::snprintf(buf, sizeof buf, "WP-%c%d-%06llx", team_prefix()[0], r,
                      static_cast<unsigned long long>(rng_.next() & 0xffffff));
        child("SPAWN-WP", {{"robot", rn}, {"wp", buf}});
        break;
      }
    } else if (cls == "REFILL-SHELF-MAINTAIN") {
      for (const auto& cs : c.machines_of(MT::CS))
        if (c.shelf_slot(cs) < 0) {
          child("REFILL-SHELF", {{"mps", cs}});
          break;
        }
    } else if (cls == "MPS-HANDLING-MAINTAIN") {
      build_mps_handling(id, now);
    } else if (cls == "PRODUCTION-MAINTAIN") {
      if (st_.skill.active) build_production_tree(id, now);  // an inactive robot takes no production goals
    }
  }
}

void Executive::build_mps_handling(int root, double now) {
  Ctx c = ctx(now);
  for (const auto& a : st_.wm.query(Pred::MpsHandling)) {
    const std::string& m = a.name(0);
    if (c.mstate(m) != MS::Idle || !c.side_free(m, domain::Side::Output)) continue;
    if (a.name(1) == "RING" && c.rs_filled(m) < a.num(5)) continue;
    Goal g;
    g.cls = "PROCESS-MPS";
    g.parent = root;
    g.priority = 98;
    g.params = {{"m", m},
                {"op", a.name(1)},
                {"color", std::to_string(a.num(2))},
                {"wp", a.name(3)},
                {"ring-pos", std::to_string(a.num(4))},
                {"cost", std::to_string(a.num(5))}};
    g.required = {m, m + "-INPUT", m + "-OUTPUT"};
    st_.goals.add(std::move(g), now);
    return;
  }
}

void Executive::build_production_tree(int root, double now) {
  Ctx c = ctx(now);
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

}  // namespace rcll::agent
