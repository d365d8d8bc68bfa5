#!/usr/bin/env bash
# Tests `scripts/hash-guard --keep DIR` without playing games: a stand-in rcll-bench (--bench)
# writes each game's run directory with a fixed log hash. With the golden hashes the guard passes
# and keeps the ten run directories in DIR; with a stand-in whose hash differs it fails (exit 1),
# names the game and points to `rcll-bench diff`; a DIR that is not empty, and an unknown
# argument, and --keep without a folder, are refused (exit 2) before any game.
#   hash_guard_test.sh SOURCE_DIR
set -euo pipefail
src="$1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$src"
# stand-in: `run scenarios/S.yaml --seed N --inproc --quiet --out DIR` -> DIR/report.json with the
# golden hash of (S, N) (or a wrong one when WRONG=S-N) and a game.lcmlog
cat > "$tmp/bench" <<'SH'
#!/usr/bin/env bash
s=$(basename "$2" .yaml); seed=$4; out=$8
h=$(awk -v s="$s" -v d="$seed" '$1==s && $2==d {print $3}' tests/golden/log_hashes.txt)
[ "${WRONG:-}" = "$s-$seed" ] && h=$(printf '%064d' 7)
mkdir -p "$out"; printf '{"log_sha256": "%s"}\n' "$h" > "$out/report.json"; echo log > "$out/game.lcmlog"
SH
chmod +x "$tmp/bench"
rc=0; scripts/hash-guard --bench "$tmp/bench" --keep "$tmp/kept" > "$tmp/out1" 2>&1 || rc=$?
[ $rc -eq 0 ] || fail "golden stand-in: exit $rc: $(cat "$tmp/out1")"
[ "$(ls -d "$tmp/kept"/*-[12] | wc -l)" -eq 10 ] || fail "--keep did not keep the ten games: $(ls "$tmp/kept")"
[ -f "$tmp/kept/default-1/game.lcmlog" ] || fail "no game.lcmlog kept"
rc=0; WRONG=two-teams-2 scripts/hash-guard --bench "$tmp/bench" --keep "$tmp/kept2" > "$tmp/out2" 2>&1 || rc=$?
[ $rc -eq 1 ] || fail "changed hash: exit $rc"
grep -q "two-teams seed 2: log changed" "$tmp/out2" || fail "changed game not named: $(cat "$tmp/out2")"
grep -q "rcll-bench diff BEFORE $tmp/kept2" "$tmp/out2" || fail "no pointer to rcll-bench diff: $(cat "$tmp/out2")"
rc=0; scripts/hash-guard --bench "$tmp/bench" --keep "$tmp/kept" > "$tmp/out3" 2>&1 || rc=$?
[ $rc -eq 2 ] && grep -q "exists and is not an empty folder" "$tmp/out3" || fail "non-empty --keep: exit $rc, $(cat "$tmp/out3")"
rc=0; scripts/hash-guard --frobnicate > "$tmp/out4" 2>&1 || rc=$?
[ $rc -eq 2 ] || fail "unknown argument: exit $rc"
rc=0; scripts/hash-guard --keep > "$tmp/out5" 2>&1 || rc=$?
[ $rc -eq 2 ] && grep -q "^hash-guard: --keep needs a value" "$tmp/out5" || fail "--keep without DIR: exit $rc, $(cat "$tmp/out5")"
echo "hash_guard_test: ok"
