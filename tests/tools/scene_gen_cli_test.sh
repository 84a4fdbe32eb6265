#!/usr/bin/env bash
# scene-gen command line: --help/--version, usage errors (exit 2) and
# run-time errors (exit 1): one "scene-gen: error: ..." line on stderr and
# no scene folder (nor temporary folder) left behind.
source "$TS_LIB_SH"
T=scene-gen
PLAN="$TS_DATA/real/house_expo/0004d52d.json"
OUT="$WORK/scene"

"$TS_BIN/$T" --help >"$WORK/help.txt" 2>&1 || fail "--help exit $?"
for opt in --preset --house-expo --furnish --robot-height --ceiling --force; do
  grep -q -- "$opt" "$WORK/help.txt" || fail "--help lacks $opt"
done
"$TS_BIN/$T" --version | grep -q "^scene-gen (tensorscan) [0-9]" || fail "--version"

# Usage errors.
expect_error $T 2 "$OUT" -- --preset small
expect_error $T 2 "$OUT" -- -o "$OUT"
expect_error $T 2 "$OUT" -- --preset tiny -o "$OUT"
expect_error $T 2 "$OUT" -- --preset small --house-expo "$PLAN" -o "$OUT"
expect_error $T 2 "$OUT" -- --preset small --furnish --no-furnish -o "$OUT"
expect_error $T 2 "$OUT" -- --preset small --robot-height 2.5 -o "$OUT"
expect_error $T 2 "$OUT" -- --preset small --epsilon 0 -o "$OUT"
expect_error $T 2 "$OUT" -- --preset small --wall-height 1 -o "$OUT"
expect_error $T 2 "$OUT" -- --preset small --mesh-format stl -o "$OUT"
expect_error $T 2 "$OUT" -- --preset small --seed -3 -o "$OUT"
expect_error $T 2 "$OUT" -- --house-expo "$PLAN" --inner-wall-thickness 0.1 -o "$OUT"

# Plans that cannot be read.
expect_error $T 1 "$OUT" -- --house-expo "$WORK/missing.json" -o "$OUT"
echo '{"verts": [[0,0],[1,0]' >"$WORK/cut.json"
expect_error $T 1 "$OUT" -- --house-expo "$WORK/cut.json" -o "$OUT"
echo '{"verts": [[0,0],[4,4],[4,0],[0,4]]}' >"$WORK/bowtie.json"
expect_error $T 1 "$OUT" -- --house-expo "$WORK/bowtie.json" -o "$OUT"
echo '{"room_num": 2}' >"$WORK/noverts.json"
expect_error $T 1 "$OUT" -- --house-expo "$WORK/noverts.json" -o "$OUT"
grep -q "missing required key 'verts'" "$WORK/stderr.txt" || fail "no verts: $(cat "$WORK/stderr.txt")"
echo '{"verts": [[0,0],[0.6,0],[0.6,0.6],[0,0.6]]}' >"$WORK/tiny.json"
expect_error $T 1 "$OUT" -- --house-expo "$WORK/tiny.json" -o "$OUT"

# Outputs that cannot be written.
expect_error $T 1 "$WORK/nodir/scene" -- --preset small -o "$WORK/nodir/scene"
echo "a file" >"$WORK/file"
expect_error $T 1 "" -- --preset small -o "$WORK/file"
[ "$(cat "$WORK/file")" = "a file" ] || fail "the file was changed"
mkdir "$WORK/full" && echo keep >"$WORK/full/keep.txt"
expect_error $T 1 "" -- --preset small -o "$WORK/full"
[ "$(ls -A "$WORK/full")" = "keep.txt" ] || fail "the folder was changed: $(ls -A "$WORK/full")"
ls -a "$WORK" | grep -q '\.tmp\.' && fail "a temporary folder was left"
# --force never overwrites the input plan.
mkdir "$WORK/plan" && cp "$PLAN" "$WORK/plan/scene.json"
expect_error $T 1 "" -- --house-expo "$WORK/plan/scene.json" --force -o "$WORK/plan"
cmp -s "$PLAN" "$WORK/plan/scene.json" || fail "the input plan was changed"

# A successful run prints one JSON object and leaves the scene folder only.
"$TS_BIN/$T" -q --preset small --seed 2 -o "$OUT" >"$WORK/ok.json" 2>"$WORK/ok.err" || fail "run failed: $(cat "$WORK/ok.err")"
[ "$(jq -r .preset "$WORK/ok.json")" = small ] || fail "summary: $(cat "$WORK/ok.json")"
[ "$(ls -A "$OUT" | tr '\n' ' ')" = "floor.pgm floor.yaml scene.json scene.obj " ] || fail "outputs: $(ls -A "$OUT")"
[ -s "$WORK/ok.err" ] && fail "-q run wrote to stderr: $(cat "$WORK/ok.err")"
"$TS_BIN/info" "$OUT/floor.yaml" | jq -e '.cells.free > 0' >/dev/null || fail "info cannot read the floor map"
"$TS_BIN/info" "$OUT/scene.json" >"$WORK/info.json" || fail "info cannot read scene.json"
[ "$(jq -r .content "$WORK/info.json")" = scene ] || fail "info: $(cat "$WORK/info.json")"
[ "$(jq .rooms "$WORK/info.json")" = "$(jq .rooms "$WORK/ok.json")" ] || fail "info rooms: $(cat "$WORK/info.json")"
[ "$(jq .start.x "$WORK/info.json")" = "$(jq .start.x "$WORK/ok.json")" ] || fail "info start"
finish
