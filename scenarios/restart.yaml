# Reinsertion (paper section 5.2): the default game, but the agent of robot 2 is killed at
# 300 s and restarted 60 s later, and the team's messages suffer seeded loss, delay and a 60 s
# partition. The others take over once its locks expire (30 s); the restarted agent rebuilds
# its world model from its peers and rejoins.
name: restart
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
restarts:
  - {node: agent-cyan-2, kill_at_s: 300, restart_after_s: 60}
network:
  loss: 0.05
  delay_ticks: 3
  delay_rate: 0.1
  partitions: [{from_s: 100, to_s: 160, a: [agent-cyan-1], b: [agent-cyan-2, agent-cyan-3]}]
