#pragma once
// The machines' flows as data (rcll-rules-2019.md section 3; refbox/README.md "PLC commands"):
// for each machine type the steps a prepared machine goes through, what ends each step, the
// timeout that guards it, and what the refbox does, in order, when it ends (bookkeeping, the
// next PLC command, the state it reports). Game::run_flow (machines.cpp) walks the table.
#include <vector>

#include "domain/types.h"

namespace rcll::refbox {

/// Machine states (rcll-rules-2019.md section 3).
enum class MState { Idle, Prepared, Processing, Processed, ReadyAtOutput, WaitIdle, Broken, Down };
const char* to_string(MState s);

/// A step of a machine's flow (what the machine waits in); None: no flow running.
enum class Task { None, WaitInput, ToMiddle, Operate, ToOutput, WaitReady, Dispense, Deliver, SsWait, SsRetrieve };
const char* to_string(Task t);

/// What ends a step.
enum class Until : int8_t {
  Input,    // the sensor sees a workpiece at the input
  Command,  // the PLC command the step waits for is done (last_command_id >= it, not busy)
  Ready,    // the sensor reports a workpiece ready at the output
  Delay,    // ss_retrieve_delay_s after the prepare (the SS moves its piece out)
};

/// The timeout that breaks the machine when a step does not end (rules.h MachineTimings).
enum class Guard : int8_t {
  None,        // no timeout
  Prepare,     // prepare_timeout_s since the prepare (no workpiece brought)
  Processing,  // processing_timeout_s since the processing began
};

/// One thing the refbox does when a step ends (or, for Flow::start, after an accepted prepare).
enum class Op : int8_t {
  TakeInput,       // the piece at the input is the step's piece; the processing clock starts
  TakeMiddle,      // the piece in the middle is the step's piece (if the sensor sees one)
  TakeOutput,      // the piece at the output is the step's piece (if the sensor sees one)
  StartClock,      // the processing clock starts
  SendDispense,    // DISPENSE_BASE(colour, side)
  SendToMiddle,    // CONVEYOR_TO_MIDDLE
  SendToOutput,    // CONVEYOR_TO_OUTPUT
  SendRing,        // CONSUME_SLIDE(cost) if the colour costs bases, then MOUNT_RING(dispenser, colour)
  SendCap,         // RETRIEVE_CAP or MOUNT_CAP, as prepared
  SendDeliver,     // DELIVER(gate of the prepared order)
  SendSsRetrieve,  // SS_RETRIEVE
  TrackBase,       // tracking: a new piece of the prepared base colour
  TrackRing,       // tracking and ring points: the prepared ring on the piece
  TrackCap,        // the cap buffered (cap-retrieved points) or mounted on the piece
  TrackStored,     // tracking: the stored capped C0 leaves the SS
  PayRetrieve,     // ss-retrieve points; the storage is empty
  RecordDelivery,  // a delivery of the prepared order (scored when confirmed)
  ToProcessing,    // the machine reports PROCESSING
  ToProcessed,     // ... PROCESSED
  ToReadyAtOutput, // ... READY-AT-OUTPUT
  ToWaitIdle,      // ... WAIT-IDLE
};
const char* to_string(Op op);

struct FlowStep {
  Task task;
  Until until;
  Guard guard;
  std::vector<Op> then;   // done in this order when the step ends; then the next step begins
  bool at_once = false;   // the next step is looked at in the same tick
};

/// The flow of one machine type: `start` runs after PREPARED, then steps[0] begins; after the
/// last step the flow is over (Task::None) and the machine rests in the state it reported.
struct Flow {
  std::vector<Op> start;
  std::vector<FlowStep> steps;
};

const Flow& flow_of(domain::MachineType t);
/// The step `task` of the flow of `t`; nullptr if it is not one (Task::None).
const FlowStep* find_step(domain::MachineType t, Task task);
/// The task after `task` in the flow of `t`; Task::None after the last step.
Task next_task(domain::MachineType t, Task task);
/// The guard of a task: the step's, Processing for a task outside the flow.
Guard guard_of(domain::MachineType t, Task task);

}  // namespace rcll::refbox
