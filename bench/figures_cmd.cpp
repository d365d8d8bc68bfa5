// rcll-bench figures: the paper's Figures 5-8 from one run or a batch of runs.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "bench/cli_checks.h"
#include "bench/figure_data.h"
#include "bench/render_cmd.h"
#include "bench/report_schema.h"
#include "bench/run_dir.h"
#include "bus/exit_codes.h"
#include "render/figures.h"
#include "render/render.h"

namespace rcll::bench {
namespace fs = std::filesystem;

CLI::App* add_figures_command(CLI::App& app, FiguresArgs& a) {
  auto* f = app.add_subcommand("figures",
                               "draw the paper's figures as PNG from a run directory or a batch directory (a folder "
                               "of run directories): goal schedule (Fig. 7), production times (Fig. 5), goal-class "
                               "statistics (Fig. 6), action durations (Fig. 8)");
  f->add_option("input", a.input, "run directory (with report.json) or batch directory")->required();
  f->add_option("--out", a.out, "output folder (default INPUT/figures)");
  f->add_option("--width", a.width, "width of the figures, pixels (default 1200)")->check(whole_within(640, 4000));
  return f;
}

int cmd_figures(const FiguresArgs& a) {
  if (!fs::is_directory(a.input)) {
    std::fprintf(stderr, "rcll-bench: figures: %s: no such directory\n", a.input.c_str());
    return kExitBadInput;
  }
  // The runs: the input itself, or the folders below it that hold a report.json, at any depth (a
  // batch keeps them at OUT/<scenario>[/<layout>]/seedNNNN), sorted by path.
  const std::vector<fs::path> runs = find_report_dirs(a.input);
  if (runs.empty()) {
    std::fprintf(stderr, "rcll-bench: figures: %s: no report.json in it or in its subfolders (a run or batch directory?)\n",
                 a.input.c_str());
    return kExitBadInput;
  }
  std::vector<Report> reports;
  for (const auto& r : runs) {
    const fs::path p = r / "report.json";
    std::ifstream in(p);
    const auto j = nlohmann::json::parse(in, nullptr, false);
    try {
      if (j.is_discarded()) throw SchemaError("not valid JSON");
      reports.push_back(report_from_json(j));  // the figures read its typed records
    } catch (const SchemaError& e) {
      std::fprintf(stderr, "rcll-bench: figures: %s: %s\n", p.string().c_str(), e.what());
      return kExitBadInput;
    }
  }
  std::vector<render::ProductionTime> times;
  for (const auto& r : reports)
    for (const auto& t : production_times(r)) times.push_back(t);
  const fs::path out = a.out.empty() ? fs::path(a.input) / "figures" : fs::path(a.out);
  try {
    fs::create_directories(out);
    int n = 0;
    auto write = [&](const render::Image& im, const std::string& name) {
      render::write_png((out / name).string(), im.rgba, im.w, im.h);
      std::printf("%s\n", (out / name).string().c_str());
      ++n;
    };
    write(render::figure_production_times(times, reports.size(), a.width * 3 / 4), "figure5_production_times.png");
    write(render::figure_goal_stats(class_totals(reports), reports.size(), a.width), "figure6_goal_stats.png");
    std::vector<render::ActionTime> actions;
    for (const auto& r : reports)
      for (auto& t : action_times(r)) actions.push_back(std::move(t));
    write(render::figure_action_times(actions, reports.size(), a.width), "figure8_action_times.png");
    if (runs.size() == 1) {
      write(render::figure_goal_schedule(goal_schedule(reports[0]), a.width), "figure7_goal_schedule.png");
    } else {
      // named by the run's path below the input ("robocup-2019_benchmark_001_seed0001"): seeds
      // repeat across scenarios and layouts
      for (size_t i = 0; i < runs.size(); ++i) {
        std::string name = fs::relative(runs[i], a.input).generic_string();
        std::replace(name.begin(), name.end(), '/', '_');
        write(render::figure_goal_schedule(goal_schedule(reports[i]), a.width), "figure7_goal_schedule_" + name + ".png");
      }
    }
    std::fprintf(stderr, "%d figures from %zu run%s in %s\n", n, runs.size(), runs.size() == 1 ? "" : "s",
                 out.string().c_str());
    return kExitOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcll-bench: figures: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace rcll::bench
