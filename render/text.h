#pragma once
// Text for frames and figures: FreeType with the DejaVu fonts, drawn onto an RGBA buffer
// (top row first) by alpha-blending the glyph coverage. Glyph bitmaps are cached per
// (face, pixel size, character), so a frame full of labels costs little.
//
// Without FreeType (or without the fonts) nothing is drawn and measure() returns 0:
// text_available() in render.h says which.
#include <cstdint>
#include <string>
#include <vector>

#include "render/render.h"

namespace rcll::render {

enum class Align { Left, Centre, Right };

/// Font faces: DejaVu Sans and DejaVu Sans Bold.
enum class Face { Regular, Bold };

/// Width in pixels of `s` at `size` pixels (ASCII and Latin-1 bytes; others are skipped).
double text_width(const std::string& s, int size, Face face = Face::Regular);

/// Draws text onto an RGBA buffer of w x h pixels (top row first).
class TextPainter {
 public:
  TextPainter(std::vector<uint8_t>& rgba, int w, int h) : px_(rgba), w_(w), h_(h) {}

  /// Draws `s` with its left edge, centre or right edge at x and its vertical centre at cy.
  /// Returns the width drawn, pixels.
  double draw(const std::string& s, double x, double cy, int size, Rgb c, Face face = Face::Regular,
              Align align = Align::Left);
  /// Like draw, turned 90 degrees counter-clockwise (reads bottom to top): centre at (cx, cy).
  void draw_vertical(const std::string& s, double cx, double cy, int size, Rgb c, Face face = Face::Regular);
  /// Cuts `s` (adding "..") so that it fits in max_w pixels.
  static std::string fit(const std::string& s, double max_w, int size, Face face = Face::Regular);

 private:
  std::vector<uint8_t>& px_;
  int w_, h_;
};

}  // namespace rcll::render
