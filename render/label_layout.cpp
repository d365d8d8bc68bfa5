#include "render/label_layout.h"

#include <algorithm>
#include <stdexcept>

namespace rcll::render::detail {

double Box::overlap(const Box& o) const {
  const double w = std::min(x1, o.x1) - std::max(x0, o.x0), h = std::min(y1, o.y1) - std::max(y0, o.y0);
  return w > 0 && h > 0 ? w * h : 0.0;
}

Box box_at(double cx, double cy, double w, double h) { return Box{cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2}; }

void LabelLayout::reset(const Box& bounds) {
  bounds_ = bounds;
  items_.clear();
  placed_.clear();
}

void LabelLayout::block(const Box& b, double weight) { items_.push_back({b, weight}); }

Box LabelLayout::inside(Box b) const {
  auto shift = [](double lo, double hi, double a, double b) {  // how far [a, b] moves into [lo, hi]
    if (b - a >= hi - lo) return lo - a;                        // wider than the bounds: flush left/top
    return a < lo ? lo - a : b > hi ? hi - b : 0.0;
  };
  const double dx = shift(bounds_.x0, bounds_.x1, b.x0, b.x1), dy = shift(bounds_.y0, bounds_.y1, b.y0, b.y1);
  return Box{b.x0 + dx, b.y0 + dy, b.x1 + dx, b.y1 + dy};
}

double LabelLayout::cost(const Box& b) const {
  double c = 0;
  for (const Item& it : items_) c += it.weight * b.overlap(it.box);
  return c;
}

Box LabelLayout::choose(double w, double h, const std::vector<Spot>& spots, int keep, std::size_t* chosen) const {
  if (spots.empty()) throw std::logic_error("LabelLayout::choose: no candidate spot");
  auto at = [&](std::size_t i) { return inside(box_at(spots[i].cx, spots[i].cy, w, h)); };
  if (keep >= 0 && static_cast<std::size_t>(keep) < spots.size()) {
    const Box b = at(static_cast<std::size_t>(keep));
    if (cost(b) <= 0) {
      if (chosen) *chosen = static_cast<std::size_t>(keep);
      return b;
    }
  }
  Box best{};
  double best_cost = 0;
  std::size_t best_i = 0;
  for (std::size_t i = 0; i < spots.size(); ++i) {
    const Box b = at(i);
    const double c = cost(b);
    if (i == 0 || c < best_cost) {
      best = b;
      best_cost = c;
      best_i = i;
    }
    if (c <= 0) break;
  }
  if (chosen) *chosen = best_i;
  return best;
}

void LabelLayout::add(const Box& b) {
  items_.push_back({b, 1.0});
  placed_.push_back(b);
}

}  // namespace rcll::render::detail
