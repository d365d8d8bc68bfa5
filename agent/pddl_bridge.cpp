#include "agent/pddl_bridge.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "agent/action.h"
#include "agent/exec_config.h"
#include "agent/exec_state.h"
#include "agent/fact_pddl.h"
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
  // a shared fact: the domain's atom itself (fact_pddl.h)
  void add(const Fact& f) {
    if (auto a = domain_atom(f)) s.atoms.insert(std::move(*a));
  }
  // a workpiece's five colours, *_NONE where it has none (closed world)
  void colours(const std::string& w, const std::vector<Fact>& have) {
    for (Pred p : kColourPreds) {
      std::string value = constant_name(arg_kind(p, 1), 0);
      for (const auto& f : have)
        if (f.pred == p) value = f.arg_text(1);
      add(to_string(p), {w, value});
    }
  }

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
    for (const auto& h : c.st.wm.query(Pred::Holding))
      if (h.obj(0) == ro) {
        add(h);
        holds = true;
      }
    if (!holds) add("can-hold", {r});
  }

  void machine(const std::string& m) {
    if (!done.insert(m).second) return;
    s.add_object(m, "mps");
    const MachineView* v = c.st.refbox.machine(m);
    // the refbox's type, else the name's; none for a name that is no machine
    const bool known = (v && v->type) || domain::is_machine_name(m);
    const domain::MachineType type = v && v->type ? *v->type : known ? domain::machine_type(m) : domain::MachineType::BS;
    if (known) add("mps-type", {m, domain::to_string(type)});
    if (!m.empty()) add("mps-team", {m, m[0] == 'M' ? "MAGENTA" : "CYAN"});
    if (v && v->state) add("mps-state", {m, domain::to_string(*v->state)});
    for (const auto side : {domain::Side::Input, domain::Side::Output})
      if (c.side_free(m, side)) add("mps-side-free", {m, domain::to_string(side)});
    if (locks.state(m) == LockState::Acquired) add("locked", {m});
    for (const char* side : {"INPUT", "OUTPUT", "WAIT"})
      if (locks.state(LockName::location(m, side).name) == LockState::Acquired) add("location-locked", {m, side});
    if (known && type == domain::MachineType::CS) {
      if (auto f = c.st.wm.find(Pred::CsBuffered, 0, m)) add(*f);
      add("cs-can-perform", {m, c.cs_buffered(m) != domain::CapColor::None ? "MOUNT_CAP" : "RETRIEVE_CAP"});
      add("cs-color", {m, pddl_name(c.cs_color(m))});
    }
    if (known && type == domain::MachineType::RS) {
      if (v)
        for (int col : v->ring_colors)
          if (col > 0 && col <= static_cast<int>(domain::RingColor::Yellow)) add("rs-ring-spec", {m, pddl_ring(col), pddl_num(c.ring_cost(col))});
      if (auto f = c.st.wm.find(Pred::RsFilledWith, 0, m)) add(*f);
      else add("rs-filled-with", {m, "ZERO"});
    }
  }

  // Shelf of CS m; the carrier in `slot` is called `cc` (the action's), the others CC-<m>-<n>.
  void shelf(const std::string& m, int slot, const std::string& cc) {
    for (int n = 0; n < 3; ++n) {
      const std::string spot = pddl_spot(n);
      if (const Fact gone{Pred::SpotFree, {m, Val::spot(n)}}; c.st.wm.has(gone)) {
        add(gone);
        continue;
      }
      const std::string w = n == slot && !cc.empty() ? cc : "CC-" + m + "-" + std::to_string(n);
      s.add_object(w, "cap-carrier");
      add("wp-on-shelf", {w, m, spot});
      colours(w, colour_facts(w, domain::BaseColor::Clear, {}, c.cs_color(m)));
    }
  }

  // A usable workpiece (wp-usable) with its place (held wins) and colours (*_NONE without an
  // atom); the last fact of each kind counts, as in Ctx::workpieces(). Else a spawned one
  // (wp-spawned-for), not yet usable: wp-unused and no colours.
  void workpiece(const std::string& w) {
    if (!done.insert(w).second) return;
    const Obj wo(w);
    std::optional<Fact> at, held;
    std::vector<Fact> col;
    for (Pred p : kColourPreds)
      for (const auto& f : c.st.wm.query(p))
        if (f.obj(0) == wo) col.push_back(f);
    for (const auto& f : c.st.wm.query(Pred::WpAt))
      if (f.obj(0) == wo) at = f;
    for (const auto& f : c.st.wm.query(Pred::Holding))
      if (f.obj(1) == wo) held = f;
    if (c.st.wm.has({Pred::WpUsable, {w}})) {
      const bool carrier = std::any_of(col.begin(), col.end(), [](const Fact& f) { return f.pred == Pred::WpBaseColor && f.base(1) == domain::BaseColor::Clear; });
      s.add_object(w, carrier || w.rfind("CC-", 0) == 0 ? "cap-carrier" : "workpiece");
      add("wp-usable", {w});
      if (held && !held->obj(0).empty()) add(*held);
      else if (at && !at->obj(1).empty()) add(*at);
      colours(w, col);
      return;
    }
    s.add_object(w, w.rfind("CC-", 0) == 0 ? "cap-carrier" : "workpiece");
    for (const auto& a : c.st.wm.query(Pred::WpSpawnedFor))
      if (a.obj(0) == wo) {
        s.add_object(a.name(1), "robot");
        add(a);
        add("wp-unused", {w});
        colours(w, {});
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
      args = {r, w, m, pddl_spot(slot)};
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
        args.push_back(pddl_name(v && i < static_cast<int>(v->rings.size()) ? v->rings[static_cast<std::size_t>(i)] : domain::RingColor::None));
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
      while (spot < 2 && !c.st.wm.has({Pred::SpotFree, {m, Val::spot(spot)}})) ++spot;
      pr.shelf(m, -1, "");
      const std::string cc = "CC-" + m + "-" + std::to_string(spot);
      pr.s.add_object(cc, "cap-carrier");
      args = {m, pddl_spot(spot), cc, pddl_name(c.cs_color(m))};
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

// Rewrites the facts of workpiece `w` from the state after the effects: its atoms there, but a
// place only when not held, and no *_NONE colour; a piece neither usable nor anywhere is
// forgotten (a base reserved by wp-spawned-for stays reserved).
void write_workpiece(const pddl::State& after, const std::string& w, FactStore& wm) {
  wm.set_only(Pred::WpSpawnedFor, w, last_state_fact(after, Pred::WpSpawnedFor, w));
  const auto held = last_state_fact(after, Pred::Holding, w);
  const auto at = held ? std::nullopt : last_state_fact(after, Pred::WpAt, w);
  if (!last_state_fact(after, Pred::WpUsable, w) || (!held && !at)) {
    forget_workpiece(wm, w);
    return;
  }
  wm.set_only(Pred::WpUsable, w, Fact{Pred::WpUsable, {w}});
  for (Pred p : kColourPreds) {
    auto f = last_state_fact(after, p, w);
    wm.set_only(p, w, f && f->kept() ? f : std::nullopt);
  }
  wm.set_only(Pred::WpAt, w, at);
  wm.set_only(Pred::Holding, w, held);
}

// Rewrites the buffered cap (a CS), the slide count (an RS) and the shelf spots that changed.
void write_machine(const PddlView& view, const pddl::State& after, const std::string& m, FactStore& wm) {
  auto kept = [&](Pred p) {
    auto f = last_state_fact(after, p, m);
    return f && f->kept() ? f : std::nullopt;
  };
  if (view.state.holds(Atom{"cs-can-perform", {m, "RETRIEVE_CAP"}}) || view.state.holds(Atom{"cs-can-perform", {m, "MOUNT_CAP"}}))
    wm.set_only(Pred::CsBuffered, m, kept(Pred::CsBuffered));
  if (view.state.holds(Atom{"mps-type", {m, "RS"}})) wm.set_only(Pred::RsFilledWith, m, kept(Pred::RsFilledWith));
  const auto before = state_facts(view.state, Pred::SpotFree, m), now = state_facts(after, Pred::SpotFree, m);
  for (const auto& f : before)
    if (std::find(now.begin(), now.end(), f) == now.end()) wm.retract(f);
  for (const auto& f : now)
    if (std::find(before.begin(), before.end(), f) == before.end()) wm.assert_fact(f);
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
  for (const auto& w : wps) write_workpiece(after, w, sink.wm);
  for (const auto& m : machines) write_machine(view, after, m, sink.wm);
}

}  // namespace rcll::agent
