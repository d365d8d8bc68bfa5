// The per-type flows of the 2019 MPS (rcll-rules-2019.md section 3) as a table.
#include "refbox/flows.h"

#include <array>

namespace rcll::refbox {
using domain::MachineType;

const char* to_string(MState s) {
  static constexpr std::array<const char*, 8> kNames = {"IDLE",            "PREPARED",  "PROCESSING", "PROCESSED",
                                                        "READY-AT-OUTPUT", "WAIT-IDLE", "BROKEN",     "DOWN"};
  const auto i = static_cast<std::size_t>(s);
  return i < kNames.size() ? kNames[i] : "?";
}

const char* to_string(Task t) {
  static constexpr std::array<const char*, 10> kNames = {"None",   "WaitInput", "ToMiddle", "Operate", "ToOutput",
                                                         "WaitReady", "Dispense", "Deliver", "SsWait",  "SsRetrieve"};
  const auto i = static_cast<std::size_t>(t);
  return i < kNames.size() ? kNames[i] : "?";
}

const char* to_string(Op op) {
  static constexpr std::array<const char*, 21> kNames = {
      "TakeInput", "TakeMiddle", "TakeOutput", "StartClock", "SendDispense", "SendToMiddle", "SendToOutput",
      "SendRing",  "SendCap",    "SendDeliver", "SendSsRetrieve", "TrackBase", "TrackRing", "TrackCap",
      "TrackStored", "PayRetrieve", "RecordDelivery", "ToProcessing", "ToProcessed", "ToReadyAtOutput", "ToWaitIdle"};
  const auto i = static_cast<std::size_t>(op);
  return i < kNames.size() ? kNames[i] : "?";
}

namespace {
using O = Op;
using U = Until;
using G = Guard;

// RS and CS: the piece brought to the input goes to the middle, is worked on, goes to the output.
Flow station(Op send_operation, Op track) {
  return {{},
          {{Task::WaitInput, U::Input, G::Prepare, {O::TakeInput, O::SendToMiddle}},
           {Task::ToMiddle, U::Command, G::Processing, {O::TakeMiddle, O::ToProcessing, send_operation}},
           {Task::Operate, U::Command, G::Processing, {track, O::SendToOutput, O::ToProcessed}},
           {Task::ToOutput, U::Command, G::Processing, {}, true},
           {Task::WaitReady, U::Ready, G::Processing, {O::TakeOutput, O::ToReadyAtOutput}}}};
}

// Indexed by MachineType (BS, DS, SS, RS, CS).
const std::array<Flow, 5>& flows() {
  static const std::array<Flow, 5> kFlows = {
      // BS: dispenses at once on the prepare; READY-AT-OUTPUT when the base is out.
      Flow{{O::SendDispense, O::StartClock, O::ToProcessing},
           {{Task::Dispense, U::Command, G::Processing, {O::ToProcessed}, true},
            {Task::WaitReady, U::Ready, G::Processing, {O::TakeOutput, O::TrackBase, O::ToReadyAtOutput}}}},
      // DS: PROCESSING at once; delivers the piece brought to the gate of the order.
      Flow{{O::ToProcessing},
           {{Task::WaitInput, U::Input, G::Prepare, {O::TakeInput, O::SendDeliver}},
            {Task::Deliver, U::Command, G::Processing, {O::RecordDelivery, O::ToProcessed, O::ToWaitIdle}}}},
      // SS: PROCESSING at once; after the delay the stored piece is moved to the output.
      Flow{{O::StartClock, O::ToProcessing},
           {{Task::SsWait, U::Delay, G::None, {O::PayRetrieve, O::StartClock, O::SendSsRetrieve}},
            {Task::SsRetrieve, U::Command, G::Processing, {O::ToProcessed}},
            {Task::WaitReady, U::Ready, G::Processing, {O::TakeOutput, O::TrackStored, O::ToReadyAtOutput}}}},
      station(O::SendRing, O::TrackRing),  // RS
      station(O::SendCap, O::TrackCap),    // CS
  };
  return kFlows;
}
}  // namespace

const Flow& flow_of(MachineType t) { return flows().at(static_cast<std::size_t>(t)); }

const FlowStep* find_step(MachineType t, Task task) {
  for (const auto& s : flow_of(t).steps)
    if (s.task == task) return &s;
  return nullptr;
}

Task next_task(MachineType t, Task task) {
  const auto& steps = flow_of(t).steps;
  for (std::size_t i = 0; i + 1 < steps.size(); ++i)
    if (steps[i].task == task) return steps[i + 1].task;
  return Task::None;
}

Guard guard_of(MachineType t, Task task) {
  const FlowStep* s = find_step(t, task);
  return s ? s->guard : Guard::Processing;
}

}  // namespace rcll::refbox
