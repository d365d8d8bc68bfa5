#pragma once
// A bounded reader of game logs (the LCM log file format, read here byte by byte rather than
// through lcm::LogFile, which trusts every length field). A game log is untrusted input: a
// truncated, corrupted or foreign file ends the reading with a problem that names the byte
// offset, never with a crash, a hang or a huge allocation.
//
//   LogReader r(path);                     // throws LogReadError if it cannot be opened
//   LogEvent ev;
//   while (r.next(ev)) { ... }             // ev.channel, ev.timestamp_us, ev.data
//   if (!r.problem().empty()) ...          // "truncated at byte 1234: ..." / "corrupt at byte ..."
//
// Messages are decoded with decode_message(), which rejects what does not decode exactly and
// bounds every array by the bytes that are there.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <rcll/world_state_t.hpp>

namespace rcll::bus {

class LogReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Largest event payload accepted, bytes (messages stay well under 64 KB; platform.md).
constexpr uint32_t kMaxLogEventBytes = 4u << 20;
/// Longest channel name accepted (LCM allows 63; the bus uses far shorter ones).
constexpr uint32_t kMaxLogChannelBytes = 255;

struct LogEvent {
  int64_t event_number = 0;
  int64_t timestamp_us = 0;  // simulated microseconds (the master stamps with game time)
  std::string channel;
  std::vector<uint8_t> data;
  uint64_t offset = 0;       // byte offset of the event's sync word in the file
};

class LogReader {
 public:
  /// Opens a regular file (a FIFO, device or directory is refused: LogReadError).
  explicit LogReader(const std::string& path);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  /// The next event; false at the end of the file or at the first problem (then problem()
  /// says what and where). A negative timestamp is corruption.
  bool next(LogEvent& ev);
  /// "" after a clean end; else e.g. "truncated at byte 5120 (inside an event of 900 bytes)".
  const std::string& problem() const { return problem_; }
  /// The problem is the end of the file inside an event (a log cut short, or still being written).
  bool truncated() const { return truncated_; }
  /// For a log still being written: after next() returned false at the end of the file or at an
  /// event the end cut short, the next call reads again from the start of that event. False
  /// (nothing changes) after a corruption, which no amount of waiting mends.
  bool follow();
  uint64_t problem_offset() const { return problem_offset_; }
  /// Events read so far, bytes consumed, latest timestamp (-1 before the first event).
  uint64_t events() const { return events_; }
  uint64_t bytes_read() const { return offset_; }
  int64_t last_timestamp_us() const { return last_ts_; }
  const std::string& path() const { return path_; }

 private:
  bool fail(uint64_t at, const std::string& what);
  bool fail_sync(uint64_t at);
  bool fail_truncated(uint64_t at, const std::string& what);
  std::string path_;
  std::FILE* f_ = nullptr;
  uint64_t offset_ = 0, events_ = 0, problem_offset_ = 0;
  int64_t last_ts_ = -1;
  std::string problem_;
  bool truncated_ = false;
};

/// What a whole log holds: for render/report to say which range of the game they can use.
struct LogSummary {
  uint64_t events = 0, bytes = 0;
  int64_t first_world_us = -1, last_world_us = -1;  // WORLD_STATE range (-1: none)
  std::string problem;                               // as LogReader::problem()
};
LogSummary summarize_log(const std::string& path);

/// Pre-check of the array counts of a world_state_t encoding against its length, so that a
/// corrupted count cannot make the decoder allocate more than a few times the message size.
bool world_state_counts_plausible(const uint8_t* data, std::size_t len);

/// Decodes an LCM message; false if it does not decode to exactly len bytes, throws, or (for
/// world_state_t) carries implausible counts. Never throws.
template <class T>
bool decode_message(T& msg, const std::vector<uint8_t>& data) {
  if (data.size() > kMaxLogEventBytes) return false;
  if constexpr (std::is_same_v<T, rcll::world_state_t>)
    if (!world_state_counts_plausible(data.data(), data.size())) return false;
  try {
    return msg.decode(data.data(), 0, static_cast<int>(data.size())) == static_cast<int>(data.size());
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace rcll::bus
