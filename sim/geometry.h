#pragma once
// The sim's 2-D geometry: the shared pose maths of domain/geometry2d.h as `geom::`, an overload
// for the sim's own Vec2, and the sim's geometric constants.
#include "domain/geometry2d.h"
#include "sim/navigation.h"

namespace rcll::sim::geom {

using namespace domain::geom;
using domain::geom::distance;  // (beside the Vec2 overloads below)
using domain::geom::xy;

/// A path point as an Eigen vector, m.
inline Eigen::Vector2d xy(const Vec2& v) { return Eigen::Vector2d(v.x, v.y); }
/// Distance between path points a and b, m.
inline double distance(const Vec2& a, const Vec2& b) { return distance(xy(a), xy(b)); }

/// Where a piece lands that falls out of a robot's gripper: this far ahead of the robot centre
/// (the 0.23 m radius plus the gripper, a rough measure of a Robotino with its gripper open).
constexpr double kDropAheadM = 0.35;

}  // namespace rcll::sim::geom
