// Tests of the agent's field geometry (Geometry in agent/world_model.h): side poses and the
// waiting points in front of each machine side, facing it.
#include <gtest/gtest.h>

#include <cmath>

#include "agent/world_model.h"
#include "domain/geometry2d.h"

namespace rcll::agent {
namespace {

namespace geom = domain::geom;

domain::MachinePlacement at(const std::string& name, const char* zone, int rotation) {
  return domain::MachinePlacement{name, *domain::zone_from_name(zone), rotation, 0};
}

// Tests the waiting points of a lone C-BS in C_Z44 (input facing +x, side pose (4.125, 3.5))
// against hand-computed values: C_Z54 lies in front of the input and is blocked, so robots 1..3
// wait at C_Z53, C_Z55 (1.068 m, the tie broken by zone order) and C_Z43 (1.179 m), facing the side.
TEST(Geometry, WaitingPointsOfALoneMachine) {
  Geometry g;
  g.update({at("C-BS", "C_Z44", 0)}, domain::Team::Cyan);
  const auto sp = g.side_pose("C-BS", "INPUT");
  ASSERT_TRUE(sp);
  EXPECT_NEAR(sp->x, 4.125, 1e-12);
  EXPECT_NEAR(sp->y, 3.5, 1e-12);
  const double want[3][2] = {{4.5, 2.5}, {4.5, 4.5}, {3.5, 2.5}};
  for (int k = 1; k <= 3; ++k) {
    const auto w = g.side_waitpoint("C-BS", "INPUT", k);
    ASSERT_TRUE(w) << k;
    EXPECT_EQ(w->name, "WAIT-C-BS-INPUT") << k;
    EXPECT_DOUBLE_EQ(w->pose.x, want[k - 1][0]) << k;
    EXPECT_DOUBLE_EQ(w->pose.y, want[k - 1][1]) << k;
    EXPECT_NEAR(w->pose.ori, std::atan2(3.5 - want[k - 1][1], 4.125 - want[k - 1][0]), 1e-12) << k;
  }
  EXPECT_NEAR(geom::distance(g.side_waitpoint("C-BS", "INPUT", 2)->pose, *sp), std::hypot(0.375, 1.0), 1e-12);
}

// Tests on a few machines at several rotations that side poses are the domain's, every waiting
// point is a free zone's centre facing its side, robot k's is no nearer than robot k-1's, and the
// DS has no output waiting point.
TEST(Geometry, WaitingPointsFaceTheirSides) {
  const std::vector<domain::MachinePlacement> ms = {at("C-CS1", "C_Z34", 90), at("C-RS1", "C_Z67", 225),
                                                    at("C-DS", "C_Z18", 180), at("M-BS", "M_Z45", 45)};
  Geometry g;
  g.update(ms, domain::Team::Cyan);
  for (const auto& m : ms)
    for (const char* side : {"INPUT", "OUTPUT"}) {
      const auto sp = g.side_pose(m.name, side);
      const auto w1 = g.side_waitpoint(m.name, side, 1);
      if (m.name == "C-DS" && std::string(side) == "OUTPUT") {
        EXPECT_FALSE(w1);
        continue;
      }
      ASSERT_TRUE(sp && w1) << m.name << " " << side;
      const domain::Side s = std::string(side) == "INPUT" ? domain::Side::Input : domain::Side::Output;
      const auto want = domain::machine_side_pose(m.zone, m.rotation, s);
      EXPECT_EQ(sp->x, want.x);
      EXPECT_EQ(sp->y, want.y);
      EXPECT_EQ(sp->ori, want.ori);
      double last = 0;
      for (int k = 1; k <= 3; ++k) {
        const auto w = g.side_waitpoint(m.name, side, k);
        ASSERT_TRUE(w);
        const auto z = domain::zone_at(w->pose.x, w->pose.y);
        ASSERT_TRUE(z);
        EXPECT_DOUBLE_EQ(w->pose.x, z->cx()) << w->name << " " << k;
        EXPECT_DOUBLE_EQ(w->pose.y, z->cy()) << w->name << " " << k;
        for (const auto& o : ms) EXPECT_FALSE(*z == o.zone) << w->name << " waits in " << o.name << "'s zone";
        EXPECT_NEAR(geom::normalize_angle(geom::bearing(geom::xy(w->pose), geom::xy(*sp)) - w->pose.ori), 0.0, 1e-12)
            << w->name << " " << k << " does not face its side";
        const double d = geom::distance(w->pose, *sp);
        EXPECT_GE(d, last) << w->name << " " << k;
        last = d;
      }
    }
  ASSERT_EQ(g.wait_zones().size(), 3u);
  for (const auto& p : g.wait_zones()) EXPECT_GT(p.pose.x, 0) << p.name << " is not in the cyan half";
}

}  // namespace
}  // namespace rcll::agent
