#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "refbox/orders.h"
#include "test_util.h"

namespace rcll::refbox {
using domain::Order;
using domain::RingColor;

namespace {

/// Everything the 2019 generator guarantees; returns the broken invariants ("" list = fine).
std::vector<std::string> invariants(const std::vector<Order>& os, const std::map<RingColor, int>& cost) {
  std::vector<std::string> bad;
  auto fail = [&](int id, const std::string& what) { bad.push_back("order " + std::to_string(id) + ": " + what); };
  const auto& table = order_table_2019();
  if (os.size() != table.size()) bad.push_back("expected 9 orders");
  std::multiset<int> costs;
  for (const auto& [c, v] : cost) costs.insert(v);
  if (costs != std::multiset<int>{0, 0, 1, 2}) bad.push_back("ring costs are not 2/1/0/0");
  auto cost_of = [&](RingColor r) { auto it = cost.find(r); return it == cost.end() ? -1 : it->second; };
  std::set<RingColor> first_rings;
  int competitive_c0 = 0;
  for (std::size_t i = 0; i < os.size() && i < table.size(); ++i) {
    const Order& o = os[i];
    const OrderTemplate& t = table[i];
    auto v = [](int x) { return x < 0 ? 1020 : x; };
    if (o.id != t.id) fail(o.id, "id out of order");
    if (o.complexity != t.complexity) fail(o.id, "complexity");
    if (o.quantity != t.quantity) fail(o.id, "quantity");
    int dur = o.delivery_end - o.delivery_begin;
    if (dur < v(t.duration_lo) || dur > v(t.duration_hi)) fail(o.id, "window length " + std::to_string(dur));
    bool shifted = !t.overtime && o.delivery_end == 1020 && o.delivery_begin == std::max(0, 1020 - dur);
    if (!shifted && (o.delivery_begin < v(t.start_lo) || o.delivery_begin > v(t.start_hi)))
      fail(o.id, "window start " + std::to_string(o.delivery_begin));
    if (!t.overtime && o.delivery_end > 1020) fail(o.id, "window ends after production");
    if (o.activate_at > 0) {
      int lead = o.delivery_begin - o.activate_at;
      if (lead < v(t.lead_lo) || lead > v(t.lead_hi)) fail(o.id, "lead " + std::to_string(lead));
    } else if (o.delivery_begin - v(t.lead_hi) > 0) {
      fail(o.id, "activation clamped to 0 although the lead cannot reach 0");
    }
    if (o.gate < 1 || o.gate > 3) fail(o.id, "gate");
    if (o.base < domain::BaseColor::Red || o.base > domain::BaseColor::Silver) fail(o.id, "base");
    if (o.cap < domain::CapColor::Black || o.cap > domain::CapColor::Grey) fail(o.id, "cap");
    if (static_cast<int>(o.rings.size()) != o.complexity) fail(o.id, "ring count");
    std::set<RingColor> own(o.rings.begin(), o.rings.end());
    if (own.size() != o.rings.size()) fail(o.id, "repeated ring colour");
    if (!o.rings.empty()) {
      if (!first_rings.insert(o.rings[0]).second) fail(o.id, "first ring not unique");
      int c = cost_of(o.rings[0]);
      bool want_costly = o.id == 2 || o.complexity == 3;
      if (want_costly != (c > 0)) fail(o.id, "first ring cost " + std::to_string(c));
    }
    if (o.competitive != (o.id == 9 || o.id == 5 || o.id == 7)) {
      if (o.competitive || o.id == 9) fail(o.id, "competitive flag");
    }
    if (o.competitive && o.id != 9) ++competitive_c0;
    if (o.allow_overtime != t.overtime) fail(o.id, "allow-overtime");
  }
  if (competitive_c0 != 1) bad.push_back("expected exactly one competitive C0 besides order 9");
  return bad;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

std::vector<domain::GameSetup> real_games() {
  std::vector<domain::GameSetup> r;
  if (!std::filesystem::exists(RCLL_GAMES_DIR)) return r;
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(RCLL_GAMES_DIR))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) r.push_back(domain::load_refbox_report(f));
  return r;
}

}  // namespace

// Tests that generated orders satisfy every invariant of the 2019 table for many seeds.
TEST(Orders, GeneratedInvariants) {
  for (uint64_t s = 1; s <= 500; ++s) {
    GameOrders g = game_orders(s, {});
    auto bad = invariants(g.orders, g.rings.cost);
    ASSERT_TRUE(bad.empty()) << "seed " << s << "\n" << join(bad);
  }
}

// Tests that the 20 real refbox games satisfy the same invariants.
TEST(Orders, RealGamesSatisfyInvariants) {
  auto games = real_games();
  ASSERT_FALSE(games.empty()) << "no refbox games at " << RCLL_GAMES_DIR;
  for (const auto& g : games) {
    auto bad = invariants(g.orders, g.ring_cost);
    EXPECT_TRUE(bad.empty()) << g.layout.source << "\n" << join(bad);
  }
}

// Tests that rings are assigned RS1 = (r1, r2), RS2 = (r3, r4) with one costly and one free colour per RS.
TEST(Orders, RingAssignment) {
  std::map<RingColor, int> costly_count;
  for (uint64_t s = 1; s <= 200; ++s) {
    domain::Rng rng(s, "refbox/rings");
    RingSetup r = make_rings(rng);
    ASSERT_EQ(r.rs_rings.size(), 4u);
    for (const char* rs : {"C-RS1", "C-RS2"}) {
      const auto& c = r.rs_rings.at(rs);
      ASSERT_EQ(c.size(), 2u);
      EXPECT_GT(r.cost.at(c[0]), 0);
      EXPECT_EQ(r.cost.at(c[1]), 0);
      EXPECT_EQ(r.rs_rings.at(std::string("M") + (rs + 1)), c);
    }
    for (const auto& [c, v] : r.cost)
      if (v > 0) ++costly_count[c];
  }
  for (auto c : {RingColor::Blue, RingColor::Green, RingColor::Orange, RingColor::Yellow}) EXPECT_GT(costly_count[c], 50);
}

// Tests that generated order statistics match the 20 real games (window start, length and lead per order; competitive choice).
TEST(Orders, StatisticsMatchRealGames) {
  auto games = real_games();
  ASSERT_FALSE(games.empty()) << "no refbox games at " << RCLL_GAMES_DIR;
  const int n = 2000;
  for (std::size_t k = 0; k < 9; ++k) {
    for (int what = 0; what < 3; ++what) {
      auto value = [&](const Order& o) {
        return what == 0 ? o.delivery_begin : what == 1 ? o.delivery_end - o.delivery_begin : o.delivery_begin - o.activate_at;
      };
      double gs = 0, gss = 0;
      for (int s = 1; s <= n; ++s) {
        GameOrders g = game_orders(static_cast<uint64_t>(s), {});
        double v = value(g.orders[k]);
        gs += v;
        gss += v * v;
      }
      double gm = gs / n, sd = std::sqrt(std::max(0.0, gss / n - gm * gm));
      double rs = 0;
      for (const auto& g : games) rs += value(g.orders[k]);
      double rm = rs / static_cast<double>(games.size());
      double tol = 4.5 * sd / std::sqrt(static_cast<double>(games.size())) + 1e-9;
      EXPECT_NEAR(rm, gm, tol) << "order " << k + 1 << " statistic " << what;
    }
  }
  int real5 = 0, gen5 = 0;
  for (const auto& g : games) real5 += g.orders[4].competitive;
  for (int s = 1; s <= n; ++s) gen5 += game_orders(static_cast<uint64_t>(s), {}).orders[4].competitive;
  EXPECT_NEAR(gen5 / static_cast<double>(n), 0.5, 0.05);
  EXPECT_GE(real5, 3);
  EXPECT_LE(real5, 17);
}

// Tests that a refbox report's orders, RS colours and ring costs replace the generated ones.
TEST(Orders, ReportSetupUsed) {
  auto games = real_games();
  ASSERT_FALSE(games.empty()) << "no refbox games at " << RCLL_GAMES_DIR;
  const auto& g = games[0];
  GameOrders o = game_orders(99, g);
  ASSERT_EQ(o.orders.size(), g.orders.size());
  for (std::size_t i = 0; i < o.orders.size(); ++i) {
    EXPECT_EQ(o.orders[i].delivery_begin, g.orders[i].delivery_begin);
    EXPECT_EQ(o.orders[i].rings, g.orders[i].rings);
  }
  EXPECT_EQ(o.rings.cost, g.ring_cost);
  EXPECT_EQ(o.rings.rs_rings.at("C-RS1"), g.rs_rings.at("C-RS1"));
  // and the game uses them
  Config c = testing::base_config();
  c.setup = g;
  c.layout = g.layout;
  Game game(c);
  EXPECT_EQ(game.state().orders[2].delivery_end, g.orders[2].delivery_end);
  EXPECT_EQ(game.state().machines.at("C-RS1").rings, g.rs_rings.at("C-RS1"));
}

// Tests that orders activate at their activate-at production second, with an attention message, and ORDER_INFO lists only active ones.
TEST(Orders, Activation) {
  testing::Driver d(testing::fixed_config());
  d.run_until(399.95);
  EXPECT_FALSE(d.game.state().order_active.at(6));
  d.step();
  d.step();
  EXPECT_TRUE(d.game.state().order_active.at(6));
  bool listed = false;
  for (int i = 0; i < 10; ++i)
    for (const auto& oi : d.step().all<rcll::order_info_t>("ORDER_INFO"))
      for (const auto& o : oi.orders) listed |= o.id == 6;
  EXPECT_TRUE(listed);
  bool att = false;
  for (const auto& a : d.attentions()) att |= a.find("order 6") != std::string::npos;
  EXPECT_TRUE(att);
}

// Tests that the order generation is deterministic in the seed.
TEST(Orders, Deterministic) {
  auto a = game_orders(3, {}).orders, b = game_orders(3, {}).orders, c = game_orders(4, {}).orders;
  bool same = true, differ = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same &= a[i].delivery_begin == b[i].delivery_begin && a[i].rings == b[i].rings && a[i].gate == b[i].gate;
    differ |= a[i].delivery_begin != c[i].delivery_begin;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differ);
}

}  // namespace rcll::refbox
