#include "refbox/orders.h"

#include <algorithm>

namespace rcll::refbox {
using domain::BaseColor;
using domain::CapColor;
using domain::Order;
using domain::RingColor;

const std::vector<OrderTemplate>& order_table_2019() {
  // id, C, q, start, lead, duration, overtime; -1 ranges mean "production end" (1020).
  static const std::vector<OrderTemplate> t = {
      {1, 0, 1, 0, 0, -1, -1, -1, -1, false},
      {2, 1, 1, 0, 0, -1, -1, -1, -1, false},
      {3, 2, 1, 650, 850, 500, 900, 100, 200, false},
      {4, 3, 1, 650, 850, -1, -1, 150, 200, false},
      {5, 0, 1, 200, 450, 120, 240, 60, 180, false},
      {6, 0, 2, 350, 800, 120, 240, 60, 180, false},
      {7, 0, 1, 800, 1020, 120, 240, 60, 180, false},
      {8, 1, 1, 550, 800, 350, 550, 100, 200, false},
      {9, 0, 1, -1, -1, 0, 0, 300, 300, true},
  };
  return t;
}

RingSetup make_rings(domain::Rng& rng) {
  RingSetup s;
  s.r = {RingColor::Blue, RingColor::Green, RingColor::Orange, RingColor::Yellow};
  rng.shuffle(s.r);
  bool first_two = rng.uniform_int(0, 1) == 0;
  s.cost[s.r[0]] = first_two ? 2 : 1;
  s.cost[s.r[2]] = first_two ? 1 : 2;
  s.cost[s.r[1]] = 0;
  s.cost[s.r[3]] = 0;
  for (const char* p : {"C-", "M-"}) {
    s.rs_rings[std::string(p) + "RS1"] = {s.r[0], s.r[1]};
    s.rs_rings[std::string(p) + "RS2"] = {s.r[2], s.r[3]};
  }
  return s;
}

namespace {
int pick(domain::Rng& rng, int lo, int hi) { return static_cast<int>(rng.uniform_int(lo, hi)); }

RingColor other_ring(domain::Rng& rng, const std::vector<RingColor>& avoid) {
  std::vector<RingColor> c;
  for (RingColor r : {RingColor::Blue, RingColor::Green, RingColor::Orange, RingColor::Yellow})
    if (std::find(avoid.begin(), avoid.end(), r) == avoid.end()) c.push_back(r);
  return c[static_cast<std::size_t>(rng.uniform_int(0, static_cast<int64_t>(c.size()) - 1))];
}
}  // namespace

std::vector<Order> make_orders(domain::Rng& rng, const RingSetup& rings, int pend) {
  std::vector<Order> out;
  auto v = [&](int x) { return x < 0 ? pend : x; };
  bool first_c1 = true;
  for (const auto& t : order_table_2019()) {
    Order o;
    o.id = t.id;
    o.complexity = t.complexity;
    o.quantity = t.quantity;
    o.allow_overtime = t.overtime;
    int start = pick(rng, v(t.start_lo), v(t.start_hi));
    int duration = pick(rng, v(t.duration_lo), v(t.duration_hi));
    int end = start + duration;
    if (end > pend && !t.overtime) {
      end = pend;
      start = std::max(0, pend - duration);
    }
    o.delivery_begin = start;
    o.delivery_end = end;
    o.activate_at = std::max(start - pick(rng, v(t.lead_lo), v(t.lead_hi)), 0);
    o.gate = pick(rng, 1, 3);
    o.base = static_cast<BaseColor>(pick(rng, 1, 3));
    o.cap = static_cast<CapColor>(pick(rng, 1, 2));
    const auto& r = rings.r;
    switch (o.complexity) {
      case 1:
        o.rings = {first_c1 ? r[0] : r[3]};
        first_c1 = false;
        break;
      case 2:
        o.rings = {r[1]};
        o.rings.push_back(other_ring(rng, o.rings));
        break;
      case 3: {
        o.rings = {r[2]};
        RingColor x = other_ring(rng, o.rings);
        o.rings.push_back(x);
        o.rings.push_back(other_ring(rng, o.rings));
        break;
      }
      default:
        break;
    }
    o.competitive = t.overtime;
    out.push_back(o);
  }
  // One more competitive order: a random C0 with q = 1, not overtime, not standing.
  std::vector<std::size_t> cand;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i].complexity == 0 && out[i].quantity == 1 && !out[i].allow_overtime && out[i].delivery_begin > 0 &&
        !(out[i].activate_at == 0 && out[i].delivery_begin == 0))
      cand.push_back(i);
  if (!cand.empty()) out[cand[static_cast<std::size_t>(rng.uniform_int(0, static_cast<int64_t>(cand.size()) - 1))]].competitive = true;
  return out;
}

GameOrders game_orders(uint64_t seed, const domain::GameSetup& setup, int production_s) {
  GameOrders g;
  domain::Rng rr(seed, "refbox/rings");
  g.rings = make_rings(rr);
  if (!setup.rs_rings.empty()) {
    g.rings.rs_rings.clear();
    for (const auto& [name, cols] : setup.rs_rings) g.rings.rs_rings[name] = cols;
  }
  if (!setup.ring_cost.empty()) g.rings.cost = setup.ring_cost;
  if (!setup.orders.empty()) {
    g.orders = setup.orders;
  } else {
    domain::Rng ro(seed, "refbox/orders");
    g.orders = make_orders(ro, g.rings, production_s);
  }
  return g;
}

}  // namespace rcll::refbox
