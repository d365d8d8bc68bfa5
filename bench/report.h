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
/// The paper's Figure 6 table (per goal class: finished, failed, times, failure rate, mean time).
std::string goal_table(const nlohmann::json& report);

}  // namespace rcll::bench
