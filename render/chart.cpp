#include "render/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "render/render.h"

#ifdef RCLL_RENDER_FREETYPE
#include <ft2build.h>
#include FT_FREETYPE_H
#endif

namespace rcll::render {

namespace {

struct Col {
  uint8_t r, g, b;
};
// Okabe-Ito colour-blind-safe palette.
const Col kPalette[] = {{0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167},
                        {230, 159, 0}, {86, 180, 233}, {120, 120, 120}, {0, 0, 0}};
const Col kInk{30, 30, 30}, kGrid{225, 225, 228}, kAxis{90, 90, 90}, kWhite{255, 255, 255};

struct Canvas {
  int w, h;
  std::vector<uint8_t> px;
  Canvas(int w_, int h_) : w(w_), h(h_), px(static_cast<std::size_t>(w_) * h_ * 4, 255) {}
  void blend(int x, int y, Col c, double a) {
    if (x < 0 || y < 0 || x >= w || y >= h || a <= 0) return;
    a = std::min(a, 1.0);
    uint8_t* p = &px[(static_cast<std::size_t>(y) * w + x) * 4];
    p[0] = static_cast<uint8_t>(std::lround(p[0] + (c.r - p[0]) * a));
    p[1] = static_cast<uint8_t>(std::lround(p[1] + (c.g - p[1]) * a));
    p[2] = static_cast<uint8_t>(std::lround(p[2] + (c.b - p[2]) * a));
    p[3] = 255;
  }
  void rect(int x0, int y0, int x1, int y1, Col c) {
    for (int y = std::max(0, y0); y < std::min(h, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(w, x1); ++x) blend(x, y, c, 1.0);
  }
  // Anti-aliased segment of width `wd` pixels: coverage from the distance to the segment.
  void line(double x0, double y0, double x1, double y1, double wd, Col c) {
    const double r = wd / 2.0;
    int bx0 = static_cast<int>(std::floor(std::min(x0, x1) - r - 1)), bx1 = static_cast<int>(std::ceil(std::max(x0, x1) + r + 1));
    int by0 = static_cast<int>(std::floor(std::min(y0, y1) - r - 1)), by1 = static_cast<int>(std::ceil(std::max(y0, y1) + r + 1));
    const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
    for (int y = std::max(0, by0); y <= std::min(h - 1, by1); ++y)
      for (int x = std::max(0, bx0); x <= std::min(w - 1, bx1); ++x) {
        const double cx = x + 0.5, cy = y + 0.5;
        double t = len2 > 0 ? ((cx - x0) * dx + (cy - y0) * dy) / len2 : 0;
        t = std::clamp(t, 0.0, 1.0);
        const double ex = cx - (x0 + t * dx), ey = cy - (y0 + t * dy);
        const double d = std::sqrt(ex * ex + ey * ey);
        blend(x, y, c, std::clamp(r + 0.5 - d, 0.0, 1.0));
      }
  }
  void disc(double cx, double cy, double r, Col c) {
    for (int y = static_cast<int>(cy - r - 1); y <= static_cast<int>(cy + r + 1); ++y)
      for (int x = static_cast<int>(cx - r - 1); x <= static_cast<int>(cx + r + 1); ++x) {
        const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
        blend(x, y, c, std::clamp(r + 0.5 - d, 0.0, 1.0));
      }
  }
};

std::vector<uint32_t> utf8(const std::string& s) {
  std::vector<uint32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    int n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 1;
    uint32_t cp = n == 1 ? c : n == 2 ? (c & 0x1f) : n == 3 ? (c & 0x0f) : (c & 0x07);
    for (int k = 1; k < n && i + k < s.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3f);
    out.push_back(cp);
    i += static_cast<std::size_t>(n);
  }
  return out;
}

// Text as an 8-bit coverage image (w x h, baseline at row `ascent`).
struct TextImage {
  int w = 0, h = 0;
  std::vector<uint8_t> a;
};

class Font {
 public:
  static Font& get() {
    static Font f;
    return f;
  }
  bool ok() const { return ok_; }
  TextImage render(const std::string& text, int px, bool bold) {
    TextImage img;
#ifdef RCLL_RENDER_FREETYPE
    FT_Face face = bold && bold_ ? bold_ : face_;
    if (!ok_ || !face) return img;
    FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px));
    const int ascent = static_cast<int>(face->size->metrics.ascender >> 6);
    const int descent = static_cast<int>(-(face->size->metrics.descender >> 6));
    auto cps = utf8(text);
    int width = 0;
    for (uint32_t cp : cps)
      if (!FT_Load_Char(face, cp, FT_LOAD_DEFAULT)) width += static_cast<int>(face->glyph->advance.x >> 6);
    img.w = width + 2;
    img.h = ascent + descent + 1;
    img.a.assign(static_cast<std::size_t>(img.w) * img.h, 0);
    int pen = 0;
    for (uint32_t cp : cps) {
      if (FT_Load_Char(face, cp, FT_LOAD_RENDER)) continue;
      const FT_Bitmap& bm = face->glyph->bitmap;
      const int ox = pen + face->glyph->bitmap_left, oy = ascent - face->glyph->bitmap_top;
      for (unsigned r = 0; r < bm.rows; ++r)
        for (unsigned c = 0; c < bm.width; ++c) {
          int x = ox + static_cast<int>(c), y = oy + static_cast<int>(r);
          if (x < 0 || y < 0 || x >= img.w || y >= img.h) continue;
          uint8_t v = bm.buffer[r * static_cast<unsigned>(bm.pitch) + c];
          uint8_t& d = img.a[static_cast<std::size_t>(y) * img.w + x];
          d = std::max(d, v);
        }
      pen += static_cast<int>(face->glyph->advance.x >> 6);
    }
#else
    (void)text;
    (void)px;
    (void)bold;
#endif
    return img;
  }

 private:
  Font() {
#ifdef RCLL_RENDER_FREETYPE
    if (FT_Init_FreeType(&lib_)) return;
    const char* env = std::getenv("RCLL_FONT");
    const char* paths[] = {env ? env : "", "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                           "/usr/share/fonts/dejavu/DejaVuSans.ttf"};
    for (const char* p : paths)
      if (*p && !FT_New_Face(lib_, p, 0, &face_)) break;
    if (!face_) return;
    const char* bpaths[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf", "/usr/share/fonts/dejavu/DejaVuSans-Bold.ttf"};
    for (const char* p : bpaths)
      if (!FT_New_Face(lib_, p, 0, &bold_)) break;
    ok_ = true;
#endif
  }
  bool ok_ = false;
#ifdef RCLL_RENDER_FREETYPE
  FT_Library lib_ = nullptr;
  FT_Face face_ = nullptr, bold_ = nullptr;
#endif
};

enum class Align { Left, Center, Right };

// Draws text with its box anchored at (x, y): horizontal by `al`, vertically centred when
// vcenter, else y is the top.
void text(Canvas& cv, const std::string& s, int px, double x, double y, Align al, bool vcenter, Col c,
          bool bold = false, bool rotate = false) {
  TextImage t = Font::get().render(s, px, bold);
  if (t.w == 0) return;
  const int tw = rotate ? t.h : t.w, th = rotate ? t.w : t.h;
  int x0 = static_cast<int>(std::lround(al == Align::Left ? x : al == Align::Center ? x - tw / 2.0 : x - tw));
  int y0 = static_cast<int>(std::lround(vcenter ? y - th / 2.0 : y));
  for (int r = 0; r < th; ++r)
    for (int k = 0; k < tw; ++k) {
      // rotated 90 degrees counter-clockwise: reads bottom-up
      uint8_t v = rotate ? t.a[static_cast<std::size_t>(k) * t.w + (t.w - 1 - r)] : t.a[static_cast<std::size_t>(r) * t.w + k];
      if (v) cv.blend(x0 + k, y0 + r, c, v / 255.0);
    }
}

int text_width(const std::string& s, int px, bool bold = false) { return Font::get().render(s, px, bold).w; }

}  // namespace

bool chart_text_available() { return Font::get().ok(); }

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) {
    double d = std::fabs(lo) > 0 ? std::fabs(lo) * 0.1 : 1.0;
    lo -= d;
    hi += d;
  }
  target = std::max(2, target);
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (double v = first; v <= hi + step * 1e-9; v += step) t.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

std::string tick_label(double v, double step) {
  int dec = 0;
  while (dec < 6 && std::fabs(step * std::pow(10.0, dec) - std::round(step * std::pow(10.0, dec))) > 1e-6) ++dec;
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", dec, v);
  return b;
}

namespace {
// The axes of a chart: data ranges, ticks and the plot area (pixels).
struct Axes {
  bool cat = false;
  double xmin = 0, xmax = 0, y0 = 0, y1 = 0, xstep = 1.0, ystep = 1.0;
  std::vector<double> xt, yt;
  int left = 0, top = 0;
  double pw = 0, ph = 0;
  double X(double v) const { return left + (v - xmin) / (xmax - xmin) * pw; }
  double Y(double v) const { return top + ph - (v - y0) / (y1 - y0) * ph; }
};

void check_spec(const ChartSpec& s) {
  if (s.width < 200 || s.height < 150) throw std::invalid_argument("draw_chart: the chart must be at least 200x150 pixels");
  for (const auto& se : s.series)
    if (se.x.size() != se.y.size() || (!se.lo.empty() && se.lo.size() != se.x.size()) ||
        (!se.hi.empty() && se.hi.size() != se.x.size()))
      throw std::invalid_argument("draw_chart: series '" + se.name + "' has vectors of different lengths");
}

Axes chart_axes(const ChartSpec& s, int fs) {
  Axes a;
  a.cat = !s.x_categories.empty();
  // data ranges
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const auto& se : s.series)
    for (std::size_t i = 0; i < se.x.size(); ++i) {
      xmin = std::min(xmin, se.x[i]);
      xmax = std::max(xmax, se.x[i]);
      double lo = se.lo.empty() ? se.y[i] : se.lo[i], hi = se.hi.empty() ? se.y[i] : se.hi[i];
      ymin = std::min({ymin, se.y[i], lo});
      ymax = std::max({ymax, se.y[i], hi});
    }
  if (!std::isfinite(xmin)) xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  if (a.cat) xmin = -0.5, xmax = static_cast<double>(s.x_categories.size()) - 0.5;
  std::vector<double> yt = nice_ticks(ymin, ymax, 6);
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  // the axis runs from a tick at or below the data to a tick at or above it
  double y0 = std::floor(ymin / ystep + 1e-9) * ystep, y1 = std::ceil(ymax / ystep - 1e-9) * ystep;
  if (y1 <= y0) y1 = y0 + ystep;
  yt.clear();
  for (int i = 0; y0 + i * ystep <= y1 + ystep * 1e-9; ++i) yt.push_back(std::fabs(y0 + i * ystep) < ystep * 1e-9 ? 0.0 : y0 + i * ystep);
  std::vector<double> xt;
  double xstep = 1.0;
  if (a.cat) {
    for (std::size_t i = 0; i < s.x_categories.size(); ++i) xt.push_back(static_cast<double>(i));
  } else {
    if (xmax == xmin) xmin -= 0.5, xmax += 0.5;
    const double pad = 0.04 * (xmax - xmin);
    xmin -= pad;
    xmax += pad;
    xt = nice_ticks(xmin, xmax, 7);
    xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
    xt.erase(std::remove_if(xt.begin(), xt.end(), [&](double v) { return v < xmin || v > xmax; }), xt.end());
  }
  // plot area
  int ylw = 0;
  for (double v : yt) ylw = std::max(ylw, text_width(tick_label(v, ystep), fs));
  a.left = 24 + fs + 10 + std::max(ylw, 2 * fs);
  const int right = 24;
  a.top = (s.title.empty() ? 16 : fs * 2 + 14) + (s.subtitle.empty() ? 0 : fs + 6);
  const int bottom = 20 + fs * 2 + 14;
  a.pw = s.width - a.left - right;
  a.ph = s.height - a.top - bottom;
  a.xmin = xmin, a.xmax = xmax, a.y0 = y0, a.y1 = y1, a.xstep = xstep, a.ystep = ystep;
  a.xt = std::move(xt);
  a.yt = std::move(yt);
  return a;
}

// Titles, grid, ticks, axes and axis labels.
void draw_frame(Canvas& cv, const ChartSpec& s, const Axes& a, int fs) {
  const int left = a.left, top = a.top;
  const double pw = a.pw, ph = a.ph;
  if (!s.title.empty()) text(cv, s.title, fs + 4, s.width / 2.0, 10, Align::Center, false, kInk, true);
  if (!s.subtitle.empty())
    text(cv, s.subtitle, fs, s.width / 2.0, s.title.empty() ? 10 : 10 + fs * 2, Align::Center, false, kAxis);
  for (double v : a.yt) {
    double y = a.Y(v);
    if (y < top - 0.5 || y > top + ph + 0.5) continue;
    cv.line(left, y, left + pw, y, 1.0, kGrid);
    cv.line(left - 5, y, left, y, 1.0, kAxis);
    text(cv, tick_label(v, a.ystep), fs, left - 8, y, Align::Right, true, kInk);
  }
  for (std::size_t i = 0; i < a.xt.size(); ++i) {
    double x = a.X(a.xt[i]);
    cv.line(x, top, x, top + ph, 1.0, kGrid);
    cv.line(x, top + ph, x, top + ph + 5, 1.0, kAxis);
    text(cv, a.cat ? s.x_categories[i] : tick_label(a.xt[i], a.xstep), fs, x, top + ph + 8, Align::Center, false, kInk);
  }
  cv.line(left, top, left, top + ph, 1.5, kAxis);
  cv.line(left, top + ph, left + pw, top + ph, 1.5, kAxis);
  if (!s.x_label.empty()) text(cv, s.x_label, fs, left + pw / 2, s.height - 10 - fs * 1.3, Align::Center, false, kInk);
  if (!s.y_label.empty()) text(cv, s.y_label, fs, 12, top + ph / 2, Align::Left, true, kInk, false, true);
}

// Series: interval bars, lines, markers.
void draw_series(Canvas& cv, const ChartSpec& s, const Axes& a) {
  const std::size_t ns = s.series.size();
  for (std::size_t k = 0; k < ns; ++k) {
    const auto& se = s.series[k];
    Col c = kPalette[k % (sizeof kPalette / sizeof kPalette[0])];
    // with several series, shift the bars apart a little so they do not hide each other
    const double off = ns > 1 ? (static_cast<double>(k) - (ns - 1) / 2.0) * std::min(6.0, a.pw / 200.0) : 0.0;
    for (std::size_t i = 0; i < se.x.size(); ++i) {
      if (se.lo.empty() || se.hi.empty()) continue;
      double x = a.X(se.x[i]) + off;
      cv.line(x, a.Y(se.lo[i]), x, a.Y(se.hi[i]), 1.5, c);
      cv.line(x - 5, a.Y(se.lo[i]), x + 5, a.Y(se.lo[i]), 1.5, c);
      cv.line(x - 5, a.Y(se.hi[i]), x + 5, a.Y(se.hi[i]), 1.5, c);
    }
    for (std::size_t i = 1; i < se.x.size(); ++i)
      cv.line(a.X(se.x[i - 1]) + off, a.Y(se.y[i - 1]), a.X(se.x[i]) + off, a.Y(se.y[i]), 2.5, c);
    for (std::size_t i = 0; i < se.x.size(); ++i) {
      cv.disc(a.X(se.x[i]) + off, a.Y(se.y[i]), 4.5, kWhite);
      cv.disc(a.X(se.x[i]) + off, a.Y(se.y[i]), 3.5, c);
    }
  }
}

// The legend, top right inside the plot (named series only).
void draw_legend(Canvas& cv, const ChartSpec& s, const Axes& a, int fs) {
  std::vector<std::size_t> named;
  for (std::size_t k = 0; k < s.series.size(); ++k)
    if (!s.series[k].name.empty()) named.push_back(k);
  if (named.empty()) return;
  int lw = s.legend_title.empty() ? 0 : text_width(s.legend_title, fs, true);
  for (auto k : named) lw = std::max(lw, text_width(s.series[k].name, fs) + 34);
  const int lh = static_cast<int>((named.size() + (s.legend_title.empty() ? 0 : 1)) * (fs + 8)) + 10;
  const int lx = static_cast<int>(a.left + a.pw - lw - 22), ly = a.top + 10;
  cv.rect(lx, ly, lx + lw + 14, ly + lh, kWhite);
  cv.line(lx, ly, lx + lw + 14, ly, 1, kGrid);
  cv.line(lx, ly + lh, lx + lw + 14, ly + lh, 1, kGrid);
  cv.line(lx, ly, lx, ly + lh, 1, kGrid);
  cv.line(lx + lw + 14, ly, lx + lw + 14, ly + lh, 1, kGrid);
  int row = ly + 6;
  if (!s.legend_title.empty()) {
    text(cv, s.legend_title, fs, lx + 7, row, Align::Left, false, kInk, true);
    row += fs + 8;
  }
  for (auto k : named) {
    Col c = kPalette[k % (sizeof kPalette / sizeof kPalette[0])];
    const double cy = row + (fs + 4) / 2.0;
    cv.line(lx + 8, cy, lx + 30, cy, 2.5, c);
    cv.disc(lx + 19, cy, 3.5, c);
    text(cv, s.series[k].name, fs, lx + 36, cy, Align::Left, true, kInk);
    row += fs + 8;
  }
}
}  // namespace

std::vector<uint8_t> draw_chart(const ChartSpec& s) {
  check_spec(s);
  Canvas cv(s.width, s.height);
  const int fs = std::max(11, s.height / 45);
  const Axes a = chart_axes(s, fs);
  draw_frame(cv, s, a, fs);
  draw_series(cv, s, a);
  draw_legend(cv, s, a, fs);
  return cv.px;
}

void write_chart_png(const std::string& path, const ChartSpec& spec) {
  write_png(path, draw_chart(spec), spec.width, spec.height);
}

}  // namespace rcll::render
