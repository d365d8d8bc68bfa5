// The side panel (orders, robots) and the event ticker of a frame.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "domain/types.h"

#include "render/canvas.h"

namespace rcll::render::detail {
namespace {

constexpr Rgb kPanelBg{246, 246, 248};
constexpr Rgb kPanelLine{200, 202, 208};
constexpr Rgb kTitle{30, 30, 34};
constexpr Rgb kText{40, 40, 44};
constexpr Rgb kDim{120, 122, 130};
constexpr Rgb kBarBg{222, 224, 230};
constexpr Rgb kWindowOpen{70, 170, 90};
constexpr Rgb kWindowLater{150, 170, 200};
constexpr Rgb kWindowPast{200, 150, 150};
constexpr Rgb kNow{20, 20, 24};
constexpr Rgb kOut{230, 20, 20};
constexpr Rgb kWhite{255, 255, 255};

// Production seconds at the scene's time (orders' windows are in production seconds).
double production_time(const Scene& sc) {
  if (!sc.have_gs) return 0;
  if (sc.gs.phase == 30) return sc.gs.game_time;
  return sc.gs.phase > 30 ? 1e9 : 0;
}

std::string team_letter(int team) { return team == 1 ? "M" : "C"; }

}  // namespace

// A product as it stands on a conveyor, seen from the side: base, rings, cap.
void Canvas::draw_product_px(double x, double yb, double w, int base, const std::vector<int8_t>& rings, int cap) {
  const double hb = std::round(w * 0.55), hr = std::round(w * 0.22), hc = std::round(w * 0.3);
  double y = yb;
  rect(x - 1, y - hb - 1, x + w + 1, y + 1, kNow);
  rect(x, y - hb, x + w, y, base_rgb(base));
  y -= hb;
  for (int8_t r : rings) {
    rect(x - 1, y - hr - 1, x + w + 1, y, kNow);
    rect(x, y - hr, x + w, y - 1, ring_rgb(r));
    y -= hr;
  }
  if (cap) {
    rect(x + w * 0.1 - 1, y - hc - 1, x + w * 0.9 + 1, y, kNow);
    rect(x + w * 0.1, y - hc, x + w * 0.9, y - 1, cap_rgb(cap));
  }
}

void Canvas::draw_panel(const Scene& sc) {
  const int W = opts_.width, H = opts_.height;
  const double x0 = fl_.panel_x, pw = W - fl_.panel_x;
  rect(x0, kHeaderPx, W, H, kPanelBg);
  rect(x0, kHeaderPx, x0 + 1, H, kPanelLine);
  const double s = std::clamp(pw / 360.0, 0.6, 1.3);  // sizes are given for a 360 px panel
  const int title = int(std::lround(14 * s)), body = int(std::lround(12 * s)), small = int(std::lround(10 * s));
  const double pad = std::round(10 * s);
  const Panel p{x0, s, pad, W, H, title, body, small};
  const double y = draw_panel_orders(sc, p, kHeaderPx + pad);
  draw_panel_robots(sc, p, y);
}

// The orders: id, complexity, product, quantities, gate and the delivery window.
double Canvas::draw_panel_orders(const Scene& sc, const Panel& p, double y) {
  const double x0 = p.x0, s = p.s, pad = p.pad;
  const int W = p.W, title = p.title, body = p.body, small = p.small;
  label("ORDERS", x0 + pad, y + title * 0.5, title, kTitle, true, Align::Left);
  const double now = production_time(sc);
  label(now >= 1e9 ? "production over" : sc.have_gs && sc.gs.phase == 30 ? "production " + std::to_string(int(now)) + " s"
                                                                          : "before production",
        W - pad, y + title * 0.5, small, kDim, false, Align::Right);
  y += title + pad * 0.6;
  const bool two_teams = sc.have_gs && !sc.gs.team_magenta.empty() && !sc.gs.team_cyan.empty();
  double horizon = 1020;  // production seconds shown by the window bars (the rules' 17 min)
  for (const auto& o : sc.orders) horizon = std::max<double>(horizon, o.delivery_period_end);
  const double row = std::round(34 * s);
  if (sc.orders.empty()) {
    label(sc.have_orders ? "no orders" : "no orders yet", x0 + pad, y + body * 0.6, body, kDim, false, Align::Left);
    y += body * 1.6;
  }
  for (const auto& o : sc.orders) {
    const double cy = y + row * 0.32;
    char head[32];
    std::snprintf(head, sizeof head, "#%d C%d", o.id, int(o.complexity));
    label(head, x0 + pad, cy, body, kText, true, Align::Left);
    // product glyph
    const double gx = x0 + pad + 52 * s, gw = std::round(12 * s);
    std::vector<int8_t> rings(o.ring_colors.begin(), o.ring_colors.begin() + std::min<size_t>(o.nrings, o.ring_colors.size()));
    draw_product_px(gx, y + row * 0.78, gw, o.base_color, rings, o.cap_color);
    // quantity, delivered, gate
    std::string q = "x" + std::to_string(o.quantity_requested) + "  ";
    if (two_teams)
      q += "C " + std::to_string(o.quantity_delivered_cyan) + "  M " + std::to_string(o.quantity_delivered_magenta);
    else
      q += "done " + std::to_string(o.quantity_delivered_cyan + o.quantity_delivered_magenta) + "/" +
           std::to_string(o.quantity_requested);
    const double tx = gx + gw + 10 * s;
    label(q, tx, cy, small, kText, false, Align::Left);
    label(o.delivery_gate ? "gate " + std::to_string(o.delivery_gate) : "any gate", W - pad, cy, small, kDim, false,
          Align::Right);
    if (o.competitive) label("competitive", W - pad - 52 * s, cy, small, Rgb{190, 110, 0}, true, Align::Right);
    // delivery window against production time
    const double bx0 = tx, bx1 = W - pad, by0 = y + row * 0.58, by1 = by0 + std::round(7 * s);
    rect(bx0, by0, bx1, by1, kBarBg);
    auto bx = [&](double t) { return bx0 + (bx1 - bx0) * std::clamp(t / horizon, 0.0, 1.0); };
    const Rgb wc = now > o.delivery_period_end ? kWindowPast : now >= o.delivery_period_begin ? kWindowOpen : kWindowLater;
    rect(bx(o.delivery_period_begin), by0, std::max(bx(o.delivery_period_end), bx(o.delivery_period_begin) + 1), by1, wc);
    if (now < 1e9) rect(std::floor(bx(now)), by0 - 2, std::floor(bx(now)) + 2, by1 + 2, kNow);
    const bool done = o.quantity_delivered_cyan + o.quantity_delivered_magenta >= o.quantity_requested && !two_teams;
    if (done) label("DELIVERED", (bx0 + bx1) / 2, (by0 + by1) / 2, small - 1, kWhite, true);
    y += row;
  }
  return y;
}

// The robots: number, what each works on (or why it is out), what it holds.
void Canvas::draw_panel_robots(const Scene& sc, const Panel& p, double y) {
  const double x0 = p.x0, s = p.s, pad = p.pad;
  const int W = p.W, H = p.H, title = p.title, body = p.body, small = p.small;
  y += pad * 0.5;
  rect(x0 + pad, y, W - pad, y + 1, kPanelLine);
  y += pad * 0.7;
  label("ROBOTS", x0 + pad, y + title * 0.5, title, kTitle, true, Align::Left);
  y += title + pad * 0.6;
  const double rrow = std::round(34 * s);
  std::map<int32_t, const rcll::workpiece_t*> pieces;
  for (const auto& w : sc.ws.workpieces) pieces[w.id] = &w;
  for (const auto& r : sc.ws.robots) {
    if (y + rrow > H) break;
    const double cy = y + rrow * 0.3, cy2 = y + rrow * 0.74;
    const Rgb tc = team_color(r.team);
    auto ri = sc.robot_info.find({r.team, r.robot});
    const bool maint = ri != sc.robot_info.end() && ri->second.state != rcll::robot_t::ACTIVE;
    const bool out = !r.active || maint;
    disc_px(x0 + pad + 8 * s, cy, 8 * s, out ? kOut : tc);
    label(std::to_string(r.robot), x0 + pad + 8 * s, cy, small, kWhite, true);
    label(team_letter(r.team) + "-R" + std::to_string(r.robot), x0 + pad + 22 * s, cy, body, kText, true, Align::Left);
    const double gx = x0 + pad + 70 * s;
    auto vi = sc.views.find({r.team, r.robot});
    if (out) {
      std::string why = maint ? (ri->second.state == rcll::robot_t::DISQUALIFIED ? "DISQUALIFIED" : "MAINTENANCE")
                              : "OUT OF ORDER";
      if (maint && ri->second.maintenance_time_remaining > 0)
        why += " " + std::to_string(int(std::ceil(ri->second.maintenance_time_remaining))) + " s";
      label(why, gx, cy, body, kOut, true, Align::Left);
    } else if (vi != sc.views.end() && !vi->second.goal_class.empty()) {
      label(TextPainter::fit(vi->second.goal_class + "  " + vi->second.goal_params, W - pad - 22 * s - gx, body),
            gx, cy, body, kText, false, Align::Left);
      label(TextPainter::fit(vi->second.action.empty() ? "-" : vi->second.action + "  " + vi->second.action_params,
                             W - pad - 22 * s - gx, small),
            gx, cy2, small, kDim, false, Align::Left);
    } else {
      label("idle", gx, cy, body, kDim, false, Align::Left);
    }
    // held workpiece
    if (r.holding) {
      auto it = pieces.find(r.holding);
      std::vector<int8_t> rings;
      int base = int(domain::base_of_barcode(r.holding)), cap = 0;
      if (it != pieces.end()) {
        const auto& w = *it->second;
        rings.assign(w.ring_colors.begin(), w.ring_colors.begin() + std::min<size_t>(w.nrings, w.ring_colors.size()));
        base = w.base_color;
        cap = w.cap_color;
      }
      draw_product_px(W - pad - 12 * s, y + rrow * 0.85, std::round(12 * s), base, rings, cap);
    }
    y += rrow;
  }
}

void Canvas::draw_ticker(const Scene& sc) {
  const double x0 = 0, x1 = fl_.panel_x, y0 = fl_.ticker_y, y1 = opts_.height;
  rect(x0, y0, x1, y1, kPanelBg);
  rect(x0, y0, x1, y0 + 1, kPanelLine);
  const double avail = y1 - y0 - 8;
  const int n = int(Scene::kTickerLines);
  const int size = std::clamp(int(avail / (n + 1) / 1.35), 7, 14);
  const double lh = size * 1.35;
  label("EVENTS  (sim time, min:s)", 12, y0 + 4 + lh * 0.5, size, kTitle, true, Align::Left);
  double y = y0 + 4 + lh * 1.5;
  if (sc.ticker.empty()) label("none yet", 12, y, size, kDim, false, Align::Left);
  // newest first
  for (auto it = sc.ticker.rbegin(); it != sc.ticker.rend() && y < y1 - lh * 0.3; ++it) {
    label(TextPainter::fit(it->text, x1 - 24, size), 12, y, size, it->color, false, Align::Left);
    y += lh;
  }
}

}  // namespace rcll::render::detail
