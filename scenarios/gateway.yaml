# The default game with the bench as the refbox for outside software: rcll-gateway speaks the
# 2019 refbox protocol on the host's loopback (TCP 4444, public peer 4444/4445, cyan peer
# 4441/4446, magenta 4442/4447), the referee is outside (the game waits in PRE_GAME until a
# controller sets the teams, the phase and the state), and cyan is Carologistics with the 2019
# example key. See gateway/README.md for a walk-through.
name: gateway
seed: 1
bus: {tick_ms: 200, dead_timeout_s: 10}
game: {setup_s: 0, exploration_s: 0, production_s: 1020, overtime_s: 300}
teams:
  cyan: {name: Carologistics, robots: 3}
  magenta: {name: "", robots: 0}
field:
  layout: field-layouts/default.yaml
gateway:
  bind: host-loopback
  referee: external
  realtime: true
  crypto_keys: {Carologistics: randomkey}
