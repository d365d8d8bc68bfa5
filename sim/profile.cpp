#include "sim/profile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <iterator>

#include "domain/enum_names.h"
#include "domain/yaml_reader.h"

namespace rcll::sim {

using domain::YamlMap;

double Dist::sample(domain::Rng& rng) const {
  auto normal = [&] {  // Box-Muller on our own generator: the same bits everywhere
    double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  };
  switch (kind) {
    case Kind::Fixed: return mean;
    case Kind::Uniform: return min + (max - min) * rng.uniform();
    case Kind::LogNormal: {
      const double m = mean - min;
      if (m <= 0 || sd <= 0) return mean;
      const double s2 = std::log(1.0 + (sd * sd) / (m * m));
      return min + std::exp(std::log(m) - s2 / 2 + std::sqrt(s2) * normal());
    }
    case Kind::Normal:
      for (int k = 0; k < 64; ++k) {
        double v = mean + sd * normal();
        if (v >= min) return v;
      }
      return std::max(min, mean);
  }
  return mean;
}

Dist read_dist(YamlMap& m, const std::string& key, const Dist& def) {
  if (!m.has(key)) {
    m.touch(key);
    return def;
  }
  if (m.node()[key].IsScalar()) {
    double v = m.get<double>(key);
    if (!(v >= 0) || !std::isfinite(v)) m.fail(key, "expected a duration >= 0 s, got " + std::to_string(v));
    return Dist::fixed(v);
  }
  YamlMap d = m.map(key);
  // without `dist`: the profile's own distribution, the parameters given here changed (a
  // recalibration's `duration: {mean: 20}` keeps the shape, sd and min it had)
  const bool inherit = !d.has("dist");
  static const char* const kKindNames[] = {"fixed", "uniform", "lognormal", "normal"};
  const std::string kind = inherit ? kKindNames[static_cast<int>(def.kind)] : d.get<std::string>("dist");
  auto num = [&](const char* k, double profile_value) { return inherit && !d.has(k) ? profile_value : d.get<double>(k); };
  // a key of another distribution (lo/hi for min/max, sd of a uniform) is named before a missing one
  const std::vector<std::string> allowed = kind == "fixed"     ? std::vector<std::string>{"dist", "value"}
                                           : kind == "uniform" ? std::vector<std::string>{"dist", "max", "min"}
                                                               : std::vector<std::string>{"dist", "mean", "min", "sd"};
  std::string known;
  for (const auto& k : allowed) known += (known.empty() ? "" : ", ") + k;
  if (kind == "fixed" || kind == "uniform" || kind == "lognormal" || kind == "normal")
    for (const auto& k : d.keys())
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
        d.fail(k, "unknown key for a " + kind + " distribution (known here: " + known + ")");
  Dist r;
  if (kind == "fixed") {
    r = Dist::fixed(num("value", def.mean));
    if (!(r.mean >= 0)) d.fail("value", "expected a duration >= 0 s");
  } else if (kind == "uniform") {
    double a = num("min", def.min), b = num("max", def.max);
    if (!(a >= 0)) d.fail("min", "expected a duration >= 0 s (a uniform distribution must not produce negative times)");
    if (!(b >= a)) d.fail("max", "expected max >= min");
    r = Dist::uniform(a, b);
  } else if (kind == "lognormal") {
    double mean = num("mean", def.mean), sd = num("sd", def.sd), off = inherit ? num("min", def.min) : d.get<double>("min", 0.0);
    if (!(off >= 0)) d.fail("min", "expected an offset >= 0 s (a lognormal shifted below 0 produces negative times)");
    if (!(mean > off)) {
      char b[64];
      std::snprintf(b, sizeof b, "expected a mean above min (%g s)", off);
      d.fail("mean", b);
    }
    if (!(sd >= 0)) d.fail("sd", "expected a standard deviation >= 0");
    r = Dist::lognormal(mean, sd, off);
  } else if (kind == "normal") {
    double mean = num("mean", def.mean), sd = num("sd", def.sd);
    if (!(sd >= 0)) d.fail("sd", "expected a standard deviation >= 0");
    if (!inherit && !d.has("min"))
      d.fail("min", "a normal distribution can produce negative times: give a truncation min >= 0 (or use lognormal)");
    double lo = num("min", def.min);
    if (!(lo >= 0)) d.fail("min", "a normal distribution truncated below 0 can produce negative times: expected min >= 0");
    if (!(mean >= lo)) d.fail("mean", "expected a mean >= min");
    r = Dist{Dist::Kind::Normal, mean, sd, lo, 0};
  } else {
    d.fail("dist", "expected fixed, uniform, lognormal or normal, got '" + kind + "'");
  }
  d.finish();
  return r;
}

double decalibrated_p(double p, double factor) {
  return 1.0 - std::pow(1.0 - std::clamp(p, 0.0, 1.0), std::max(1.0, factor));
}

namespace {
// Names by value, in the enums' order (the scenario keys and the log's words).
constexpr const char* kHandlingNames[] = {"conveyor_get", "conveyor_put", "shelf_get", "slide_put", "discard"};
constexpr const char* kConsequenceNames[] = {"retry", "drop", "misalign", "undetected", "unseen"};
static_assert(std::size(kHandlingNames) == kHandlings);
static_assert(std::size(kConsequenceNames) == kConsequences);
static_assert(static_cast<int>(Consequence::Unseen) + 1 == kConsequences);
}  // namespace

const char* to_string(Handling h) { return domain::name_at(kHandlingNames, h); }
const char* to_string(Consequence c) { return domain::name_at(kConsequenceNames, c); }

// The 2019 Robotino 3 platform of the Carologistics team and the 2019 MPS. Sources:
//  [P7]  paper section 7 "Action Level": moves well below 10 % failures, mainly temporarily
//        unreachable positions; conveyor and discard ~15 %; CS shelf and RS slide > 35 %;
//        causes: alignment, decalibrated gripper axes, object not detected in the gripper.
//  [P6]  paper Figure 6 (goal times), [P7r] 22 % of retried plans succeeded, [P7s] 83 % of the
//        422 stuck actions were machine assembly steps, [P7m] Figure 7: in one game one robot
//        was reinserted after a major failure and two more became inoperable.
//  [R]   rules digest: maintenance at most 120 s (+15 s grace), the 3rd maintenance disqualifies.
//  [F]   fitted: chosen so that the ACTION-level times and rates match [P7] and the goal times
//        land near [P6] on the twenty 2019 setups (scripts/fidelity-check); see README "How real is it?".
namespace {
void handling_2019(Profile& p) {
  auto H = [&](Handling h, Dist d, double fail, std::array<double, kConsequences> w, double decal) {
    p.handling[static_cast<std::size_t>(h)] = HandlingModel{d, fail, w, decal};
  };
  // shelf p 0.40 [P7: above 35 %; F: FILL-CAP fails 0.51 in [P6] = shelf get, then a conveyor
  // put]: measured shelf rate 0.47-0.50 (decalibration, undetected carriers and ~0.10 gets at
  // slots whose carrier an earlier failed get knocked down included: the agent tries such a slot
  // again until it finds it empty), FILL-CAP 0.53-0.57; p 0.33 gave a shelf
  // rate of 0.42-0.44 and FILL-CAP 0.48-0.51 with the old p x 2.5 decalibration.
  // slide p 0.34 [P6 / P7]: a FILL-RS is one slide put (no retry, cx-agent-2019.md), so its
  // failure rate (0.33 in [P6]) bounds the slide's from above, while [P7] puts its task type
  // "CS shelf and RS slide operations" (one rate for both) above 35 %: shelf and slide pooled fail
  // 0.41-0.44 on the four seed sets (scripts/fidelity-check), the slide alone at 0.34 stays
  // under the FILL-RS bound. Measured slide rate 0.30 on seeds
  // 1-20, 0.42 on seeds 101-120 (the same per-seed draws in every round), FILL-RS 0.36 / 0.45;
  // 0.38 (with the old p x 2.5 decalibration) gave FILL-RS 0.42 / 0.50.
  // durations [F: DISCARD goals 8.3 s finished [P6]; FILL-CAP 66 s = move + shelf get + put;
  // DELIVER 79 s = two moves + get + put]; rates [P7]; weights [P7, P7r]: a failed grab often
  // knocks the piece over, a failed put leaves it askew
  H(Handling::ConveyorGet, Dist::lognormal(12.0, 3.5, 6.0), 0.17, {0.35, 0.45, 0.0, 0.20}, 0.30);
  // conveyor put p 0.06 (was 0.15): with the askew bases below, whose puts fail as well, the
  // conveyor actions fail 0.18-0.19 in all (0.16-0.18 with 0.15 and no askew grasps) [P7 ~15 %]
  H(Handling::ConveyorPut, Dist::lognormal(10.0, 3.0, 5.0), 0.06, {0.55, 0.15, 0.30, 0.0}, 0.30);
  H(Handling::ShelfGet, Dist::lognormal(13.0, 3.5, 7.0), 0.40, {0.65, 0.20, 0.0, 0.15}, 0.03);
  // slide consequences: a failed put that released the base (0.40 of the failures) either lost
  // it beside the slide (drop) or the base went down the slide while the skill failed (unseen:
  // the slide's counter, and so the refbox, counts it; the CX cleans the piece up without counting
  // it, cx-agent-2019.md "Re-evaluating", so the agent's count falls behind the refbox's and a
  // later FILL-RS can put the 4th unused base that breaks the RS, rules digest §3). The split
  // 0.20 / 0.20 is assumed (no data on where a released base went). Tested as an RS-side cause
  // of the paper's extra, quick MOUNT-FIRST-RING failures: 15-23 unseen puts and 1-5 RS broken by
  // a 4th base per 20 games, MOUNT-FIRST-RING / PRODUCE-C0 rates unchanged within 0.01 on seeds
  // 1-20, generated 101-120, 201-220, 301-320 (a MOUNT-FIRST-RING is in flight at its RS only
  // 16 % of the RS's time, so an RS break rarely meets one): a true process, not the explanation.
  H(Handling::SlidePut, Dist::lognormal(11.0, 3.0, 5.0), 0.34, {0.60, 0.20, 0.0, 0.0, 0.20}, 0.08);
  H(Handling::Discard, Dist::lognormal(6.5, 1.5, 3.0), 0.13, {1.0, 0.0, 0.0, 0.0}, 0.0);
}

void askew_grasps(Profile& p) {
  // A base the BS pushed onto its conveyor is grasped off-centre now and then; the piece then sits
  // askew in the gripper and its conveyor puts fail again and again (the put needs it centred)
  // until one works, it falls off, or it is discarded [P7 "alignment issues"; F: the paper's
  // failed MOUNT-FIRST-RING took 24 s [P6], the length of a goal that skips the get because the
  // robot still holds its base: go-wait, lock, move, wp-put]. Measured (with conveyor put p 0.06;
  // MOUNT-FIRST-RING / PRODUCE-C0 rates, classes on target, score on seeds 1-20 / generated
  // 101-120 / 201-220): 0.12 / 0.85 / 0.10: 0.63 / 0.57, 0.58 / 0.48, 0.61 / 0.62; 8 / 8 / 8 of 9;
  // 98 / 98 / 107 (without: 0.59 / 0.53, 0.49 / 0.48, 0.57 / 0.56; 9 / 5 / 5 of 9; 97 / 96 / 95).
  // The held base stays bound to its order, so its repeated failures land in MOUNT-FIRST-RING
  // and PRODUCE-C0 alike (a failed held MOUNT-FIRST-RING took 25-28 s, as in [P6]).
  p.askew_grasp_p = 0.12;  // [F] per base grasped at a BS
  p.askew_put_p = 0.85;    // [F] per conveyor put of an askew piece
  p.askew_drop_p = 0.10;   // [F] share of those failures in which the piece falls off
}
}  // namespace

Profile robotino_2019() {
  Profile p;
  p.name = "robotino-2019";
  // Robotino 3 with the 2019 navigation: cruise well under its 1 m/s hardware limit [F: GO-WAIT
  // goals of [P6] finish in 9.7 s mean; at 0.65 m/s the bench's took 12.5-12.9 s], gentle
  // acceleration [F].
  p.cruise_speed = 0.75;
  p.max_accel = 0.5;
  // the collision avoidance slows down close to machines [F]
  p.near_machine_m = 0.8;
  p.near_machine_speed = 0.4;  // 0.3 put most C0 productions above 4 min [F: paper 2.5-4 min]
  // laser-line + conveyor-vision fine alignment before every handling action [F, P7 "alignment"]
  p.align = Dist::lognormal(4.5, 2.0, 2.0);
  // AMCL relocalisation stops [F]: one per ~40 m driven, a few seconds each
  p.hiccup_per_m = 0.025;
  p.hiccup = Dist::uniform(2.0, 8.0);
  // [P7] moves fail "well below 10 %", mainly at temporarily unreachable positions
  p.unreachable_p = 0.03;
  p.unreachable_for = Dist::uniform(3.0, 12.0);
  p.unreachable_detect_s = 5.0;

  handling_2019(p);
  // [P7 "decalibrated gripper axes"]: until the next calibration run [F]; while decalibrated an
  // action fails with 1 - (1 - p)^2.5 (decalibrated_p: conveyor get 0.17 -> 0.37, slide 0.34 ->
  // 0.65). It was p x 2.5, which made shelf gets fail 0.83 and slide puts 0.95 and drove
  // FILL-RS to 0.50 on the generated setups [P7r: 22 % of retried plans still succeeded].
  p.decalibrated_for = Dist::uniform(30.0, 150.0);
  p.decalibrated_factor = 2.5;
  askew_grasps(p);
  // [P7s]: stuck assembly steps outnumber stuck conveyor moves about 5:1 (83 %) [F level: 0.04
  // cost products mid-way and, with the jammed dispense, put the score below 123 - 30]
  p.stuck_assembly_p = 0.02;
  p.stuck_conveyor_p = 0.004;
  // [P7s] 350 of the 422 stuck actions were machine steps: ~0.31 per production goal of [P6]
  // (1132 goals without WAIT, GO-WAIT, WAIT-FOR-MPS); the bench had ~0.05. The base dispense
  // (the CX's exogenous bs-dispense, a machine step) jams [F level: MOUNT-FIRST-RING and
  // PRODUCE-C0, the goals that dispense, fail as in [P6]: 0.2 gave 0.49 / 0.48, 0.22 0.51 / 0.48,
  // 0.25 0.59 / 0.53, 0.3 0.62 / 0.54; with the 0.3 m/s slow-down 0.25 put the score below 123 - 30].
  // Measured again (tilt 0.30; the 0.30 row with tilt 0.25) with the shelf refill and the decalibration above (MOUNT-FIRST-RING /
  // PRODUCE-C0 / score on seeds 1-20 and generated 101-120): 0.25 0.59 / 0.53 / 97 and 0.49 /
  // 0.48 / 96; 0.28 0.62 / 0.54 / 93 and 0.57 / 0.51 / 88; 0.30 0.65 / 0.53 / 89 and 0.56 / 0.55 / 89.
  // A jam costs a robot ~45 s (the agent's wait) plus the BS reset, far more than the 24 s a
  // real failed MOUNT-FIRST-RING took [P6], so the level that fits its rate costs the score.
  // Issue 9 (with the unseen slide put; MOUNT-FIRST-RING / PRODUCE-C0 / score on seeds 1-20,
  // generated 101-120, 201-220, 301-320): 0.10 gave 0.48 / 0.46 / 115, 0.48 / 0.50 / 103,
  // 0.49 / 0.48 / 119, 0.46 / 0.49 / 115 (0.25: 0.63 / 0.57 / 98, 0.58 / 0.48 / 99, 0.59 / 0.62 /
  // 107, 0.56 / 0.60 / 94). The paper's 66 RESET-MPS goals (the bench: 187-215 per 20 games, 149
  // at 0.10; each failed bs-dispense asks for one) speak for a lower jam, the MOUNT-FIRST-RING
  // rate against it: the jam trades one class for the other and does not make the gap. With the
  // agent's forget fix (9dcb8b0), on the four sets: 0.21 gave 9 / 8 / 7 / 8 of 9 classes on target,
  // 0.23 8 / 7 / 6 / 9, 0.25 8 / 8 / 7 / 7 (pooled MOUNT-FIRST-RING -0.13 / -0.11 / -0.09,
  // PRODUCE-C0 +0.09 / +0.12 / +0.14): within the spread between sets, so 0.25 is kept. [P6]'s
  // times split MOUNT-FIRST-RING's failures into the CX agent's quick ones (~59 %: 23.7 s per
  // failed goal against PRODUCE-C0's 57.3 s, quick failures as GO-WAIT's 0.6 s) and the rest, which
  // fail 0.38-0.47 of the goals left, as PRODUCE-C0: fitted to that, 0.10 gave PRODUCE-C0 on target
  // on six sets but MOUNT-FIRST-RING -0.15..-0.28 and MOUNT-CAP 0.19-0.39, 43 classes on target of
  // 54 against 46 at 0.25 (docs/calibration.md "What is left"). On eight sets of 20 (seeds 1, 21, 101, ...,
  // 601; before the exploration fixes of 2931e80): 0.10 gave 58 of 72 set-classes on target,
  // 0.25 60; the goals that fetch their base fail 0.46 at 0.10 and 0.61 at 0.25 (report --causes).
  // At the action level [P7s] (`report --against`'s execution monitoring, real setups 1-40): at
  // 0.25 the agents abort 0.10-0.11 stuck actions per production goal, 77-78 % of them machine
  // steps; at 0.10 0.06 and 64 % (paper 0.37 and 83 %): the stuck count speaks for the higher
  // level too, and neither reaches the paper's.
  p.stuck_dispense_p = 0.25;  // the score stays in 123 +- 30
  // [P7 "alignment issues"] a cap retrieval can leave the carrier tilted at the output, and the
  // grasp knocks it off [F: CLEAR-MPS, which clears those carriers, fails 0.47 in [P6], quickly
  // (26 s failed vs 40 s finished: the first grasp fails for good); 0.30 gave 0.46, 0.25 0.40;
  // with the shelf refill 0.25 gave 0.43 / 0.35 on seeds 1-20 / 101-120, 0.30 0.45 / 0.42;
  // after the forget fix (seeds 1-20 / 101-120 / 201-220) 0.30 gives 0.44 / 0.39 / 0.35, 0.36
  // gave 0.46 / 0.40 / 0.39 with 9 / 5 / 7 of 9 classes on target against 8 / 8 / 7: kept]
  p.retrieve_tilt_p = 0.30;
  // [P7m] about one inoperable robot per team-game [F]; the team reacts within a minute and
  // maintenance takes at most the rules' 120 s [R]
  p.inoperable_per_h = 1.5;
  p.maintenance_react = Dist::uniform(15.0, 60.0);
  p.maintenance = Dist::uniform(60.0, 120.0);
  p.max_maintenance = 2;  // [R] the third maintenance disqualifies: the team keeps it out instead
  return p;
}

Profile profile_by_name(const std::string& name, bool* known) {
  if (known) *known = true;
  if (name == "robotino-2019") return robotino_2019();
  if (known) *known = name == "ideal";
  return Profile{};
}

namespace {
double prob(YamlMap& m, const std::string& key, double def) {
  double v = m.get<double>(key, def);
  if (!(v >= 0 && v <= 1)) m.fail(key, "expected a probability 0..1");
  return v;
}
/// Reads each listed probability of a section into its Profile field (in the order listed).
struct ProbKey {
  const char* key;
  double Profile::*field;
};
void read_probs(YamlMap& m, Profile& p, std::initializer_list<ProbKey> keys) {
  for (const ProbKey& k : keys) p.*k.field = prob(m, k.key, p.*k.field);
}
double nonneg(YamlMap& m, const std::string& key, double def) {
  double v = m.get<double>(key, def);
  if (!(v >= 0) || !std::isfinite(v)) m.fail(key, "expected a number >= 0");
  return v;
}
double pos(YamlMap& m, const std::string& key, double def) {
  double v = m.get<double>(key, def);
  if (!(v > 0) || !std::isfinite(v)) m.fail(key, "expected a positive number");
  return v;
}

void read_drive(YamlMap& m, Profile& p) {
  YamlMap d = m.map_or_empty("drive");
  p.cruise_speed = pos(d, "cruise_speed", p.cruise_speed);
  p.max_accel = pos(d, "max_accel", p.max_accel);
  p.near_machine_m = nonneg(d, "near_machine_m", p.near_machine_m);
  p.near_machine_speed = pos(d, "near_machine_speed", p.near_machine_speed);
  p.align = read_dist(d, "align", p.align);
  p.hiccup_per_m = nonneg(d, "hiccup_per_m", p.hiccup_per_m);
  p.hiccup = read_dist(d, "hiccup", p.hiccup);
  p.unreachable_p = prob(d, "unreachable_p", p.unreachable_p);
  p.unreachable_for = read_dist(d, "unreachable_for", p.unreachable_for);
  p.unreachable_detect_s = nonneg(d, "unreachable_detect_s", p.unreachable_detect_s);
  d.finish();
}

void read_handling(YamlMap& m, Profile& p) {
  YamlMap h = m.map_or_empty("handling");
  for (int i = 0; i < kHandlings; ++i) {
    const char* key = to_string(static_cast<Handling>(i));
    if (!h.has(key)) {
      h.touch(key);
      continue;
    }
    YamlMap e = h.map(key);
    HandlingModel& hm = p.handling[static_cast<std::size_t>(i)];
    hm.duration = read_dist(e, "duration", hm.duration);
    hm.p = prob(e, "p", hm.p);
    hm.decalibrate_p = prob(e, "decalibrate_p", hm.decalibrate_p);
    if (e.has("consequences")) {
      YamlMap c = e.map("consequences");
      double sum = 0;
      for (int k = 0; k < kConsequences; ++k) {
        const char* ck = to_string(static_cast<Consequence>(k));
        hm.w[static_cast<std::size_t>(k)] = c.get<double>(ck, 0.0);
        if (!(hm.w[static_cast<std::size_t>(k)] >= 0 && hm.w[static_cast<std::size_t>(k)] <= 1))
          c.fail(ck, "expected a share 0..1");
        sum += hm.w[static_cast<std::size_t>(k)];
      }
      if (std::fabs(sum - 1.0) > 1e-6)
        c.fail("retry", "expected shares retry + drop + misalign + undetected + unseen = 1, got " + std::to_string(sum));
      if (i == static_cast<int>(Handling::Discard) && (hm.w[2] > 0 || hm.w[3] > 0))
        c.fail("misalign", "a discard can only be retried or dropped");
      const bool get = i == static_cast<int>(Handling::ConveyorGet) || i == static_cast<int>(Handling::ShelfGet);
      if (get && hm.w[2] > 0) c.fail("misalign", "misalign applies to puts; a get can retry, drop or be undetected");
      if (!get && hm.w[3] > 0) c.fail("undetected", "undetected applies to gets (the gripper's object sensor)");
      if (i != static_cast<int>(Handling::SlidePut) && hm.w[4] > 0)
        c.fail("unseen", "unseen applies to slide puts (a base that slid down while the skill failed)");
      c.finish();
    }
    e.finish();
  }
  h.finish();
}
}  // namespace

Profile read_profile(YamlMap& sim) {
  if (!sim.has("profile")) {
    sim.touch("profile");
    return Profile{};
  }
  bool known = false;
  if (sim.node()["profile"].IsScalar()) {
    std::string n = sim.get<std::string>("profile");
    Profile p = profile_by_name(n, &known);
    if (!known) sim.fail("profile", "expected ideal or robotino-2019, got '" + n + "'");
    return p;
  }
  YamlMap m = sim.map("profile");
  std::string n = m.get<std::string>("name");
  Profile p = profile_by_name(n, &known);
  if (!known) m.fail("name", "expected ideal or robotino-2019, got '" + n + "'");
  if (!p.active()) {  // the ideal robot has nothing to tune
    m.finish();
    return p;
  }
  read_drive(m, p);
  read_handling(m, p);
  {
    YamlMap g = m.map_or_empty("gripper");
    p.decalibrated_for = read_dist(g, "decalibrated_for", p.decalibrated_for);
    p.decalibrated_factor = g.get<double>("decalibrated_factor", p.decalibrated_factor);
    if (!(p.decalibrated_factor >= 1 && p.decalibrated_factor <= 100))
      g.fail("decalibrated_factor", "expected a factor 1..100 (a decalibrated action fails with 1 - (1 - p)^factor)");
    read_probs(g, p, {{"askew_grasp_p", &Profile::askew_grasp_p}, {"askew_put_p", &Profile::askew_put_p},
                      {"askew_drop_p", &Profile::askew_drop_p}});
    g.finish();
  }
  {
    YamlMap mc = m.map_or_empty("machines");
    read_probs(mc, p,
               {{"stuck_assembly_p", &Profile::stuck_assembly_p}, {"stuck_conveyor_p", &Profile::stuck_conveyor_p},
                {"stuck_dispense_p", &Profile::stuck_dispense_p}, {"retrieve_tilt_p", &Profile::retrieve_tilt_p}});
    mc.finish();
  }
  {
    YamlMap r = m.map_or_empty("robots");
    p.inoperable_per_h = nonneg(r, "inoperable_per_h", p.inoperable_per_h);
    if (p.inoperable_per_h > 3600) r.fail("inoperable_per_h", "expected at most 3600 per hour");
    p.maintenance_react = read_dist(r, "maintenance_react", p.maintenance_react);
    p.maintenance = read_dist(r, "maintenance", p.maintenance);
    p.max_maintenance = r.get<int>("max_maintenance", p.max_maintenance);
    if (p.max_maintenance < 0 || p.max_maintenance > 2)
      r.fail("max_maintenance", "expected 0..2 (the rules disqualify a robot at its third maintenance)");
    r.finish();
  }
  m.finish();
  return p;
}

}  // namespace rcll::sim
