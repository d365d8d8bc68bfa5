#include "bench/log_diff.h"

#include <algorithm>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench/json_file.h"
#include "bench/results.h"
#include "bus/channels.h"
#include "bus/exit_codes.h"
#include "bus/log_reader.h"

namespace rcll::bench {
namespace fs = std::filesystem;

namespace {

double seconds(int64_t us) { return static_cast<double>(us) / 1e6; }

/// Pass 1: both logs event by event.
void diff_events(bus::LogReader& ra, bus::LogReader& rb, LogDiff& d) {
  std::map<std::string, std::pair<uint64_t, uint64_t>> counts;
  bus::LogEvent ea, eb;
  bool parted = false;
  auto score = [](const bus::LogEvent& ev, LogSideSummary& s) {
    if (!bus::channel::kGameState.is(ev.channel)) return;
    rcll::game_state_t gs;
    if (!bus::decode_message(gs, ev.data)) return;
    s.have_score = true;
    s.score_cyan = gs.points_cyan;
    s.score_magenta = gs.points_magenta;
  };
  for (;;) {
    const bool ha = ra.next(ea), hb = rb.next(eb);
    if (!ha && !hb) break;
    if (ha) {
      ++counts[ea.channel].first;
      d.a.last_t = seconds(ea.timestamp_us);
      score(ea, d.a);
    }
    if (hb) {
      ++counts[eb.channel].second;
      d.b.last_t = seconds(eb.timestamp_us);
      score(eb, d.b);
    }
    if (parted) continue;
    if (ha && hb && ea.channel == eb.channel && ea.timestamp_us == eb.timestamp_us && ea.data == eb.data) {
      ++d.common_events;
      continue;
    }
    parted = true;
    auto side = [&](bool has, const bus::LogEvent& ev, DiffSide& s) {
      s.present = has;
      s.index = static_cast<int64_t>(d.common_events) + 1;
      if (!has) return;
      s.t = seconds(ev.timestamp_us);
      s.channel = ev.channel;
      s.bytes = ev.data.size();
    };
    side(ha, ea, d.event_a);
    side(hb, eb, d.event_b);
    if (ha && hb && ea.channel == eb.channel && ea.data.size() == eb.data.size())
      for (std::size_t k = 0; k < ea.data.size(); ++k)
        if (ea.data[k] != eb.data[k]) {
          d.first_byte = static_cast<long long>(k);
          break;
        }
  }
  d.a.events = ra.events();
  d.b.events = rb.events();
  d.a.problem = ra.problem();
  d.b.problem = rb.problem();
  for (const auto& [ch, n] : counts)
    if (n.first != n.second) d.channel_counts[ch] = n;
  d.identical = !parted && d.a.problem.empty() && d.b.problem.empty();
}

/// The next REPORT record of a log (false at its end).
bool next_record(bus::LogReader& r, DiffSide& s, uint64_t& count) {
  bus::LogEvent ev;
  while (r.next(ev)) {
    if (!bus::channel::kReport.is(ev.channel)) continue;
    rcll::report_event_t re;
    s = DiffSide{};
    s.present = true;
    s.index = static_cast<int64_t>(++count);
    s.t = seconds(ev.timestamp_us);
    if (bus::decode_message(re, ev.data)) {
      s.channel = re.section;
      s.t = re.t;
      s.text = re.json;
    } else {
      s.channel = "?";
      s.text = "(a REPORT event that does not decode, " + std::to_string(ev.data.size()) + " bytes)";
    }
    return true;
  }
  return false;
}

/// Pass 2: the REPORT records of both logs, in order.
void diff_records(bus::LogReader& ra, bus::LogReader& rb, int context, LogDiff& d) {
  std::deque<DiffSide> last;
  DiffSide sa, sb;
  uint64_t na = 0, nb = 0;
  for (;;) {
    const bool ha = next_record(ra, sa, na), hb = next_record(rb, sb, nb);
    if (!ha && !hb) break;
    if (ha && hb && sa.channel == sb.channel && sa.t == sb.t && sa.text == sb.text) {
      ++d.common_records;
      last.push_back(sa);
      if (static_cast<int>(last.size()) > context) last.pop_front();
      continue;
    }
    d.records_differ = true;
    d.record_a = ha ? sa : DiffSide{};
    d.record_b = hb ? sb : DiffSide{};
    if (!ha) d.record_a.index = static_cast<int64_t>(na) + 1;
    if (!hb) d.record_b.index = static_cast<int64_t>(nb) + 1;
    break;
  }
  while (next_record(ra, sa, na)) {}
  while (next_record(rb, sb, nb)) {}
  d.a.records = na;
  d.b.records = nb;
  d.context.assign(last.begin(), last.end());
}

// At most n characters of s, from a little before character `at` (where two records part).
std::string clip(const std::string& s, std::size_t at = 0, std::size_t n = 400) {
  if (s.size() <= n) return s;
  const std::size_t from = at > n / 3 ? std::min(at - n / 3, s.size() - n) : 0;
  return (from ? "... " : "") + s.substr(from, n) + (from + n < s.size() ? " ..." : "") + " (" +
         std::to_string(s.size()) + " characters)";
}

std::size_t first_difference(const std::string& a, const std::string& b) {
  std::size_t k = 0;
  while (k < a.size() && k < b.size() && a[k] == b[k]) ++k;
  return k;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string record_line(const DiffSide& s, std::size_t at = 0) {
  return s.channel + ", sim " + fmt("%.1f", s.t) + " s: " + clip(s.text, at);
}

std::string log_path(const std::string& p) {
  std::error_code ec;
  if (fs::is_directory(p, ec)) return (fs::path(p) / "game.lcmlog").string();
  return p;
}

}  // namespace

LogDiff diff_logs(const std::string& a, const std::string& b, int context) {
  LogDiff d;
  d.a.path = a;
  d.b.path = b;
  {
    bus::LogReader ra(a), rb(b);
    diff_events(ra, rb, d);
  }
  bus::LogReader ra(a), rb(b);
  diff_records(ra, rb, context < 0 ? 0 : context, d);
  return d;
}

std::string format_log_diff(const LogDiff& d) {
  std::ostringstream o;
  for (const auto* s : {&d.a, &d.b}) {
    o << (s == &d.a ? "A " : "B ") << s->path << ": " << s->events << " events, " << s->records
      << " report records, up to sim " << fmt("%.1f", s->last_t) << " s";
    if (!s->problem.empty()) o << "; the log stops: " << s->problem;
    o << "\n";
  }
  if (d.identical) {
    o << "identical: the same " << d.common_events << " events, byte for byte\n";
    return o.str();
  }
  if (!d.event_a.present && !d.event_b.present) {  // same events as far as both go; a problem cut one short
    o << "the " << d.common_events << " events both logs have are identical; a log stops early (above)\n";
  } else {
    o << "the logs part at event " << d.event_a.index << ", after " << d.common_events << " identical events\n";
    for (const auto* s : {&d.event_a, &d.event_b}) {
      o << "  " << (s == &d.event_a ? "A" : "B") << ": ";
      if (!s->present) o << "(no more events)";
      else o << "sim " << fmt("%.1f", s->t) << " s, " << s->channel << ", " << s->bytes << " bytes";
      o << "\n";
    }
    if (d.first_byte >= 0) o << "  same channel and size; the payloads first differ at byte " << d.first_byte << "\n";
  }
  if (d.records_differ) {
    o << "the first report records that differ, after " << d.common_records << " identical ones";
    if (!d.context.empty()) o << " (the last " << d.context.size() << " of them first)";
    o << ":\n";
    for (const DiffSide& c : d.context) o << "  = " << record_line(c) << "\n";
    const bool both = d.record_a.present && d.record_b.present && d.record_a.channel == d.record_b.channel;
    const std::size_t at = both ? first_difference(d.record_a.text, d.record_b.text) : 0;
    for (const auto* s : {&d.record_a, &d.record_b}) {
      o << "  " << (s == &d.record_a ? "A" : "B") << " record " << s->index << ": ";
      o << (s->present ? record_line(*s, at) : std::string("(no more records)")) << "\n";
    }
    if (both && at < std::max(d.record_a.text.size(), d.record_b.text.size()))
      o << "  (the two " << d.record_a.channel << " records first differ at character " << at + 1 << ")\n";
  } else {
    o << "the " << d.common_records << " report records are identical\n";
  }
  if (!d.channel_counts.empty()) {
    o << "events per channel where the counts differ (A / B):\n";
    std::size_t w = 0;
    for (const auto& [ch, n] : d.channel_counts) w = std::max(w, ch.size());
    for (const auto& [ch, n] : d.channel_counts)
      o << "  " << ch << std::string(w - ch.size() + 2, ' ') << n.first << " / " << n.second << "\n";
  }
  auto score = [](const LogSideSummary& s) {
    return s.have_score ? "cyan " + std::to_string(s.score_cyan) + ", magenta " + std::to_string(s.score_magenta)
                        : std::string("no GAME_STATE");
  };
  o << "final score: A " << score(d.a) << "; B " << score(d.b) << "\n";
  return o.str();
}

namespace {
nlohmann::json side_json(const DiffSide& s) {
  if (!s.present) return nullptr;
  nlohmann::json j{{"index", s.index}, {"t", s.t}, {"channel", s.channel}};
  if (s.text.empty()) j["bytes"] = s.bytes;
  else j["record"] = s.text;
  return j;
}

nlohmann::json summary_json(const LogSideSummary& s) {
  nlohmann::json j{{"path", s.path}, {"events", s.events}, {"records", s.records}, {"last_t", s.last_t}, {"problem", s.problem}};
  if (s.have_score) j["score"] = {{"cyan", s.score_cyan}, {"magenta", s.score_magenta}};
  return j;
}

}  // namespace

nlohmann::json log_diff_json(const LogDiff& d) {
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& [ch, n] : d.channel_counts) counts[ch] = {n.first, n.second};
  nlohmann::json context = nlohmann::json::array();
  for (const DiffSide& c : d.context) context.push_back(side_json(c));
  return {{"identical", d.identical}, {"a", summary_json(d.a)}, {"b", summary_json(d.b)},
          {"common_events", d.common_events}, {"first_event", {{"a", side_json(d.event_a)}, {"b", side_json(d.event_b)}}},
          {"first_byte", d.first_byte}, {"common_records", d.common_records}, {"context", context},
          {"first_record", {{"a", side_json(d.record_a)}, {"b", side_json(d.record_b)}}},
          {"records_differ", d.records_differ}, {"channel_counts", counts}};
}

namespace {
bool is_folder_of_runs(const std::string& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && !fs::exists(fs::path(p) / "game.lcmlog", ec) &&
         !fs::exists(fs::path(p) / "report.json", ec);
}

std::string short_hash(const std::string& h) { return h.empty() ? std::string("(no log hash)") : h.substr(0, 16); }

/// Two folders of games (batches, sweeps, any folder of run directories), paired by scenario
/// label, layout and seed (compare's key plus the label), by their logs' hashes; the first differing pair
/// whose logs are both kept is diffed in full.
int diff_folders(const std::string& a, const std::string& b, int context, const std::string& json_out) {
  std::vector<GameRow> rows[2];
  std::vector<Gap> gaps[2];
  std::map<std::string, const GameRow*> by_key[2];
  const std::string root[2] = {a, b};
  for (int k = 0; k < 2; ++k) {
    collect({root[k]}, rows[k], gaps[k]);
    if (rows[k].empty()) {
      std::fprintf(stderr, "rcll-bench diff: %s: no run directories in it (nor a game.lcmlog)\n", root[k].c_str());
      return kExitBadInput;
    }
    for (const GameRow& r : rows[k]) by_key[k].emplace(r.label + " " + r.key(), &r);  // the first of a duplicate
  }
  struct Differ {
    std::string game;  // the pairing key: label, layout and seed
    const GameRow *a, *b;
  };
  std::vector<Differ> differ;
  std::vector<std::string> only[2];
  std::size_t pairs = 0;
  for (const auto& [key, ra] : by_key[0]) {
    auto it = by_key[1].find(key);
    if (it == by_key[1].end()) {
      only[0].push_back(key);
      continue;
    }
    ++pairs;
    if (ra->log_sha256.empty() || ra->log_sha256 != it->second->log_sha256) differ.push_back({key, ra, it->second});
  }
  for (const auto& [key, rb] : by_key[1])
    if (!by_key[0].count(key)) only[1].push_back(key);
  std::ostringstream o;
  for (int k = 0; k < 2; ++k) {
    o << (k ? "B " : "A ") << root[k] << ": " << rows[k].size() << " games";
    if (!gaps[k].empty()) o << ", " << gaps[k].size() << " run directories missing or unreadable (first: " << gaps[k][0].dir << ": " << gaps[k][0].why << ")";
    o << "\n";
  }
  o << pairs << " pairs (by scenario, layout and seed): " << pairs - differ.size() << " with identical logs, " << differ.size()
    << " differ\n";
  constexpr std::size_t kList = 20;
  for (std::size_t k = 0; k < differ.size() && k < kList; ++k)
    o << "  " << differ[k].game << ": A " << short_hash(differ[k].a->log_sha256) << ", B "
      << short_hash(differ[k].b->log_sha256) << "  (" << differ[k].a->dir << " | " << differ[k].b->dir << ")\n";
  if (differ.size() > kList) o << "  ... and " << differ.size() - kList << " more\n";
  for (int k = 0; k < 2; ++k)
    if (!only[k].empty())
      o << "only in " << (k ? "B" : "A") << " (" << only[k].size() << "): " << only[k][0]
        << (only[k].size() > 1 ? ", ..." : "") << "\n";
  const bool same = differ.empty() && only[0].empty() && only[1].empty() && gaps[0].empty() && gaps[1].empty();
  nlohmann::json jd = nlohmann::json::array(), jonly[2] = {nlohmann::json::array(), nlohmann::json::array()};
  for (const Differ& p : differ)
    jd.push_back({{"game", p.game}, {"a", {{"dir", p.a->dir}, {"log_sha256", p.a->log_sha256}}},
                  {"b", {{"dir", p.b->dir}, {"log_sha256", p.b->log_sha256}}}});
  for (int k = 0; k < 2; ++k)
    for (const auto& key : only[k]) jonly[k].push_back(key);
  nlohmann::json j{{"identical", same}, {"games", {rows[0].size(), rows[1].size()}}, {"pairs", pairs},
                   {"differ", jd}, {"only_in_a", jonly[0]}, {"only_in_b", jonly[1]},
                   {"gaps", {gaps[0].size(), gaps[1].size()}}};
  bool diffed = false;  // the first differing pair whose logs are both kept, in full
  for (const Differ& p : differ) {
    const std::string la = log_path(p.a->dir), lb = log_path(p.b->dir);
    std::error_code ec;
    if (!fs::exists(la, ec) || !fs::exists(lb, ec)) continue;
    diffed = true;
    o << "\nthe first pair whose logs are kept, " << p.game << ":\n";
    try {
      const LogDiff d = diff_logs(la, lb, context);
      o << format_log_diff(d);
      j["first_pair"] = log_diff_json(d);
    } catch (const bus::LogReadError& e) {
      o << "  (cannot read: " << e.what() << ")\n";
    }
    break;
  }
  if (!differ.empty() && !diffed)
    o << "(no differing pair has both logs kept, e.g. batch --no-logs: only the hashes are compared)\n";
  std::fputs(o.str().c_str(), stdout);
  if (!write_json_file(json_out, j, "rcll-bench diff")) return kExitBadInput;
  return same ? kExitOk : kExitFailure;
}
}  // namespace

int cmd_diff(const std::string& a, const std::string& b, int context, const std::string& json_out) {
  if (is_folder_of_runs(a) || is_folder_of_runs(b)) {
    if (!(is_folder_of_runs(a) && is_folder_of_runs(b))) {
      std::fprintf(stderr, "rcll-bench diff: give two logs (run directories or game.lcmlog files) or two folders of run "
                           "directories, not one of each\n");
      return kExitBadInput;
    }
    try {
      return diff_folders(a, b, context, json_out);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rcll-bench diff: %s\n", e.what());
      return kExitBadInput;
    }
  }
  const std::string la = log_path(a), lb = log_path(b);
  for (const auto& [given, path] : {std::pair{a, la}, std::pair{b, lb}}) {
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      const bool missing = !ec || ec == std::errc::no_such_file_or_directory;
      std::fprintf(stderr, "rcll-bench diff: %s: %s\n", given.c_str(),
                   !missing         ? ec.message().c_str()
                   : path == given ? "no such file (expected a game.lcmlog or a run directory)"
                                   : "no game.lcmlog in it (is this a run directory? batch --no-logs deletes them)");
      return kExitBadInput;
    }
  }
  try {
    const LogDiff d = diff_logs(la, lb, context);
    for (const LogSideSummary* s : {&d.a, &d.b})
      if (s->events == 0 && !s->problem.empty()) {  // not a game log at all (a text file, another format)
        std::fprintf(stderr, "rcll-bench diff: %s: not a game log (%s)\n", s->path.c_str(), s->problem.c_str());
        return kExitBadInput;
      }
    std::fputs(format_log_diff(d).c_str(), stdout);
    if (!write_json_file(json_out, log_diff_json(d), "rcll-bench diff")) return kExitBadInput;
    return d.identical ? kExitOk : kExitFailure;
  } catch (const bus::LogReadError& e) {
    std::fprintf(stderr, "rcll-bench diff: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace rcll::bench
