// The end of a grasp or a put at a machine, for both robot models: the ideal robot
// (skills.cpp, end_act) and the robotino-2019 profile (handling_model.cpp, profile_end_act)
// decide whether and how the action failed; what that does to the world is written once here.
#include "sim/world.h"

namespace rcll::sim {

void World::finish_get(std::size_t i, MachineState& m, int* src, HandlingFail f, const char* kind,
                       const std::string& effect, double fx, double fy) {
  RobotState& r = robots_[i];
  const int id = *src;
  if (!id) return finish_skill(i, false, "workpiece vanished during the grasp", skill_error::kNoWorkpiece);
  if (f != HandlingFail::None) fault("robot", r.name, kind, effect, id, r.cmd.machine);
  if (f == HandlingFail::Retry) return finish_skill(i, false, std::string(kind) + " failed (injected)", skill_error::kHandlingFailed);
  if (f == HandlingFail::Misplace) {
    m.jam_next = true;  // knocked askew: it stays, and the machine's next operation jams
    return finish_skill(i, false, std::string(kind) + " failed, workpiece misplaced (injected)", skill_error::kHandlingFailed);
  }
  *src = 0;
  if (r.cmd.skill == skill::kGetFromConveyor) m.ready = false;
  if (f == HandlingFail::Drop) {
    drop_to_floor(id, fx, fy);
    return finish_skill(i, false, "workpiece dropped (injected)", skill_error::kDropped);
  }
  r.holding = id;
  auto& w = wps_[id];
  w.at = at::kGripper;
  w.holder = r.name;
  w.slot = 0;
  // Undetected: it is in the gripper, but the skill did not see it arrive
  if (f == HandlingFail::Undetected) return finish_skill(i, false, "object not detected in the gripper (injected)", skill_error::kNotDetected);
  finish_skill(i, true);
}

void World::finish_put(std::size_t i, MachineState& m, HandlingFail f, const char* kind, const std::string& effect,
                       double fx, double fy) {
  RobotState& r = robots_[i];
  const int id = r.holding;
  if (!id) return finish_skill(i, false, "gripper is empty", skill_error::kGripperEmpty);
  const bool conveyor = r.cmd.skill == skill::kPutOnConveyor;
  if (conveyor && (m.wp[kSlotInput] || m.askew)) return finish_skill(i, false, r.cmd.machine + " input conveyor is occupied", skill_error::kOccupied);
  if (f != HandlingFail::None) fault("robot", r.name, kind, effect, id, r.cmd.machine);
  if (f == HandlingFail::Retry) return finish_skill(i, false, std::string(kind) + " failed (injected)", skill_error::kHandlingFailed);
  r.holding = 0;
  if (f == HandlingFail::Drop) {
    drop_to_floor(id, fx, fy);
    return finish_skill(i, false, "workpiece dropped (injected)", skill_error::kDropped);
  }
  if (f == HandlingFail::Misalign && !conveyor) {
    // slide: the put missed the slide (its position was detected off); the skill believes it
    // worked, the base falls beside the RS, and the slide's counter never sees it
    drop_to_floor(id, fx, fy);
    return finish_skill(i, true);
  }
  if (f == HandlingFail::Misalign && conveyor) {
    // the skill believes it worked; the piece sits askew where the input sensor cannot see it
    m.askew = id;
    auto& w = wps_[id];
    w.at = at::kMachine;
    w.holder = m.name;
    w.slot = kSlotInput;
    return finish_skill(i, true);
  }
  if (f == HandlingFail::Misplace) m.jam_next = true;  // the robot believes it worked; the next operation jams
  if (conveyor) {
    place_at_machine(m, id, kSlotInput);
  } else {
    auto& w = wps_[id];
    w.at = at::kSlide;
    w.holder = m.name;
    w.slot = static_cast<int>(m.slide.size());
    m.slide.push_back(id);
    m.slide_count += 1;  // the slide's counter sees it: the refbox counts the base
  }
  // Unseen (slide): the base went down the slide, but the skill did not see it leave the
  // gripper and fails; the gripper is empty, so the agent forgets the piece without counting it
  if (f == HandlingFail::Unseen)
    return finish_skill(i, false, std::string(kind) + " failed, the base was not seen to leave the gripper (injected)",
                        skill_error::kHandlingFailed);
  finish_skill(i, true);
}

}  // namespace rcll::sim
