#include "render/render.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

#include "bus/log_reader.h"

#ifdef RCLL_RENDER_FREETYPE
#include <ft2build.h>
#include FT_FREETYPE_H
#endif

#include "domain/field.h"

namespace rcll::render {
const char* version() { return "1.0"; }

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRobotRadius = 0.23;    // metres
constexpr double kPieceRadius = 0.085;   // metres (drawn larger than life to stay visible)
constexpr int kCircleSegments = 48;
constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* kBoldFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

constexpr Rgb kGrid{196, 202, 208};
constexpr Rgb kWall{20, 20, 24};
constexpr Rgb kInsertion{236, 234, 212};
constexpr Rgb kOutline{20, 20, 24};
constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kInactive{150, 150, 150};
constexpr Rgb kHeaderText{240, 240, 240};
constexpr Rgb kLabelText{30, 30, 34};

Rgb darker(Rgb c, double f = 0.55) {
  return Rgb{uint8_t(c.r * f), uint8_t(c.g * f), uint8_t(c.b * f)};
}
Rgb team_color(int team) { return team == 1 ? kMagenta : kCyan; }

Rgb base_rgb(int c) {
  switch (c) {
    case 1: return {215, 30, 30};     // RED
    case 2: return {35, 35, 35};      // BLACK
    case 3: return {185, 190, 196};   // SILVER
    case 4: return {235, 245, 250};   // CLEAR
    default: return {128, 128, 128};
  }
}
Rgb ring_rgb(int c) {
  switch (c) {
    case 1: return {30, 90, 230};     // BLUE
    case 2: return {30, 170, 60};     // GREEN
    case 3: return {250, 140, 0};     // ORANGE
    case 4: return {250, 225, 0};     // YELLOW
    default: return {128, 128, 128};
  }
}
Rgb cap_rgb(int c) { return c == 1 ? Rgb{10, 10, 10} : Rgb{120, 120, 120}; }

Rgb light_rgb(int which, int state) {  // which: 0 red, 1 yellow, 2 green
  static const Rgb on[3] = {{255, 40, 40}, {255, 215, 0}, {40, 220, 70}};
  static const Rgb off[3] = {{80, 30, 30}, {80, 75, 25}, {25, 75, 35}};
  return state == 0 ? off[which] : on[which];
}

const char* phase_name(int p) {
  switch (p) {
    case 0: return "PRE_GAME";
    case 10: return "SETUP";
    case 20: return "EXPLORATION";
    case 30: return "PRODUCTION";
    case 40: return "POST_GAME";
    default: return "?";
  }
}
const char* state_name(int s) {
  switch (s) {
    case 0: return "INIT";
    case 1: return "WAIT_START";
    case 2: return "RUNNING";
    case 3: return "PAUSED";
    default: return "?";
  }
}

#ifdef RCLL_RENDER_FREETYPE
// FreeType faces for the labels, loaded once per process (read-only afterwards).
struct Fonts {
  FT_Library lib = nullptr;
  FT_Face regular = nullptr;
  FT_Face bold = nullptr;
  Fonts() {
    if (FT_Init_FreeType(&lib) != 0) { lib = nullptr; return; }
    if (FT_New_Face(lib, kFontPath, 0, &regular) != 0) regular = nullptr;
    if (FT_New_Face(lib, kBoldFontPath, 0, &bold) != 0) bold = regular;
  }
};
Fonts& fonts() {
  static Fonts f;
  return f;
}
#endif

// Text drawn onto the top-down RGBA buffer after GL has finished (alpha blended coverage).
class TextPainter {
 public:
  TextPainter(std::vector<uint8_t>& rgba, int w, int h) : px_(rgba), w_(w), h_(h) {}

  enum Align { Left, Centre, Right };
  // Draws `s` with its left edge, centre or right edge at cx and its vertical centre at cy;
  // size in pixels.
  void draw(const std::string& s, double cx, double cy, int size, Rgb c, bool bold,
            Align align = Centre) {
#ifdef RCLL_RENDER_FREETYPE
    FT_Face face = bold ? fonts().bold : fonts().regular;
    if (!face) return;
    FT_Set_Pixel_Sizes(face, 0, size);
    long width = 0;
    for (unsigned char ch : s) {
      if (FT_Load_Char(face, ch, FT_LOAD_DEFAULT) == 0) width += face->glyph->advance.x;
    }
    const double wpx = width / 64.0;
    int pen_x = int(std::lround(align == Left ? cx : align == Centre ? cx - wpx / 2 : cx - wpx));
    int asc = int(face->size->metrics.ascender >> 6), desc = int(-face->size->metrics.descender >> 6);
    int baseline = int(std::lround(cy + (asc - desc) / 2.0));
    for (unsigned char ch : s) {
      if (FT_Load_Char(face, ch, FT_LOAD_RENDER) != 0) continue;
      const FT_GlyphSlot g = face->glyph;
      blit(g->bitmap, pen_x + g->bitmap_left, baseline - g->bitmap_top, c);
      pen_x += int(g->advance.x >> 6);
    }
#endif
  }

 private:
#ifdef RCLL_RENDER_FREETYPE
  void blit(const FT_Bitmap& bm, int x0, int y0, Rgb c) {
    for (unsigned row = 0; row < bm.rows; ++row) {
      int y = y0 + int(row);
      if (y < 0 || y >= h_) continue;
      for (unsigned col = 0; col < bm.width; ++col) {
        int x = x0 + int(col);
        if (x < 0 || x >= w_) continue;
        unsigned a = bm.buffer[row * bm.pitch + col];
        if (a == 0) continue;
        uint8_t* p = &px_[(size_t(y) * w_ + x) * 4];
        p[0] = uint8_t((c.r * a + p[0] * (255 - a) + 127) / 255);
        p[1] = uint8_t((c.g * a + p[1] * (255 - a) + 127) / 255);
        p[2] = uint8_t((c.b * a + p[2] * (255 - a) + 127) / 255);
      }
    }
  }
#endif
  std::vector<uint8_t>& px_;
  int w_, h_;
};

// One OSMesa context with its bottom-up RGBA buffer; reused for every frame of a log.
class Canvas {
 public:
  explicit Canvas(const FrameOptions& o) : opts_(o) {
    if (o.width <= 0 || o.height <= kHeaderPx)
      throw std::runtime_error("render: frame size " + std::to_string(o.width) + "x" +
                               std::to_string(o.height) + " is too small");
    buf_.resize(size_t(o.width) * o.height * 4);
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (!ctx_) throw std::runtime_error("render: OSMesaCreateContextExt failed");
    if (!OSMesaMakeCurrent(ctx_, buf_.data(), GL_UNSIGNED_BYTE, o.width, o.height)) {
      OSMesaDestroyContext(ctx_);
      throw std::runtime_error("render: OSMesaMakeCurrent failed");
    }
  }
  ~Canvas() { OSMesaDestroyContext(ctx_); }
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  std::vector<uint8_t> draw(const domain::FieldLayout& layout, const rcll::world_state_t& ws,
                            const rcll::game_state_t* gs);

 private:
  // Pixel-space primitives (top-down pixel coordinates).
  void color(Rgb c) { glColor3ub(c.r, c.g, c.b); }
  void rect(double x0, double y0, double x1, double y1, Rgb c) {
    color(c);
    glBegin(GL_QUADS);
    glVertex2d(x0, y0);
    glVertex2d(x1, y0);
    glVertex2d(x1, y1);
    glVertex2d(x0, y1);
    glEnd();
  }
  // World-space primitives (metres).
  void quad_w(const double (&xy)[8], Rgb c) {
    color(c);
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; ++i) glVertex2d(v_.px(xy[2 * i]), v_.py(xy[2 * i + 1]));
    glEnd();
  }
  void loop_w(const double (&xy)[8], Rgb c) {
    color(c);
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 4; ++i) glVertex2d(v_.px(xy[2 * i]), v_.py(xy[2 * i + 1]));
    glEnd();
  }
  void disc_w(double x, double y, double r, Rgb c) {
    color(c);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2d(v_.px(x), v_.py(y));
    for (int i = 0; i <= kCircleSegments; ++i) {
      double a = 2 * kPi * i / kCircleSegments;
      glVertex2d(v_.px(x + r * std::cos(a)), v_.py(y + r * std::sin(a)));
    }
    glEnd();
  }
  void circle_w(double x, double y, double r, Rgb c) {
    color(c);
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < kCircleSegments; ++i) {
      double a = 2 * kPi * i / kCircleSegments;
      glVertex2d(v_.px(x + r * std::cos(a)), v_.py(y + r * std::sin(a)));
    }
    glEnd();
  }
  void thick_line_w(double xa, double ya, double xb, double yb, double width_m, Rgb c) {
    double dx = xb - xa, dy = yb - ya, len = std::hypot(dx, dy);
    if (len <= 0) return;
    double nx = -dy / len * width_m / 2, ny = dx / len * width_m / 2;
    const double q[8] = {xa + nx, ya + ny, xb + nx, yb + ny, xb - nx, yb - ny, xa - nx, ya - ny};
    quad_w(q, c);
  }

  // Label sizes follow the field scale (the sizes given are for the default 85 px/m).
  int label_px(int at_default) const {
    return std::max(7, int(std::lround(at_default * v_.scale / 85.0)));
  }
  void draw_field();
  void draw_machine(const domain::MachinePlacement& m, const rcll::mps_state_t* st);
  void draw_piece(const rcll::workpiece_t& w, double x, double y);
  void draw_robot(const rcll::robot_state_t& r, const rcll::workpiece_t* held);

  FrameOptions opts_;
  FieldView v_;
  std::vector<uint8_t> buf_;
  OSMesaContext ctx_ = nullptr;
  struct Label {
    std::string text;
    double x, y;
    int size;
    Rgb color;
    bool bold;
  };
  std::vector<Label> labels_;
};

void Canvas::draw_field() {
  const double H = domain::kFieldHalfWidth, Y = domain::kFieldHeight;
  // Halves' tint.
  rect(v_.px(0), v_.py(Y), v_.px(H), v_.py(0), kFloorCyan);
  rect(v_.px(-H), v_.py(Y), v_.px(0), v_.py(0), kFloorMagenta);
  // Insertion areas: zones 51, 61, 71 of both halves.
  rect(v_.px(4), v_.py(1), v_.px(H), v_.py(0), kInsertion);
  rect(v_.px(-H), v_.py(1), v_.px(-4), v_.py(0), kInsertion);
  // 1 m zone grid, one pixel wide lines.
  for (int i = -6; i <= 6; ++i) {
    double x = std::floor(v_.px(i));
    rect(x, v_.py(Y), x + 1, v_.py(0), i == 0 ? darker(kGrid, 0.7) : kGrid);
  }
  for (int j = 1; j < 8; ++j) {
    double y = std::floor(v_.py(j));
    rect(v_.px(-H), y, v_.px(H), y + 1, kGrid);
  }
  // Insertion area border and walls.
  for (double sx : {1.0, -1.0}) {
    double x = std::floor(v_.px(4 * sx)), y = std::floor(v_.py(1));
    rect(x - 1, y, x + 1, v_.py(0), darker(kGrid, 0.6));
    rect(std::min(v_.px(4 * sx), v_.px(H * sx)), y - 1, std::max(v_.px(4 * sx), v_.px(H * sx)),
         y + 1, darker(kGrid, 0.6));
  }
  double l = v_.px(-H), r = v_.px(H), t = v_.py(Y), b = v_.py(0);
  rect(l - 3, t - 3, r + 3, t, kWall);
  rect(l - 3, b, r + 3, b + 3, kWall);
  rect(l - 3, t, l, b, kWall);
  rect(r, t, r + 3, b, kWall);
}

void Canvas::draw_machine(const domain::MachinePlacement& m, const rcll::mps_state_t* st) {
  const domain::Pose2 p = domain::machine_pose(m.zone, m.rotation);
  const double ux = std::cos(p.ori), uy = std::sin(p.ori);  // towards the input face
  const double vx = -uy, vy = ux;                            // across the machine
  const double d = domain::kMachineDepth / 2, w = domain::kMachineWidth / 2;
  auto pt = [&](double a, double b, double* out) {
    out[0] = p.x + a * ux + b * vx;
    out[1] = p.y + a * uy + b * vy;
  };
  auto box = [&](double a0, double a1, double b0, double b1, double (&q)[8]) {
    pt(a0, b0, q);
    pt(a1, b0, q + 2);
    pt(a1, b1, q + 4);
    pt(a0, b1, q + 6);
  };
  const Rgb tc = team_color(m.name.rfind("M-", 0) == 0 ? 1 : 0);
  double body[8], edge[8];
  box(-d, d, -w, w, body);
  quad_w(body, tc);
  // The input side: a dark strip along the input face and a triangle pointing out of it.
  box(d - 0.06, d, -w, w, edge);
  quad_w(edge, darker(tc));
  double tri[6];
  pt(d + 0.13, 0, tri);
  pt(d, -0.11, tri + 2);
  pt(d, 0.11, tri + 4);
  color(darker(tc));
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 3; ++i) glVertex2d(v_.px(tri[2 * i]), v_.py(tri[2 * i + 1]));
  glEnd();
  loop_w(body, kOutline);
  // Signal lights (red, yellow, green across the output half).
  if (st) {
    const int8_t states[3] = {st->light_red, st->light_yellow, st->light_green};
    for (int i = 0; i < 3; ++i) {
      double c[2];
      pt(-0.09, 0.2 * (1 - i), c);
      disc_w(c[0], c[1], 0.05, kOutline);
      disc_w(c[0], c[1], 0.04, light_rgb(i, states[i]));
      if (states[i] == 2) disc_w(c[0], c[1], 0.015, kWhite);  // blinking
    }
  }
  if (opts_.labels) {
    labels_.push_back({m.name, v_.px(p.x), v_.py(p.y) + 0.44 * v_.scale, label_px(13), kLabelText,
                       true});
  }
}

void Canvas::draw_piece(const rcll::workpiece_t& wp, double x, double y) {
  const double R = kPieceRadius;
  disc_w(x, y, R + 0.012, kOutline);
  disc_w(x, y, R, base_rgb(wp.base_color));
  // Rings as concentric bands (first mounted outermost), the cap as the centre dot.
  const int n = std::min<int>(wp.nrings, int(wp.ring_colors.size()));
  for (int i = 0; i < n; ++i) {
    double r = R * (0.8 - 0.17 * i);
    disc_w(x, y, r, ring_rgb(wp.ring_colors[i]));
    disc_w(x, y, r - R * 0.11, base_rgb(wp.base_color));
  }
  if (wp.cap_color != 0) {
    disc_w(x, y, R * 0.34, kOutline);
    disc_w(x, y, R * 0.28, cap_rgb(wp.cap_color));
  }
}

void Canvas::draw_robot(const rcll::robot_state_t& r, const rcll::workpiece_t* held) {
  const Rgb tc = team_color(r.team);
  const double ux = std::cos(r.ori), uy = std::sin(r.ori);
  disc_w(r.x, r.y, kRobotRadius + 0.02, r.active ? kOutline : tc);
  disc_w(r.x, r.y, kRobotRadius, r.active ? tc : kInactive);
  thick_line_w(r.x + 0.09 * ux, r.y + 0.09 * uy, r.x + kRobotRadius * ux, r.y + kRobotRadius * uy,
               0.035, kWhite);
  if (held) {
    double d = kRobotRadius + 0.03;
    draw_piece(*held, r.x + d * ux, r.y + d * uy);
  } else if (r.holding != 0) {
    rcll::workpiece_t unknown{};
    unknown.id = r.holding;
    unknown.base_color = int8_t(domain::base_of_barcode(r.holding));
    unknown.nrings = 0;
    unknown.cap_color = 0;
    double d = kRobotRadius + 0.03;
    draw_piece(unknown, r.x + d * ux, r.y + d * uy);
  }
  if (opts_.labels) {
    // The number sits behind the centre, so the heading line stays readable.
    labels_.push_back({std::to_string(r.robot), v_.px(r.x - 0.07 * ux), v_.py(r.y - 0.07 * uy),
                       label_px(15), kWhite, true});
  }
}

std::vector<uint8_t> Canvas::draw(const domain::FieldLayout& layout, const rcll::world_state_t& ws,
                                  const rcll::game_state_t* gs) {
  const int W = opts_.width, Hh = opts_.height;
  if (!OSMesaMakeCurrent(ctx_, buf_.data(), GL_UNSIGNED_BYTE, W, Hh))
    throw std::runtime_error("render: OSMesaMakeCurrent failed");
  v_ = field_view(opts_);
  labels_.clear();
  glViewport(0, 0, W, Hh);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, Hh, 0, -1, 1);  // top-down pixel coordinates
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_POLYGON_SMOOTH);
  glLineWidth(1.0f);
  glClearColor(kBackground.r / 255.f, kBackground.g / 255.f, kBackground.b / 255.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);

  draw_field();

  std::map<std::string, const rcll::mps_state_t*> states;
  for (const auto& m : ws.machines) states[m.name] = &m;
  for (const auto& m : layout.machines) {
    auto it = states.find(m.name);
    draw_machine(m, it == states.end() ? nullptr : it->second);
  }

  std::map<int32_t, const rcll::workpiece_t*> pieces;
  for (const auto& w : ws.workpieces) pieces[w.id] = &w;
  for (const auto& w : ws.workpieces) {
    using W_ = rcll::workpiece_t;
    if (w.at == W_::AT_NONE || w.at == W_::AT_DISCARDED || w.at == W_::AT_DELIVERED ||
        w.at == W_::AT_GRIPPER)
      continue;
    draw_piece(w, w.x, w.y);
  }
  for (const auto& r : ws.robots) {
    auto it = r.holding ? pieces.find(r.holding) : pieces.end();
    draw_robot(r, it == pieces.end() ? nullptr : it->second);
  }
  glFinish();

  // OSMesa rows are bottom-up: flip into a top-row-first copy.
  std::vector<uint8_t> out(buf_.size());
  const size_t row = size_t(W) * 4;
  for (int y = 0; y < Hh; ++y)
    std::copy_n(&buf_[size_t(Hh - 1 - y) * row], row, &out[size_t(y) * row]);
  for (size_t i = 3; i < out.size(); i += 4) out[i] = 255;

  if (opts_.labels) {
    TextPainter text(out, W, Hh);
    for (const auto& l : labels_) text.draw(l.text, l.x, l.y, l.size, l.color, l.bold);
    char head[256];
    const double hf = std::min(1.0, W / 1280.0);  // narrow frames get a smaller header
    const int small = std::max(8, int(std::lround(18 * hf))), big = std::max(9, int(std::lround(20 * hf)));
    const double t = ws.time_us / 1e6;
    if (gs) {
      int gt = int(std::floor(gs->game_time));
      std::snprintf(head, sizeof head, "%s %s%s  %02d:%02d    sim %.1f s", phase_name(gs->phase),
                    state_name(gs->state), gs->overtime ? " OVERTIME" : "", gt / 60, gt % 60, t);
      text.draw(head, 16 * hf, kHeaderPx / 2.0, small, kHeaderText, false, TextPainter::Left);
      // Score as the field is seen: magenta (x < 0) on the left, cyan on the right.
      std::string cyan = gs->team_cyan.empty() ? "CYAN" : gs->team_cyan;
      std::string mag = gs->team_magenta.empty() ? "MAGENTA" : gs->team_magenta;
      const double cx = W * 0.75, cy = kHeaderPx / 2.0;
      text.draw(mag + "  " + std::to_string(gs->points_magenta), cx - 10 * hf, cy, big,
                Rgb{255, 110, 210}, true, TextPainter::Right);
      text.draw(":", cx, cy, big, kHeaderText, true);
      text.draw(std::to_string(gs->points_cyan) + "  " + cyan, cx + 10 * hf, cy, big,
                Rgb{90, 220, 250}, true, TextPainter::Left);
    } else {
      std::snprintf(head, sizeof head, "sim %.1f s", t);
      text.draw(head, 16 * hf, kHeaderPx / 2.0, small, kHeaderText, false, TextPainter::Left);
    }
  }
  return out;
}

std::string fs_error(const std::string& what, const std::string& path) {
  return "render: " + what + " '" + path + "'";
}

// Reads a log once, calling `frame(ws, gs, k)` whenever the k-th wanted time (given by
// `time_of(k)`, increasing) is reached, with the last WORLD_STATE at or before it.
// Open-ended (replay): at the end of the log only times up to the last WORLD_STATE are drawn.
template <class TimeOf, class Frame>
int walk_log(const std::string& log_path, TimeOf time_of, size_t nwanted, bool open_ended,
             Frame frame) {
  if (!std::filesystem::exists(log_path)) throw std::runtime_error(fs_error("no such log", log_path));
  // bus::LogReader: bounded reading; a truncated or corrupt log names its byte offset.
  bus::LogReader log(log_path);
  bus::LogEvent ev;
  rcll::world_state_t ws;
  rcll::game_state_t gs;
  bool have_ws = false, have_gs = false;
  size_t k = 0;
  int written = 0;
  int64_t last_ws_us = 0;
  auto flush_until = [&](int64_t limit_us) {
    while (k < nwanted) {
      const int64_t t_us = int64_t(std::llround(time_of(k) * 1e6));
      if (t_us >= limit_us) break;
      if (have_ws) {
        frame(ws, have_gs ? &gs : nullptr, k);
        ++written;
      }
      ++k;
    }
  };
  while (k < nwanted) {
    if (!log.next(ev)) {
      if (!log.problem().empty())
        throw std::runtime_error(fs_error(log.problem() + " in", log_path) + " (drawn up to " +
                                 std::to_string(last_ws_us / 1000000.0) + " s)");
      break;
    }
    const bool is_ws = ev.channel == "WORLD_STATE", is_gs = ev.channel == "GAME_STATE";
    if (!is_ws && !is_gs) continue;
    flush_until(ev.timestamp_us);  // wanted times strictly before this event
    if (k >= nwanted) break;
    if (is_ws) {
      if (!bus::decode_message(ws, ev.data))
        throw std::runtime_error(fs_error("bad WORLD_STATE message at byte " + std::to_string(ev.offset) + " (" +
                                          std::to_string(ev.timestamp_us) + " us) in", log_path));
      have_ws = true;
      last_ws_us = ev.timestamp_us;
    } else {
      if (!bus::decode_message(gs, ev.data))
        throw std::runtime_error(fs_error("bad GAME_STATE message at byte " + std::to_string(ev.offset) + " (" +
                                          std::to_string(ev.timestamp_us) + " us) in", log_path));
      have_gs = true;
    }
  }
  // End of the log: every remaining time sees the last state (replays stop at it).
  if (have_ws) flush_until(open_ended ? last_ws_us + 1 : INT64_MAX);
  return written;
}

void ensure_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fs_error("cannot create directory", dir) + ": " + ec.message());
}

}  // namespace

bool text_available() {
#ifdef RCLL_RENDER_FREETYPE
  return fonts().regular != nullptr;
#else
  return false;
#endif
}

FieldView field_view(const FrameOptions& o) {
  const double margin = 20;
  const double avail_w = o.width - 2 * margin, avail_h = o.height - kHeaderPx - 2 * margin;
  FieldView v;
  v.scale = std::max(1.0, std::floor(std::min(avail_w / (2 * domain::kFieldHalfWidth),
                                              avail_h / domain::kFieldHeight)));
  v.x0 = std::floor(o.width / 2.0);
  v.y0 = std::floor(kHeaderPx + (o.height - kHeaderPx) / 2.0 + domain::kFieldHeight * v.scale / 2);
  return v;
}

std::vector<uint8_t> draw_frame(const domain::FieldLayout& layout, const rcll::world_state_t& ws,
                                const rcll::game_state_t* gs, const FrameOptions& opts) {
  Canvas c(opts);
  return c.draw(layout, ws, gs);
}

void write_png(const std::string& path, const std::vector<uint8_t>& rgba, int w, int h) {
  if (w <= 0 || h <= 0 || rgba.size() != size_t(w) * h * 4)
    throw std::runtime_error(fs_error("pixel buffer does not match " + std::to_string(w) + "x" +
                                          std::to_string(h) + " for",
                                      path));
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f) throw std::runtime_error(fs_error("cannot open for writing", path));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error(fs_error("libpng init failed for", path));
  }
  std::vector<png_bytep> rows(h);
  for (int y = 0; y < h; ++y) rows[y] = const_cast<png_bytep>(&rgba[size_t(y) * w * 4]);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(fs_error("libpng failed writing", path));
  }
  png_init_io(png, f.get());
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(f.get()) != 0 || std::ferror(f.get()))
    throw std::runtime_error(fs_error("write error on", path));
}

std::string frame_name(double t_s) {
  char b[64];
  std::snprintf(b, sizeof b, "frame_%06.1f.png", t_s);
  return b;
}

int render_log(const std::string& log_path, const domain::FieldLayout& layout,
               const std::vector<double>& times_s, const std::string& out_dir,
               const FrameOptions& opts) {
  std::vector<double> times = times_s;
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(),
                          [](double a, double b) { return frame_name(a) == frame_name(b); }),
              times.end());
  ensure_dir(out_dir);
  Canvas canvas(opts);
  return walk_log(
      log_path, [&](size_t k) { return times[k]; }, times.size(), false,
      [&](const rcll::world_state_t& ws, const rcll::game_state_t* gs, size_t k) {
        auto px = canvas.draw(layout, ws, gs);
        write_png((std::filesystem::path(out_dir) / frame_name(times[k])).string(), px,
                  opts.width, opts.height);
      });
}

int render_replay(const std::string& log_path, const domain::FieldLayout& layout, double every_s,
                  const std::string& out_dir, const FrameOptions& opts) {
  if (!(every_s > 0)) throw std::runtime_error("render: replay interval must be > 0 s");
  ensure_dir(out_dir);
  Canvas canvas(opts);
  int index = 0;
  return walk_log(
      log_path, [&](size_t k) { return double(k) * every_s; }, size_t(-1), true,
      [&](const rcll::world_state_t& ws, const rcll::game_state_t* gs, size_t) {
        char name[64];
        std::snprintf(name, sizeof name, "replay_%05d.png", index++);
        write_png((std::filesystem::path(out_dir) / name).string(), canvas.draw(layout, ws, gs),
                  opts.width, opts.height);
      });
}

std::string video_command(const std::string& out_dir, double fps) {
  char b[64];
  std::snprintf(b, sizeof b, "%g", fps > 0 ? fps : 10.0);
  const std::string d = "'" + out_dir + "'";
  return std::string("ffmpeg -y -loglevel error -framerate ") + b + " -i " + d +
         "/replay_%05d.png -c:v libx264 -pix_fmt yuv420p -vf pad=ceil(iw/2)*2:ceil(ih/2)*2 " + d +
         "/replay.mp4";
}

}  // namespace rcll::render
