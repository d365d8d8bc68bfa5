#pragma once
// In-process mode: the master and every node in one thread over one LCM memq:// instance.
// Same component libraries, same bus protocol, same game log as the multi-process mode.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bus/faults.h"
#include "bus/master.h"
#include "bus/node.h"

namespace rcll::bus {

struct InprocNode {
  int node_id = 0;
  std::string name;
  std::function<std::unique_ptr<Node>()> make;  // called at start and at each restart
};

/// Runs a whole game; progress hooks of the master may be set through `configure`.
MasterResult run_inproc(const MasterOptions& master, const std::vector<InprocNode>& nodes, const FaultConfig& faults,
                        const std::function<void(Master&)>& configure = {});

}  // namespace rcll::bus
