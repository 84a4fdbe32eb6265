#!/usr/bin/env bash
# route-plan command line: --help/--version/--print-config; a hand-made
# graph with known gains (the known branch and target, an inaccessible
# high-gain edge ignored unless the robot is smaller, termination by
# --stop-gain); a real run on a generated scene (scene-gen -> field-build
# -> topo-extract, gains added with jq) checked for consistency and
# determinism; usage errors (exit 2) and inputs it cannot use (exit 1: a
# graph without gains, a pose outside the map ...): one "route-plan:
# error: ..." line, no output, never over an input.
source "$TS_LIB_SH"
T=route-plan

# A free 10 x 10 m map at 0.05 m (origin 0, 0); blocked.yaml has a wall
# across the map on cells i 130..131 ([6.5, 6.6] m) with a 0.3 m door on
# j 97..102 ([4.85, 5.15] m): wedge 1 (7, 5) and the open edge e3 (y = 5,
# x 7 .. 8.5) lie behind it.
make_map() {  # make_map <stem> <block 0|1>
  { printf 'P5\n200 200\n255\n'
    LC_ALL=C awk -v block="$2" 'BEGIN {
      for (r = 0; r < 200; r++) { j = 199 - r
        for (i = 0; i < 200; i++)
          printf "%c", (block && i >= 130 && i <= 131 && (j < 97 || j > 102)) ? 0 : 254 } }'
  } >"$1.pgm"
  printf 'image: %s.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' \
    "$(basename "$1")" >"$1.yaml"
}
make_map "$WORK/free" 0
make_map "$WORK/blocked" 1
MAP="$WORK/free.yaml"

# The graph of tests/plan/route_plan_test.cpp's three_corridors: trisector
# 0 at (5, 5), wedges 1 (7, 5), 2 (5, 7), 3 (3, 5); explored corridors e0,
# e1, e2 (gains 0.005, 0.004, 0.006), open edges e3 (0.8, east), e4 (0.9,
# north), e5 (0.02, west), e6 joining wedges 1 and 2 (0.5). Known answer:
# leave along e0 (tree cost 200 + 1.25) for e3.
jq -n '
def p(x; y): [x, y];
def edge(id; from; to; a; b; g):
  ([a, [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], b]) as $pl |
  {id: id, from: from, to: to,
   end: (if to == null then "unknown" else "degenerate_point" end),
   open: (to == null),
   length: (((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1])) | sqrt), polyline: $pl, samples: $pl,
   sample_gain: [g, g, g], mean_gain: g, cost: (1 / g)};
{format: "tensorscan-topology", version: 1,
 grid: {width: 200, height: 200, resolution: 0.05, origin: [0, 0]},
 time: 0, frame: 0, provenance: null,
 excluded_points: {occupied: 0, unknown: 0},
 nodes: [
  {id: 0, type: "trisector", winding: -1, position: p(5; 5), separatrix_angles: [0, 1.5708, 3.1416], delta: -1, lfs: 5},
  {id: 1, type: "wedge", winding: 1, position: p(7; 5), separatrix_angles: [0], delta: 1, lfs: 3},
  {id: 2, type: "wedge", winding: 1, position: p(5; 7), separatrix_angles: [0], delta: 1, lfs: 3},
  {id: 3, type: "wedge", winding: 1, position: p(3; 5), separatrix_angles: [0], delta: 1, lfs: 3}],
 edges: [
  edge(0; 0; 1; p(5; 5); p(7; 5); 0.005),
  edge(1; 0; 2; p(5; 5); p(5; 7); 0.004),
  edge(2; 0; 3; p(5; 5); p(3; 5); 0.006),
  edge(3; 1; null; p(7; 5); p(8.5; 5); 0.8),
  edge(4; 2; null; p(5; 7); p(5; 8.5); 0.9),
  edge(5; 3; null; p(3; 5); p(1.5; 5); 0.02),
  edge(6; 1; 2; p(7; 5); p(5; 7); 0.5)]}' >"$WORK/graph.json" || fail "jq graph"
G="$WORK/graph.json"

"$TS_BIN/$T" --help >"$WORK/help.txt" || fail "--help exit $?"
for opt in --map --pose --stop-gain --robot --robot-radius --trisector-radius; do
  grep -q -- "$opt" "$WORK/help.txt" || fail "--help lacks $opt"
done
"$TS_BIN/$T" --version | grep -q "^route-plan (tensorscan) [0-9]" || fail "--version"
"$TS_BIN/$T" "$G" --map "$MAP" --pose 5,5,0 -o "$WORK/x.json" --stop-gain 0.02 --print-config | grep -q "^stop-gain=0.02" || fail "--print-config"
[ -e "$WORK/x.json" ] && fail "--print-config wrote a plan"

# The known branch.
"$TS_BIN/$T" -q "$G" --map "$MAP" --pose 5.2,5,0 -o "$WORK/r1.json" >"$WORK/r1.out" 2>"$WORK/r1.err" || fail "run 1: $(cat "$WORK/r1.err")"
[ -s "$WORK/r1.err" ] && fail "-q run wrote to stderr: $(cat "$WORK/r1.err")"
jq -e '.terminate == false and .trisector == 0 and .branch_edge == 0 and .target_edge == 3 and .robot_radius == 0.28' "$WORK/r1.out" >/dev/null || fail "summary 1: $(cat "$WORK/r1.out")"
jq -e '(.target_cost - 201.25 | fabs) < 1e-9 and .max_remaining_gain == 0.9' "$WORK/r1.out" >/dev/null || fail "costs 1: $(cat "$WORK/r1.out")"
jq -e '.format == "tensorscan-route" and (.branches | length) == 3 and (.tree | length) == 6 and .branches[1].in_tree == false and .branches[1].cost == null' "$WORK/r1.json" >/dev/null || fail "route.json 1"
jq -e '.provenance | startswith("route-plan ")' "$WORK/r1.json" >/dev/null || fail "no provenance"
# info recognises route.json by its format tag.
"$TS_BIN/info" "$WORK/r1.json" | jq -e '.target_edge == 3 and .branch_edge == 0' >/dev/null || fail "info on route.json"
[ "$(ls -A "$WORK" | grep -c '\.tmp\.')" = 0 ] || fail "temporary file left"
# Same inputs, same bytes (the provenance names the output: same path).
cp "$WORK/r1.json" "$WORK/r1.first"
"$TS_BIN/$T" -q "$G" --map "$MAP" --pose 5.2,5,0 -o "$WORK/r1.json" >/dev/null || fail "run 1b"
cmp -s "$WORK/r1.json" "$WORK/r1.first" || fail "not deterministic"

# The Fetch base (0.28 m) cannot pass the door, so e3 is out of reach: the
# route turns to e6 (tree cost 202; e0 and e6 have samples on the robot's
# side) instead; a 0.1 m robot passes the door again.
"$TS_BIN/$T" -q "$G" --map "$WORK/blocked.yaml" --pose 5,5,0 -o "$WORK/r2.json" >"$WORK/r2.out" || fail "run 2"
jq -e '.inaccessible_edges == 1 and .max_inaccessible_gain == 0.8 and .branch_edge == 0 and .target_edge == 6' "$WORK/r2.out" >/dev/null || fail "summary 2: $(cat "$WORK/r2.out")"
"$TS_BIN/$T" -q "$G" --map "$WORK/blocked.yaml" --pose 5,5,0 --robot-radius 0.1 -o "$WORK/r3.json" >"$WORK/r3.out" || fail "run 3"
jq -e '.inaccessible_edges == 0 and .target_edge == 3 and .robot_radius == 0.1' "$WORK/r3.out" >/dev/null || fail "summary 3: $(cat "$WORK/r3.out")"
# A profile file works like a name.
"$TS_BIN/$T" -q "$G" --map "$WORK/blocked.yaml" --pose 5,5,0 --robot "$TS_SOURCE/data/robots/turtlebot.json" -o "$WORK/r4.json" >"$WORK/r4.out" || fail "run 4"
R=$(jq .base_radius "$TS_SOURCE/data/robots/turtlebot.json")
jq -e --argjson r "$R" '.robot_radius == $r' "$WORK/r4.out" >/dev/null || fail "turtlebot radius: $(cat "$WORK/r4.out")"

# Termination: with --stop-gain 0.95 every gain (max 0.9) is below it.
"$TS_BIN/$T" -q "$G" --map "$MAP" --pose 5,5,0 --stop-gain 0.95 -o "$WORK/r5.json" >"$WORK/r5.out" || fail "run 5"
jq -e '.terminate == true and .max_remaining_gain == 0.9 and .branch == null and .target == null' "$WORK/r5.out" >/dev/null || fail "summary 5: $(cat "$WORK/r5.out")"
# ... and not at 0.9 exactly (0.9 >= 0.9 is still a target).
"$TS_BIN/$T" -q "$G" --map "$MAP" --pose 5,5,0 --stop-gain 0.9 -o "$WORK/r6.json" >"$WORK/r6.out" || fail "run 6"
jq -e '.terminate == false and .target_edge == 4' "$WORK/r6.out" >/dev/null || fail "summary 6: $(cat "$WORK/r6.out")"

# A real graph: a generated scene's floor map, its key frame and topology.
mkdir "$WORK/real"
"$TS_BIN/scene-gen" -q --preset small -o "$WORK/real/scene" >"$WORK/real/scene.out" || fail "scene-gen"
FLOOR="$WORK/real/scene/floor.yaml"
"$TS_BIN/field-build" -q "$FLOOR" -o "$WORK/real/key.tfield" >/dev/null || fail "field-build"
"$TS_BIN/topo-extract" -q "$WORK/real/key.tfield" --map "$FLOOR" -o "$WORK/real/topo.json" >/dev/null || fail "topo-extract"
# Without gains: refused.
expect_error $T 1 "$WORK/real/route.json" -- "$WORK/real/topo.json" --map "$FLOOR" --pose 3.8,2,0 -o "$WORK/real/route.json"
grep -q "run info-gain" "$WORK/stderr.txt" || fail "no info-gain hint: $(cat "$WORK/stderr.txt")"
# Gains by hand: 0.5 on every other edge, 0.001 elsewhere.
jq -c '.edges |= map(((if .id % 2 == 0 then 0.5 else 0.001 end)) as $g |
  . + {samples: .polyline, sample_gain: [.polyline[] | $g], mean_gain: $g, cost: (1 / $g)})' \
  "$WORK/real/topo.json" >"$WORK/real/gain.json" || fail "jq gains"
X=$(jq .start.x "$WORK/real/scene.out"); Y=$(jq .start.y "$WORK/real/scene.out"); YAW=$(jq .start.yaw "$WORK/real/scene.out")
"$TS_BIN/$T" -q "$WORK/real/gain.json" --map "$FLOOR" --pose "$X,$Y,$YAW" -o "$WORK/real/route.json" >"$WORK/real/route.out" || fail "real run"
# Consistency: the counts add up; terminate is false exactly when an
# accessible edge has gain 0.5; a chosen branch is an in-tree branch of
# least cost; the tree's edges are accessible (never an inaccessible one).
jq -e --slurpfile g "$WORK/real/gain.json" '
  (.accessible_edges + .inaccessible_edges) == ($g[0].edges | length) and
  (.terminate == ((.accessible_edges > 0) and (.max_remaining_gain < 0.01))) and
  (if .branch != null then
     ([.branches[] | select(.in_tree and .cost != null) | .cost] | min) == .branches[.branch].cost
     and .branches[.branch].edge == .branch_edge
   else true end) and
  (.root != null)' "$WORK/real/route.json" >/dev/null || fail "real plan inconsistent: $(cat "$WORK/real/route.out")"
cp "$WORK/real/route.json" "$WORK/real/route.first"
"$TS_BIN/$T" -q "$WORK/real/gain.json" --map "$FLOOR" --pose "$X,$Y,$YAW" -o "$WORK/real/route.json" >/dev/null || fail "real run 2"
cmp -s "$WORK/real/route.json" "$WORK/real/route.first" || fail "real run not deterministic"
# Lowering every gain below the threshold terminates (when anything is accessible).
jq -c '.edges |= map(. + {sample_gain: [.sample_gain[] | 0.001], mean_gain: 0.001, cost: 1000})' \
  "$WORK/real/gain.json" >"$WORK/real/done.json"
"$TS_BIN/$T" -q "$WORK/real/done.json" --map "$FLOOR" --pose "$X,$Y,$YAW" --robot-radius 0 -o "$WORK/real/done_route.json" >"$WORK/real/done.out" || fail "real run done"
jq -e '.terminate == (.accessible_edges > 0) and .max_remaining_gain <= 0.001 and .target_edge == null' "$WORK/real/done.out" >/dev/null || fail "real termination: $(cat "$WORK/real/done.out")"

# Usage errors.
expect_error $T 2 "$WORK/a.json" -- "$G" --pose 5,5,0 -o "$WORK/a.json"
expect_error $T 2 "$WORK/a.json" -- "$G" --map "$MAP" -o "$WORK/a.json"
expect_error $T 2 "$WORK/a.json" -- "$G" --map "$MAP" --pose 5,5,0
expect_error $T 2 "$WORK/a.json" -- "$G" --map "$MAP" --pose 5,5 -o "$WORK/a.json"
expect_error $T 2 "$WORK/a.json" -- "$G" --map "$MAP" --pose 5,x,0 -o "$WORK/a.json"
expect_error $T 2 "$WORK/a.json" -- "$G" --map "$MAP" --pose 5,5,0 -o "$WORK/a.json" --stop-gain 0
expect_error $T 2 "$WORK/a.json" -- "$G" --map "$MAP" --pose 5,5,0 -o "$WORK/a.json" --stop-gain 1.5
expect_error $T 2 "$WORK/a.json" -- "$G" --map "$MAP" --pose 5,5,0 -o "$WORK/a.json" --robot-radius -1
expect_error $T 2 "$WORK/a.json" -- "$G" --map "$MAP" --pose 5,5,0 -o "$WORK/a.json" --robot fetch --robot-radius 0.2
expect_error $T 2 "$WORK/a.json" -- "$G" --map "$MAP" --pose 5,5,0 -o "$WORK/a.json" --trisector-radius -0.5
expect_error $T 2 "$WORK/a.json" -- "$G" --map "$MAP" --pose 5,5,0 -o "$WORK/a.json" --no-such-option

# Inputs it cannot use.
expect_error $T 1 "$WORK/a.json" -- "$G" --map "$MAP" --pose 20,5,0 -o "$WORK/a.json"
grep -q "outside the floor map" "$WORK/stderr.txt" || fail "no outside message: $(cat "$WORK/stderr.txt")"
expect_error $T 1 "$WORK/a.json" -- "$G" --map "$MAP" --pose 5,-0.01,0 -o "$WORK/a.json"
expect_error $T 1 "$WORK/a.json" -- "$WORK/missing.json" --map "$MAP" --pose 5,5,0 -o "$WORK/a.json"
expect_error $T 1 "$WORK/a.json" -- "$G" --map "$WORK/missing.yaml" --pose 5,5,0 -o "$WORK/a.json"
echo '{"format": "tensorscan-topology"' >"$WORK/cut.json"
expect_error $T 1 "$WORK/a.json" -- "$WORK/cut.json" --map "$MAP" --pose 5,5,0 -o "$WORK/a.json"
jq 'del(.edges[2].samples, .edges[2].sample_gain, .edges[2].mean_gain, .edges[2].cost)' "$G" >"$WORK/nogain.json"
expect_error $T 1 "$WORK/a.json" -- "$WORK/nogain.json" --map "$MAP" --pose 5,5,0 -o "$WORK/a.json"
grep -q "edge 2 has no information gain" "$WORK/stderr.txt" || fail "no gain message: $(cat "$WORK/stderr.txt")"
expect_error $T 1 "$WORK/a.json" -- "$G" --map "$MAP" --pose 5,5,0 --robot nosuchrobot -o "$WORK/a.json"

# Outputs it cannot write, and never over an input.
expect_error $T 1 "$WORK/nodir/a.json" -- "$G" --map "$MAP" --pose 5,5,0 -o "$WORK/nodir/a.json"
expect_error $T 1 "$WORK/a.txt" -- "$G" --map "$MAP" --pose 5,5,0 -o "$WORK/a.txt"
cp "$G" "$WORK/g2.json"
expect_error $T 1 "" -- "$WORK/g2.json" --map "$MAP" --pose 5,5,0 -o "$WORK/g2.json"
cmp -s "$G" "$WORK/g2.json" || fail "the input graph was changed"
cp "$MAP" "$WORK/m.json"
expect_error $T 1 "" -- "$G" --map "$WORK/m.json" --pose 5,5,0 -o "$WORK/m.json"
cmp -s "$MAP" "$WORK/m.json" || fail "the input map was changed"

finish
