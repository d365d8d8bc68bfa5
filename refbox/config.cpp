#include "refbox/config.h"

#include "domain/field.h"
#include "domain/layout_rules.h"

namespace rcll::refbox {

bool Config::plays(domain::Team t) const {
  if (team_cyan.empty() && team_magenta.empty()) return true;
  return !(t == domain::Team::Cyan ? team_cyan : team_magenta).empty();
}

namespace {
// refbox.maintenance and refbox.breaks: scheduled events in production seconds
void read_scheduled(domain::YamlMap& m, const domain::Scenario& s, Config& c) {
  // scheduled events are production seconds: one after production and overtime never happens
  const double last_s = s.production_s + s.overtime_s;
  const std::string inside_game = "expected production seconds inside the game (at most " +
                                  std::to_string(static_cast<long long>(last_s)) + " s: production plus overtime)";
  for (auto& e : m.maps("maintenance")) {
    MaintenanceSpec ms;
    std::string team = e.get<std::string>("team");
    auto t = domain::team_from_string(team);
    if (!t) e.fail("team", "expected cyan or magenta, got '" + team + "'");
    ms.team = *t;
    // a maintenance of a robot that is not in the game would silently never happen
    const domain::TeamSpec& ts = ms.team == domain::Team::Cyan ? s.cyan : s.magenta;
    if (ts.name.empty() || (!ts.external && ts.robots == 0))
      e.fail("team", "team " + team + " does not play in this game");
    ms.robot = e.get<int>("robot");
    if (ms.robot < 1 || ms.robot > 3) e.fail("robot", "expected a robot number 1..3");
    if (!ts.external && ms.robot > ts.robots)
      e.fail("robot", "team " + team + " has " + std::to_string(ts.robots) + " robot" + (ts.robots == 1 ? "" : "s") +
                          ", got robot " + std::to_string(ms.robot));
    ms.at_s = e.get<double>("at_s");
    if (ms.at_s < 0) e.fail("at_s", "expected non-negative seconds");
    if (ms.at_s > last_s) e.fail("at_s", inside_game);
    ms.duration_s = e.get<double>("duration_s", 60.0);
    if (ms.duration_s < 0) e.fail("duration_s", "expected non-negative seconds");
    // one robot's maintenances come one after the other: one inside another would be a second
    // cycle (−5 points) of a robot that is already out
    for (std::size_t j = 0; j < c.maintenance.size(); ++j) {
      const MaintenanceSpec& x = c.maintenance[j];
      if (x.team != ms.team || x.robot != ms.robot ||
          !domain::spells_too_close(x.at_s, x.at_s + x.duration_s, ms.at_s, ms.at_s + ms.duration_s, 1.0))
        continue;
      e.fail("at_s", "robot " + std::to_string(ms.robot) + " of team " + team + " is in maintenance from " +
                         std::to_string(static_cast<long long>(x.at_s)) + " s (maintenance[" + std::to_string(j) +
                         "]) until " + std::to_string(static_cast<long long>(x.at_s + x.duration_s)) +
                         " s: expected one robot's maintenances one after the other, each at least 1 s after the last ended");
    }
    e.finish();
    c.maintenance.push_back(ms);
  }
  for (auto& e : m.maps("breaks")) {
    BreakSpec b;
    b.machine = e.get<std::string>("machine");
    if (!domain::is_machine_name(b.machine)) e.fail("machine", "unknown machine '" + b.machine + "' (expected C-BS ... M-SS)");
    b.at_s = e.get<double>("at_s");
    if (b.at_s < 0) e.fail("at_s", "expected non-negative seconds");
    if (b.at_s > last_s) e.fail("at_s", inside_game);
    e.finish();
    c.breaks.push_back(b);
  }
}
}  // namespace

Config read_config(const domain::Scenario& s) {
  Config c;
  c.seed = s.seed;
  c.setup_s = s.setup_s;
  c.exploration_s = s.exploration_s;
  c.production_s = s.production_s;
  c.overtime_s = s.overtime_s;
  c.team_cyan = s.cyan.name;
  c.team_magenta = s.magenta.name;
  c.setup = s.setup;
  c.layout = domain::game_layout(s);
  c.gateway = s.has_gateway();
  c.external_referee = s.external_referee();
  c.post_game_s = s.post_game_s();

  domain::YamlMap m = s.section(s.refbox, "refbox");
  std::string rules = m.get<std::string>("rules", "code");
  if (rules == "rulebook") c.machine.prepare_timeout_s = 30;
  else if (rules != "code") m.fail("rules", "expected 'code' or 'rulebook', got '" + rules + "'");
  c.machine.prepare_timeout_s = m.get<double>("prepare_timeout_s", c.machine.prepare_timeout_s);
  c.machine.processing_timeout_s = m.get<double>("processing_timeout_s", c.machine.processing_timeout_s);
  c.machine.broken_s = m.get<double>("broken_s", c.machine.broken_s);
  c.machine.wait_idle_s = m.get<double>("wait_idle_s", c.machine.wait_idle_s);
  for (auto [k, v] : {std::pair<const char*, double>{"prepare_timeout_s", c.machine.prepare_timeout_s},
                      {"processing_timeout_s", c.machine.processing_timeout_s},
                      {"broken_s", c.machine.broken_s},
                      {"wait_idle_s", c.machine.wait_idle_s}})
    if (!(v > 0)) m.fail(k, "expected a positive number of seconds");
  c.down_times = m.get<bool>("down_times", true);
  c.machine.prepare_timeout_during_down = m.get<bool>("prepare_timeout_during_down", true);
  c.tracking = m.get<bool>("workpiece_tracking", true);
  c.fail_safe = m.get<bool>("fail_safe", true);
  c.auto_confirm = m.get<bool>("auto_confirm", true);
  read_scheduled(m, s, c);
  m.finish();
  return c;
}

}  // namespace rcll::refbox
