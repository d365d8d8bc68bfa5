# The whole 2019 game: setup 300 s, exploration 180 s (the robots find and report their
# machines: up to 14 points), production 1020 s; one cyan team of three, no injected failures.
name: full-game
seed: 1
bus:
  tick_ms: 200
game:
  setup_s: 300
  exploration_s: 180
  production_s: 1020
teams:
  cyan: {name: Carologistics, robots: 3}
field:
  layout: field-layouts/default.yaml
