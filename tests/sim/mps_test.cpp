#include <gtest/gtest.h>

#include "sim_test_util.h"

namespace rcll::sim {
namespace {
using namespace test;
using domain::BaseColor;
using domain::CapColor;
using domain::RingColor;

// Steps until the machine is no longer busy; returns the seconds it took.
double wait_idle(Harness& h, const std::string& m, double max_s = 60) {
  double t0 = h.world.time();
  for (int i = 0; i < max_s * 10 && h.world.machine(m)->busy(); ++i) h.tick();
  return h.world.time() - t0;
}

// Tests that DISPENSE_BASE makes the colour's next barcode at the chosen side in dispense + conveyor time.
TEST(Mps, DispenseBase) {
  Harness h(make_scenario("", 1));
  auto c = h.mps("C-BS", mps::kDispenseBase, 3, 2);
  h.tick({}, {c});
  EXPECT_TRUE(h.world.machine("C-BS")->busy());
  double t = wait_idle(h, "C-BS") + 0.1;
  EXPECT_NEAR(t, 1.1 + 2.656, 0.15);
  const MachineState* bs = h.world.machine("C-BS");
  EXPECT_EQ(bs->wp[kSlotOutput], 3001);
  EXPECT_EQ(bs->barcode, 3001);
  EXPECT_TRUE(bs->ready);
  EXPECT_EQ(bs->last_command_id, c.id);
  EXPECT_EQ(h.world.workpiece(3001)->base, BaseColor::Silver);
  // to the input side
  h.tick({}, {h.mps("C-BS", mps::kDispenseBase, 1, 1)});
  EXPECT_NEAR(wait_idle(h, "C-BS") + 0.1, 1.1 + 1.538, 0.15);
  EXPECT_EQ(bs->wp[kSlotInput], 1001);
}

// Tests that a ring is mounted in the ring time, consuming slide bases, between the conveyor legs.
TEST(Mps, RingStationFlow) {
  Harness h(make_scenario("", 1));
  int id = h.world.spawn_workpiece(BaseColor::Red, "C-RS1", kSlotInput);
  h.world.give_workpiece(domain::Team::Cyan, 1, BaseColor::Red);
  ASSERT_EQ(h.skill(machine_skill(skill::kPutOnSlide, "C-RS1", 1)).status, skill::kSucceeded);
  EXPECT_EQ(h.world.machine("C-RS1")->slide.size(), 1u);
  h.tick({}, {h.mps("C-RS1", mps::kConveyorToMiddle)});
  EXPECT_NEAR(wait_idle(h, "C-RS1") + 0.1, 1.538, 0.15);
  EXPECT_EQ(h.world.machine("C-RS1")->wp[kSlotMiddle], id);
  h.tick({}, {h.mps("C-RS1", mps::kMountRing, 1, static_cast<int>(RingColor::Green), 1)});
  EXPECT_NEAR(wait_idle(h, "C-RS1") + 0.1, 17.308, 0.15);
  ASSERT_EQ(h.world.workpiece(id)->rings.size(), 1u);
  EXPECT_EQ(h.world.workpiece(id)->rings[0], RingColor::Green);
  EXPECT_TRUE(h.world.machine("C-RS1")->slide.empty());  // one base consumed
  EXPECT_EQ(h.world.machine("C-RS1")->slide_count, 1);   // counted since the last reset
  h.tick({}, {h.mps("C-RS1", mps::kConveyorToOutput)});
  EXPECT_NEAR(wait_idle(h, "C-RS1") + 0.1, 2.656, 0.15);
  EXPECT_EQ(h.world.machine("C-RS1")->wp[kSlotOutput], id);
  EXPECT_TRUE(h.world.machine("C-RS1")->ready);
}

// Tests that a CS retrieves a carrier's cap into its buffer and mounts it on a base, in the cap time.
TEST(Mps, CapStationRetrieveAndMount) {
  Harness h(make_scenario("", 1));
  const MachineState* cs = h.world.machine("C-CS2");
  int carrier = cs->shelf[0];
  ASSERT_EQ(h.skill(machine_skill(skill::kGetFromShelf, "C-CS2", 1, 0)).status, skill::kSucceeded);
  ASSERT_EQ(h.skill(machine_skill(skill::kPutOnConveyor, "C-CS2", 1)).status, skill::kSucceeded);
  EXPECT_EQ(cs->wp[kSlotInput], carrier);
  h.tick({}, {h.mps("C-CS2", mps::kConveyorToMiddle)});
  wait_idle(h, "C-CS2");
  h.tick({}, {h.mps("C-CS2", mps::kRetrieveCap)});
  EXPECT_NEAR(wait_idle(h, "C-CS2") + 0.1, 17.5, 0.15);
  EXPECT_TRUE(cs->cap_buffered);
  EXPECT_EQ(h.world.workpiece(carrier)->cap, CapColor::None);
  h.tick({}, {h.mps("C-CS2", mps::kConveyorToOutput)});
  wait_idle(h, "C-CS2");
  ASSERT_EQ(h.skill(machine_skill(skill::kGetFromConveyor, "C-CS2", 2)).status, skill::kSucceeded);
  ASSERT_EQ(h.skill(SkillCommand{domain::Team::Cyan, 1, 0, skill::kDiscard}).status, skill::kSucceeded);
  // now a black base gets the buffered black cap
  int base = h.world.spawn_workpiece(BaseColor::Black, "C-CS2", kSlotInput);
  h.tick({}, {h.mps("C-CS2", mps::kConveyorToMiddle), h.mps("C-CS2", mps::kMountCap),
              h.mps("C-CS2", mps::kConveyorToOutput)});  // queued, run in order
  EXPECT_NEAR(wait_idle(h, "C-CS2") + 0.1, 1.538 + 17.5 + 2.656, 0.3);
  EXPECT_EQ(h.world.workpiece(base)->cap, CapColor::Black);
  EXPECT_FALSE(cs->cap_buffered);
  EXPECT_EQ(cs->wp[kSlotOutput], base);
}

// Tests that a conveyor command on an empty input waits (busy) until a robot puts a piece.
TEST(Mps, ConveyorWaitsForWorkpiece) {
  Harness h(make_scenario("", 1));
  auto c = h.mps("C-RS1", mps::kConveyorToMiddle);
  h.tick({}, {c});
  h.run(5);
  EXPECT_TRUE(h.world.machine("C-RS1")->busy());
  EXPECT_NE(h.world.machine("C-RS1")->last_command_id, c.id);
  int id = h.world.spawn_workpiece(BaseColor::Red, "C-RS1", kSlotInput);
  EXPECT_NEAR(wait_idle(h, "C-RS1"), 1.538, 0.2);
  EXPECT_EQ(h.world.machine("C-RS1")->wp[kSlotMiddle], id);
  EXPECT_EQ(h.world.machine("C-RS1")->last_command_id, c.id);
}

// Tests that a station operation first moves an input piece to the middle, and waits when there is none.
TEST(Mps, StationOperationFromInput) {
  Harness h(make_scenario("", 1));
  h.tick({}, {h.mps("C-RS2", mps::kMountRing, 0, static_cast<int>(RingColor::Blue))});
  h.run(20);
  EXPECT_TRUE(h.world.machine("C-RS2")->busy());  // waiting for a workpiece
  int id = h.world.spawn_workpiece(BaseColor::Black, "C-RS2", kSlotInput);
  EXPECT_NEAR(wait_idle(h, "C-RS2"), 1.538 + 17.308, 0.2);
  EXPECT_EQ(h.world.machine("C-RS2")->wp[kSlotMiddle], id);
  ASSERT_EQ(h.world.workpiece(id)->rings.size(), 1u);
  EXPECT_EQ(h.world.workpiece(id)->rings[0], RingColor::Blue);
}

// Tests that DELIVER takes the input piece into the order's gate in the gate's time.
TEST(Mps, DeliveryStation) {
  Harness h(make_scenario("", 1));
  int id = h.world.spawn_workpiece(BaseColor::Red, "C-DS", kSlotInput);
  h.tick({}, {h.mps("C-DS", mps::kDeliver, 2)});
  EXPECT_NEAR(wait_idle(h, "C-DS") + 0.1, 4.746, 0.15);
  EXPECT_EQ(h.world.workpiece(id)->at, at::kDelivered);
  EXPECT_EQ(h.world.workpiece(id)->slot, 2);
  EXPECT_EQ(h.world.machine("C-DS")->wp[kSlotInput], 0);
  EXPECT_EQ(h.world.machine("C-DS")->barcode, id);
}

// Tests that SS_RETRIEVE moves the stored piece to the output once; the store is empty after.
TEST(Mps, StorageStation) {
  Harness h(make_scenario("  ss_piece: {base: RED, rings: [BLUE], cap: GREY}\n", 1));
  int id = h.world.machine("C-SS")->store;
  ASSERT_NE(id, 0);
  EXPECT_EQ(h.world.workpiece(id)->rings.size(), 1u);
  h.tick({}, {h.mps("C-SS", mps::kSsRetrieve)});
  EXPECT_NEAR(wait_idle(h, "C-SS") + 0.1, 5.0, 0.15);
  EXPECT_EQ(h.world.machine("C-SS")->wp[kSlotOutput], id);
  EXPECT_TRUE(h.world.machine("C-SS")->ready);
  EXPECT_EQ(h.world.machine("C-SS")->store, 0);
}

// Tests that RESET loses conveyor pieces but keeps the slide, and a full reset (arg1 = 1) clears it too.
TEST(Mps, Reset) {
  Harness h(make_scenario("", 1));
  int a = h.world.spawn_workpiece(BaseColor::Red, "C-RS1", kSlotOutput);
  h.world.give_workpiece(domain::Team::Cyan, 1, BaseColor::Red);
  ASSERT_EQ(h.skill(machine_skill(skill::kPutOnSlide, "C-RS1", 1)).status, skill::kSucceeded);
  h.tick({}, {h.mps("C-RS1", mps::kConveyorToMiddle), h.mps("C-RS1", mps::kReset)});
  const MachineState* rs = h.world.machine("C-RS1");
  EXPECT_FALSE(rs->busy());
  EXPECT_EQ(rs->wp[kSlotOutput], 0);
  EXPECT_EQ(h.world.workpiece(a)->at, at::kDiscarded);
  EXPECT_EQ(rs->slide.size(), 1u);
  EXPECT_EQ(rs->slide_count, 0);
  h.tick({}, {h.mps("C-RS1", mps::kReset, 1)});
  EXPECT_TRUE(rs->slide.empty());
}

// Tests that SET_LIGHTS and CONSUME_SLIDE act at once.
TEST(Mps, LightsAndConsumeSlide) {
  Harness h(make_scenario("", 1));
  auto l = h.mps("C-RS2", mps::kSetLights, 0, 2, 1);
  h.tick({}, {l});
  EXPECT_EQ(h.world.machine("C-RS2")->lights[1], 2);
  EXPECT_EQ(h.world.machine("C-RS2")->lights[2], 1);
  EXPECT_EQ(h.world.machine("C-RS2")->last_command_id, l.id);
  h.world.give_workpiece(domain::Team::Cyan, 1, BaseColor::Red);
  ASSERT_EQ(h.skill(machine_skill(skill::kPutOnSlide, "C-RS2", 1), 120).status, skill::kSucceeded);
  h.tick({}, {h.mps("C-RS2", mps::kConsumeSlide, 1)});
  EXPECT_TRUE(h.world.machine("C-RS2")->slide.empty());
}

// Tests that lights set while a machine works are reported done only after the work, in id order.
TEST(Mps, LastCommandIdInOrder) {
  Harness h(make_scenario("", 1));
  auto d = h.mps("C-BS", mps::kDispenseBase, 1, 2);
  auto l = h.mps("C-BS", mps::kSetLights, 0, 1, 0);
  h.tick({}, {d, l});
  EXPECT_EQ(h.world.machine("C-BS")->lights[1], 1);  // lights change at once
  EXPECT_EQ(h.world.machine("C-BS")->last_command_id, 0);
  wait_idle(h, "C-BS");
  EXPECT_EQ(h.world.machine("C-BS")->last_command_id, l.id);
}

// Tests that commands for unknown machines or with bad codes are ignored without a crash.
TEST(Mps, BadCommandsIgnored) {
  Harness h(make_scenario("", 1));
  h.tick({}, {MpsCommand{"X-YZ", 1, mps::kReset}, MpsCommand{"C-BS", 2, 99}, MpsCommand{"C-BS", 3, mps::kMountCap}});
  h.run(1);
  EXPECT_FALSE(h.world.machine("C-BS")->busy());
  EXPECT_EQ(h.world.machine("C-BS")->last_command_id, 3);
}

}  // namespace
}  // namespace rcll::sim
