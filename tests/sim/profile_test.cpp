// The robotino-2019 profile: each failure consequence and robot process, forced on with the
// profile's own override keys, and its effect on the world (every workpiece accounted for).
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "domain/error.h"
#include "sim/profile.h"
#include "sim_test_util.h"

namespace rcll::sim {
namespace {
using namespace test;
using domain::BaseColor;
using domain::Team;

// The profile with every random process off except what `extra` (lines under `profile:`) turns on.
std::string quiet(const std::string& handling = "", const std::string& drive = "", const std::string& robots = "",
                  const std::string& gripper = "") {
  auto with = [](std::string defaults, const std::string& extra) {  // extra wins over the defaults
    std::string out;
    std::size_t p = 0;
    while (p < defaults.size()) {
      std::size_t e = defaults.find(", ", p);
      std::string kv = defaults.substr(p, e == std::string::npos ? std::string::npos : e - p);
      if (extra.find(kv.substr(0, kv.find(':') + 1)) == std::string::npos) out += (out.empty() ? "" : ", ") + kv;
      p = e == std::string::npos ? defaults.size() : e + 2;
    }
    if (!extra.empty()) out += (out.empty() ? "" : ", ") + extra;
    return "{" + out + "}";
  };
  std::string s = "  profile:\n    name: robotino-2019\n";
  s += "    drive: " + with("unreachable_p: 0, hiccup_per_m: 0", drive) + "\n";
  s += "    machines: {stuck_assembly_p: 0, stuck_conveyor_p: 0, stuck_dispense_p: 0, retrieve_tilt_p: 0}\n";
  s += "    robots: " + with("inoperable_per_h: 0", robots) + "\n";
  s += "    handling:\n";
  for (const char* h : {"conveyor_get", "conveyor_put", "shelf_get", "slide_put", "discard"})
    if (handling.find(h) == std::string::npos) s += std::string("      ") + h + ": {p: 0}\n";
  s += handling;
  s += "    gripper: " + with("askew_grasp_p: 0", gripper) + "\n";
  return s;
}

int dispense(Harness& h) {
  h.tick({}, {h.mps("C-BS", mps::kDispenseBase, 1, 2)});
  h.run(5);
  return h.world.machine("C-BS")->wp[kSlotOutput];
}

std::vector<nlohmann::json> faults_of(const Harness& h, const std::string& kind) {
  std::vector<nlohmann::json> v;
  for (const auto& f : h.faults) {
    auto j = nlohmann::json::parse(f.json);
    if (j["kind"] == kind) v.push_back(j);
  }
  return v;
}

// Every workpiece the world ever made is in exactly one known place, and the place agrees with
// the machine / robot that is said to hold it.
void expect_all_accounted(const World& w) {
  for (const auto& [id, p] : w.workpieces()) {
    SCOPED_TRACE("workpiece " + std::to_string(id));
    EXPECT_GE(p.at, at::kMachine);
    EXPECT_LE(p.at, at::kDelivered);
    if (p.at == at::kGripper) {
      bool held = false;
      for (const auto& r : w.robots()) held |= r.name == p.holder && r.holding == id;
      EXPECT_TRUE(held);
    }
    if (p.at == at::kMachine && p.slot != kSlotStore) {
      const MachineState* m = w.machine(p.holder);
      ASSERT_NE(m, nullptr);
      EXPECT_TRUE(m->wp[static_cast<std::size_t>(p.slot)] == id || m->askew == id);
    }
  }
  for (const auto& r : w.robots())
    if (r.holding) {
      ASSERT_NE(w.workpiece(r.holding), nullptr);
      EXPECT_EQ(w.workpiece(r.holding)->at, at::kGripper);
    }
}

// The refusal of a sim section (its file:line:col message), or "accepted".
std::string msg(const std::string& yaml) {
  try {
    make_config(yaml);
  } catch (const domain::InputError& e) {
    return std::string(e.what());
  }
  return std::string("accepted");
}

// Tests that the named profile is refused when unknown and that ideal stays the default.
TEST(Profile, DefaultIsIdealAndNamesAreChecked) {
  EXPECT_FALSE(make_config().profile.active());
  SimConfig c = make_config("  profile: robotino-2019\n");
  EXPECT_TRUE(c.profile.active());
  EXPECT_DOUBLE_EQ(c.robot.max_speed, c.profile.cruise_speed);  // the platform's cruise speed
  EXPECT_THROW(make_config("  profile: robotino-2023\n"), domain::InputError);
}

// Tests that bad profile numbers are refused with file:line:col and the key path.
TEST(Profile, BadParametersNameFileLineAndKey) {
  const std::string head = "  profile:\n    name: robotino-2019\n";
  std::string m = msg(head + "    handling:\n      conveyor_get: {p: 1.5}\n");
  EXPECT_NE(m.find("test.yaml:"), std::string::npos) << m;
  EXPECT_NE(m.find("key 'sim.profile.handling.conveyor_get.p'"), std::string::npos) << m;
  EXPECT_NE(m.find("0..1"), std::string::npos) << m;
  m = msg(head + "    handling:\n      shelf_get: {duration: -3}\n");
  EXPECT_NE(m.find("sim.profile.handling.shelf_get.duration"), std::string::npos) << m;
  m = msg(head + "    drive: {align: {dist: normal, mean: 5, sd: 2}}\n");
  EXPECT_NE(m.find("sim.profile.drive.align.min"), std::string::npos) << m;
  EXPECT_NE(m.find("negative times"), std::string::npos) << m;
  m = msg(head + "    drive: {align: {dist: normal, mean: 5, sd: 2, min: -1}}\n");
  EXPECT_NE(m.find("negative times"), std::string::npos) << m;
  m = msg(head + "    drive: {hiccup: {dist: uniform, min: -2, max: 3}}\n");
  EXPECT_NE(m.find("sim.profile.drive.hiccup.min"), std::string::npos) << m;
  // another distribution's keys (lo/hi for min/max) are named, not "min: required key is missing"
  m = msg(head + "    drive: {hiccup: {dist: uniform, lo: 1, hi: 3}}\n");
  EXPECT_NE(m.find("key 'sim.profile.drive.hiccup.lo': unknown key for a uniform distribution (known here: dist, max, min)"),
            std::string::npos) << m;
  m = msg(head + "    drive: {align: {dist: lognormal, mean: 5, sd: 1, max: 9}}\n");
  EXPECT_NE(m.find("key 'sim.profile.drive.align.max': unknown key for a lognormal distribution"), std::string::npos) << m;
  m = msg(head + "    robots: {maintenance: {dist: lognormal, mean: 1, sd: 1, min: 2}}\n");
  EXPECT_NE(m.find("sim.profile.robots.maintenance.mean"), std::string::npos) << m;
  m = msg(head + "    handling:\n      conveyor_put: {consequences: {retry: 0.5, drop: 0.2}}\n");
  EXPECT_NE(m.find("= 1"), std::string::npos) << m;
  m = msg(head + "    handling:\n      conveyor_get: {consequences: {misalign: 1}}\n");
  EXPECT_NE(m.find("misalign applies to puts"), std::string::npos) << m;
  m = msg(head + "    handling:\n      conveyor_put: {consequences: {retry: 0.5, unseen: 0.5}}\n");
  EXPECT_NE(m.find("key 'sim.profile.handling.conveyor_put.consequences.unseen'"), std::string::npos) << m;
  EXPECT_NE(m.find("unseen applies to slide puts"), std::string::npos) << m;
  m = msg(head + "    drive: {unreachable_p: -0.1}\n");
  EXPECT_NE(m.find("sim.profile.drive.unreachable_p"), std::string::npos) << m;
  m = msg(head + "    gripper: {decalibrated_factor: 0.5}\n");
  EXPECT_NE(m.find("sim.profile.gripper.decalibrated_factor"), std::string::npos) << m;
  m = msg(head + "    gripper: {askew_put_p: 1.2}\n");
  EXPECT_NE(m.find("sim.profile.gripper.askew_put_p"), std::string::npos) << m;
  m = msg("  profile: robotino-2019\n  failures: {move: {p: 0.1}}\n");
  EXPECT_NE(m.find("key 'sim.failures'"), std::string::npos) << m;
  m = msg(head + "    bogus: 1\n");
  EXPECT_NE(m.find("bogus"), std::string::npos) << m;
}

// Tests that a distribution given without `dist` changes only the named parameters of the
// profile's own (a recalibration's `duration: {mean: 20}`), and is checked as a whole afterwards.
TEST(Profile, PartialDistributionKeepsTheProfilesShape) {
  const std::string head = "  profile:\n    name: robotino-2019\n";
  const Dist shipped = make_config("  profile: robotino-2019\n").profile.of(Handling::ConveyorGet).duration;
  ASSERT_EQ(shipped.kind, Dist::Kind::LogNormal);
  const Dist d = make_config(head + "    handling:\n      conveyor_get: {duration: {mean: 20}}\n").profile.of(Handling::ConveyorGet).duration;
  EXPECT_EQ(d.kind, Dist::Kind::LogNormal);
  EXPECT_DOUBLE_EQ(d.mean, 20);
  EXPECT_DOUBLE_EQ(d.sd, shipped.sd);
  EXPECT_DOUBLE_EQ(d.min, shipped.min);
  const Dist a = make_config(head + "    drive: {align: {sd: 0.5}}\n").profile.align;
  const Dist align = make_config("  profile: robotino-2019\n").profile.align;
  EXPECT_EQ(a.kind, align.kind);
  EXPECT_DOUBLE_EQ(a.mean, align.mean);
  EXPECT_DOUBLE_EQ(a.sd, 0.5);
  // still checked: a mean below the kept min, a key the kept shape does not have
  std::string m = msg(head + "    handling:\n      conveyor_get: {duration: {mean: 1}}\n");
  EXPECT_NE(m.find("key 'sim.profile.handling.conveyor_get.duration.mean': expected a mean above min"), std::string::npos) << m;
  m = msg(head + "    handling:\n      conveyor_get: {duration: {value: 3}}\n");
  EXPECT_NE(m.find("key 'sim.profile.handling.conveyor_get.duration.value': unknown key for a lognormal distribution"),
            std::string::npos) << m;
  // with `dist` the distribution is given whole, as before
  m = msg(head + "    handling:\n      conveyor_get: {duration: {dist: lognormal, mean: 20}}\n");
  EXPECT_NE(m.find("duration.sd': required key is missing"), std::string::npos) << m;
}

// Tests that distributions never draw negative times and have about the configured mean.
TEST(Profile, DistributionsArePositiveWithTheirMean) {
  domain::Rng rng(7, "test");
  for (const Dist& d : {Dist::lognormal(12, 4, 6), Dist::uniform(2, 8), Dist{Dist::Kind::Normal, 3, 4, 0, 0}}) {
    double sum = 0, lo = 1e9;
    for (int i = 0; i < 4000; ++i) {
      double v = d.sample(rng);
      sum += v;
      lo = std::min(lo, v);
    }
    EXPECT_GE(lo, d.kind == Dist::Kind::LogNormal ? d.min : 0.0);
    if (d.kind != Dist::Kind::Normal) {
      EXPECT_NEAR(sum / 4000, d.mean, 0.05 * d.mean);
    }
  }
}

// Tests that a dropped grasp leaves the piece on the floor, off the machine and the gripper.
TEST(Profile, DropLosesThePiece) {
  Harness h(make_scenario(quiet("      conveyor_get: {p: 1, consequences: {drop: 1}}\n"), 1));
  const int id = dispense(h);
  SkillStatus s = h.skill(machine_skill(skill::kGetFromConveyor, "C-BS", 2), 200);
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_FALSE(s.holding);
  EXPECT_EQ(h.world.workpiece(id)->at, at::kFloor);
  EXPECT_EQ(h.world.machine("C-BS")->wp[kSlotOutput], 0);
  EXPECT_FALSE(h.world.machine("C-BS")->ready);
  ASSERT_EQ(faults_of(h, "conveyor_get").size(), 1u);
  EXPECT_EQ(faults_of(h, "conveyor_get")[0]["effect"], "drop");
  expect_all_accounted(h.world);
}

// Tests that an undetected grasp fails the skill while the piece really is in the gripper.
TEST(Profile, UndetectedObjectIsInTheGripper) {
  Harness h(make_scenario(quiet("      conveyor_get: {p: 1, consequences: {undetected: 1}}\n"), 1));
  const int id = dispense(h);
  SkillStatus s = h.skill(machine_skill(skill::kGetFromConveyor, "C-BS", 2), 200);
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_NE(s.reason.find("not detected"), std::string::npos);
  EXPECT_TRUE(s.holding);  // the gripper sensor sees it once the skill is over
  EXPECT_EQ(h.world.workpiece(id)->at, at::kGripper);
  EXPECT_EQ(h.world.robots()[0].holding, id);
  expect_all_accounted(h.world);
}

// Tests that a get with a piece still in the gripper (e.g. one the skill did not detect) opens
// the gripper first: that piece falls to the floor and the new one is taken.
TEST(Profile, GetOpensTheGripperFirst) {
  Harness h(make_scenario(quiet(), 1));
  h.world.give_workpiece(Team::Cyan, 1, BaseColor::Red);
  const int old = h.world.robots()[0].holding;
  const int id = dispense(h);
  ASSERT_NE(id, 0);
  SkillStatus s = h.skill(machine_skill(skill::kGetFromConveyor, "C-BS", 2), 200);
  EXPECT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_EQ(h.world.robots()[0].holding, id);
  EXPECT_EQ(h.world.workpiece(old)->at, at::kFloor);
  ASSERT_EQ(faults_of(h, "gripper").size(), 1u);
  EXPECT_EQ(faults_of(h, "gripper")[0]["workpiece"], old);
  expect_all_accounted(h.world);
}

// Tests that a jammed base dispense leaves the BS busy with no base at its output until RESET.
TEST(Profile, JammedDispense) {
  std::string sim = quiet();
  sim.replace(sim.find("stuck_dispense_p: 0"), 19, "stuck_dispense_p: 1");
  Harness h(make_scenario(sim, 1));
  EXPECT_EQ(dispense(h), 0);
  h.run(60);
  const MachineState* m = h.world.machine("C-BS");
  EXPECT_TRUE(m->busy());
  EXPECT_EQ(m->wp[kSlotOutput], 0);
  ASSERT_EQ(faults_of(h, "stuck").size(), 1u);
  EXPECT_EQ(faults_of(h, "stuck")[0]["effect"], "base jammed at the dispenser");
  h.tick({}, {h.mps("C-BS", mps::kReset)});
  EXPECT_FALSE(m->busy());
  expect_all_accounted(h.world);
}

// Tests that a carrier a cap retrieval left tilted falls off when the robot grasps it at the
// output, even with a gripper that never fails otherwise.
TEST(Profile, TiltedCarrierFallsAtTheGet) {
  std::string sim = quiet();
  sim.replace(sim.find("retrieve_tilt_p: 0"), 18, "retrieve_tilt_p: 1");
  Harness h(make_scenario(sim, 1));
  const int id = h.world.spawn_workpiece(BaseColor::Red, "C-CS2", kSlotInput);
  ASSERT_NE(id, 0);
  h.tick({}, {h.mps("C-CS2", mps::kConveyorToMiddle), h.mps("C-CS2", mps::kRetrieveCap),
              h.mps("C-CS2", mps::kConveyorToOutput)});
  h.run(40);
  ASSERT_EQ(h.world.machine("C-CS2")->wp[kSlotOutput], id);
  ASSERT_EQ(faults_of(h, "tilted").size(), 1u);
  SkillStatus s = h.skill(machine_skill(skill::kGetFromConveyor, "C-CS2", 2), 200);
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_EQ(h.world.workpiece(id)->at, at::kFloor);
  EXPECT_EQ(h.world.machine("C-CS2")->wp[kSlotOutput], 0);
  EXPECT_EQ(h.world.robots()[0].holding, 0);
  expect_all_accounted(h.world);
}

// Tests that a misaligned put succeeds for the robot, the input sensor misses the piece, the
// machine cannot take it (the conveyor waits), and a RESET (the broken machine's) removes it.
TEST(Profile, MisalignedPutTheMachineCannotTake) {
  Harness h(make_scenario(quiet("      conveyor_put: {p: 1, consequences: {misalign: 1}}\n"), 1));
  h.world.give_workpiece(Team::Cyan, 1, BaseColor::Red);
  const int id = h.world.robots()[0].holding;
  SkillStatus s = h.skill(machine_skill(skill::kPutOnConveyor, "C-CS1", 1), 200);
  EXPECT_EQ(s.status, skill::kSucceeded);
  EXPECT_FALSE(s.holding);
  const MachineState* m = h.world.machine("C-CS1");
  EXPECT_EQ(m->wp[kSlotInput], 0);  // what MPS_SENSOR reports as wp_input
  EXPECT_EQ(m->askew, id);
  EXPECT_EQ(h.world.workpiece(id)->at, at::kMachine);
  EXPECT_EQ(h.world.workpiece(id)->holder, "C-CS1");
  expect_all_accounted(h.world);
  h.tick({}, {h.mps("C-CS1", mps::kConveyorToMiddle)});
  h.run(30);  // far longer than the 1.5 s conveyor leg: it never sees the piece
  EXPECT_TRUE(m->busy());
  EXPECT_EQ(m->wp[kSlotMiddle], 0);
  // the next robot cannot put on the blocked input either
  h.world.give_workpiece(Team::Cyan, 1, BaseColor::Black);
  s = h.skill(machine_skill(skill::kPutOnConveyor, "C-CS1", 1), 200);
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_NE(s.reason.find("occupied"), std::string::npos);
  h.tick({}, {h.mps("C-CS1", mps::kReset)});  // the refbox resets a BROKEN machine
  EXPECT_EQ(m->askew, 0);
  EXPECT_FALSE(m->busy());
  EXPECT_EQ(h.world.workpiece(id)->at, at::kDiscarded);
  expect_all_accounted(h.world);
}

// Tests that an unseen slide put fails the skill with the gripper empty while the base really
// went down the slide: it is on the slide and in the slide counter the refbox reads (MPS_SENSOR
// slide_count), so the refbox counts a base the agent does not (a 4th unused base breaks the RS:
// refbox machines_test "4th unused base"); the RS consumes it like any other.
TEST(Profile, UnseenSlidePutIsOnTheSlide) {
  Harness h(make_scenario(quiet("      slide_put: {p: 1, consequences: {unseen: 1}}\n"), 1));
  const MachineState* m = h.world.machine("C-RS1");
  for (int k = 1; k <= 2; ++k) {
    h.world.give_workpiece(Team::Cyan, 1, BaseColor::Red);
    const int id = h.world.robots()[0].holding;
    SkillStatus s = h.skill(machine_skill(skill::kPutOnSlide, "C-RS1", 1), 200);
    EXPECT_EQ(s.status, skill::kFailed);
    EXPECT_EQ(s.error, skill_error::kHandlingFailed);
    EXPECT_NE(s.reason.find("not seen to leave the gripper"), std::string::npos) << s.reason;
    EXPECT_FALSE(s.holding);  // the agent sees an empty gripper and forgets the base
    EXPECT_EQ(h.world.workpiece(id)->at, at::kSlide);
    EXPECT_EQ(h.world.workpiece(id)->holder, "C-RS1");
    EXPECT_EQ(m->slide.size(), static_cast<std::size_t>(k));
    EXPECT_EQ(m->slide_count, k);
    expect_all_accounted(h.world);
  }
  auto f = faults_of(h, "slide_put");
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0]["effect"], "unseen");
  const int first = m->slide.front();
  h.world.spawn_workpiece(BaseColor::Black, "C-RS1", kSlotInput);
  h.tick({}, {h.mps("C-RS1", mps::kMountRing, 1, static_cast<int>(domain::RingColor::Green), 1)});
  h.run(25);
  EXPECT_EQ(m->slide.size(), 1u);  // the ring used the oldest base
  EXPECT_EQ(h.world.workpiece(first)->at, at::kDiscarded);
  expect_all_accounted(h.world);
}

// Tests that a slide put that missed the slide ("misalign" on slide_put) reports success with
// the gripper empty while the base lies on the floor beside the RS: the slide and its counter
// (MPS_SENSOR slide_count, what the refbox counts) never saw it, so the agent counts one base
// more than the refbox, and a prepare that needs it breaks the RS (refbox: "ring colour needs N
// bases, slide holds M": refbox machines_test Broken.RingTooFewBases).
TEST(Profile, MissedSlidePutIsOnTheFloor) {
  Harness h(make_scenario(quiet("      slide_put: {p: 1, consequences: {misalign: 1}}\n"), 1));
  const MachineState* m = h.world.machine("C-RS1");
  h.world.give_workpiece(Team::Cyan, 1, BaseColor::Red);
  const int id = h.world.robots()[0].holding;
  SkillStatus s = h.skill(machine_skill(skill::kPutOnSlide, "C-RS1", 1), 200);
  EXPECT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_FALSE(s.holding);
  EXPECT_EQ(h.world.workpiece(id)->at, at::kFloor);
  EXPECT_TRUE(m->slide.empty());
  EXPECT_EQ(m->slide_count, 0);
  auto f = faults_of(h, "slide_put");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0]["effect"], "misalign");
  expect_all_accounted(h.world);
}

// Tests that a base grasped askew at the BS makes every conveyor put of it fail with the piece
// still in the gripper (the robot and the input sensor the refbox reads say so: holding, input
// empty), that such a put can also drop it, and that a discard or a new grasp ends it; a piece
// grasped at another machine's output is never askew.
TEST(Profile, AskewGraspFailsItsPutsUntilGone) {
  auto setup = [](const std::string& drop) {
    return make_scenario(quiet("", "", "", "askew_grasp_p: 1, askew_put_p: 1, askew_drop_p: " + drop), 1);
  };
  Harness h(setup("0"));
  int id = dispense(h);
  SkillStatus s = h.skill(machine_skill(skill::kGetFromConveyor, "C-BS", 2), 200);
  ASSERT_EQ(s.status, skill::kSucceeded) << s.reason;
  ASSERT_EQ(faults_of(h, "askew").size(), 1u);
  EXPECT_EQ(faults_of(h, "askew")[0]["workpiece"], id);
  const MachineState* rs = h.world.machine("C-RS1");
  for (int k = 0; k < 3; ++k) {  // persistent: each put of that piece fails again
    s = h.skill(machine_skill(skill::kPutOnConveyor, "C-RS1", 1), 200);
    EXPECT_EQ(s.status, skill::kFailed);
    EXPECT_TRUE(s.holding);
    EXPECT_EQ(h.world.robots()[0].holding, id);
    EXPECT_EQ(rs->wp[kSlotInput], 0);  // MPS_SENSOR: nothing reached the input
    EXPECT_EQ(rs->askew, 0);
    EXPECT_EQ(h.world.workpiece(id)->at, at::kGripper);
    expect_all_accounted(h.world);
  }
  EXPECT_EQ(faults_of(h, "askew").size(), 4u);  // the grasp and three failed puts
  SkillCommand d;
  d.skill = skill::kDiscard;
  s = h.skill(d, 60);  // a discard drops it into the bin whatever its seat
  EXPECT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_FALSE(s.holding);
  EXPECT_EQ(h.world.workpiece(id)->at, at::kDiscarded);
  expect_all_accounted(h.world);

  // a piece from a machine's output (here the RS's) sits as the conveyor left it: its put works
  const int out = h.world.spawn_workpiece(BaseColor::Red, "C-RS1", kSlotOutput);
  s = h.skill(machine_skill(skill::kGetFromConveyor, "C-RS1", 2), 200);
  ASSERT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_EQ(faults_of(h, "askew").size(), 4u);
  s = h.skill(machine_skill(skill::kPutOnConveyor, "C-CS1", 1), 200);
  EXPECT_EQ(s.status, skill::kSucceeded) << s.reason;
  EXPECT_EQ(h.world.machine("C-CS1")->wp[kSlotInput], out);
  expect_all_accounted(h.world);

  // with askew_drop_p 1 the failed put drops it: on the floor, neither held nor on the input
  Harness h2(setup("1"));
  id = dispense(h2);
  ASSERT_EQ(h2.skill(machine_skill(skill::kGetFromConveyor, "C-BS", 2), 200).status, skill::kSucceeded);
  s = h2.skill(machine_skill(skill::kPutOnConveyor, "C-RS1", 1), 200);
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_FALSE(s.holding);
  EXPECT_EQ(h2.world.workpiece(id)->at, at::kFloor);
  EXPECT_EQ(h2.world.machine("C-RS1")->wp[kSlotInput], 0);
  ASSERT_EQ(faults_of(h2, "conveyor_put").size(), 1u);
  EXPECT_EQ(faults_of(h2, "conveyor_put")[0]["effect"], "drop");
  expect_all_accounted(h2.world);
}

// Tests that a failure can decalibrate the gripper: while it is, every action of the class fails
// (p 0.4 with factor 100: 1 - 0.6^100, practically 1) until the configured time is over.
TEST(Profile, DecalibratedGripperFailsWhileDecalibrated) {
  Harness h(make_scenario(quiet("      conveyor_get: {p: 0.4, consequences: {retry: 1}, decalibrate_p: 1}\n", "", "",
                                "decalibrated_for: 60, decalibrated_factor: 100"),
                          1));
  dispense(h);
  int first_fail = -1;
  for (int k = 0; k < 40 && first_fail < 0; ++k) {
    SkillStatus s = h.skill(machine_skill(skill::kGetFromConveyor, "C-BS", 2), 200);
    if (s.status == skill::kFailed) {
      first_fail = k;
    } else {  // got it: throw it away and fetch a new one for the next try
      SkillCommand d;
      d.skill = skill::kDiscard;
      h.skill(d, 60);
      dispense(h);
    }
  }
  ASSERT_GE(first_fail, 0);
  auto decal = faults_of(h, "decalibrated");
  ASSERT_EQ(decal.size(), 1u);
  EXPECT_NEAR(h.world.robots()[0].decal_until, decal[0]["t"].get<double>() + 60, 1e-6);
  const double t0 = h.world.time();
  int fails = 0, tries = 0;
  while (h.world.time() < t0 + 40) {  // within the 60 s decalibration
    SkillStatus s = h.skill(machine_skill(skill::kGetFromConveyor, "C-BS", 2), 200);
    ++tries;
    fails += s.status == skill::kFailed;
  }
  EXPECT_GE(tries, 2);
  EXPECT_EQ(fails, tries);  // 1 - 0.6^100: every try fails while decalibrated
  EXPECT_EQ(faults_of(h, "decalibrated").size(), 1u);  // no new decalibration while it lasts
  expect_all_accounted(h.world);
}

// Tests the decalibrated failure probability: as if the action had `factor` chances to fail,
// so it rises with the factor but never saturates below a factor of infinity (a factor times p
// made every shelf and slide action fail while decalibrated: 0.4 x 2.5 = 1).
TEST(Profile, DecalibratedProbabilityDoesNotSaturate) {
  EXPECT_DOUBLE_EQ(decalibrated_p(0.2, 1.0), 0.2);
  EXPECT_NEAR(decalibrated_p(0.17, 2.5), 1 - std::pow(0.83, 2.5), 1e-12);  // conveyor get: 0.37
  EXPECT_NEAR(decalibrated_p(0.4, 2.5), 0.72, 0.005);
  EXPECT_LT(decalibrated_p(0.4, 2.5), 1.0);
  EXPECT_GT(decalibrated_p(0.4, 3.0), decalibrated_p(0.4, 2.5));
  EXPECT_DOUBLE_EQ(decalibrated_p(0.0, 50.0), 0.0);
  EXPECT_DOUBLE_EQ(decalibrated_p(1.0, 2.0), 1.0);
}

// Tests that an unreachable target fails the move part-way and stays unreachable for a while:
// the next move there fails after unreachable_detect_s without the robot moving.
TEST(Profile, UnreachablePositionStaysUnreachable) {
  Harness h(make_scenario(quiet("", "unreachable_p: 1, unreachable_for: 100, unreachable_detect_s: 4"), 1));
  SkillStatus s = h.skill(move_to_machine("C-DS", 1), 200);
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_NE(s.reason.find("unreachable"), std::string::npos);
  ASSERT_EQ(faults_of(h, "move").size(), 1u);
  EXPECT_EQ(faults_of(h, "move")[0]["effect"], "unreachable");
  h.run(3);  // it stops where the move failed
  const domain::Pose2 before = h.world.robot_pose(0);
  const double t0 = h.world.time();
  s = h.skill(move_to_machine("C-DS", 1), 200);
  EXPECT_EQ(s.status, skill::kFailed);
  EXPECT_NE(s.reason.find("for now"), std::string::npos);
  EXPECT_NEAR(h.world.time() - t0, 4.0, 0.3);
  EXPECT_NEAR(h.world.robot_pose(0).x, before.x, 0.05);
  EXPECT_NEAR(h.world.robot_pose(0).y, before.y, 0.05);
}

// Tests that the robotino drives slower than the ideal robot, slows down near machines and
// aligns before handling: the same put takes longer.
TEST(Profile, SlowerDrivingAndAlignment) {
  auto put_time = [](const std::string& sim) {
    Harness h(make_scenario(sim, 1));
    h.world.give_workpiece(Team::Cyan, 1, BaseColor::Red);
    const double t0 = h.world.time();
    SkillStatus s = h.skill(machine_skill(skill::kPutOnConveyor, "C-CS1", 1), 300);
    EXPECT_EQ(s.status, skill::kSucceeded);
    return h.world.time() - t0;
  };
  const double ideal = put_time(""), robotino = put_time(quiet());
  EXPECT_GT(robotino, ideal * 1.5) << ideal << " vs " << robotino;
}

// Tests that an inoperable robot stops, is taken out by the team (its piece goes with the team
// member), reported to the referee, and reinserted in its insertion area after maintenance;
// after max_maintenance it stays out.
TEST(Profile, InoperableRobotGoesToMaintenanceAndComesBack) {
  Harness h(make_scenario(quiet("", "",
                                "inoperable_per_h: 360, maintenance_react: 5, maintenance: 20, max_maintenance: 1"),
                          1));
  h.world.give_workpiece(Team::Cyan, 1, BaseColor::Red);
  const int id = h.world.robots()[0].holding;
  std::vector<World::StepResult::Maintenance> requests;
  auto tick = [&](const std::vector<SkillCommand>& sk = {}) {
    auto r = h.tick(sk);
    requests.insert(requests.end(), r.maintenance.begin(), r.maintenance.end());
  };
  const domain::Pose2 start = h.world.robot_pose(0);
  // drive back and forth until it breaks down (360 per hour: mean 10 s of running skills)
  SkillCommand far = move_to_machine("M-DS", 1), home = move_to_machine("C-DS", 1);
  bool down = false;
  for (int k = 0; k < 40 && !down; ++k) {
    SkillCommand c = k % 2 ? home : far;
    c.team = Team::Cyan;
    c.robot = 1;
    c.id = h.next_id++;
    tick({c});
    for (int i = 0; i < 900 && h.world.status(0).status == skill::kRunning; ++i) tick();
    down = !h.world.status(0).active;
  }
  ASSERT_TRUE(down);
  EXPECT_EQ(h.world.status(0).reason, "robot inoperable");
  ASSERT_EQ(faults_of(h, "inoperable").size(), 1u);
  for (int i = 0; i < 60; ++i) tick();  // > maintenance_react
  EXPECT_EQ(h.world.workpiece(id)->at, at::kDiscarded);  // the team member took it off
  EXPECT_EQ(h.world.robots()[0].holding, 0);
  EXPECT_LT(h.world.robot_pose(0).y, 0);  // off the field
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_TRUE(requests[0].out);
  SkillStatus refused = h.skill(move_to_point(0, 4, 0), 5);
  EXPECT_FALSE(refused.active);
  for (int i = 0; i < 250; ++i) tick();  // > maintenance 20 s
  EXPECT_TRUE(h.world.status(0).active);
  ASSERT_EQ(requests.size(), 2u);
  EXPECT_FALSE(requests[1].out);
  EXPECT_NEAR(h.world.robot_pose(0).x, start.x, 0.05);
  EXPECT_NEAR(h.world.robot_pose(0).y, start.y, 0.05);
  EXPECT_EQ(faults_of(h, "reinserted").size(), 1u);
  // the second breakdown: max_maintenance 1, so the team keeps it out for good
  for (int k = 0; k < 40 && h.world.status(0).active; ++k) {
    SkillCommand c = k % 2 ? home : far;
    c.team = Team::Cyan;
    c.robot = 1;
    c.id = h.next_id++;
    tick({c});
    for (int i = 0; i < 900 && h.world.status(0).status == skill::kRunning; ++i) tick();
  }
  for (int i = 0; i < 600; ++i) tick();
  EXPECT_FALSE(h.world.status(0).active);
  EXPECT_EQ(requests.size(), 3u);
  EXPECT_EQ(faults_of(h, "reinserted").size(), 1u);
  expect_all_accounted(h.world);
}

// Tests that stuck assembly steps jam the machine (busy until RESET) and are reported.
TEST(Profile, StuckAssemblyStep) {
  std::string sim = quiet();
  sim.replace(sim.find("stuck_assembly_p: 0"), 19, "stuck_assembly_p: 1");
  Harness h(make_scenario(sim, 1));
  const int id = h.world.spawn_workpiece(BaseColor::Red, "C-RS1", kSlotInput);
  ASSERT_NE(id, 0);
  h.tick({}, {h.mps("C-RS1", mps::kMountRing, 1, 1, 0)});
  h.run(60);
  const MachineState* m = h.world.machine("C-RS1");
  EXPECT_TRUE(m->busy());
  EXPECT_TRUE(h.world.workpiece(id)->rings.empty());
  ASSERT_EQ(faults_of(h, "stuck").size(), 1u);
  EXPECT_EQ(faults_of(h, "stuck")[0]["effect"], "assembly step stuck");
  h.tick({}, {h.mps("C-RS1", mps::kReset)});
  EXPECT_FALSE(m->busy());
  expect_all_accounted(h.world);
}

// Tests that the same profile scenario and seed give the same world, and another seed another.
TEST(Profile, Deterministic) {
  auto run = [](uint64_t seed) {
    Harness h(make_scenario("  profile: robotino-2019\n", 1, 0, seed));
    h.world.give_workpiece(Team::Cyan, 1, BaseColor::Red);
    h.skill(machine_skill(skill::kPutOnConveyor, "C-CS1", 1), 300);
    h.skill(move_to_machine("C-DS", 1), 300);
    return std::make_pair(h.world.hash(), h.faults.size());
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3).first, run(4).first);
}

}  // namespace
}  // namespace rcll::sim
