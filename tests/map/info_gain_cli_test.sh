#!/usr/bin/env bash
# info-gain command line: --help/--version/--print-config, a good run on the
# real geb079 OctoMap with a hand-made graph (JSON summary on stdout, gains
# in the graph, byte-identical reruns), usage errors (exit 2), inputs it
# cannot use and outputs it cannot write (exit 1): one "info-gain: error:
# ..." line, no output and no temporary file left behind; the output never
# overwrites an input.
source "$TS_LIB_SH"
T=info-gain
MAP="$TS_DATA/real/octomap_geb079/geb079.bt"
TOPO="$WORK/topo.json"
cat >"$TOPO" <<'JSON'
{
"format": "tensorscan-topology",
"version": 1,
"grid": {"width": 100, "height": 100, "resolution": 0.1, "origin": [-5.0, -5.0]},
"time": 0.0,
"frame": 0,
"provenance": "hand-made",
"excluded_points": {"occupied": 0, "unknown": 0},
"nodes": [
  {"id": 0, "type": "trisector", "winding": -1, "position": [0.0, 0.0], "separatrix_angles": [0.0, 2.0, 4.0], "delta": -1.0, "lfs": 1.0},
  {"id": 1, "type": "wedge", "winding": 1, "position": [3.0, 0.0], "separatrix_angles": [3.14], "delta": 1.0, "lfs": 1.0}
],
"edges": [
  {"id": 0, "from": 0, "to": 1, "end": "degenerate_point", "open": false, "length": 3.0, "polyline": [[0.0, 0.0], [3.0, 0.0]]},
  {"id": 1, "from": 0, "to": null, "end": "unknown", "open": true, "length": 2.0, "polyline": [[0.0, 0.0], [0.0, 2.0]]}
]
}
JSON

"$TS_BIN/$T" --help | grep -q -- "--sample-spacing" || fail "--help lacks --sample-spacing"
"$TS_BIN/$T" --help | grep -q -- "--robot" || fail "--help lacks --robot"
"$TS_BIN/$T" --version | grep -q "^info-gain (tensorscan) [0-9]" || fail "--version"
"$TS_BIN/$T" "$MAP" "$TOPO" -o "$WORK/x.json" --yaws 6 --print-config | grep -q "^yaws=6" || fail "--print-config"
[ -e "$WORK/x.json" ] && fail "--print-config wrote a graph"

# Good runs: the summary on stdout, gains in the graph, same bytes twice.
"$TS_BIN/$T" -q "$MAP" "$TOPO" -o "$WORK/ok.json" >"$WORK/ok.out" || fail "info-gain failed on geb079"
grep -q '"views_per_point": 24' "$WORK/ok.out" || fail "fetch: expected 8 x 1 x 3 views per point: $(cat "$WORK/ok.out")"
"$TS_BIN/$T" -q "$MAP" "$TOPO" --heights 2 --yaws 4 -o "$WORK/h2.json" | grep -q '"views_per_point": 24' || fail "--heights 2 --yaws 4: expected 4 x 2 x 3 views"
grep -q '"samples": 12' "$WORK/ok.out" || fail "expected 7 + 5 samples"
grep -q '"format": "tensorscan-topology"' "$WORK/ok.json" || fail "no format tag in the graph"
[ "$(grep -c '"mean_gain"' "$WORK/ok.json")" -eq 2 ] || fail "not every edge has a mean gain"
grep -q '"provenance": "info-gain .* | hand-made"' "$WORK/ok.json" || fail "provenance chain missing"
cp "$WORK/ok.json" "$WORK/first.json"
"$TS_BIN/$T" -q "$MAP" "$TOPO" -o "$WORK/ok.json" >"$WORK/ok2.out" || fail "second run failed"
cmp -s "$WORK/ok.json" "$WORK/first.json" || fail "two runs differ"
cmp -s "$WORK/ok.out" "$WORK/ok2.out" || fail "two summaries differ"
OMP_NUM_THREADS=1 "$TS_BIN/$T" -q "$MAP" "$TOPO" -o "$WORK/ok.json" >/dev/null || fail "one-thread run failed"
cmp -s "$WORK/ok.json" "$WORK/first.json" || fail "one thread and all threads differ"
"$TS_BIN/$T" -q "$MAP" "$TOPO" --robot turtlebot -o "$WORK/t.json" >"$WORK/t.out" || fail "turtlebot run failed"
grep -q '"views_per_point": 8,' "$WORK/t.out" || fail "turtlebot: expected 8 views per point"
# A camera profile by name instead of the robot's (kinect-v1).
grep -q '"camera": "kinect-v1"' "$WORK/ok.out" || fail "fetch: expected its kinect-v1"
"$TS_BIN/$T" -q "$MAP" "$TOPO" --camera tum-fr2 -o "$WORK/fr2.json" >"$WORK/fr2.out" || fail "--camera tum-fr2 failed"
grep -q '"camera": "tum-fr2"' "$WORK/fr2.out" || fail "--camera tum-fr2 not used: $(cat "$WORK/fr2.out")"
# The output of info-gain is a valid input again (gains replaced).
"$TS_BIN/$T" -q "$MAP" "$WORK/ok.json" -o "$WORK/again.json" >/dev/null || fail "info-gain does not read its own output"

# Usage errors.
expect_error $T 2 "$WORK/a.json" -- "$MAP" "$TOPO"
expect_error $T 2 "$WORK/a.json" -- "$MAP" -o "$WORK/a.json"
expect_error $T 2 "$WORK/a.json" -- "$MAP" "$TOPO" -o "$WORK/a.json" --yaws 0
expect_error $T 2 "$WORK/a.json" -- "$MAP" "$TOPO" -o "$WORK/a.json" --sample-spacing 0
expect_error $T 2 "$WORK/a.json" -- "$MAP" "$TOPO" -o "$WORK/a.json" --ray-columns 1
expect_error $T 2 "$WORK/a.json" -- "$MAP" "$TOPO" -o "$WORK/a.json" --margin -1
expect_error $T 2 "$WORK/a.json" -- "$MAP" "$TOPO" -o "$WORK/a.json" --robot-height -1
expect_error $T 2 "$WORK/a.json" -- "$MAP" "$TOPO" -o "$WORK/a.json" --heights nan
expect_error $T 2 "$WORK/a.json" -- "$MAP" "$TOPO" -o "$WORK/a.json" --no-such-option

# Inputs it cannot use.
expect_error $T 1 "$WORK/a.json" -- "$WORK/missing.ot" "$TOPO" -o "$WORK/a.json"
expect_error $T 1 "$WORK/a.json" -- "$MAP" "$WORK/missing.json" -o "$WORK/a.json"
expect_error $T 1 "$WORK/a.json" -- "$TOPO" "$TOPO" -o "$WORK/a.json"
head -c 2000 "$MAP" >"$WORK/short.bt"
expect_error $T 1 "$WORK/a.json" -- "$WORK/short.bt" "$TOPO" -o "$WORK/a.json"
echo '{"format": "tensorscan-topology", "version": 1' >"$WORK/broken.json"
expect_error $T 1 "$WORK/a.json" -- "$MAP" "$WORK/broken.json" -o "$WORK/a.json"
echo '{"format": "something-else"}' >"$WORK/other.json"
expect_error $T 1 "$WORK/a.json" -- "$MAP" "$WORK/other.json" -o "$WORK/a.json"
sed 's/"open": true/"open": false/' "$TOPO" >"$WORK/badopen.json"
expect_error $T 1 "$WORK/a.json" -- "$MAP" "$WORK/badopen.json" -o "$WORK/a.json"
expect_error $T 1 "$WORK/a.json" -- "$MAP" "$TOPO" -o "$WORK/a.json" --robot no-such-robot
expect_error $T 1 "$WORK/a.json" -- "$MAP" "$TOPO" -o "$WORK/a.json" --camera tum-fr9
echo '{"name": "x"}' >"$WORK/robot.json"
expect_error $T 1 "$WORK/a.json" -- "$MAP" "$TOPO" -o "$WORK/a.json" --robot "$WORK/robot.json"
# A robot height below one voxel layer of the map.
expect_error $T 1 "$WORK/a.json" -- "$MAP" "$TOPO" -o "$WORK/a.json" --robot-height 0.01

# Outputs it cannot write, and never over an input.
expect_error $T 1 "$WORK/nodir/a.json" -- "$MAP" "$TOPO" -o "$WORK/nodir/a.json"
expect_error $T 1 "$WORK/a.txt" -- "$MAP" "$TOPO" -o "$WORK/a.txt"
cp "$TOPO" "$WORK/topo.orig"
expect_error $T 1 "" -- "$MAP" "$TOPO" -o "$TOPO"
cmp -s "$TOPO" "$WORK/topo.orig" || fail "the input graph was changed"
cp "$MAP" "$WORK/map.json"
expect_error $T 1 "" -- "$WORK/map.json" "$TOPO" -o "$WORK/map.json"
cmp -s "$WORK/map.json" "$MAP" || fail "the input map was changed"

finish
