#include "domain/layout_rules.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace rcll::domain {
namespace {

std::string dump(const std::vector<LayoutViolation>& v) {
  std::string s;
  for (const auto& x : v) s += x.machine + " [" + x.rule + "] " + x.message + "\n";
  return s;
}
bool has_rule(const std::vector<LayoutViolation>& v, const std::string& rule) {
  for (const auto& x : v)
    if (x.rule == rule) return true;
  return false;
}
std::vector<std::string> game_files() {
  std::vector<std::string> r;
  if (!std::filesystem::exists(RCLL_GAMES_DIR)) return r;
  for (const auto& e : std::filesystem::directory_iterator(RCLL_GAMES_DIR))
    if (e.path().extension() == ".json") r.push_back(e.path().string());
  std::sort(r.begin(), r.end());
  return r;
}
FramePlacement fp(MachineType t, const char* name, int x, int y, int r) { return FramePlacement{t, name, x, y, r}; }

}  // namespace

// Tests that every one of the 20 real 2019 layouts passes the checker.
TEST(LayoutRules, RealLayoutsPass) {
  auto files = game_files();
  ASSERT_FALSE(files.empty()) << "no refbox games at " << RCLL_GAMES_DIR;
  EXPECT_EQ(files.size(), 20u);
  for (const auto& f : files) {
    GameSetup g = load_refbox_report(f);
    auto v = check_layout_rules(g.layout);
    EXPECT_TRUE(v.empty()) << f << "\n" << dump(v);
  }
}

// Tests that generated layouts pass the checker for a few hundred seeds (RCLL_LAYOUT_SEEDS for more).
TEST(LayoutRules, GeneratedLayoutsPass) {
  int n = 300;
  if (const char* e = std::getenv("RCLL_LAYOUT_SEEDS")) n = std::atoi(e);
  for (int s = 1; s <= n; ++s) {
    FieldLayout l = generate_layout(static_cast<uint64_t>(s));
    EXPECT_EQ(l.machines.size(), 14u);
    auto v = check_layout_rules(l);
    ASSERT_TRUE(v.empty()) << "seed " << s << "\n" << dump(v) << layout_to_yaml(l);
    EXPECT_NO_THROW(check_layout_basic(l));
  }
}

namespace {
struct LayoutStats {
  double diagonal = 0, edge = 0, n = 0;
  void add(const FieldLayout& l) {
    for (const auto& m : l.machines) {
      if (m.zone.half != Team::Magenta) continue;
      n += 1;
      diagonal += m.rotation % 90 != 0;
      edge += m.zone.x == 1 || m.zone.x == 7 || m.zone.y == 1 || m.zone.y == 8;
    }
  }
};
}  // namespace

// Tests that generated layouts have the real layouts' statistics (share of diagonal machines and of machines at the walls).
TEST(LayoutRules, StatisticsMatchRealLayouts) {
  auto files = game_files();
  ASSERT_FALSE(files.empty()) << "no refbox games at " << RCLL_GAMES_DIR;
  LayoutStats real, gen;
  for (const auto& f : files) real.add(load_refbox_report(f).layout);
  for (int s = 1; s <= 300; ++s) gen.add(generate_layout(static_cast<uint64_t>(s)));
  auto tol = [&](double p) { return 4 * std::sqrt(p * (1 - p) / real.n) + 0.01; };
  double gd = gen.diagonal / gen.n, ge = gen.edge / gen.n;
  std::printf("diagonal: real %.3f generated %.3f; at a wall: real %.3f generated %.3f\n", real.diagonal / real.n, gd,
              real.edge / real.n, ge);
  EXPECT_NEAR(real.diagonal / real.n, gd, tol(gd));
  EXPECT_NEAR(real.edge / real.n, ge, tol(ge));
}

// Tests that generation is deterministic in the seed and differs between seeds.
TEST(LayoutRules, GenerationDeterministic) {
  EXPECT_EQ(layout_to_yaml(generate_layout(5)), layout_to_yaml(generate_layout(5)));
  EXPECT_NE(layout_to_yaml(generate_layout(5)), layout_to_yaml(generate_layout(6)));
}

// Tests that orthogonal machines block the zones in front of input and output, diagonal ones the corner triples, the DS only its input.
TEST(LayoutRules, BlockedZones) {
  using V = std::vector<std::pair<int, int>>;
  EXPECT_EQ(blocked_zones(MachineType::BS, 4, 4, 90), (V{{4, 5}, {4, 3}}));
  EXPECT_EQ(blocked_zones(MachineType::BS, 4, 4, 0), (V{{3, 4}, {5, 4}}));  // field +x is grid -x
  EXPECT_EQ(blocked_zones(MachineType::DS, 4, 4, 0), (V{{3, 4}}));
  EXPECT_EQ(blocked_zones(MachineType::CS, 4, 4, 45).size(), 6u);
  EXPECT_EQ(blocked_zones(MachineType::DS, 4, 4, 45), (V{{3, 4}, {4, 5}, {3, 5}}));
}

// Tests that the mirror rotation is (180 - theta) mod 360 with the CS/RS wall exception.
TEST(LayoutRules, MirrorRotation) {
  EXPECT_EQ(mirror_rotation(MachineType::BS, 4, 4, 90), 90);
  EXPECT_EQ(mirror_rotation(MachineType::CS, 2, 6, 315), 225);
  EXPECT_EQ(mirror_rotation(MachineType::DS, 5, 8, 0), 180);
  EXPECT_EQ(mirror_rotation(MachineType::RS, 3, 8, 180), 180);  // wall y=8
  EXPECT_EQ(mirror_rotation(MachineType::CS, 3, 1, 0), 0);      // wall y=1
  EXPECT_EQ(mirror_rotation(MachineType::RS, 6, 2, 180), 0);    // y=2, x in 5..7
  EXPECT_EQ(mirror_rotation(MachineType::CS, 7, 5, 270), 90);   // wall x=7
  EXPECT_EQ(mirror_rotation(MachineType::SS, 7, 5, 90), 90);    // SS: no exception
}

// Tests that the edge-angle rules of each machine type are enforced.
TEST(LayoutRules, EdgeAngles) {
  EXPECT_TRUE(check_single(fp(MachineType::BS, "BS", 3, 8, 180)).empty());
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::BS, "BS", 3, 8, 90)), "edge-angle"));
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::BS, "BS", 1, 4, 0)), "edge-angle"));
  EXPECT_TRUE(check_single(fp(MachineType::BS, "BS", 1, 4, 90)).empty());
  EXPECT_TRUE(check_single(fp(MachineType::CS, "CS1", 3, 1, 0)).empty());
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::CS, "CS1", 3, 1, 180)), "edge-angle"));
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::RS, "RS1", 3, 8, 0)), "edge-angle"));
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::RS, "RS1", 7, 4, 90)), "edge-angle"));
  EXPECT_TRUE(check_single(fp(MachineType::RS, "RS1", 7, 4, 270)).empty());
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::SS, "SS", 7, 4, 180)), "edge-angle"));
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::DS, "DS", 1, 4, 0)), "edge-angle"));
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::DS, "DS", 3, 1, 270)), "edge-angle"));
  EXPECT_TRUE(check_single(fp(MachineType::DS, "DS", 3, 8, 270)).empty());  // y=8 unchecked (solver bug)
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::BS, "BS", 6, 2, 90)), "edge-angle"));
  EXPECT_TRUE(check_single(fp(MachineType::BS, "BS", 6, 2, 180)).empty());
}

// Tests that the insertion cells Z51..Z71 are unusable and Z52 holds no machine.
TEST(LayoutRules, InsertionCells) {
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::DS, "DS", 6, 1, 90)), "zone"));
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::DS, "DS", 5, 2, 90)), "insertion"));
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::DS, "DS", 6, 2, 270)), "insertion"));  // blocks Z61
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::BS, "BS", 4, 8, 90)), "blocked-outside"));
}

// Tests that the corner rules hold: Z11 135, Z18 315, Z78 135, Z72 45, Z41 45.
TEST(LayoutRules, Corners) {
  EXPECT_TRUE(has_rule(check_single(fp(MachineType::DS, "DS", 1, 1, 90)), "corner"));
  EXPECT_TRUE(check_single(fp(MachineType::DS, "DS", 1, 1, 135)).empty());
  EXPECT_TRUE(check_single(fp(MachineType::DS, "DS", 4, 1, 45)).empty());
  EXPECT_FALSE(check_single(fp(MachineType::BS, "BS", 1, 1, 135)).empty());  // only the DS fits Z11
  EXPECT_FALSE(check_single(fp(MachineType::DS, "DS", 1, 8, 315)).empty());  // Z18 stays empty
}

namespace {
std::vector<FramePlacement> good_frame() {
  FieldLayout l = generate_layout(11);
  std::vector<FramePlacement> f;
  for (const auto& m : l.machines)
    if (m.zone.half == Team::Magenta) f.push_back({machine_type(m.name), m.name.substr(2), m.zone.x, m.zone.y, m.rotation});
  return f;
}
}  // namespace

// Tests that a machine type placed twice or missing is reported.
TEST(LayoutRules, OnePerType) {
  auto f = good_frame();
  ASSERT_TRUE(check_frame(f).empty()) << dump(check_frame(f));
  f[1].name = f[0].name;
  EXPECT_TRUE(has_rule(check_frame(f), "one-per-type"));
}

// Tests that overlapping zones and blocked zones are reported.
TEST(LayoutRules, Overlap) {
  std::vector<FramePlacement> f = {fp(MachineType::BS, "BS", 3, 4, 90), fp(MachineType::DS, "DS", 3, 6, 270)};
  EXPECT_TRUE(has_rule(check_frame(f), "overlap"));  // both block Z35
}

// Tests that three machines in a row (horizontal, vertical, diagonal) are reported.
TEST(LayoutRules, ThreeInARow) {
  for (auto [dx, dy] : std::vector<std::pair<int, int>>{{1, 0}, {0, 1}, {1, 1}, {1, -1}}) {
    std::vector<FramePlacement> f;
    for (int k = 0; k < 3; ++k) f.push_back(fp(MachineType::DS, "DS", 3 + k * dx, 4 + k * dy, 45));
    EXPECT_TRUE(has_rule(check_frame(f), "three-in-a-row")) << dx << "," << dy;
  }
}

// Tests that the corner pairs Z21/Z12, Z28/Z17, Z68/Z77, Z62/Z73 are never both occupied.
TEST(LayoutRules, CornerPairs) {
  std::vector<FramePlacement> f = {fp(MachineType::DS, "DS", 2, 1, 90), fp(MachineType::SS, "SS", 1, 2, 90)};
  EXPECT_TRUE(has_rule(check_frame(f), "corner-pair"));
}

// Tests that a wrong mirror, a wrong mirror rotation and a wrong swap count are reported.
TEST(LayoutRules, MirrorAndSwap) {
  FieldLayout l = generate_layout(3);
  ASSERT_TRUE(check_layout_rules(l).empty());
  FieldLayout a = l;
  for (auto& m : a.machines)
    if (m.name == "C-BS") m.rotation = (m.rotation + 45) % 360;
  EXPECT_TRUE(has_rule(check_layout_rules(a), "mirror-rotation"));
  FieldLayout b = l;
  for (auto& m : b.machines)
    if (m.name == "C-BS") m.zone.y = m.zone.y == 8 ? 7 : m.zone.y + 1;
  EXPECT_TRUE(has_rule(check_layout_rules(b), "mirror"));
  FieldLayout c = l;  // undo the RS swap
  for (auto& m : c.machines)
    if (m.name.size() == 5 && m.name.substr(2, 2) == "RS") m.zone.half = m.name[0] == 'C' ? Team::Cyan : Team::Magenta;
  EXPECT_TRUE(has_rule(check_layout_rules(c), "swap"));
}

}  // namespace rcll::domain
