#include "domain/layout_rules.h"

#include "domain/error.h"

namespace rcll::domain {

// Placeholder until the placement rules land: no rule is checked yet.
std::vector<LayoutViolation> check_layout_rules(const FieldLayout&) { return {}; }
FieldLayout generate_layout(uint64_t) { throw InputError("field.generate: layout generation is not implemented yet"); }
FieldLayout game_layout(const Scenario& s) { return s.layout_generate ? generate_layout(s.seed) : s.setup.layout; }

}  // namespace rcll::domain
