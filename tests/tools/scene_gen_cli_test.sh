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
# --floor-map: a map_server map extruded (the ROS map_server test maps).
MS="$TS_DATA/real/map_server_test"
"$TS_BIN/$T" -q --floor-map "$MS/testmap2.yaml" --robot-radius 0.1 --wall-height 2.4 --mesh-format ply -o "$WORK/map2" >"$WORK/map2.json" ||
  fail "--floor-map run failed"
jq -e '.source == "floor_map" and .start.x == -1.45 and .start.y == -2.35 and .start.clearance == 0.35 and .free_area_m2 == 0.88 and .wall_height == 2.4' "$WORK/map2.json" >/dev/null ||
  fail "--floor-map summary: $(cat "$WORK/map2.json")"
[ "$(ls -A "$WORK/map2" | tr '\n' ' ')" = "floor.pgm floor.yaml scene.json scene.ply " ] || fail "--floor-map outputs: $(ls -A "$WORK/map2")"
# The ground truth is the map: info counts the same cells in both.
[ "$("$TS_BIN/info" "$WORK/map2/floor.yaml" | jq -c .cells)" = "$("$TS_BIN/info" "$MS/testmap2.yaml" 2>/dev/null | jq -c .cells)" ] ||
  fail "the ground-truth map differs from the input map's cells"
"$TS_BIN/info" "$WORK/map2/scene.json" | jq -e '.content == "scene"' >/dev/null || fail "info cannot read a floor_map scene.json"
# The same bytes again (same options, so the same provenance: --force is
# one of them, so both runs use it).
"$TS_BIN/$T" -q --floor-map "$MS/testmap2.yaml" --robot-radius 0.1 --wall-height 2.4 --mesh-format ply --force -o "$WORK/map2" >/dev/null || fail "second run"
cp -r "$WORK/map2" "$WORK/map2_first"
"$TS_BIN/$T" -q --floor-map "$MS/testmap2.yaml" --robot-radius 0.1 --wall-height 2.4 --mesh-format ply --force -o "$WORK/map2" >/dev/null || fail "third run"
for f in scene.ply scene.json floor.pgm floor.yaml; do
  cmp -s "$WORK/map2/$f" "$WORK/map2_first/$f" || fail "$f differs between runs"
done
# testmap has at most 0.25 m of clearance: too little for Fetch.
expect_error $T 1 "$WORK/map1" -- -q --floor-map "$MS/testmap.yaml" -o "$WORK/map1"
grep -q "no start pose.*0.25 m of clearance" "$WORK/stderr.txt" || fail "clearance message: $(cat "$WORK/stderr.txt")"
expect_error $T 1 "$WORK/map1" -- --floor-map "$WORK/missing.yaml" -o "$WORK/map1"
expect_error $T 2 "$WORK/map1" -- --floor-map "$MS/testmap2.yaml" --preset small -o "$WORK/map1"
expect_error $T 2 "$WORK/map1" -- --floor-map "$MS/testmap2.yaml" --resolution 0.05 -o "$WORK/map1"
expect_error $T 2 "$WORK/map1" -- --floor-map "$MS/testmap2.yaml" --furnish -o "$WORK/map1"
expect_error $T 2 "$WORK/map1" -- --floor-map "$MS/testmap2.yaml" --robot-radius 0 -o "$WORK/map1"
# Never over the input map.
mkdir "$WORK/mapdir" && cp "$MS/testmap2.yaml" "$MS/testmap2.png" "$WORK/mapdir/" && mv "$WORK/mapdir/testmap2.yaml" "$WORK/mapdir/floor.yaml"
expect_error $T 1 "" -- -q --floor-map "$WORK/mapdir/floor.yaml" --robot-radius 0.1 --force -o "$WORK/mapdir"
cmp -s "$MS/testmap2.yaml" "$WORK/mapdir/floor.yaml" || fail "the input map was changed"
finish
