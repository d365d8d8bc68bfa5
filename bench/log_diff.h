#pragma once
// `rcll-bench diff A B`: where two game logs part. Same scenario and seed give byte-identical
// logs (the determinism contract; scripts/hash-guard only says *that* a hash changed); this says
// where and how they differ:
//   - the first event (index, simulated time, channel, size, first differing payload byte), after
//     how many identical events;
//   - the first REPORT records that differ (goals, actions, faults, points ... as JSON), with the
//     records both logs share just before them: usually what a change did first that a reader can
//     follow (the first differing event is mostly a sim or skill message);
//   - the channels whose event counts differ, and both final scores.
// Both logs are streamed (two passes each), never loaded whole; a truncated or corrupt log is
// compared up to its problem, which is named.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rcll::bench {

/// One side of a difference: an event or a REPORT record as found in one log.
struct DiffSide {
  bool present = false;      // false: this log had ended (or stopped at its problem) here
  int64_t index = 0;         // 1-based event number (records: 1-based record number)
  double t = 0;              // simulated seconds
  std::string channel;       // events: the channel; records: the section
  std::size_t bytes = 0;     // events: payload bytes
  std::string text;          // records: the record's JSON
};

struct LogSideSummary {
  std::string path;
  uint64_t events = 0, records = 0;
  double last_t = 0;
  std::string problem;       // as bus::LogReader::problem() ("" = clean end)
  bool have_score = false;
  int score_cyan = 0, score_magenta = 0;
};

struct LogDiff {
  LogSideSummary a, b;
  bool identical = false;               // same events, same bytes, both ended cleanly
  uint64_t common_events = 0;           // identical events before the first difference
  DiffSide event_a, event_b;            // the first differing event of each log
  long long first_byte = -1;            // same channel and size: first differing payload byte
  uint64_t common_records = 0;          // identical REPORT records before the first differing one
  std::vector<DiffSide> context;        // the last identical records before it (oldest first)
  DiffSide record_a, record_b;          // the first differing records (present = false: none)
  bool records_differ = false;
  std::map<std::string, std::pair<uint64_t, uint64_t>> channel_counts;  // only the channels that differ
};

/// Compares two game logs (bare files). `context`: how many identical records before the first
/// differing one to keep. Throws bus::LogReadError if one cannot be opened.
LogDiff diff_logs(const std::string& a, const std::string& b, int context);
/// The diff as text (what `rcll-bench diff` prints).
std::string format_log_diff(const LogDiff& d);
/// The diff as JSON (`--json FILE`): the fields of LogDiff; absent sides are null.
nlohmann::json log_diff_json(const LogDiff& d);
/// `rcll-bench diff A B`: A and B are run directories or game.lcmlog files, or two folders of run
/// directories (paired by scenario label, layout and seed, compared by log hash). Exit 0
/// identical, 1 they differ, 2 bad input (a path that is no log or run directory, an unreadable
/// file, a folder without games, a folder against a log).
/// json_out: also write the result as JSON there ("" = no); a file that cannot be written is exit 2.
int cmd_diff(const std::string& a, const std::string& b, int context, const std::string& json_out = "");

}  // namespace rcll::bench
