// Tests of the shared RCLL vocabulary: zones, geometry, layouts, refbox reports, scenarios, RNG.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "domain/error.h"
#include "domain/field.h"
#include "domain/game_setup.h"
#include "domain/random.h"
#include "domain/scenario.h"
#include "tests/common/refusal.h"
#include "tests/common/scratch.h"

using namespace rcll::domain;
namespace fs = std::filesystem;

namespace {
std::string expect_error(const std::string& yaml) {
  return rcll_test::refusal_of([&] { load_scenario_string(yaml, "s.yaml", RCLL_SOURCE_DIR "/scenarios"); });
}
const std::string kOk = "teams: {cyan: {name: A, robots: 3}}\nfield: {layout: field-layouts/default.yaml}\n";
}  // namespace

// Tests that zone names, refbox codes and centres follow the 2019 field frame.
TEST(Zone, NamesCodesCentres) {
  auto z = zone_from_name("C_Z44");
  ASSERT_TRUE(z);
  EXPECT_EQ(z->code(), 44);
  EXPECT_DOUBLE_EQ(z->cx(), 3.5);
  EXPECT_DOUBLE_EQ(z->cy(), 3.5);
  auto m = zone_from_name("M_Z67");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->code(), 1067);
  EXPECT_DOUBLE_EQ(m->cx(), -5.5);
  EXPECT_EQ(zone_from_code(1067)->name(), "M_Z67");
  EXPECT_FALSE(zone_from_name("C_Z81"));
  EXPECT_FALSE(zone_from_name("X_Z11"));
  EXPECT_FALSE(zone_from_name("C_Z51")->exists());
  EXPECT_TRUE(zone_from_name("C_Z52")->exists());
  EXPECT_EQ(zone_at(-0.2, 7.9)->name(), "M_Z18");
}

// Tests that the input side faces the rotation and the output the opposite way.
TEST(Field, MachineSides) {
  Zone z = *zone_from_name("C_Z44");
  Pose2 in = machine_side_pose(z, 0, Side::Input, 0.5);
  Pose2 out = machine_side_pose(z, 0, Side::Output, 0.5);
  EXPECT_NEAR(in.x, 3.5 + 0.175 + 0.5, 1e-9);
  EXPECT_NEAR(out.x, 3.5 - 0.675, 1e-9);
  EXPECT_NEAR(std::fabs(in.ori), M_PI, 1e-9);  // faces the machine
  Pose2 up = machine_side_pose(z, 90, Side::Input, 0.5);
  EXPECT_NEAR(up.y, 3.5 + 0.675, 1e-9);
  EXPECT_EQ(machine_type("C-RS2"), MachineType::RS);
  EXPECT_EQ(machine_team("M-CS1"), Team::Magenta);
  EXPECT_EQ(machine_name(Team::Cyan, MachineType::CS, 2), "C-CS2");
}

// Tests that all twenty real refbox game reports import with 14 machines, ring specs and 9 orders.
TEST(GameSetup, ImportsRealRefboxReports) {
  fs::path dir = fs::path(RCLL_SOURCE_DIR) / "field-layouts" / "refbox-2019";
  ASSERT_TRUE(fs::exists(dir)) << dir;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    GameSetup g = load_refbox_report(e.path().string());
    EXPECT_EQ(g.layout.machines.size(), 14u) << e.path();
    EXPECT_EQ(g.rs_rings.size(), 4u);
    EXPECT_EQ(g.ring_cost.size(), 4u);
    EXPECT_EQ(g.orders.size(), 9u);
    for (const auto& o : g.orders) EXPECT_EQ(static_cast<int>(o.rings.size()), o.complexity);
    ++n;
  }
  EXPECT_EQ(n, 20);
}

namespace {
// every JSON integer of a report in the form mongoexport writes for a BSON int64 in canonical mode
nlohmann::json as_number_long(const nlohmann::json& j) {
  if (j.is_number_integer()) return {{"$numberLong", std::to_string(j.get<long long>())}};
  nlohmann::json out = j;
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) out[it.key()] = as_number_long(it.value());
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) out[i] = as_number_long(j[i]);
  return out;
}
std::string load_error(const std::string& path) {
  return rcll_test::refusal_of([&] { load_refbox_report(path); });
}
}  // namespace

// Tests that a game report as mongoexport writes it (Extended JSON integers, _id and dates, a
// one-element --jsonArray) imports as the same game, and that an export of several reports or a
// malformed $numberLong is refused with the file and key path.
TEST(GameSetup, ImportsMongoExportForms) {
  const std::string src = std::string(RCLL_SOURCE_DIR) + "/field-layouts/refbox-2019/benchmark_003.json";
  const GameSetup want = load_refbox_report(src);
  nlohmann::json doc = nlohmann::json::parse(std::ifstream(src));
  nlohmann::json ext = as_number_long(doc);
  ext["_id"] = {{"$oid", "5d2f0c3e8c1a4b0001a2b3c4"}};
  ext["start-time"] = {{"$date", {{"$numberLong", "1562515200000"}}}};
  ASSERT_TRUE(ext["machines"][0]["rotation"].is_object());  // the conversion reached nested keys
  ext["machines"][1]["rotation"] = 180.0;                    // an integral double is an integer too
  const std::string ext_path = rcll_test::scratch("report-extjson.json").string();
  std::ofstream(ext_path) << ext.dump();
  const std::string arr_path = rcll_test::scratch("report-array.json").string();
  std::ofstream(arr_path) << nlohmann::json::array({doc}).dump(1);
  for (const std::string& path : {ext_path, arr_path}) {
    SCOPED_TRACE(path);
    const GameSetup got = load_refbox_report(path);
    ASSERT_EQ(got.layout.machines.size(), want.layout.machines.size());
    for (std::size_t i = 0; i < want.layout.machines.size(); ++i) {
      EXPECT_EQ(got.layout.machines[i].name, want.layout.machines[i].name);
      EXPECT_EQ(got.layout.machines[i].zone.name(), want.layout.machines[i].zone.name());
      EXPECT_EQ(got.layout.machines[i].rotation, want.layout.machines[i].rotation);
    }
    EXPECT_EQ(got.ring_cost, want.ring_cost);
    EXPECT_EQ(got.rs_rings, want.rs_rings);
    ASSERT_EQ(got.orders.size(), want.orders.size());
    for (std::size_t i = 0; i < want.orders.size(); ++i) {
      EXPECT_EQ(got.orders[i].id, want.orders[i].id);
      EXPECT_EQ(got.orders[i].quantity, want.orders[i].quantity);
      EXPECT_EQ(got.orders[i].delivery_begin, want.orders[i].delivery_begin);
      EXPECT_EQ(got.orders[i].delivery_end, want.orders[i].delivery_end);
      EXPECT_EQ(got.orders[i].gate, want.orders[i].gate);
      EXPECT_EQ(got.orders[i].activate_at, want.orders[i].activate_at);
    }
  }
  const std::string lines_path = rcll_test::scratch("report-lines.json").string();
  std::ofstream(lines_path) << doc.dump() << "\n" << doc.dump() << "\n";
  EXPECT_NE(load_error(lines_path).find("holds 2 documents, one per line"), std::string::npos) << load_error(lines_path);
  // mongoexport --pretty: the documents over several lines each, one after another
  const std::string pretty_path = rcll_test::scratch("report-pretty.json").string();
  std::ofstream(pretty_path) << doc.dump(2) << "\n" << doc.dump(2) << "\n" << doc.dump(2) << "\n";
  EXPECT_NE(load_error(pretty_path).find("holds 3 documents, one after another"), std::string::npos) << load_error(pretty_path);
  EXPECT_NE(load_error(pretty_path).find("layout split"), std::string::npos) << load_error(pretty_path);
  // a second document that is broken is a syntax error, not a count of documents
  const std::string broken_path = rcll_test::scratch("report-broken2.json").string();
  std::ofstream(broken_path) << doc.dump(2) << "\n{\"machines\": [1,}\n";
  EXPECT_NE(load_error(broken_path).find("JSON syntax"), std::string::npos) << load_error(broken_path);
  const std::string two_path = rcll_test::scratch("report-array2.json").string();
  std::ofstream(two_path) << nlohmann::json::array({doc, doc}).dump();
  EXPECT_NE(load_error(two_path).find("array of 2 elements"), std::string::npos) << load_error(two_path);
  for (const nlohmann::json& bad : {nlohmann::json{{"$numberLong", "9x"}}, nlohmann::json{{"$numberLong", "99999999999"}},
                                    nlohmann::json(90.5), nlohmann::json{{"$numberDecimal", "90"}}}) {
    nlohmann::json b = doc;
    b["machines"][2]["rotation"] = bad;
    const std::string bad_path = rcll_test::scratch("report-bad.json").string();
    std::ofstream(bad_path) << b.dump();
    const std::string err = load_error(bad_path);
    EXPECT_NE(err.find("report-bad.json"), std::string::npos) << err;
    EXPECT_NE(err.find("machines[2].rotation"), std::string::npos) << bad.dump() << ": " << err;
  }
}

// Tests that layout errors name the file, line, machine and rule.
TEST(GameSetup, LayoutErrors) {
  auto check = [](const std::string& text) {
    std::string p = rcll_test::scratch("domain-layout.yaml").string();
    std::ofstream(p) << text;
    try {
      load_layout_yaml(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(check("machines:\n  C-BS: {zone: C_Z44, rotation: 90}\n  C-DS: {zone: C_Z44, rotation: 0}\n")
                .find(":3: key 'machines.C-DS': zone C_Z44 is already used by C-BS"),
            std::string::npos);
  EXPECT_NE(check("machines:\n  C-BS: {zone: C_Z61, rotation: 90}\n").find("insertion area"), std::string::npos);
  EXPECT_NE(check("machines:\n  C-BS: {zone: C_Z44, rotation: 30}\n").find("rotation 30"), std::string::npos);
  EXPECT_NE(check("machines:\n  C-BS: {zone: C_Z44}\n").find("machines.C-BS.rotation': required key"),
            std::string::npos);
  EXPECT_NE(check("machines:\n  C-BS: {zone: C_Z44, rotation: 90, colour: red}\n").find("unknown key"),
            std::string::npos);
}

// Tests that scenario errors name the line and key path and the defaults are the rules'.
TEST(Scenario, StrictKeysAndDefaults) {
  Scenario s = load_scenario_string(kOk, "s.yaml", RCLL_SOURCE_DIR "/scenarios");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_DOUBLE_EQ(s.production_s, 1020);
  EXPECT_DOUBLE_EQ(s.setup_s, 300);
  EXPECT_EQ(s.cyan.robots, 3);
  EXPECT_EQ(s.setup.layout.machines.size(), 14u);
  EXPECT_NE(expect_error(kOk + "speed: 3\n").find("s.yaml:3:1: key 'speed': unknown key"), std::string::npos);
  EXPECT_NE(expect_error(kOk + "game: {production_s: -5}\n").find("game.production_s"), std::string::npos);
  EXPECT_NE(expect_error(kOk + "bus: {tick_ms: 5}\n").find("expected 10..1000"), std::string::npos);
  EXPECT_NE(expect_error("teams: {cyan: {name: A, robots: 4}}\nfield: {generate: true}\n").find("teams.cyan.robots"),
            std::string::npos);
  const std::string missing = expect_error("teams: {cyan: {name: A}}\nfield: {layout: nope.yaml}\n");
  EXPECT_NE(missing.find("'nope.yaml' not found"), std::string::npos);
  EXPECT_NE(missing.find("looked up beside the scenario"), std::string::npos) << missing;  // says where it looked
  // a name the system cannot look up (over NAME_MAX) is not found either, not a filesystem_error
  // (found by scripts/fuzz scenario)
  const std::string too_long = expect_error("teams: {cyan: {name: A}}\nfield: {layout: " + std::string(300, 'x') + ".json}\n");
  EXPECT_NE(too_long.find("2:17: key 'field.layout'"), std::string::npos) << too_long;
  EXPECT_NE(too_long.find("not found"), std::string::npos) << too_long;
  EXPECT_NE(expect_error(kOk + "restarts: [{node: sim, kill_at_s: 3}]\n").find("agent node"), std::string::npos);
  // a regress suite where a scenario is expected is named as such
  EXPECT_NE(expect_error("name: ci\nseeds: 1-6\nscenarios:\n  - file: ../default.yaml\nmetrics:\n  score_cyan: {tolerance: 10}\n")
                .find("s.yaml:4:3: key 'scenarios': this is a regress suite"),
            std::string::npos);
  // one agent's outages come one after the other (the bus restarts a node once per outage)
  const std::string overlap = expect_error(kOk + "restarts:\n  - {node: agent-cyan-1, kill_at_s: 100, restart_after_s: 60}\n"
                                                 "  - {node: agent-cyan-1, kill_at_s: 120, restart_after_s: 10}\n");
  EXPECT_NE(overlap.find("s.yaml:5:37: key 'restarts[1].kill_at_s': agent-cyan-1 is down from 100 s (restarts[0]) until 160 s"),
            std::string::npos)
      << overlap;
  const std::string stays = expect_error(kOk + "restarts:\n  - {node: agent-cyan-1, kill_at_s: 100}\n"
                                               "  - {node: agent-cyan-1, kill_at_s: 300, restart_after_s: 10}\n");
  EXPECT_NE(stays.find("down from 100 s (restarts[0]) for the rest of the game"), std::string::npos) << stays;
  EXPECT_NE(expect_error(kOk + "restarts:\n  - {node: agent-cyan-1, kill_at_s: 100, restart_after_s: 60}\n"
                                 "  - {node: agent-cyan-1, kill_at_s: 160.5}\n")
                .find("at least 1 s after the agent is back"),
            std::string::npos);
  Scenario seq = load_scenario_string(kOk + "restarts:\n  - {node: agent-cyan-1, kill_at_s: 100, restart_after_s: 60}\n"
                                            "  - {node: agent-cyan-1, kill_at_s: 161}\n  - {node: agent-cyan-1, kill_at_s: 40, restart_after_s: 5}\n"
                                            "  - {node: agent-cyan-2, kill_at_s: 120}\n",
                                      "s.yaml", RCLL_SOURCE_DIR "/scenarios");
  EXPECT_EQ(seq.restarts.size(), 4u);
}

// Tests that the resolved scenario loads again to the same game.
TEST(Scenario, ResolvedRoundTrip) {
  Scenario s = load_scenario_string(kOk + "seed: 9\nrestarts: [{node: agent-cyan-2, kill_at_s: 3, restart_after_s: 4}]\n",
                                    "s.yaml", RCLL_SOURCE_DIR "/scenarios");
  Scenario r = load_scenario_string(s.resolved_yaml(), "r.yaml", "");
  EXPECT_EQ(r.seed, 9u);
  EXPECT_EQ(r.restarts.size(), 1u);
  ASSERT_EQ(r.setup.layout.machines.size(), 14u);
  for (std::size_t i = 0; i < 14; ++i) {
    EXPECT_EQ(r.setup.layout.machines[i].name, s.setup.layout.machines[i].name);
    EXPECT_EQ(r.setup.layout.machines[i].zone, s.setup.layout.machines[i].zone);
    EXPECT_EQ(r.setup.layout.machines[i].rotation, s.setup.layout.machines[i].rotation);
  }
}

// Tests that named streams are reproducible, independent, and uniform_int stays in range.
TEST(Random, NamedStreams) {
  Rng a(7, "sim/grasp/cyan/2"), b(7, "sim/grasp/cyan/2"), c(7, "sim/grasp/cyan/3"), d(8, "sim/grasp/cyan/2");
  uint64_t x = a.next();
  EXPECT_EQ(x, b.next());
  EXPECT_NE(x, c.next());
  EXPECT_NE(x, d.next());
  std::set<int64_t> seen;
  for (int i = 0; i < 2000; ++i) {
    int64_t v = a.uniform_int(650, 655);
    EXPECT_GE(v, 650);
    EXPECT_LE(v, 655);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 6u);
  EXPECT_EQ(hash_mix(1, 2, 3), hash_mix(1, 2, 3));
  EXPECT_NE(hash_mix(1, 2, 3), hash_mix(1, 3, 2));
}
