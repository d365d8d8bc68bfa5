#include "sim/navigation.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <queue>

#include "sim/geometry.h"

namespace rcll::sim {

double Obb::distance(double x, double y) const {
  const Eigen::Vector2d local = geom::to_frame(domain::Pose2{cx, cy, ori}, Eigen::Vector2d(x, y));
  return (local.cwiseAbs() - Eigen::Vector2d(hx, hy)).cwiseMax(0.0).norm();
}

GridPlanner::GridPlanner(const std::vector<Obb>& machines, double cell, double inflate) : cell_(cell) {
  w_ = static_cast<int>(std::lround(2 * domain::kFieldHalfWidth / cell));
  h_ = static_cast<int>(std::lround(domain::kFieldHeight / cell));
  blocked_.assign(static_cast<std::size_t>(w_ * h_), 0);
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) {
      Vec2 c = centre(x, y);
      double wall = std::min(std::min(c.x + domain::kFieldHalfWidth, domain::kFieldHalfWidth - c.x),
                             std::min(c.y, domain::kFieldHeight - c.y));
      bool b = wall < inflate;
      for (const auto& m : machines)
        if (!b && m.distance(c.x, c.y) < inflate) b = true;
      blocked_[static_cast<std::size_t>(index(x, y))] = b ? 1 : 0;
    }
}

bool GridPlanner::cell_of(double x, double y, int& cx, int& cy) const {
  cx = static_cast<int>(std::floor((x + domain::kFieldHalfWidth) / cell_));
  cy = static_cast<int>(std::floor(y / cell_));
  return cx >= 0 && cy >= 0 && cx < w_ && cy < h_;
}

Vec2 GridPlanner::centre(int cx, int cy) const {
  return Vec2{-domain::kFieldHalfWidth + (cx + 0.5) * cell_, (cy + 0.5) * cell_};
}

bool GridPlanner::free(double x, double y) const {
  int cx, cy;
  if (!cell_of(x, y, cx, cy)) return false;
  return blocked_[static_cast<std::size_t>(index(cx, cy))] == 0;
}

const std::vector<uint8_t>& GridPlanner::occupancy(const std::vector<Vec2>& discs, double disc_r) const {
  if (disc_r <= 0 || discs.empty()) return blocked_;
  occ_ = blocked_;
  int r = static_cast<int>(std::ceil(disc_r / cell_)) + 1;
  for (const auto& d : discs) {
    int dx0, dy0;
    cell_of(d.x, d.y, dx0, dy0);
    for (int y = std::max(0, dy0 - r); y <= std::min(h_ - 1, dy0 + r); ++y)
      for (int x = std::max(0, dx0 - r); x <= std::min(w_ - 1, dx0 + r); ++x) {
        Vec2 c = centre(x, y);
        if (geom::distance(c, d) < disc_r) occ_[static_cast<std::size_t>(index(x, y))] = 1;
      }
  }
  return occ_;
}

bool GridPlanner::line_free(Vec2 a, Vec2 b, const std::vector<uint8_t>& occ) const {
  double len = geom::distance(b, a);
  int n = std::max(1, static_cast<int>(std::ceil(len / (cell_ * 0.5))));
  for (int i = 0; i <= n; ++i) {
    double t = static_cast<double>(i) / n;
    int cx, cy;
    if (!cell_of(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), cx, cy)) return false;
    if (occ[static_cast<std::size_t>(index(cx, cy))]) return false;
  }
  return true;
}

int GridPlanner::nearest_free_cell(const std::vector<uint8_t>& occ, int sx, int sy) const {
  sx = std::clamp(sx, 0, w_ - 1);
  sy = std::clamp(sy, 0, h_ - 1);
  if (!occ[static_cast<std::size_t>(index(sx, sy))]) return index(sx, sy);
  const std::size_t n = static_cast<std::size_t>(w_ * h_);
  if (seen_.size() != n) seen_.assign(n, 0);
  ++gen_;
  queue_.clear();
  queue_.push_back(index(sx, sy));
  seen_[static_cast<std::size_t>(index(sx, sy))] = gen_;
  static const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    int i = queue_[head];
    if (!occ[static_cast<std::size_t>(i)]) return i;
    int x = i % w_, y = i / w_;
    for (int k = 0; k < 4; ++k) {
      int nx = x + dx[k], ny = y + dy[k];
      if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_) continue;
      int j = index(nx, ny);
      if (seen_[static_cast<std::size_t>(j)] == gen_) continue;
      seen_[static_cast<std::size_t>(j)] = gen_;
      queue_.push_back(j);
    }
  }
  return -1;
}

std::optional<Vec2> GridPlanner::nearest_free(Vec2 p, const std::vector<Vec2>& discs, double disc_r) const {
  const auto& occ = occupancy(discs, disc_r);
  int cx, cy;
  cell_of(p.x, p.y, cx, cy);
  int i = nearest_free_cell(occ, cx, cy);
  if (i < 0) return std::nullopt;
  return centre(i % w_, i / w_);
}

std::optional<std::vector<Vec2>> GridPlanner::plan(Vec2 from, Vec2 to, const std::vector<Vec2>& discs,
                                                   double disc_r) const {
  const auto& occ = occupancy(discs, disc_r);
  int gx, gy, sx, sy;
  if (!cell_of(to.x, to.y, gx, gy) || occ[static_cast<std::size_t>(index(gx, gy))]) return std::nullopt;
  cell_of(from.x, from.y, sx, sy);
  int start = nearest_free_cell(occ, sx, sy);
  if (start < 0) return std::nullopt;
  int goal = index(gx, gy);
  if (!search(occ, start, goal)) return std::nullopt;

  std::vector<Vec2> cells;
  for (int i = goal; i >= 0; i = parent_[static_cast<std::size_t>(i)]) cells.push_back(centre(i % w_, i / w_));
  std::reverse(cells.begin(), cells.end());
  cells.back() = to;
  return shortcut(from, to, cells, occ);
}

bool GridPlanner::search(const std::vector<uint8_t>& occ, int start, int goal) const {
  const int gx = goal % w_, gy = goal / w_;
  const std::size_t n = static_cast<std::size_t>(w_ * h_);
  if (g_.size() != n) {
    g_.assign(n, 0);
    parent_.assign(n, -1);
    closed_.assign(n, 0);
  }
  if (seen_.size() != n) seen_.assign(n, 0);
  ++gen_;  // g_/parent_ valid where seen_ == gen_; closed where closed_ == gen_
  heap_.clear();
  auto hfun = [&](int x, int y) {
    int dx = std::abs(x - gx), dy = std::abs(y - gy);
    return dx > dy ? 10 * dx + 4 * dy : 10 * dy + 4 * dx;
  };
  // weighted A* (1.3) with ties to the node nearer the goal: few expansions; the line-of-sight
  // pass (shortcut) straightens what the weight costs
  auto key = [](int gv, int hv) { return static_cast<int64_t>(10 * gv + 13 * hv) * 4096 + hv; };
  auto cmp = std::greater<std::pair<int64_t, int>>();
  seen_[static_cast<std::size_t>(start)] = gen_;
  g_[static_cast<std::size_t>(start)] = 0;
  parent_[static_cast<std::size_t>(start)] = -1;
  heap_.push_back({key(0, hfun(start % w_, start / w_)), start});
  static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    int i = heap_.back().second;
    heap_.pop_back();
    if (closed_[static_cast<std::size_t>(i)] == gen_) continue;
    closed_[static_cast<std::size_t>(i)] = gen_;
    if (i == goal) return true;
    int x = i % w_, y = i / w_;
    int gi = g_[static_cast<std::size_t>(i)];
    for (int k = 0; k < 8; ++k) {
      int nx = x + dx[k], ny = y + dy[k];
      if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_) continue;
      int j = index(nx, ny);
      std::size_t ju = static_cast<std::size_t>(j);
      if (occ[ju] || closed_[ju] == gen_) continue;
      if (k >= 4 && (occ[static_cast<std::size_t>(index(nx, y))] || occ[static_cast<std::size_t>(index(x, ny))]))
        continue;
      int ng = gi + (k < 4 ? 10 : 14);
      if (seen_[ju] != gen_ || ng < g_[ju]) {
        seen_[ju] = gen_;
        g_[ju] = ng;
        parent_[ju] = i;
        heap_.push_back({key(ng, hfun(nx, ny)), j});
        std::push_heap(heap_.begin(), heap_.end(), cmp);
      }
    }
  }
  return false;
}

std::vector<Vec2> GridPlanner::shortcut(Vec2 from, Vec2 to, const std::vector<Vec2>& cells,
                                        const std::vector<uint8_t>& occ) const {
  // keep a point only where the straight line breaks
  std::vector<Vec2> out;
  bool from_free = line_free(from, from, occ);
  Vec2 anchor = from;
  std::size_t k = 0;
  if (!from_free) {  // first leave the blocked region to the nearest free cell
    anchor = cells[0];
    out.push_back(anchor);
    k = 1;
  }
  while (k < cells.size()) {
    std::size_t j = k;
    while (j + 1 < cells.size() && line_free(anchor, cells[j + 1], occ)) ++j;
    anchor = cells[j];
    out.push_back(anchor);
    k = j + 1;
  }
  if (out.empty()) out.push_back(to);
  return out;
}

}  // namespace rcll::sim
