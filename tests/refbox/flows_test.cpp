// Tests of the flow table (refbox/flows.h): its contents per machine type against the 2019
// rules, and that Game runs each machine exactly as the table says (states and PLC commands).
#include <gtest/gtest.h>

#include <algorithm>

#include "refbox/flows.h"
#include "test_util.h"

namespace rcll::refbox {
using namespace testing;
using domain::MachineType;
using domain::RingColor;
using C = rcll::mps_command_t;
using P = rcll::prepare_machine_t;

namespace {
std::vector<Task> tasks_of(MachineType t) {
  std::vector<Task> r;
  for (const auto& s : flow_of(t).steps) r.push_back(s.task);
  return r;
}
bool has(const std::vector<Op>& ops, Op op) { return std::find(ops.begin(), ops.end(), op) != ops.end(); }

const MachineType kTypes[] = {MachineType::BS, MachineType::DS, MachineType::SS, MachineType::RS, MachineType::CS};

MState state_of(Op op) {
  switch (op) {
    case Op::ToProcessing: return MState::Processing;
    case Op::ToProcessed: return MState::Processed;
    case Op::ToReadyAtOutput: return MState::ReadyAtOutput;
    case Op::ToWaitIdle: return MState::WaitIdle;
    default: return MState::Idle;  // not a state op
  }
}
bool is_state_op(Op op) { return state_of(op) != MState::Idle; }

/// The states the table says a machine of type t reports, in order: PREPARED, then every
/// state op of the start and of the steps (a repeated state is no transition).
std::vector<std::string> states_by_table(MachineType t) {
  std::vector<std::string> r{to_string(MState::Prepared)};
  auto add = [&](const std::vector<Op>& ops) {
    for (Op op : ops)
      if (is_state_op(op) && r.back() != to_string(state_of(op))) r.push_back(to_string(state_of(op)));
  };
  add(flow_of(t).start);
  for (const auto& s : flow_of(t).steps) add(s.then);
  return r;
}

/// The PLC commands the table says a flow sends (RESET, SET_LIGHTS and CONSUME_SLIDE aside).
std::vector<int> commands_by_table(MachineType t, int cs_op) {
  std::vector<int> r;
  auto add = [&](const std::vector<Op>& ops) {
    for (Op op : ops) switch (op) {
        case Op::SendDispense: r.push_back(C::DISPENSE_BASE); break;
        case Op::SendToMiddle: r.push_back(C::CONVEYOR_TO_MIDDLE); break;
        case Op::SendToOutput: r.push_back(C::CONVEYOR_TO_OUTPUT); break;
        case Op::SendRing: r.push_back(C::MOUNT_RING); break;
        case Op::SendCap: r.push_back(cs_op == P::CS_RETRIEVE_CAP ? C::RETRIEVE_CAP : C::MOUNT_CAP); break;
        case Op::SendDeliver: r.push_back(C::DELIVER); break;
        case Op::SendSsRetrieve: r.push_back(C::SS_RETRIEVE); break;
        default: break;
      }
  };
  add(flow_of(t).start);
  for (const auto& s : flow_of(t).steps) add(s.then);
  return r;
}

/// The states the game reported for machine m ("machines" REPORT lines with "to").
std::vector<std::string> states_reported(const Driver& d, const std::string& m) {
  std::vector<std::string> r;
  for (const auto& o : d.log)
    for (const auto& e : o.all<rcll::report_event_t>("REPORT")) {
      if (e.section != "machines") continue;
      auto j = nlohmann::json::parse(e.json);
      if (j["machine"] == m && j.contains("to")) r.push_back(j["to"]);
    }
  return r;
}
std::vector<int> commands_sent(const Driver& d, const std::string& m) {
  std::vector<int> r;
  for (const auto& c : d.commands(m))
    if (c.command != C::RESET && c.command != C::SET_LIGHTS && c.command != C::CONSUME_SLIDE) r.push_back(c.command);
  return r;
}
}  // namespace

// Tests the steps of each machine type's flow (refbox/README.md "PLC commands").
TEST(FlowTable, StepsPerType) {
  using T = Task;
  EXPECT_EQ(tasks_of(MachineType::BS), (std::vector<Task>{T::Dispense, T::WaitReady}));
  EXPECT_EQ(tasks_of(MachineType::DS), (std::vector<Task>{T::WaitInput, T::Deliver}));
  EXPECT_EQ(tasks_of(MachineType::SS), (std::vector<Task>{T::SsWait, T::SsRetrieve, T::WaitReady}));
  for (MachineType t : {MachineType::RS, MachineType::CS})
    EXPECT_EQ(tasks_of(t), (std::vector<Task>{T::WaitInput, T::ToMiddle, T::Operate, T::ToOutput, T::WaitReady}))
        << domain::to_string(t);
  // the operation in the middle is the station's own
  EXPECT_TRUE(has(find_step(MachineType::RS, T::ToMiddle)->then, Op::SendRing));
  EXPECT_TRUE(has(find_step(MachineType::CS, T::ToMiddle)->then, Op::SendCap));
  EXPECT_TRUE(has(find_step(MachineType::RS, T::Operate)->then, Op::TrackRing));
  EXPECT_TRUE(has(find_step(MachineType::CS, T::Operate)->then, Op::TrackCap));
  EXPECT_EQ(flow_of(MachineType::BS).start.front(), Op::SendDispense);  // BS dispenses on the prepare
  EXPECT_TRUE(flow_of(MachineType::RS).start.empty());                  // RS, CS wait PREPARED
  EXPECT_EQ(find_step(MachineType::SS, T::SsWait)->until, Until::Delay);
}

// Tests the timeouts: 45 s (prepare) while a workpiece is awaited, none while the SS waits
// its delay, 90 s (processing) for every other step and outside the flow.
TEST(FlowTable, Guards) {
  for (MachineType t : kTypes)
    for (const auto& s : flow_of(t).steps) {
      Guard want = s.task == Task::WaitInput ? Guard::Prepare : s.task == Task::SsWait ? Guard::None : Guard::Processing;
      EXPECT_EQ(s.guard, want) << domain::to_string(t) << " " << to_string(s.task);
      EXPECT_EQ(guard_of(t, s.task), s.guard);
      EXPECT_EQ(s.until == Until::Input, s.task == Task::WaitInput);
    }
  EXPECT_EQ(guard_of(MachineType::BS, Task::None), Guard::Processing);
  EXPECT_EQ(find_step(MachineType::BS, Task::WaitInput), nullptr);  // the BS needs no workpiece
}

// Tests the table's consistency: a step that waits for a command follows one that sent it;
// every flow ends with the machine resting (READY-AT-OUTPUT or WAIT-IDLE); next_task walks it.
TEST(FlowTable, Consistent) {
  for (MachineType t : kTypes) {
    const Flow& f = flow_of(t);
    ASSERT_FALSE(f.steps.empty());
    const std::vector<Op>* before = &f.start;
    for (const auto& s : f.steps) {
      if (s.until == Until::Command) {
        bool sent = std::any_of(before->begin(), before->end(), [](Op op) {
          return std::string(to_string(op)).rfind("Send", 0) == 0;
        });
        EXPECT_TRUE(sent) << domain::to_string(t) << " " << to_string(s.task) << " waits for a command nobody sent";
      }
      EXPECT_EQ(next_task(t, s.task), &s == &f.steps.back() ? Task::None : (&s + 1)->task);
      if (!s.then.empty()) before = &s.then;
    }
    Op last = f.steps.back().then.back();
    EXPECT_TRUE(last == Op::ToReadyAtOutput || last == Op::ToWaitIdle) << domain::to_string(t);
  }
}

// Tests that Game runs each machine type as its table row says: the states it reports and
// the PLC commands it sends, in order.
TEST(FlowTable, GameFollowsTable) {
  struct Case {
    std::string machine;
    rcll::prepare_machine_t prep;
    int input;  // workpiece brought to the input (0: none)
    int cs_op;
  };
  const std::vector<Case> cases = {
      {"C-BS", prep_bs("C-BS", P::SIDE_OUTPUT, 1), 0, 0},
      {"C-DS", prep_ds("C-DS", 1), 1001, 0},
      {"C-SS", prep_ss("C-SS", P::SS_RETRIEVE), 0, 0},
      {"C-RS1", prep_rs("C-RS1", RingColor::Green), 2001, 0},
      {"C-CS1", prep_cs("C-CS1", P::CS_RETRIEVE_CAP), 4001, P::CS_RETRIEVE_CAP},
  };
  for (const auto& c : cases) {
    Loop g(fixed_config());
    g.ticks(2);
    g.prepare(c.prep, Team::Cyan);
    g.ticks(2);
    if (c.input) g.mps.put_input(c.machine, c.input);
    for (int i = 0; i < 200 && g.machine(c.machine).task != Task::None; ++i) g.tick();
    const MachineType t = g.machine(c.machine).type;
    EXPECT_EQ(g.machine(c.machine).task, Task::None) << c.machine << ": the flow did not end";
    EXPECT_EQ(states_reported(g, c.machine), states_by_table(t)) << c.machine;
    EXPECT_EQ(commands_sent(g, c.machine), commands_by_table(t, c.cs_op)) << c.machine;
  }
}

}  // namespace rcll::refbox
