# The default game under the handling failure rates the paper reports from RoboCup 2019
# (moves well below 10 %, conveyor handling and discard about 15 %, shelf and slide above 35 %).
name: paper-failures
seed: 1
bus:
  tick_ms: 200
game:
  setup_s: 0
  exploration_s: 0
  production_s: 1020
teams:
  cyan: {name: Carologistics, robots: 3}
field:
  layout: field-layouts/default.yaml
sim:
  failures:
    move: {p: 0.05, effect: retry}
    conveyor_get: {p: 0.15, effect: retry}
    conveyor_put: {p: 0.15, effect: retry}
    shelf_get: {p: 0.35, effect: retry}
    slide_put: {p: 0.35, effect: retry}
    discard: {p: 0.15, effect: retry}
