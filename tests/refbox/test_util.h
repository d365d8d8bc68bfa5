#pragma once
// Helpers for the refbox rule tests: a scripted game stepped at 10 Hz.
#include <cmath>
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
