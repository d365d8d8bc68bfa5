// Tests of the bounded game-log reader: clean logs, truncation and corruption with byte offsets,
// foreign files, and message decoding that cannot be made to crash or allocate without bound.
#include <algorithm>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bus/log_reader.h"
#include "rcll/game_state_t.hpp"
#include "rcll/report_event_t.hpp"
#include "rcll/world_state_t.hpp"
#include "tests/common/scratch.h"

using namespace rcll::bus;

namespace {
std::string tmp(const std::string& name) {
  return rcll_test::scratch("logreader-" + name).string();
}

rcll::world_state_t world(int64_t t_us, int wps) {
  rcll::world_state_t w{};
  w.time_us = t_us;
  w.nrobots = 1;
  w.robots.resize(1);
  w.robots[0].robot = 1;
  for (int i = 0; i < wps; ++i) {
    rcll::workpiece_t p{};
    p.id = 1001 + i;
    p.nrings = 2;
    p.ring_colors = {1, 2};
    p.holder = "C-BS";
    w.workpieces.push_back(p);
  }
  w.nworkpieces = wps;
  w.nmachines = 0;
  return w;
}

template <class T>
std::vector<uint8_t> encode(const T& m) {
  std::vector<uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

// Writes n WORLD_STATE events 0.2 s apart with lcm::LogFile (the format the master writes).
std::string write_log(const std::string& name, int n) {
  std::string p = tmp(name);
  std::filesystem::remove(p);
  lcm::LogFile f(p, "w");
  for (int i = 0; i < n; ++i) {
    auto data = encode(world(i * 200000, 3));
    lcm::LogEvent ev{};
    ev.eventnum = i;
    ev.timestamp = i * 200000;
    ev.channel = "WORLD_STATE";
    ev.datalen = static_cast<int32_t>(data.size());
    ev.data = data.data();
    f.writeEvent(&ev);
  }
  return p;
}

std::vector<char> bytes_of(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}
void write_bytes(const std::string& p, const std::vector<char>& b) {
  std::ofstream(p, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
}
}  // namespace

// Tests that a log written by LCM reads back completely with its events and timestamps.
TEST(LogReader, ReadsALogWrittenByLcm) {
  std::string p = write_log("clean", 5);
  LogReader r(p);
  LogEvent ev;
  int n = 0;
  while (r.next(ev)) {
    EXPECT_EQ(ev.channel, "WORLD_STATE");
    EXPECT_EQ(ev.timestamp_us, n * 200000);
    rcll::world_state_t w;
    EXPECT_TRUE(decode_message(w, ev.data));
    EXPECT_EQ(w.nworkpieces, 3);
    ++n;
  }
  EXPECT_EQ(n, 5);
  EXPECT_EQ(r.problem(), "");
  LogSummary s = summarize_log(p);
  EXPECT_EQ(s.events, 5u);
  EXPECT_EQ(s.last_world_us, 800000);
  std::filesystem::remove(p);
}

// Tests that a truncated log names the byte where it ends and which event was cut.
TEST(LogReader, TruncationNamesTheByteOffset) {
  std::string p = write_log("trunc", 4);
  auto b = bytes_of(p);
  const std::size_t event = b.size() / 4;
  b.resize(3 * event + 40);  // inside the 4th event
  write_bytes(p, b);
  LogReader r(p);
  LogEvent ev;
  int n = 0;
  while (r.next(ev)) ++n;
  EXPECT_EQ(n, 3);
  EXPECT_EQ(r.problem_offset(), 3 * event);
  EXPECT_NE(r.problem().find("truncated at byte " + std::to_string(3 * event + 40)), std::string::npos) << r.problem();
  EXPECT_NE(r.problem().find("event 4"), std::string::npos) << r.problem();
  LogSummary s = summarize_log(p);
  EXPECT_EQ(s.last_world_us, 400000);  // what could be drawn: up to the 3rd event
  std::filesystem::remove(p);
}

// Tests that follow() reads a growing log on: an event cut short by the end of the file is read
// again from its start once the rest is there, and new events after a clean end are read too.
TEST(LogReader, FollowReadsAGrowingLog) {
  std::string full = write_log("grow-full", 4);
  auto b = bytes_of(full);
  const std::size_t event = b.size() / 4;
  std::string p = tmp("grow");
  write_bytes(p, std::vector<char>(b.begin(), b.begin() + static_cast<long>(event + 40)));  // 1 event and a bit
  LogReader r(p);
  LogEvent ev;
  ASSERT_TRUE(r.next(ev));
  EXPECT_FALSE(r.next(ev));
  EXPECT_TRUE(r.truncated()) << r.problem();
  write_bytes(p, std::vector<char>(b.begin(), b.begin() + static_cast<long>(2 * event)));  // the 2nd complete
  ASSERT_TRUE(r.follow());
  ASSERT_TRUE(r.next(ev)) << r.problem();
  EXPECT_EQ(ev.timestamp_us, 200000);
  EXPECT_EQ(ev.offset, event);
  EXPECT_FALSE(r.next(ev));  // a clean end
  EXPECT_EQ(r.problem(), "");
  write_bytes(p, b);
  ASSERT_TRUE(r.follow());
  int more = 0;
  while (r.next(ev)) ++more;
  EXPECT_EQ(more, 2);
  EXPECT_EQ(r.events(), 4u);
  // A corruption is not mended by waiting.
  b[3 * event] = 'X';
  write_bytes(p, b);
  LogReader bad(p);
  while (bad.next(ev)) {
  }
  EXPECT_FALSE(bad.truncated());
  EXPECT_FALSE(bad.follow());
  EXPECT_FALSE(bad.next(ev));
  std::filesystem::remove(p);
  std::filesystem::remove(full);
}

// Tests that a foreign file shorter than an event header is told apart from a truncated log.
TEST(LogReader, ShortForeignFileIsNotALog) {
  std::string p = tmp("short");
  write_bytes(p, {'n', 'a', 'm', 'e', ':', ' ', 'x', '\n'});
  LogReader r(p);
  LogEvent ev;
  EXPECT_FALSE(r.next(ev));
  EXPECT_NE(r.problem().find("corrupt at byte 0: not an LCM game log"), std::string::npos) << r.problem();
  EXPECT_FALSE(r.truncated());
  std::filesystem::remove(p);
}

// Tests that corrupted headers are named: a bad sync word, an absurd length, a negative timestamp.
TEST(LogReader, CorruptionNamesTheByteOffset) {
  std::string p = write_log("corrupt", 3);
  auto orig = bytes_of(p);
  const std::size_t event = orig.size() / 3;
  auto b = orig;
  b[event] = 0x00;  // sync word of event 2
  write_bytes(p, b);
  {
    LogReader r(p);
    LogEvent ev;
    while (r.next(ev)) {
    }
    EXPECT_NE(r.problem().find("corrupt at byte " + std::to_string(event)), std::string::npos) << r.problem();
  }
  b = orig;
  b[event + 24] = 0x7f;  // data length of event 2: ~2 GB
  write_bytes(p, b);
  {
    LogReader r(p);
    LogEvent ev;
    while (r.next(ev)) {
    }
    EXPECT_NE(r.problem().find("corrupt at byte " + std::to_string(event + 24)), std::string::npos) << r.problem();
  }
  b = orig;
  b[2 * event + 12] = static_cast<char>(0xff);  // timestamp of event 3 negative
  write_bytes(p, b);
  {
    LogReader r(p);
    LogEvent ev;
    while (r.next(ev)) {
    }
    EXPECT_NE(r.problem().find("corrupt at byte " + std::to_string(2 * event + 12) + ": negative timestamp"),
              std::string::npos) << r.problem();
  }
  std::filesystem::remove(p);
}

// Tests that an empty file, random bytes and a non-regular file are told apart from a log.
TEST(LogReader, ForeignFiles) {
  std::string p = tmp("empty");
  write_bytes(p, {});
  {
    LogReader r(p);
    LogEvent ev;
    EXPECT_FALSE(r.next(ev));
    EXPECT_EQ(r.problem(), "");
    EXPECT_EQ(summarize_log(p).last_world_us, -1);
  }
  write_bytes(p, std::vector<char>(1000, 'x'));
  {
    LogReader r(p);
    LogEvent ev;
    EXPECT_FALSE(r.next(ev));
    EXPECT_NE(r.problem().find("corrupt at byte 0: not an LCM game log"), std::string::npos) << r.problem();
  }
  std::filesystem::remove(p);
  EXPECT_THROW(LogReader("/dev/zero"), LogReadError);
  EXPECT_THROW(LogReader("/nonexistent/game.lcmlog"), LogReadError);
}

// Tests that corrupted message payloads are rejected without exceptions or huge allocations:
// array counts beyond the bytes there, negative string lengths, short buffers.
TEST(LogReader, DecodeRejectsCorruptPayloads) {
  auto good = encode(world(0, 2));
  rcll::world_state_t w;
  ASSERT_TRUE(decode_message(w, good));
  auto b = good;
  b[16] = 0x10;  // nrobots = 0x10000001: would allocate gigabytes
  EXPECT_FALSE(decode_message(w, b));
  b = good;
  b[16] = 0xff;  // negative nrobots
  EXPECT_FALSE(decode_message(w, b));
  for (std::size_t cut = 0; cut < good.size(); cut += 7) {
    std::vector<uint8_t> s(good.begin(), good.begin() + static_cast<long>(cut));
    EXPECT_FALSE(decode_message(w, s)) << cut;
  }
  rcll::report_event_t re{};
  re.section = "points";
  re.json = "{}";
  auto rb = encode(re);
  rcll::report_event_t out;
  ASSERT_TRUE(decode_message(out, rb));
  for (int i = 8; i < 12; ++i) rb[static_cast<std::size_t>(i)] = 0xff;  // section length -1
  EXPECT_FALSE(decode_message(out, rb));
  rb = encode(re);
  for (int i = 8; i < 12; ++i) rb[static_cast<std::size_t>(i)] = 0;  // section length 0
  EXPECT_FALSE(decode_message(out, rb));
  // section length INT_MIN: lcm-gen's L - 1 overflowed to INT_MAX and read 2 GB past the buffer
  // (scripts/fuzz game_log); lcmtypes/harden.cmake refuses every length below 1
  rb = encode(re);
  rb[8] = 0x80;
  for (int i = 9; i < 12; ++i) rb[static_cast<std::size_t>(i)] = 0;
  EXPECT_FALSE(decode_message(out, rb));
  // the same inside a nested struct and an array element: a machine's name in a world state
  rcll::world_state_t wm = world(0, 0);
  wm.nmachines = 1;
  wm.machines.resize(1);
  wm.machines[0].name = "C-BS";
  auto mb = encode(wm);
  ASSERT_TRUE(decode_message(w, mb));
  const std::string needle = std::string("\0\0\0\5C-BS", 8);
  const auto at = std::search(mb.begin(), mb.end(), needle.begin(), needle.end());
  ASSERT_NE(at, mb.end());
  *at = 0x80;
  EXPECT_FALSE(decode_message(w, mb));
  // every single-byte corruption of a world state decodes or is refused, never crashes
  for (std::size_t i = 0; i < good.size(); ++i)
    for (uint8_t v : {uint8_t{0}, uint8_t{0x7f}, uint8_t{0x80}, uint8_t{0xff}}) {
      auto c = good;
      c[i] = v;
      (void)decode_message(w, c);
    }
}
