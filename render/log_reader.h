#pragma once
// Render's view of a game log: the bounded reader of bus/log_reader.h, with its problems
// turned into exceptions. An empty file, a file that is not an LCM log, a truncated or corrupt
// event, or timestamps going back (a frame needs game time to move forward) each give a
// LogError naming the file and the byte offset of the damage.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

#include "bus/log_reader.h"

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

/// One event of the log (offset, timestamp_us, channel, data).
using LogRecord = bus::LogEvent;

/// Opens a log for bus::LogReader, as a LogError if it cannot be opened.
std::unique_ptr<bus::LogReader> open_log(const std::string& path);

/// Checks an event just read: timestamps never go back (`last_us` is updated). Throws LogError.
void check_order(const std::string& path, const LogRecord& r, int64_t& last_us);

/// Throws the LogError for a reader that stopped: its problem, or "empty game log" when it
/// ended cleanly before any event.
[[noreturn]] void fail_stopped(const bus::LogReader& rd);

/// Reads a complete log in one pass: fn(record) for each event, in file order, until fn returns
/// false. Throws LogError naming the file and byte offset on an empty, foreign, truncated or
/// corrupt log (after fn has seen every event before the damage).
void read_game_log(const std::string& path, const std::function<bool(const LogRecord&)>& fn);

}  // namespace rcll::render
