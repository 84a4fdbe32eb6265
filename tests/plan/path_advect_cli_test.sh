#!/usr/bin/env bash
# path-advect command line: --help/--version/--print-config, a run on a
# generated scene (TUM + events, byte-identical when repeated), usage errors
# (exit 2) and inputs it cannot use / outputs it cannot write (exit 1): one
# "path-advect: error: ..." line, no output, no temporary file left behind;
# never over an input.
source "$TS_LIB_SH"
T=path-advect
"$TS_BIN/scene-gen" -q --preset small --seed 3 -o "$WORK/scene" >/dev/null || fail "scene-gen failed"
MAP="$WORK/scene/floor.yaml"
"$TS_BIN/field-build" -q "$MAP" -o "$WORK/key.tfield" >/dev/null || fail "field-build failed"
KEY="$WORK/key.tfield"
"$TS_BIN/field-interp" -q "$KEY" "$KEY" -o "$WORK/seq.tfield" >/dev/null || fail "field-interp failed"
SEQ="$WORK/seq.tfield"
POSE=2.325,1.475,0  # the scene's start pose (scene.json)

"$TS_BIN/$T" --help | grep -q -- "--dock-distance" || fail "--help lacks --dock-distance"
"$TS_BIN/$T" --help | grep -q -- "--look-ahead-unknown" || fail "--help lacks --look-ahead-unknown"
"$TS_BIN/$T" --version | grep -q "^path-advect (tensorscan) [0-9]" || fail "--version"
"$TS_BIN/$T" "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/x.tum" --speed 0.2 --print-config | grep -q "^speed=0.2" || fail "--print-config"
[ -e "$WORK/x.tum" ] && fail "--print-config wrote a path"

# A good run: JSON on stdout, the path and the events on disk.
"$TS_BIN/$T" -q "$SEQ" --map "$MAP" --pose $POSE --events "$WORK/ev.json" -o "$WORK/path.tum" >"$WORK/ok.out" || fail "path-advect failed"
grep -q '"content": "robot_path"' "$WORK/ok.out" || fail "no summary on stdout: $(cat "$WORK/ok.out")"
grep -q '^# provenance: path-advect ' "$WORK/path.tum" || fail "no provenance in the TUM file"
# 8 columns, z = 0, qx = qy = 0, time starting at frame 5's time (2 s).
awk '!/^#/ { if (NF != 8 || $4 != 0 || ($5 != 0 && $5 != -0) || ($6 != 0 && $6 != -0)) bad = 1; n++ }
     END { exit (bad || n < 2) }' "$WORK/path.tum" || fail "TUM lines are not 'time x y 0 0 0 qz qw'"
[ "$(grep -v '^#' "$WORK/path.tum" | head -1 | cut -d' ' -f1)" = "2.000000000" ] || fail "the path does not start at t_m = 2 s"
grep -q '"format": "tensorscan-path-events"' "$WORK/ev.json" || fail "no format tag in the events"
# info recognises events.json by its format tag and counts the events.
"$TS_BIN/info" "$WORK/ev.json" | jq -e --argjson n "$(jq ".events | length" "$WORK/ev.json")" '.content == "path events" and .events == $n and .events > 0' >/dev/null || fail "info on events.json"
pass "good run: $(grep -v '^#' "$WORK/path.tum" | wc -l) poses, $(grep -o '"type":"[a-z_]*"' "$WORK/ev.json" | tr '\n' ' ')"
# Deterministic: the same bytes again.
"$TS_BIN/$T" -q "$SEQ" --map "$MAP" --pose $POSE --events "$WORK/ev2.json" -o "$WORK/path2.tum" >/dev/null || fail "second run failed"
sed 's/ev2.json/ev.json/; s/path2.tum/path.tum/' "$WORK/path2.tum" | cmp -s - "$WORK/path.tum" || fail "the path differs between runs"
sed 's/ev2.json/ev.json/; s/path2.tum/path.tum/' "$WORK/ev2.json" | cmp -s - "$WORK/ev.json" || fail "the events differ between runs"
# Options reach the library: a slower robot takes longer for the same path.
"$TS_BIN/$T" -q "$SEQ" --map "$MAP" --pose $POSE --speed 0.15 --sub-steps 1 --robot-radius 0.2 -o "$WORK/slow.tum" >"$WORK/slow.out" || fail "slow run failed"
grep -q '"robot_radius_m": 0.2,' "$WORK/slow.out" || fail "--robot-radius not used: $(cat "$WORK/slow.out")"
"$TS_BIN/$T" -q "$SEQ" --map "$MAP" --pose $POSE --robot turtlebot -o "$WORK/tb.tum" >"$WORK/tb.out" || fail "turtlebot run failed"
grep -q '"robot_radius_m": 0.28,' "$WORK/tb.out" && fail "--robot turtlebot kept Fetch's radius"

# Usage errors.
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" -o "$WORK/a.tum"
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --pose $POSE -o "$WORK/a.tum"
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose 1,2 -o "$WORK/a.tum"
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose 1,2,x -o "$WORK/a.tum"
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/a.tum" --speed 0
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/a.tum" --step 0
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/a.tum" --sub-steps 0
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/a.tum" --start-frame -2
# Skeleton routing needs a target, a route and the graph; the turn rate and
# the reference direction must be numbers that make sense.
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/a.tum" --skeleton --target 1,1
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/a.tum" --topology "$WORK/t.json"
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/a.tum" --angular-speed -5
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/a.tum" --reference-yaw inf
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/a.tum" --dock-distance -1
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/a.tum" --robot fetch --robot-radius 0.2
expect_error $T 2 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/a.tum" --no-such-option

# Bad input: start inside an obstacle (furniture by the lower wall), outside
# the grid, too near a wall; a one-frame field; a start frame beyond K.
expect_error $T 1 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose 2.325,0.15,0 --events "$WORK/a.json" -o "$WORK/a.tum"
grep -q "occupied cell" "$WORK/stderr.txt" || fail "no obstacle message: $(cat "$WORK/stderr.txt")"
[ -e "$WORK/a.json" ] && fail "events written for a bad start"
expect_error $T 1 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose 50,50,0 -o "$WORK/a.tum"
grep -q "outside the floor map" "$WORK/stderr.txt" || fail "no outside message: $(cat "$WORK/stderr.txt")"
expect_error $T 1 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose 3.0,0.2,0 -o "$WORK/a.tum"
grep -q "nearer than the robot radius" "$WORK/stderr.txt" || fail "no radius message: $(cat "$WORK/stderr.txt")"
expect_error $T 1 "$WORK/a.tum" -- "$KEY" --map "$MAP" --pose $POSE -o "$WORK/a.tum"
grep -q "has 1 frame" "$WORK/stderr.txt" || fail "no frame count message: $(cat "$WORK/stderr.txt")"
expect_error $T 1 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/a.tum" --start-frame 11
expect_error $T 1 "$WORK/a.tum" -- "$WORK/missing.tfield" --map "$MAP" --pose $POSE -o "$WORK/a.tum"
expect_error $T 1 "$WORK/a.tum" -- "$SEQ" --map "$WORK/missing.yaml" --pose $POSE -o "$WORK/a.tum"
expect_error $T 1 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE --route "$WORK/missing.json" -o "$WORK/a.tum"
echo '{"format": "tensorscan-route"}' >"$WORK/bad_route.json"
expect_error $T 1 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE --route "$WORK/bad_route.json" -o "$WORK/a.tum"
head -c 300 "$SEQ" >"$WORK/short.tfield"
expect_error $T 1 "$WORK/a.tum" -- "$WORK/short.tfield" --map "$MAP" --pose $POSE -o "$WORK/a.tum"

# Outputs it cannot write, and never over an input.
expect_error $T 1 "$WORK/nodir/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/nodir/a.tum"
expect_error $T 1 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE --events "$WORK/nodir/e.json" -o "$WORK/a.tum"
expect_error $T 1 "$WORK/a.tum" -- "$SEQ" --map "$MAP" --pose $POSE --events "$WORK/e.txt" -o "$WORK/a.tum"
cp "$SEQ" "$WORK/seq.orig"
expect_error $T 1 "" -- "$SEQ" --map "$MAP" --pose $POSE -o "$SEQ"
cmp -s "$SEQ" "$WORK/seq.orig" || fail "the input field was changed"
cp "$MAP" "$WORK/map.orig"
expect_error $T 1 "" -- "$SEQ" --map "$MAP" --pose $POSE --events "$MAP" -o "$WORK/a.tum"
cmp -s "$MAP" "$WORK/map.orig" || fail "the input map was changed"
cp "$WORK/scene/floor.pgm" "$WORK/pgm.orig"
expect_error $T 1 "" -- "$SEQ" --map "$MAP" --pose $POSE -o "$WORK/scene/floor.pgm"
cmp -s "$WORK/scene/floor.pgm" "$WORK/pgm.orig" || fail "the map image was changed"
[ -e "$WORK/a.tum" ] && fail "a failed run left a.tum"
finish
