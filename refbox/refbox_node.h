#pragma once
// Factory of the refbox's bus node (see bus/node.h).
#include <memory>

#include "bus/node.h"
#include "domain/scenario.h"

namespace rcll::refbox {

/// Checks the scenario's `refbox` section (throws domain::InputError naming file, line, key).
void validate_config(const domain::Scenario& scenario);
/// The node for bus id node_id.
std::unique_ptr<bus::Node> make_node(const domain::Scenario& scenario, int node_id);

}  // namespace rcll::refbox
