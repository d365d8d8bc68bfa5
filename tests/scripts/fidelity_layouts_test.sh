#!/usr/bin/env bash
# Tests `scripts/fidelity-check --layouts DIR`: seed k plays the ((k-1) mod n)-th refbox game
# report of DIR in name order (a path with a space, a quote and '#' included), every game on its
# setup, then the comparison with the paper; --sets S (S sets, each on its own in the report);
# --set in every game and --causes in the report; that a missing or empty DIR, a DIR with a bad
# refbox game report and a bad --set are refused (exit 2) before any game; and that a game that
# fails is named, the others reported, and the script exits 1; a bad --against FILE is refused
# before any game; --layouts EXPORT (a mongoexport of
# several reports) plays its games split into OUT/setups, and a bad document is refused; --held-out
# plays its six sets (real and generated), and a preset with other set choices is refused.
#   fidelity_layouts_test.sh SOURCE_DIR BIN_DIR
set -euo pipefail
src="$1"; export RCLL_BENCH_BIN="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
dir="$tmp/my setups #'1"; mkdir -p "$dir" "$tmp/empty"
cp "$src/field-layouts/refbox-2019/benchmark_012.json" "$dir/b.json"
cp "$src/field-layouts/refbox-2019/benchmark_005.json" "$dir/a.json"
cd "$src"
rc=0
scripts/fidelity-check scenarios/robocup-2019.yaml 3 --layouts "$dir" --jobs 2 --out "$tmp/out" > "$tmp/report.txt" 2> "$tmp/err.txt" || rc=$?
[ $rc -eq 0 ] || { cat "$tmp/err.txt" >&2; fail "fidelity-check exited $rc"; }
grep -q "failed" "$tmp/err.txt" && { cat "$tmp/err.txt" >&2; fail "a game failed"; }
for k in 1 2 3; do
  want=$([ $k -eq 2 ] && echo b.json || echo a.json)  # a.json, b.json, a.json: name order, wrapped
  got=$(sed -n 's/^ *layout: *//p' "$tmp/out/runs/seed$k/scenario.yaml")
  case "$got" in *"/my setups #'1/$want"*) ;; *) fail "seed $k played '$got', expected $want" ;; esac
done
grep -q "^bench: 3 run(s), 6 team-games   reference: paper" "$tmp/report.txt" || fail "no comparison printed"
grep -q "^PRODUCE-C0 " "$tmp/report.txt" || fail "no goal-class table"
# --sets: two sets of one seed each, into runs/set1 and runs/set2 (an output path with a space),
# reported pooled and then each on its own; every dispense jams (--set), the causes say so
rc=0
scripts/fidelity-check scenarios/robocup-2019.yaml 1 --sets 2 --layouts "$dir" --jobs 2 --out "$tmp/two sets" \
  --set sim.profile.machines.stuck_dispense_p=1 --causes > "$tmp/sets.txt" 2> "$tmp/sets_err.txt" || rc=$?
[ $rc -eq 0 ] || { cat "$tmp/sets_err.txt" >&2; fail "--sets: exit $rc"; }
[ -f "$tmp/two sets/runs/set1/seed1/report.json" ] && [ -f "$tmp/two sets/runs/set2/seed2/report.json" ] \
  || fail "--sets: runs not in runs/set1/seed1 and runs/set2/seed2"
grep -q "^bench: 2 run(s)" "$tmp/sets.txt" || fail "--sets: no pooled comparison"
grep -q "^S2 = $tmp/two sets/runs/set2: 1 run(s)" "$tmp/sets.txt" || fail "--sets: no per-set table"
for k in 1 2; do
  grep -q "^# resolved with --set sim.profile.machines.stuck_dispense_p=1" "$tmp/two sets/runs/set$k/seed$k/scenario.yaml" \
    || fail "--set: not in the game of seed $k"
done
grep -q "^why goals failed, 2 run(s) pooled" "$tmp/sets.txt" || fail "--causes: no causes section"
grep -q "^PRODUCE-C0: .*failed (1.00)" "$tmp/sets.txt" || fail "--set: with every dispense jammed a PRODUCE-C0 finished"
grep -A5 "^PRODUCE-C0: " "$tmp/sets.txt" | grep -q "bs-dispense MACHINE-STUCK PROCESSING" || fail "--causes: no jam cause"
set +e
scripts/fidelity-check --layouts "$tmp/nothing" --out "$tmp/o2" 2> "$tmp/e2"; rc1=$?
scripts/fidelity-check --layouts "$tmp/empty" --out "$tmp/o3" 2> "$tmp/e3"; rc2=$?
scripts/fidelity-check scenarios/robocup-2019.yaml 1 --set sim.profile.machines.stuck_dispense_p=2 --out "$tmp/o4" 2> "$tmp/e4"; rc3=$?
set -e
[ $rc3 -eq 2 ] && grep -q "key 'sim.profile.machines.stuck_dispense_p'" "$tmp/e4" || fail "bad --set: exit $rc3, $(cat "$tmp/e4")"
[ ! -e "$tmp/o4" ] || fail "a bad --set made its output folder"
# a team's reference file that cannot be read is refused before any game (it was found after them all)
printf 'goals:\n  FILL-CAP: {finished: 3, time_finished: 10}\ngame:\n  score_reldev: 43\n' > "$tmp/my ref.yaml"
rc=0; scripts/fidelity-check scenarios/robocup-2019.yaml 1 --against "$tmp/my ref.yaml" --out "$tmp/o8" 2> "$tmp/e8" || rc=$?
[ $rc -eq 2 ] && grep -q "my ref.yaml:4:.*key 'game.score_reldev'" "$tmp/e8" || fail "bad --against: exit $rc, $(cat "$tmp/e8")"
[ ! -e "$tmp/o8" ] || fail "a bad --against made its output folder"
[ $rc1 -eq 2 ] && grep -q "no such directory" "$tmp/e2" || fail "missing DIR: exit $rc1, $(cat "$tmp/e2")"
[ $rc2 -eq 2 ] && grep -q "no refbox game report" "$tmp/e3" || fail "empty DIR: exit $rc2, $(cat "$tmp/e3")"
[ ! -e "$tmp/o2" ] && [ ! -e "$tmp/o3" ] || fail "a refused run made its output folder"
# a bad report among good ones: refused before any game, naming the file and the place
bad="$tmp/bad setups"; mkdir -p "$bad"; cp "$dir/a.json" "$bad/a.json"; echo '{"machines": [' > "$bad/z.json"
rc=0; scripts/fidelity-check scenarios/robocup-2019.yaml 2 --layouts "$bad" --out "$tmp/o5" 2> "$tmp/e5" || rc=$?
[ $rc -eq 2 ] && grep -q "^fidelity-check: --layouts: .*/bad setups/z.json: JSON syntax.* line 2, column 1" "$tmp/e5" \
  || fail "bad report: exit $rc, $(cat "$tmp/e5")"
[ ! -e "$tmp/o5" ] || fail "a refused run made its output folder"
# a game that fails (a stand-in rcll-bench whose run of seed 2 fails): named, the other reported, exit 1
fake="$tmp/fake bin"; mkdir -p "$fake"
printf '#!/usr/bin/env bash\nif [ "$1" = run ] && [[ " $* " == *" --seed 2 "* ]]; then echo boom >&2; exit 1; fi\nexec %q "$@"\n' \
  "$RCLL_BENCH_BIN/rcll-bench" > "$fake/rcll-bench"
chmod +x "$fake/rcll-bench"
rc=0
RCLL_BENCH_BIN="$fake" scripts/fidelity-check scenarios/robocup-2019.yaml 2 --layouts "$dir" --jobs 2 --out "$tmp/f1" \
  > "$tmp/f1.txt" 2> "$tmp/f1_err.txt" || rc=$?
[ $rc -eq 1 ] || { cat "$tmp/f1_err.txt" >&2; fail "a failed game: exit $rc"; }
grep -q "^fidelity-check: failed: .*--seed 2 " "$tmp/f1_err.txt" || fail "the failed game is not named: $(cat "$tmp/f1_err.txt")"
grep -q "^fidelity-check: some games failed" "$tmp/f1_err.txt" || fail "no summary of the failure"
grep -q "^bench: 1 run(s)" "$tmp/f1.txt" || fail "the game that played is not reported"
# --layouts EXPORT: a mongoexport of the game_report collection (one report per line), its games
# split into OUT/setups in the export's order and played; a bad document refused before any game
exp="$tmp/export #1.json"
for f in "$dir/b.json" "$dir/a.json"; do tr -d '\n' < "$f"; echo; done > "$exp"
rc=0
scripts/fidelity-check scenarios/robocup-2019.yaml 2 --layouts "$exp" --jobs 2 --out "$tmp/ex" > "$tmp/ex.txt" 2> "$tmp/ex_err.txt" || rc=$?
[ $rc -eq 0 ] || { cat "$tmp/ex_err.txt" >&2; fail "--layouts EXPORT: exit $rc"; }
ls "$tmp/ex/setups" | grep -q "^001-benchmark_12.json$" || fail "--layouts EXPORT: no 001-benchmark_12.json in setups: $(ls "$tmp/ex/setups")"
for k in 1 2; do
  want=$([ $k -eq 1 ] && echo 001-benchmark_12.json || echo 002-benchmark_5.json)
  got=$(sed -n 's/^ *layout: *//p' "$tmp/ex/runs/seed$k/scenario.yaml")
  case "$got" in *"/ex/setups/$want"*) ;; *) fail "--layouts EXPORT: seed $k played '$got', expected $want" ;; esac
done
grep -q "^bench: 2 run(s)" "$tmp/ex.txt" || fail "--layouts EXPORT: no comparison"
{ tr -d '\n' < "$dir/a.json"; echo; echo '{"machines": 3}'; } > "$tmp/export-bad.json"
rc=0; scripts/fidelity-check scenarios/robocup-2019.yaml 2 --layouts "$tmp/export-bad.json" --out "$tmp/o6" 2> "$tmp/e6" || rc=$?
[ $rc -eq 2 ] && grep -q "^fidelity-check: --layouts: .*export-bad.json:2: key 'machines': expected an array" "$tmp/e6" \
  || fail "bad export: exit $rc, $(cat "$tmp/e6")"
[ ! -e "$tmp/o6" ] || fail "a refused export made its output folder"
# --held-out (and --calibration, the same code with twelve sets): its sets, one game each here,
# real-81 on benchmark_001 and generated-901 ... generated-1301 on generated setups, pooled and
# then each on its own; no other choice of sets with it
rc=0
scripts/fidelity-check scenarios/robocup-2019.yaml 1 --held-out --jobs 2 --out "$tmp/ho" > "$tmp/ho.txt" 2> "$tmp/ho_err.txt" || rc=$?
[ $rc -eq 0 ] || { cat "$tmp/ho_err.txt" >&2; fail "--held-out: exit $rc"; }
grep -q "benchmark_001.json" "$tmp/ho/runs/real-81/seed81/scenario.yaml" || fail "--held-out: real-81 not on benchmark_001"
for k in 901 1001 1101 1201 1301; do
  f="$tmp/ho/runs/generated-$k/seed$k/scenario.yaml"  # the resolved scenario holds the generated field
  grep -q "^  machines:" "$f" && ! grep -q "^ *layout: " "$f" || fail "--held-out: generated-$k not on a generated setup"
done
grep -q "^bench: 6 run(s)" "$tmp/ho.txt" || fail "--held-out: no pooled comparison of 6 games"
grep -q "^S6 = $tmp/ho/runs/generated-1301: 1 run(s)" "$tmp/ho.txt" || fail "--held-out: no per-set table"
# the report kept with the runs: the text as printed, and its numbers as JSON
cmp -s "$tmp/ho.txt" "$tmp/ho/report.txt" || fail "--held-out: OUT/report.txt is not the printed report"
python3 - "$tmp/ho/report.json" "$tmp/ho.txt" <<'PY' || fail "--held-out: OUT/report.json does not match the report"
import json, re, sys
j = json.load(open(sys.argv[1])); t = open(sys.argv[2]).read()
assert j["pooled"]["runs"] == 6 and len(j["sets"]) == 6, (j["pooled"]["runs"], len(j["sets"]))
p = j["pooled"]["targets"]
assert "targets met: %d of %d" % (p["met"], p["of"]) in t, p
s = j["sets_targets"]
assert re.search(r"\| %d of %d \(game figures" % (s["met"], s["of"]), t), s
PY
rc=0; scripts/fidelity-check --calibration --first-seed 5 --out "$tmp/o7" 2> "$tmp/e7" || rc=$?
[ $rc -eq 2 ] && grep -q "chooses its own sets" "$tmp/e7" || fail "--calibration with --first-seed: exit $rc, $(cat "$tmp/e7")"
[ ! -e "$tmp/o7" ] || fail "a refused preset made its output folder"
rc=0; scripts/fidelity-check --calibration --held-out --out "$tmp/o8" 2> "$tmp/e8" || rc=$?
[ $rc -eq 2 ] && grep -q "give one" "$tmp/e8" || fail "--calibration with --held-out: exit $rc, $(cat "$tmp/e8")"
echo "ok"
