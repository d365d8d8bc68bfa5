#pragma once
// Helpers for the refbox rule tests: a scripted game stepped at 10 Hz.
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "domain/game_setup.h"
#include "refbox/game.h"

namespace rcll::refbox::testing {

inline Config base_config(double setup = 0, double expl = 0, double prod = 1020) {
  Config c;
  c.seed = 7;
  c.setup_s = setup;
  c.exploration_s = expl;
  c.production_s = prod;
  c.team_cyan = "Cyan";
  c.team_magenta = "Magenta";
  c.down_times = false;
  c.layout = domain::load_layout_yaml(std::string(RCLL_SOURCE_DIR) + "/field-layouts/default.yaml");
  return c;
}

/// A Game driven tick by tick; collects every output.
struct Driver {
  Game game;
  double now = 0;
  double dt = 0.1;
  std::vector<Outputs> log;
  explicit Driver(Config c) : game(std::move(c)) {}

  Outputs& step(const Inputs& in = {}) {
    log.push_back(game.step(in, now));
    now = std::round((now + dt) * 1e6) / 1e6;
    return log.back();
  }
  /// Steps until run time t (exclusive).
  void run_until(double t) {
    while (now < t - 1e-9) step();
  }
  /// Every "points" report event since the start (parsed).
  std::vector<nlohmann::json> points(const std::string& kind = "") const {
    std::vector<nlohmann::json> r;
    for (const auto& o : log)
      for (const auto& e : o.all<rcll::report_event_t>("REPORT"))
        if (e.section == "points") {
          auto j = nlohmann::json::parse(e.json);
          if (kind.empty() || j["kind"] == kind) r.push_back(j);
        }
    return r;
  }
  std::vector<rcll::mps_command_t> commands(const std::string& machine, int8_t cmd = 0) const {
    std::vector<rcll::mps_command_t> r;
    for (const auto& o : log)
      for (const auto& c : o.all<rcll::mps_command_t>("MPS_COMMAND"))
        if (c.machine == machine && (cmd == 0 || c.command == cmd)) r.push_back(c);
    return r;
  }
  std::vector<std::string> attentions() const {
    std::vector<std::string> r;
    for (const auto& o : log)
      for (const auto& a : o.all<rcll::attention_t>("ATTENTION")) r.push_back(a.message);
    return r;
  }
  const Machine& machine(const std::string& n) const { return game.state().machines.at(n); }
};

}  // namespace rcll::refbox::testing

namespace rcll::refbox::testing {

/// A minimal stand-in for the sim's MPS: every command finishes in the next step.
/// Tests put workpieces on inputs, take them from outputs and feed RS slides.
struct FakeMps {
  struct M {
    rcll::mps_state_t s{};
    int done = 0;
    std::vector<rcll::mps_command_t> todo;
    int busy_steps = 0;  // steps the current command stays busy
    bool dirty = true;
  };
  std::map<std::string, M> ms;
  int next_id = 1001;
  int busy_for = 0;  // extra steps each command stays busy

  M& m(const std::string& n) {
    auto& x = ms[n];
    x.s.name = n;
    return x;
  }
  void put_input(const std::string& n, int id) { m(n).s.wp_input = id; m(n).dirty = true; }
  void take_output(const std::string& n) {
    auto& x = m(n);
    x.s.wp_output = 0;
    if (x.s.wp_input && n.find("BS") != std::string::npos) x.s.wp_input = 0;
    x.s.ready = false;
    x.dirty = true;
  }
  void add_base(const std::string& n) { m(n).s.slide_count++; m(n).dirty = true; }
  void jam(const std::string& n) { m(n).busy_steps = 1000000; }

  /// Applies the commands of the last step's outputs and returns the sensor reports.
  std::vector<rcll::mps_sensor_t> react(const Outputs& o) {
    for (const auto& c : o.all<rcll::mps_command_t>("MPS_COMMAND")) m(c.machine).todo.push_back(c);
    std::vector<rcll::mps_sensor_t> out;
    for (auto& [n, x] : ms) {
      if (x.busy_steps > 0 && !x.todo.empty()) {
        --x.busy_steps;
        x.s.busy = true;
      } else {
        for (const auto& c : x.todo) apply(x, c);
        if (!x.todo.empty()) x.busy_steps = busy_for;
        x.todo.clear();
        x.s.busy = false;
      }
      rcll::mps_sensor_t s{};
      s.last_command_id = x.done;
      s.state = x.s;
      out.push_back(s);
    }
    return out;
  }
  void apply(M& x, const rcll::mps_command_t& c) {
    using C = rcll::mps_command_t;
    auto& s = x.s;
    switch (c.command) {
      case C::RESET:
        s.wp_input = s.wp_middle = s.wp_output = 0;
        s.ready = false;
        s.slide_count = 0;
        break;
      case C::DISPENSE_BASE: {
        int id = c.arg1 * 1000 + next_id++ % 1000;
        if (c.arg2 == 1) s.wp_input = id;
        else s.wp_output = id;
        s.barcode = id;
        s.ready = true;
        break;
      }
      case C::CONVEYOR_TO_MIDDLE:
        s.wp_middle = s.wp_input;
        s.wp_input = 0;
        s.barcode = s.wp_middle;
        break;
      case C::CONVEYOR_TO_OUTPUT:
        s.wp_output = s.wp_middle ? s.wp_middle : s.wp_input;
        s.wp_middle = s.wp_input = 0;
        s.ready = s.wp_output != 0;
        break;
      case C::DELIVER:
        s.barcode = s.wp_input;
        s.wp_input = 0;
        break;
      case C::SS_RETRIEVE:
        s.wp_output = 3999;
        s.ready = true;
        break;
      default:
        break;
    }
    x.done = c.id;
  }
};

/// A Driver with a FakeMps in the loop.
struct Loop : Driver {
  FakeMps mps;
  Inputs next;
  explicit Loop(Config c) : Driver(std::move(c)) {}
  Outputs& tick() {
    Inputs in = std::move(next);
    next = Inputs{};
    Outputs& o = step(in);
    next.sensors = mps.react(o);
    return o;
  }
  void ticks(int n) {
    for (int i = 0; i < n; ++i) tick();
  }
  void wait(double s) { ticks(static_cast<int>(std::lround(s / dt))); }
  void prepare(rcll::prepare_machine_t p, Team channel) { next.prepares.push_back({channel, p}); }
  /// Ticks until the machine is in state s (at most max_s seconds); true if reached.
  bool until(const std::string& n, MState s, double max_s = 60) {
    for (int i = 0; i < static_cast<int>(max_s / dt); ++i) {
      if (machine(n).state == s) return true;
      tick();
    }
    return machine(n).state == s;
  }
};

inline rcll::prepare_machine_t prep(const std::string& machine) {
  rcll::prepare_machine_t p{};
  p.machine = machine;
  p.team = machine[0] == 'M' ? 1 : 0;
  return p;
}
inline rcll::prepare_machine_t prep_bs(const std::string& m, int side, int color) {
  auto p = prep(m);
  p.bs_side = static_cast<int8_t>(side);
  p.bs_color = static_cast<int8_t>(color);
  return p;
}
inline rcll::prepare_machine_t prep_rs(const std::string& m, domain::RingColor c) {
  auto p = prep(m);
  p.rs_ring_color = static_cast<int8_t>(c);
  return p;
}
inline rcll::prepare_machine_t prep_cs(const std::string& m, int op) {
  auto p = prep(m);
  p.cs_operation = static_cast<int8_t>(op);
  return p;
}
inline rcll::prepare_machine_t prep_ds(const std::string& m, int order) {
  auto p = prep(m);
  p.ds_order_id = order;
  return p;
}
inline rcll::prepare_machine_t prep_ss(const std::string& m, int op) {
  auto p = prep(m);
  p.ss_operation = static_cast<int8_t>(op);
  return p;
}

}  // namespace rcll::refbox::testing

namespace rcll::refbox::testing {

/// A fixed game: known orders and rings, production only, no down times.
///   RS1 = (BLUE cost 2, GREEN 0), RS2 = (ORANGE cost 1, YELLOW 0)
///   order 1 C0 RED/BLACK [0,1020] gate 1; order 2 C1 BLACK+BLUE/GREY [0,1020];
///   order 3 C0 SILVER/GREY q=2 [100,200] competitive; order 4 C2 RED+GREEN+ORANGE/BLACK [0,1020];
///   order 5 C3 BLACK+ORANGE,BLUE,GREEN/GREY [0,1020]; order 6 C0 RED/GREY [500,600] activates at 400.
inline Config fixed_config() {
  using domain::RingColor;
  Config c = base_config(0, 0, 1020);
  auto& g = c.setup;
  for (const char* p : {"C-", "M-"}) {
    g.rs_rings[std::string(p) + "RS1"] = {RingColor::Blue, RingColor::Green};
    g.rs_rings[std::string(p) + "RS2"] = {RingColor::Orange, RingColor::Yellow};
  }
  g.ring_cost = {{RingColor::Blue, 2}, {RingColor::Green, 0}, {RingColor::Orange, 1}, {RingColor::Yellow, 0}};
  auto order = [](int id, int cx, domain::BaseColor b, std::vector<RingColor> r, domain::CapColor cap, int q, int begin,
                  int end, int act, bool comp) {
    domain::Order o;
    o.id = id;
    o.complexity = cx;
    o.base = b;
    o.rings = r;
    o.cap = cap;
    o.quantity = q;
    o.delivery_begin = begin;
    o.delivery_end = end;
    o.activate_at = act;
    o.competitive = comp;
    o.gate = 1;
    return o;
  };
  using domain::BaseColor;
  using domain::CapColor;
  g.orders = {order(1, 0, BaseColor::Red, {}, CapColor::Black, 1, 0, 1020, 0, false),
              order(2, 1, BaseColor::Black, {RingColor::Blue}, CapColor::Grey, 1, 0, 1020, 0, false),
              order(3, 0, BaseColor::Silver, {}, CapColor::Grey, 2, 100, 200, 0, true),
              order(4, 2, BaseColor::Red, {RingColor::Green, RingColor::Orange}, CapColor::Black, 1, 0, 1020, 0, false),
              order(5, 3, BaseColor::Black, {RingColor::Orange, RingColor::Blue, RingColor::Green}, CapColor::Grey, 1, 0, 1020, 0, false),
              order(6, 0, BaseColor::Red, {}, CapColor::Grey, 1, 500, 600, 400, false)};
  return c;
}

}  // namespace rcll::refbox::testing
