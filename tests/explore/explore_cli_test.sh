#!/usr/bin/env bash
# explore command line: --help/--version, usage errors (exit 2) and bad
# input (exit 1): one "explore: error: ..." line on stderr, checked before
# any exploring, and nothing lost: no run folder (nor temporary folder) left
# behind, an existing folder untouched.
source "$TS_LIB_SH"
T=explore
OUT="$WORK/run"

"$TS_BIN/$T" --help >"$WORK/help.txt" 2>&1 || fail "--help exit $?"
for opt in --scene --robot --log-steps --force --interp --no-global-routing \
           --no-topo-control --fixed-camera --no-smoothing --time-step \
           --sub-steps --scan-rate --max-steps --max-time --transit \
           --stop-gain --no-frontier-net --no-view-net --view-spacing \
           --skeleton-weight; do
  grep -q -- "$opt" "$WORK/help.txt" || fail "--help lacks $opt"
done
# The help says which routing is not the paper's.
grep -q "not in the paper" "$WORK/help.txt" || fail "--help does not say what is not in the paper"
"$TS_BIN/$T" --version | grep -q "^explore (tensorscan) [0-9]" || fail "--version"

# Usage errors.
expect_error $T 2 "$OUT" -- --preset small
expect_error $T 2 "$OUT" -- --preset tiny -o "$OUT"
expect_error $T 2 "$OUT" -- --interp cubic -o "$OUT"
expect_error $T 2 "$OUT" -- --sub-steps 1 -o "$OUT"
expect_error $T 2 "$OUT" -- --start-frame 10 -o "$OUT"
expect_error $T 2 "$OUT" -- --scan-rate 0 -o "$OUT"
expect_error $T 2 "$OUT" -- --start 1,2 -o "$OUT"
expect_error $T 2 "$OUT" -- --map-stride 0 -o "$OUT"
expect_error $T 2 "$OUT" -- --transit straight -o "$OUT"
expect_error $T 2 "$OUT" -- --stop-gain -0.1 -o "$OUT"
expect_error $T 2 "$OUT" -- --skeleton-band -1 -o "$OUT"
expect_error $T 2 "$OUT" -- --frontier-min-cells 0 -o "$OUT"
expect_error $T 2 "$OUT" -- --view-spacing 0 -o "$OUT"
expect_error $T 2 "$OUT" -- --view-gain 0 -o "$OUT"

# A scene (scene-gen) and what can be wrong with it.
"$TS_BIN/scene-gen" --preset small --seed 7 -o "$WORK/scene" >/dev/null ||
  fail "scene-gen"
# A folder without scene.json and a bare mesh have no start pose: explore
# finds the floor, the ground truth and a start in the mesh
# (lib/sim/mesh_floor.h) and says so in run.json's "scene".
mkdir "$WORK/bare" && cp "$WORK/scene/scene.obj" "$WORK/bare/"
for scene in "$WORK/bare" "$WORK/bare/scene.obj"; do
  "$TS_BIN/explore" --scene "$scene" --max-steps 1 --scan-rate 2 --map-stride 8 \
    --traj-samples 5 --traj-candidates 5 -o "$WORK/bare_run" --force \
    >/dev/null 2>"$WORK/bare.err" || fail "explore $scene: $(cat "$WORK/bare.err")"
  grep -q '"scene": ".*floor found at z = 0 m.*start from the mesh' "$WORK/bare_run/run.json" ||
    fail "bare mesh: $(grep '"scene"' "$WORK/bare_run/run.json")"
done
# A mesh without a floor (one vertical triangle) is an error.
printf 'v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n' > "$WORK/wall.obj"
expect_error $T 1 "$OUT" -- --scene "$WORK/wall.obj" -o "$OUT"
grep -q "wall.obj" "$WORK/stderr.txt" || fail "no floor: $(cat "$WORK/stderr.txt")"
expect_error $T 1 "$OUT" -- --scene "$WORK/missing" -o "$OUT"
# A start inside an obstacle: the centre of the first occupied cell of the
# ground-truth floor map (P5 PGM, 0 = occupied, top row = highest y).
start=$(python3 - "$WORK/scene/floor.yaml" <<'PY'
import re, sys
yaml = open(sys.argv[1]).read()
res = float(re.search(r"resolution: *([-\d.e]+)", yaml).group(1))
ox, oy = [float(v) for v in re.search(r"origin: *\[([^,]+),([^,]+),", yaml).groups()]
data = open(sys.argv[1].replace(".yaml", ".pgm"), "rb").read()
fields = re.match(rb"P5\s+(?:#[^\n]*\n\s*)*(\d+)\s+(\d+)\s+(\d+)\s", data)
w, h = int(fields.group(1)), int(fields.group(2))
pix = data[fields.end():]
k = pix.index(0)
col, row = k % w, k // w
print(f"{ox + (col + 0.5) * res},{oy + (h - row - 0.5) * res},0")
PY
)
expect_error $T 1 "$OUT" -- --scene "$WORK/scene" --start "$start" -o "$OUT"
grep -q "obstacle" "$WORK/stderr.txt" || fail "start in obstacle: $(cat "$WORK/stderr.txt")"

# An output folder that exists: refused without --force, kept as it was;
# with --force only a run folder (run.json) is replaced.
mkdir "$OUT" && echo keep > "$OUT/notes.txt"
expect_error $T 1 "" -- --scene "$WORK/scene" -o "$OUT"
grep -q "force" "$WORK/stderr.txt" || fail "exists: $(cat "$WORK/stderr.txt")"
expect_error $T 1 "" -- --scene "$WORK/scene" --force -o "$OUT"
[ "$(cat "$OUT/notes.txt")" = keep ] || fail "the existing folder changed"
[ "$(ls -A "$OUT")" = notes.txt ] || fail "files added to $OUT: $(ls -A "$OUT")"
# The same for the step log, and the log may not be the run folder.
expect_error $T 1 "$WORK/run2" -- --scene "$WORK/scene" --log-steps "$OUT" -o "$WORK/run2"
expect_error $T 1 "$WORK/run2" -- --scene "$WORK/scene" --log-steps "$WORK/run2" -o "$WORK/run2"
# A folder that cannot be written: its parent is a file (permissions do not
# stop root, who may run the tests).
echo file > "$WORK/plain"
expect_error $T 1 "$WORK/plain/run" -- --scene "$WORK/scene" -o "$WORK/plain/run"
if [ "$(id -u)" -ne 0 ]; then
  mkdir "$WORK/ro" && chmod a-w "$WORK/ro"
  expect_error $T 1 "$WORK/ro/run" -- --scene "$WORK/scene" -o "$WORK/ro/run"
fi
ls -a "$WORK" | grep -q '\.tmp\.' && fail "a temporary folder was left in $WORK"
finish
