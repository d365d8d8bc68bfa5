#pragma once
// Robot and machine profiles: how the simulated platform behaves. `ideal` (the default) is the
// bench's ideal robot (fixed durations, failures only where sim.failures injects them);
// `robotino-2019` models the Carologistics Robotino 3 fleet and the MPS of RoboCup 2019 as seeded
// per-robot / per-machine processes: slower driving with a slow-down near machines, alignment at
// a machine side, localisation hiccups, temporarily unreachable positions, handling durations
// drawn from distributions, handling failures with their consequences (retry, drop, misaligned
// put, object not detected in the gripper, a gripper decalibrated for a while), stuck machine
// steps, and robots becoming inoperable and going to human maintenance.
//
//   sim:
//     profile: robotino-2019            # or a mapping that overrides single numbers:
//     profile:
//       name: robotino-2019
//       drive: {near_machine_m: 0.9, near_machine_speed: 0.3, align: {dist: lognormal, mean: 6, sd: 2},
//               hiccup_per_m: 0.03, hiccup: {dist: uniform, min: 2, max: 8},
//               unreachable_p: 0.04, unreachable_for: {dist: uniform, min: 10, max: 40}, unreachable_detect_s: 4}
//       handling:
//         conveyor_get: {duration: {dist: lognormal, mean: 18, sd: 5, min: 8}, p: 0.15,
//                        consequences: {retry: 0.5, drop: 0.2, misalign: 0.1, undetected: 0.2},
//                        # (unseen: slide puts only)
//                        decalibrate_p: 0.1}
//         ...                           # conveyor_put, shelf_get, slide_put, discard
//       gripper: {decalibrated_for: {dist: uniform, min: 60, max: 180}, decalibrated_factor: 2.0}
//       machines: {stuck_assembly_p: 0.03, stuck_conveyor_p: 0.005, stuck_dispense_p: 0.2,
//                  retrieve_tilt_p: 0.3}
//       robots: {inoperable_per_h: 0.8, maintenance_react: {...}, maintenance: {...}, max_maintenance: 2}
//
// Every number of robotino-2019 says where it comes from in profile.cpp (robotino_2019()).
#include <array>
#include <cstdint>
#include <string>

#include "domain/random.h"

namespace rcll::domain {
class YamlMap;
}

namespace rcll::sim {

/// A distribution of durations in seconds. Every kind is >= 0 by construction:
///   a number                                      fixed
///   {dist: uniform, min: a, max: b}               0 <= a <= b
///   {dist: lognormal, mean: m, sd: s, min: o}     o + LogNormal with mean m - o and sd s (o >= 0, default 0)
///   {dist: normal, mean: m, sd: s, min: o}        normal truncated (resampled) below o; o >= 0 is required
struct Dist {
  enum class Kind : int8_t { Fixed, Uniform, LogNormal, Normal };
  Kind kind = Kind::Fixed;
  double mean = 0;  // fixed value, or the mean (uniform: (min+max)/2)
  double sd = 0;
  double min = 0, max = 0;  // uniform bounds; lognormal offset; normal truncation

  static Dist fixed(double v) { return Dist{Kind::Fixed, v, 0, v, v}; }
  static Dist uniform(double a, double b) { return Dist{Kind::Uniform, (a + b) / 2, 0, a, b}; }
  static Dist lognormal(double mean, double sd, double offset = 0) { return Dist{Kind::LogNormal, mean, sd, offset, 0}; }
  /// One draw (>= 0).
  double sample(domain::Rng& rng) const;
};

/// Reads a distribution at `key` of `m` (a number or a mapping as above; a mapping without `dist`
/// is `def` with the parameters it names changed, e.g. {mean: 20}); throws
/// domain::InputError "file:line:col: key 'sim.profile....': ..." for bad or negative-time ones.
Dist read_dist(domain::YamlMap& m, const std::string& key, const Dist& def);

/// Handling action classes of the profile (same order as ActionClass without Move).
enum class Handling : int8_t { ConveyorGet, ConveyorPut, ShelfGet, SlidePut, Discard };
constexpr int kHandlings = 5;
const char* to_string(Handling h);  // "conveyor_get", ...

/// What a failed handling action does (drawn with the consequence weights).
enum class Consequence : int8_t {
  Retry,       // the action fails, nothing changed: a retry may work
  Drop,        // the workpiece falls to the floor and is lost
  Misalign,    // conveyor puts: the piece sits askew on the input, the machine cannot take it (it
               // never reaches the input sensor, the prepared machine times out and breaks);
               // slide puts: the put missed the slide, the skill succeeds, the base lies on the
               // floor beside the RS and the slide's counter never saw it
  Undetected,  // gets: the piece is in the gripper but the skill fails "object not detected"
  Unseen,      // slide puts: the base left the gripper and slid down (the RS counts it), but the
               // skill fails: it did not see the base go; the agent does not count it either
};
constexpr int kConsequences = 5;
const char* to_string(Consequence c);  // "retry", "drop", "misalign", "undetected", "unseen"

struct HandlingModel {
  Dist duration;             // at the machine, after alignment, s
  double p = 0;              // failure probability per action (healthy gripper), 0..1
  std::array<double, kConsequences> w{1, 0, 0, 0, 0};  // weights retry, drop, misalign, undetected, unseen
  double decalibrate_p = 0;  // chance that a failure leaves the gripper decalibrated, 0..1
};

struct Profile {
  std::string name = "ideal";
  bool active() const { return name != "ideal"; }

  // driving (robot.max_speed / max_accel take the profile's cruise values as defaults)
  double cruise_speed = 1.0, max_accel = 1.0;  // m/s, m/s^2 (defaults of sim.robot)
  double near_machine_m = 0;        // closer than this to a machine box the speed is capped, m
  double near_machine_speed = 1.0;  // m/s
  Dist align;                       // fine alignment at a machine side before handling, s
  double hiccup_per_m = 0;          // localisation hiccups per metre driven
  Dist hiccup;                      // standstill while the robot relocalises, s
  double unreachable_p = 0;         // per move: the target turns out to be unreachable
  Dist unreachable_for;             // how long that position then stays unreachable for the robot, s
  double unreachable_detect_s = 0;  // moves to an unreachable position fail after this, s

  std::array<HandlingModel, kHandlings> handling{};
  Dist decalibrated_for;            // how long a decalibrated gripper stays so, s
  double decalibrated_factor = 1;   // while decalibrated an action fails as if it had this many
                                    // chances to fail (>= 1): decalibrated_p(p, factor)
  double askew_grasp_p = 0;         // per successful conveyor get: the piece sits askew in the gripper
  double askew_put_p = 0;           // a conveyor put of an askew piece fails (it stays askew), 0..1
  double askew_drop_p = 0;          // share of those failures in which the piece falls off, 0..1

  double stuck_assembly_p = 0;      // per ring / cap operation: the step gets stuck
  double stuck_conveyor_p = 0;      // per conveyor move (not a base dispense)
  double stuck_dispense_p = 0;      // per base dispense: the base jams between magazine and conveyor
  double retrieve_tilt_p = 0;       // per cap retrieval: the carrier comes out tilted, its get knocks it off

  double inoperable_per_h = 0;      // hazard of a robot becoming inoperable, per hour of running skills
  Dist maintenance_react;           // inoperable -> taken out for maintenance, s
  Dist maintenance;                 // out of the field for maintenance, s (rules: at most 120)
  int max_maintenance = 2;          // the team stops reinserting a robot after this many (a 3rd disqualifies)

  const HandlingModel& of(Handling h) const { return handling[static_cast<std::size_t>(h)]; }
};

/// The failure probability of an action of healthy failure probability `p` with a gripper
/// decalibrated by `factor`: 1 - (1 - p)^factor, as if the action had `factor` independent
/// chances to fail (a decalibrated axis misses more often; a factor times p would saturate at
/// 1 for the hard shelf and slide actions, which real robots did not: 22 % of retries worked).
double decalibrated_p(double p, double factor);

/// The named profiles: "ideal", "robotino-2019".
Profile profile_by_name(const std::string& name, bool* known = nullptr);
/// The 2019 Robotino platform with the numbers' sources (profile.cpp).
Profile robotino_2019();
/// Reads `sim.profile` (a name or a mapping with `name` and overrides); strict.
Profile read_profile(domain::YamlMap& sim);

}  // namespace rcll::sim
