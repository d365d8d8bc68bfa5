#include "agent/pddl_bridge.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "agent/action.h"
#include "agent/exec_config.h"
#include "agent/exec_state.h"
#include "agent/lock_names.h"
#include "agent/plan_library.h"

namespace rcll::agent {

namespace {

using pddl::Atom;

std::string P(const Params& p, const char* k) {
  auto it = p.find(k);
  return it == p.end() ? "" : it->second;
}
int Pi(const Params& p, const char* k) { return std::atoi(P(p, k).c_str()); }

std::string name_of(int c, const std::vector<std::string>& names, const char* what) {
  if (c < 0 || c >= static_cast<int>(names.size()))
    throw std::invalid_argument(std::string("no PDDL constant for ") + what + " " + std::to_string(c));
  return names[static_cast<std::size_t>(c)];
}
int index_of(const std::string& n, const std::vector<std::string>& names) {
  auto it = std::find(names.begin(), names.end(), n);
  return it == names.end() ? 0 : static_cast<int>(it - names.begin());
}
const std::vector<std::string> kBase{"BASE_NONE", "BASE_RED", "BASE_BLACK", "BASE_SILVER", "BASE_CLEAR"};
const std::vector<std::string> kRing{"RING_NONE", "RING_BLUE", "RING_GREEN", "RING_ORANGE", "RING_YELLOW"};
const std::vector<std::string> kCap{"CAP_NONE", "CAP_BLACK", "CAP_GREY"};
const std::vector<std::string> kNum{"ZERO", "ONE", "TWO", "THREE"};
const std::vector<std::string> kSpot{"LEFT", "MIDDLE", "RIGHT"};
// Atoms only the goal that made them knows (prepare -> process within one plan).
const std::set<std::string> kPrivate{"bs-prepared-color", "bs-prepared-side", "cs-prepared-for", "rs-prepared-color",
                                     "ds-prepared-order", "order-fulfilled",  "ss-prepared-for", "ss-stored-wp",
                                     "ss-initialized"};

/// Builds the projection of one action.
struct Projector {
  const Ctx& c;
  const LockService& locks;
  pddl::State s;
  std::set<std::string> done;  // objects projected

  void add(const std::string& pred, std::vector<std::string> args) { s.atoms.insert(Atom{pred, std::move(args)}); }

  // The robot's place as (location, side).
  std::pair<std::string, std::string> place() const {
    const RobotPlace& p = c.st.at_place;
    if (!p.known()) return {"START", "INPUT"};
    return {p.loc, p.side};
  }

  void robot(const std::string& r) {
    if (!done.insert(r).second) return;
    s.add_object(r, "robot");
    if (r == c.robot()) {
      add("self", {r});
      auto [loc, side] = place();
      if (loc != "START") s.add_object(loc, loc.rfind("WAIT-", 0) == 0 ? "waitpoint" : "mps");
      add("at", {r, loc, side});
      if (c.st.entered_field) add("entered-field", {r});
      else add("robot-waiting", {r});
    }
    bool holds = false;
    const Obj ro(r);
    for (const auto& h : c.st.wm.query(Pred::WpHeld))
      if (h.obj(1) == ro) {
        add("holding", {r, h.name(0)});
        holds = true;
      }
    if (!holds) add("can-hold", {r});
  }

  void machine(const std::string& m) {
    if (!done.insert(m).second) return;
    s.add_object(m, "mps");
    const MachineView* v = c.st.refbox.machine(m);
    std::string type = v ? v->type : "";
    if (type.empty() && domain::is_machine_name(m)) type = domain::to_string(domain::machine_type(m));
    if (!type.empty()) add("mps-type", {m, type});
    if (!m.empty()) add("mps-team", {m, m[0] == 'M' ? "MAGENTA" : "CYAN"});
    if (v && v->state) add("mps-state", {m, domain::to_string(*v->state)});
    for (const char* side : {"INPUT", "OUTPUT"})
      if (c.side_free(m, side)) add("mps-side-free", {m, side});
    if (locks.state(m) == LockState::Acquired) add("locked", {m});
    for (const char* side : {"INPUT", "OUTPUT", "WAIT"})
      if (locks.state(LockName::location(m, side).name) == LockState::Acquired) add("location-locked", {m, side});
    if (type == "CS") {
      const int b = c.cs_buffered(m);
      if (b) add("cs-buffered", {m, pddl_cap(b)});
      add("cs-can-perform", {m, b ? "MOUNT_CAP" : "RETRIEVE_CAP"});
      add("cs-color", {m, pddl_cap(c.cs_color(m))});
    }
    if (type == "RS") {
      if (v)
        for (int col : v->ring_colors)
          if (col > 0 && col < static_cast<int>(kRing.size())) add("rs-ring-spec", {m, pddl_ring(col), pddl_num(c.ring_cost(col))});
      add("rs-filled-with", {m, pddl_num(std::min(c.rs_filled(m), 3))});
    }
  }

  // Shelf of CS m; the carrier in `slot` is called `cc` (the action's), the others CC-<m>-<n>.
  void shelf(const std::string& m, int slot, const std::string& cc) {
    for (int n = 0; n < 3; ++n) {
      const std::string spot = kSpot[static_cast<std::size_t>(n)];
      if (c.st.wm.has({Pred::ShelfTaken, {m, n}})) {
        add("spot-free", {m, spot});
        continue;
      }
      const std::string w = n == slot && !cc.empty() ? cc : "CC-" + m + "-" + std::to_string(n);
      s.add_object(w, "cap-carrier");
      add("wp-on-shelf", {w, m, spot});
      add("wp-base-color", {w, "BASE_CLEAR"});
      for (const char* k : {"wp-ring1-color", "wp-ring2-color", "wp-ring3-color"}) add(k, {w, "RING_NONE"});
      add("wp-cap-color", {w, pddl_cap(c.cs_color(m))});
    }
  }

  void workpiece(const std::string& w) {
    if (!done.insert(w).second) return;
    auto v = c.wp(w);
    const bool carrier = (v && v->base == 4) || w.rfind("CC-", 0) == 0;
    s.add_object(w, carrier ? "cap-carrier" : "workpiece");
    if (v) {
      add("wp-usable", {w});
      if (!v->held_by.empty()) add("holding", {v->held_by, w});
      else if (!v->machine.empty()) add("wp-at", {w, v->machine, v->side});
      add("wp-base-color", {w, pddl_base(v->base)});
      for (std::size_t i = 0; i < 3; ++i)
        add("wp-ring" + std::to_string(i + 1) + "-color", {w, pddl_ring(i < v->rings.size() ? v->rings[i] : 0)});
      add("wp-cap-color", {w, pddl_cap(v->cap)});
      return;
    }
    const Obj wo(w);
    for (const auto& a : c.st.wm.query(Pred::SpawnedFor))
      if (a.obj(0) == wo) {
        s.add_object(a.name(1), "robot");
        add("wp-spawned-for", {w, a.name(1)});
        add("wp-unused", {w});
        add("wp-base-color", {w, "BASE_NONE"});
        for (const char* k : {"wp-ring1-color", "wp-ring2-color", "wp-ring3-color"}) add(k, {w, "RING_NONE"});
        add("wp-cap-color", {w, "CAP_NONE"});
      }
  }

  void order(int id) {
    const std::string o = pddl_order(id);
    if (!done.insert(o).second) return;
    s.add_object(o, "order");
    auto it = c.st.refbox.orders.find(id);
    if (it == c.st.refbox.orders.end()) return;
    const order_t& ord = it->second;
    add("order-complexity", {o, "C" + std::to_string(static_cast<int>(ord.complexity))});
    add("order-base-color", {o, pddl_base(ord.base_color)});
    for (int i = 0; i < 3; ++i)
      add("order-ring" + std::to_string(i + 1) + "-color", {o, pddl_ring(i < ord.nrings ? ord.ring_colors[static_cast<std::size_t>(i)] : 0)});
    add("order-cap-color", {o, pddl_cap(ord.cap_color)});
    add("order-gate", {o, "GATE-" + std::to_string(ord.delivery_gate >= 1 && ord.delivery_gate <= 3 ? ord.delivery_gate : 1)});
  }

  void ring_tables() {
    for (int a = 0; a <= 3; ++a) {
      if (a < 3) add("rs-inc", {pddl_num(a), pddl_num(a + 1)});
      for (int b = 0; b <= a; ++b) add("rs-sub", {pddl_num(a), pddl_num(b), pddl_num(a - b)});
    }
  }
};

}  // namespace

std::string pddl_base(int c) { return name_of(c, kBase, "base colour"); }
std::string pddl_ring(int c) { return name_of(c, kRing, "ring colour"); }
std::string pddl_cap(int c) { return name_of(c, kCap, "cap colour"); }
std::string pddl_num(int n) { return name_of(n, kNum, "ring count"); }
std::string pddl_order(int id) { return "O" + std::to_string(id); }

namespace {

/// The arguments of one action's operator (and the objects they add to the projection).
struct Grounding {
  Projector& pr;
  const Ctx& c;
  const Action& a;
  std::string op, r, m, w, side, here, here_side;
  std::vector<std::string> args;

  void rs_nums(int req, std::string& before, std::string& after) {
    const int filled = std::min(c.rs_filled(m), 3);
    before = pddl_num(filled);
    after = pddl_num(std::max(0, filled - req));  // rs-sub fails when the slide has too few
    pr.ring_tables();
  }
  // the robot's own operators
  bool robot_ops() {
    if (op == "enter-field") {
      args = {r, c.cfg.team == domain::Team::Magenta ? "MAGENTA" : "CYAN"};
    } else if (op == "move") {
      args = {r, here, here_side, m, side};
    } else if (op == "go-wait") {
      const std::string point = P(a.params, "point");
      pr.s.add_object(point, "waitpoint");
      args = {r, here, here_side, point};
    } else if (op == "wait") {
      args = {r, here, here_side};
    } else if (op == "wp-get") {
      args = {r, w, m, side};
    } else if (op == "wp-get-shelf") {
      const int slot = Pi(a.params, "slot");
      pr.shelf(m, slot, w);
      args = {r, w, m, name_of(slot, kSpot, "shelf slot")};
    } else if (op == "wp-put") {
      args = {r, w, m};
    } else if (op == "wp-put-slide-cc") {
      const int filled = std::min(c.rs_filled(m), 3);
      pr.ring_tables();
      args = {r, w, m, pddl_num(filled), filled < 3 ? pddl_num(filled + 1) : "NA"};
    } else if (op == "wp-discard") {
      args = {r, w};
    } else {
      return false;
    }
    return true;
  }

  // prepares, resets and the machines' processes
  bool machine_ops() {
    if (op == "prepare-bs") {
      args = {r, m, side, pddl_base(Pi(a.params, "color"))};
    } else if (op == "prepare-cs") {
      args = {r, m, P(a.params, "op")};
    } else if (op == "prepare-rs") {
      const int col = Pi(a.params, "color"), req = c.ring_cost(col);
      std::string before, after;
      rs_nums(req, before, after);
      args = {r, m, pddl_ring(col), before, after, pddl_num(req)};
    } else if (op == "prepare-ds") {
      pr.order(Pi(a.params, "order"));
      args = {r, m, pddl_order(Pi(a.params, "order"))};
    } else if (op == "reset-mps") {
      args = {r, m};
    } else if (op == "bs-dispense") {
      args = {r, m, side, w, pddl_base(Pi(a.params, "color"))};
    } else if (op == "cs-retrieve-cap" || op == "cs-mount-cap") {
      args = {m, w, pddl_cap(Pi(a.params, "color"))};
    } else if (op.rfind("rs-mount-ring", 0) == 0) {
      const int col = Pi(a.params, "color"), req = Pi(a.params, "cost");
      std::string before, after;
      rs_nums(req, before, after);
      args = {m, w, pddl_ring(col)};
      auto v = c.wp(w);
      const int pos = Pi(a.params, "ring-pos");
      for (int i = 0; i + 1 < pos; ++i)
        args.push_back(pddl_ring(v && i < static_cast<int>(v->rings.size()) ? v->rings[static_cast<std::size_t>(i)] : 0));
      args.insert(args.end(), {before, after, pddl_num(req)});
    } else if (op.rfind("fulfill-order-c", 0) == 0) {
      const int id = Pi(a.params, "order");
      pr.order(id);
      auto it = c.st.refbox.orders.find(id);
      if (it == c.st.refbox.orders.end()) throw std::invalid_argument("fulfill-order: order " + std::to_string(id) + " is unknown");
      const order_t& o = it->second;
      args = {pddl_order(id), w, m, "GATE-" + std::to_string(o.delivery_gate >= 1 && o.delivery_gate <= 3 ? o.delivery_gate : 1),
              pddl_base(o.base_color), pddl_cap(o.cap_color)};
      for (int i = 0; i < o.nrings; ++i) args.push_back(pddl_ring(o.ring_colors[static_cast<std::size_t>(i)]));
    } else if (op == "request-cs-mount-cap" || op == "request-cs-retrieve-cap") {
      args = {r, m, w, pddl_cap(Pi(a.params, "color"))};
    } else if (op == "request-rs-mount-ring") {
      const int req = Pi(a.params, "cost");
      std::string before, after;
      rs_nums(req, before, after);
      args = {r, m, w, pddl_num(Pi(a.params, "ring-pos")), pddl_ring(Pi(a.params, "color")), before, after, pddl_num(req)};
    } else {
      return false;
    }
    return true;
  }

  // exploration, bookkeeping and locks
  bool other_ops() {
    if (op == "explore-zone") {
      const std::string z = P(a.params, "zone");
      pr.s.add_object(z, "zone");
      args = {r, z};
    } else if (op == "send-beacon") {
      args = {};
    } else if (op == "expire-locks") {
      args = {r};
    } else if (op == "spawn-wp") {
      pr.workpiece(w);
      pr.robot(P(a.params, "robot"));
      args = {w, P(a.params, "robot")};
    } else if (op == "refill-shelf") {
      int spot = 0;
      while (spot < 2 && !c.st.wm.has({Pred::ShelfTaken, {m, spot}})) ++spot;
      pr.shelf(m, -1, "");
      const std::string cc = "CC-" + m + "-" + std::to_string(spot);
      pr.s.add_object(cc, "cap-carrier");
      args = {m, kSpot[static_cast<std::size_t>(spot)], cc, pddl_cap(c.cs_color(m))};
    } else if (op == "lock" || op == "unlock") {
      const std::string name = P(a.params, "name");
      pr.machine(name);
      args = {name};
    } else if (op == "location-lock" || op == "location-unlock") {
      args = {m, side};
    } else {
      return false;
    }
    return true;
  }
};

}  // namespace

PddlView pddl_view(const pddl::ActionModel& model, const Action& a, const Ctx& c, const LockService& locks,
                   const std::set<pddl::Atom>& private_atoms) {
  Projector pr{c, locks, {}, {}};
  const std::string r = c.robot();
  pr.robot(r);
  auto [here, here_side] = pr.place();
  Grounding gr{pr, c, a, pddl_operator(a.name, a.params), r, P(a.params, "m"), P(a.params, "wp"), P(a.params, "side"),
               here, here_side, {}};
  if (!gr.m.empty()) pr.machine(gr.m);
  if (!gr.w.empty()) pr.workpiece(gr.w);
  if (!gr.robot_ops() && !gr.machine_ops() && !gr.other_ops())
    throw std::invalid_argument("no PDDL grounding for action '" + a.name + "'");
  for (const auto& at : private_atoms) pr.s.atoms.insert(at);
  for (const auto& at : private_atoms)
    for (const auto& x : at.args)
      if (!pr.s.objects.count(x) && !model.domain().constants.count(x))
        pr.s.add_object(x, x.rfind("O", 0) == 0 ? "order" : x.rfind("CC-", 0) == 0 ? "cap-carrier" : "workpiece");
  return PddlView{model.ground(gr.op, gr.args), std::move(pr.s)};
}

namespace {

domain::Side side_of(const std::string& s) {
  if (s == "INPUT") return domain::Side::Input;
  if (s == "OUTPUT") return domain::Side::Output;
  throw std::logic_error("wp-at with side " + s);
}

// Rewrites the facts of workpiece `w` from the state after the effects.
void write_workpiece(const pddl::State& after, const std::string& w, PddlSink& sink) {
  std::vector<std::string> loc;
  bool held = false;
  std::string base = "BASE_NONE", cap = "CAP_NONE";
  Rings rings;
  std::string spawned_for;
  for (const auto& a : after.atoms) {
    if (a.predicate == "holding" && a.args.size() == 2 && a.args[1] == w) {
      held = true;
      loc = {a.args[0]};
    }
    if (a.args.empty() || a.args[0] != w) continue;
    if (a.predicate == "wp-at" && a.args.size() == 3 && !held) loc = {a.args[1], a.args[2]};
    else if (a.predicate == "wp-base-color") base = a.args[1];
    else if (a.predicate == "wp-cap-color") cap = a.args[1];
    else if (a.predicate == "wp-spawned-for") spawned_for = a.args[1];
  }
  for (const char* k : {"wp-ring1-color", "wp-ring2-color", "wp-ring3-color"})
    for (const auto& a : after.atoms)
      if (a.predicate == k && a.args.size() == 2 && a.args[0] == w && a.args[1] != "RING_NONE")
        rings.push_back(static_cast<domain::RingColor>(index_of(a.args[1], kRing)));
  const bool usable = after.holds(Atom{"wp-usable", {w}});
  FactStore& wm = sink.wm;
  wm.set_only(Pred::SpawnedFor, w, spawned_for.empty() ? std::nullopt : std::optional<Fact>(Fact{Pred::SpawnedFor, {w, spawned_for}}));
  if (!usable || loc.empty()) {
    forget_workpiece(wm, w);
    return;
  }
  wm.set_only(Pred::Wp, w, Fact{Pred::Wp, {w}});
  const auto base_code = static_cast<domain::BaseColor>(index_of(base, kBase));
  wm.set_only(Pred::WpCol, w, Fact{Pred::WpCol, {w, base_code, rings, static_cast<domain::CapColor>(index_of(cap, kCap))}});
  wm.set_only(Pred::WpAt, w, held ? std::nullopt : std::optional<Fact>(Fact{Pred::WpAt, {w, loc[0], side_of(loc[1])}}));
  wm.set_only(Pred::WpHeld, w, held ? std::optional<Fact>(Fact{Pred::WpHeld, {w, loc[0]}}) : std::nullopt);
}

// Rewrites the buffered cap, the slide count and the shelf of machine `m`.
void write_machine(const PddlView& view, const pddl::State& after, const std::string& m, PddlSink& sink) {
  std::optional<Fact> buffered, filled;
  for (const auto& a : after.atoms) {
    if (a.args.empty() || a.args[0] != m) continue;
    if (a.predicate == "cs-buffered") buffered = Fact{Pred::CsBuffered, {m, static_cast<domain::CapColor>(index_of(a.args[1], kCap))}};
    if (a.predicate == "rs-filled-with" && a.args[1] != "ZERO") filled = Fact{Pred::RsFilled, {m, index_of(a.args[1], kNum)}};
  }
  if (view.state.holds(Atom{"cs-can-perform", {m, "RETRIEVE_CAP"}}) || view.state.holds(Atom{"cs-can-perform", {m, "MOUNT_CAP"}}))
    sink.wm.set_only(Pred::CsBuffered, m, buffered);
  if (view.state.holds(Atom{"mps-type", {m, "RS"}})) sink.wm.set_only(Pred::RsFilled, m, filled);
  for (int n = 0; n < 3; ++n) {
    const bool was_free = view.state.holds(Atom{"spot-free", {m, kSpot[static_cast<std::size_t>(n)]}});
    const bool free = after.holds(Atom{"spot-free", {m, kSpot[static_cast<std::size_t>(n)]}});
    const Fact taken{Pred::ShelfTaken, {m, n}};
    if (free && !was_free) sink.wm.assert_fact(taken);
    if (!free && was_free) sink.wm.retract(taken);
  }
}

}  // namespace

void write_back(const pddl::ActionModel& model, const PddlView& view, const pddl::Effects& e, PddlSink sink) {
  pddl::State after = view.state;
  model.apply(e, after);
  std::set<std::string> wps, machines;
  auto touched = [&](const Atom& a) {
    const std::string& p = a.predicate;
    if (kPrivate.count(p)) return;
    if (p == "holding" && a.args.size() == 2) wps.insert(a.args[1]);
    else if ((p.rfind("wp-", 0) == 0) && !a.args.empty()) wps.insert(a.args[0]);
    else if ((p == "cs-buffered" || p == "rs-filled-with" || p == "spot-free") && !a.args.empty()) machines.insert(a.args[0]);
  };
  for (const auto& a : e.del) touched(a);
  for (const auto& a : e.add) touched(a);
  // the goal's private atoms
  for (const auto& a : e.del)
    if (kPrivate.count(a.predicate)) sink.private_atoms.erase(a);
  for (const auto& a : e.add)
    if (kPrivate.count(a.predicate)) sink.private_atoms.insert(a);
  // the robot
  for (const auto& a : e.add) {
    if (a.predicate == "at" && a.args.size() == 3) {
      const std::string& loc = a.args[1];
      sink.at_place = loc == "START" ? RobotPlace{} : RobotPlace{loc, a.args[2]};
    }
    if (a.predicate == "entered-field") sink.entered_field = true;
  }
  for (const auto& w : wps) write_workpiece(after, w, sink);
  for (const auto& m : machines) write_machine(view, after, m, sink);
}

}  // namespace rcll::agent
