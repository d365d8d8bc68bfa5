#pragma once
// Reading a game log (the LCM event-log format: per event a sync word 0xEDA1DA01, event number,
// timestamp in microseconds, channel length, data length, all big-endian, then channel and data)
// with clear errors: an empty file, a file that is not an LCM log, a truncated or corrupt event
// each give a LogError naming the file and the byte offset of the damage.
//
// All of render's log reading goes through LogReader (read_game_log is the one-pass wrapper),
// so a hardened shared reader can replace it in one place.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcll::render {

class LogError : public std::runtime_error {
 public:
  LogError(const std::string& file, uint64_t offset, const std::string& what);
  const std::string& file() const { return file_; }
  uint64_t offset() const { return offset_; }

 private:
  std::string file_;
  uint64_t offset_;
};

struct LogRecord {
  uint64_t offset = 0;        // byte offset of the event's sync word
  int64_t timestamp_us = 0;   // simulated time of the tick it was written in
  std::string channel;
  std::vector<uint8_t> data;
};

/// Bounds on what one event may hold (larger: corrupt).
constexpr uint32_t kMaxChannelBytes = 256;
constexpr uint32_t kMaxEventBytes = 16u << 20;

class LogReader {
 public:
  /// Opens the log; throws LogError if it cannot be opened.
  explicit LogReader(const std::string& path);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  enum class Status { Event, End, Partial };
  /// Reads the next event into `r`. End: the file ends exactly after the last event.
  /// Partial: the file ends inside an event (a log still being written, or truncated; the
  /// position stays at that event so a later call can read it once it is complete).
  /// Throws LogError on a corrupt event (bad sync word, impossible lengths, timestamps going
  /// back) and, for the first event, on a file that is not an LCM log.
  Status next(LogRecord& r);
  /// Throws the LogError for the state after next() returned Partial or End on an empty file
  /// (what a complete log must not be).
  [[noreturn]] void fail_incomplete() const;
  uint64_t offset() const { return offset_; }
  const std::string& path() const { return path_; }
  uint64_t events() const { return events_; }

 private:
  std::string path_;
  FILE* f_ = nullptr;
  uint64_t offset_ = 0, events_ = 0;
  uint64_t partial_need_ = 0;  // bytes the partial event needs in total
  int64_t last_ts_ = INT64_MIN;
  bool need_seek_ = true;
};

/// Reads a complete log in one pass: fn(record) for each event, in file order, until fn returns
/// false. Throws LogError naming the file and byte offset on an empty, foreign, truncated or
/// corrupt log (after fn has seen every event before the damage).
void read_game_log(const std::string& path, const std::function<bool(const LogRecord&)>& fn);

}  // namespace rcll::render
