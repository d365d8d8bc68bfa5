#include "render/render.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <lcm/lcm-cpp.hpp>

#include "domain/field.h"
#include "tests/common/lcm_messages.h"
#include "tests/common/scratch.h"

namespace fs = std::filesystem;
using namespace rcll;

namespace {

domain::FieldLayout test_layout() {
  domain::FieldLayout l;
  l.machines.push_back({"C-BS", *domain::zone_from_name("C_Z33"), 90});
  l.machines.push_back({"C-CS1", *domain::zone_from_name("C_Z56"), 45});
  l.machines.push_back({"M-BS", *domain::zone_from_name("M_Z33"), 270});
  l.machines.push_back({"M-RS1", *domain::zone_from_name("M_Z66"), 0});
  return l;
}

using rcll::test::piece;
using rcll::test::robot;

rcll::world_state_t test_world(int64_t t_us = 5000000) {
  rcll::world_state_t ws{};
  ws.time_us = t_us;
  ws.robots = {robot(0, 1, 1.5, 1.5, 0.3, 2001), robot(0, 2, 5.5, 0.5, 1.57),
               robot(1, 1, -1.5, 4.5, 3.0)};
  ws.nrobots = int32_t(ws.robots.size());
  ws.workpieces = {piece(1001, rcll::workpiece_t::AT_FLOOR, 0.5, 7.5, 1, {1, 3}),
                   piece(2001, rcll::workpiece_t::AT_GRIPPER, 0, 0),
                   piece(3001, rcll::workpiece_t::AT_FLOOR, -0.5, 7.5, 2)};
  ws.nworkpieces = int32_t(ws.workpieces.size());
  rcll::mps_state_t m{};
  m.name = "C-BS";
  m.light_green = 1;
  m.light_yellow = 2;
  m.nshelf = 0;
  ws.machines = {m};
  ws.nmachines = 1;
  return ws;
}

rcll::game_state_t test_game() {
  rcll::game_state_t gs{};
  gs.state = rcll::game_state_t::STATE_RUNNING;
  gs.phase = rcll::game_state_t::PHASE_PRODUCTION;
  gs.game_time = 125.0;
  gs.points_cyan = 42;
  gs.points_magenta = 7;
  return gs;
}

render::Rgb pixel(const std::vector<uint8_t>& px, const render::FrameOptions& o, double x_m,
                  double y_m) {
  render::FieldView v = render::field_view(o);
  int x = int(v.px(x_m)), y = int(v.py(y_m));
  const uint8_t* p = &px[(size_t(y) * o.width + x) * 4];
  return {p[0], p[1], p[2]};
}

testing::AssertionResult same(render::Rgb a, render::Rgb b) {
  if (a.r == b.r && a.g == b.g && a.b == b.b) return testing::AssertionSuccess();
  return testing::AssertionFailure() << "got (" << int(a.r) << "," << int(a.g) << "," << int(a.b)
                                     << ") want (" << int(b.r) << "," << int(b.g) << ","
                                     << int(b.b) << ")";
}

uint64_t fnv1a(const std::vector<uint8_t>& v) {
  uint64_t h = 1469598103934665603ull;
  for (uint8_t b : v) h = (h ^ b) * 1099511628211ull;
  return h;
}

fs::path temp_dir(const std::string& name) { return rcll_test::scratch_dir("render_test_" + name); }

std::vector<uint8_t> read_png(const std::string& path, int& w, int& h) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return {};
  img.format = PNG_FORMAT_RGBA;
  std::vector<uint8_t> px(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, px.data(), 0, nullptr)) return {};
  w = int(img.width);
  h = int(img.height);
  return px;
}

void write_event(lcm::LogFile& log, const std::string& ch, int64_t t_us, const void* data,
                 int len) {
  lcm::LogEvent ev{};
  ev.eventnum = 0;
  ev.timestamp = t_us;
  ev.channel = ch;
  ev.datalen = len;
  ev.data = const_cast<void*>(data);
  ASSERT_EQ(log.writeEvent(&ev), 0);
}

template <class Msg>
void write_msg(lcm::LogFile& log, const std::string& ch, int64_t t_us, const Msg& m) {
  std::vector<uint8_t> buf(m.getEncodedSize());
  ASSERT_GE(m.encode(buf.data(), 0, int(buf.size())), 0);
  write_event(log, ch, t_us, buf.data(), int(buf.size()));
}

// A log with world states at 0, 1, 2, 3 s (robot C-R1 moving 1 m/s in x) and a game state at 0.5 s.
std::string write_tiny_log(const fs::path& dir) {
  std::string path = (dir / "game.lcmlog").string();
  lcm::LogFile log(path, "w");
  EXPECT_TRUE(log.good());
  for (int i = 0; i < 4; ++i) {
    rcll::world_state_t ws = test_world(int64_t(i) * 1000000);
    ws.robots[0].x = 1.5 + i;
    write_msg(log, "WORLD_STATE", int64_t(i) * 1000000, ws);
    uint8_t junk[3] = {1, 2, 3};
    write_event(log, "CYAN/BEACON", int64_t(i) * 1000000 + 1, junk, 3);
    if (i == 0) write_msg(log, "GAME_STATE", 500000, test_game());  // timestamps never go back
  }
  return path;
}

}  // namespace

// Tests that machines, robots and the empty floor have their colours at known spots.
TEST(Render, ColoursAtKnownSpots) {
  render::FrameOptions o;
  o.labels = false;
  auto ws = test_world();
  auto gs = test_game();
  auto px = render::draw_frame(test_layout(), ws, &gs, o);
  ASSERT_EQ(px.size(), size_t(o.width) * o.height * 4);
  domain::Zone cbs = *domain::zone_from_name("C_Z33"), mbs = *domain::zone_from_name("M_Z33");
  EXPECT_TRUE(same(pixel(px, o, cbs.cx(), cbs.cy()), render::kCyan));
  EXPECT_TRUE(same(pixel(px, o, mbs.cx(), mbs.cy()), render::kMagenta));
  EXPECT_TRUE(same(pixel(px, o, 1.5, 1.5), render::kCyan));     // C-R1
  EXPECT_TRUE(same(pixel(px, o, -1.5, 4.5), render::kMagenta));  // M-R1
  EXPECT_TRUE(same(pixel(px, o, 3.5, 7.5), render::kFloorCyan));   // empty zone C_Z48
  EXPECT_TRUE(same(pixel(px, o, -3.5, 7.5), render::kFloorMagenta));
  EXPECT_TRUE(same(pixel(px, o, 0.575, 7.5), render::Rgb{215, 30, 30}));  // red base, rim
  EXPECT_TRUE(same(pixel(px, o, 0, -0.15), render::kBackground));   // outside the field
}

// Tests that the input side of a machine is marked darker than its body.
TEST(Render, MachineInputSideIsDarker) {
  render::FrameOptions o;
  o.labels = false;
  auto px = render::draw_frame(test_layout(), test_world(), nullptr, o);
  domain::Zone z = *domain::zone_from_name("C_Z33");  // rotation 90: input faces +y
  render::Rgb edge = pixel(px, o, z.cx() + 0.2, z.cy() + domain::kMachineDepth / 2 - 0.02);
  EXPECT_LT(edge.g, render::kCyan.g);
  EXPECT_TRUE(same(pixel(px, o, z.cx() + 0.3, z.cy() + 0.02), render::kCyan));
}

// Tests that machine lights show their state and a held workpiece sits in front of its robot.
TEST(Render, LightsAndHeldWorkpiece) {
  render::FrameOptions o;
  o.labels = false;
  auto ws = test_world();
  ws.robots[1].active = false;
  auto px = render::draw_frame(test_layout(), ws, nullptr, o);
  domain::Zone z = *domain::zone_from_name("C_Z33");  // C-BS, rotation 90: lights along -x..+x
  EXPECT_TRUE(same(pixel(px, o, z.cx() + 0.2, z.cy() - 0.09), render::Rgb{40, 220, 70}));  // green on
  EXPECT_TRUE(same(pixel(px, o, z.cx() + 0.025, z.cy() - 0.09), render::Rgb{255, 215, 0}));  // yellow blink
  EXPECT_TRUE(same(pixel(px, o, z.cx() - 0.2, z.cy() - 0.09), render::Rgb{80, 30, 30}));  // red off
  const double d = 0.26;
  EXPECT_TRUE(same(pixel(px, o, 1.5 + d * std::cos(0.3), 1.5 + d * std::sin(0.3)),
                   render::Rgb{35, 35, 35}));  // C-R1 holds black base 2001
  EXPECT_TRUE(same(pixel(px, o, 5.62, 0.5), render::Rgb{150, 150, 150}));  // inactive C-R2 is grey
  EXPECT_TRUE(same(pixel(px, o, 5.5 + 0.28, 0.5), render::Rgb{230, 20, 20}));  // and ringed red (out of order)
}

// Tests that two renders of the same world are byte-identical and match the golden hash.
TEST(Render, DeterministicGoldenHash) {
  render::FrameOptions o;
  auto ws = test_world();
  auto gs = test_game();
  auto a = render::draw_frame(test_layout(), ws, &gs, o);
  auto b = render::draw_frame(test_layout(), ws, &gs, o);
  EXPECT_EQ(a, b);
  if (!render::text_available()) GTEST_SKIP() << "golden hash needs FreeType and DejaVuSans";
  // Golden value for Mesa 22.3.6 llvmpipe + DejaVuSans (Debian 12); update deliberately.
  EXPECT_EQ(fnv1a(a), 0xb44f1e9f6cee74f7ull) << std::hex << fnv1a(a);
}

// Tests that labels change the frame and the header band is drawn.
TEST(Render, LabelsDrawText) {
  if (!render::text_available()) GTEST_SKIP() << "built without FreeType or DejaVuSans";
  render::FrameOptions o;
  auto gs = test_game();
  auto with = render::draw_frame(test_layout(), test_world(), &gs, o);
  o.labels = false;
  auto without = render::draw_frame(test_layout(), test_world(), &gs, o);
  EXPECT_NE(with, without);
}

// Tests that write_png produces a PNG that libpng reads back with the same size and pixels.
TEST(Render, WritePngRoundTrip) {
  render::FrameOptions o;
  o.width = 640;
  o.height = 400;
  auto gs = test_game();
  auto px = render::draw_frame(test_layout(), test_world(), &gs, o);
  fs::path d = temp_dir("png");
  std::string path = (d / "f.png").string();
  render::write_png(path, px, o.width, o.height);
  int w = 0, h = 0;
  auto back = read_png(path, w, h);
  EXPECT_EQ(w, o.width);
  EXPECT_EQ(h, o.height);
  EXPECT_EQ(back, px);
}

// Tests that write_png throws naming the path when it cannot write.
TEST(Render, WritePngErrorNamesPath) {
  std::vector<uint8_t> px(4 * 4 * 4, 0);
  try {
    render::write_png("/nonexistent-dir/x.png", px, 4, 4);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.png"), std::string::npos);
  }
  EXPECT_THROW(render::write_png(rcll_test::scratch("x.png").string(), px, 5, 4), std::runtime_error);
}

// Tests that render_log writes one frame per requested time from the last state at or before it.
TEST(Render, RenderLogWritesRequestedFrames) {
  fs::path d = temp_dir("log");
  std::string log = write_tiny_log(d);
  render::FrameOptions o;
  o.width = 420;
  o.height = 280;
  o.labels = false;
  fs::path out = d / "frames";
  int n = render::render_log(log, test_layout(), {2.5, 1.0, 1.0, 9.0, -1.0}, out.string(), o);
  EXPECT_EQ(n, 3);  // -1 is before the first state, 1.0 twice is one frame
  EXPECT_TRUE(fs::exists(out / "frame_0001.0.png"));
  EXPECT_TRUE(fs::exists(out / "frame_0002.5.png"));
  EXPECT_TRUE(fs::exists(out / "frame_0009.0.png"));
  EXPECT_FALSE(fs::exists(out / "frame_-001.0.png"));
  EXPECT_EQ(render::frame_name(120), "frame_0120.0.png");
  // At 2.5 s the robot is where the 2 s state put it (x = 3.5).
  int w = 0, h = 0;
  auto px = read_png((out / "frame_0002.5.png").string(), w, h);
  ASSERT_EQ(w, o.width);
  EXPECT_TRUE(same(pixel(px, o, 3.5, 1.5), render::kCyan));
  EXPECT_TRUE(same(pixel(px, o, 1.5, 1.5), render::kFloorCyan));
  // A time equal to a state's timestamp sees that state (x = 2.5 at 1 s).
  auto px1 = read_png((out / "frame_0001.0.png").string(), w, h);
  EXPECT_TRUE(same(pixel(px1, o, 2.5, 1.5), render::kCyan));
  // Identical to drawing that state directly.
  auto ws = test_world(2000000);
  ws.robots[0].x = 3.5;
  auto gs = test_game();
  EXPECT_EQ(px, render::draw_frame(test_layout(), ws, &gs, o));
}

// Tests that render_replay writes consecutive frames every S seconds up to the last state.
TEST(Render, RenderReplayEverySeconds) {
  fs::path d = temp_dir("replay");
  std::string log = write_tiny_log(d);
  render::FrameOptions o;
  o.width = 300;
  o.height = 200;
  int n = render::render_replay(log, test_layout(), 1.5, (d / "r").string(), o);
  EXPECT_EQ(n, 3);  // 0, 1.5, 3.0
  EXPECT_TRUE(fs::exists(d / "r" / "replay_00000.png"));
  EXPECT_TRUE(fs::exists(d / "r" / "replay_00002.png"));
  EXPECT_FALSE(fs::exists(d / "r" / "replay_00003.png"));
  EXPECT_THROW(render::render_replay(log, test_layout(), 0, (d / "r").string(), o),
               std::runtime_error);
  EXPECT_NE(render::video_command("/x", 2).find("replay_%05d.png"), std::string::npos);
}

// Tests that a missing log throws naming the file.
TEST(Render, MissingLogNamesFile) {
  try {
    render::render_log("/nonexistent/game.lcmlog", test_layout(), {1}, rcll_test::scratch_root().string(), {});
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/game.lcmlog"), std::string::npos);
  }
}
