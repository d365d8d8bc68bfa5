#include "bench/emit.h"

#include <unistd.h>

#include <filesystem>

#include "bench/batch.h"

namespace rcll::bench {
namespace fs = std::filesystem;

std::string shell_quote(const std::string& s) {
  bool plain = !s.empty();
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || std::string("-_./=,:+@%").find(c) != std::string::npos))
      plain = false;
  if (plain) return s;
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

namespace {
std::string self_exe() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? "rcll-bench" : p.string();
}
std::string abs(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

// `rcll-bench batch ...` with every argument that shapes the plan (not -j, --emit, --job).
std::string batch_words(const BatchCli& cli) {
  const BatchSpec& s = cli.spec;
  std::string w = shell_quote(self_exe()) + " batch";
  for (const auto& f : cli.files) w += " " + shell_quote(abs(f));
  if (!s.seeds.empty()) w += " --seeds " + shell_quote(s.seeds);
  if (!s.layouts_dir.empty()) w += " --layouts " + shell_quote(abs(s.layouts_dir));
  for (const auto& o : cli.overrides) w += " --set " + shell_quote(o);
  if (s.multi_process) w += " --multi-process";
  if (s.frames) w += " --frames";
  if (!s.keep_logs) w += " --no-logs";
  if (!s.bin_dir.empty()) w += " --bin-dir " + shell_quote(abs(s.bin_dir));
  w += " --out " + shell_quote(abs(s.out));
  return w;
}
}  // namespace

std::string emit_script(const BatchCli& cli, std::size_t n) {
  const BatchSpec& s = cli.spec;
  const std::string out = abs(s.out), cwd = abs(".");
  const std::string merge = shell_quote(self_exe()) + " merge " + shell_quote(out);
  std::string t;
  if (cli.emit == "parallel") {
    int j = s.jobs > 0 ? s.jobs : default_jobs();
    t += "# " + std::to_string(n) + " games -> " + out + " (plan in batch.json). Spread over machines by adding\n";
    t += "# --sshlogin host1,host2 (or --sshloginfile FILE) after 'parallel': each needs rcll-bench at the\n";
    t += "# same path and " + out + " on a shared filesystem. --jobs is per machine.\n";
    t += "seq 0 " + std::to_string(n ? n - 1 : 0) + " | parallel --jobs " + std::to_string(j) + " --joblog " +
         shell_quote(out + "/parallel.joblog") + " --workdir " + shell_quote(cwd) + " " + batch_words(cli) +
         " --job {} && " + merge + "\n";
    return t;
  }
  // Slurm: at most 1000 array tasks (the default MaxArraySize is 1001); each plays a chunk.
  std::size_t chunk = n > 1000 ? (n + 999) / 1000 : 1;
  std::size_t tasks = n ? (n + chunk - 1) / chunk : 1;
  t += "#!/bin/bash\n";
  t += "# " + std::to_string(n) + " games -> " + out + " (plan in batch.json), " + std::to_string(chunk) +
       " per array task. Submit: sbatch THIS_FILE;\n";
  t += "# when every task has ended: " + merge + "\n";
  t += "#SBATCH --job-name=rcll-bench\n";
  t += "#SBATCH --array=0-" + std::to_string(tasks - 1) + "\n";
  t += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  t += "#SBATCH --time=" + std::to_string(1 + chunk / 60) + ":00:00\n";  // a game takes seconds; generous
  t += "#SBATCH --output=" + out + "/slurm-%A_%a.out\n";
  t += "set -eu\ncd " + shell_quote(cwd) + "\n";
  t += "first=$((SLURM_ARRAY_TASK_ID * " + std::to_string(chunk) + "))\n";
  t += "last=$((first + " + std::to_string(chunk - 1) + "))\n";
  t += "[ \"$last\" -le " + std::to_string(n ? n - 1 : 0) + " ] || last=" + std::to_string(n ? n - 1 : 0) + "\n";
  t += "exec " + batch_words(cli) + " --job \"$first-$last\"\n";
  return t;
}

}  // namespace rcll::bench
