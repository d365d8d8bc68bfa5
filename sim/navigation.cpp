#include "sim/navigation.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <queue>

namespace rcll::sim {

double Obb::distance(double x, double y) const {
  double dx = x - cx, dy = y - cy;
  double c = std::cos(ori), s = std::sin(ori);
  double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  double ex = std::max(std::fabs(lx) - hx, 0.0), ey = std::max(std::fabs(ly) - hy, 0.0);
  return std::sqrt(ex * ex + ey * ey);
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

std::vector<uint8_t> GridPlanner::occupancy(const std::vector<Vec2>& discs, double disc_r) const {
  std::vector<uint8_t> occ = blocked_;
  if (disc_r <= 0) return occ;
  int r = static_cast<int>(std::ceil(disc_r / cell_)) + 1;
  for (const auto& d : discs) {
    int dx0, dy0;
    cell_of(d.x, d.y, dx0, dy0);
    for (int y = std::max(0, dy0 - r); y <= std::min(h_ - 1, dy0 + r); ++y)
      for (int x = std::max(0, dx0 - r); x <= std::min(w_ - 1, dx0 + r); ++x) {
        Vec2 c = centre(x, y);
        if (std::hypot(c.x - d.x, c.y - d.y) < disc_r) occ[static_cast<std::size_t>(index(x, y))] = 1;
      }
  }
  return occ;
}

bool GridPlanner::line_free(Vec2 a, Vec2 b, const std::vector<uint8_t>& occ) const {
  double len = std::hypot(b.x - a.x, b.y - a.y);
  int n = std::max(1, static_cast<int>(std::ceil(len / (cell_ * 0.5))));
  for (int i = 0; i <= n; ++i) {
    double t = static_cast<double>(i) / n;
    int cx, cy;
    if (!cell_of(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), cx, cy)) return false;
    if (occ[static_cast<std::size_t>(index(cx, cy))]) return false;
  }
  return true;
}

namespace {
int nearest_free_cell(const std::vector<uint8_t>& occ, int w, int h, int sx, int sy) {
  sx = std::clamp(sx, 0, w - 1);
  sy = std::clamp(sy, 0, h - 1);
  std::vector<uint8_t> seen(occ.size(), 0);
  std::deque<int> q;
  q.push_back(sy * w + sx);
  seen[static_cast<std::size_t>(sy * w + sx)] = 1;
  static const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  while (!q.empty()) {
    int i = q.front();
    q.pop_front();
    if (!occ[static_cast<std::size_t>(i)]) return i;
    int x = i % w, y = i / w;
    for (int k = 0; k < 4; ++k) {
      int nx = x + dx[k], ny = y + dy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      int j = ny * w + nx;
      if (seen[static_cast<std::size_t>(j)]) continue;
      seen[static_cast<std::size_t>(j)] = 1;
      q.push_back(j);
    }
  }
  return -1;
}
}  // namespace

std::optional<Vec2> GridPlanner::nearest_free(Vec2 p, const std::vector<Vec2>& discs, double disc_r) const {
  auto occ = occupancy(discs, disc_r);
  int cx, cy;
  cell_of(p.x, p.y, cx, cy);
  int i = nearest_free_cell(occ, w_, h_, cx, cy);
  if (i < 0) return std::nullopt;
  return centre(i % w_, i / w_);
}

std::optional<std::vector<Vec2>> GridPlanner::plan(Vec2 from, Vec2 to, const std::vector<Vec2>& discs,
                                                   double disc_r) const {
  auto occ = occupancy(discs, disc_r);
  int gx, gy, sx, sy;
  if (!cell_of(to.x, to.y, gx, gy) || occ[static_cast<std::size_t>(index(gx, gy))]) return std::nullopt;
  cell_of(from.x, from.y, sx, sy);
  int start = nearest_free_cell(occ, w_, h_, sx, sy);
  if (start < 0) return std::nullopt;
  int goal = index(gx, gy);

  const int n = w_ * h_;
  std::vector<int> g(static_cast<std::size_t>(n), INT32_MAX), parent(static_cast<std::size_t>(n), -1);
  std::vector<uint8_t> closed(static_cast<std::size_t>(n), 0);
  using Item = std::pair<int, int>;  // (f, cell)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  auto hfun = [&](int i) {
    int dx = std::abs(i % w_ - gx), dy = std::abs(i / w_ - gy);
    return 10 * std::max(dx, dy) + 4 * std::min(dx, dy);
  };
  g[static_cast<std::size_t>(start)] = 0;
  open.push({hfun(start), start});
  static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  bool found = false;
  while (!open.empty()) {
    int i = open.top().second;
    open.pop();
    if (closed[static_cast<std::size_t>(i)]) continue;
    closed[static_cast<std::size_t>(i)] = 1;
    if (i == goal) {
      found = true;
      break;
    }
    int x = i % w_, y = i / w_;
    for (int k = 0; k < 8; ++k) {
      int nx = x + dx[k], ny = y + dy[k];
      if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_) continue;
      int j = index(nx, ny);
      if (occ[static_cast<std::size_t>(j)] || closed[static_cast<std::size_t>(j)]) continue;
      if (k >= 4 && (occ[static_cast<std::size_t>(index(nx, y))] || occ[static_cast<std::size_t>(index(x, ny))]))
        continue;
      int ng = g[static_cast<std::size_t>(i)] + (k < 4 ? 10 : 14);
      if (ng < g[static_cast<std::size_t>(j)]) {
        g[static_cast<std::size_t>(j)] = ng;
        parent[static_cast<std::size_t>(j)] = i;
        open.push({ng + hfun(j), j});
      }
    }
  }
  if (!found) return std::nullopt;

  std::vector<Vec2> cells;
  for (int i = goal; i >= 0; i = parent[static_cast<std::size_t>(i)]) cells.push_back(centre(i % w_, i / w_));
  std::reverse(cells.begin(), cells.end());
  cells.back() = to;

  // Shortcut by line of sight: keep a point only where the straight line breaks.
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
