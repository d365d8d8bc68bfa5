#include <gtest/gtest.h>

#include "domain/random.h"
#include "test_util.h"

namespace rcll::refbox {
using namespace testing;

// Tests that a whole game of seeded random (mostly bad) team and sensor messages never crashes and keeps every invariant.
TEST(Robustness, RandomInputsNeverCrash) {
  Config c = fixed_config();
  c.down_times = true;
  c.exploration_s = 20;
  c.production_s = 300;
  Loop g(c);
  domain::Rng rng(42, "test/fuzz");
  const auto& names = domain::all_machine_names();
  auto pick_name = [&]() -> std::string {
    int k = static_cast<int>(rng.uniform_int(0, static_cast<int64_t>(names.size()) + 1));
    if (k == static_cast<int>(names.size())) return "";
    if (k > static_cast<int>(names.size())) return "C-??";
    return names[static_cast<std::size_t>(k)];
  };
  int attentions = 0;
  bool stopped = false;
  for (int i = 0; i < 4000 && !stopped; ++i) {
    Team ch = rng.chance(0.5) ? Team::Cyan : Team::Magenta;
    if (rng.chance(0.3)) {
      rcll::prepare_machine_t p{};
      p.machine = pick_name();
      p.team = static_cast<int8_t>(rng.uniform_int(-1, 2));
      p.bs_side = static_cast<int8_t>(rng.uniform_int(-1, 3));
      p.bs_color = static_cast<int8_t>(rng.uniform_int(-1, 5));
      p.ds_order_id = static_cast<int32_t>(rng.uniform_int(-2, 12));
      p.ss_operation = static_cast<int8_t>(rng.uniform_int(0, 3));
      p.rs_ring_color = static_cast<int8_t>(rng.uniform_int(-1, 6));
      p.cs_operation = static_cast<int8_t>(rng.uniform_int(0, 3));
      g.next.prepares.push_back({ch, p});
    }
    if (rng.chance(0.02)) {
      rcll::reset_machine_t r{};
      r.machine = pick_name();
      r.team = static_cast<int8_t>(rng.uniform_int(0, 1));
      g.next.resets.push_back({ch, r});
    }
    if (rng.chance(0.05)) {
      rcll::machine_report_t r{};
      r.team = static_cast<int8_t>(ch);
      r.machine = {pick_name(), pick_name()};
      r.zone = {static_cast<int32_t>(rng.uniform_int(-5, 1100))};  // shorter than machine: must not crash
      r.rotation = {static_cast<int32_t>(rng.uniform_int(-1, 400)), 0, 0};
      r.nentries = 2;
      g.next.reports.push_back({ch, r});
    }
    if (rng.chance(0.1)) {
      rcll::beacon_t b{};
      b.team = static_cast<int8_t>(rng.uniform_int(0, 1));
      b.number = static_cast<int32_t>(rng.uniform_int(0, 4));
      g.next.beacons.push_back({ch, b});
    }
    if (rng.chance(0.05)) {
      std::string n = pick_name();
      if (!n.empty() && n != "C-??") {
        if (rng.chance(0.5)) g.mps.put_input(n, static_cast<int>(rng.uniform_int(0, 5000)));
        if (rng.chance(0.3)) g.mps.take_output(n);
        if (rng.chance(0.3)) g.mps.add_base(n);
      }
    }
    if (rng.chance(0.01)) g.next.garbled.emplace_back(0, "junk");
    auto& o = g.tick();
    attentions += static_cast<int>(o.all<rcll::attention_t>("ATTENTION").size());
    stopped = o.stop;
    for (const auto& [n, m] : g.game.state().machines) {
      ASSERT_GE(m.slide_seen - m.slide_used, -0) << n;
      if (m.state != MState::Broken) {
        ASSERT_LE(g.game.unused_slide_of(n), c.machine.rs_slide_max) << n;
      }
    }
    ASSERT_GE(g.game.points(Team::Cyan), 0);
    ASSERT_GE(g.game.points(Team::Magenta), 0);
  }
  EXPECT_TRUE(stopped);
  EXPECT_GT(attentions, 100);
}

// Tests that scheduled controller breaks put the machine into BROKEN at their production second.
TEST(Robustness, ScheduledBreak) {
  Config c = fixed_config();
  c.breaks = {{"C-RS1", 12}};
  Loop g(c);
  g.wait(11.9);
  EXPECT_EQ(g.machine("C-RS1").state, MState::Idle);
  g.wait(0.3);
  EXPECT_EQ(g.machine("C-RS1").state, MState::Broken);
}

// Tests that an attention message goes out at 90 % of the setup phase.
TEST(Robustness, SetupWarning) {
  Config c = fixed_config();
  c.setup_s = 100;
  Driver d(c);
  d.run_until(89.95);
  bool early = false;
  for (const auto& a : d.attentions()) early |= a.find("Setup ends") != std::string::npos;
  EXPECT_FALSE(early);
  d.run_until(90.2);
  bool warned = false;
  for (const auto& a : d.attentions()) warned |= a.find("Setup ends in 10 s") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace rcll::refbox
