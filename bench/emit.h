#pragma once
// Scale-out on existing engines with the one-game-one-directory contract: `batch ... --emit
// parallel` prints a GNU parallel command line, `--emit slurm` a Slurm job-array script. Each
// job is `rcll-bench batch <same arguments> --job K`, which plays game K of the same plan into
// the same run directory a local batch would use; `rcll-bench merge OUT` then writes
// results.csv and summary.json. Paths are absolute, so the batch directory must be on a
// filesystem every machine sees at the same path (NFS, the cluster's shared home).
#include <cstddef>
#include <string>

namespace rcll::bench {

struct BatchCli;
/// The script for cli.emit ("parallel" or "slurm") over n planned games.
std::string emit_script(const BatchCli& cli, std::size_t n);
/// Single-quotes a word for sh.
std::string shell_quote(const std::string& s);

}  // namespace rcll::bench
