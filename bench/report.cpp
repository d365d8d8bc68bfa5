#include "bench/report.h"

#include <openssl/evp.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "bus/channels.h"
#include "bus/log_reader.h"
#include "domain/error.h"
#include "rcll/game_state_t.hpp"
#include "rcll/report_event_t.hpp"

namespace rcll::bench {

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

nlohmann::json build_report(const domain::Scenario& s, const std::string& log_path, const RunResult& run,
                            int64_t ticks, const std::string& stop_reason, const std::string& mode) {
  using nlohmann::json;
  json r;
  r["seed"] = s.seed;
  r["scenario"] = s.name;
  r["scenario_file"] = s.file;
  r["mode"] = mode;
  r["ticks"] = ticks;
  r["tick_ms"] = s.tick_ms;
  r["sim_seconds"] = static_cast<double>(ticks) * s.tick_ms / 1000.0;
  r["wall_seconds"] = run.wall_seconds;
  r["realtime_factor"] = run.wall_seconds > 0 ? static_cast<double>(ticks) * s.tick_ms / 1000.0 / run.wall_seconds : 0.0;
  r["stop_reason"] = stop_reason;
  r["log_sha256"] = sha256_file(log_path);
  json score = {{"cyan", 0}, {"magenta", 0}};
  std::map<std::string, json> sections;
  for (const char* k : {"points", "orders", "faults", "goals", "actions", "attention", "phase_totals"})
    sections[k] = json::array();
  uint64_t events = 0;
  std::map<std::string, uint64_t> per_channel;
  std::string problem;
  try {
    bus::LogReader log(log_path);
    bus::LogEvent ev;
    rcll::game_state_t gs;
    rcll::report_event_t re;
    while (log.next(ev)) {
      ++events;
      ++per_channel[ev.channel];
      if (bus::channel::kGameState.is(ev.channel)) {
        if (bus::decode_message(gs, ev.data)) {
          score["cyan"] = gs.points_cyan;
          score["magenta"] = gs.points_magenta;
          r["final_phase"] = static_cast<int>(gs.phase);
          r["overtime"] = gs.overtime;
        }
      } else if (bus::channel::kReport.is(ev.channel)) {
        if (bus::decode_message(re, ev.data)) {
          json entry = json::parse(re.json, nullptr, false);
          if (entry.is_discarded()) entry = {{"unparsed", re.json}};
          if (entry.is_object() && !entry.contains("t")) entry["t"] = re.t;
          if (!sections.count(re.section)) sections[re.section] = json::array();
          sections[re.section].push_back(entry);
        }
      }
    }
    problem = log.problem();
  } catch (const bus::LogReadError& e) {
    problem = e.what();
  }
  if (!problem.empty()) r["log_problem"] = problem;
  r["score"] = score;
  r["log_events"] = events;
  r["channels"] = per_channel;
  for (auto& [k, v] : sections) r[k] = v;
  json procs = json::array();
  for (const auto& p : run.processes)
    procs.push_back({{"name", p.name}, {"exit_status", p.exit_status}, {"exit_code", p.exit_code},
                     {"max_rss_kb", p.max_rss_kb}, {"starts", p.starts}});
  r["processes"] = procs;
  return r;
}

std::string report_shape_problem(const nlohmann::json& j) {
  if (!j.is_object()) return "expected a JSON object at the top level";
  if (!j.contains("scenario") || !j["scenario"].is_string()) return "key 'scenario': expected a string";
  if (!j.contains("seed") || !j["seed"].is_number_unsigned()) return "key 'seed': expected an integer >= 0";
  if (!j.contains("score") || !j["score"].is_object()) return "key 'score': expected an object {cyan, magenta}";
  for (const char* t : {"cyan", "magenta"})
    if (!j["score"].contains(t) || !j["score"][t].is_number_integer() || std::llabs(j["score"][t].get<long long>()) > 1000000)
      return std::string("key 'score.") + t + "': expected an integer";
  if (!j.contains("log_sha256") || !j["log_sha256"].is_string() || j["log_sha256"].get<std::string>().size() != 64)
    return "key 'log_sha256': expected a SHA-256 hex string";
  for (const char* k : {"wall_seconds", "realtime_factor", "sim_seconds"})
    if (!j.contains(k) || !j[k].is_number()) return std::string("key '") + k + "': expected a number";
  if (!j.contains("processes") || !j["processes"].is_array()) return "key 'processes': expected an array";
  for (const auto& p : j["processes"])
    if (!p.is_object() || !p.contains("name") || !p["name"].is_string() || !p.contains("max_rss_kb") ||
        !p["max_rss_kb"].is_number_integer())
      return "key 'processes': expected objects with name (string) and max_rss_kb (integer)";
  for (const char* k : {"points", "goals", "actions", "faults"})
    if (j.contains(k) && !j[k].is_array()) return std::string("key '") + k + "': expected an array";
  if (j.contains("goals"))
    for (const auto& g : j["goals"])
      if (!g.is_object()) return "key 'goals': expected objects";
  return "";
}

std::string goal_table(const nlohmann::json& report) {
  struct Row {
    int finished = 0, failed = 0;
    double t_finished = 0, t_failed = 0;
  };
  std::map<std::string, Row> rows;
  if (report.contains("goals") && report["goals"].is_array())
    for (const auto& g : report["goals"]) {
      if (!g.is_object()) continue;
      auto str = [&](const char* k, const char* def) {
        return g.contains(k) && g[k].is_string() ? g[k].get<std::string>() : std::string(def);
      };
      auto num = [&](const char* k) { return g.contains(k) && g[k].is_number() ? g[k].get<double>() : 0.0; };
      std::string cls = str("class", "?");
      double d = num("end") - num("start");
      std::string outcome = str("outcome", "");
      Row& row = rows[cls];
      if (outcome == "COMPLETED" || outcome == "completed") {
        ++row.finished;
        row.t_finished += d;
      } else if (outcome == "FAILED" || outcome == "failed") {
        ++row.failed;
        row.t_failed += d;
      }
    }
  std::ostringstream os;
  char line[256];
  std::snprintf(line, sizeof line, "%-26s %8s %8s %12s %12s %9s %10s\n", "goal class", "finished", "failed",
                "t finished", "t failed", "fail rate", "mean time");
  os << line;
  Row total;
  for (const auto& [cls, r] : rows) {
    int n = r.finished + r.failed;
    std::snprintf(line, sizeof line, "%-26s %8d %8d %11.1fs %11.1fs %8.1f%% %9.1fs\n", cls.c_str(), r.finished,
                  r.failed, r.t_finished, r.t_failed, n ? 100.0 * r.failed / n : 0.0,
                  n ? (r.t_finished + r.t_failed) / n : 0.0);
    os << line;
    total.finished += r.finished;
    total.failed += r.failed;
    total.t_finished += r.t_finished;
    total.t_failed += r.t_failed;
  }
  int n = total.finished + total.failed;
  std::snprintf(line, sizeof line, "%-26s %8d %8d %11.1fs %11.1fs %8.1f%% %9.1fs\n", "total", total.finished,
                total.failed, total.t_finished, total.t_failed, n ? 100.0 * total.failed / n : 0.0,
                n ? (total.t_finished + total.t_failed) / n : 0.0);
  os << line;
  return os.str();
}

}  // namespace rcll::bench
