#include "bus/log_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "bus/channels.h"

namespace rcll::bus {

namespace {
constexpr uint32_t kSync = 0xEDA1DA01u;

uint64_t be(const uint8_t* p, int n) {
  uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
  return v;
}
}  // namespace

LogReader::LogReader(const std::string& path) : path_(path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw LogReadError(path + ": cannot open the game log: " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw LogReadError(path + ": the game log is not a regular file");
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw LogReadError(path + ": cannot open the game log: " + std::strerror(errno));
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw LogReadError(path + ": the game log is not a regular file");
  }
  f_ = ::fdopen(fd, "rb");
  if (!f_) {
    ::close(fd);
    throw LogReadError(path + ": cannot open the game log");
  }
}

LogReader::~LogReader() {
  if (f_) std::fclose(f_);
}

bool LogReader::fail(uint64_t at, const std::string& what) {
  problem_offset_ = at;
  problem_ = what;
  return false;
}

bool LogReader::fail_sync(uint64_t at) {
  return fail(at, "corrupt at byte " + std::to_string(at) +
                      (events_ == 0 ? ": not an LCM game log (no sync word)"
                                    : ": no sync word where event " + std::to_string(events_ + 1) + " should begin"));
}

bool LogReader::fail_truncated(uint64_t at, const std::string& what) {
  truncated_ = true;
  return fail(at, what);
}

bool LogReader::follow() {
  if (!problem_.empty() && !truncated_) return false;
  problem_.clear();
  truncated_ = false;
  std::clearerr(f_);
  return std::fseek(f_, static_cast<long>(offset_), SEEK_SET) == 0;
}

bool LogReader::next(LogEvent& ev) {
  if (!problem_.empty() || !f_) return false;
  const uint64_t start = offset_;
  uint8_t h[28];
  std::size_t got = std::fread(h, 1, sizeof h, f_);
  if (got == 0 && std::feof(f_)) return false;  // clean end
  // A foreign file shows itself in its first bytes, complete header or not.
  for (std::size_t i = 0; i < std::min<std::size_t>(got, 4); ++i)
    if (h[i] != static_cast<uint8_t>(kSync >> (24 - 8 * i))) return fail_sync(start);
  if (got < sizeof h)
    return fail_truncated(start, "truncated at byte " + std::to_string(start + got) + " (inside the header of event " +
                           std::to_string(events_ + 1) + " at byte " + std::to_string(start) + ")");
  const int64_t number = static_cast<int64_t>(be(h + 4, 8));
  const int64_t ts = static_cast<int64_t>(be(h + 12, 8));
  const uint32_t clen = static_cast<uint32_t>(be(h + 20, 4)), dlen = static_cast<uint32_t>(be(h + 24, 4));
  if (clen == 0 || clen > kMaxLogChannelBytes)
    return fail(start, "corrupt at byte " + std::to_string(start + 20) + ": channel name length " + std::to_string(clen));
  if (dlen > kMaxLogEventBytes)
    return fail(start, "corrupt at byte " + std::to_string(start + 24) + ": event of " + std::to_string(dlen) +
                           " bytes (limit " + std::to_string(kMaxLogEventBytes) + ")");
  // (timestamps may go backwards in logs written by other tools; only a negative one is corrupt)
  if (ts < 0)
    return fail(start, "corrupt at byte " + std::to_string(start + 12) + ": negative timestamp " + std::to_string(ts));
  ev.channel.resize(clen);
  ev.data.resize(dlen);
  std::size_t c = std::fread(ev.channel.data(), 1, clen, f_);
  std::size_t d = c == clen ? std::fread(ev.data.data(), 1, dlen, f_) : 0;
  if (c < clen || d < dlen)
    return fail_truncated(start, "truncated at byte " + std::to_string(start + 28 + c + d) + " (inside event " +
                           std::to_string(events_ + 1) + " on " + (c == clen ? ev.channel : std::string("?")) +
                           ", which begins at byte " + std::to_string(start) + ")");
  for (char ch : ev.channel)
    if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) > 0x7e)
      return fail(start, "corrupt at byte " + std::to_string(start + 28) + ": channel name is not printable");
  ev.event_number = number;
  ev.timestamp_us = ts;
  ev.offset = start;
  offset_ = start + 28 + clen + dlen;
  last_ts_ = std::max(last_ts_, ts);
  ++events_;
  return true;
}

LogSummary summarize_log(const std::string& path) {
  LogSummary s;
  LogReader r(path);
  LogEvent ev;
  rcll::world_state_t ws;
  while (r.next(ev)) {
    if (!channel::kWorldState.is(ev.channel)) continue;
    if (!decode_message(ws, ev.data)) {
      s.problem = "corrupt at byte " + std::to_string(ev.offset) + ": a WORLD_STATE message that does not decode";
      break;
    }
    if (s.first_world_us < 0) s.first_world_us = ev.timestamp_us;
    s.last_world_us = ev.timestamp_us;
  }
  if (s.problem.empty()) s.problem = r.problem();
  s.events = r.events();
  s.bytes = r.bytes_read();
  return s;
}

bool world_state_counts_plausible(const uint8_t* p, std::size_t len) {
  // fingerprint 8, time_us 8, nrobots 4, robots (59 bytes each), nworkpieces 4, workpieces
  // (variable), nmachines 4, machines (at least 32 bytes each)
  constexpr std::size_t kRobot = 1 + 4 + 6 * 8 + 4 + 1 + 1;
  constexpr std::size_t kMinMachine = 4 + 1 + 1 + 1 + 5 * 4 + 1 + 1 + 3;
  std::size_t pos = 16;
  auto i32 = [&](int64_t& v) {
    if (pos + 4 > len) return false;
    v = static_cast<int32_t>(be(p + pos, 4));
    pos += 4;
    return true;
  };
  int64_t n = 0;
  if (!i32(n) || n < 0 || static_cast<uint64_t>(n) > (len - pos) / kRobot) return false;
  pos += static_cast<std::size_t>(n) * kRobot;
  if (!i32(n) || n < 0 || static_cast<uint64_t>(n) > (len - pos) / 29) return false;
  for (int64_t i = 0; i < n; ++i) {
    if (pos + 6 > len) return false;
    const int nrings = static_cast<int8_t>(p[pos + 5]);
    if (nrings < 0) return false;
    pos += 6 + static_cast<std::size_t>(nrings) + 2;
    int64_t sl = 0;
    if (!i32(sl) || sl < 1 || static_cast<uint64_t>(sl) > len - pos) return false;
    pos += static_cast<std::size_t>(sl) + 1 + 16;
    if (pos > len) return false;
  }
  if (!i32(n) || n < 0 || static_cast<uint64_t>(n) > (len - pos) / kMinMachine) return false;
  return true;
}

}  // namespace rcll::bus
