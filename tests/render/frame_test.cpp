// The readable frame (every element, golden image), the paper's figures (golden images from a
// fixed report), the log reader's errors on damaged logs, and snapshots while a log grows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <lcm/lcm-cpp.hpp>
#include <rcll/report_event_t.hpp>

#include "domain/error.h"
#include "domain/scenario.h"
#include "render/figures.h"
#include "render/log_reader.h"
#include "render/render.h"
#include "render/scene.h"
#include "render/snapshots.h"
#include "tests/render/fixture.h"
#include "tests/common/scratch.h"

namespace fs = std::filesystem;
using namespace rcll;

namespace {

uint64_t fnv1a(const std::vector<uint8_t>& v) {
  uint64_t h = 1469598103934665603ull;
  for (uint8_t b : v) h = (h ^ b) * 1099511628211ull;
  return h;
}

render::Rgb at(const std::vector<uint8_t>& px, int w, int x, int y) {
  const uint8_t* p = &px[(size_t(y) * w + x) * 4];
  return {p[0], p[1], p[2]};
}

bool eq(render::Rgb a, render::Rgb b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

fs::path temp_dir(const std::string& name) { return rcll_test::scratch_dir("frame_test_" + name); }

template <class Msg>
void write_msg(lcm::LogFile& log, const std::string& ch, int64_t t_us, const Msg& m) {
  std::vector<uint8_t> buf(m.getEncodedSize());
  m.encode(buf.data(), 0, int(buf.size()));
  lcm::LogEvent ev{};
  ev.timestamp = t_us;
  ev.channel = ch;
  ev.datalen = int(buf.size());
  ev.data = buf.data();
  ASSERT_EQ(log.writeEvent(&ev), 0);
}

// A log of 6 s: the fixture's world every second (C-R1 moving 0.5 m/s), a delivery report at 2 s.
std::string write_log(const fs::path& dir) {
  const std::string path = (dir / "game.lcmlog").string();
  lcm::LogFile log(path, "w");
  render::Scene sc = render::fixture::full_scene();
  for (int i = 0; i <= 6; ++i) {
    rcll::world_state_t ws = sc.ws;
    ws.time_us = int64_t(i) * 1000000;
    ws.robots[0].x = 1.0 + 0.5 * i;
    write_msg(log, "WORLD_STATE", ws.time_us, ws);
    if (i == 0) write_msg(log, "GAME_STATE", 0, sc.gs);
    if (i == 2) {
      rcll::report_event_t r;
      r.section = "deliveries";
      r.t = 2.0;
      r.json = R"({"id":1,"order":3,"t":2.0,"team":"CYAN","workpiece":2007})";
      write_msg(log, "REPORT", ws.time_us, r);
    }
  }
  return path;
}

}  // namespace

// Tests that the full frame (panel, orders, robots with goals, paths, out-of-order marks,
// machine states, zone names, ticker, both teams) is byte-identical to its golden image.
TEST(Frame, FullFrameGolden) {
  const auto layout = render::fixture::full_layout();
  const render::Scene sc = render::fixture::full_scene();
  render::FrameOptions o;
  render::FrameRenderer fr(o);
  const std::vector<uint8_t> a = fr.draw(layout, sc);
  const std::vector<uint8_t> b = render::draw_scene(layout, sc, o);
  ASSERT_EQ(a, b) << "a reused renderer and a fresh one draw the same frame";
  // Elements at known places (independent of the golden hash).
  const render::FieldView v = render::field_view(o);
  EXPECT_TRUE(eq(at(a, o.width, o.width - 5, o.height - 5), render::Rgb{246, 246, 248})) << "side panel";
  EXPECT_LT(v.px(7.0), o.width * 0.75) << "the field leaves room for the panel";
  // C-R3 is out of order: a red ring around it.
  const double rx = v.px(3.6 + 0.28), ry = v.py(6.3);
  EXPECT_TRUE(eq(at(a, o.width, int(rx), int(ry)), render::Rgb{230, 20, 20}));
  // C-R1's path passes (1.8, 2.9) (the middle of its second leg) in dark cyan.
  const render::Rgb path = at(a, o.width, int(std::lround(v.px(1.8))), int(std::lround(v.py(2.9))));
  EXPECT_TRUE(eq(path, render::Rgb{0, 126, 153})) << int(path.r) << "," << int(path.g) << "," << int(path.b);
  if (!render::text_available()) GTEST_SKIP() << "golden image needs FreeType and DejaVuSans";
  // Golden value for Mesa 22.3.6 llvmpipe + FreeType 2.12 + DejaVu 2.37 (Debian 12); update
  // deliberately (render_bench writes the frame to /tmp/rcll_render_bench/frame.png to look at).
  EXPECT_EQ(fnv1a(a), 0xdaa67bcd77ccea21ull) << std::hex << "0x" << fnv1a(a);
}

// Tests that the figures draw plain data: a row per robot in the schedule, a row per class
// with dispatched goals in the statistics, a box per action that takes time (at most 16), and
// the same pixels for the same data.
TEST(Figures, DrawPlainData) {
  render::Schedule one{"default", 1, 1020, {{"C-R1", "FILL-CAP", 10, 60, false}}};
  render::Schedule three = one;
  three.goals.push_back({"C-R2", "DELIVER", 70, 130, true});
  three.goals.push_back({"C-R3", "GO-WAIT", 5, 9, false});
  const render::Image s1 = render::figure_goal_schedule(one), s3 = render::figure_goal_schedule(three);
  EXPECT_GT(s3.h, s1.h) << "a lane per robot";
  EXPECT_EQ(s1.rgba, render::figure_goal_schedule(one).rgba);
  std::map<std::string, render::ClassTotals> classes{{"DELIVER", {3, 1, 140, 30}}, {"FILL-CAP", {2, 0, 50, 0}}};
  const render::Image g2 = render::figure_goal_stats(classes, 1);
  classes["WAIT"] = {};  // no dispatched goal: no row
  EXPECT_EQ(render::figure_goal_stats(classes, 1).rgba, g2.rgba);
  classes["CLEAR-MPS"] = {0, 2, 0, 12};
  EXPECT_GT(render::figure_goal_stats(classes, 1).h, g2.h);
  const render::Image p = render::figure_production_times({{0, 140}, {1, 260}, {0, 110}}, 1);
  ASSERT_GT(p.w, 0);
  EXPECT_EQ(p.rgba.size(), size_t(p.w) * p.h * 4);
  // Figure 8: actions that take no time (unlock, request-*) get no box, at most 16 boxes (the
  // known actions first, then the others by name), and a box per action otherwise
  const render::Image none = render::figure_action_times({}, 1);
  EXPECT_EQ(render::figure_action_times({{"unlock", 0.6}, {"request-cs-mount-cap", 0.6}}, 1).rgba, none.rgba);
  const render::Image moves = render::figure_action_times({{"move", 4.5}, {"move", 6}, {"unlock", 0.6}}, 1);
  EXPECT_NE(moves.rgba, none.rgba);
  EXPECT_EQ(render::figure_action_times({{"move", 4.5}, {"move", 6}}, 1).rgba, moves.rgba);
  std::vector<render::ActionTime> many, first16;
  for (int i = 19; i >= 0; --i) {
    char name[8];
    std::snprintf(name, sizeof name, "a%02d", i);
    many.push_back({name, 2.0 + i});
    if (i < 16) first16.push_back({name, 2.0 + i});
  }
  EXPECT_EQ(render::figure_action_times(many, 1).rgba, render::figure_action_times(first16, 1).rgba);
  EXPECT_NE(render::figure_action_times(first16, 1).rgba,
            render::figure_action_times(std::vector<render::ActionTime>(first16.begin() + 1, first16.end()), 1).rgba);
}

// Tests that an empty, a foreign, a truncated and a corrupt log each give an error naming the
// file and the byte offset, and that the frames before the damage are drawn.
TEST(LogReader, DamagedLogsNameFileAndOffset) {
  const fs::path d = temp_dir("damaged");
  const std::string good = write_log(d);
  const auto size = fs::file_size(good);
  auto expect_error = [](const std::string& path, uint64_t offset, const std::string& what) {
    try {
      render::read_game_log(path, [](const render::LogRecord&) { return true; });
      ADD_FAILURE() << path << ": no error";
    } catch (const render::LogError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.offset(), offset) << e.what();
      EXPECT_NE(std::string(e.what()).find(path + ": byte " + std::to_string(offset)), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  const std::string empty = (d / "empty.lcmlog").string();
  std::ofstream(empty).close();
  expect_error(empty, 0, "empty");
  const std::string foreign = (d / "foreign.lcmlog").string();
  std::ofstream(foreign) << "name: default\nseed: 1\n";
  expect_error(foreign, 0, "not an LCM game log");
  // Truncated in the middle of the 4th event: the first three are read, then the error.
  std::vector<uint64_t> starts;
  render::read_game_log(good, [&](const render::LogRecord& r) {
    starts.push_back(r.offset);
    return true;
  });
  ASSERT_GE(starts.size(), 5u);
  const std::string cut = (d / "cut.lcmlog").string();
  fs::copy_file(good, cut);
  fs::resize_file(cut, starts[3] + 40);
  expect_error(cut, starts[3], "truncated");
  // Corrupt: the 5th event's sync word overwritten.
  const std::string bad = (d / "bad.lcmlog").string();
  fs::copy_file(good, bad);
  {
    std::fstream f(bad, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(starts[4]));
    f.write("XXXX", 4);
  }
  expect_error(bad, starts[4], "corrupt");
  EXPECT_EQ(fs::file_size(good), size);
  // A replay of the truncated log draws the frames before the damage, then throws.
  render::FrameOptions o;
  o.width = 480;
  o.height = 300;
  o.labels = false;
  try {
    render::render_replay(cut, render::fixture::full_layout(), 1.0, (d / "frames").string(), o);
    ADD_FAILURE() << "no error";
  } catch (const render::LogError& e) {
    EXPECT_EQ(e.offset(), starts[3]);
  }
  // Events: WS(0) GS(0) WS(1) | cut in WS(2). The frame at 0 s is drawn (an event of a later
  // tick followed it); the one at 1 s is not: its tick may have been cut short by the damage.
  EXPECT_TRUE(fs::exists(d / "frames" / "replay_00000.png"));
  EXPECT_FALSE(fs::exists(d / "frames" / "replay_00001.png"));
}

// Tests that a message on a known channel that does not decode is an error at its offset.
TEST(LogReader, UndecodableMessageIsAnError) {
  const fs::path d = temp_dir("undecodable");
  const std::string path = (d / "game.lcmlog").string();
  {
    lcm::LogFile log(path, "w");
    lcm::LogEvent ev{};
    ev.timestamp = 0;
    ev.channel = "WORLD_STATE";
    uint8_t junk[5] = {1, 2, 3, 4, 5};
    ev.datalen = 5;
    ev.data = junk;
    log.writeEvent(&ev);
  }
  render::Scene sc;
  try {
    render::read_game_log(path, [&](const render::LogRecord& r) {
      sc.apply(r, path);
      return true;
    });
    FAIL() << "no error";
  } catch (const render::LogError& e) {
    EXPECT_EQ(e.offset(), 0u);
    EXPECT_NE(std::string(e.what()).find("WORLD_STATE"), std::string::npos);
  }
  EXPECT_FALSE(sc.have_ws);
}

// Tests that the render section is read strictly and an unknown event kind names file:line:col.
TEST(Snapshots, ConfigRefusesUnknownKind) {
  std::ifstream in(std::string(RCLL_SOURCE_DIR) + "/scenarios/default.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string base = ss.str();
  const std::string dir = std::string(RCLL_SOURCE_DIR) + "/scenarios";
  auto s = domain::load_scenario_string(base + "render: {every_s: 60, on: [delivery, fault, broken]}\n", "x.yaml", dir);
  const auto c = render::read_snapshot_config(s);
  EXPECT_EQ(c.every_s, 60);
  EXPECT_EQ(c.on, (std::set<std::string>{"delivery", "fault", "broken"}));
  // line of the render section: the number of lines of the base file + 1
  const int line = int(std::count(base.begin(), base.end(), '\n')) + 1;
  auto s2 = domain::load_scenario_string(base + "render: {every_s: 60, on: [delivery, explosion]}\n", "x.yaml", dir);
  try {
    render::read_snapshot_config(s2);
    FAIL() << "no error";
  } catch (const domain::InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("x.yaml:" + std::to_string(line) + ":38"), std::string::npos) << w;
    EXPECT_NE(w.find("explosion"), std::string::npos) << w;
    EXPECT_NE(w.find("delivery, fault"), std::string::npos) << "lists what is expected: " << w;
  }
  auto s3 = domain::load_scenario_string(base + "render: {every: 60}\n", "x.yaml", dir);
  EXPECT_THROW(render::read_snapshot_config(s3), domain::InputError);
}

// Tests that LiveSnapshots writes the periodic and the event snapshots of a log.
TEST(Snapshots, LiveSnapshotsFromLog) {
  const fs::path d = temp_dir("live");
  render::SnapshotConfig c;
  c.every_s = 2.5;
  c.on = {"delivery"};
  c.width = 480;
  c.height = 300;
  render::LiveSnapshots live((d / "game.lcmlog").string(), render::fixture::full_layout(), c, (d / "snaps").string());
  write_log(d);  // the log appears while the snapshotter waits for it
  EXPECT_EQ(live.finish(), 4);  // every: 0, 2.5, 5.0; delivery at 2.0
  for (const char* f : {"snap_0000.0_every.png", "snap_0002.0_delivery.png", "snap_0002.5_every.png",
                        "snap_0005.0_every.png"})
    EXPECT_TRUE(fs::exists(d / "snaps" / f)) << f;
}
