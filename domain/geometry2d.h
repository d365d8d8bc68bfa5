#pragma once
// 2-D pose maths with Eigen, shared by sim, agent and render: a pose's position and heading as
// vectors, a point of a pose's frame in field coordinates and back, distances, bearings, angle
// normalisation. A pose's frame: x ahead (along ori), y to the left; the field frame: field.h.
//
// Bit-exact on purpose: the golden game logs depend on the last bit of the sim's and the agents'
// poses (built with -ffp-contract=off). Each helper evaluates in the order the hand-written code
// did, which Eigen keeps for fixed-size 2-vectors (one multiply or add per element):
//  - to_field sums (x + c lx) - s ly per element, not Isometry2d's (c lx - s ly) + x;
//  - length and distance are std::hypot, not Eigen's norm() (sqrt(x^2 + y^2) can differ in the
//    last bit);
//  - normalize_angle is atan2(sin a, cos a), not Rotation2D::smallestAngle() (fmod: other bits).
#include <Eigen/Geometry>
#include <cmath>

#include "domain/field.h"

namespace rcll::domain::geom {

/// The position of pose p, m.
inline Eigen::Vector2d xy(const Pose2& p) { return Eigen::Vector2d(p.x, p.y); }
/// The centre of zone z, m.
inline Eigen::Vector2d centre(const Zone& z) { return Eigen::Vector2d(z.cx(), z.cy()); }
/// The pose at point q facing ori (rad).
inline Pose2 pose(const Eigen::Vector2d& q, double ori) { return Pose2{q.x(), q.y(), ori}; }

/// The unit vector of heading ori (rad): (cos ori, sin ori).
inline Eigen::Vector2d heading(double ori) { return Eigen::Vector2d(std::cos(ori), std::sin(ori)); }
/// The rotation by ori (rad): its columns are the frame's x (ahead) and y (left) axes.
inline Eigen::Matrix2d rotation(double ori) { return Eigen::Rotation2Dd(ori).toRotationMatrix(); }

/// Angle a (rad) in [-pi, pi].
inline double normalize_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }
/// Length of v (std::hypot: no overflow, the golden logs' bits).
inline double length(const Eigen::Vector2d& v) { return std::hypot(v.x(), v.y()); }
/// Distance between points a and b, m.
inline double distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return length(a - b); }
/// Distance between the positions of poses a and b, m.
inline double distance(const Pose2& a, const Pose2& b) { return distance(xy(a), xy(b)); }
/// Direction (rad, in [-pi, pi]) from point `from` to point `to`; 0 when they coincide.
inline double bearing(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return std::atan2(d.y(), d.x());
}
/// The pose at point q facing point target.
inline Pose2 facing(const Eigen::Vector2d& q, const Eigen::Vector2d& target) { return pose(q, bearing(q, target)); }

/// The point `local` of pose p's frame (x ahead, y left) in field coordinates, m.
inline Eigen::Vector2d to_field(const Pose2& p, const Eigen::Vector2d& local) {
  const Eigen::Matrix2d r = rotation(p.ori);
  return xy(p) + r.col(0) * local.x() + r.col(1) * local.y();
}
/// The point lx ahead of and ly to the left of pose p, in field coordinates, m.
inline Eigen::Vector2d to_field(const Pose2& p, double lx, double ly) { return to_field(p, Eigen::Vector2d(lx, ly)); }
/// The field point q in pose p's frame (the inverse of to_field up to rounding), m.
inline Eigen::Vector2d to_frame(const Pose2& p, const Eigen::Vector2d& q) {
  return rotation(p.ori).transpose() * (q - xy(p));
}
/// The point d metres straight ahead of pose p, in field coordinates, m.
inline Eigen::Vector2d ahead(const Pose2& p, double d) { return xy(p) + d * heading(p.ori); }

}  // namespace rcll::domain::geom
