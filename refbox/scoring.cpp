// Workpiece tracking, deliveries and production scoring (rcll-rules-2019.md sections 6 and 9).
#include <algorithm>

#include "refbox/game.h"
#include "domain/report_records.h"

namespace rcll::refbox {

nlohmann::json delivery_record(const Delivery& d, nlohmann::json extra) {
  domain::DeliveryRecord r;
  r.t = d.t;
  r.id = d.id;
  r.team = domain::to_string(d.team);
  r.order = d.order;
  r.workpiece = d.wp;
  r.extra = std::move(extra);
  return domain::to_json(r);
}
using domain::MachineType;
using nlohmann::json;

Workpiece* Game::piece(int id, Team t) {
  if (id <= 0 || !st_.tracking) return nullptr;
  auto it = st_.wps.find(id);
  if (it == st_.wps.end()) {
    Workpiece w;
    w.id = id;
    w.team = t;
    w.base = domain::base_of_barcode(id);
    it = st_.wps.emplace(id, w).first;
  }
  return &it->second;
}

void Game::tie_order(Workpiece& w) {
  auto fits = [&](const domain::Order& o) {
    if (o.base != w.base || w.rings.size() > o.rings.size()) return false;
    return std::equal(w.rings.begin(), w.rings.end(), o.rings.begin());
  };
  if (w.order) {
    const auto* o = find_order(w.order);
    if (o && fits(*o)) return;
    w.order = 0;
  }
  for (const auto& o : st_.orders)
    if (order_is_active(o.id) && fits(o)) {
      w.order = o.id;
      return;
    }
}

namespace {
int machine_piece(const rcll::mps_state_t& s, int fallback) {
  if (fallback) return fallback;
  if (s.wp_middle) return s.wp_middle;
  if (s.wp_output) return s.wp_output;
  if (s.wp_input) return s.wp_input;
  return s.barcode;
}
}  // namespace

Workpiece* Game::step_piece(Machine& m, int id) {
  m.wp = id;
  Workpiece* w = piece(id, m.team);
  if (!w) m.step_untracked = true;
  return w;
}

void Game::forget_location(int wp) {
  auto it = st_.wps.find(wp);
  if (wp && it != st_.wps.end()) it->second.at = "";
}

void Game::step_bs(Machine& m) {
  int id = m.bs_side == rcll::prepare_machine_t::SIDE_INPUT ? m.sensor.wp_input : m.sensor.wp_output;
  if (!id) id = machine_piece(m.sensor, 0);
  Workpiece* w = step_piece(m, id);
  if (!w) return;
  w->team = m.team;
  w->base = m.bs_color;
  w->rings.clear();
  w->ring_t.clear();
  w->rings_paid.clear();
  w->capped = false;
  w->at = m.name;
  tie_order(*w);
}

void Game::step_rs(Machine& m) {
  Workpiece* w = step_piece(m, machine_piece(m.sensor, m.wp));
  if (!w) return;
  w->at = m.name;
  w->rings.push_back(m.rs_color);
  w->ring_t.push_back(st_.game_time);
  tie_order(*w);
  if (!w->order) return;
  const auto* o = find_order(w->order);
  if (o) pay_steps(m.team, *o, *w, false);
}

void Game::step_cs(Machine& m) {
  int id = machine_piece(m.sensor, m.wp);
  m.wp = id;
  if (m.cs_op == rcll::prepare_machine_t::CS_RETRIEVE_CAP) {
    m.cap_buffered = true;
    award(m.team, cfg_.scoring.cap_retrieved, "cap-retrieved", json{{"machine", m.name}});
    return;
  }
  m.cap_buffered = false;
  Workpiece* w = piece(id, m.team);
  if (!w) return;
  w->at = m.name;
  w->capped = true;
  w->cap_t = st_.game_time;
}

// The stored product (a capped C0, colour per barcode) becomes known to tracking.
void Game::step_ss(Machine& m) {
  Workpiece* w = piece(m.wp, m.team);
  if (!w) return;
  w->capped = true;
  w->cap_t = 0.1;
  w->at = m.name;
  tie_order(*w);
}

void Game::pay_steps(Team t, const domain::Order& o, Workpiece& w, bool at_delivery) {
  const int ti = static_cast<int>(t);
  const auto& sc = cfg_.scoring;
  for (std::size_t i = 0; i < o.rings.size() && i < w.rings.size(); ++i) {
    if (w.rings_paid.count(static_cast<int>(i))) continue;
    if (w.rings[i] != o.rings[i]) break;
    double when = i < w.ring_t.size() ? w.ring_t[i] : 0.1;
    if (when > o.delivery_end) continue;
    int& n = st_.step_count[{ti, o.id, static_cast<int>(i)}];
    if (n >= o.quantity) continue;
    if (!at_delivery && !order_is_active(o.id)) continue;
    ++n;
    w.rings_paid.insert(static_cast<int>(i));
    int cost = std::clamp(ring_cost(o.rings[i]), 0, 2);
    award(t, sc.ring_mounted[static_cast<std::size_t>(cost)], "ring-mounted",
          json{{"order", o.id}, {"ring", domain::to_string(o.rings[i])}, {"ring_cost", cost}, {"ring_index", i + 1}, {"workpiece", w.id}});
    if (static_cast<int>(i) + 1 == o.complexity && o.complexity >= 1) {
      award(t, sc.last_ring[static_cast<std::size_t>(o.complexity)], "last-ring",
            json{{"order", o.id}, {"complexity", "C" + std::to_string(o.complexity)}, {"workpiece", w.id}});
    }
  }
  if (at_delivery && w.capped && w.rings.size() == o.rings.size()) {
    int& n = st_.step_count[{ti, o.id, 20}];
    if (n < o.quantity) {
      ++n;
      int pts = w.cap_t > o.delivery_end ? 0 : sc.cap_mounted;
      award(t, pts, "cap-mounted", json{{"order", o.id}, {"cap", domain::to_string(o.cap)}, {"workpiece", w.id}});
    }
  }
}

void Game::record_delivery(Machine& m) {
  Delivery d;
  d.id = st_.next_delivery++;
  d.team = m.team;
  d.order = m.ds_order;
  d.t = st_.game_time;
  d.wp = machine_piece(m.sensor, m.wp);
  st_.deliveries.push_back(d);
  attention(static_cast<int>(m.team), "Delivery of order " + std::to_string(d.order) + " by " + domain::to_string(m.team) +
                                          (cfg_.auto_confirm ? "" : ": awaiting referee confirmation"));
  report("deliveries", delivery_record(d));
  m.wp = 0;
}

void Game::confirm_deliveries() {
  if (!cfg_.auto_confirm) return;
  for (auto& d : st_.deliveries) {
    if (d.confirmed) continue;
    const Machine& ds = st_.machines.at(std::string(domain::team_prefix(d.team)) + "-DS");
    if (ds.state != MState::Idle) continue;
    d.confirmed = true;
    score_delivery(d);
  }
}

Workpiece* Game::delivered_piece(const Delivery& d, const domain::Order& o) {
  if (!st_.tracking) return nullptr;
  if (d.wp) {
    auto it = st_.wps.find(d.wp);
    if (it != st_.wps.end()) return &it->second;
  }
  // The DS read failed: take the single fitting capped piece, else fail-safe turns tracking off.
  std::vector<Workpiece*> fit;
  for (auto& [id, p] : st_.wps)
    if (p.capped && p.base == o.base && p.rings == o.rings) fit.push_back(&p);
  if (fit.size() == 1) return fit[0];
  if (cfg_.fail_safe) {
    st_.tracking = false;
    st_.wps.clear();
    attention(-1, "Workpiece tracking turned off (fail-safe): delivered piece unknown", 5);
    report("tracking", json{{"t", st_.game_time}, {"event", "fail-safe"}, {"delivery", d.id}});
  }
  return nullptr;
}

void Game::correct_to_order(Workpiece& w, const domain::Order& o) {
  if (w.base == o.base && w.rings == o.rings && w.capped) return;
  std::vector<double> ts;
  for (std::size_t i = 0; i < o.rings.size(); ++i) {
    bool same = i < w.rings.size() && w.rings[i] == o.rings[i];
    ts.push_back(same && i < w.ring_t.size() ? w.ring_t[i] : 0.1);
    if (!same) {
      // everything from the first mismatch on is re-scored as the order's ring
      for (auto it = w.rings_paid.begin(); it != w.rings_paid.end();)
        it = *it >= static_cast<int>(i) ? w.rings_paid.erase(it) : std::next(it);
    }
  }
  w.base = o.base;
  w.rings = o.rings;
  w.ring_t = ts;
  if (!w.capped) w.cap_t = 0.1;
  w.capped = true;
}

void Game::score_delivery(Delivery& d) {
  if (d.scored) return;
  d.scored = true;
  const auto* o = find_order(d.order);
  const int ti = static_cast<int>(d.team);
  if (!o || !order_is_active(o->id)) {
    attention(ti, "Delivery of order " + std::to_string(d.order) + " dropped: order unknown or not active");
    award(d.team, 0, "delivery", json{{"order", d.order}, {"dropped", true}, {"late_seconds", 0}, {"complexity", ""}, {"competitive_rank", 0}});
    return;
  }
  const auto& sc = cfg_.scoring;
  json base{{"order", o->id}, {"complexity", "C" + std::to_string(o->complexity)}};
  if (d.t < o->delivery_begin) {
    json j = base;
    j["late_seconds"] = 0;
    j["early"] = true;
    j["competitive_rank"] = 0;
    award(d.team, 0, "delivery", j);
    return;
  }
  int& count = st_.delivered[{ti, o->id}];
  if (count >= o->quantity) {
    ++count;
    award(d.team, sc.beyond_quantity, "beyond-quantity", base);
    d.points = sc.beyond_quantity;
    return;
  }
  ++count;
  double late = d.t - o->delivery_end;
  int pts = sc.delivery_points(late);
  int rank = 0;
  if (o->competitive) {
    auto other = st_.delivered.find({1 - ti, o->id});
    bool other_first = other != st_.delivered.end() && other->second > 0;
    rank = other_first ? 2 : 1;
    pts += other_first ? -std::min(pts, sc.competitive_second_max_loss) : sc.competitive_first;
  }
  json j = base;
  j["late_seconds"] = late > 0 ? late : 0.0;
  j["competitive_rank"] = rank;
  j["workpiece"] = d.wp;
  d.points = pts;
  award(d.team, pts, "delivery", j);
  // Step points: a tracked piece is corrected to the order (the referee's word beats the
  // scanner); without tracking a simulated piece with steps at t = 0.1 is scored.
  Workpiece sim;
  Workpiece* w = delivered_piece(d, *o);
  if (!w) {
    sim.id = d.wp;
    sim.team = d.team;
    w = &sim;
  }
  correct_to_order(*w, *o);
  pay_steps(d.team, *o, *w, true);
  if (w != &sim) st_.wps.erase(w->id);
}

}  // namespace rcll::refbox
