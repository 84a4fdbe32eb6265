#!/usr/bin/env bash
# topo-extract command line: --help/--version/--print-config, usage errors
# (exit 2), inputs it cannot use and outputs it cannot write (exit 1): one
# "topo-extract: error: ..." line, no output and no temporary file left
# behind; the output never overwrites an input.
source "$TS_LIB_SH"
T=topo-extract
# A small room: testmap.yaml (yaw 0, so the reader does not warn) and its
# key frame.
sed 's/^origin:.*/origin: [2.0, 3.0, 0.0]/' "$TS_DATA/real/map_server_test/testmap.yaml" >"$WORK/testmap.yaml"
cp "$TS_DATA/real/map_server_test/testmap.png" "$WORK/"
MAP="$WORK/testmap.yaml"
"$TS_BIN/field-build" -q "$MAP" -o "$WORK/key.tfield" >/dev/null || fail "field-build failed"
KEY="$WORK/key.tfield"

"$TS_BIN/$T" --help | grep -q -- "--capture-radius" || fail "--help lacks --capture-radius"
"$TS_BIN/$T" --help | grep -q -- "--medial-axis" || fail "--help lacks --medial-axis"
"$TS_BIN/$T" --version | grep -q "^topo-extract (tensorscan) [0-9]" || fail "--version"
"$TS_BIN/$T" "$KEY" --map "$MAP" -o "$WORK/x.json" --step 0.25 --print-config | grep -q "^step=0.25" || fail "--print-config"
[ -e "$WORK/x.json" ] && fail "--print-config wrote a graph"

# A good run, for reference: JSON on stdout, the graph on disk.
"$TS_BIN/$T" -q "$KEY" --map "$MAP" -o "$WORK/ok.json" >"$WORK/ok.out" || fail "topo-extract failed on testmap"
grep -q '"content": "topology"' "$WORK/ok.out" || fail "no topology summary on stdout"
grep -q '"format": "tensorscan-topology"' "$WORK/ok.json" || fail "no format tag in the graph"
"$TS_BIN/info" "$WORK/ok.json" | grep -q '"content": "topology"' || fail "info does not summarise topo.json"

# Usage errors.
expect_error $T 2 "$WORK/a.json" -- "$KEY" -o "$WORK/a.json"
expect_error $T 2 "$WORK/a.json" -- "$KEY" --map "$MAP"
expect_error $T 2 "$WORK/a.json" -- "$KEY" --map "$MAP" -o "$WORK/a.json" --frame -2
expect_error $T 2 "$WORK/a.json" -- "$KEY" --map "$MAP" -o "$WORK/a.json" --frame one
expect_error $T 2 "$WORK/a.json" -- "$KEY" --map "$MAP" -o "$WORK/a.json" --step 0
expect_error $T 2 "$WORK/a.json" -- "$KEY" --map "$MAP" -o "$WORK/a.json" --capture-radius -1
expect_error $T 2 "$WORK/a.json" -- "$KEY" --map "$MAP" -o "$WORK/a.json" --zero-tolerance 1
expect_error $T 2 "$WORK/a.json" -- "$KEY" --map "$MAP" -o "$WORK/a.json" --max-length -3
expect_error $T 2 "$WORK/a.json" -- "$KEY" --map "$MAP" -o "$WORK/a.json" --no-such-option

# Inputs it cannot use.
expect_error $T 1 "$WORK/a.json" -- "$WORK/missing.tfield" --map "$MAP" -o "$WORK/a.json"
expect_error $T 1 "$WORK/a.json" -- "$KEY" --map "$WORK/missing.yaml" -o "$WORK/a.json"
head -c 300 "$KEY" >"$WORK/short.tfield"
expect_error $T 1 "$WORK/a.json" -- "$WORK/short.tfield" --map "$MAP" -o "$WORK/a.json"
expect_error $T 1 "$WORK/a.json" -- "$KEY" --map "$MAP" -o "$WORK/a.json" --frame 1
grep -q "frame 1 is out of range: the field has 1 frame(s)" "$WORK/stderr.txt" || fail "no frame message: $(cat "$WORK/stderr.txt")"
# A map far from the field.
sed 's/^origin:.*/origin: [500.0, 500.0, 0.0]/' "$MAP" >"$WORK/far.yaml"
expect_error $T 1 "$WORK/a.json" -- "$KEY" --map "$WORK/far.yaml" -o "$WORK/a.json"
grep -q "does not overlap" "$WORK/stderr.txt" || fail "no overlap message: $(cat "$WORK/stderr.txt")"

# Outputs it cannot write, and never over an input.
expect_error $T 1 "$WORK/nodir/a.json" -- "$KEY" --map "$MAP" -o "$WORK/nodir/a.json"
expect_error $T 1 "$WORK/a.txt" -- "$KEY" --map "$MAP" -o "$WORK/a.txt"
cp "$KEY" "$WORK/key.json"
cp "$KEY" "$WORK/key.orig"
expect_error $T 1 "" -- "$WORK/key.json" --map "$MAP" -o "$WORK/key.json"
cmp -s "$WORK/key.json" "$WORK/key.orig" || fail "the input field was changed"
cp "$MAP" "$WORK/m.json"
expect_error $T 1 "" -- "$KEY" --map "$WORK/m.json" -o "$WORK/m.json"
cmp -s "$WORK/m.json" "$MAP" || fail "the input map was changed"


finish
