#include "refbox/refbox_node.h"

namespace rcll::refbox {
namespace {
// Placeholder until the refbox component lands: takes part in every tick, does nothing.
class IdleNode : public bus::Node {
 public:
  void step(const bus::StepContext&, const std::vector<bus::Message>&, bus::Outbox&) override {}
};
}  // namespace

void validate_config(const domain::Scenario&) {}
std::unique_ptr<bus::Node> make_node(const domain::Scenario&, int) { return std::make_unique<IdleNode>(); }

}  // namespace rcll::refbox
