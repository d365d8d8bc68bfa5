# The default game with the paper's special role: robot 1 formulates only production-critical
# goals (starting or continuing an order, preparing an empty CS), so it is free when one
# appears; robots 2 and 3 take everything else. Compare with scenarios/default.yaml:
#   scripts/bench-score 20 scenarios/special-role.yaml
name: special-role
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
agent:
  special_role_robot: 1
