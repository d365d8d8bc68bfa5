#pragma once
// The real refbox's machine placement rules (rcll-rules-2019.md section 2): checking a layout
// and generating one from a seed.
#include <cstdint>
#include <string>
#include <vector>

#include "domain/game_setup.h"
#include "domain/scenario.h"

namespace rcll::domain {

struct LayoutViolation {
  std::string machine;  // machine the rule is about ("" for whole-layout rules)
  std::string rule;     // short rule id, e.g. "edge-angle", "three-in-a-row"
  std::string message;  // human readable
};

/// Every rule the layout breaks (empty: valid).
std::vector<LayoutViolation> check_layout_rules(const FieldLayout& layout);
/// A layout made from the seed under the generator's constraints; always passes the checker.
FieldLayout generate_layout(uint64_t seed);
/// The layout a game uses: the scenario's, or generated from its seed (field.generate).
FieldLayout game_layout(const Scenario& scenario);

}  // namespace rcll::domain
