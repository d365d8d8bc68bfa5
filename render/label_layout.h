#pragma once
// Internal to render/: where a frame's field labels go, so that they do not cover each other.
// A crowded frame used to draw a robot's goal box over a teammate's, and a machine's state line
// over its neighbour's name. Each label is given a few candidate places (a robot's goal: above
// it, below it, to its sides; a machine's name and state: below it, above it); the first that
// stays inside the field and covers nothing placed or blocked before wins, else the one that
// covers least. Pure arithmetic in pixels (no GL, no text): the canvas measures the text and
// blocks what labels should keep clear of (machine bodies, robots). Deterministic: the result
// depends only on the order of the calls.
#include <cstddef>
#include <vector>

namespace rcll::render::detail {

/// An axis-aligned box in pixels (x0 <= x1, y0 <= y1; y grows downwards).
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  double cx() const { return (x0 + x1) / 2; }
  double cy() const { return (y0 + y1) / 2; }
  /// The area the two boxes share (0 when they only touch).
  double overlap(const Box& o) const;
};

/// A w x h box centred at (cx, cy).
Box box_at(double cx, double cy, double w, double h);

/// A candidate centre of a label.
struct Spot {
  double cx, cy;
};

class LabelLayout {
 public:
  /// Starts a frame: labels must stay inside `bounds` (the field); nothing is placed yet.
  void reset(const Box& bounds);
  /// Something labels should keep clear of; `weight` says how bad covering it is against
  /// covering a placed label (1).
  void block(const Box& b, double weight);
  /// Where a w x h label goes: at the first spot (shifted into the bounds) that covers
  /// nothing, else at the spot that covers the least weighted area (the first of equals).
  /// `spots` must not be empty. Places nothing.
  Box choose(double w, double h, const std::vector<Spot>& spots) const { return choose(w, h, spots, -1, nullptr); }
  /// choose(), except that spot `keep` (an index into spots; -1 none) wins whenever it covers
  /// nothing: a label that stays where it was in the frame before. *chosen (if given) is the
  /// index of the spot that won.
  Box choose(double w, double h, const std::vector<Spot>& spots, int keep, std::size_t* chosen) const;
  /// A placed label: it blocks later labels with weight 1.
  void add(const Box& b);
  /// choose() and add() in one.
  Box place(double w, double h, const std::vector<Spot>& spots) {
    const Box b = choose(w, h, spots);
    add(b);
    return b;
  }
  /// Every label placed since reset(), in the order placed.
  const std::vector<Box>& placed() const { return placed_; }

 private:
  struct Item {
    Box box;
    double weight;
  };
  Box inside(Box b) const;  // shifted into bounds_ (as far as it fits)
  double cost(const Box& b) const;

  Box bounds_;
  std::vector<Item> items_;
  std::vector<Box> placed_;
};

}  // namespace rcll::render::detail
