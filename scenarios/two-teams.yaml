# Both teams play the default field: cyan (Carologistics) and magenta (GRIPS), three robots
# each, the 2019 production phase (1020 s), no injected failures. Each team runs its own three
# agents; they share the field (and its traffic), not their world models.
name: two-teams
seed: 1
bus:
  tick_ms: 200
game:
  setup_s: 0
  exploration_s: 0
  production_s: 1020
teams:
  cyan: {name: Carologistics, robots: 3}
  magenta: {name: GRIPS, robots: 3}
field:
  layout: field-layouts/default.yaml
