#pragma once
// Line charts for experiments (rcll-bench sweep): axes with round-number ticks, labels, a
// legend, one line per series with 95 % interval bars. Drawn in software into an RGBA buffer
// (anti-aliased lines, FreeType + DejaVu Sans text) and written with render::write_png.
// Deterministic: the same spec gives the same bytes. Not thread-safe (one FreeType face).
#include <cstdint>
#include <string>
#include <vector>

namespace rcll::render {

struct ChartSeries {
  std::string name;                 // legend entry ("" = no legend entry)
  std::vector<double> x, y;         // points, in x order
  std::vector<double> lo, hi;       // interval bars per point (empty = none)
};

struct ChartSpec {
  std::string title, subtitle, x_label, y_label;
  std::vector<ChartSeries> series;
  std::vector<std::string> x_categories;  // non-empty: x values are indices 0..n-1 named by these
  std::string legend_title;
  int width = 960, height = 600;          // pixels
};

/// Round tick values (steps of 1, 2 or 5 times a power of ten), about `target` of them,
/// covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target);
/// A tick label: as few decimals as the step needs ("0.35", "100", "-2.5").
std::string tick_label(double v, double step);

/// RGBA bytes, top row first, width*height*4. Throws std::invalid_argument on a size below
/// 200x150 or a series whose vectors differ in length.
std::vector<uint8_t> draw_chart(const ChartSpec& spec);
/// draw_chart + write_png; throws std::runtime_error naming the file.
void write_chart_png(const std::string& path, const ChartSpec& spec);

/// Whether text is drawn (FreeType built in and DejaVuSans.ttf found).
bool chart_text_available();

}  // namespace rcll::render
