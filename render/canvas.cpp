#include "render/canvas.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

// The canvas's colours and drawing primitives (the frame itself: render.cpp, frame_panel.cpp).
namespace rcll::render {
namespace {
constexpr int kCircleSegments = 48;
}  // namespace

namespace detail {

// Colours by the LCM colour value (1..4); anything else is grey.
Rgb base_rgb(int c) {  // RED, BLACK, SILVER, CLEAR
  static constexpr Rgb kBase[] = {{215, 30, 30}, {35, 35, 35}, {185, 190, 196}, {235, 245, 250}};
  return c >= 1 && c <= 4 ? kBase[c - 1] : Rgb{128, 128, 128};
}
Rgb ring_rgb(int c) {  // BLUE, GREEN, ORANGE, YELLOW
  static constexpr Rgb kRing[] = {{30, 90, 230}, {30, 170, 60}, {250, 140, 0}, {250, 225, 0}};
  return c >= 1 && c <= 4 ? kRing[c - 1] : Rgb{128, 128, 128};
}
Rgb cap_rgb(int c) { return c == 1 ? Rgb{10, 10, 10} : Rgb{120, 120, 120}; }

FrameLayout frame_layout(const FrameOptions& o) {
  FrameLayout f;
  f.panel_x = o.width;
  f.ticker_y = o.height;
  if (o.panel) {
    f.panel_x = o.width - std::clamp(int(o.width * 0.28), 120, 420);
    f.ticker_y = o.height - std::clamp(int((o.height - kHeaderPx) * 0.18), 40, 160);
  }
  return f;
}

Canvas::Canvas(const FrameOptions& o) : opts_(o) {
  if (o.width <= 0 || o.height <= kHeaderPx + 40)
    throw std::runtime_error("render: frame size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                             " is too small");
  buf_.resize(size_t(o.width) * o.height * 4);
  ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!ctx_) throw std::runtime_error("render: OSMesaCreateContextExt failed");
  if (!OSMesaMakeCurrent(ctx_, buf_.data(), GL_UNSIGNED_BYTE, o.width, o.height)) {
    OSMesaDestroyContext(ctx_);
    throw std::runtime_error("render: OSMesaMakeCurrent failed");
  }
}

Canvas::~Canvas() { OSMesaDestroyContext(ctx_); }

void Canvas::disc_px(double x, double y, double r, Rgb c) {
  color(c);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(x, y);
  const int n = r < 4 ? 12 : 24;
  for (int i = 0; i <= n; ++i) {
    double a = 2 * kPi * i / n;
    glVertex2d(x + r * std::cos(a), y + r * std::sin(a));
  }
  glEnd();
}

void Canvas::line_px(double xa, double ya, double xb, double yb, double width, Rgb c) {
  double dx = xb - xa, dy = yb - ya, len = std::hypot(dx, dy);
  if (len <= 0) return;
  double nx = -dy / len * width / 2, ny = dx / len * width / 2;
  color(c);
  glBegin(GL_QUADS);
  glVertex2d(xa + nx, ya + ny);
  glVertex2d(xb + nx, yb + ny);
  glVertex2d(xb - nx, yb - ny);
  glVertex2d(xa - nx, ya - ny);
  glEnd();
}

void Canvas::quad_w(const double (&xy)[8], Rgb c) {
  color(c);
  glBegin(GL_QUADS);
  for (int i = 0; i < 4; ++i) glVertex2d(v_.px(xy[2 * i]), v_.py(xy[2 * i + 1]));
  glEnd();
}
void Canvas::loop_w(const double (&xy)[8], Rgb c) {
  color(c);
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < 4; ++i) glVertex2d(v_.px(xy[2 * i]), v_.py(xy[2 * i + 1]));
  glEnd();
}
void Canvas::disc_w(double x, double y, double r, Rgb c) {
  color(c);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(v_.px(x), v_.py(y));
  for (int i = 0; i <= kCircleSegments; ++i) {
    double a = 2 * kPi * i / kCircleSegments;
    glVertex2d(v_.px(x + r * std::cos(a)), v_.py(y + r * std::sin(a)));
  }
  glEnd();
}
void Canvas::ring_w(double x, double y, double r0, double r1, Rgb c) {
  color(c);
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= kCircleSegments; ++i) {
    double a = 2 * kPi * i / kCircleSegments;
    glVertex2d(v_.px(x + r0 * std::cos(a)), v_.py(y + r0 * std::sin(a)));
    glVertex2d(v_.px(x + r1 * std::cos(a)), v_.py(y + r1 * std::sin(a)));
  }
  glEnd();
}
void Canvas::thick_line_w(double xa, double ya, double xb, double yb, double width_m, Rgb c) {
  double dx = xb - xa, dy = yb - ya, len = std::hypot(dx, dy);
  if (len <= 0) return;
  double nx = -dy / len * width_m / 2, ny = dx / len * width_m / 2;
  const double q[8] = {xa + nx, ya + ny, xb + nx, yb + ny, xb - nx, yb - ny, xa - nx, ya - ny};
  quad_w(q, c);
}

}  // namespace detail
}  // namespace rcll::render
