#include <gtest/gtest.h>

#include "test_util.h"

namespace rcll::refbox {
using namespace testing;
using C = rcll::mps_command_t;
using P = rcll::prepare_machine_t;
using domain::RingColor;

namespace {
std::string pre(Team t) { return t == Team::Cyan ? "C-" : "M-"; }

int make_base(Loop& g, Team t, int color) {
  std::string bs = pre(t) + "BS";
  g.prepare(prep_bs(bs, P::SIDE_OUTPUT, color), t);
  EXPECT_TRUE(g.until(bs, MState::ReadyAtOutput, 3));
  int id = g.mps.m(bs).s.wp_output;
  g.mps.take_output(bs);
  EXPECT_TRUE(g.until(bs, MState::Idle, 7));
  return id;
}
void feed(Loop& g, const std::string& rs, int n) {
  for (int i = 0; i < n; ++i) g.mps.add_base(rs);
  g.ticks(2);
}
void ring(Loop& g, Team t, const std::string& rs, RingColor c, int id) {
  g.prepare(prep_rs(pre(t) + rs, c), t);
  g.tick();
  g.mps.put_input(pre(t) + rs, id);
  EXPECT_TRUE(g.until(pre(t) + rs, MState::ReadyAtOutput, 3));
  g.mps.take_output(pre(t) + rs);
  EXPECT_TRUE(g.until(pre(t) + rs, MState::Idle, 7));
}
void cap(Loop& g, Team t, int op, int id) {
  std::string cs = pre(t) + "CS1";
  g.prepare(prep_cs(cs, op), t);
  g.tick();
  g.mps.put_input(cs, id);
  EXPECT_TRUE(g.until(cs, MState::ReadyAtOutput, 3));
  g.mps.take_output(cs);
  EXPECT_TRUE(g.until(cs, MState::Idle, 7));
}
void deliver(Loop& g, Team t, int order, int id) {
  std::string ds = pre(t) + "DS";
  g.prepare(prep_ds(ds, order), t);
  g.tick();
  g.mps.put_input(ds, id);
  EXPECT_TRUE(g.until(ds, MState::WaitIdle, 3));
  EXPECT_TRUE(g.until(ds, MState::Idle, 7));
  g.tick();
}
int sum(const std::vector<nlohmann::json>& v) {
  int s = 0;
  for (const auto& j : v) s += j["points"].get<int>();
  return s;
}
struct Scoring : ::testing::Test {
  Loop g{fixed_config()};
  void SetUp() override { g.ticks(2); }
};
}  // namespace

// Tests that each row of the late-delivery table holds: 20 in time, trunc(20 - 1.5 floor(d)) for 0 < d < 10, 5 from 10 s.
TEST(ScoringTableTest, LateDeliveryRows) {
  ScoringTable t;
  EXPECT_EQ(t.delivery_points(-100), 20);
  EXPECT_EQ(t.delivery_points(0), 20);
  const int want[10] = {20, 18, 17, 15, 14, 12, 11, 9, 8, 6};
  for (int s = 0; s < 10; ++s) {
    EXPECT_EQ(t.delivery_points(s + 0.01), want[s]) << s;
    EXPECT_EQ(t.delivery_points(s + 0.99), want[s]) << s;
  }
  EXPECT_EQ(t.delivery_points(10), 5);
  EXPECT_EQ(t.delivery_points(500), 5);
}

// Tests that a C0 production scores cap retrieved +2, delivery in time +20, cap mounted +10 at delivery.
TEST_F(Scoring, C0InTime) {
  cap(g, Team::Cyan, P::CS_RETRIEVE_CAP, 4001);
  int id = make_base(g, Team::Cyan, 1);
  cap(g, Team::Cyan, P::CS_MOUNT_CAP, id);
  deliver(g, Team::Cyan, 1, id);
  EXPECT_EQ(sum(g.points("cap-retrieved")), 2);
  auto d = g.points("delivery");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0]["points"], 20);
  EXPECT_EQ(d[0]["order"], 1);
  EXPECT_EQ(d[0]["complexity"], "C0");
  EXPECT_EQ(d[0]["late_seconds"], 0.0);
  EXPECT_EQ(d[0]["competitive_rank"], 0);
  EXPECT_EQ(sum(g.points("cap-mounted")), 10);
  EXPECT_EQ(g.game.points(Team::Cyan), 32);
  EXPECT_EQ(g.game.state().delivered.at({0, 1}), 1);
}

// Tests that a C1 with a CC2 ring scores additional bases +2 each, ring mounted +20, last ring of C1 +10.
TEST_F(Scoring, C1RingPoints) {
  feed(g, "C-RS1", 2);
  int id = make_base(g, Team::Cyan, 2);
  ring(g, Team::Cyan, "RS1", RingColor::Blue, id);
  auto r = g.points("ring-mounted");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0]["points"], 20);
  EXPECT_EQ(r[0]["ring_cost"], 2);
  auto l = g.points("last-ring");
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0]["points"], 10);
  EXPECT_EQ(l[0]["complexity"], "C1");
  EXPECT_EQ(sum(g.points("additional-base")), 4);
}

// Tests that a C2 scores rings CC0 +5 and CC1 +10 and the last ring of C2 +30.
TEST_F(Scoring, C2RingPoints) {
  feed(g, "C-RS2", 1);
  int id = make_base(g, Team::Cyan, 1);
  ring(g, Team::Cyan, "RS1", RingColor::Green, id);
  ring(g, Team::Cyan, "RS2", RingColor::Orange, id);
  auto r = g.points("ring-mounted");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0]["points"], 5);
  EXPECT_EQ(r[1]["points"], 10);
  auto l = g.points("last-ring");
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0]["points"], 30);
}

// Tests that a C3 scores rings 10 + 20 + 5, the last ring of C3 +80, then a full delivery with the cap.
TEST_F(Scoring, C3FullProduct) {
  feed(g, "C-RS2", 1);
  int id = make_base(g, Team::Cyan, 2);
  ring(g, Team::Cyan, "RS2", RingColor::Orange, id);
  feed(g, "C-RS1", 2);
  ring(g, Team::Cyan, "RS1", RingColor::Blue, id);
  ring(g, Team::Cyan, "RS1", RingColor::Green, id);
  EXPECT_EQ(sum(g.points("ring-mounted")), 35);
  EXPECT_EQ(sum(g.points("last-ring")), 80);
  cap(g, Team::Cyan, P::CS_RETRIEVE_CAP, 4001);
  cap(g, Team::Cyan, P::CS_MOUNT_CAP, id);
  deliver(g, Team::Cyan, 5, id);
  EXPECT_EQ(sum(g.points("delivery")), 20);
  EXPECT_EQ(sum(g.points("cap-mounted")), 10);
  EXPECT_EQ(sum(g.points("ring-mounted")), 35);  // not paid twice at delivery
}

// Tests that ring steps are scored at most q times per team and order.
TEST_F(Scoring, StepsAtMostQuantity) {
  feed(g, "C-RS1", 2);
  int a = make_base(g, Team::Cyan, 2);
  ring(g, Team::Cyan, "RS1", RingColor::Blue, a);
  feed(g, "C-RS1", 2);
  int b = make_base(g, Team::Cyan, 2);
  ring(g, Team::Cyan, "RS1", RingColor::Blue, b);
  EXPECT_EQ(g.points("ring-mounted").size(), 1u);
}

// Tests that a ring on a piece matching no active order earns nothing.
TEST_F(Scoring, RingWithoutOrder) {
  int id = make_base(g, Team::Cyan, 3);  // SILVER: only order 3 (C0)
  ring(g, Team::Cyan, "RS1", RingColor::Green, id);
  EXPECT_TRUE(g.points("ring-mounted").empty());
}

// Tests that a delivery beyond the requested quantity earns +1 and is counted.
TEST_F(Scoring, BeyondQuantity) {
  deliver(g, Team::Cyan, 1, 1001);
  deliver(g, Team::Cyan, 1, 1002);
  auto b = g.points("beyond-quantity");
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0]["points"], 1);
  EXPECT_EQ(g.game.state().delivered.at({0, 1}), 2);
}

// Tests that a delivery before the window start earns 0 and is not counted toward q.
TEST_F(Scoring, BeforeWindow) {
  deliver(g, Team::Cyan, 3, 3001);  // window [100, 200]
  auto d = g.points("delivery");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0]["points"], 0);
  EXPECT_EQ(g.game.state().delivered.count({0, 3}) ? g.game.state().delivered.at({0, 3}) : 0, 0);
}

// Tests that in a competitive order the first team gets +10 and the second loses min(points, 10).
TEST_F(Scoring, Competitive) {
  g.run_until(120);
  deliver(g, Team::Cyan, 3, 3001);
  deliver(g, Team::Magenta, 3, 3002);
  auto d = g.points("delivery");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0]["team"], "CYAN");
  EXPECT_EQ(d[0]["points"], 30);
  EXPECT_EQ(d[0]["competitive_rank"], 1);
  EXPECT_EQ(d[1]["team"], "MAGENTA");
  EXPECT_EQ(d[1]["points"], 10);
  EXPECT_EQ(d[1]["competitive_rank"], 2);
}

// Tests that a delivery 0 < d < 10 s late scores from the table (late_seconds reported) and one >= 10 s late +5.
TEST_F(Scoring, LateDeliveries) {
  g.run_until(604);  // order 6 window [500, 600]
  deliver(g, Team::Cyan, 6, 1001);
  auto d = g.points("delivery");
  ASSERT_EQ(d.size(), 1u);
  double late = d[0]["late_seconds"];
  EXPECT_GT(late, 4);
  EXPECT_LT(late, 5);
  EXPECT_EQ(d[0]["points"], 14);
  g.run_until(620);
  deliver(g, Team::Magenta, 6, 1002);
  d = g.points("delivery");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[1]["points"], 5);
}

// Tests that the cap step after the window end earns 0.
TEST_F(Scoring, CapAfterWindow) {
  g.run_until(590);
  cap(g, Team::Cyan, P::CS_RETRIEVE_CAP, 4001);
  int id = make_base(g, Team::Cyan, 1);
  g.run_until(602);
  cap(g, Team::Cyan, P::CS_MOUNT_CAP, id);
  deliver(g, Team::Cyan, 6, id);
  auto c = g.points("cap-mounted");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0]["points"], 0);
}

// Tests that a delivery of an order that is not active yet is dropped.
TEST_F(Scoring, InactiveOrderDropped) {
  deliver(g, Team::Cyan, 6, 1001);  // activates at 400
  auto d = g.points("delivery");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0]["points"], 0);
  EXPECT_TRUE(d[0]["dropped"].get<bool>());
}

// Tests that without auto-confirm deliveries stay unconfirmed and unscored.
TEST(ScoringConfirm, NoAutoConfirm) {
  Config c = fixed_config();
  c.auto_confirm = false;
  Loop g(c);
  g.ticks(2);
  deliver(g, Team::Cyan, 1, 1001);
  EXPECT_TRUE(g.points("delivery").empty());
  ASSERT_EQ(g.game.state().deliveries.size(), 1u);
  EXPECT_FALSE(g.game.state().deliveries[0].confirmed);
}

// Tests that fail-safe turns tracking off after a BS step without a piece and pays step points at delivery (t = 0.1).
TEST(ScoringFailSafe, TrackingOffPaysAtDelivery) {
  Loop g(fixed_config());
  g.ticks(2);
  g.prepare(prep_bs("C-BS", P::SIDE_OUTPUT, 2), Team::Cyan);
  ASSERT_TRUE(g.until("C-BS", MState::ReadyAtOutput, 3));
  g.game.mutable_state().machines["C-BS"].step_untracked = true;  // as if no barcode was read
  g.mps.take_output("C-BS");
  ASSERT_TRUE(g.until("C-BS", MState::WaitIdle, 1));
  EXPECT_FALSE(g.game.state().tracking);
  deliver(g, Team::Cyan, 2, 2005);
  EXPECT_EQ(sum(g.points("ring-mounted")), 20);
  EXPECT_EQ(sum(g.points("last-ring")), 10);
  EXPECT_EQ(sum(g.points("cap-mounted")), 10);
  EXPECT_EQ(sum(g.points("delivery")), 20);
}

// Tests that a tracked piece that does not match the delivered order is corrected to the order and rescored.
TEST_F(Scoring, WrongPieceCorrected) {
  int id = make_base(g, Team::Cyan, 3);  // SILVER piece delivered for order 1 (RED)
  deliver(g, Team::Cyan, 1, id);
  EXPECT_EQ(sum(g.points("delivery")), 20);
  EXPECT_EQ(sum(g.points("cap-mounted")), 10);
}

// Tests that exploration scores zone +1/-1, rotation +1/-1 only after a correct zone, first report only, other team ignored, floor 0.
TEST(Exploration, Reports) {
  Config c = fixed_config();
  c.exploration_s = 100;
  Loop g(c);
  g.ticks(2);
  ASSERT_EQ(g.game.state().phase, domain::Phase::Exploration);
  const Machine& bs = g.machine("C-BS");
  const Machine& ds = g.machine("C-DS");
  rcll::machine_report_t r{};
  r.team = 0;
  auto add = [&](const std::string& n, int zone, int rot) {
    r.machine.push_back(n);
    r.zone.push_back(zone);
    r.rotation.push_back(rot);
    r.nentries = static_cast<int32_t>(r.machine.size());
  };
  add("C-SS", 0, 90);                               // rotation before any zone: dropped
  add("C-BS", bs.zone, bs.rotation);                // +1 +1
  add("C-DS", ds.zone, (ds.rotation + 45) % 360);   // +1 -1
  add("C-RS1", 1011, 0);                            // wrong zone -1, rotation ignored
  add("M-BS", 1044, 90);                            // other team's: ignored
  add("C-NOPE", 11, 0);                             // unknown: attention
  g.next.reports.push_back({Team::Cyan, r});
  g.tick();
  EXPECT_EQ(sum(g.points("exploration-zone")), 1);
  EXPECT_EQ(sum(g.points("exploration-rotation")), 0);
  EXPECT_EQ(g.points("exploration-zone").size(), 3u);
  EXPECT_EQ(g.points("exploration-rotation").size(), 2u);
  g.next.reports.push_back({Team::Cyan, r});  // repeated: only the first counts
  g.tick();
  EXPECT_EQ(g.points("exploration-zone").size(), 3u);
  EXPECT_EQ(g.game.points(Team::Cyan), 1);
  rcll::machine_report_t w{};
  w.team = 1;
  w.machine = {"M-BS", "M-DS"};
  w.zone = {11, 12};
  w.rotation = {-1, -1};
  w.nentries = 2;
  g.next.reports.push_back({Team::Magenta, w});
  g.tick();
  EXPECT_EQ(sum(g.points("exploration-zone")), -1);
  EXPECT_EQ(g.game.points(Team::Magenta), 0);  // phase floor 0
}

// Tests MachineReportInfo: every second in EXPLORATION each team hears which of its machines a
// report is on record for (right or wrong), never the other team's.
TEST(Exploration, ReportInfoListsReportedMachines) {
  Config c = fixed_config();
  c.exploration_s = 100;
  Loop g(c);
  g.ticks(2);
  ASSERT_EQ(g.game.state().phase, domain::Phase::Exploration);
  rcll::machine_report_t r{};
  r.team = 0;
  r.machine = {"C-BS", "C-RS1", "M-BS"};
  r.zone = {g.machine("C-BS").zone, 1011, 1044};
  r.rotation = {g.machine("C-BS").rotation, 0, 90};
  r.nentries = 3;
  g.next.reports.push_back({Team::Cyan, r});
  std::vector<rcll::machine_report_info_t> cyan;
  for (int i = 0; i < 15; ++i) {
    auto v = g.tick().all<rcll::machine_report_info_t>("CYAN/MACHINE_REPORT_INFO");
    cyan.insert(cyan.end(), v.begin(), v.end());
  }
  ASSERT_GE(cyan.size(), 1u);
  EXPECT_LE(cyan.size(), 2u);  // 1 s period, 0.1 s ticks
  EXPECT_EQ(cyan.back().reported_machines, (std::vector<std::string>{"C-BS", "C-RS1"}));
  EXPECT_EQ(cyan.back().nreported, 2);
}

// Tests that the first maintenance costs 0, the second -5, and the third disqualifies the robot.
TEST(Robots, Maintenance) {
  Config c = fixed_config();
  c.maintenance = {{Team::Cyan, 1, 10, 20}, {Team::Cyan, 1, 40, 20}, {Team::Cyan, 1, 70, 20}};
  Loop g(c);
  rcll::beacon_t b{};
  b.team = 0;
  b.number = 1;
  b.peer_name = "R-1";
  for (int i = 0; i < 1000; ++i) {
    if (i % 10 == 0) g.next.beacons.push_back({Team::Cyan, b});
    g.tick();
  }
  auto m = g.points("maintenance");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0]["points"], 0);
  EXPECT_EQ(m[1]["points"], -5);
  EXPECT_EQ(g.game.state().robots.at({0, 1}).state, rcll::robot_t::DISQUALIFIED);
}

// Tests that a scheduled maintenance of a robot the field crew already took out is skipped with
// an attention message: no second cycle (no -5 points), and the schedule's end does not end the
// field crew's maintenance.
TEST(Robots, ScheduledMaintenanceOfARobotAlreadyOut) {
  Config c = fixed_config();
  c.maintenance = {{Team::Cyan, 1, 20, 10}};
  Loop g(c);
  rcll::beacon_t b{};
  b.team = 0;
  b.number = 1;
  b.peer_name = "R-1";
  auto crew = [&](bool out) {
    rcll::robot_maintenance_t m{};
    m.team = 0;
    m.robot = 1;
    m.maintenance = out ? 1 : 0;
    g.next.maintenance.push_back(m);
  };
  bool skipped = false;
  int state_at_35 = -1;
  for (int i = 0; i < 700; ++i) {
    if (i % 10 == 0) g.next.beacons.push_back({Team::Cyan, b});
    if (i == 100) crew(true);   // 10 s
    if (i == 600) crew(false);  // 60 s
    for (const auto& a : g.tick().all<rcll::attention_t>("ATTENTION"))
      skipped |= a.message.find("scheduled maintenance skipped, already in maintenance") != std::string::npos;
    if (i == 350) state_at_35 = g.game.state().robots.at({0, 1}).state;
  }
  EXPECT_TRUE(skipped);
  auto m = g.points("maintenance");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0]["points"], 0);
  EXPECT_EQ(state_at_35, rcll::robot_t::MAINTENANCE) << "the schedule's end (30 s) is not the crew's";
  EXPECT_EQ(g.game.state().robots.at({0, 1}).state, rcll::robot_t::ACTIVE);
}

// Tests that at game end each order is reported (section "orders") and the phase totals (section "phase_totals").
TEST(Report, OrdersAndTotalsAtEnd) {
  Config c = fixed_config();
  c.production_s = 20;
  c.overtime_s = 0;
  Loop g(c);
  int orders = 0, totals = 0;
  bool stop = false;
  for (int i = 0; i < 400 && !stop; ++i) {
    auto& o = g.tick();
    stop = o.stop;
    for (const auto& e : o.all<rcll::report_event_t>("REPORT")) {
      if (e.section == "orders") {
        ++orders;
        auto j = nlohmann::json::parse(e.json);
        EXPECT_TRUE(j.contains("deliveries"));
        EXPECT_TRUE(j.contains("delivery_end"));
      }
      if (e.section == "phase_totals") ++totals;
    }
  }
  EXPECT_TRUE(stop);
  EXPECT_EQ(orders, 6);
  EXPECT_EQ(totals, 2);
}

}  // namespace rcll::refbox
