// Fuzzes the game-setup loader and the placement rules. Built twice: fuzz_layout (YAML field
// layouts, RCLL_FUZZ_SUFFIX ".yaml") and fuzz_refbox_report (the refbox's JSON game reports:
// machines, ring specs, orders, and the same bytes as a mongoexport of several for layout
// split; ".json"); the suffix picks the reader.
#include <cstdint>
#include <string>

#include "domain/error.h"
#include "domain/game_setup.h"
#include "domain/layout_rules.h"
#include "fuzz/fuzz_util.h"

#ifndef RCLL_FUZZ_SUFFIX
#error "RCLL_FUZZ_SUFFIX (\".yaml\" or \".json\") is set by fuzz/CMakeLists.txt"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string p = rcll::fuzz::input_file(data, size, RCLL_FUZZ_SUFFIX);
  try {
    rcll::domain::GameSetup g = rcll::domain::load_game_setup(p);
    (void)rcll::domain::check_layout_rules(g.layout);
  } catch (const rcll::domain::InputError&) {
  }
  if (std::string(RCLL_FUZZ_SUFFIX) == ".json") {
    try {  // the same bytes as a mongoexport of several reports (layout split)
      (void)rcll::domain::split_refbox_reports(p);
    } catch (const rcll::domain::InputError&) {
    }
  }
  return 0;
}
