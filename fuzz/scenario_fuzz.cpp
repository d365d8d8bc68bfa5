// Fuzzes the scenario reader (YAML, strict keys, numbers, restarts, expect, inline layouts).
// Any InputError is a correct answer; a crash, hang, leak or sanitizer report is a bug.
#include <cstdint>
#include <string>

#include "domain/error.h"
#include "domain/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    rcll::domain::Scenario s =
        rcll::domain::load_scenario_string(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml", "");
    (void)s.resolved_yaml();
  } catch (const rcll::domain::InputError&) {
  }
  return 0;
}
