#include "render/log_reader.h"

#include <memory>
#include <string>

namespace rcll::render {

LogError::LogError(const std::string& file, uint64_t offset, const std::string& what)
    : std::runtime_error(file + ": byte " + std::to_string(offset) + ": " + what), file_(file), offset_(offset) {}

std::unique_ptr<bus::LogReader> open_log(const std::string& path) {
  try {
    return std::make_unique<bus::LogReader>(path);
  } catch (const bus::LogReadError& e) {
    std::string what = e.what();  // "PATH: why"; LogError names the file itself
    if (what.rfind(path + ": ", 0) == 0) what.erase(0, path.size() + 2);
    throw LogError(path, 0, what);
  }
}

void check_order(const std::string& path, const LogRecord& r, int64_t& last_us) {
  if (r.timestamp_us < last_us)
    throw LogError(path, r.offset, "corrupt log: timestamp " + std::to_string(r.timestamp_us) + " us goes back in time");
  last_us = r.timestamp_us;
}

void fail_stopped(const bus::LogReader& rd) {
  if (rd.problem().empty()) throw LogError(rd.path(), 0, "empty game log (no events)");
  throw LogError(rd.path(), rd.problem_offset(), rd.problem());
}

void read_game_log(const std::string& path, const std::function<bool(const LogRecord&)>& fn) {
  std::unique_ptr<bus::LogReader> rd = open_log(path);
  LogRecord r;
  int64_t last_us = INT64_MIN;
  while (rd->next(r)) {
    check_order(path, r, last_us);
    if (!fn(r)) return;
  }
  if (!rd->problem().empty() || rd->events() == 0) fail_stopped(*rd);
}

}  // namespace rcll::render
