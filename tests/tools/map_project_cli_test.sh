#!/usr/bin/env bash
# map-project command line: --help/--version, usage errors (exit 2) and
# run-time errors (exit 1): one "map-project: error: ..." line on stderr, no
# output file and no temporary file left behind.
source "$TS_LIB_SH"
T=map-project
GEB="$TS_DATA/real/octomap_geb079/geb079.bt"

"$TS_BIN/$T" --help >"$WORK/help.txt" 2>&1 || fail "--help exit $?"
grep -q -- "--robot-height" "$WORK/help.txt" || fail "--help lacks --robot-height"
grep -q "Fetch" "$WORK/help.txt" || fail "--help does not justify the robot height"
"$TS_BIN/$T" --version | grep -q "^map-project (tensorscan) [0-9]" || fail "--version"

# Usage errors.
expect_error $T 2 "$WORK/a.yaml" -- "$GEB"
expect_error $T 2 "$WORK/a.yaml" -- "$GEB" -o "$WORK/a.yaml" --no-such-option
expect_error $T 2 "$WORK/a.yaml" -- "$GEB" -o "$WORK/a.yaml" --resolution 0
expect_error $T 2 "$WORK/a.yaml" -- "$GEB" -o "$WORK/a.yaml" --robot-height 0.04
expect_error $T 2 "$WORK/a.yaml" -- "$GEB" -o "$WORK/a.yaml" --bounds 1,2,3
expect_error $T 2 "$WORK/a.yaml" -- "$GEB" -o "$WORK/a.yaml" --bounds 3,0,1,1
expect_error $T 2 "$WORK/a.yaml" -- "$GEB" -o "$WORK/a.yaml" --epsilon x

# Inputs that cannot be read.
expect_error $T 1 "$WORK/a.yaml" -- "$WORK/missing.ot" -o "$WORK/a.yaml"
echo "this is not an octree" >"$WORK/text.ot"
expect_error $T 1 "$WORK/a.yaml" -- "$WORK/text.ot" -o "$WORK/a.yaml"
head -c 20000 "$GEB" >"$WORK/cut.bt"
expect_error $T 1 "$WORK/a.yaml" -- "$WORK/cut.bt" -o "$WORK/a.yaml"
[ -e "$WORK/a.pgm" ] && fail "a failed run left a.pgm"

# Outputs that cannot be written.
expect_error $T 1 "$WORK/nodir/a.yaml" -- "$GEB" -o "$WORK/nodir/a.yaml"
expect_error $T 1 "$WORK/a.png" -- "$GEB" -o "$WORK/a.png"
# The output would overwrite the input (a copy named like a map).
cp "$GEB" "$WORK/in.yaml"
expect_error $T 1 "" -- "$WORK/in.yaml" -o "$WORK/in.yaml"
cmp -s "$GEB" "$WORK/in.yaml" || fail "the input was changed"
cp "$GEB" "$WORK/m.pgm"
expect_error $T 1 "$WORK/m.yaml" -- "$WORK/m.pgm" -o "$WORK/m.yaml"
cmp -s "$GEB" "$WORK/m.pgm" || fail "the input PGM was changed"
# An empty grid bound far outside the tree is fine; one of 10^10 cells is not.
expect_error $T 1 "$WORK/huge.yaml" -- "$GEB" -o "$WORK/huge.yaml" --bounds -3000,-3000,3000,3000

# A successful run prints one JSON object and leaves exactly two files.
mkdir "$WORK/ok"
"$TS_BIN/$T" -q "$GEB" -o "$WORK/ok/floor.yaml" >"$WORK/ok.json" 2>"$WORK/ok.err" || fail "run failed: $(cat "$WORK/ok.err")"
[ "$(jq .width "$WORK/ok.json")" = 780 ] || fail "width $(jq .width "$WORK/ok.json")"
[ "$(ls -A "$WORK/ok" | tr '\n' ' ')" = "floor.pgm floor.yaml " ] || fail "outputs: $(ls -A "$WORK/ok")"
[ -s "$WORK/ok.err" ] && fail "-q run wrote to stderr: $(cat "$WORK/ok.err")"
finish
