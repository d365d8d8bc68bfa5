#include "domain/report_records.h"

namespace rcll::domain {

const char* to_string(GoalOutcome o) {
  switch (o) {
    case GoalOutcome::Completed: return "COMPLETED";
    case GoalOutcome::Failed: return "FAILED";
    case GoalOutcome::Rejected: return "REJECTED";
    case GoalOutcome::Unknown: return "UNKNOWN";
  }
  return "UNKNOWN";
}

const char* to_string(ActionOutcome o) { return o == ActionOutcome::Final ? "FINAL" : "FAILED"; }

nlohmann::json to_json(const GoalRecord& g) { return record_io::write(g); }
nlohmann::json to_json(const ActionRecord& a) { return record_io::write(a); }
nlohmann::json to_json(const PointAward& p) { return record_io::write(p); }
nlohmann::json to_json(const DeliveryRecord& d) { return record_io::write(d); }
nlohmann::json to_json(const OrderRecord& o) { return record_io::write(o); }
nlohmann::json to_json(const FaultRecord& f) { return record_io::write(f); }
nlohmann::json to_json(const PhaseTotal& p) { return record_io::write(p); }

template <class R>
R record_from_json(const nlohmann::json& j, const std::string& where) {
  R r;
  record_io::read(j, where, r);
  return r;
}
template GoalRecord record_from_json<GoalRecord>(const nlohmann::json&, const std::string&);
template ActionRecord record_from_json<ActionRecord>(const nlohmann::json&, const std::string&);
template PointAward record_from_json<PointAward>(const nlohmann::json&, const std::string&);
template DeliveryRecord record_from_json<DeliveryRecord>(const nlohmann::json&, const std::string&);
template OrderRecord record_from_json<OrderRecord>(const nlohmann::json&, const std::string&);
template FaultRecord record_from_json<FaultRecord>(const nlohmann::json&, const std::string&);
template PhaseTotal record_from_json<PhaseTotal>(const nlohmann::json&, const std::string&);

std::string dump_report(const nlohmann::json& j, int indent) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace rcll::domain
