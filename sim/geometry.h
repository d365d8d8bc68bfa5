#pragma once
// 2-D pose maths of the sim with Eigen: points in a pose's frame, the point ahead of a robot.
// The sums keep the order in which the golden game logs were made: (x + c lx) - s ly.
#include <Eigen/Geometry>

#include "domain/field.h"

namespace rcll::sim::geom {

inline Eigen::Vector2d xy(const domain::Pose2& p) { return Eigen::Vector2d(p.x, p.y); }

/// The point (lx ahead, ly to the left) of pose p, in field coordinates, m.
inline Eigen::Vector2d to_field(const domain::Pose2& p, double lx, double ly) {
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(p.ori).toRotationMatrix();
  return xy(p) + r.col(0) * lx + r.col(1) * ly;
}

/// The point d metres straight ahead of pose p.
inline Eigen::Vector2d ahead(const domain::Pose2& p, double d) {
  return xy(p) + d * Eigen::Vector2d(std::cos(p.ori), std::sin(p.ori));
}

/// Where a piece lands that falls out of a robot's gripper: this far ahead of the robot centre
/// (the 0.23 m radius plus the gripper, a rough measure of a Robotino with its gripper open).
constexpr double kDropAheadM = 0.35;

}  // namespace rcll::sim::geom
