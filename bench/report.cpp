#include "bench/report.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <vector>

#include "bench/cli.h"
#include "bus/exit_codes.h"

#include "bus/channels.h"
#include "bus/log_reader.h"
#include "domain/error.h"
#include "rcll/game_state_t.hpp"
#include "rcll/report_event_t.hpp"

namespace rcll::bench {
using nlohmann::json;
namespace fs = std::filesystem;

std::string sha256_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr);
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    if (in.gcount() > 0) EVP_DigestUpdate(ctx, buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_DigestFinal_ex(ctx, md, &len);
  EVP_MD_CTX_free(ctx);
  std::ostringstream os;
  for (unsigned int i = 0; i < len; ++i) os << std::hex << std::setw(2) << std::setfill('0') << static_cast<int>(md[i]);
  return os.str();
}

std::string scan_game_log(const std::string& log_path, const std::function<void(const bus::LogEvent&)>& on_event) {
  try {
    bus::LogReader log(log_path);
    bus::LogEvent ev;
    while (log.next(ev)) on_event(ev);
    return log.problem();
  } catch (const bus::LogReadError& e) {
    return e.what();
  }
}

ReportCollector::ReportCollector() { r_.sections["attention"] = json::array(); }

void ReportCollector::on_event(const bus::LogEvent& ev) {
  ++r_.log_events;
  ++r_.channels[ev.channel];
  if (bus::channel::kGameState.is(ev.channel)) {
    rcll::game_state_t gs;
    if (bus::decode_message(gs, ev.data)) {
      r_.score = {gs.points_cyan, gs.points_magenta};
      r_.final_phase = static_cast<int>(gs.phase);
      r_.overtime = gs.overtime;
    }
  } else if (bus::channel::kReport.is(ev.channel)) {
    rcll::report_event_t re;
    if (!bus::decode_message(re, ev.data)) return;
    json entry = json::parse(re.json, nullptr, false);
    if (entry.is_discarded()) entry = {{"unparsed", re.json}};
    if (entry.is_object() && !entry.contains("t")) entry["t"] = re.t;
    try {
      if (add_record(r_, re.section, entry)) return;
    } catch (const SchemaError& e) {
      r_.rejected_records.push_back({{"section", re.section}, {"record", entry}, {"why", e.what()}});
      return;
    }
    json& sec = r_.sections[re.section];
    if (!sec.is_array()) sec = json::array();
    sec.push_back(entry);
  }
}

Report ReportCollector::finish(const domain::Scenario& s, const RunResult& run, int64_t ticks,
                               const std::string& stop_reason, const std::string& mode, const std::string& log_problem,
                               const std::string& log_sha256) {
  Report r = std::move(r_);
  r.seed = s.seed;
  r.scenario = s.name;
  r.scenario_file = s.file;
  r.mode = mode;
  r.ticks = ticks;
  r.tick_ms = s.tick_ms;
  r.sim_seconds = static_cast<double>(ticks) * s.tick_ms / 1000.0;
  r.wall_seconds = run.wall_seconds;
  r.realtime_factor = run.wall_seconds > 0 ? static_cast<double>(ticks) * s.tick_ms / 1000.0 / run.wall_seconds : 0.0;
  r.stop_reason = stop_reason;
  r.log_sha256 = log_sha256;
  if (!log_problem.empty()) r.log_problem = log_problem;
  r.processes = run.processes;
  return r;
}

Report build_report(const domain::Scenario& s, const std::string& log_path, const RunResult& run, int64_t ticks,
                    const std::string& stop_reason, const std::string& mode) {
  ReportCollector rc;
  const std::string problem = scan_game_log(log_path, [&](const bus::LogEvent& ev) { rc.on_event(ev); });
  return rc.finish(s, run, ticks, stop_reason, mode, problem, sha256_file(log_path));
}

ReportAndAudit report_and_audit(const domain::Scenario& s, const std::string& log_path, const RunResult& run,
                                int64_t ticks, const std::string& stop_reason, const std::string& mode) {
  ReportCollector rc;
  AuditCollector ac(s);
  const std::string problem = scan_game_log(log_path, [&](const bus::LogEvent& ev) {
    rc.on_event(ev);
    ac.on_event(ev);
  });
  ReportAndAudit out{rc.finish(s, run, ticks, stop_reason, mode, problem, sha256_file(log_path)), {}};
  out.audit = ac.finish(out.report, problem);
  out.report.audit = out.audit.to_record();
  return out;
}

int load_run_report(const std::string& dir, bool force, Report& rep) {
  const fs::path p = fs::path(dir) / "report.json";
  try {
    rep = read_report_file(p.string());
  } catch (const SchemaError& e) {
    return bad_input(e);
  } catch (const domain::InputError& e) {
    std::fprintf(stderr, "rcll-bench: %s (is %s a run directory?)\n", e.what(), dir.c_str());
    return kExitBadInput;
  }
  const fs::path log = fs::path(dir) / "game.lcmlog";
  std::error_code ec;
  if (!fs::is_regular_file(log, ec)) {
    std::fprintf(stderr, "rcll-bench: %s: no game log to verify the report against%s\n", log.string().c_str(),
                 force ? " (--force: going on)" : " (--force to use the report anyway)");
    return force ? kExitOk : kExitBadInput;
  }
  const std::string have = sha256_file(log.string());
  if (have != rep.log_sha256) {
    std::fprintf(stderr, "rcll-bench: %s: SHA-256 %s does not match the report's log_sha256 %s: the log is not "
                 "the one this report was made from%s\n",
                 log.string().c_str(), have.substr(0, 16).c_str(), rep.log_sha256.substr(0, 16).c_str(),
                 force ? " (--force: going on)" : " (--force to go on anyway)");
    if (!force) return kExitBadInput;
  }
  return kExitOk;
}

std::string goal_table(const Report& report) {
  const std::map<std::string, GoalTally> rows = tally_goals(report.goals);
  std::ostringstream os;
  char line[256];
  std::snprintf(line, sizeof line, "%-26s %8s %8s %12s %12s %9s %10s\n", "goal class", "finished", "failed",
                "t finished", "t failed", "fail rate", "mean time");
  os << line;
  auto row = [&](const std::string& name, const GoalTally& r) {
    const int n = r.finished + r.failed;
    std::snprintf(line, sizeof line, "%-26s %8d %8d %11.1fs %11.1fs %8.1f%% %9.1fs\n", name.c_str(), r.finished,
                  r.failed, r.t_finished, r.t_failed, n ? 100.0 * r.failed / n : 0.0,
                  n ? (r.t_finished + r.t_failed) / n : 0.0);
    os << line;
  };
  GoalTally total;
  for (const auto& [cls, r] : rows) {
    row(cls, r);
    total += r;
  }
  row("total", total);
  return os.str();
}

std::string action_table(const Report& report) {
  struct Tally {
    int failed = 0;
    std::vector<double> done;  // seconds of each successful one
  };
  std::map<std::string, Tally> by;
  for (const auto& a : report.actions) {
    Tally& t = by[a.name];
    if (a.outcome == ActionOutcome::Final) t.done.push_back(a.end - a.start);
    else ++t.failed;
  }
  std::ostringstream os;
  char line[256];
  std::snprintf(line, sizeof line, "%-26s %8s %8s %9s %10s %10s %10s\n", "action", "done", "failed", "fail rate",
                "mean time", "median", "90 %");
  os << line;
  for (auto& [name, t] : by) {
    std::sort(t.done.begin(), t.done.end());
    const std::size_t n = t.done.size();
    double sum = 0;
    for (double d : t.done) sum += d;
    auto at = [&](double q) {  // nearest rank: the smallest time with at least q of them at or below it
      return n ? t.done[std::min(n, static_cast<std::size_t>(std::max(1.0, std::ceil(q * n)))) - 1] : 0.0;
    };
    std::snprintf(line, sizeof line, "%-26s %8zu %8d %8.1f%% %9.1fs %9.1fs %9.1fs\n", name.c_str(), n, t.failed,
                  n + t.failed ? 100.0 * t.failed / (n + t.failed) : 0.0, n ? sum / n : 0.0, at(0.5), at(0.9));
    os << line;
  }
  return os.str();
}

}  // namespace rcll::bench
