// The shared 2-D pose maths (domain/geometry2d.h): frames and their round trips, machine side
// poses at the rotations layouts use, angle normalisation at the seams, and the evaluation order
// that the golden game logs depend on.
#include <gtest/gtest.h>

#include <cmath>

#include "domain/field.h"
#include "domain/geometry2d.h"

namespace rcll::domain {
namespace {

// Angles equal up to a turn.
void expect_angle(double got, double want, const char* what) {
  EXPECT_NEAR(geom::normalize_angle(got - want), 0.0, 1e-12) << what << ": got " << got << ", want " << want;
}

const Pose2 kPoses[] = {{0, 0, 0}, {3.5, 4.5, M_PI / 2}, {-2.25, 7.0, -2.5}, {6.1, 0.3, 7.0}, {-6.5, 1.5, M_PI}};

// Tests that a point of a pose's frame goes to the field and back, for headings all round.
TEST(Geometry2d, FieldFrameRoundTrip) {
  for (const Pose2& p : kPoses)
    for (const Eigen::Vector2d& local :
         {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.5, -0.25), Eigen::Vector2d(-1.2, 3.0)}) {
      const Eigen::Vector2d back = geom::to_frame(p, geom::to_field(p, local));
      EXPECT_NEAR(back.x(), local.x(), 1e-12) << p.ori;
      EXPECT_NEAR(back.y(), local.y(), 1e-12) << p.ori;
      const Eigen::Vector2d q(1.0, -2.0);
      EXPECT_NEAR((geom::to_field(p, geom::to_frame(p, q)) - q).cwiseAbs().maxCoeff(), 0.0, 1e-12) << p.ori;
    }
}

// Tests the frame's axes: x ahead along the heading, y to the left of it.
TEST(Geometry2d, FrameAxes) {
  const Pose2 north{1.0, 2.0, M_PI / 2};  // facing +y: ahead is +y, left is -x
  const Eigen::Vector2d a = geom::to_field(north, 1.0, 0.0), l = geom::to_field(north, 0.0, 1.0);
  EXPECT_NEAR(a.x(), 1.0, 1e-12);
  EXPECT_NEAR(a.y(), 3.0, 1e-12);
  EXPECT_NEAR(l.x(), 0.0, 1e-12);
  EXPECT_NEAR(l.y(), 2.0, 1e-12);
  const Eigen::Vector2d f = geom::to_frame(north, Eigen::Vector2d(1.0, 5.0));  // 3 m straight ahead
  EXPECT_NEAR(f.x(), 3.0, 1e-12);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  const Eigen::Vector2d h = geom::ahead(Pose2{0, 0, M_PI / 4}, std::sqrt(2.0));
  EXPECT_NEAR(h.x(), 1.0, 1e-12);
  EXPECT_NEAR(h.y(), 1.0, 1e-12);
}

// Tests that to_field, ahead, distance and side poses give the bits of the hand-written sums the
// golden game logs were made with ((x + c lx) - s ly, x + d cos, std::hypot).
TEST(Geometry2d, EvaluationOrderOfTheGoldenLogs) {
  for (const Pose2& p : kPoses) {
    const double c = std::cos(p.ori), s = std::sin(p.ori), lx = 0.31, ly = 0.1 + 0.07 * 3;
    const Eigen::Vector2d q = geom::to_field(p, lx, ly);
    EXPECT_EQ(q.x(), (p.x + c * lx) - s * ly) << p.ori;
    EXPECT_EQ(q.y(), (p.y + s * lx) + c * ly) << p.ori;
    const Eigen::Vector2d a = geom::ahead(p, 0.35);
    EXPECT_EQ(a.x(), p.x + 0.35 * c);
    EXPECT_EQ(a.y(), p.y + 0.35 * s);
    const Pose2 o{0.1, 0.7, 0};
    EXPECT_EQ(geom::distance(p, o), std::hypot(p.x - o.x, p.y - o.y));
    EXPECT_EQ(geom::bearing(geom::xy(o), geom::xy(p)), std::atan2(p.y - o.y, p.x - o.x));
  }
  const Zone z = *zone_from_name("M_Z37");
  const Pose2 sp = machine_side_pose(z, 135, Side::Output, 0.45);
  const double out = 135 * M_PI / 180.0 + M_PI, d = kMachineDepth / 2 + 0.45;
  EXPECT_EQ(sp.x, z.cx() + d * std::cos(out));
  EXPECT_EQ(sp.y, z.cy() + d * std::sin(out));
  EXPECT_EQ(sp.ori, std::atan2(std::sin(out + M_PI), std::cos(out + M_PI)));
}

// Tests the side poses of a machine in C_Z44 (centre 3.5, 3.5) at 0, 90, 180 and 45 degrees
// against hand-computed values: 0.175 m (half the depth) + 0.45 m in front of the face, facing it.
TEST(Geometry2d, MachineSidePoses) {
  const Zone z = *zone_from_name("C_Z44");
  const double d = 0.175 + 0.45, k = d / std::sqrt(2.0);
  struct Case {
    int rot;
    Side side;
    double x, y, ori;
  };
  const Case cases[] = {
      {0, Side::Input, 3.5 + d, 3.5, M_PI},        {0, Side::Output, 3.5 - d, 3.5, 0},
      {90, Side::Input, 3.5, 3.5 + d, -M_PI / 2},  {90, Side::Output, 3.5, 3.5 - d, M_PI / 2},
      {180, Side::Input, 3.5 - d, 3.5, 0},         {180, Side::Output, 3.5 + d, 3.5, M_PI},
      {45, Side::Input, 3.5 + k, 3.5 + k, -3 * M_PI / 4}, {45, Side::Output, 3.5 - k, 3.5 - k, M_PI / 4},
  };
  for (const Case& c : cases) {
    const Pose2 p = machine_side_pose(z, c.rot, c.side);
    const std::string what = std::to_string(c.rot) + " " + to_string(c.side);
    EXPECT_NEAR(p.x, c.x, 1e-12) << what;
    EXPECT_NEAR(p.y, c.y, 1e-12) << what;
    expect_angle(p.ori, c.ori, what.c_str());
    EXPECT_LE(std::fabs(p.ori), M_PI) << what;
    expect_angle(geom::bearing(geom::xy(p), geom::centre(z)), p.ori, what.c_str());  // faces the machine
    EXPECT_NEAR(geom::distance(p, machine_pose(z, c.rot)), d, 1e-12) << what;
  }
}

// Tests angle normalisation: into [-pi, pi], +-pi kept as they are, whole turns removed.
TEST(Geometry2d, NormalizeAngle) {
  EXPECT_EQ(geom::normalize_angle(M_PI), M_PI);
  EXPECT_EQ(geom::normalize_angle(-M_PI), -M_PI);
  EXPECT_EQ(geom::normalize_angle(0.0), 0.0);
  EXPECT_NEAR(geom::normalize_angle(2 * M_PI + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(geom::normalize_angle(-3 * M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(geom::normalize_angle(-7 * M_PI / 4), M_PI / 4, 1e-12);
  EXPECT_NEAR(std::fabs(geom::normalize_angle(3 * M_PI)), M_PI, 1e-12);
  for (double a = -20.0; a <= 20.0; a += 0.37) {
    const double n = geom::normalize_angle(a);
    EXPECT_LE(std::fabs(n), M_PI) << a;
    EXPECT_NEAR(std::remainder(a - n, 2 * M_PI), 0.0, 1e-12) << a;
  }
}

// Tests distance, bearing and facing between points.
TEST(Geometry2d, DistanceBearingFacing) {
  EXPECT_EQ(geom::distance(Eigen::Vector2d(1, 1), Eigen::Vector2d(4, 5)), 5.0);
  EXPECT_EQ(geom::distance(Pose2{-3, 0, 1}, Pose2{0, 4, -1}), 5.0);  // the headings do not count
  EXPECT_EQ(geom::length(Eigen::Vector2d(-6, 8)), 10.0);
  EXPECT_NEAR(geom::bearing(Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 3)), M_PI / 2, 1e-15);
  EXPECT_NEAR(geom::bearing(Eigen::Vector2d(1, 1), Eigen::Vector2d(-2, 1)), M_PI, 1e-15);
  EXPECT_NEAR(geom::bearing(Eigen::Vector2d(0, 0), Eigen::Vector2d(-1, -1)), -3 * M_PI / 4, 1e-15);
  const Pose2 f = geom::facing(geom::centre(*zone_from_name("C_Z11")), Eigen::Vector2d(0.5, 2.5));
  EXPECT_DOUBLE_EQ(f.x, 0.5);
  EXPECT_DOUBLE_EQ(f.y, 0.5);
  EXPECT_NEAR(f.ori, M_PI / 2, 1e-15);
  const Eigen::Vector2d m = geom::centre(*zone_from_name("M_Z23"));
  EXPECT_DOUBLE_EQ(m.x(), -1.5);
  EXPECT_DOUBLE_EQ(m.y(), 2.5);
  const Pose2 p = geom::pose(m, 0.25);
  EXPECT_EQ(p.x, -1.5);
  EXPECT_EQ(p.ori, 0.25);
}

}  // namespace
}  // namespace rcll::domain
