# The CI regression suite: run by scripts/test (the README's test command) against the
# committed baseline ci-baseline.json, in well under 3 minutes on 2 cores (18 full games).
#   build/bin/rcll-bench regress scenarios/suites/ci.yaml --baseline scenarios/suites/ci-baseline.json
# Regenerate the baseline deliberately (and say why in the commit) with --update-baseline.
# Tolerances: a game is deterministic, so an unchanged build reproduces the baseline exactly;
# the tolerances let a deliberate change in behaviour move a mean of 6 games a little without
# failing CI (the seed-to-seed standard deviation of the score is 20-80 points in these three
# scenarios, measured with this suite), while a real loss of production fails it.
name: ci
seeds: 1-6
scenarios:
  - file: ../default.yaml
  - file: ../paper-failures.yaml
  - file: ../restart.yaml
metrics:
  score_cyan: {tolerance: 10}
  deliveries_cyan: {tolerance: 0.5}
  goal_failures: {tolerance: 2, tolerance_pct: 25}   # the larger of the two
