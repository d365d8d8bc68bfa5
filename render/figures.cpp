#include "render/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "render/text.h"

namespace rcll::render {
namespace {

// The figures' colours (on white): text and axes, grid lines, secondary text; completed and failed.
constexpr Rgb kInk{30, 30, 34}, kAxis{60, 60, 66}, kGridLine{226, 228, 232}, kMuted{110, 112, 120};
constexpr Rgb kFin{60, 64, 72}, kFail{210, 40, 40};

// A white canvas with filled rectangles, discs and text (integer pixel coordinates).
class Raster {
 public:
  Raster(int w, int h) : img_{w, h, std::vector<uint8_t>(size_t(w) * h * 4, 255)}, text_(img_.rgba, w, h) {}
  void fill(double x0, double y0, double x1, double y1, Rgb c) {
    int a = std::max(0, int(std::lround(std::min(x0, x1)))), b = std::min(img_.w, int(std::lround(std::max(x0, x1))));
    int t = std::max(0, int(std::lround(std::min(y0, y1)))), u = std::min(img_.h, int(std::lround(std::max(y0, y1))));
    for (int y = t; y < u; ++y)
      for (int x = a; x < b; ++x) {
        uint8_t* p = &img_.rgba[(size_t(y) * img_.w + x) * 4];
        p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
      }
  }
  void hline(double x0, double x1, double y, Rgb c, int wd = 1) {
    const double yy = std::floor(y) - (wd - 1) / 2;
    fill(x0, yy, x1, yy + wd, c);
  }
  void vline(double x, double y0, double y1, Rgb c, int wd = 1) {
    const double xx = std::floor(x) - (wd - 1) / 2;
    fill(xx, y0, xx + wd, y1, c);
  }
  void box(double x0, double y0, double x1, double y1, Rgb c) {
    hline(x0, x1, y0, c);
    hline(x0, x1 + 1, y1, c);
    vline(x0, y0, y1, c);
    vline(x1, y0, y1, c);
  }
  void disc(double cx, double cy, double r, Rgb c) {
    for (int y = int(std::floor(cy - r)); y <= int(std::ceil(cy + r)); ++y)
      for (int x = int(std::floor(cx - r)); x <= int(std::ceil(cx + r)); ++x)
        if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) <= r * r) fill(x, y, x + 1, y + 1, c);
  }
  double text(const std::string& s, double x, double cy, int size, Rgb c, Face f = Face::Regular,
              Align a = Align::Left) {
    return text_.draw(s, x, cy, size, c, f, a);
  }
  void vtext(const std::string& s, double cx, double cy, int size, Rgb c) { text_.draw_vertical(s, cx, cy, size, c); }
  Image take() { return std::move(img_); }

 private:
  Image img_;
  TextPainter text_;
};

// "Nice" axis ticks from 0 to at least hi: steps of 1, 2 or 5 times a power of ten.
std::vector<double> nice_ticks(double hi, int want = 6, bool integer = false) {
  if (!(hi > 0)) hi = 1;
  const double raw = hi / want, p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  if (integer) step = std::max(1.0, std::round(step));  // counts: no half goals
  std::vector<double> t;
  for (int i = 0;; ++i) {
    t.push_back(i * step);
    if (i * step >= hi - 1e-9) break;
  }
  return t;
}

std::string num(double v) {
  char b[32];
  if (std::fabs(v - std::round(v)) < 1e-9) std::snprintf(b, sizeof b, "%.0f", v);
  else std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

// The vertical value axis of a box-plot figure over the plot area [L, Rr] x [T, B] from 0 to
// at least hi: grid lines, ticks, numbers, the axis title; returns the axis' top value.
double value_axis(Raster& R, double L, double Rr, double T, double B, double hi, const std::string& title) {
  const auto ticks = nice_ticks(hi);
  const double top = ticks.back();
  for (double t : ticks) {
    const double y = B - (B - T) * t / top;
    R.hline(L, Rr, y, kGridLine);
    R.hline(L - 5, L, y, kAxis);
    R.text(num(t), L - 8, y, 12, kInk, Face::Regular, Align::Right);
  }
  R.vline(L, T, B + 1, kAxis);
  R.hline(L, Rr, B, kAxis);
  R.vtext(title, 22, (T + B) / 2, 13, kInk);
  return top;
}

// The p-quantile of sorted, non-empty values: linear interpolation between order statistics.
double quantile(const std::vector<double>& v, double p) {
  const double i = p * (v.size() - 1);
  const size_t a = size_t(std::floor(i));
  const size_t b = std::min(v.size() - 1, a + 1);
  return v[a] + (v[b] - v[a]) * (i - a);
}

// What a box plot of sorted, non-empty values shows: quartiles, median, and the whiskers' ends
// (the last values within 1.5 IQR of the box).
struct BoxStats {
  double q1, med, q3, lo, up;
};
BoxStats box_stats(const std::vector<double>& v) {
  const double q1 = quantile(v, 0.25), q3 = quantile(v, 0.75), iqr = q3 - q1;
  BoxStats s{q1, quantile(v, 0.5), q3, v.front(), v.back()};
  for (double x : v)
    if (x >= q1 - 1.5 * iqr) { s.lo = x; break; }
  for (auto it = v.rbegin(); it != v.rend(); ++it)
    if (*it <= q3 + 1.5 * iqr) { s.up = *it; break; }
  return s;
}

// One box plot of sorted values v at column cx, bw wide, on the value axis Y (box_stats):
// the box from the first to the third quartile with the median, the whiskers, dots beyond
// them; dots above the pixel row y_top are not drawn: returns how many.
template <class Axis>
int box_plot(Raster& R, const std::vector<double>& v, double cx, double bw, Axis Y, Rgb fill, double y_top = -1e18) {
  if (v.empty()) return 0;
  const auto [q1, med, q3, lo, up] = box_stats(v);
  R.vline(cx, Y(up), Y(q3), kAxis);
  R.vline(cx, Y(q1), Y(lo), kAxis);
  R.hline(cx - bw / 4, cx + bw / 4, Y(up), kAxis);
  R.hline(cx - bw / 4, cx + bw / 4, Y(lo), kAxis);
  R.fill(cx - bw / 2, Y(q3), cx + bw / 2, Y(q1) + 1, fill);
  R.box(cx - bw / 2, Y(q3), cx + bw / 2, Y(q1), kAxis);
  R.hline(cx - bw / 2, cx + bw / 2 + 1, Y(med), kInk, 3);
  int above = 0;
  for (double x : v) {
    if (x >= lo && x <= up) continue;
    if (Y(x) < y_top) ++above;
    else R.disc(cx, Y(x), 3.5, kInk);
  }
  return above;
}

}  // namespace

ClassColor goal_class_color(const std::string& cls) {
  static const std::map<std::string, ClassColor> fixed = {
      {"FILL-CAP", {31, 119, 180}},         {"WAIT-FOR-MPS-PROCESS", {174, 199, 232}},
      {"CLEAR-MPS", {255, 127, 14}},        {"RESET-MPS", {255, 187, 120}},
      {"MOUNT-FIRST-RING", {44, 160, 44}},  {"MOUNT-NEXT-RING", {152, 223, 138}},
      {"PRODUCE-CX", {148, 103, 189}},      {"PRODUCE-C0", {197, 176, 213}},
      {"DELIVER", {214, 39, 40}},           {"WAIT", {199, 199, 199}},
      {"GO-WAIT", {127, 127, 127}},         {"DISCARD-UNKNOWN", {140, 86, 75}},
      {"FILL-RS", {23, 190, 207}},          {"GET-BASE-TO-FILL-RS", {158, 218, 229}},
      {"GET-SHELF-TO-FILL-RS", {188, 189, 34}}, {"PROCESS-MPS", {219, 219, 141}},
      {"ENTER-FIELD", {247, 182, 210}},     {"EXPLORATION", {227, 119, 194}},
  };
  auto it = fixed.find(cls);
  if (it != fixed.end()) return it->second;
  uint32_t h = 2166136261u;  // FNV-1a: a stable colour for a class not in the table
  for (unsigned char c : cls) h = (h ^ c) * 16777619u;
  return ClassColor{uint8_t(60 + h % 160), uint8_t(60 + (h >> 8) % 160), uint8_t(60 + (h >> 16) % 160)};
}

// ------------------------------------------------------------------------------------------
// Figure 5: production time per complexity, box plots (minutes).

Image figure_production_times(const std::vector<ProductionTime>& times, std::size_t games, int width) {
  const int W = std::max(480, width), H = int(W * 0.62);
  Raster R(W, H);
  std::vector<double> per[4];
  for (const auto& p : times)
    if (p.complexity >= 0 && p.complexity <= 3) per[p.complexity].push_back(p.seconds / 60.0);
  int total = 0;
  double hi = 1;
  for (auto& v : per) {
    std::sort(v.begin(), v.end());
    total += int(v.size());
    if (!v.empty()) hi = std::max(hi, v.back());
  }
  const double L = 80, Rr = W - 30, T = 60, B = H - 70;
  R.text("Production time of delivered products", W / 2.0, 24, 18, kInk, Face::Bold, Align::Centre);
  R.text(std::to_string(total) + " deliveries from " + std::to_string(games) + (games == 1 ? " game" : " games"),
         W / 2.0, 44, 12, kMuted, Face::Regular, Align::Centre);
  const double top = value_axis(R, L, Rr, T, B, hi * 1.05, "production time [min]");
  auto Y = [&](double v) { return B - (B - T) * v / top; };
  const double slot = (Rr - L) / 4;
  for (int c = 0; c < 4; ++c) {
    const double cx = L + slot * (c + 0.5), bw = std::min(90.0, slot * 0.45);
    R.vline(cx, B, B + 5, kAxis);
    R.text("C" + std::to_string(c), cx, B + 18, 13, kInk, Face::Bold, Align::Centre);
    const auto& v = per[c];
    R.text("n = " + std::to_string(v.size()), cx, B + 38, 12, kMuted, Face::Regular, Align::Centre);
    if (v.empty()) continue;
    const ClassColor cc = goal_class_color(c == 0 ? "PRODUCE-C0" : c == 1 ? "MOUNT-FIRST-RING" : c == 2 ? "MOUNT-NEXT-RING" : "PRODUCE-CX");
    box_plot(R, v, cx, bw, Y, Rgb{cc.r, cc.g, cc.b});
  }
  return R.take();
}

// ------------------------------------------------------------------------------------------
// Figure 6: per-goal-class statistics: counts and total times, completed vs failed.

Image figure_goal_stats(const std::map<std::string, ClassTotals>& classes, std::size_t games, int width) {
  std::map<std::string, ClassTotals> st;  // the classes with dispatched goals
  for (const auto& [k, v] : classes)
    if (v.finished + v.failed > 0) st[k] = v;
  const int rows = std::max<int>(1, int(st.size()));
  const int W = std::max(640, width), row_h = 26, H = 110 + rows * row_h + 60;
  Raster R(W, H);
  ClassTotals tot;
  double max_n = 1, max_t = 1;
  for (const auto& [k, v] : st) {
    tot.finished += v.finished;
    tot.failed += v.failed;
    tot.t_finished += v.t_finished;
    tot.t_failed += v.t_failed;
    max_n = std::max<double>(max_n, std::max(v.finished, v.failed));
    max_t = std::max(max_t, std::max(v.t_finished, v.t_failed));
  }
  char sub[160];
  const double tsum = tot.t_finished + tot.t_failed;
  std::snprintf(sub, sizeof sub, "%d completed, %d failed goals in %zu %s; %.0f %% of the goal time on goals that failed",
                tot.finished, tot.failed, games, games == 1 ? "game" : "games",
                tsum > 0 ? 100.0 * tot.t_failed / tsum : 0.0);
  R.text("Dispatched simple goals per class", W / 2.0, 22, 18, kInk, Face::Bold, Align::Centre);
  R.text(sub, W / 2.0, 42, 12, kMuted, Face::Regular, Align::Centre);
  const double names_w = 190, T = 80, B = T + rows * row_h, gap = 40, rate_w = 80;
  const double pw = (W - names_w - gap - rate_w - 30) / 2;
  const double P1 = names_w, P2 = names_w + pw + gap;
  auto panel = [&](double x0, double maxv, const char* title, bool times) {
    const auto ticks = nice_ticks(maxv, 6, !times);
    const double top = ticks.back();
    for (double t : ticks) {
      const double x = x0 + pw * t / top;
      R.vline(x, T, B, kGridLine);
      R.vline(x, B, B + 5, kAxis);
      R.text(num(t), x, B + 16, 11, kInk, Face::Regular, Align::Centre);
    }
    R.vline(x0, T, B + 1, kAxis);
    R.hline(x0, x0 + pw, B, kAxis);
    R.text(title, x0 + pw / 2, T - 14, 13, kInk, Face::Bold, Align::Centre);
    int i = 0;
    for (const auto& [k, v] : st) {
      const double y = T + i * row_h + 4;
      const double a = times ? v.t_finished : v.finished, b = times ? v.t_failed : v.failed;
      R.fill(x0 + 1, y, x0 + 1 + pw * a / top, y + 9, kFin);
      R.fill(x0 + 1, y + 10, x0 + 1 + pw * b / top, y + 19, kFail);
      ++i;
    }
  };
  int i = 0;
  for (const auto& [k, v] : st) {
    const double cy = T + i * row_h + row_h / 2.0 - 1;
    const ClassColor c = goal_class_color(k);
    R.fill(12, cy - 6, 24, cy + 6, Rgb{c.r, c.g, c.b});
    R.text(TextPainter::fit(k, names_w - 40, 12), 30, cy, 12, kInk);
    const int n = v.finished + v.failed;
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.0f %%", n ? 100.0 * v.failed / n : 0.0);
    R.text(rate, W - 30, cy, 12, v.failed * 2 > n ? kFail : kInk, Face::Regular, Align::Right);
    if (i % 2 == 1) R.fill(P1 + 1, T + i * row_h, W - 20, T + i * row_h + 1, kGridLine);
    ++i;
  }
  R.text("failure rate", W - 30, T - 14, 13, kInk, Face::Bold, Align::Right);
  panel(P1, max_n, "goals", false);
  panel(P2, max_t, "total time [s]", true);
  // legend
  const double ly = B + 42;
  R.fill(P1, ly - 6, P1 + 24, ly + 5, kFin);
  R.text("completed", P1 + 30, ly, 12, kInk);
  R.fill(P1 + 130, ly - 6, P1 + 154, ly + 5, kFail);
  R.text("failed", P1 + 160, ly, 12, kInk);
  return R.take();
}

// ------------------------------------------------------------------------------------------
// Figure 7: the goal schedule of one game.

Image figure_goal_schedule(const Schedule& game, int width) {
  std::map<std::string, std::vector<const GoalBar*>> by_robot;
  std::set<std::string> classes;
  double t_end = 60;
  for (const auto& g : game.goals) {
    by_robot[g.robot].push_back(&g);
    classes.insert(g.cls);
    t_end = std::max(t_end, g.end);
  }
  t_end = std::max(t_end, game.sim_seconds);
  const int rows = std::max<int>(1, int(by_robot.size()));
  const int W = std::max(640, width), lane = 28, strip = 7, row_h = lane + strip + 18;
  const double L = 80, Rr = W - 24, T = 64;
  const double B = T + rows * row_h;
  const int per_line = std::max(1, int((W - L) / 200));
  const int legend_lines = int((classes.size() + per_line - 1) / per_line);
  const int H = int(B + 46 + legend_lines * 20 + 16);
  Raster R(W, H);
  char sub[200];
  std::snprintf(sub, sizeof sub, "%s, seed %s: %zu dispatched goals; bottom strip: black completed, red failed",
                game.scenario.c_str(), std::to_string(game.seed).c_str(),
                [&] {
                  size_t n = 0;
                  for (auto& [k, v] : by_robot) n += v.size();
                  return n;
                }());
  R.text("Goal schedule", W / 2.0, 22, 18, kInk, Face::Bold, Align::Centre);
  R.text(sub, W / 2.0, 42, 12, kMuted, Face::Regular, Align::Centre);
  // time axis in minutes
  const auto ticks = nice_ticks(t_end / 60.0, 12);
  const double top = ticks.back() * 60;
  auto X = [&](double t) { return L + (Rr - L) * t / top; };
  for (double m : ticks) {
    R.vline(X(m * 60), T - 4, B, kGridLine);
    R.vline(X(m * 60), B, B + 5, kAxis);
    R.text(num(m), X(m * 60), B + 16, 11, kInk, Face::Regular, Align::Centre);
  }
  R.text("time since the start of the run [min]", (L + Rr) / 2, B + 32, 12, kInk, Face::Regular, Align::Centre);
  R.hline(L, Rr, B, kAxis);
  int i = 0;
  for (const auto& [robot, goals] : by_robot) {
    const double y = T + i * row_h;
    R.text(robot, L - 10, y + lane / 2.0, 13, kInk, Face::Bold, Align::Right);
    R.fill(L, y, Rr, y + lane, Rgb{244, 245, 247});
    for (const GoalBar* g : goals) {
      const double x0 = X(g->start), x1 = std::max(X(g->end), x0 + 1);
      const ClassColor c = goal_class_color(g->cls);
      R.fill(x0, y, x1, y + lane, Rgb{c.r, c.g, c.b});
      R.fill(x0, y + lane + 1, x1, y + lane + 1 + strip, g->failed ? kFail : kInk);
    }
    ++i;
  }
  // legend: the classes that occur
  int k = 0;
  for (const auto& cls : classes) {
    const double lx = L + (k % per_line) * 200.0, ly = B + 52 + (k / per_line) * 20.0;
    const ClassColor c = goal_class_color(cls);
    R.fill(lx, ly - 6, lx + 14, ly + 6, Rgb{c.r, c.g, c.b});
    R.text(TextPainter::fit(cls, 178, 12), lx + 20, ly, 12, kInk);
    ++k;
  }
  return R.take();
}

// ------------------------------------------------------------------------------------------
// Figure 8: durations of successfully executed actions, a box plot per action (seconds).

namespace {
// The robot's skills first (by the paper's task types), then machine steps and lock waits.
constexpr const char* kActionOrder[] = {"move", "go-wait", "explore-zone", "enter-field", "wp-get", "wp-put",
                                        "wp-discard", "wp-get-shelf", "wp-put-slide-cc", "bs-dispense",
                                        "cs-retrieve-cap", "cs-mount-cap", "rs-mount-ring", "fulfill-order",
                                        "location-lock", "lock", "wait"};
constexpr std::size_t kMaxActionBoxes = 16;

Rgb task_type_rgb(const std::string& a) {  // the paper's section 7 task types
  if (a == "move" || a == "go-wait" || a == "explore-zone" || a == "enter-field") return {120, 160, 215};
  if (a == "wp-get" || a == "wp-put" || a == "wp-discard") return {245, 170, 90};
  if (a == "wp-get-shelf" || a == "wp-put-slide-cc") return {225, 100, 100};
  if (a.find("lock") != std::string::npos || a == "wait") return {200, 200, 200};
  return {130, 195, 130};  // machine steps
}

// The actions to show: in kActionOrder, then the others by name; bookkeeping actions that
// take no time (90 % under 1.5 s: unlock, request-*, spawn-wp, ...) left out; at most 16.
std::vector<std::pair<std::string, std::vector<double>>> action_boxes(const std::vector<ActionTime>& times) {
  std::map<std::string, std::vector<double>> by;
  for (const auto& t : times) by[t.action].push_back(t.seconds);
  std::vector<std::pair<std::string, std::vector<double>>> out;
  auto take = [&](const std::string& name) {
    auto it = by.find(name);
    if (it == by.end()) return;
    std::vector<double> v = std::move(it->second);
    by.erase(it);
    std::sort(v.begin(), v.end());
    if (quantile(v, 0.9) >= 1.5 && out.size() < kMaxActionBoxes)
      out.emplace_back(name, std::move(v));
  };
  for (const char* a : kActionOrder) take(a);
  std::vector<std::string> rest;
  for (const auto& kv : by) rest.push_back(kv.first);
  for (const auto& a : rest) take(a);
  return out;
}
}  // namespace

Image figure_action_times(const std::vector<ActionTime>& times, std::size_t games, int width) {
  const auto boxes = action_boxes(times);
  const int W = std::max(640, width), H = int(W * 0.5);
  Raster R(W, H);
  std::size_t n = 0;
  double hi = 1;  // the axis reaches the highest upper whisker, not the rare far outlier
  for (const auto& [a, v] : boxes) {
    n += v.size();
    hi = std::max(hi, box_stats(v).up);
  }
  R.text("Durations of successfully executed actions", W / 2.0, 24, 18, kInk, Face::Bold, Align::Centre);
  R.text(std::to_string(n) + " actions from " + std::to_string(games) + (games == 1 ? " game" : " games") +
             " (the paper's Figure 8); blue moves, orange conveyor and discard, red shelf and slide, green machine steps",
         W / 2.0, 44, 12, kMuted, Face::Regular, Align::Centre);
  const double L = 80, Rr = W - 30, T = 64, B = H - 70;
  const double top = value_axis(R, L, Rr, T, B, hi * 1.1, "duration [s]");
  auto Y = [&](double v) { return B - (B - T) * v / top; };
  if (boxes.empty()) R.text("no completed actions", (L + Rr) / 2, (T + B) / 2, 14, kMuted, Face::Regular, Align::Centre);
  const double slot = (Rr - L) / std::max<std::size_t>(1, boxes.size());
  bool crowded = false;  // then the names alternate between two rows
  for (const auto& b : boxes) crowded = crowded || text_width(b.first, 11, Face::Bold) > slot * 0.95;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const auto& [a, v] = boxes[i];
    const double cx = L + slot * (i + 0.5), bw = std::min(60.0, slot * 0.5);
    R.vline(cx, B, B + 5, kAxis);
    const double row = crowded && i % 2 == 1 ? 14 : 0;
    R.text(a, cx, B + 16 + row, 11, kInk, Face::Bold, Align::Centre);
    R.text("n = " + std::to_string(v.size()), cx, B + 46, 11, kMuted, Face::Regular, Align::Centre);
    const int above = box_plot(R, v, cx, bw, Y, task_type_rgb(a), T);
    if (above > 0) R.text("+" + std::to_string(above) + " above", cx, T - 6, 10, kMuted, Face::Regular, Align::Centre);
  }
  return R.take();
}

}  // namespace rcll::render
