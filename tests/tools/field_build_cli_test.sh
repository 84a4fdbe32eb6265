#!/usr/bin/env bash
# field-build command line: --help/--version/--print-config, usage errors
# (exit 2), inputs it cannot use and outputs it cannot write (exit 1): one
# "field-build: error: ..." line, no output and no temporary file left
# behind. Also render's tensor-field options (--frame, --map).
source "$TS_LIB_SH"
T=field-build
# testmap.yaml with origin yaw 0 (the reader warns about a non-zero yaw,
# and stderr must hold the error line only).
sed 's/^origin:.*/origin: [2.0, 3.0, 0.0]/' "$TS_DATA/real/map_server_test/testmap.yaml" >"$WORK/testmap.yaml"
cp "$TS_DATA/real/map_server_test/testmap.png" "$WORK/"
MAP="$WORK/testmap.yaml"

"$TS_BIN/$T" --help | grep -q -- "--constraints" || fail "--help lacks --constraints"
"$TS_BIN/$T" --help | grep -q "d_s" || fail "--help does not name d_s"
"$TS_BIN/$T" --version | grep -q "^field-build (tensorscan) [0-9]" || fail "--version"
"$TS_BIN/$T" "$MAP" -o "$WORK/x.tfield" --ds 0.3 --print-config | grep -q "^ds=0.3" || fail "--print-config"
[ -e "$WORK/x.tfield" ] && fail "--print-config wrote a field"

# A good run, for reference.
"$TS_BIN/$T" -q "$MAP" -o "$WORK/ok.tfield" --constraints "$WORK/ok.csv" >"$WORK/ok.json" || fail "field-build failed on testmap"
head -n 1 "$WORK/ok.csv" | grep -qx "x,y,theta" || fail "no CSV header"
grep -q '"constraints": [1-9]' "$WORK/ok.json" || fail "no constraints in the summary"

# Usage errors.
expect_error $T 2 "$WORK/a.tfield" -- "$MAP"
expect_error $T 2 "$WORK/a.tfield" -- "$MAP" -o "$WORK/a.tfield" --ds 0
expect_error $T 2 "$WORK/a.tfield" -- "$MAP" -o "$WORK/a.tfield" --ds abc
expect_error $T 2 "$WORK/a.tfield" -- "$MAP" -o "$WORK/a.tfield" --sigma -1
expect_error $T 2 "$WORK/a.tfield" -- "$MAP" -o "$WORK/a.tfield" --min-coherence 2
expect_error $T 2 "$WORK/a.tfield" -- "$MAP" -o "$WORK/a.tfield" --no-such-option

# Inputs it cannot use: missing, wrong format, a map without boundary.
expect_error $T 1 "$WORK/a.tfield" -- "$WORK/missing.yaml" -o "$WORK/a.tfield"
expect_error $T 1 "$WORK/a.tfield" -- "$WORK/ok.tfield" -o "$WORK/a.tfield"
grep -v '^resolution' "$MAP" >"$WORK/nores.yaml"
expect_error $T 1 "$WORK/a.tfield" -- "$WORK/nores.yaml" -o "$WORK/a.tfield"
# All free (negate the thresholds: every pixel reads free) and all unknown.
printf 'image: testmap.png\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 1.0\nfree_thresh: 0.99\n' >"$WORK/free.yaml"
expect_error $T 1 "$WORK/a.tfield" -- "$WORK/free.yaml" -o "$WORK/a.tfield"
grep -q "no occupied cell borders a free cell" "$WORK/stderr.txt" || fail "no boundary message: $(cat "$WORK/stderr.txt")"

# Outputs it cannot write.
expect_error $T 1 "$WORK/nodir/a.tfield" -- "$MAP" -o "$WORK/nodir/a.tfield"
expect_error $T 1 "$WORK/a.tfield" -- "$MAP" -o "$WORK/a.tfield" --constraints "$WORK/nodir/c.csv"
expect_error $T 1 "$WORK/a.tfield" -- "$MAP" -o "$WORK/a.tfield" --constraints "$WORK/c.txt"
expect_error $T 1 "$WORK/a.png" -- "$MAP" -o "$WORK/a.png"
cp "$MAP" "$WORK/m.yaml"
expect_error $T 1 "" -- "$WORK/m.yaml" -o "$WORK/m.yaml"
cmp -s "$WORK/m.yaml" "$MAP" || fail "the input was changed"
# A run that fails (no boundary) leaves existing outputs as they were.
cp "$WORK/ok.tfield" "$WORK/keep.tfield"
cp "$WORK/ok.csv" "$WORK/keep.csv"
expect_error $T 1 "" -- "$WORK/free.yaml" -o "$WORK/keep.tfield" --constraints "$WORK/keep.csv"
cmp -s "$WORK/keep.tfield" "$WORK/ok.tfield" || fail "a failed run changed an existing field"
cmp -s "$WORK/keep.csv" "$WORK/ok.csv" || fail "a failed run changed an existing CSV"

# render: the tensor-field layer's options.
R=render
"$TS_BIN/$R" -q "$WORK/ok.tfield" --map "$MAP" -o "$WORK/f.png" >/dev/null || fail "render of a field failed"
"$TS_BIN/$R" -q "$WORK/ok.tfield" --map "$MAP" -o "$WORK/g.png" >/dev/null || fail "render of a field failed"
cmp -s "$WORK/f.png" "$WORK/g.png" || fail "two field renders differ"
expect_error $R 1 "$WORK/p.png" -- "$WORK/ok.tfield" --frame 1 -o "$WORK/p.png"
grep -q "out of range" "$WORK/stderr.txt" || fail "no frame range message"
expect_error $R 2 "$WORK/p.png" -- "$WORK/ok.tfield" --frame -1 -o "$WORK/p.png"
expect_error $R 1 "$WORK/p.png" -- "$WORK/ok.tfield" --map "$WORK/ok.tfield" -o "$WORK/p.png"
expect_error $R 1 "$WORK/p.png" -- "$MAP" --map "$MAP" -o "$WORK/p.png"
expect_error $R 1 "$WORK/p.png" -- "$WORK/ok.tfield" --map "$WORK/missing.yaml" -o "$WORK/p.png"
expect_error $R 1 "" -- "$WORK/ok.tfield" --map "$MAP" -o "$WORK/testmap.png"
cmp -s "$WORK/testmap.png" "$TS_DATA/real/map_server_test/testmap.png" || fail "the map image was changed"
finish
