#pragma once
// Internal to render/: the OSMesa canvas that draws a frame (render.cpp: field, machines,
// workpieces, robots; frame_panel.cpp: side panel, ticker, robot labels, paths; frame_labels.cpp:
// where the field's labels go).
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "render/label_layout.h"
#include "render/render.h"
#include "render/scene.h"
#include "render/text.h"

namespace rcll::render::detail {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRobotRadius = 0.23;  // metres, as a robot is drawn
constexpr Rgb kLabelText{30, 30, 34};  // machine names

inline Rgb darker(Rgb c, double f = 0.55) { return Rgb{uint8_t(c.r * f), uint8_t(c.g * f), uint8_t(c.b * f)}; }
inline Rgb lighter(Rgb c, double f = 0.5) {
  return Rgb{uint8_t(c.r + (255 - c.r) * f), uint8_t(c.g + (255 - c.g) * f), uint8_t(c.b + (255 - c.b) * f)};
}
inline Rgb team_color(int team) { return team == 1 ? kMagenta : kCyan; }
Rgb base_rgb(int c);
Rgb ring_rgb(int c);
Rgb cap_rgb(int c);

/// Where the parts of a frame go (pixels).
struct FrameLayout {
  int panel_x = 0;     // left edge of the side panel (== width: no panel)
  int ticker_y = 0;    // top of the event ticker below the field (== height: none)
};
FrameLayout frame_layout(const FrameOptions& o);

class Canvas {
 public:
  explicit Canvas(const FrameOptions& o);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  /// The frame, RGBA top row first (valid until the next draw).
  const std::vector<uint8_t>& draw(const domain::FieldLayout& layout, const Scene& scene);
  /// Where the last frame's field labels went (label_layout.h), in the order placed.
  const std::vector<LabelBox>& placed_labels() const { return placed_labels_; }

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
  void frame_rect(double x0, double y0, double x1, double y1, Rgb c) {
    rect(x0, y0, x1, y0 + 1, c);
    rect(x0, y1 - 1, x1, y1, c);
    rect(x0, y0, x0 + 1, y1, c);
    rect(x1 - 1, y0, x1, y1, c);
  }
  void disc_px(double x, double y, double r, Rgb c);
  void line_px(double xa, double ya, double xb, double yb, double width, Rgb c);
  // World-space primitives (metres).
  void quad_w(const double (&xy)[8], Rgb c);
  void loop_w(const double (&xy)[8], Rgb c);
  void disc_w(double x, double y, double r, Rgb c);
  void ring_w(double x, double y, double r0, double r1, Rgb c);
  void thick_line_w(double xa, double ya, double xb, double yb, double width_m, Rgb c);

  int label_px(int at_default) const {  // label sizes follow the field scale (given for 85 px/m)
    return std::max(7, int(std::lround(at_default * v_.scale / 85.0)));
  }
  struct Label {
    std::string text;
    double x, y;
    int size;
    Rgb color;
    bool bold;
    Align align = Align::Centre;
  };
  void label(const std::string& text, double x, double y, int size, Rgb c, bool bold, Align a = Align::Centre) {
    if (opts_.labels) labels_.push_back({text, x, y, size, c, bold, a});
  }
  // A robot's label on a filled box (box drawn with GL now, text after read-back): above the
  // robot, or below, beside it or further out where that covers less (layout_, frame_labels.cpp).
  void robot_label(const rcll::robot_state_t& r, const std::string& text, int size, Rgb fg, Rgb bg, bool bold);
  // A machine's name and its state line (empty: none) below the machine at pixel (mx, my), or
  // above it where that covers another machine's labels (frame_labels.cpp).
  void machine_labels(const std::string& name, const std::string& state, Rgb state_color, bool bold, double mx,
                      double my);
  // A label for `text` is at b: later labels keep clear of it (layout_), placed_labels_ has it.
  void add_label(const std::string& text, const Box& b);
  // The field's rectangle in pixels (where labels must stay).
  Box field_box() const;
  // Starts the frame's label layout: the field's bounds, machine bodies blocked (frame_labels.cpp).
  void start_label_layout(const domain::FieldLayout& layout);
  // After the machine labels: what they cover, the bodies and the robots, for the robots' labels.
  void block_robots(const rcll::world_state_t& ws);
  std::vector<Spot> robot_label_spots(const rcll::robot_state_t& r, double w, double h) const;

  void draw_field();
  void draw_machine(const domain::MachinePlacement& m, const rcll::mps_state_t* st, const Scene& sc);
  void draw_piece(const rcll::workpiece_t& w, double x, double y);
  void draw_robot(const rcll::robot_state_t& r, const rcll::workpiece_t* held, const Scene& sc);
  void draw_path(const rcll::robot_state_t& r, const rcll::robot_path_t& p);
  void draw_product_px(double x, double y_bottom, double w, int base, const std::vector<int8_t>& rings, int cap);
  void draw_panel(const Scene& sc);    // frame_panel.cpp
  // Sizes of the side panel: x0 its left edge, s the scale (1 for a 360 px panel), font sizes.
  struct Panel {
    double x0, s, pad;
    int W, H, title, body, small;
  };
  double draw_panel_orders(const Scene& sc, const Panel& p, double y);  // returns the y below
  void draw_panel_robots(const Scene& sc, const Panel& p, double y);
  void draw_ticker(const Scene& sc);   // frame_panel.cpp
  void draw_header_text(TextPainter& t, const Scene& sc);

  FrameOptions opts_;
  FieldView v_;
  FrameLayout fl_;
  std::vector<uint8_t> buf_, out_;
  OSMesaContext ctx_ = nullptr;
  std::vector<Label> labels_;
  LabelLayout layout_;
  std::vector<LabelBox> placed_labels_;
  std::vector<Box> machine_boxes_;  // this frame's machine bodies (their bounding boxes, pixels)
  // FrameOptions::steady_labels: the spot (robot_label_spots index) each robot's goal box took
  // in the frame before, keyed by (team, robot); robots without a box in a frame are dropped.
  std::map<std::pair<int, int>, std::size_t> robot_spot_, robot_spot_next_;
};

}  // namespace rcll::render::detail
