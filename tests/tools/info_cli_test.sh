#!/usr/bin/env bash
# info command line: --help/--version, usage errors (exit 2) and files it
# cannot read (exit 1, one "info: error: <file>: ..." line, nothing on stdout).
source "$TS_LIB_SH"
T=info
WILLOW="$TS_DATA/real/willow/willow-2010-02-18-0.10.yaml"

"$TS_BIN/$T" --help | grep -q "array" || fail "--help does not describe the output"
"$TS_BIN/$T" --version | grep -q "^info (tensorscan) [0-9]" || fail "--version"
"$TS_BIN/$T" --print-config "$WILLOW" | grep -q "^inputs" || fail "--print-config"

expect_error $T 2 "" --
expect_error $T 2 "" -- --bogus "$WILLOW"
expect_error $T 1 "" -- "$WORK/missing.yaml"
expect_error $T 1 "" -- "$WORK/missing.txt"
echo "not an octree" >"$WORK/text.ot"
expect_error $T 1 "" -- "$WORK/text.ot"
grep -v '^resolution' "$WILLOW" >"$WORK/nores.yaml"
cp "$TS_DATA/real/willow/willow-2010-02-18-0.10.pgm" "$WORK/"
expect_error $T 1 "" -- "$WORK/nores.yaml"
grep -q "resolution" "$WORK/stderr.txt" || fail "the error does not name the missing key"
echo "1 2 3" >"$WORK/bad.tum"
expect_error $T 1 "" -- "$WORK/bad.tum"
echo '{"fx": 1}' >"$WORK/cam.json"
expect_error $T 1 "" -- "$WORK/cam.json"
echo "x" >"$WORK/file.xyz"
expect_error $T 1 "" -- "$WORK/file.xyz"
# One bad file among good ones fails the whole run, with nothing on stdout.
out=$("$TS_BIN/$T" "$WILLOW" "$WORK/text.ot" 2>/dev/null); status=$?
[ "$status" -eq 1 ] || fail "mixed run: exit $status"
[ -z "$out" ] || fail "mixed run printed: $out"
# Good files: valid JSON, an object for one, an array for two.
[ "$("$TS_BIN/$T" "$WILLOW" | jq -r .format)" = floor_map ] || fail "one file"
[ "$("$TS_BIN/$T" "$WILLOW" "$WILLOW" | jq -r 'length')" = 2 ] || fail "two files"
finish
