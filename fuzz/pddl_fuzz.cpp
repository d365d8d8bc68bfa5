// Fuzzes the PDDL domain reader (s-expressions and the domain builder).
#include <cstdint>
#include <string>

#include "agent/pddl/pddl_domain.h"
#include "domain/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    (void)rcll::agent::pddl::parse_domain(std::string(reinterpret_cast<const char*>(data), size), "fuzz.pddl");
  } catch (const rcll::domain::InputError&) {
  }
  return 0;
}
