#include "sim/config.h"

#include <initializer_list>
#include <iterator>
#include <sstream>
#include <utility>

#include "domain/field.h"

namespace rcll::sim {

using domain::YamlMap;

namespace {
// in the order of the enums
constexpr const char* kActionClassNames[kActionClasses] = {"move",     "conveyor_get", "conveyor_put",
                                                           "shelf_get", "slide_put",   "discard"};
constexpr const char* kFailEffectNames[] = {"retry", "drop", "misplace"};
}  // namespace

const char* to_string(ActionClass c) {
  const auto k = static_cast<std::size_t>(c);
  return k < std::size(kActionClassNames) ? kActionClassNames[k] : "?";
}

const char* to_string(FailEffect e) {
  const auto k = static_cast<std::size_t>(e);
  return k < std::size(kFailEffectNames) ? kFailEffectNames[k] : "?";
}

std::string robot_name(domain::Team team, int robot) {
  return std::string(domain::team_prefix(team)) + "-R" + std::to_string(robot);
}

namespace {

double positive(YamlMap& m, const std::string& key, double def) {
  double v = m.get<double>(key, def);
  if (!(v > 0)) m.fail(key, "expected a positive number");
  return v;
}
double non_negative(YamlMap& m, const std::string& key, double def) {
  double v = m.get<double>(key, def);
  if (!(v >= 0)) m.fail(key, "expected a number >= 0");
  return v;
}

using Keys = std::initializer_list<std::pair<const char*, double*>>;
void read_positive(YamlMap& m, Keys keys) {
  for (const auto& [key, v] : keys) *v = positive(m, key, *v);
}
void read_non_negative(YamlMap& m, Keys keys) {
  for (const auto& [key, v] : keys) *v = non_negative(m, key, *v);
}

void read_robot_ref(YamlMap& m, const std::string& key, domain::Team& team, int& robot, const SimConfig& c) {
  std::string n = m.get<std::string>(key);
  bool ok = n.size() == 4 && (n[0] == 'C' || n[0] == 'M') && n[1] == '-' && n[2] == 'R' && n[3] >= '1' && n[3] <= '3';
  if (!ok) m.fail(key, "expected a robot name such as C-R1 or M-R3, got '" + n + "'");
  team = n[0] == 'C' ? domain::Team::Cyan : domain::Team::Magenta;
  robot = n[3] - '0';
  int have = team == domain::Team::Cyan ? c.cyan_robots : c.magenta_robots;
  if (robot > have) m.fail(key, "robot " + n + " is not in the game (the team has " + std::to_string(have) + ")");
}

void read_robot(YamlMap& m, RobotParams& p) {
  YamlMap r = m.map_or_empty("robot");
  p.radius = positive(r, "radius", p.radius);
  if (p.radius > 0.4) r.fail("radius", "expected at most 0.4 m");
  read_positive(r, {{"max_speed", &p.max_speed}, {"max_omega", &p.max_omega}, {"max_accel", &p.max_accel},
                    {"max_alpha", &p.max_alpha}});
  r.finish();
}

void read_nav(YamlMap& m, NavParams& nav) {
  YamlMap n = m.map_or_empty("nav");
  nav.cell = positive(n, "cell", nav.cell);
  if (nav.cell < 0.02 || nav.cell > 0.5) n.fail("cell", "expected 0.02..0.5 m");
  read_non_negative(n, {{"clearance", &nav.clearance}, {"tight_clearance", &nav.tight_clearance}});
  nav.explore_range = positive(n, "explore_range", nav.explore_range);
  if (nav.tight_clearance > nav.clearance) n.fail("tight_clearance", "expected at most clearance");
  read_positive(n, {{"move_timeout_s", &nav.move_timeout_s}, {"replan_after_s", &nav.replan_after_s}});
  nav.wait_beside_taken_point = n.get<bool>("wait_beside_taken_point", nav.wait_beside_taken_point);
  n.finish();
}

void read_durations(YamlMap& m, Durations& u) {
  YamlMap d = m.map_or_empty("durations");
  read_non_negative(d, {{"conveyor_get", &u.conveyor_get}, {"shelf_get", &u.shelf_get},
                        {"conveyor_put", &u.conveyor_put}, {"slide_put", &u.slide_put}, {"discard", &u.discard},
                        {"in_to_mid", &u.in_to_mid}, {"mid_to_out", &u.mid_to_out}, {"cap", &u.cap},
                        {"ring", &u.ring}, {"dispense", &u.dispense}, {"ss_retrieve", &u.ss_retrieve}});
  if (d.has("ds_gates")) {
    auto g = d.list<double>("ds_gates");
    if (g.size() != 3) d.fail("ds_gates", "expected 3 durations (gates 1..3)");
    for (int i = 0; i < 3; ++i) {
      if (!(g[i] >= 0)) d.fail("ds_gates", "expected numbers >= 0");
      u.ds_gates[i] = g[i];
    }
  }
  d.finish();
}

void read_ss_piece(YamlMap& m, PieceSpec& piece) {
  if (!m.has("ss_piece")) return;
  YamlMap p = m.map("ss_piece");
  std::string b = p.get<std::string>("base", "BLACK");
  if (b == "NONE") {
    piece.base = domain::BaseColor::None;
  } else {
    auto bc = domain::base_from_string(b);
    if (!bc || *bc == domain::BaseColor::None) p.fail("base", "expected RED, BLACK, SILVER, CLEAR or NONE");
    piece.base = *bc;
  }
  piece.rings.clear();
  for (const auto& r : p.list<std::string>("rings")) {
    auto rc = domain::ring_from_string(r);
    if (!rc || *rc == domain::RingColor::None) p.fail("rings", "expected ring colours BLUE, GREEN, ORANGE, YELLOW");
    piece.rings.push_back(*rc);
  }
  if (piece.rings.size() > 3) p.fail("rings", "at most 3 rings");
  std::string cp = p.get<std::string>("cap", "BLACK");
  if (cp == "NONE") {
    piece.cap = domain::CapColor::None;
  } else {
    auto cc = domain::cap_from_string(cp);
    if (!cc) p.fail("cap", "expected BLACK, GREY or NONE");
    piece.cap = *cc;
  }
  p.finish();
}

FailureSpec read_failure(YamlMap e) {
  FailureSpec fs;
  fs.p = e.get<double>("p", 0.0);
  if (!(fs.p >= 0 && fs.p <= 1)) e.fail("p", "expected a probability 0..1");
  std::string eff = e.get<std::string>("effect", "retry");
  if (eff == "retry") fs.effect = FailEffect::Retry;
  else if (eff == "drop") fs.effect = FailEffect::Drop;
  else if (eff == "misplace") fs.effect = FailEffect::Misplace;
  else e.fail("effect", "expected retry, drop or misplace, got '" + eff + "'");
  e.finish();
  return fs;
}

void read_failures(YamlMap& m, SimConfig& c) {
  if (c.profile.active() && m.has("failures"))
    m.fail("failures", "not used with profile " + c.profile.name +
                           ": its handling failures are set in sim.profile.handling.<class>.p (sim/profile.h)");
  YamlMap f = m.map_or_empty("failures");
  for (int i = 0; i < kActionClasses; ++i) {
    const char* key = to_string(static_cast<ActionClass>(i));
    if (f.has(key)) c.failures[i] = read_failure(f.map(key));
    else f.touch(key);
  }
  f.finish();
}

// sim faults are simulated seconds since the start of the run: one after the game never happens
std::string in_game(double game_s) {
  return "expected simulated seconds inside the game (at most " + std::to_string(static_cast<long long>(game_s)) +
         " s: every phase plus overtime)";
}

void read_faults(YamlMap& m, SimConfig& c, double game_s) {
  c.stuck_p = m.get<double>("stuck_p", 0.0);
  if (!(c.stuck_p >= 0 && c.stuck_p <= 1)) m.fail("stuck_p", "expected a probability 0..1");
  c.shelf_refill_s = m.get<double>("shelf_refill_s", 0.0);
  if (!(c.shelf_refill_s >= 0)) m.fail("shelf_refill_s", "expected seconds >= 0 (0: never)");
  for (auto& mf : m.maps("machine_faults")) {
    MachineFaultSpec spec;
    spec.machine = mf.get<std::string>("machine");
    if (!domain::is_machine_name(spec.machine)) mf.fail("machine", "unknown machine '" + spec.machine + "'");
    spec.at_s = non_negative(mf, "at_s", 0.0);
    if (spec.at_s > game_s) mf.fail("at_s", in_game(game_s));
    std::string kind = mf.get<std::string>("kind", "stuck");
    if (kind != "stuck") mf.fail("kind", "expected 'stuck'");
    mf.finish();
    c.machine_faults.push_back(spec);
  }
  for (auto& o : m.maps("outages")) {
    OutageSpec spec;
    read_robot_ref(o, "robot", spec.team, spec.robot, c);
    spec.at_s = non_negative(o, "at_s", 0.0);
    if (spec.at_s > game_s) o.fail("at_s", in_game(game_s));
    spec.for_s = o.get<double>("for_s", -1.0);
    // one robot's outages come one after the other (a later one inside an earlier one would cut
    // it short); one without for_s (or < 0) is for good
    auto end_s = [](const OutageSpec& x) { return x.for_s < 0 ? 1e300 : x.at_s + x.for_s; };
    for (std::size_t j = 0; j < c.outages.size(); ++j) {
      const OutageSpec& x = c.outages[j];
      if (x.team != spec.team || x.robot != spec.robot || !domain::spells_too_close(x.at_s, end_s(x), spec.at_s, end_s(spec), 1.0))
        continue;
      std::ostringstream why;
      why << o.get<std::string>("robot") << " is out from " << x.at_s << " s (outages[" << j << "]) "
          << (x.for_s < 0 ? std::string("for good") : "until " + std::to_string(static_cast<long long>(end_s(x))) + " s")
          << ": expected one robot's outages one after the other, each at least 1 s after the last ended";
      o.fail("at_s", why.str());
    }
    o.finish();
    c.outages.push_back(spec);
  }
}

}  // namespace

SimConfig read_config(const domain::Scenario& s) {
  SimConfig c;
  c.seed = s.seed;
  c.cyan_robots = s.cyan.robots;
  c.magenta_robots = s.magenta.robots;
  c.shelves = s.setup.shelves;  // the game setup's shelf contents (scenario field.shelves)

  YamlMap m = s.section(s.sim, "sim");
  c.profile = read_profile(m);
  if (c.profile.active()) {  // the platform's kinematics are the defaults of sim.robot
    c.robot.max_speed = c.profile.cruise_speed;
    c.robot.max_accel = c.profile.max_accel;
  }
  c.physics_hz = m.get<int>("physics_hz", c.physics_hz);
  if (c.physics_hz < 5 || c.physics_hz > 1000) m.fail("physics_hz", "expected 5..1000");
  read_robot(m, c.robot);
  read_nav(m, c.nav);
  read_durations(m, c.dur);
  read_ss_piece(m, c.ss_piece);
  read_failures(m, c);
  read_faults(m, c, s.max_game_seconds());
  m.finish();
  return c;
}

}  // namespace rcll::sim
