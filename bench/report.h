#pragma once
// report.json: derived from the game log (score, REPORT records) plus run facts.
#include <nlohmann/json.hpp>
#include <string>

#include "bench/game.h"
#include "domain/scenario.h"

namespace rcll::bench {

std::string sha256_file(const std::string& path);
/// Reads game.lcmlog and builds the report (deterministic except wall_seconds and processes).
nlohmann::json build_report(const domain::Scenario& scenario, const std::string& log_path, const RunResult& run,
                            int64_t ticks, const std::string& stop_reason, const std::string& mode);
/// "" if j has the shape `report` and `bench` read (object; scenario string; seed integer;
/// score {cyan, magenta} integers; log_sha256 string; wall_seconds/realtime_factor numbers;
/// processes: objects with name and max_rss_kb), else what is wrong, naming the key.
std::string report_shape_problem(const nlohmann::json& j);

/// Reads RUN_DIR/report.json (bounded, checked shape) and verifies RUN_DIR/game.lcmlog against its
/// log_sha256 (a mismatch or a missing log is exit 2 unless `force`). Returns kExitOk or prints
/// why not and returns the exit code (defined in cli.cpp).
int load_run_report(const std::string& dir, bool force, nlohmann::json& rep);
/// The paper's Figure 6 table (per goal class: finished, failed, times, failure rate, mean time).
std::string goal_table(const nlohmann::json& report);

}  // namespace rcll::bench
