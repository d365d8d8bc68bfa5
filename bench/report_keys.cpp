// report.json's documented keys (the tables bench/README.md shows and report_schema_test checks).
#include "bench/report_schema.h"

namespace rcll::bench {

const std::vector<ReportKey>& report_keys() {
  static const std::vector<ReportKey> keys = {
      {"scenario", "string", true, "the scenario's name"},
      {"scenario_file", "string", true, "the scenario file played"},
      {"seed", "integer >= 0", true, "the game's seed"},
      {"mode", "string", true, "\"inproc\" or \"multi-process\""},
      {"ticks", "integer", true, "bus ticks played"},
      {"tick_ms", "integer", true, "simulated milliseconds per tick"},
      {"sim_seconds", "number", true, "simulated seconds (ticks x tick_ms)"},
      {"wall_seconds", "number", true, "wall-clock seconds of the run (not deterministic)"},
      {"realtime_factor", "number", true, "sim_seconds / wall_seconds"},
      {"stop_reason", "string", true, "why the game stopped"},
      {"log_sha256", "string (64 hex)", true, "SHA-256 of game.lcmlog"},
      {"final_phase", "integer", false, "the last GAME_STATE's phase (40: POST_GAME); absent without one"},
      {"overtime", "boolean", false, "the last GAME_STATE's overtime flag; absent without one (0 / 1 before the typed schema)"},
      {"log_problem", "string", false, "why the log could not be read to its end; absent if it could"},
      {"score", "object {cyan, magenta: integer}", true, "the final score"},
      {"log_events", "integer", true, "events in the log"},
      {"channels", "object channel -> integer", true, "events per channel"},
      {"points", "array of point awards", true, "refbox: one per award"},
      {"orders", "array of orders", true, "refbox: one per order at the end"},
      {"faults", "array of faults", true, "sim: one per injected fault"},
      {"goals", "array of goal records", true, "agents: one per evaluated goal"},
      {"actions", "array of action records", true, "agents: one per finished action"},
      {"deliveries", "array of deliveries", true, "refbox: one per recorded delivery"},
      {"phase_totals", "array of phase totals", true, "refbox: one per team at the end"},
      {"rejected_records", "array of {section, record, why}", false, "records of a typed section that did not fit the schema; absent if none"},
      {"processes", "array of processes", true, "one per component process (in-process: the bench)"},
      {"audit", "object {ok, broken, workpieces, score, mutexes}", true, "the game audit (bench/audit.h)"},
      {"expectations", "object {checked, unmet}", true, "the scenario's expect: checks"},
  };
  return keys;
}

const std::vector<ReportKey>& free_sections() {
  static const std::vector<ReportKey> s = {
      {"attention", "array", true, "refbox: attention messages"},
      {"game", "array", false, "refbox: phase changes, overtime"},
      {"machines", "array", false, "refbox: machine state changes, breakdowns"},
      {"robots", "array", false, "refbox: robot registration, maintenance"},
      {"setup", "array", false, "refbox: the game setup it played (rings, costs, down times)"},
      {"tracking", "array", false, "refbox: fail-safe workpiece tracking events"},
      {"referee", "array", false, "refbox: referee commands"},
      {"gateway", "array", false, "gateway: messages accepted or rejected, connections"},
      {"gateway_stats", "array", false, "gateway: message counts"},
  };
  return s;
}

}  // namespace rcll::bench
