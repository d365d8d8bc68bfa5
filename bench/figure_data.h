#pragma once
// What the paper's figures (render/figures.h) draw, worked out from typed reports
// (report_schema.h): production times of the delivered products (Figure 5), the dispatched
// goals per class (Figure 6), one game's goal schedule (Figure 7) and the durations of the
// successfully executed actions (Figure 8).
#include <map>
#include <string>
#include <vector>

#include "bench/report_schema.h"
#include "render/figures.h"

namespace rcll::bench {

/// A delivered product's production time: from the start of the team's first dispatched goal
/// (COMPLETED or FAILED, not REJECTED) on its workpiece to the end of the COMPLETED DELIVER that
/// delivered it. Deliveries whose order or workpiece cannot be traced are left out.
std::vector<render::ProductionTime> production_times(const Report& r);
/// The dispatched goals of all reports per class (classes with none left out).
std::map<std::string, render::ClassTotals> class_totals(const std::vector<Report>& reports);
/// The dispatched goals of one game.
render::Schedule goal_schedule(const Report& r);
/// Every action of the game that ended FINAL (executed successfully), with its duration.
std::vector<render::ActionTime> action_times(const Report& r);

}  // namespace rcll::bench
