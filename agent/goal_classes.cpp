#include "agent/goal_classes.h"

#include <algorithm>
#include <cstdlib>

#include "agent/executive.h"
#include "agent/find_ptr.h"
#include "domain/geometry2d.h"

namespace rcll::agent {

// Formulation (the queries it reads are Ctx's, world_queries.cpp)

using MS = domain::MachineState;
using MT = domain::MachineType;
using domain::BaseColor;
using domain::CapColor;

namespace {

std::string str(int v) { return std::to_string(v); }

// Base priorities of the production leaves (cx-agent-2019.md 3.3 and 7), in one place.
// Formulation adds d = 1 - dist/16.124 where the digest says "+d", and the listed bonuses.
struct LeafPriority {
  const char* cls;
  const char* node;   // default tree node
  double base;
  const char* adjust; // what formulation adds
};
constexpr LeafPriority kLeafPriorities[] = {
    {"DELIVER", "DELIVER-PRODUCTS", 100, "-1 if competitive and LOW (URGENT if HIGH)"},
    {"RESET-MPS", "URGENT", 98, ""},
    {"PROCESS-MPS", "(MPS-HANDLING-MAINTAIN)", 98, ""},
    {"CLEAR-MPS-BS", "URGENT", 97, ""},
    {"PRODUCE-CX", "INTERMEDEATE-STEPS", 93, "+complexity (C1 94, C2 95, C3 96)"},
    {"MOUNT-NEXT-RING", "INTERMEDEATE-STEPS", 92, "+ring position"},
    {"MOUNT-FIRST-RING", "INTERMEDEATE-STEPS", 91, "+d"},
    {"PRODUCE-C0", "INTERMEDEATE-STEPS", 90, "+d, -1 if competitive and LOW"},
    {"CLEAR-MPS-CS", "CLEAR", 70, "+1 if the CS input is occupied"},
    {"CLEAR-MPS-RS", "CLEAR", 55, ""},
    {"FILL-CAP", "PREPARE-CAPS", 50, "+d, +1 if a started order needs the colour"},
    {"WAIT-FOR-MPS-PROCESS", "WAIT-FOR-PROCESS", 45, ""},
    {"GET-BASE-TO-FILL-RS", "PREPARE-RINGS", 40, "+d"},
    {"GET-SHELF-TO-FILL-RS", "PREPARE-RINGS", 30, "+d"},
    {"FILL-RS", "PREPARE-RINGS", 30, "+boost (2 started order, 1 first ring) +d, -1 if DOWN"},
    {"DISCARD-UNKNOWN", "NO-PROGRESS", 10, ""},
    {"WAIT", "NO-PROGRESS", 2, ""},
    {"GO-WAIT", "NO-PROGRESS", 1, "+0.01 d (nearer zones first)"},
};
double base(const char* cls) {
  for (const auto& e : kLeafPriorities)
    if (std::string(e.cls) == cls) return e.base;
  return 0;
}

// Production lead times (seconds before the delivery window a product is started / capped), so
// finished products do not block machine outputs for minutes. The 2019 agent declared such
// windows but did not use them; here they are used.
constexpr double kCapLead = 150;
constexpr double kKeepProductS = 90;  // seconds a robot keeps a product it cannot use before discarding it
double start_lead(int complexity) { return complexity == 1 ? 300 : complexity == 2 ? 400 : 500; }

Goal leaf(const std::string& cls, double prio, Params p, std::vector<std::string> req) {
  Goal g;
  g.cls = cls;
  g.sub = SubType::Simple;
  g.priority = prio;
  g.params = std::move(p);
  g.required = std::move(req);
  return g;
}

std::string rings_str(const Rings& r) {
  std::string s;
  for (auto x : r) s += code(x);
  return s.empty() ? "0" : s;
}

// The order's base and its first k rings are the workpiece's (which has at least k).
bool prefix_matches(const WorkpieceView& w, const order_t& o, int k) {
  if (w.base != base_of(o) || static_cast<int>(w.rings.size()) < k) return false;
  for (int i = 0; i < k; ++i)
    if (w.rings[static_cast<std::size_t>(i)] != ring_of(o, i)) return false;
  return true;
}

bool colours_match(const WorkpieceView& w, const order_t& o) {
  return w.cap == cap_of(o) && static_cast<int>(w.rings.size()) == o.nrings && prefix_matches(w, o, o.nrings);
}

// A bare base this robot holds that is bound to `order` (or unbound), right colour.
bool holds_base_for(const Ctx& c, const order_t& o, std::string& wp) {
  const std::string h = c.held();
  if (h.empty()) return false;
  auto w = c.wp(h);
  if (!w || w->base != base_of(o) || !w->rings.empty() || w->cap != CapColor::None) return false;
  if (w->order != 0 && w->order != o.id) return false;
  if (w->order == 0 && c.order_started(o.id)) return false;
  wp = h;
  return true;
}

// The BS side to fetch from: OUTPUT unless only INPUT is free.
std::string bs_side(const Ctx& c) {
  const std::string bs = c.mname("BS");
  if (c.ex.state().refbox.machine(bs) && c.side_free(bs, domain::Side::Output)) return "OUTPUT";
  return c.side_free(bs, domain::Side::Input) ? "INPUT" : "OUTPUT";
}

bool competitive_high(const Ctx& c, const order_t& o) { return o.competitive && c.cfg.competitive_priority == "HIGH"; }
bool competitive_low(const Ctx& c, const order_t& o) { return o.competitive && c.cfg.competitive_priority == "LOW"; }

void f_reset_mps(const Ctx& c, std::vector<Candidate>& out) {
  for (const auto& a : c.st.wm.query(Pred::ResetMps))
    out.push_back({leaf("RESET-MPS", base("RESET-MPS"), {{"r", c.robot()}, {"m", a.name(0)}}, {a.name(0)}), "URGENT"});
}

void f_clear_mps(const Ctx& c, std::vector<Candidate>& out) {
  if (!c.held().empty()) return;
  for (const auto& w : c.workpieces()) {
    if (w.machine.empty() || !w.side) continue;
    const std::string& m = w.machine;
    const auto* mv = c.st.refbox.machine(m);
    if (!mv || mv->state != MS::ReadyAtOutput) continue;
    double prio = -1;
    std::string node = "CLEAR";
    if (mv->type == MT::BS) {
      if (c.ex.lock_taken(m)) continue;  // a robot is fetching its base there
      prio = base("CLEAR-MPS-BS");
      node = "URGENT";
    } else if (mv->type == MT::CS && w.side == domain::Side::Output) {
      if (w.cap == CapColor::None && w.base == BaseColor::Clear) prio = base("CLEAR-MPS-CS") + (c.side_free(m, domain::Side::Input) ? 0 : 1);
      else if (w.order != 0) {
        auto it = c.st.refbox.orders.find(w.order);
        if (it == c.st.refbox.orders.end() || it->second.delivery_period_end < c.game_time || !c.order_open(w.order))
          prio = base("CLEAR-MPS-CS");
      } else if (w.cap == CapColor::None) prio = base("CLEAR-MPS-CS");
    } else if (mv->type == MT::RS && w.side == domain::Side::Output) {
      if (w.cap == CapColor::None && (w.order == 0 || !c.order_open(w.order))) prio = base("CLEAR-MPS-RS");
      auto it = c.st.refbox.orders.find(w.order);
      if (w.cap == CapColor::None && w.order && it != c.st.refbox.orders.end() && !c.cap_available(cap_of(it->second)))
        prio = base("CLEAR-MPS-RS");  // its ring points are earned; free the RS
    }
    if (prio < 0) continue;
    const std::string side = domain::to_string(*w.side);
    out.push_back({leaf("CLEAR-MPS", prio, {{"robot", c.robot()}, {"mps", m}, {"wp", w.id}, {"side", side}}, {m + "-" + side, w.id}),
                   node});
  }
}

void f_deliver(const Ctx& c, std::vector<Candidate>& out) {
  const std::string ds = c.mname("DS");
  if (!c.usable(ds)) return;
  const std::string held = c.held();
  for (const auto& w : c.workpieces()) {
    if (!w.order) continue;
    auto it = c.st.refbox.orders.find(w.order);
    if (it == c.st.refbox.orders.end()) continue;
    const order_t& o = it->second;
    if (!colours_match(w, o)) continue;
    if (c.delivered(o) >= o.quantity_requested) continue;
    if (!(o.delivery_period_begin < c.game_time + 60)) continue;
    const bool holding_it = w.id == held;
    if (!holding_it) {
      if (!held.empty() || w.machine.empty() || w.side != domain::Side::Output) continue;
      const auto* mv = c.st.refbox.machine(w.machine);
      if (!mv || (mv->type != MT::CS && mv->type != MT::SS) || mv->state != MS::ReadyAtOutput) continue;
    }
    Params p{{"robot", c.robot()}, {"mps", holding_it ? "" : w.machine}, {"order", str(o.id)}, {"wp", w.id},
             {"ds", ds}, {"ds-gate", str(o.delivery_gate)}, {"base-color", str(o.base_color)},
             {"ring-colors", rings_str(w.rings)}, {"cap-color", str(o.cap_color)}};
    std::vector<std::string> req{"order-" + str(o.id), w.id};
    if (!holding_it) req.insert(req.begin(), w.machine + "-OUTPUT");
    const double prio = base("DELIVER") - (competitive_low(c, o) ? 1 : 0);
    out.push_back({leaf("DELIVER", prio, p, req), competitive_high(c, o) ? "URGENT" : "DELIVER-PRODUCTS"});
  }
}

// Shared by PRODUCE-C0 and MOUNT-FIRST-RING: which wp to use (spawned + fetch, or held).
bool first_step_wp(const Ctx& c, const order_t& o, std::string& wp, bool& holding) {
  holding = holds_base_for(c, o, wp);
  if (holding) return true;
  if (!c.held().empty()) return false;
  if (c.order_started(o.id)) return false;
  if (!c.bs_usable()) return false;
  wp = c.spawned();
  return !wp.empty();
}

void f_produce_c0(const Ctx& c, std::vector<Candidate>& out) {
  for (const auto& [id, o] : c.st.refbox.orders) {
    if (o.complexity != 0 || !c.order_allowed(o)) continue;
    if (c.delivered(o) >= o.quantity_requested) continue;
    if (!(o.delivery_period_begin < c.game_time + 150 && o.delivery_period_end > c.game_time + 30)) continue;
    std::string wp;
    bool holding = false;
    if (!first_step_wp(c, o, wp, holding)) continue;
    for (const auto& cs : c.machines_of(MT::CS)) {
      if (!c.usable(cs) || !c.side_free(cs, domain::Side::Input) || !c.side_free(cs, domain::Side::Output) || c.handling_pending(cs)) continue;
      if (c.cs_buffered(cs) != cap_of(o)) continue;
      Params p{{"robot", c.robot()}, {"bs", c.mname("BS")}, {"bs-side", bs_side(c)}, {"bs-color", str(o.base_color)},
               {"mps", cs}, {"cs-color", str(o.cap_color)}, {"order", str(o.id)}, {"wp", wp}};
      double prio = base("PRODUCE-C0") + c.d(holding ? cs + "-INPUT" : c.mname("BS") + "-" + p["bs-side"]) - (competitive_low(c, o) ? 1 : 0);
      out.push_back({leaf("PRODUCE-C0", prio, p, {cs + "-INPUT", "order-" + str(o.id), wp}),
                     competitive_high(c, o) ? "URGENT" : "INTERMEDEATE-STEPS"});
    }
  }
}

// Where this robot gets an intermediate product from: "" when it holds it, else the RS at whose
// output it is ready (with the gripper free); nullopt when it cannot get it.
std::optional<std::string> fetch_from(const Ctx& c, const WorkpieceView& w, const std::string& held) {
  if (w.id == held) return std::string();
  if (!held.empty() || w.side != domain::Side::Output) return std::nullopt;
  const auto* mv = c.st.refbox.machine(w.machine);
  if (!mv || mv->type != MT::RS || mv->state != MS::ReadyAtOutput) return std::nullopt;
  return w.machine;
}

bool blocked(const Ctx& c, const order_t& o) {
  (void)c;
  (void)o;
  return false;  // (blocked C2/C3) is part of order_allowed()
}

void f_mount_first_ring(const Ctx& c, std::vector<Candidate>& out) {
  for (const auto& [id, o] : c.st.refbox.orders) {
    if (o.complexity == 0 || o.nrings < 1 || !c.order_allowed(o) || blocked(c, o)) continue;
    if (c.delivered(o) >= o.quantity_requested) continue;
    if (!(o.delivery_period_end > c.game_time + 30)) continue;
    if (!(o.delivery_period_begin < c.game_time + start_lead(o.complexity))) continue;
    if (!c.cap_available(cap_of(o))) continue;  // the shelves are not refilled: no cap, no product
    const int col = o.ring_colors[0];
    const std::string rs = c.rs_for_ring(col);
    if (rs.empty() || !c.usable(rs) || c.handling_pending(rs)) continue;
    const int cost = c.ring_cost(col);
    if (c.rs_filled(rs) < cost) continue;
    if (!c.side_free(rs, domain::Side::Input) || !c.side_free(rs, domain::Side::Output)) continue;
    if (c.st.wm.has({Pred::KeepFree, {rs}})) continue;
    // deadlock guard: another RS keeps a free output for products moving on
    bool other_free = false;
    for (const auto& r2 : c.machines_of(MT::RS)) other_free |= r2 != rs && c.side_free(r2, domain::Side::Output);
    if (!other_free) continue;
    std::string wp;
    bool holding = false;
    if (!first_step_wp(c, o, wp, holding)) continue;
    Params p{{"robot", c.robot()}, {"bs", c.mname("BS")}, {"bs-side", bs_side(c)}, {"bs-color", str(o.base_color)},
             {"mps", rs}, {"ring-color", str(col)}, {"ring-pos", "1"}, {"rs-before", str(c.rs_filled(rs))},
             {"rs-after", str(c.rs_filled(rs) - cost)}, {"rs-req", str(cost)}, {"order", str(o.id)}, {"wp", wp}};
    double prio = base("MOUNT-FIRST-RING") + c.d(holding ? rs + "-INPUT" : c.mname("BS") + "-" + p["bs-side"]);
    out.push_back({leaf("MOUNT-FIRST-RING", prio, p, {rs + "-INPUT", "order-" + str(o.id), wp}), "INTERMEDEATE-STEPS"});
  }
}

void f_mount_next_ring(const Ctx& c, std::vector<Candidate>& out) {
  const std::string held = c.held();
  for (const auto& [w, op] : c.open_products()) {
    const order_t& o = *op;
    const int k = static_cast<int>(w.rings.size());
    if (o.complexity < 2 || k < 1 || k >= o.nrings || !prefix_matches(w, o, k)) continue;
    const auto source = fetch_from(c, w, held);
    if (!source) continue;
    const std::string prev = *source;
    const int col = o.ring_colors[k];
    const std::string rs = c.rs_for_ring(col);
    if (rs.empty() || !c.usable(rs) || c.handling_pending(rs)) continue;
    const int cost = c.ring_cost(col);
    if (c.rs_filled(rs) < cost || !c.side_free(rs, domain::Side::Input)) continue;
    // The target's output may still hold another product: the put waits until that one is
    // taken (two products crossing between the two RS resolve this way).
    if (c.st.wm.has({Pred::KeepFree, {rs}}) && prev != rs) continue;
    Params p{{"robot", c.robot()}, {"prev-rs", prev}, {"prev-rs-side", prev.empty() ? "" : "OUTPUT"}, {"wp", w.id},
             {"mps", rs}, {"ring-color", str(col)}, {"ring-pos", str(k + 1)}, {"rs-before", str(c.rs_filled(rs))},
             {"rs-after", str(c.rs_filled(rs) - cost)}, {"rs-req", str(cost)}, {"order", str(o.id)}};
    std::vector<std::string> req{rs + "-INPUT", w.id};
    if (!prev.empty() && prev + "-OUTPUT" != rs + "-INPUT") req.insert(req.begin() + 1, prev + "-OUTPUT");
    out.push_back({leaf("MOUNT-NEXT-RING", base("MOUNT-NEXT-RING") + (k + 1), p, req), "INTERMEDEATE-STEPS"});
  }
}

void f_produce_cx(const Ctx& c, std::vector<Candidate>& out) {
  const std::string held = c.held();
  for (const auto& [w, op] : c.open_products()) {
    const order_t& o = *op;
    if (o.complexity < 1 || static_cast<int>(w.rings.size()) != o.nrings || !prefix_matches(w, o, o.nrings)) continue;
    const auto source = fetch_from(c, w, held);
    if (!source) continue;
    const std::string rs = *source;
    if (!(o.delivery_period_begin < c.game_time + kCapLead)) continue;  // do not park products at a CS output
    for (const auto& cs : c.machines_of(MT::CS)) {
      if (!c.usable(cs) || !c.side_free(cs, domain::Side::Input) || !c.side_free(cs, domain::Side::Output) || c.handling_pending(cs)) continue;
      if (c.cs_buffered(cs) != cap_of(o)) continue;
      Params p{{"robot", c.robot()}, {"wp", w.id}, {"rs", rs}, {"mps", cs}, {"cs-color", str(o.cap_color)},
               {"order", str(o.id)}};
      std::vector<std::string> req{cs + "-INPUT", w.id};
      if (!rs.empty()) req.insert(req.begin() + 1, rs + "-OUTPUT");
      out.push_back({leaf("PRODUCE-CX", base("PRODUCE-CX") + o.complexity, p, req), "INTERMEDEATE-STEPS"});
    }
  }
}

void f_fill_cap(const Ctx& c, std::vector<Candidate>& out) {
  // holding a cap carrier whose put failed: bring it to a CS of its colour (caps are scarce)
  const std::string h = c.held();
  if (!h.empty()) {
    auto w = c.wp(h);
    if (!w || w->base != BaseColor::Clear || w->cap == CapColor::None) return;
    for (const auto& cs : c.machines_of(MT::CS)) {
      if (!c.usable(cs) || c.cs_buffered(cs) != CapColor::None || c.handling_pending(cs) || c.cs_color(cs) != w->cap) continue;
      if (!c.side_free(cs, domain::Side::Input) || !c.side_free(cs, domain::Side::Output)) continue;
      Params p{{"robot", c.robot()}, {"mps", cs}, {"cc", h}, {"slot", ""}, {"cap-color", code(w->cap)}};
      out.push_back({leaf("FILL-CAP", base("FILL-CAP") + c.d(cs + "-INPUT"), p, {cs + "-INPUT", h}), "PREPARE-CAPS"});
    }
    return;
  }
  for (const auto& cs : c.machines_of(MT::CS)) {
    if (!c.usable(cs) || c.cs_buffered(cs) != CapColor::None || c.handling_pending(cs)) continue;
    if (!c.side_free(cs, domain::Side::Input) || !c.side_free(cs, domain::Side::Output)) continue;
    const int slot = c.shelf_slot(cs);
    if (slot < 0) continue;
    const CapColor col = c.cs_color(cs);
    bool needed = false;
    for (const auto& [id, o] : c.st.refbox.orders) needed |= cap_of(o) == col && c.order_started(id);
    const std::string cc = "CC-" + cs + "-" + std::to_string(slot) + "-" + std::to_string(static_cast<long long>(c.now * 10));
    Params p{{"robot", c.robot()}, {"mps", cs}, {"cc", cc}, {"slot", std::to_string(slot)}, {"cap-color", code(col)}};
    double prio = base("FILL-CAP") + c.d(cs + "-INPUT") + (needed ? 1 : 0);
    out.push_back({leaf("FILL-CAP", prio, p, {cs + "-INPUT", cs + "-SHELF"}), "PREPARE-CAPS"});
  }
}

bool ring_bases_needed(const Ctx& c, const std::string& rs, int& boost) {
  boost = 0;
  const auto* mv = c.st.refbox.machine(rs);
  if (!mv) return false;
  bool needed = false;
  for (const auto& [id, o] : c.st.refbox.orders) {
    if (o.complexity == 0 || !c.order_allowed(o) || c.delivered(o) >= o.quantity_requested) continue;
    for (int i = 0; i < o.nrings; ++i) {
      const int col = o.ring_colors[i];
      if (std::find(mv->ring_colors.begin(), mv->ring_colors.end(), col) == mv->ring_colors.end()) continue;
      if (c.ring_cost(col) == 0) continue;
      needed = true;
      if (c.order_started(id) && c.rs_filled(rs) < c.ring_cost(col)) boost = std::max(boost, 2);
      else if (i == 0 && !c.order_started(id)) boost = std::max(boost, 1);
    }
  }
  return needed;
}

void f_get_base_to_fill_rs(const Ctx& c, std::vector<Candidate>& out) {
  if (!c.held().empty() || !c.bs_usable()) return;
  const std::string wp = c.spawned();
  if (wp.empty()) return;
  for (const auto& rs : c.machines_of(MT::RS)) {
    int boost = 0;
    if (!c.usable(rs) || c.rs_filled(rs) > 2 || !ring_bases_needed(c, rs, boost)) continue;
    int color = 1;
    if (!c.st.refbox.orders.empty()) color = c.st.refbox.orders.begin()->second.base_color;
    const std::string side = bs_side(c);
    Params p{{"robot", c.robot()}, {"bs", c.mname("BS")}, {"bs-side", side}, {"bs-color", str(color)}, {"wp", wp}};
    out.push_back({leaf("GET-BASE-TO-FILL-RS", base("GET-BASE-TO-FILL-RS") + c.d(c.mname("BS") + "-" + side), p, {wp}), "PREPARE-RINGS"});
    return;
  }
}

void f_get_shelf_to_fill_rs(const Ctx& c, std::vector<Candidate>& out) {
  if (!c.held().empty()) return;
  if (!c.cfg.refill_shelves && c.bs_usable()) return;  // shelf caps are scarce: bases come from the BS
  bool need = false;
  for (const auto& rs : c.machines_of(MT::RS)) {
    int boost = 0;
    need |= c.usable(rs) && c.rs_filled(rs) < 3 && ring_bases_needed(c, rs, boost);
  }
  if (!need) return;
  for (const auto& cs : c.machines_of(MT::CS)) {
    if (!c.usable(cs)) continue;
    const int slot = c.shelf_slot(cs);
    if (slot < 0) continue;
    const std::string cc = "CC-" + cs + "-" + std::to_string(slot) + "-" + std::to_string(static_cast<long long>(c.now * 10));
    Params p{{"robot", c.robot()}, {"mps", cs}, {"cc", cc}, {"slot", std::to_string(slot)}, {"cap-color", code(c.cs_color(cs))}};
    out.push_back({leaf("GET-SHELF-TO-FILL-RS", base("GET-SHELF-TO-FILL-RS") + c.d(cs + "-INPUT"), p, {cc, cs + "-SHELF"}), "PREPARE-RINGS"});
  }
}

void f_fill_rs(const Ctx& c, std::vector<Candidate>& out) {
  const std::string h = c.held();
  if (h.empty()) return;
  auto w = c.wp(h);
  if (!w || w->order != 0 || w->cap != CapColor::None || !w->rings.empty()) return;
  for (const auto& rs : c.machines_of(MT::RS)) {
    const auto s = c.mstate(rs);
    if (!s || *s == MS::Broken || c.rs_filled(rs) > 2) continue;
    int boost = 0;
    if (!ring_bases_needed(c, rs, boost)) continue;
    Params p{{"robot", c.robot()}, {"mps", rs}, {"wp", h}, {"rs-before", str(c.rs_filled(rs))},
             {"rs-after", str(c.rs_filled(rs) + 1)}};
    double prio = base("FILL-RS") + boost + c.d(rs + "-INPUT") - (*s == MS::Down ? 1 : 0);
    out.push_back({leaf("FILL-RS", prio, p, {rs, h}), "PREPARE-RINGS"});
  }
}

void f_discard(const Ctx& c, std::vector<Candidate>& out) {
  const std::string h = c.held();
  if (h.empty()) return;
  // a product of an open order is kept a while (e.g. its RS is being refilled after a failed put)
  auto w = c.wp(h);
  auto oit = w ? c.st.refbox.orders.find(w->order) : c.st.refbox.orders.end();
  const bool capped = w && w->cap != CapColor::None;
  const bool cap_ok = capped || (w && oit != c.st.refbox.orders.end() && c.cap_available(cap_of(oit->second)));
  const bool product = w && w->order && c.order_open(w->order) && (!w->rings.empty() || capped) && cap_ok;
  const bool capped_carrier = capped && w->base == BaseColor::Clear;
  if ((product || capped_carrier) && c.st.held_seen == h && c.now - c.st.held_since < kKeepProductS) return;
  out.push_back({leaf("DISCARD-UNKNOWN", base("DISCARD-UNKNOWN"), {{"robot", c.robot()}, {"wp", h}}, {h}), "NO-PROGRESS"});
}

void f_wait_for_process(const Ctx& c, std::vector<Candidate>& out) {
  if (!c.held().empty()) return;
  const auto& zones = c.st.geometry.wait_zones();
  if (zones.empty()) return;
  std::string pos = zones[static_cast<std::size_t>(c.cfg.robot - 1) % zones.size()].name;
  for (const auto& z : zones)
    if (c.st.at_place.name() == z.name) pos = z.name;
  out.push_back({leaf("WAIT-FOR-MPS-PROCESS", base("WAIT-FOR-MPS-PROCESS"), {{"robot", c.robot()}, {"pos", pos}}, {"WAIT-PROCESS", pos}),
                 "WAIT-FOR-PROCESS"});
}

void f_wait(const Ctx& c, std::vector<Candidate>& out) {
  for (const auto& z : c.st.geometry.wait_zones())
    if (c.stands_at(z.name))
      out.push_back({leaf("WAIT", base("WAIT"), {{"r", c.robot()}, {"point", z.name}}, {z.name}), "NO-PROGRESS"});
}

void f_go_wait(const Ctx& c, std::vector<Candidate>& out) {
  const auto& zones = c.st.geometry.wait_zones();
  for (std::size_t i = 0; i < zones.size(); ++i) {
    if (c.stands_at(zones[i].name)) continue;
    // nearer zones first
    out.push_back({leaf("GO-WAIT", base("GO-WAIT") + 0.01 * c.d(zones[i].name), {{"r", c.robot()}, {"point", zones[i].name}}, {zones[i].name}),
                   "NO-PROGRESS"});
  }
}

}  // namespace

const std::vector<TreeNode>& production_tree() {
  // name, parent, priority (cx-agent-2019.md 3.2; "INTERMEDEATE" as spelled in the original)
  static const std::vector<TreeNode> t = {
      {"PRODUCTION-SELECTOR", "", 1},
      {"URGENT", "PRODUCTION-SELECTOR", 4},
      {"FULFILL-ORDERS", "PRODUCTION-SELECTOR", 3},
      {"DELIVER-PRODUCTS", "FULFILL-ORDERS", 2},
      {"INTERMEDEATE-STEPS", "FULFILL-ORDERS", 1},
      {"PREPARE-RESOURCES", "PRODUCTION-SELECTOR", 2},
      {"CLEAR", "PREPARE-RESOURCES", 4},
      {"PREPARE-CAPS", "PREPARE-RESOURCES", 3},
      {"WAIT-FOR-PROCESS", "PREPARE-RESOURCES", 2},
      {"PREPARE-RINGS", "PREPARE-RESOURCES", 1},
      {"NO-PROGRESS", "PRODUCTION-SELECTOR", 1},
  };
  return t;
}

bool is_mounting_class(const std::string& cls) {
  return cls == "PRODUCE-CX" || cls == "MOUNT-FIRST-RING" || cls == "MOUNT-NEXT-RING";
}

const std::map<std::string, GoalClass>& goal_classes() {
  static const std::map<std::string, GoalClass> reg = [] {
    std::map<std::string, GoalClass> r;
    auto add = [&](const char* n, const char* node, const char* doc, std::function<void(const Ctx&, std::vector<Candidate>&)> f,
                   bool book = false) { r[n] = GoalClass{n, doc, node, std::move(f), book}; };
    // maintain roots (RUN-ENDLESS) and their children
    add("BEACON-MAINTAIN", "", "RUN-ENDLESS root, every 1 s: child SEND-BEACON.", nullptr, true);
    add("LOCKEXPIRE-MAINTAIN", "", "RUN-ENDLESS root, every 5 s in EXPLORATION/PRODUCTION: child EXPIRE-LOCKS.", nullptr, true);
    add("WP-SPAWN-MAINTAIN", "", "RUN-ENDLESS root, 1 s, retract-on REJECTED; resource wp-spawn (one spawn master): child SPAWN-WP.", nullptr, true);
    add("REFILL-SHELF-MAINTAIN", "", "RUN-ENDLESS root, 1 s, retract-on REJECTED; resource refill-shelf (one master): child REFILL-SHELF.", nullptr, true);
    add("MPS-HANDLING-MAINTAIN", "", "RUN-ENDLESS root, 1 s, PRODUCTION and entered: child PROCESS-MPS.", nullptr, true);
    add("PRODUCTION-MAINTAIN", "", "RUN-ENDLESS root, 1 s, PRODUCTION, RUNNING, entered, waitpoints known: the production tree.", nullptr, true);
    add("SEND-BEACON", "", "Sends the beacon (send-beacon). No priority, no resources.", nullptr, true);
    add("EXPIRE-LOCKS", "", "Expires team locks older than 30 s (expire-locks).", nullptr, true);
    add("SPAWN-WP", "", "Reserves a fresh workpiece name for a robot without one (spawn-wp WP-<rand>).", nullptr, true);
    add("REFILL-SHELF", "", "A CS shelf is empty: lock, refill-shelf, unlock (world model only; the field crew refills).", nullptr, true);
    add("PROCESS-MPS", "", "A synced mps-handling request for an IDLE machine with a free output: lock m; prepare; process; unlock. Priority 98; resources m, m-INPUT, m-OUTPUT.", nullptr);
    add("ENTER-FIELD", "", "Root leaf while waiting in the insertion area and the game runs: enter-field (R-1/2/3 wait 0/10/20 s).", nullptr);
    add("EXPLORATION", "", "Root leaf in EXPLORATION once entered: explore-zone over this robot's share of 24 look-outs covering the field (snake order, cyan from +x, magenta from -x); own machines seen are synced (explored) and reported every second; stops when every own machine is found.", nullptr);
    // production leaves
    add("RESET-MPS", "URGENT", "An evaluation asked to reset machine m: reset-mps. Priority 98; resource m.", f_reset_mps);
    add("CLEAR-MPS", "CLEAR", "Not holding. BS READY-AT-OUTPUT with a wp: 97 (URGENT). Capless carrier at a CS output: 70 (+1 if its input is occupied); wp past its deadline at a CS output: 70; capless wp at an RS output: 55. Plan S; wp-get; L. Resources <m>-<side>, wp.", f_clear_mps);
    add("DELIVER", "DELIVER-PRODUCTS", "A wp bound to an open order, all colours matching, delivery begins within 60 s, at a CS/SS output or held. Priority 100 (99 if competitive and LOW; URGENT if HIGH). Resources <mps>-OUTPUT, order, wp.", f_deliver);
    add("PRODUCE-C0", "INTERMEDEATE-STEPS", "Allowed C0 order, window begin < now+150 and end > now+30, a CS buffered with its cap and a free input; spawned wp + usable BS, or holding this order's base. Priority 90+d. Resources <cs>-INPUT, order, wp.", f_produce_c0);
    add("MOUNT-FIRST-RING", "INTERMEDEATE-STEPS", "C1-C3 order not started, its first ring's RS usable with enough bases, free input and output, no keep-free. Priority 91+d. Resources <rs>-INPUT, order, wp.", f_mount_first_ring);
    add("MOUNT-NEXT-RING", "INTERMEDEATE-STEPS", "A C2/C3 wp lacking ring 2 or 3, at an RS output or held, the next RS has enough bases and a free input. Priority 92+ring-pos. Resources <rs>-INPUT, <prev>-OUTPUT, wp.", f_mount_next_ring);
    add("PRODUCE-CX", "INTERMEDEATE-STEPS", "A wp with all its rings, at an RS output or held, a CS buffered with its cap. Priority C1 94, C2 95, C3 96. Resources <cs>-INPUT, <rs>-OUTPUT, wp.", f_produce_cx);
    add("FILL-CAP", "PREPARE-CAPS", "Not holding; a CS without a buffered cap, free input and output, a cap carrier on its shelf. Priority 50+d (+1 if a started order needs the colour). Resources <cs>-INPUT, <cs>-SHELF.", f_fill_cap);
    add("WAIT-FOR-MPS-PROCESS", "WAIT-FOR-PROCESS", "Not holding: wait at a general wait zone while machines work. Priority 45; resources WAIT-PROCESS token, the zone.", f_wait_for_process);
    add("GET-BASE-TO-FILL-RS", "PREPARE-RINGS", "Not holding, spawned wp, usable BS, an RS with 0-2 bases that an open order needs a costly ring from. Priority 40+d. Resource wp. Plan GB (keeps the base).", f_get_base_to_fill_rs);
    add("GET-SHELF-TO-FILL-RS", "PREPARE-RINGS", "Not holding; an RS needs bases; a cap carrier on a shelf. Priority 30+d. Plan S(CS INPUT); wp-get-shelf; L.", f_get_shelf_to_fill_rs);
    add("FILL-RS", "PREPARE-RINGS", "Holding an unbound bare base or carrier; an RS with 0-2 bases that an order needs. Priority 30+boost+d (-1 if DOWN). Resources RS, wp. Plan S(RS INPUT); wp-put-slide-cc; L.", f_fill_rs);
    add("DISCARD-UNKNOWN", "NO-PROGRESS", "Holding anything: wp-discard. Priority 10; resource wp.", f_discard);
    add("WAIT", "NO-PROGRESS", "At a wait zone: wait 5 s. Priority 2; resource the zone.", f_wait);
    add("GO-WAIT", "NO-PROGRESS", "Go to a general wait zone. Priority 1; resource the zone.", f_go_wait);
    return r;
  }();
  return reg;
}

const GoalClass* find_goal_class(const std::string& name) {
  return find_ptr(goal_classes(), name);
}

}  // namespace rcll::agent
