#!/usr/bin/env bash
# Tests `scripts/fault-scenarios`: the same index gives the same file, every file of a run of 80
# indices is a valid scenario (`rcll-bench check`), the mix reaches every fault kind it promises
# (restarts, message loss, partitions of each side, the robotino-2019 profile, injected
# failures), and one game with a partition and a restart plays clean (audit included).
#   fault_scenarios_test.sh SOURCE_DIR BIN_DIR
set -euo pipefail
src="$1"; bin="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$src"
scripts/fault-scenarios 80 7201 "$tmp/a" > /dev/null
scripts/fault-scenarios 80 7201 "$tmp/b" > /dev/null
diff -r "$tmp/a" "$tmp/b" > /dev/null || fail "the same indices gave other files"
for f in "$tmp"/a/*.yaml; do
  "$bin/rcll-bench" check "$f" > "$tmp/check.txt" 2>&1 || { cat "$tmp/check.txt" >&2; fail "$f is not a valid scenario"; }
done
all=$(cat "$tmp"/a/*.yaml)
for what in "restarts:" "loss:" "partitions:" "b: \[refbox\]" "b: \[sim\]" "profile: {name: robotino-2019" \
            "failures:" "a: \[agent-cyan-1, agent-cyan-2, agent-cyan-3\], b: \[refbox\]"; do
  grep -q -- "$what" <<< "$all" || fail "no scenario has '$what'"
done
grep -qE "a: \[agent-cyan-[0-9]\], b: \[agent-cyan-[0-9](, agent-cyan-[0-9])*\]" <<< "$all" || fail "no agent cut off from its team"
# a game with a partition and a restart, played to its end with a clean audit
g=$(grep -l "partitions:" "$tmp"/a/*.yaml | xargs grep -l "restarts:" | head -1)
[ -n "$g" ] || fail "no scenario with both a partition and a restart"
"$bin/rcll-bench" run "$g" --inproc --quiet --no-frames --out "$tmp/game" > "$tmp/run.txt" 2>&1 \
  || { cat "$tmp/run.txt" >&2; fail "the game of $g did not play clean"; }
python3 -c 'import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))["audit"]["ok"] else 1)' "$tmp/game/report.json" \
  || fail "audit of $g not ok"
echo "ok: 80 fault scenarios valid and reproducible; $(basename "$g") played clean"
