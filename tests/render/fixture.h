#pragma once
// A fixed scene with every element a frame can show (both teams, orders of C0..C3, goals,
// actions, paths, a held C3 product, a robot out of order and one in maintenance, machine
// states BROKEN/DOWN/PREPARED with their prepared operation, a full ticker). Shared by the
// golden-image test and the benchmark.
#include <string>
#include <vector>

#include "domain/field.h"
#include "tests/common/lcm_messages.h"
#include "render/scene.h"

namespace rcll::render::fixture {

inline domain::FieldLayout full_layout() {
  const char* m[][3] = {{"C-BS", "C_Z33", "90"},  {"C-CS1", "C_Z76", "180"}, {"C-CS2", "C_Z45", "45"},
                        {"C-DS", "C_Z58", "270"}, {"C-RS1", "C_Z73", "0"},   {"C-RS2", "C_Z24", "135"},
                        {"C-SS", "C_Z53", "90"},  {"M-BS", "M_Z33", "90"},   {"M-CS1", "M_Z76", "0"},
                        {"M-CS2", "M_Z45", "135"}, {"M-DS", "M_Z58", "270"}, {"M-RS1", "M_Z73", "180"},
                        {"M-RS2", "M_Z24", "45"}, {"M-SS", "M_Z53", "90"}};
  domain::FieldLayout l;
  for (auto& x : m) l.machines.push_back({x[0], *domain::zone_from_name(x[1]), std::stoi(x[2]), 0});
  return l;
}

using rcll::test::piece;
using rcll::test::robot;

inline rcll::order_t order(int id, int cx, int base, std::vector<int8_t> rings, int cap, int qty, int dc, int dm,
                           int begin, int end, int gate, bool competitive = false) {
  rcll::order_t o{};
  o.id = id;
  o.complexity = int8_t(cx);
  o.base_color = int8_t(base);
  o.nrings = int8_t(rings.size());
  o.ring_colors = rings;
  o.cap_color = int8_t(cap);
  o.quantity_requested = qty;
  o.quantity_delivered_cyan = dc;
  o.quantity_delivered_magenta = dm;
  o.delivery_period_begin = begin;
  o.delivery_period_end = end;
  o.delivery_gate = gate;
  o.competitive = competitive;
  return o;
}

inline Scene full_scene() {
  Scene sc;
  sc.have_ws = sc.have_gs = sc.have_orders = true;
  rcll::world_state_t& ws = sc.ws;
  ws.time_us = 512400000;
  ws.robots = {robot(0, 1, 2.5, 4.5, 0.4, 2007), robot(0, 2, 5.5, 2.2, 1.57), robot(0, 3, 3.6, 6.3, 3.1, 0, false),
               robot(1, 1, -1.5, 4.5, 3.0, 1003), robot(1, 2, -4.5, 2.5, -1.2), robot(1, 3, -6.2, 0.5, 1.57)};
  ws.nrobots = int32_t(ws.robots.size());
  using W = rcll::workpiece_t;
  ws.workpieces = {piece(2007, W::AT_GRIPPER, 0, 0, 1, {1, 3, 4}, "C-R1"), piece(1003, W::AT_GRIPPER, 0, 0, 0, {2}, "M-R1"),
                   piece(3002, W::AT_FLOOR, 0.5, 7.5, 2, {}), piece(1009, W::AT_FLOOR, -0.6, 7.4, 0, {4, 2})};
  ws.nworkpieces = int32_t(ws.workpieces.size());
  for (const auto& m : full_layout().machines) {
    rcll::mps_state_t s{};
    s.name = m.name;
    s.nshelf = 0;
    s.light_green = 1;
    ws.machines.push_back(s);
  }
  ws.machines[1].light_green = 0, ws.machines[1].light_yellow = 2;  // C-CS1 processing
  ws.machines[4].light_green = 0, ws.machines[4].light_red = 1;     // C-RS1 broken
  ws.nmachines = int32_t(ws.machines.size());

  rcll::game_state_t& gs = sc.gs;
  gs.state = rcll::game_state_t::STATE_RUNNING;
  gs.phase = rcll::game_state_t::PHASE_PRODUCTION;
  gs.game_time = 512.0;
  gs.points_cyan = 87;
  gs.points_magenta = 54;
  gs.team_cyan = "Carologistics";
  gs.team_magenta = "GRIPS";

  sc.orders = {order(1, 0, 3, {}, 2, 1, 1, 0, 0, 1020, 2),           order(2, 1, 1, {2}, 1, 1, 0, 1, 0, 1020, 1),
               order(3, 2, 2, {1, 4}, 1, 1, 0, 0, 773, 901, 2),      order(4, 3, 1, {4, 1, 3}, 2, 1, 0, 0, 650, 1020, 1),
               order(5, 0, 2, {}, 1, 2, 1, 0, 300, 560, 3, true),    order(6, 1, 3, {3}, 2, 1, 0, 0, 420, 500, 0),
               order(7, 0, 1, {}, 1, 1, 0, 0, 120, 400, 2),          order(8, 2, 3, {2, 2}, 2, 1, 0, 0, 880, 1020, 3),
               order(9, 0, 3, {}, 1, 1, 0, 0, 950, 1020, 1)};

  auto machine = [&](const std::string& name, const std::string& state) {
    rcll::machine_t m{};
    m.name = name;
    m.type = name.substr(2, 2);
    m.state = state;
    m.team = int8_t(name[0] == 'M');
    m.nrings = 0;
    sc.machines[name] = m;
  };
  for (const auto& m : full_layout().machines) machine(m.name, "IDLE");
  machine("C-CS1", "PROCESSING");
  machine("C-RS1", "BROKEN");
  machine("C-RS2", "PREPARED");
  machine("M-DS", "DOWN");
  machine("M-BS", "READY-AT-OUTPUT");
  sc.prepared["C-CS1"] = "MOUNT CAP";
  sc.prepared["C-RS2"] = "RING YELLOW";

  auto view = [&](int team, int n, const std::string& goal, const std::string& gp, const std::string& action,
                  const std::string& ap) {
    rcll::robot_view_t v{};
    v.team = int8_t(team);
    v.robot = n;
    v.goal_id = 10 + n;
    v.goal_class = goal;
    v.goal_params = gp;
    v.action = action;
    v.action_params = ap;
    sc.views[{team, n}] = v;
  };
  view(0, 1, "MOUNT-NEXT-RING", "order=4 rs=C-RS2 wp=WP-C1-1", "move", "to=C-RS2 side=INPUT");
  view(0, 2, "DELIVER", "order=5 ds=C-DS", "wp-get", "m=C-CS2 side=OUTPUT");
  view(1, 1, "FILL-RS", "rs=M-RS1", "move", "to=M-RS1 side=INPUT");
  view(1, 3, "ENTER-FIELD", "", "enter-field", "");
  auto path = [&](int team, int n, std::vector<float> xy) {
    rcll::robot_path_t p{};
    p.team = int8_t(team);
    p.robot = n;
    for (size_t i = 0; i + 1 < xy.size(); i += 2) {
      p.x.push_back(xy[i]);
      p.y.push_back(xy[i + 1]);
    }
    p.npoints = int32_t(p.x.size());
    sc.paths[{team, n}] = p;
  };
  path(0, 1, {2.2f, 4.4f, 2.0f, 3.2f, 1.6f, 2.6f, 1.5f, 2.4f});
  path(1, 1, {-2.2f, 3.6f, -4.0f, 2.8f, -6.3f, 2.6f});
  rcll::robot_t ri{};
  ri.team = 1;
  ri.number = 2;
  ri.state = rcll::robot_t::MAINTENANCE;
  ri.maintenance_time_remaining = 41.5;
  sc.robot_info[{1, 2}] = ri;

  const char* ticks[][2] = {{"08:02  CYAN +2 cap-retrieved C-CS2", "g"}, {"08:11  fault robot C-R3: outage (lost)", "b"},
                            {"08:14  C-RS1 BROKEN: wrong ring colour", "b"}, {"08:20  MAGENTA delivered order 2", "g"},
                            {"08:20  MAGENTA +20 delivery order 2", "g"}, {"08:25  M-R2 GO-WAIT failed: TIMEOUT", "w"},
                            {"08:31  CYAN +10 cap-mounted order 1", "g"}};
  for (auto& t : ticks) {
    TickerLine l;
    l.text = t[0];
    l.color = t[1][0] == 'g' ? Rgb{20, 130, 50} : t[1][0] == 'b' ? Rgb{200, 30, 30} : Rgb{190, 110, 0};
    sc.ticker.push_back(l);
  }
  return sc;
}

}  // namespace rcll::render::fixture
