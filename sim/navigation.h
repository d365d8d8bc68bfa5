#pragma once
// Grid A* over the field: machines and walls inflated by the robot radius plus a clearance,
// optionally other robots as discs. Paths are shortened by line of sight. Deterministic:
// integer costs, ties broken by cell index.
#include <cstdint>
#include <optional>
#include <vector>

#include "domain/field.h"

namespace rcll::sim {

struct Vec2 {
  double x = 0, y = 0;
};

/// An oriented rectangle (a machine footprint).
struct Obb {
  double cx = 0, cy = 0, ori = 0;  // centre, m; rotation, rad
  double hx = 0, hy = 0;           // half extents along the local axes, m
  double distance(double x, double y) const;  // 0 inside
};

class GridPlanner {
 public:
  /// inflate: distance a robot centre must keep from obstacles (radius + clearance), m.
  GridPlanner(const std::vector<Obb>& machines, double cell, double inflate);

  int width() const { return w_; }
  int height() const { return h_; }
  double cell() const { return cell_; }
  /// True if a robot centre may stand at (x, y) (static obstacles only).
  bool free(double x, double y) const;

  /// A path of waypoints from `from` to `to` (the last point is `to` itself), avoiding the
  /// static obstacles and discs of radius `disc_r` around `discs`. Empty optional: no path.
  std::optional<std::vector<Vec2>> plan(Vec2 from, Vec2 to, const std::vector<Vec2>& discs = {},
                                        double disc_r = 0) const;
  /// The free cell centre nearest to p (breadth-first over the grid), avoiding the discs.
  std::optional<Vec2> nearest_free(Vec2 p, const std::vector<Vec2>& discs = {}, double disc_r = 0) const;

 private:
  int w_ = 0, h_ = 0;
  double cell_ = 0.1;
  std::vector<uint8_t> blocked_;  // static occupancy, w_*h_
  int index(int cx, int cy) const { return cy * w_ + cx; }
  bool cell_of(double x, double y, int& cx, int& cy) const;
  Vec2 centre(int cx, int cy) const;
  bool line_free(Vec2 a, Vec2 b, const std::vector<uint8_t>& occ) const;
  /// The static grid, or a scratch copy with the discs added.
  const std::vector<uint8_t>& occupancy(const std::vector<Vec2>& discs, double disc_r) const;
  int nearest_free_cell(const std::vector<uint8_t>& occ, int sx, int sy) const;
  /// Weighted A* from cell start to cell goal over occ; true: found, parent_ holds the way back.
  bool search(const std::vector<uint8_t>& occ, int start, int goal) const;
  /// The grid path `cells` (from `from` to `to`) shortened by line of sight.
  std::vector<Vec2> shortcut(Vec2 from, Vec2 to, const std::vector<Vec2>& cells, const std::vector<uint8_t>& occ) const;

  // search scratch, reused between calls (single-threaded; values valid where stamp == gen)
  mutable std::vector<uint8_t> occ_;
  mutable std::vector<int> g_, parent_;
  mutable std::vector<uint32_t> seen_, closed_;
  mutable uint32_t gen_ = 0;
  mutable std::vector<std::pair<int64_t, int>> heap_;
  mutable std::vector<int> queue_;
};

}  // namespace rcll::sim
