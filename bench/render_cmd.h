#pragma once
// rcll-bench render (frames, replays, video) and rcll-bench figures (the paper's Figures 5-7).
#include <string>
#include <vector>

namespace CLI { class App; }

namespace rcll::bench {

struct RenderArgs {
  std::string input;            // run directory, or a bare game.lcmlog
  std::vector<double> at;       // snapshot times, simulated seconds
  double every = 0;             // replay interval, simulated seconds (0: none)
  double from = 0, to = -1;     // replay window (to < 0: to the end)
  std::string out;              // output folder ("" = <run dir>/frames)
  std::string video;            // video file ("" = none)
  double fps = 10;              // video frames per second
  int width = 1280, height = 720;
  bool no_panel = false;
  bool force = false;           // draw even when game.lcmlog does not match the report's log_sha256
};

/// Adds the `render` subcommand; returns it (the caller checks whether it was given).
CLI::App* add_render_command(CLI::App& app, RenderArgs& a);
int cmd_render(const RenderArgs& a);

struct FiguresArgs {
  std::string input;            // run directory or a batch directory (folders of run dirs)
  std::string out;              // output folder ("" = <input>/figures)
  int width = 1200;
};
CLI::App* add_figures_command(CLI::App& app, FiguresArgs& a);
int cmd_figures(const FiguresArgs& a);

}  // namespace rcll::bench
