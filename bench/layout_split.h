#pragma once
// `rcll-bench layout split REPORTS --out DIR`: the game reports of a mongoexport of a refbox's
// game_report collection (documents one after another, one per line or --pretty; a --jsonArray
// array; or one document), one
// file per game in DIR (NNN-<report-name>.json, in the export's order), each read as a game setup
// first: a scenario's field.layout, `scripts/fidelity-check --layouts DIR` and
// `rcll-bench batch --layouts DIR` take them.
#include <string>

namespace rcll::bench {

/// Exit code: 0, or 2 (bad input: a document that is no game report, named by its line; DIR not
/// empty; DIR not writable).
int cmd_layout_split(const std::string& reports, const std::string& out_dir);

}  // namespace rcll::bench
