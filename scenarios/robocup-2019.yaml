# A RoboCup 2019 game as it looked on the real robots: setup 300 s, exploration 180 s,
# production 1020 s, both teams on the field running our agents, on a real 2019 game setup
# (field, orders and ring colours of refbox report benchmark_007), with the robotino-2019
# platform model (sim/profile.h: slower driving, alignment, localisation hiccups, unreachable
# positions, handling durations and failures with their consequences, bases grasped askew,
# stuck machine steps, inoperable robots and human maintenance) and the CX agent's own coordination latency
# (agent.action_latency_s; the paper: ~23 % of goal time was not spent in actions).
# Calibrated at the action level, validated against the paper's Figure 6: README "How real is it?".
name: robocup-2019
seed: 1
bus:
  tick_ms: 200
game:
  setup_s: 300
  exploration_s: 180
  production_s: 1020
teams:
  cyan: {name: Carologistics, robots: 3}
  magenta: {name: GRIPS, robots: 3}
field:
  layout: field-layouts/refbox-2019/benchmark_007.json
sim:
  profile: robotino-2019
  # the field crew refills an empty CS shelf (paper section 4: humans refill the cap station
  # shelves); no time is given: 20 s assumed for a referee to notice and walk over. Our agent
  # keeps REFILL-SHELF off (agent.refill_shelves, as in the ideal games), so it takes a refilled
  # slot only if it never found it empty; its gets still find slots empty whose carrier an
  # earlier failed get knocked down (~35 per 20 games)
  shelf_refill_s: 20
  # a go-wait to a waiting point another robot already stands on ends beside it (the per-side
  # waiting points of neighbouring machines can be one zone, and plans do not reserve them:
  # cx-agent-2019.md "Waiting positions"); the paper's GO-WAITs took 9.7 s finished, 0.6 s
  # failed, none the 90 s move timeout (without it: 7 go-wait timeouts in 240 games)
  nav: {wait_beside_taken_point: true}
agent:
  action_latency_s: 0.6
