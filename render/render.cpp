#include "render/render.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

#include "bus/channels.h"
#include "domain/field.h"
#include "domain/geometry2d.h"
#include "render/canvas.h"
#include "render/log_reader.h"
#include "render/scene.h"
#include "render/text.h"

namespace rcll::render {
const char* version() { return "2.0"; }

using namespace detail;

namespace {

constexpr double kPieceRadius = 0.085;   // metres (drawn larger than life to stay visible)

constexpr Rgb kGrid{196, 202, 208};
constexpr Rgb kZoneText{150, 156, 166};
constexpr Rgb kWall{20, 20, 24};
constexpr Rgb kInsertion{236, 234, 212};
constexpr Rgb kOutline{20, 20, 24};
constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kInactive{150, 150, 150};
constexpr Rgb kHeaderText{240, 240, 240};
constexpr Rgb kOutOfOrder{230, 20, 20};

Rgb light_rgb(int which, int state) {  // which: 0 red, 1 yellow, 2 green
  static const Rgb on[3] = {{255, 40, 40}, {255, 215, 0}, {40, 220, 70}};
  static const Rgb off[3] = {{80, 30, 30}, {80, 75, 25}, {25, 75, 35}};
  return state == 0 ? off[which] : on[which];
}

Rgb state_rgb(const std::string& s) {
  if (s == "BROKEN") return {210, 20, 20};
  if (s == "DOWN") return {200, 110, 0};
  if (s == "PREPARED" || s == "PROCESSING" || s == "PROCESSED") return {20, 110, 40};
  if (s == "READY-AT-OUTPUT") return {20, 70, 180};
  return {70, 70, 76};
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

}  // namespace

namespace detail {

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
    rect(std::min(v_.px(4 * sx), v_.px(H * sx)), y - 1, std::max(v_.px(4 * sx), v_.px(H * sx)), y + 1,
         darker(kGrid, 0.6));
  }
  double l = v_.px(-H), r = v_.px(H), t = v_.py(Y), b = v_.py(0);
  rect(l - 3, t - 3, r + 3, t, kWall);
  rect(l - 3, b, r + 3, b + 3, kWall);
  rect(l - 3, t, l, b, kWall);
  rect(r, t, r + 3, b, kWall);
  // Zone names in the top-left corner of each zone (C_Z11 .. M_Z78).
  if (v_.scale >= 40) {
    const int sz = std::max(7, int(std::lround(v_.scale / 8.5)));
    for (int half = 0; half < 2; ++half)
      for (int zx = 1; zx <= 7; ++zx)
        for (int zy = 1; zy <= 8; ++zy) {
          const double x_in = half == 0 ? zx - 1 : -zx;  // left edge of the zone, metres
          char name[16];
          std::snprintf(name, sizeof name, "%c_Z%d%d", half == 0 ? 'C' : 'M', zx, zy);
          label(name, v_.px(x_in) + 3, v_.py(zy) + sz * 0.75, sz, kZoneText, false, Align::Left);
        }
  }
}

void Canvas::draw_machine(const domain::MachinePlacement& m, const rcll::mps_state_t* st, const Scene& sc) {
  const domain::Pose2 p = domain::machine_pose(m.zone, m.rotation);
  const double d = domain::kMachineDepth / 2, w = domain::kMachineWidth / 2;
  auto pt = [&](double a, double b, double* out) {  // a towards the input face, b across the machine
    const Eigen::Vector2d q = domain::geom::to_field(p, a, b);
    out[0] = q.x();
    out[1] = q.y();
  };
  auto box = [&](double a0, double a1, double b0, double b1, double (&q)[8]) {
    pt(a0, b0, q);
    pt(a1, b0, q + 2);
    pt(a1, b1, q + 4);
    pt(a0, b1, q + 6);
  };
  const Rgb tc = team_color(m.name.rfind("M-", 0) == 0 ? 1 : 0);
  auto mi = sc.machines.find(m.name);
  const std::string state = mi == sc.machines.end() ? "" : mi->second.state;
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
  if (state == "BROKEN") {  // a red cross over a broken machine
    double a[8];
    box(-d, d, -w, w, a);
    thick_line_w(a[0], a[1], a[4], a[5], 0.05, kOutOfOrder);
    thick_line_w(a[2], a[3], a[6], a[7], 0.05, kOutOfOrder);
  }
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
  std::string text = state;
  auto pi = sc.prepared.find(m.name);
  if (pi != sc.prepared.end() && (state == "PREPARED" || state == "PROCESSING")) text += " " + pi->second;
  machine_labels(m.name, text, state_rgb(state), state == "BROKEN", v_.px(p.x), v_.py(p.y));
}

void Canvas::draw_piece(const rcll::workpiece_t& wp, double x, double y) {
  const double R = kPieceRadius;
  disc_w(x, y, R + 0.012, kOutline);
  disc_w(x, y, R, base_rgb(wp.base_color));
  // Rings as concentric bands (first mounted outermost), the cap as the centre dot.
  const int n = std::min<int>(wp.nrings, int(wp.ring_colors.size()));
  for (int i = 0; i < n; ++i) {
    double r = R * (0.8 - 0.17 * i);
    ring_w(x, y, r - R * 0.11, r, ring_rgb(wp.ring_colors[i]));
  }
  if (wp.cap_color != 0) {
    disc_w(x, y, R * 0.34, kOutline);
    disc_w(x, y, R * 0.28, cap_rgb(wp.cap_color));
  }
}

void Canvas::draw_path(const rcll::robot_state_t& r, const rcll::robot_path_t& p) {
  const int n = std::min<int>({p.npoints, int(p.x.size()), int(p.y.size())});
  if (n <= 0) return;
  // Start from the segment nearest to the robot: the part already driven is not drawn.
  int first = 0;
  double best = 1e18;
  const Eigen::Vector2d at(r.x, r.y);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a = i == 0 ? at : Eigen::Vector2d(p.x[i - 1], p.y[i - 1]);
    const Eigen::Vector2d ab = Eigen::Vector2d(p.x[i], p.y[i]) - a;
    const double l2 = ab.squaredNorm();
    const double u = l2 > 0 ? std::clamp((at - a).dot(ab) / l2, 0.0, 1.0) : 0;  // nearest point on the segment
    const double d = domain::geom::distance(a + u * ab, at);
    if (d < best - 1e-9) {
      best = d;
      first = i;
    }
  }
  const Rgb c = darker(team_color(r.team), 0.75);
  double ax = r.x, ay = r.y;
  for (int i = first; i < n; ++i) {
    line_px(v_.px(ax), v_.py(ay), v_.px(p.x[i]), v_.py(p.y[i]), 2.0, c);
    if (i + 1 < n) disc_px(v_.px(p.x[i]), v_.py(p.y[i]), 2.5, c);
    ax = p.x[i];
    ay = p.y[i];
  }
  // The goal: a small ring.
  const double gx = v_.px(p.x[n - 1]), gy = v_.py(p.y[n - 1]);
  disc_px(gx, gy, 5.5, c);
  disc_px(gx, gy, 3.0, kWhite);
}

void Canvas::draw_robot(const rcll::robot_state_t& r, const rcll::workpiece_t* held, const Scene& sc) {
  const Rgb tc = team_color(r.team);
  const domain::Pose2 pose{r.x, r.y, r.ori};
  const Eigen::Vector2d nose = domain::geom::ahead(pose, 0.09), front = domain::geom::ahead(pose, kRobotRadius);
  const Eigen::Vector2d grip = domain::geom::ahead(pose, kRobotRadius + 0.03);  // a held piece
  auto ri = sc.robot_info.find({r.team, r.robot});
  const bool maintenance = ri != sc.robot_info.end() && ri->second.state != rcll::robot_t::ACTIVE;
  const bool out = !r.active || maintenance;
  disc_w(r.x, r.y, kRobotRadius + 0.02, r.active ? kOutline : tc);
  disc_w(r.x, r.y, kRobotRadius, r.active ? tc : kInactive);
  thick_line_w(nose.x(), nose.y(), front.x(), front.y(), 0.035, kWhite);
  if (held) {
    draw_piece(*held, grip.x(), grip.y());
  } else if (r.holding != 0) {
    rcll::workpiece_t unknown{};
    unknown.id = r.holding;
    unknown.base_color = int8_t(domain::base_of_barcode(r.holding));
    unknown.nrings = 0;
    unknown.cap_color = 0;
    draw_piece(unknown, grip.x(), grip.y());
  }
  if (out) {  // out of order: a red ring and a red cross
    ring_w(r.x, r.y, kRobotRadius + 0.03, kRobotRadius + 0.08, kOutOfOrder);
    const double k = kRobotRadius * 0.7;
    thick_line_w(r.x - k, r.y - k, r.x + k, r.y + k, 0.05, kOutOfOrder);
    thick_line_w(r.x - k, r.y + k, r.x + k, r.y - k, 0.05, kOutOfOrder);
  }
  // The number sits behind the centre, so the heading line stays readable.
  const Eigen::Vector2d behind = domain::geom::ahead(pose, -0.07);
  label(std::to_string(r.robot), v_.px(behind.x()), v_.py(behind.y()), label_px(15), kWhite, true);
  // Goal and action above the robot (or below or beside it, where another label is).
  const int sz = label_px(11);
  if (out) {
    robot_label(r, maintenance ? "OUT: MAINTENANCE" : "OUT OF ORDER", sz, kWhite, kOutOfOrder, true);
    return;
  }
  auto vi = sc.views.find({r.team, r.robot});
  if (vi != sc.views.end() && !vi->second.goal_class.empty()) {
    std::string t = vi->second.goal_class;
    if (!vi->second.action.empty()) t += ": " + vi->second.action;
    robot_label(r, t, sz, kWhite, darker(tc, 0.6), false);
  }
}

const std::vector<uint8_t>& Canvas::draw(const domain::FieldLayout& layout, const Scene& sc) {
  const int W = opts_.width, Hh = opts_.height;
  if (!OSMesaMakeCurrent(ctx_, buf_.data(), GL_UNSIGNED_BYTE, W, Hh))
    throw std::runtime_error("render: OSMesaMakeCurrent failed");
  v_ = field_view(opts_);
  fl_ = frame_layout(opts_);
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

  const rcll::world_state_t& ws = sc.ws;
  draw_field();

  start_label_layout(layout);
  std::map<std::string, const rcll::mps_state_t*> states;
  for (const auto& m : ws.machines) states[m.name] = &m;
  for (const auto& m : layout.machines) {
    auto it = states.find(m.name);
    draw_machine(m, it == states.end() ? nullptr : it->second, sc);
  }

  std::map<int32_t, const rcll::workpiece_t*> pieces;
  for (const auto& w : ws.workpieces) pieces[w.id] = &w;
  for (const auto& w : ws.workpieces) {
    using W_ = rcll::workpiece_t;
    if (w.at == W_::AT_NONE || w.at == W_::AT_DISCARDED || w.at == W_::AT_DELIVERED || w.at == W_::AT_GRIPPER)
      continue;
    draw_piece(w, w.x, w.y);
  }
  for (const auto& r : ws.robots) {
    auto pit = sc.paths.find({r.team, r.robot});
    if (pit != sc.paths.end() && r.active) draw_path(r, pit->second);
  }
  block_robots(ws);
  for (const auto& r : ws.robots) {
    auto it = r.holding ? pieces.find(r.holding) : pieces.end();
    draw_robot(r, it == pieces.end() ? nullptr : it->second, sc);
  }
  if (opts_.panel) {
    draw_panel(sc);
    draw_ticker(sc);
  }
  glFinish();

  // OSMesa rows are bottom-up: flip into a top-row-first copy.
  std::vector<uint8_t>& out = out_;
  out.resize(buf_.size());
  const size_t row = size_t(W) * 4;
  for (int y = 0; y < Hh; ++y) std::copy_n(&buf_[size_t(Hh - 1 - y) * row], row, &out[size_t(y) * row]);
  for (size_t i = 3; i < out.size(); i += 4) out[i] = 255;

  if (opts_.labels) {
    TextPainter text(out, W, Hh);
    for (const auto& l : labels_)
      text.draw(l.text, l.x, l.y, l.size, l.color, l.bold ? Face::Bold : Face::Regular, l.align);
    draw_header_text(text, sc);
  }
  return out;
}

void Canvas::draw_header_text(TextPainter& text, const Scene& sc) {
  const int W = opts_.width;
  char head[256];
  const double hf = std::min(1.0, W / 1280.0);  // narrow frames get a smaller header
  const int small = std::max(8, int(std::lround(18 * hf))), big = std::max(9, int(std::lround(20 * hf)));
  const double t = sc.ws.time_us / 1e6;
  if (sc.have_gs) {
    const rcll::game_state_t* gs = &sc.gs;
    int gt = int(std::floor(gs->game_time));
    std::snprintf(head, sizeof head, "%s %s%s  %02d:%02d    sim %.1f s", phase_name(gs->phase), state_name(gs->state),
                  gs->overtime ? " OVERTIME" : "", gt / 60, gt % 60, t);
    text.draw(head, 16 * hf, kHeaderPx / 2.0, small, kHeaderText, Face::Regular, Align::Left);
    // Score as the field is seen: magenta (x < 0) on the left, cyan on the right.
    std::string cyan = gs->team_cyan.empty() ? "CYAN" : gs->team_cyan;
    std::string mag = gs->team_magenta.empty() ? "MAGENTA" : gs->team_magenta;
    const double cx = W * 0.75, cy = kHeaderPx / 2.0;
    text.draw(mag + "  " + std::to_string(gs->points_magenta), cx - 10 * hf, cy, big, Rgb{255, 110, 210}, Face::Bold,
              Align::Right);
    text.draw(":", cx, cy, big, kHeaderText, Face::Bold, Align::Centre);
    text.draw(std::to_string(gs->points_cyan) + "  " + cyan, cx + 10 * hf, cy, big, Rgb{90, 220, 250}, Face::Bold,
              Align::Left);
  } else {
    std::snprintf(head, sizeof head, "sim %.1f s", t);
    text.draw(head, 16 * hf, kHeaderPx / 2.0, small, kHeaderText, Face::Regular, Align::Left);
  }
}

}  // namespace detail

namespace {

std::string fs_error(const std::string& what, const std::string& path) {
  return "render: " + what + " '" + path + "'";
}

void ensure_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fs_error("cannot create directory", dir) + ": " + ec.message());
}

// Reads a log once, calling `frame(scene, k)` whenever the k-th wanted time (time_of(k),
// increasing) is reached, with the scene as of the last WORLD_STATE at or before it.
// Open-ended (replay): at the end of the log only times up to the last WORLD_STATE are drawn.
// A damaged log: the frames before the damage are drawn, then the LogError is rethrown.
template <class TimeOf, class Frame>
int walk_log(const std::string& log_path, TimeOf time_of, size_t nwanted, bool open_ended, Frame frame) {
  Scene sc;
  size_t k = 0;
  int written = 0;
  int64_t last_ws_us = 0;
  auto flush_until = [&](int64_t limit_us) {
    while (k < nwanted) {
      const double tk = time_of(k);
      if (!(tk < 1e15)) { k = nwanted; break; }
      const int64_t t_us = int64_t(std::llround(tk * 1e6));
      if (t_us >= limit_us) break;
      if (sc.have_ws) {
        frame(sc, k);
        ++written;
      }
      ++k;
    }
  };
  // Messages of one tick share a timestamp: a frame at t sees every message of the ticks <= t.
  read_game_log(log_path, [&](const LogRecord& r) {
    flush_until(r.timestamp_us);  // wanted times strictly before this event
    if (k >= nwanted) return false;
    sc.apply(r, log_path);
    if (bus::channel::kWorldState.is(r.channel)) last_ws_us = r.timestamp_us;
    return true;
  });
  if (sc.have_ws) flush_until(open_ended ? last_ws_us + 1 : INT64_MAX);
  return written;
}

}  // namespace

FieldView field_view(const FrameOptions& o) {
  const FrameLayout fl = frame_layout(o);
  const double margin = o.panel ? 16 : 20;
  const double area_w = fl.panel_x, area_h = fl.ticker_y - kHeaderPx;
  const double avail_w = area_w - 2 * margin, avail_h = area_h - 2 * margin;
  FieldView v;
  v.scale = std::max(1.0, std::floor(std::min(avail_w / (2 * domain::kFieldHalfWidth), avail_h / domain::kFieldHeight)));
  v.x0 = std::floor(area_w / 2.0);
  v.y0 = std::floor(kHeaderPx + area_h / 2.0 + domain::kFieldHeight * v.scale / 2);
  return v;
}

std::vector<uint8_t> draw_scene(const domain::FieldLayout& layout, const Scene& scene, const FrameOptions& opts) {
  Canvas c(opts);
  return c.draw(layout, scene);
}

FrameRenderer::FrameRenderer(const FrameOptions& opts) : opts_(opts), canvas_(std::make_unique<Canvas>(opts)) {}
FrameRenderer::~FrameRenderer() = default;
const std::vector<LabelBox>& FrameRenderer::labels() const { return canvas_->placed_labels(); }
const std::vector<uint8_t>& FrameRenderer::draw(const domain::FieldLayout& layout, const Scene& scene) {
  return canvas_->draw(layout, scene);
}

std::vector<uint8_t> draw_frame(const domain::FieldLayout& layout, const rcll::world_state_t& ws,
                                const rcll::game_state_t* gs, const FrameOptions& opts) {
  Scene sc;
  sc.ws = ws;
  sc.have_ws = true;
  if (gs) {
    sc.gs = *gs;
    sc.have_gs = true;
  }
  return draw_scene(layout, sc, opts);
}

void write_png(const std::string& path, const std::vector<uint8_t>& rgba, int w, int h) {
  if (w <= 0 || h <= 0 || rgba.size() != size_t(w) * h * 4)
    throw std::runtime_error(
        fs_error("pixel buffer does not match " + std::to_string(w) + "x" + std::to_string(h) + " for", path));
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f) throw std::runtime_error(fs_error("cannot open for writing", path));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error(fs_error("libpng init failed for", path));
  }
  // Frames are opaque: written as RGB (a quarter less to compress), zlib level 1, no filter.
  std::vector<png_bytep> rows(h);
  for (int y = 0; y < h; ++y) rows[y] = const_cast<png_bytep>(&rgba[size_t(y) * w * 4]);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(fs_error("libpng failed writing", path));
  }
  png_init_io(png, f.get());
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);  // the input rows are RGBA: libpng drops the A
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(f.get()) != 0 || std::ferror(f.get())) throw std::runtime_error(fs_error("write error on", path));
}

std::string frame_name(double t_s) {
  char b[64];
  std::snprintf(b, sizeof b, "frame_%06.1f.png", t_s);
  return b;
}

int render_log(const std::string& log_path, const domain::FieldLayout& layout, const std::vector<double>& times_s,
               const std::string& out_dir, const FrameOptions& opts) {
  std::vector<double> times = times_s;
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(),
                          [](double a, double b) { return frame_name(a) == frame_name(b); }),
              times.end());
  ensure_dir(out_dir);
  Canvas canvas(opts);
  return walk_log(
      log_path, [&](size_t k) { return times[k]; }, times.size(), false, [&](const Scene& sc, size_t k) {
        const auto& px = canvas.draw(layout, sc);
        write_png((std::filesystem::path(out_dir) / frame_name(times[k])).string(), px, opts.width, opts.height);
      });
}

int render_replay(const std::string& log_path, const domain::FieldLayout& layout, const ReplayWindow& w,
                  const std::string& out_dir, const FrameOptions& opts) {
  if (!(w.every_s > 0)) throw std::runtime_error("render: replay interval must be > 0 s");
  if (!(w.from_s >= 0) || !(w.to_s >= w.from_s))
    throw std::runtime_error("render: replay window must have 0 <= from <= to");
  ensure_dir(out_dir);
  FrameOptions steady = opts;
  steady.steady_labels = true;  // a replay is one sequence: goal boxes stay where they were
  Canvas canvas(steady);
  int index = 0;
  const size_t n = w.to_s >= 1e15 ? size_t(-1) : size_t(std::floor((w.to_s - w.from_s) / w.every_s + 1e-9)) + 1;
  return walk_log(
      log_path, [&](size_t k) { return w.from_s + double(k) * w.every_s; }, n, true, [&](const Scene& sc, size_t) {
        char name[64];
        std::snprintf(name, sizeof name, "replay_%05d.png", index++);
        const std::vector<uint8_t>& px = canvas.draw(layout, sc);
        write_png((std::filesystem::path(out_dir) / name).string(), px, opts.width, opts.height);
        if (w.on_frame) w.on_frame(px);
      });
}

int render_replay(const std::string& log_path, const domain::FieldLayout& layout, double every_s,
                  const std::string& out_dir, const FrameOptions& opts) {
  ReplayWindow w;
  w.every_s = every_s;
  return render_replay(log_path, layout, w, out_dir, opts);
}

std::string video_command(const std::string& out_dir, double fps) {
  char b[64];
  std::snprintf(b, sizeof b, "%g", fps > 0 ? fps : 10.0);
  const std::string d = "'" + out_dir + "'";
  return std::string("ffmpeg -y -loglevel error -framerate ") + b + " -i " + d +
         "/replay_%05d.png -c:v libx264 -pix_fmt yuv420p -vf pad=ceil(iw/2)*2:ceil(ih/2)*2 " + d + "/replay.mp4";
}

}  // namespace rcll::render
