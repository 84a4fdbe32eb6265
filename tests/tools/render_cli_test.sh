#!/usr/bin/env bash
# render command line: --help/--version, usage errors (exit 2), files it
# cannot read or draw and outputs it cannot write (exit 1): one
# "render: error: ..." line, no picture and no temporary file left behind.
source "$TS_LIB_SH"
T=render
# testmap.yaml with origin yaw 0 (the reader warns about a non-zero yaw, and
# stderr must hold the error line only).
sed 's/^origin:.*/origin: [2.0, 3.0, 0.0]/' "$TS_DATA/real/map_server_test/testmap.yaml" >"$WORK/testmap.yaml"
cp "$TS_DATA/real/map_server_test/testmap.png" "$WORK/"
MAP="$WORK/testmap.yaml"

"$TS_BIN/$T" --help | grep -q -- "--scale" || fail "--help lacks --scale"
"$TS_BIN/$T" --version | grep -q "^render (tensorscan) [0-9]" || fail "--version"
"$TS_BIN/$T" "$MAP" -o "$WORK/x.png" --scale 3 --print-config | grep -q "^scale=3" || fail "--print-config"
[ -e "$WORK/x.png" ] && fail "--print-config wrote a picture"

expect_error $T 2 "$WORK/p.png" -- "$MAP"
expect_error $T 2 "$WORK/p.png" -- "$MAP" -o "$WORK/p.png" --scale -1
expect_error $T 2 "$WORK/p.png" -- "$MAP" -o "$WORK/p.png" --scale two
expect_error $T 1 "$WORK/p.png" -- "$WORK/missing.yaml" -o "$WORK/p.png"
grep -v '^image' "$MAP" >"$WORK/noimage.yaml"
expect_error $T 1 "$WORK/p.png" -- "$WORK/noimage.yaml" -o "$WORK/p.png"
printf 'TFIELD 1\n' >"$WORK/f.tfield"
expect_error $T 1 "$WORK/p.png" -- "$WORK/f.tfield" -o "$WORK/p.png"
printf '0 0 0 0 0 0 0 1\n' >"$WORK/t.tum"
expect_error $T 1 "$WORK/p.png" -- "$WORK/t.tum" -o "$WORK/p.png"
grep -q "cannot draw" "$WORK/stderr.txt" || fail "no 'cannot draw' message"
expect_error $T 1 "$WORK/p.png" -- "$MAP" "$WORK/f.tfield" -o "$WORK/p.png"
expect_error $T 1 "$WORK/p.png" -- "$MAP" "$MAP" -o "$WORK/p.png"
expect_error $T 1 "$WORK/nodir/p.png" -- "$MAP" -o "$WORK/nodir/p.png"
expect_error $T 1 "$WORK/p.jpg" -- "$MAP" -o "$WORK/p.jpg"
expect_error $T 1 "$WORK/p.png" -- "$MAP" -o "$WORK/p.png" --scale 5000
# The output would overwrite an input.
cp "$MAP" "$WORK/m.yaml"
cp "$WORK/m.yaml" "$WORK/m.yaml.orig"
expect_error $T 1 "" -- "$WORK/m.yaml" -o "$WORK/m.yaml"
cmp -s "$WORK/m.yaml" "$WORK/m.yaml.orig" || fail "the input was changed"
expect_error $T 1 "" -- "$WORK/m.yaml" -o "$WORK/testmap.png"
cmp -s "$WORK/testmap.png" "$TS_DATA/real/map_server_test/testmap.png" || fail "the map image was changed"

# Same input, same bytes.
"$TS_BIN/$T" -q "$MAP" -o "$WORK/a.png" >/dev/null || fail "render failed"
"$TS_BIN/$T" -q "$MAP" -o "$WORK/b.png" >/dev/null || fail "render failed"
cmp -s "$WORK/a.png" "$WORK/b.png" || fail "two renders differ"
finish
