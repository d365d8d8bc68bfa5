// Ties the copies of LCM constants in sim/world.h to the generated values, so that sim/world.h
// need not include the generated headers: a changed .lcm file fails the build here instead of
// silently changing what the sim means by a number. Nothing to run; compile-time checks only.
#include <rcll/mps_command_t.hpp>
#include <rcll/skill_command_t.hpp>
#include <rcll/skill_status_t.hpp>
#include <rcll/workpiece_t.hpp>

#include "sim/world.h"

namespace rcll::sim {
namespace {

// skill codes (rcll::skill_command_t); kNone = 0 is robot_state_t's "no skill running"
static_assert(skill::kNone == 0);
static_assert(skill::kMoveToMachine == rcll::skill_command_t::MOVE_TO_MACHINE);
static_assert(skill::kMoveToPoint == rcll::skill_command_t::MOVE_TO_POINT);
static_assert(skill::kGetFromConveyor == rcll::skill_command_t::GET_FROM_CONVEYOR);
static_assert(skill::kGetFromShelf == rcll::skill_command_t::GET_FROM_SHELF);
static_assert(skill::kPutOnConveyor == rcll::skill_command_t::PUT_ON_CONVEYOR);
static_assert(skill::kPutOnSlide == rcll::skill_command_t::PUT_ON_SLIDE);
static_assert(skill::kDiscard == rcll::skill_command_t::DISCARD);
static_assert(skill::kEnterField == rcll::skill_command_t::ENTER_FIELD);
static_assert(skill::kStop == rcll::skill_command_t::STOP);
static_assert(skill::kExplore == rcll::skill_command_t::EXPLORE);
static_assert(side::kInput == rcll::skill_command_t::SIDE_INPUT);
static_assert(side::kOutput == rcll::skill_command_t::SIDE_OUTPUT);

// skill statuses (rcll::skill_status_t)
static_assert(skill::kIdle == rcll::skill_status_t::IDLE);
static_assert(skill::kRunning == rcll::skill_status_t::RUNNING);
static_assert(skill::kSucceeded == rcll::skill_status_t::SUCCEEDED);
static_assert(skill::kFailed == rcll::skill_status_t::FAILED);

// why a skill failed (rcll::skill_status_t ERR_*)
static_assert(skill_error::kNone == rcll::skill_status_t::ERR_NONE);
static_assert(skill_error::kBadCommand == rcll::skill_status_t::ERR_BAD_COMMAND);
static_assert(skill_error::kBusy == rcll::skill_status_t::ERR_BUSY);
static_assert(skill_error::kOutOfOrder == rcll::skill_status_t::ERR_OUT_OF_ORDER);
static_assert(skill_error::kAborted == rcll::skill_status_t::ERR_ABORTED);
static_assert(skill_error::kUnreachable == rcll::skill_status_t::ERR_UNREACHABLE);
static_assert(skill_error::kMoveTimeout == rcll::skill_status_t::ERR_MOVE_TIMEOUT);
static_assert(skill_error::kMoveFailed == rcll::skill_status_t::ERR_MOVE_FAILED);
static_assert(skill_error::kGripperFull == rcll::skill_status_t::ERR_GRIPPER_FULL);
static_assert(skill_error::kGripperEmpty == rcll::skill_status_t::ERR_GRIPPER_EMPTY);
static_assert(skill_error::kNoWorkpiece == rcll::skill_status_t::ERR_NO_WORKPIECE);
static_assert(skill_error::kShelfEmpty == rcll::skill_status_t::ERR_SHELF_EMPTY);
static_assert(skill_error::kOccupied == rcll::skill_status_t::ERR_OCCUPIED);
static_assert(skill_error::kHandlingFailed == rcll::skill_status_t::ERR_HANDLING_FAILED);
static_assert(skill_error::kDropped == rcll::skill_status_t::ERR_DROPPED);
static_assert(skill_error::kNotDetected == rcll::skill_status_t::ERR_NOT_DETECTED);

// machine commands (rcll::mps_command_t)
static_assert(mps::kReset == rcll::mps_command_t::RESET);
static_assert(mps::kDispenseBase == rcll::mps_command_t::DISPENSE_BASE);
static_assert(mps::kConveyorToMiddle == rcll::mps_command_t::CONVEYOR_TO_MIDDLE);
static_assert(mps::kConveyorToOutput == rcll::mps_command_t::CONVEYOR_TO_OUTPUT);
static_assert(mps::kMountRing == rcll::mps_command_t::MOUNT_RING);
static_assert(mps::kRetrieveCap == rcll::mps_command_t::RETRIEVE_CAP);
static_assert(mps::kMountCap == rcll::mps_command_t::MOUNT_CAP);
static_assert(mps::kDeliver == rcll::mps_command_t::DELIVER);
static_assert(mps::kSsRetrieve == rcll::mps_command_t::SS_RETRIEVE);
static_assert(mps::kSetLights == rcll::mps_command_t::SET_LIGHTS);
static_assert(mps::kConsumeSlide == rcll::mps_command_t::CONSUME_SLIDE);

// where a workpiece is (rcll::workpiece_t AT_*)
static_assert(at::kNone == rcll::workpiece_t::AT_NONE);
static_assert(at::kMachine == rcll::workpiece_t::AT_MACHINE);
static_assert(at::kShelf == rcll::workpiece_t::AT_SHELF);
static_assert(at::kSlide == rcll::workpiece_t::AT_SLIDE);
static_assert(at::kGripper == rcll::workpiece_t::AT_GRIPPER);
static_assert(at::kFloor == rcll::workpiece_t::AT_FLOOR);
static_assert(at::kDiscarded == rcll::workpiece_t::AT_DISCARDED);
static_assert(at::kDelivered == rcll::workpiece_t::AT_DELIVERED);

}  // namespace
}  // namespace rcll::sim
