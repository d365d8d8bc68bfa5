# The default game: one cyan team of three robots, the 2019 production phase (1020 s),
# setup and exploration skipped, no injected failures.
name: default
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
