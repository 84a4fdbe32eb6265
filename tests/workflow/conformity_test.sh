#!/usr/bin/env bash
# bench/conformity.sh (Fig. 13's bottom row, issue 16) on a short logged
# run: one row per (level, field kind), the partial map chosen by the
# coverage in timeline.csv, the tensor row equal to the conformity of the
# key frame explore itself built on that map, and bad input refused with
# one line and no output.
source "$TS_LIB_SH"
command -v jq >/dev/null || { echo "jq not installed: skipped"; exit 0; }
LOG="$WORK/log"
LIGHT="--scan-rate 2 --map-stride 8 --fuse-every 4 --traj-samples 5 --traj-candidates 5"
"$TS_BIN/explore" -q --preset small --scene-seed 1 --max-steps 3 $LIGHT \
  --log-steps "$LOG" -o "$WORK/run" >/dev/null 2>"$WORK/explore.err" ||
  fail "explore: $(cat "$WORK/explore.err")"
truth="$WORK/run/scene/floor.yaml"
script="$TS_SOURCE/bench/conformity.sh"
bash "$script" "$TS_BIN" "$LOG" "$WORK/run/timeline.csv" "$truth" 0.3,1 \
  small-1 0 "$WORK/c.csv" 2>"$WORK/c.err" || fail "conformity.sh: $(cat "$WORK/c.err")"
# Level 1 is the last logged step's map; level 0.3 the map after the first
# step whose coverage reached 0.3 x the final (step 0 here: the initial
# turn already sees most of the room), i.e. step_001.
python3 - "$WORK/c.csv" "$WORK/run/timeline.csv" <<'PY' || fail "conformity rows"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 6, len(rows)
assert [r["kind"] for r in rows] == ["tensor", "potential", "gradient"] * 2
assert [r["level"] for r in rows] == ["0.3"] * 3 + ["1"] * 3
assert [r["step"] for r in rows] == ["001"] * 3 + ["002"] * 3, rows
tl = [l for l in open(sys.argv[2]) if not l.startswith("#")]
cov = [float(l.split(",")[2]) for l in tl[1:]]
assert float(rows[0]["coverage"]) == cov[0], (rows[0], cov)
assert cov[0] >= 0.3 * cov[-1]
assert float(rows[3]["coverage"]) == cov[-1]
for r in rows:
    s = float(r["similarity"])
    assert 0.0 < s <= 1.0, r
    assert r["scene"] == "small-1" and r["seed"] == "0"
    assert int(r["medial_axis_end_points"]) == int(rows[0]["medial_axis_end_points"]) > 2
PY
# The tensor row of level 1 is the conformity of explore's own key frame
# of that step (field-build with the same flags on the same map).
"$TS_BIN/topo-extract" -q "$LOG/step_002/key_raw.tfield" --map "$LOG/step_002/floor.yaml" \
  -o "$WORK/key_topo.json" >/dev/null || fail "topo-extract of key_raw.tfield"
direct=$("$TS_BIN/topo-conformity" -q "$WORK/key_topo.json" --map "$truth" | jq -r .similarity)
row=$(awk -F, '$3 == "1" && $6 == "tensor" { print $7 }' "$WORK/c.csv")
if [ "$direct" = "$row" ]; then
  pass "conformity rows: TF = explore's key frame ($row)"
else
  fail "tensor row $row, explore's key frame $direct"
fi
# A long timeline (a medium run has 200+ steps, more than a pipe buffer
# holds): the same level-0.3 rows. (The first version piped the timeline
# into an awk that exits at its match and failed with SIGPIPE there.)
{
  cat "$WORK/run/timeline.csv"
  last=$(tail -1 "$WORK/run/timeline.csv")
  for k in $(seq 3 1500); do echo "$k,${last#*,}"; done
} >"$WORK/long.csv"
bash "$script" "$TS_BIN" "$LOG" "$WORK/long.csv" "$truth" 0.3 small-1 0 "$WORK/long_c.csv" \
  2>"$WORK/long.err" || fail "conformity.sh on a long timeline: $(cat "$WORK/long.err")"
[ "$(sed -n 2,4p "$WORK/long_c.csv")" = "$(sed -n 2,4p "$WORK/c.csv")" ] ||
  fail "long timeline rows: $(cat "$WORK/long_c.csv")"
# Bad input: one line, exit 1, no output; a level the run never reached.
check_refused() {
  local what=$1; shift
  local status=0
  bash "$script" "$@" 2>"$WORK/err" >/dev/null || status=$?
  [ "$status" -eq 1 ] || fail "$what: exit $status"
  [ "$(wc -l <"$WORK/err")" -eq 1 ] && grep -q '^conformity: error: ' "$WORK/err" ||
    fail "$what: stderr '$(cat "$WORK/err")'"
  [ ! -e "$WORK/bad.csv" ] || fail "$what: left bad.csv"
  pass "$what: $(cat "$WORK/err")"
}
check_refused "missing timeline" "$TS_BIN" "$LOG" "$WORK/none.csv" "$truth" 1 s 0 "$WORK/bad.csv"
check_refused "unreached level" "$TS_BIN" "$LOG" "$WORK/run/timeline.csv" "$truth" 2 s 0 "$WORK/bad.csv"
check_refused "not a step log" "$TS_BIN" "$WORK/run" "$WORK/run/timeline.csv" "$truth" 1 s 0 "$WORK/bad.csv"
status=0
bash "$script" a b 2>/dev/null || status=$?
[ "$status" -eq 2 ] || fail "usage error: exit $status"
[ "$failures" -eq 0 ] || exit 1
