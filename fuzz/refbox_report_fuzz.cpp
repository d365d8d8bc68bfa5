// Fuzzes the refbox game-report (JSON) loader: machines, ring specs, orders.
#include <cstdint>
#include <string>

#include "domain/error.h"
#include "domain/game_setup.h"
#include "domain/layout_rules.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string p = rcll::fuzz::input_file(data, size, ".json");
  try {
    rcll::domain::GameSetup g = rcll::domain::load_game_setup(p);
    (void)rcll::domain::check_layout_rules(g.layout);
  } catch (const rcll::domain::InputError&) {
  }
  return 0;
}
