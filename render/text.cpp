#include "render/text.h"

#include <cmath>
#include <map>
#include <tuple>

#ifdef RCLL_RENDER_FREETYPE
#include <ft2build.h>
#include FT_FREETYPE_H
#endif

namespace rcll::render {
namespace {

constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* kBoldFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

// UTF-8 to code points; a malformed byte is taken as Latin-1.
std::vector<uint32_t> code_points(const std::string& s) {
  std::vector<uint32_t> out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (n <= 0 || i + n >= s.size()) {
      out.push_back(c);
      ++i;
      continue;
    }
    uint32_t cp = c & (0x3f >> n);
    bool ok = true;
    for (int k = 1; k <= n; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d >> 6) != 2) { ok = false; break; }
      cp = (cp << 6) | (d & 0x3f);
    }
    if (!ok) {
      out.push_back(c);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += n + 1;
  }
  return out;
}

struct Glyph {
  int left = 0, top = 0, advance = 0;  // pixels
  int w = 0, h = 0;
  std::vector<uint8_t> bm;  // w*h coverage
};

#ifdef RCLL_RENDER_FREETYPE
// FreeType faces, loaded once per process, and the glyph cache. One thread at a time.
struct Fonts {
  FT_Library lib = nullptr;
  FT_Face face[2] = {nullptr, nullptr};
  std::map<std::tuple<int, int, uint32_t>, Glyph> cache;
  std::map<std::pair<int, int>, std::pair<int, int>> metrics;  // (face, size) -> ascender, descender
  Fonts() {
    if (FT_Init_FreeType(&lib) != 0) { lib = nullptr; return; }
    if (FT_New_Face(lib, kFontPath, 0, &face[0]) != 0) face[0] = nullptr;
    if (FT_New_Face(lib, kBoldFontPath, 0, &face[1]) != 0) face[1] = face[0];
  }
  FT_Face get(Face f) { return face[f == Face::Bold ? 1 : 0]; }
  const Glyph& glyph(Face f, int size, uint32_t cp) {
    auto key = std::make_tuple(int(f), size, cp);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    Glyph g;
    FT_Face fc = get(f);
    if (fc && FT_Set_Pixel_Sizes(fc, 0, size) == 0 && FT_Load_Char(fc, cp, FT_LOAD_RENDER) == 0) {
      const FT_GlyphSlot s = fc->glyph;
      g.left = s->bitmap_left;
      g.top = s->bitmap_top;
      g.advance = int(s->advance.x >> 6);
      g.w = int(s->bitmap.width);
      g.h = int(s->bitmap.rows);
      g.bm.resize(size_t(g.w) * g.h);
      for (int r = 0; r < g.h; ++r)
        for (int c = 0; c < g.w; ++c) g.bm[size_t(r) * g.w + c] = s->bitmap.buffer[r * s->bitmap.pitch + c];
    }
    return cache.emplace(key, std::move(g)).first->second;
  }
  std::pair<int, int> asc_desc(Face f, int size) {
    auto key = std::make_pair(int(f), size);
    auto it = metrics.find(key);
    if (it != metrics.end()) return it->second;
    std::pair<int, int> m{0, 0};
    FT_Face fc = get(f);
    if (fc && FT_Set_Pixel_Sizes(fc, 0, size) == 0)
      m = {int(fc->size->metrics.ascender >> 6), int(-fc->size->metrics.descender >> 6)};
    return metrics.emplace(key, m).first->second;
  }
};
Fonts& fonts() {
  static Fonts f;
  return f;
}
#endif

}  // namespace

bool text_available() {
#ifdef RCLL_RENDER_FREETYPE
  return fonts().face[0] != nullptr;
#else
  return false;
#endif
}

double text_width(const std::string& s, int size, Face face) {
#ifdef RCLL_RENDER_FREETYPE
  if (!text_available()) return 0;
  int w = 0;
  for (uint32_t cp : code_points(s)) w += fonts().glyph(face, size, cp).advance;
  return w;
#else
  (void)s, (void)size, (void)face;
  return 0;
#endif
}

std::string TextPainter::fit(const std::string& s, double max_w, int size, Face face) {
#ifdef RCLL_RENDER_FREETYPE
  if (!text_available()) return s;
  const std::vector<uint32_t> cps = code_points(s);
  std::vector<int> adv(cps.size());
  int total = 0;
  for (size_t i = 0; i < cps.size(); ++i) total += adv[i] = fonts().glyph(face, size, cps[i]).advance;
  if (total <= max_w) return s;
  const double dots = text_width("..", size, face);
  // The longest prefix that fits with "..", cut at a character boundary of the UTF-8 text.
  int w = 0;
  size_t n = 0;
  while (n < cps.size() && w + adv[n] + dots <= max_w) w += adv[n++];
  size_t bytes = 0;
  for (size_t i = 0, k = 0; i < s.size() && k < n; ++k) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    size_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 1;
    // a malformed sequence was taken as one Latin-1 byte by code_points
    for (size_t j = 1; j < len; ++j)
      if (i + j >= s.size() || (static_cast<unsigned char>(s[i + j]) >> 6) != 2) { len = 1; break; }
    i += len;
    bytes = i;
  }
  return n == 0 ? std::string() : s.substr(0, bytes) + "..";
#else
  (void)max_w, (void)size, (void)face;
  return s;
#endif
}

double TextPainter::draw(const std::string& s, double x, double cy, int size, Rgb c, Face face, Align align) {
#ifdef RCLL_RENDER_FREETYPE
  if (!text_available() || s.empty()) return 0;
  Fonts& F = fonts();
  const std::vector<uint32_t> cps = code_points(s);
  int width = 0;
  for (uint32_t cp : cps) width += F.glyph(face, size, cp).advance;
  int pen = int(std::lround(align == Align::Left ? x : align == Align::Centre ? x - width / 2.0 : x - width));
  const auto [asc, desc] = F.asc_desc(face, size);
  const int baseline = int(std::lround(cy + (asc - desc) / 2.0));
  for (uint32_t cp : cps) {
    const Glyph& g = F.glyph(face, size, cp);
    const int x0 = pen + g.left, y0 = baseline - g.top;
    for (int r = 0; r < g.h; ++r) {
      const int y = y0 + r;
      if (y < 0 || y >= h_) continue;
      for (int col = 0; col < g.w; ++col) {
        const int xx = x0 + col;
        if (xx < 0 || xx >= w_) continue;
        const unsigned a = g.bm[size_t(r) * g.w + col];
        if (a == 0) continue;
        uint8_t* p = &px_[(size_t(y) * w_ + xx) * 4];
        p[0] = uint8_t((c.r * a + p[0] * (255 - a) + 127) / 255);
        p[1] = uint8_t((c.g * a + p[1] * (255 - a) + 127) / 255);
        p[2] = uint8_t((c.b * a + p[2] * (255 - a) + 127) / 255);
      }
    }
    pen += g.advance;
  }
  return width;
#else
  (void)s, (void)x, (void)cy, (void)size, (void)c, (void)face, (void)align;
  return 0;
#endif
}

void TextPainter::draw_vertical(const std::string& s, double cx, double cy, int size, Rgb c, Face face) {
#ifdef RCLL_RENDER_FREETYPE
  if (!text_available() || s.empty()) return;
  // Draw horizontally into a scratch buffer, then copy it rotated.
  const int tw = int(text_width(s, size, face)) + 2, th = size * 2;
  std::vector<uint8_t> tmp(size_t(tw) * th * 4, 0);
  // Coverage only: draw white on black and use the red channel as alpha.
  TextPainter p(tmp, tw, th);
  p.draw(s, 1, th / 2.0, size, Rgb{255, 255, 255}, face, Align::Left);
  const int ox = int(std::lround(cx - th / 2.0)), oy = int(std::lround(cy + tw / 2.0));
  for (int r = 0; r < th; ++r)
    for (int col = 0; col < tw; ++col) {
      const unsigned a = tmp[(size_t(r) * tw + col) * 4];
      if (!a) continue;
      const int x = ox + r, y = oy - col;  // 90 degrees counter-clockwise
      if (x < 0 || x >= w_ || y < 0 || y >= h_) continue;
      uint8_t* q = &px_[(size_t(y) * w_ + x) * 4];
      q[0] = uint8_t((c.r * a + q[0] * (255 - a) + 127) / 255);
      q[1] = uint8_t((c.g * a + q[1] * (255 - a) + 127) / 255);
      q[2] = uint8_t((c.b * a + q[2] * (255 - a) + 127) / 255);
    }
#else
  (void)s, (void)cx, (void)cy, (void)size, (void)c, (void)face;
#endif
}

}  // namespace rcll::render
