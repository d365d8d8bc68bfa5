#include "bench/workflows.h"

#include <memory>

#include "bench/batch.h"
#include "bench/cli_checks.h"
#include "bench/compare.h"
#include "bench/regress.h"
#include "bench/results.h"
#include "bench/sweep.h"

namespace rcll::bench {

void add_workflow_commands(CLI::App& app, std::function<int()>& selected) {
  // batch
  auto bc = std::make_shared<BatchCli>();
  auto* batch = app.add_subcommand(
      "batch", "play the cross product scenarios x layouts x seeds, N games at a time; one run directory per game, "
               "then results.csv and summary.json (rerun the same command to resume)");
  batch->add_option("scenarios", bc->files, "scenario YAML files")->required();
  batch->add_option("--seeds", bc->spec.seeds, "seeds, e.g. 1-100 or 1,5,9 (default: each scenario's own)");
  batch->add_option("--layouts", bc->spec.layouts_dir,
                    "play every layout in DIR (*.json refbox game reports, *.yaml layouts) instead of the scenario's field");
  batch->add_option("-j,--jobs", bc->spec.jobs, "games at a time (default: the number of cores)")->check(whole_at_least(1));
  batch->add_option("--set", bc->overrides, "override a scenario key, e.g. --set sim.failures.shelf_get.p=0.35 (repeatable)")->allow_extra_args(false);
  batch->add_option("--out", bc->spec.out, "batch directory")->required();
  batch->add_flag("--multi-process", bc->spec.multi_process,
                  "one process per component in a private network namespace (default: in-process, a forked child per game)");
  batch->add_flag("--frames,!--no-frames", bc->spec.frames, "write the end-of-game PNG of each game (default: no)");
  batch->add_flag_callback("--no-logs", [bc] { bc->spec.keep_logs = false; },
                           "delete each game.lcmlog (~15 MB per full game) once its report is written (the hash stays)");
  batch->add_option("--bin-dir", bc->spec.bin_dir, "folder of rcll-sim, rcll-refbox, rcll-agent (--multi-process)");
  batch->add_option("--emit", bc->emit,
                    "print instead of playing: 'parallel' (a GNU parallel command line; add --sshlogin for many machines) "
                    "or 'slurm' (a job-array script); then rcll-bench merge OUT");
  batch->add_option("--job", bc->job, "play only game K (or K-L) of the plan, as --emit's jobs do");
  batch->add_flag_callback("--quiet", [bc] { bc->spec.progress = false; }, "no progress line");
  batch->callback([&selected, bc] { selected = [bc] { return cmd_batch(*bc); }; });

  // merge
  auto md = std::make_shared<std::vector<std::string>>();
  auto mo = std::make_shared<std::string>();
  auto* merge = app.add_subcommand("merge", "build results.csv and summary.json from run directories made anywhere "
                                            "(batch dirs, GNU parallel, Slurm, plain runs); names missing/corrupt ones");
  merge->add_option("dirs", *md, "batch directories, run directories or folders holding them")->required();
  merge->add_option("--out", *mo, "where results.csv and summary.json go (default: the one DIR given, else ./merged)");
  merge->callback([&selected, md, mo] { selected = [md, mo] { return cmd_merge(*md, *mo); }; });

  // compare
  struct CompareArgs {
    std::string a, b, json_out, metrics;
    CompareOptions o;
  };
  auto ca = std::make_shared<CompareArgs>();
  auto* cmp = app.add_subcommand("compare", "per metric: B - A with a 95 % CI, a test (paired by seed and layout when "
                                            "both share them) and a verdict; exit 1 if some metric got worse");
  cmp->add_option("a", ca->a, "batch directory, results.csv or summary.json (the reference)")->required();
  cmp->add_option("b", ca->b, "batch directory, results.csv or summary.json (the candidate)")->required();
  cmp->add_option("--alpha", ca->o.alpha, "significance level (default 0.05)")->check(number_within(1e-9, 0.5));
  cmp->add_option("--json", ca->json_out, "also write the comparison as JSON to FILE");
  cmp->add_flag("--all", ca->o.all_metrics, "every metric (also points per kind and faults per kind)");
  cmp->add_option_function<std::string>(
         "--correction", [ca](const std::string& v) { ca->o.holm = v == "holm"; },
         "holm (default): the verdicts on p values Holm-adjusted over all the comparisons, a false alarm at most "
         "alpha over them all; none: each p alone against alpha")
      ->check(CLI::IsMember({"holm", "none"}));
  cmp->add_option("--metrics", ca->metrics, "only these metrics, comma-separated (e.g. score_cyan,deliveries_cyan)");
  cmp->callback([&selected, ca] {
    selected = [ca] {
      std::string m = ca->metrics;
      for (std::size_t s = 0, e; s < m.size(); s = e + 1) {
        e = m.find(',', s);
        if (e == std::string::npos) e = m.size();
        if (e > s) ca->o.metrics.push_back(m.substr(s, e - s));
      }
      return cmd_compare(ca->a, ca->b, ca->o, ca->json_out);
    };
  });

  add_regress_command(app, selected);
  add_sweep_command(app, selected);
}

}  // namespace rcll::bench
