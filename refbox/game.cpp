#include "refbox/game.h"
#include "bus/channels.h"
#include "bus/pose_fields.h"
#include "domain/report_records.h"

#include <algorithm>
#include <cmath>

namespace rcll::refbox {
using domain::MachineType;
using domain::Phase;
using nlohmann::json;

int ScoringTable::delivery_points(double late_s) const {
  if (late_s <= 0) return delivery;
  if (late_s < late_window_s) return static_cast<int>(std::trunc(delivery - late_slope * std::floor(late_s)));
  return late_after_window;
}

Game::Game(Config config) : cfg_(std::move(config)) {
  GameOrders g = game_orders(cfg_.seed, cfg_.setup, static_cast<int>(std::lround(cfg_.production_s)));
  rings_ = g.rings;
  st_.orders = g.orders;
  st_.tracking = cfg_.tracking;
  for (const auto& o : st_.orders) st_.order_active[o.id] = false;
  if (cfg_.external_referee) {
    st_.state = rcll::game_state_t::STATE_WAIT_START;  // the controller names the teams and starts the game
  } else {
    st_.team_cyan = cfg_.team_cyan;
    st_.team_magenta = cfg_.team_magenta;
  }
  init_machines();
}

int Game::points(Team t) const {
  int sum = 0;
  for (const auto& [k, v] : st_.phase_points)
    if (k.first == static_cast<int>(t)) sum += std::max(0, v);
  return sum;
}

double Game::production_time() const {
  if (st_.phase == Phase::Production) return st_.game_time;
  if (st_.phase == Phase::PostGame) return cfg_.production_s + (st_.overtime ? cfg_.overtime_s : 0);
  return 0;
}

Outputs Game::step(const Inputs& in, double now_s) {
  Outputs out;
  out_ = &out;
  st_.now = now_s;
  if (!st_.started) {
    st_.started = true;
    st_.phase_start = now_s;
    st_.game_time = 0;
    out.pubs.push_back({bus::channel::kGameState.name, game_state_msg()});
    st_.last_gs = game_state_msg();
    st_.gs_sent = true;
    st_.next_game_state = now_s + cfg_.periods.game_state;
    report_setup();
  } else if (cfg_.external_referee && st_.state != rcll::game_state_t::STATE_RUNNING) {
    st_.phase_start += now_s - st_.last_step;  // game time stands still unless RUNNING
  }
  st_.last_step = now_s;
  // microsecond grid: keeps reported times free of floating noise (949.2, not 949.1999999999999)
  st_.game_time = std::round((now_s - st_.phase_start) * 1e6) / 1e6;
  advance_phase();

  for (const auto& [team, what] : in.garbled) attention(team, "Undecodable message refused: " + what);
  for (const auto& s : in.sensors) on_sensor(s);
  for (const auto& c : in.referee) on_referee(c);
  for (const auto& b : in.beacons) on_beacon(b);
  for (const auto& m : in.maintenance) on_maintenance(m);
  for (const auto& r : in.reports) on_report(r);
  if (st_.phase != Phase::PostGame) {
    for (const auto& p : in.prepares) on_prepare(p);
    for (const auto& r : in.resets) on_reset(r);
  }
  update_robots();
  if (st_.phase == Phase::Production) {
    update_orders();
    update_machines();
    confirm_deliveries();
  }
  for (auto& [n, m] : st_.machines) update_lights(m);
  publish_periodic();
  if (st_.phase == Phase::PostGame && !st_.ended) {
    end_game();
    st_.post_game_at = now_s;
  }
  out.stop = st_.phase == Phase::PostGame && now_s - st_.post_game_at >= cfg_.post_game_s - 1e-9;
  out_ = nullptr;
  return out;
}

namespace {
// A message with a burst rate after an event: the next send time, burst_period while the
// burst lasts, then the normal period.
void reschedule(double& next, int& burst_left, double now, double burst_period, double period) {
  if (burst_left > 0) {
    --burst_left;
    next = now + burst_period;
  } else {
    next = now + period;
  }
}

double duration_of(const Config& c, Phase p) {
  switch (p) {
    case Phase::Setup: return c.setup_s;
    case Phase::Exploration: return c.exploration_s;
    case Phase::Production: return c.production_s;
    default: return 0;
  }
}
Phase next_phase(Phase p) {
  switch (p) {
    case Phase::PreGame: return Phase::Setup;
    case Phase::Setup: return Phase::Exploration;
    case Phase::Exploration: return Phase::Production;
    default: return Phase::PostGame;
  }
}
}  // namespace

void Game::advance_phase() {
  for (int guard = 0; guard < 8 && st_.phase != Phase::PostGame; ++guard) {
    if (cfg_.external_referee) {
      // The controller moves the game out of PRE_GAME and through phases of 0 s; phases with a
      // length end by themselves, as on the real refbox.
      if (st_.phase == Phase::PreGame || duration_of(cfg_, st_.phase) <= 0) return;
      if (st_.phase != Phase::Production) {
        if (st_.game_time < duration_of(cfg_, st_.phase)) return;
        enter_phase_exact(next_phase(st_.phase));
        continue;
      }
    }
    if (st_.phase == Phase::PreGame) {
      enter_phase(Phase::Setup);
      continue;
    }
    double d = duration_of(cfg_, st_.phase);
    if (st_.phase == Phase::Production) {
      if (st_.game_time < d) return;
      if (!st_.overtime && cfg_.overtime_s > 0 && points(Team::Cyan) == points(Team::Magenta)) {
        st_.overtime = true;
        attention(-1, "Scores tie: overtime", 10);
        report("game", json{{"t", st_.game_time}, {"event", "overtime"}});
      }
      if (st_.overtime && st_.game_time < d + cfg_.overtime_s) return;
      // The summary waits for pending confirmations: with auto-confirm they are scored now,
      // still in production.
      if (cfg_.auto_confirm)
        for (auto& dl : st_.deliveries)
          if (!dl.confirmed) {
            dl.confirmed = true;
            score_delivery(dl);
          }
      st_.state = rcll::game_state_t::STATE_PAUSED;
      enter_phase(Phase::PostGame);
      return;
    }
    if (st_.phase == Phase::Setup && !st_.setup_warned && st_.game_time >= 0.9 * d) {
      st_.setup_warned = true;
      attention(-1, "Setup ends in " + std::to_string(static_cast<int>(std::lround(0.1 * d))) + " s", 5);
    }
    if (d > 0 && st_.game_time < d) return;
    enter_phase(next_phase(st_.phase));
  }
}

void Game::enter_phase(Phase p) {
  // Skip phases of 0 s (the carried-over time is dropped: game time resets per phase).
  while (p != Phase::PostGame && duration_of(cfg_, p) <= 0) p = next_phase(p);
  start_phase(p);
}

void Game::start_phase(Phase p) {
  st_.phase = p;
  st_.phase_start = st_.now;
  st_.game_time = 0;
  report("game", json{{"t", 0.0}, {"event", "phase"}, {"phase", domain::to_string(p)}});
  if (p == Phase::Production) {
    st_.next_order_info = st_.now;
    st_.next_machine_info = st_.now;
    st_.next_ring_info = st_.now;
    st_.machine_burst_left = cfg_.periods.machine_info_burst_count;
  }
}

rcll::game_state_t Game::game_state_msg() const {
  rcll::game_state_t g{};
  g.state = st_.state;
  g.phase = static_cast<int8_t>(st_.phase);
  g.game_time = st_.game_time;
  g.overtime = st_.overtime;
  g.points_cyan = points(Team::Cyan);
  g.points_magenta = points(Team::Magenta);
  g.team_cyan = st_.team_cyan;
  g.team_magenta = st_.team_magenta;
  return g;
}

void Game::publish_periodic() {
  const double now = st_.now;
  rcll::game_state_t gs = game_state_msg();
  const auto& l = st_.last_gs;
  bool changed = gs.state != l.state || gs.phase != l.phase || gs.overtime != l.overtime ||
                 gs.points_cyan != l.points_cyan || gs.points_magenta != l.points_magenta;
  if (changed || now >= st_.next_game_state) {
    out_->pubs.push_back({bus::channel::kGameState.name, gs});
    st_.last_gs = gs;
    st_.next_game_state = now + cfg_.periods.game_state;
  }
  if (st_.phase == Phase::Production) {
    if (now >= st_.next_order_info) {
      out_->pubs.push_back({bus::channel::kOrderInfo.name, order_info_msg()});
      reschedule(st_.next_order_info, st_.order_burst_left, now, cfg_.periods.order_info_burst, cfg_.periods.order_info);
    }
    if (now >= st_.next_machine_info) {
      for (Team t : {Team::Cyan, Team::Magenta})
        if (cfg_.plays(t)) out_->pubs.push_back({bus::channel::kMachineInfo.name(t), machine_info_msg(t)});
      reschedule(st_.next_machine_info, st_.machine_burst_left, now, cfg_.periods.machine_info_burst,
                 cfg_.periods.machine_info);
    }
    if (now >= st_.next_ring_info) {
      for (Team t : {Team::Cyan, Team::Magenta})
        if (cfg_.plays(t)) out_->pubs.push_back({bus::channel::kRingInfo.name(t), ring_info_msg()});
      st_.next_ring_info = now + cfg_.periods.ring_info;
    }
  }
  if (st_.phase == Phase::Exploration && now >= st_.next_report_info) {
    for (Team t : {Team::Cyan, Team::Magenta}) {
      if (!cfg_.plays(t)) continue;
      rcll::machine_report_info_t ri{};
      ri.team = static_cast<int8_t>(t);
      for (const auto& [n, m] : st_.machines) {
        auto z = st_.expl_zone_state.find(n);
        if (m.team == t && z != st_.expl_zone_state.end() && z->second != 0) ri.reported_machines.push_back(n);
      }
      ri.nreported = static_cast<int32_t>(ri.reported_machines.size());
      out_->pubs.push_back({bus::channel::kMachineReportInfo.name(t), ri});
    }
    st_.next_report_info = now + cfg_.periods.machine_report_info;
  }
  if (cfg_.gateway) publish_machines_all();
  if (now >= st_.next_robot_info) {
    out_->pubs.push_back({bus::channel::kRobotInfo.name, robot_info_msg()});
    st_.next_robot_info = now + cfg_.periods.robot_info;
  }
}

rcll::machine_info_t Game::machine_info_msg(Team t) const {
  rcll::machine_info_t mi{};
  mi.team = static_cast<int8_t>(t);
  for (const auto& [n, m] : st_.machines) {
    if (m.team != t) continue;
    rcll::machine_t x{};
    x.name = m.name;
    x.type = domain::to_string(m.type);
    x.state = st_.phase == Phase::Production ? to_string(m.state) : "";
    x.team = static_cast<int8_t>(m.team);
    x.zone = m.zone;
    x.rotation = m.rotation;
    x.loaded_with = m.type == MachineType::RS ? unused_slide(m) : (m.type == MachineType::CS ? (m.cap_buffered ? 1 : 0) : 0);
    for (auto r : m.rings) x.ring_colors.push_back(static_cast<int8_t>(r));
    x.nrings = static_cast<int8_t>(x.ring_colors.size());
    x.light_red = m.lights[0];
    x.light_yellow = m.lights[1];
    x.light_green = m.lights[2];
    mi.machines.push_back(x);
  }
  mi.nmachines = static_cast<int32_t>(mi.machines.size());
  return mi;
}

rcll::order_info_t Game::order_info_msg() const {
  rcll::order_info_t oi{};
  for (const auto& o : st_.orders) {
    if (!order_is_active(o.id)) continue;
    rcll::order_t x{};
    x.id = o.id;
    x.complexity = static_cast<int8_t>(o.complexity);
    x.base_color = static_cast<int8_t>(o.base);
    for (auto r : o.rings) x.ring_colors.push_back(static_cast<int8_t>(r));
    x.nrings = static_cast<int8_t>(x.ring_colors.size());
    x.cap_color = static_cast<int8_t>(o.cap);
    x.quantity_requested = o.quantity;
    x.quantity_delivered_cyan = delivered_count(Team::Cyan, o.id);
    x.quantity_delivered_magenta = delivered_count(Team::Magenta, o.id);
    x.delivery_period_begin = o.delivery_begin;
    x.delivery_period_end = o.delivery_end;
    x.delivery_gate = o.gate;
    x.competitive = o.competitive;
    oi.orders.push_back(x);
  }
  oi.norders = static_cast<int32_t>(oi.orders.size());
  return oi;
}

rcll::ring_info_t Game::ring_info_msg() const {
  rcll::ring_info_t ri{};
  for (const auto& [c, cost] : rings_.cost) {
    ri.ring_colors.push_back(static_cast<int8_t>(c));
    ri.raw_material.push_back(static_cast<int8_t>(cost));
  }
  ri.nrings = static_cast<int8_t>(ri.ring_colors.size());
  return ri;
}

rcll::robot_info_t Game::robot_info_msg() const {
  rcll::robot_info_t ri{};
  for (const auto& [k, r] : st_.robots) {
    rcll::robot_t x{};
    x.name = r.name;
    x.team = static_cast<int8_t>(r.team);
    x.number = r.number;
    x.last_seen = r.last_seen;
    x.lost = r.lost;
    x.state = r.state;
    bus::set_pose(x, r.pose);
    x.maintenance_cycles = r.maint_cycles;
    x.maintenance_time_remaining =
        r.state == rcll::robot_t::MAINTENANCE ? std::max(0.0, cfg_.robot.maintenance_max_s - (st_.now - r.maint_start)) : 0;
    ri.robots.push_back(x);
  }
  ri.nrobots = static_cast<int32_t>(ri.robots.size());
  return ri;
}

void Game::attention(int team, const std::string& text, double show_s) {
  rcll::attention_t a{};
  a.team = static_cast<int8_t>(team);
  a.message = text;
  a.time_to_show = show_s;
  out_->pubs.push_back({bus::channel::kAttention.name, a});
  report("attention", json{{"t", st_.game_time},
                           {"phase", domain::to_string(st_.phase)},
                           {"team", team < 0 ? "" : domain::to_string(static_cast<Team>(team))},
                           {"message", text}});
}

void Game::report(const std::string& section, const json& j) {
  if (!out_) return;
  rcll::report_event_t r{};
  r.section = section;
  r.t = st_.now;
  r.json = domain::dump_report(j);  // names may come from outside (gateway)
  out_->pubs.push_back({bus::channel::kReport.name, r});
}

void Game::award(Team t, int pts, const std::string& kind, json extra) {
  st_.phase_points[{static_cast<int>(t), static_cast<int>(st_.phase)}] += pts;
  domain::PointAward p;  // the REPORT record (domain/report_records.h); `extra`: the award's details
  p.t = st_.game_time;
  p.phase = domain::to_string(st_.phase);
  p.team = domain::to_string(t);
  p.points = pts;
  p.kind = kind;
  p.extra = std::move(extra);
  report("points", domain::to_json(p));
}

int Game::send(const std::string& machine, int8_t command, int a1, int a2, int a3) {
  rcll::mps_command_t c{};
  c.machine = machine;
  c.id = st_.next_cmd++;
  c.command = command;
  c.arg1 = a1;
  c.arg2 = a2;
  c.arg3 = a3;
  if (out_) out_->pubs.push_back({bus::channel::kMpsCommand.name, c});
  return c.id;
}

// ---- exploration ----

void Game::on_report(const Inputs::FromTeam<rcll::machine_report_t>& r) {
  Team t = r.channel_team;
  if (st_.phase != Phase::Exploration) return;
  if (r.msg.team != static_cast<int8_t>(t)) {
    attention(static_cast<int>(t), "Machine report on the wrong team channel ignored");
    return;
  }
  std::size_t n = std::min({r.msg.machine.size(), r.msg.zone.size(), r.msg.rotation.size()});
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& name = r.msg.machine[i];
    auto it = st_.machines.find(name);
    if (it == st_.machines.end()) {
      attention(static_cast<int>(t), "Machine report: unknown machine '" + name + "'");
      continue;
    }
    const Machine& m = it->second;
    if (m.team != t) continue;  // reports about the other team's machines are ignored
    int& zs = st_.expl_zone_state[name];
    int& rs = st_.expl_rot_state[name];
    int zone = r.msg.zone[i], rot = r.msg.rotation[i];
    if (zone != 0 && zs == 0) {
      bool ok = zone == m.zone;
      zs = ok ? 1 : 2;
      award(t, ok ? cfg_.scoring.exploration_correct : cfg_.scoring.exploration_wrong, "exploration-zone",
            json{{"machine", name}, {"zone", zone}, {"correct", ok}});
    }
    if (rot >= 0 && zs == 1 && rs == 0) {
      bool ok = rot == m.rotation;
      rs = ok ? 1 : 2;
      award(t, ok ? cfg_.scoring.exploration_correct : cfg_.scoring.exploration_wrong, "exploration-rotation",
            json{{"machine", name}, {"rotation", rot}, {"correct", ok}});
    }
  }
}

// ---- orders ----

const domain::Order* Game::find_order(int id) const {
  for (const auto& o : st_.orders)
    if (o.id == id) return &o;
  return nullptr;
}

int Game::delivered_count(Team t, int order) const {
  auto it = st_.delivered.find({static_cast<int>(t), order});
  return it == st_.delivered.end() ? 0 : it->second;
}

bool Game::order_is_active(int id) const {
  auto it = st_.order_active.find(id);
  return it != st_.order_active.end() && it->second;
}

void Game::update_orders() {
  for (const auto& o : st_.orders) {
    bool& a = st_.order_active[o.id];
    if (!a && st_.game_time >= o.activate_at) {
      a = true;
      st_.order_burst_left = cfg_.periods.order_info_burst_count;
      st_.next_order_info = st_.now;
      attention(-1, "New order " + std::to_string(o.id) + ": C" + std::to_string(o.complexity), 5);
    }
  }
}

void Game::report_setup() {
  json rs = json::object(), cost = json::object(), down = json::array();
  for (const auto& [n, m] : st_.machines) {
    if (m.type == MachineType::RS) {
      json c = json::array();
      for (auto r : m.rings) c.push_back(domain::to_string(r));
      rs[n] = c;
    }
    if (m.down_start >= 0) down.push_back(json{{"machine", n}, {"start", m.down_start}, {"end", m.down_end}});
  }
  for (const auto& [c, v] : rings_.cost) cost[domain::to_string(c)] = v;
  report("setup", json{{"rs_rings", rs},
                       {"ring_cost", cost},
                       {"down_times", down},
                       {"orders_from_report", !cfg_.setup.orders.empty()},
                       {"tracking", cfg_.tracking},
                       {"fail_safe", cfg_.fail_safe},
                       {"auto_confirm", cfg_.auto_confirm},
                       {"prepare_timeout_s", cfg_.machine.prepare_timeout_s}});
}

void Game::end_game() {
  st_.ended = true;
  for (const auto& o : st_.orders) {
    json dl = json::array();
    for (const auto& d : st_.deliveries)
      if (d.order == o.id)
        dl.push_back(json{{"team", domain::to_string(d.team)}, {"t", d.t}, {"confirmed", d.confirmed}, {"points", d.points}});
    json rings = json::array();
    for (auto r : o.rings) rings.push_back(domain::to_string(r));
    domain::OrderRecord r;  // the REPORT record (domain/report_records.h)
    r.id = o.id;
    r.complexity = "C" + std::to_string(o.complexity);
    r.delivered_cyan = delivered_count(Team::Cyan, o.id);
    r.delivered_magenta = delivered_count(Team::Magenta, o.id);
    r.extra = json{{"base", domain::to_string(o.base)},
                   {"rings", rings},
                   {"cap", domain::to_string(o.cap)},
                   {"quantity", o.quantity},
                   {"delivery_begin", o.delivery_begin},
                   {"delivery_end", o.delivery_end},
                   {"gate", o.gate},
                   {"activate_at", o.activate_at},
                   {"competitive", o.competitive},
                   {"allow_overtime", o.allow_overtime},
                   {"deliveries", dl}};
    report("orders", domain::to_json(r));
  }
  for (Team t : {Team::Cyan, Team::Magenta}) {
    domain::PhaseTotal r;  // the REPORT record (domain/report_records.h)
    r.team = domain::to_string(t);
    for (Phase p : {Phase::Setup, Phase::Exploration, Phase::Production}) {
      auto it = st_.phase_points.find({static_cast<int>(t), static_cast<int>(p)});
      r.phases[domain::to_string(p)] = it == st_.phase_points.end() ? 0 : it->second;
    }
    r.total = points(t);
    report("phase_totals", domain::to_json(r));
  }
}

}  // namespace rcll::refbox
