// Where the field's labels go (the canvas's side of label_layout.h): the field's bounds, what
// labels keep clear of (machine bodies, robots), the candidate places of a robot's goal box.
#include <algorithm>
#include <cmath>

#include "domain/field.h"
#include "domain/geometry2d.h"
#include "render/canvas.h"

namespace rcll::render::detail {
namespace {
// Covering a machine's body hides its lights and pieces, but less than covering a label hides
// the label: half the weight.
constexpr double kMachineWeight = 0.5;
constexpr double kRobotWeight = 1.0;
}  // namespace

// Machine labels are placed first, against the machines' bodies and the fixed-width blocks of
// the machine labels before them only: so where they go depends on the layout alone, never on
// the states shown (a replay does not see them jump). Robot labels are then placed against
// what the machine labels really cover, the bodies and the robots.
Box Canvas::field_box() const {
  const double H = domain::kFieldHalfWidth, Y = domain::kFieldHeight;
  return Box{v_.px(-H), v_.py(Y), v_.px(H), v_.py(0)};
}

void Canvas::start_label_layout(const domain::FieldLayout& layout) {
  layout_.reset(field_box());
  placed_labels_.clear();
  machine_boxes_.clear();
  const double d = domain::kMachineDepth / 2, w = domain::kMachineWidth / 2;
  for (const auto& m : layout.machines) {  // each machine's bounding box
    const domain::Pose2 p = domain::machine_pose(m.zone, m.rotation);
    Box b{1e18, 1e18, -1e18, -1e18};
    for (double a : {-d, d})
      for (double c : {-w, w}) {
        const Eigen::Vector2d q = domain::geom::to_field(p, a, c);
        b = Box{std::min(b.x0, v_.px(q.x())), std::min(b.y0, v_.py(q.y())), std::max(b.x1, v_.px(q.x())),
                std::max(b.y1, v_.py(q.y()))};
      }
    machine_boxes_.push_back(b);
    layout_.block(b, kMachineWeight);
  }
}

void Canvas::block_robots(const rcll::world_state_t& ws) {
  layout_.reset(field_box());
  for (const Box& b : machine_boxes_) layout_.block(b, kMachineWeight);
  for (const LabelBox& l : placed_labels_) layout_.add(Box{l.x0, l.y0, l.x1, l.y1});
  const double R = (kRobotRadius + 0.02) * v_.scale;
  for (const auto& r : ws.robots) layout_.block(box_at(v_.px(r.x), v_.py(r.y), 2 * R, 2 * R), kRobotWeight);
  robot_spot_.swap(robot_spot_next_);  // the frame before's places (steady_labels)
  robot_spot_next_.clear();
}

void Canvas::add_label(const std::string& text, const Box& b) {
  layout_.add(b);
  placed_labels_.push_back(LabelBox{text, b.x0, b.y0, b.x1, b.y1});
}

void Canvas::machine_labels(const std::string& name, const std::string& state, Rgb state_color, bool bold, double mx,
                            double my) {
  if (!opts_.labels) return;
  // Where they go is chosen with a state line as wide as "READY-AT-OUTPUT" (the widest that
  // lasts; a prepared operation is longer but brief), not with the state shown, so that a
  // machine's labels do not jump from below to above it during a replay.
  const int nsz = label_px(13), ssz = label_px(11);
  const Face sf = bold ? Face::Bold : Face::Regular;
  const double nw = text_width(name, nsz, Face::Bold), sw = state.empty() ? 0 : text_width(state, ssz, sf);
  const double room = std::max(nw, text_width("READY-AT-OUTPUT", ssz));
  if (room <= 0) return;  // no text (built without FreeType)
  const double bh = nsz * (0.62 + 1.05) + ssz * 0.62, gap = 0.44 * v_.scale - nsz * 0.62;
  const Box at = layout_.choose(room, bh, {{mx, my + gap + bh / 2}, {mx, my - gap - bh / 2}});
  // Each line centred on the machine, moved in only as far as its own text needs.
  const double fx0 = field_box().x0, fx1 = field_box().x1;
  auto centre = [&](double tw) { return tw >= fx1 - fx0 ? fx0 + tw / 2 : std::clamp(mx, fx0 + tw / 2, fx1 - tw / 2); };
  const double ly = at.y0 + nsz * 0.62, nx = centre(nw), sx = centre(sw);
  label(name, nx, ly, nsz, kLabelText, true);
  if (!state.empty()) label(state, sx, ly + nsz * 1.05, ssz, state_color, bold);
  Box used{nx - nw / 2, at.y0, nx + nw / 2, at.y0 + nsz * 1.24};  // what the text covers
  if (!state.empty()) used = Box{std::min(used.x0, sx - sw / 2), at.y0, std::max(used.x1, sx + sw / 2), at.y1};
  layout_.add(at);  // later machines keep clear of the fixed-width block (block_robots swaps in `used`)
  placed_labels_.push_back(LabelBox{name, used.x0, used.y0, used.x1, used.y1});
}

std::vector<Spot> Canvas::robot_label_spots(const rcll::robot_state_t& r, double w, double h) const {
  const double x = v_.px(r.x), y = v_.py(r.y);
  const double R = (kRobotRadius + 0.02) * v_.scale, up = (kRobotRadius + 0.08) * v_.scale;
  const double side = w / 2 - R;  // a box beginning (ending) at the robot's left (right) edge
  return {{x, y - up - h / 2},           {x, y + up + h / 2},            // above, below
          {x + R + 4 + w / 2, y},        {x - R - 4 - w / 2, y},         // right, left
          {x + side, y - up - h / 2},    {x - side, y - up - h / 2},     // above, to the right / left
          {x + side, y + up + h / 2},    {x - side, y + up + h / 2},     // below, to the right / left
          {x, y - up - h * 1.5 - 2},     {x, y + up + h * 1.5 + 2}};     // a line further out
}

void Canvas::robot_label(const rcll::robot_state_t& r, const std::string& text, int size, Rgb fg, Rgb bg, bool bold) {
  if (!opts_.labels || text.empty()) return;
  const double tw = text_width(text, size, bold ? Face::Bold : Face::Regular);
  if (tw <= 0) return;
  const double w = std::ceil(tw) + 6, h = std::ceil(size * 1.24);
  const std::pair<int, int> key{r.team, r.robot};
  int keep = -1;
  if (opts_.steady_labels)
    if (auto it = robot_spot_.find(key); it != robot_spot_.end()) keep = static_cast<int>(it->second);
  std::size_t chosen = 0;
  const Box b = layout_.choose(w, h, robot_label_spots(r, w, h), keep, &chosen);
  if (opts_.steady_labels) robot_spot_next_[key] = chosen;
  add_label(text, b);
  const double x0 = std::floor(b.x0), y0 = std::floor(b.y0);
  // A box a line further out gets a leader line from the robot's edge to the box's nearest point.
  const double x = v_.px(r.x), y = v_.py(r.y), R = (kRobotRadius + 0.02) * v_.scale;
  const double nx = std::clamp(x, x0, x0 + w), ny = std::clamp(y, y0, y0 + h), gap = std::hypot(nx - x, ny - y);
  if (gap > R + 8) line_px(x + (nx - x) * R / gap, y + (ny - y) * R / gap, nx, ny, 1.0, bg);
  rect(x0, y0, x0 + w, y0 + h, bg);
  label(text, x0 + w / 2, y0 + size * 0.62, size, fg, bold);
}

}  // namespace rcll::render::detail
