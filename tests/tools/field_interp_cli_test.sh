#!/usr/bin/env bash
# field-interp command line: --help/--version, usage errors (exit 2) and
# run-time errors (exit 1): one "field-interp: error: ..." line on stderr, no
# output file and no temporary file left behind.
source "$TS_LIB_SH"
T=field-interp

# mk_tfield <path> <width> <height> <resolution> <origin x> <origin y> <times...>
# A .tfield of zeros with one frame per time.
mk_tfield() {
  local path=$1 w=$2 h=$3 res=$4 ox=$5 oy=$6; shift 6
  {
    printf '# TFIELD tensor field (tensorscan)\nVERSION 1\nWIDTH %s\nHEIGHT %s\n' "$w" "$h"
    printf 'RESOLUTION %s\nORIGIN %s %s\nFRAMES %s\nTIMES %s\n' "$res" "$ox" "$oy" "$#" "$*"
    printf 'CHANNELS t11 t12\nPROVENANCE cli test\nDATA float32_le\n'
    head -c $((w * h * 8 * $#)) /dev/zero
  } >"$path"
}
mk_tfield "$WORK/prev.tfield" 12 9 0.05 0 0 0
mk_tfield "$WORK/key.tfield" 14 10 0.05 -0.05 0 4
P="$WORK/prev.tfield"
K="$WORK/key.tfield"
O="$WORK/out.tfield"

"$TS_BIN/$T" --help >"$WORK/help.txt" 2>&1 || fail "--help exit $?"
for word in --sub-steps --solver cholmod --interp linear --alpha --omega-s --omega-t --time-step; do
  grep -q -- "$word" "$WORK/help.txt" || fail "--help lacks $word"
done
"$TS_BIN/$T" --version | grep -q "^field-interp (tensorscan) [0-9]" || fail "--version"
"$TS_BIN/$T" "$P" "$K" -o "$O" --sub-steps 6 --print-config | grep -q "^sub-steps=6" || fail "--print-config"
[ -e "$O" ] && fail "--print-config wrote an output"

# Usage errors.
expect_error $T 2 "$O" -- "$P" -o "$O"            # one key frame where two are needed
expect_error $T 2 "$O" -- "$P" "$K"               # no output
expect_error $T 2 "$O" -- "$P" "$K" -o "$O" --sub-steps 0
grep -q "sub-steps" "$WORK/stderr.txt" || fail "K = 0: message does not name --sub-steps"
expect_error $T 2 "$O" -- "$P" "$K" -o "$O" --sub-steps -2
expect_error $T 2 "$O" -- "$P" "$K" -o "$O" --sub-steps 2.5
expect_error $T 2 "$O" -- "$P" "$K" -o "$O" --solver qr
expect_error $T 2 "$O" -- "$P" "$K" -o "$O" --interp cubic
expect_error $T 2 "$O" -- "$P" "$K" -o "$O" --interp linear --solver cholmod
expect_error $T 2 "$O" -- "$P" "$K" -o "$O" --interp linear --omega-t 3
expect_error $T 2 "$O" -- "$P" "$K" -o "$O" --alpha 0
expect_error $T 2 "$O" -- "$P" "$K" -o "$O" --omega-t 0
expect_error $T 2 "$O" -- "$P" "$K" -o "$O" --omega-s -1
expect_error $T 2 "$O" -- "$P" "$K" -o "$O" --time-step -4
expect_error $T 2 "$O" -- "$P" "$K" -o "$O" --no-such-option

# Inputs that cannot be used.
expect_error $T 1 "$O" -- "$WORK/missing.tfield" "$K" -o "$O"
echo "not a tensor field" >"$WORK/text.tfield"
expect_error $T 1 "$O" -- "$WORK/text.tfield" "$K" -o "$O"
head -c 300 "$P" >"$WORK/cut.tfield"
expect_error $T 1 "$O" -- "$P" "$WORK/cut.tfield" -o "$O"
mk_tfield "$WORK/coarse.tfield" 6 5 0.1 0 0 0
expect_error $T 1 "$O" -- "$WORK/coarse.tfield" "$K" -o "$O"
grep -q "coarse.tfield: two key frames with different resolutions" "$WORK/stderr.txt" || fail "resolution message: $(cat "$WORK/stderr.txt")"
mk_tfield "$WORK/offgrid.tfield" 12 9 0.05 0.02 0 0
expect_error $T 1 "$O" -- "$WORK/offgrid.tfield" "$K" -o "$O"
grep -q "common lattice" "$WORK/stderr.txt" || fail "lattice message: $(cat "$WORK/stderr.txt")"
mk_tfield "$WORK/seq.tfield" 12 9 0.05 0 0 0 2 4
expect_error $T 1 "$O" -- "$WORK/seq.tfield" "$K" -o "$O"
grep -q "seq.tfield: has 3 frames, but a key frame" "$WORK/stderr.txt" || fail "frames message: $(cat "$WORK/stderr.txt")"
expect_error $T 1 "$O" -- "$P" "$WORK/seq.tfield" -o "$O"

# Outputs that cannot be written.
expect_error $T 1 "$WORK/nodir/out.tfield" -- "$P" "$K" -o "$WORK/nodir/out.tfield"
expect_error $T 1 "$WORK/out.png" -- "$P" "$K" -o "$WORK/out.png"
cp "$K" "$WORK/key_copy.tfield"
expect_error $T 1 "" -- "$P" "$K" -o "$K"
cmp -s "$K" "$WORK/key_copy.tfield" || fail "the input was changed"
expect_error $T 1 "" -- "$P" "$K" -o "$P"

# A successful run prints one JSON object and writes exactly one file.
mkdir "$WORK/ok"
"$TS_BIN/$T" -q "$P" "$K" -o "$WORK/ok/seq.tfield" --sub-steps 5 >"$WORK/ok.json" 2>"$WORK/ok.err" || fail "run failed: $(cat "$WORK/ok.err")"
[ "$(jq .frames "$WORK/ok.json")" = 6 ] || fail "frames $(jq .frames "$WORK/ok.json")"
jq -e '.times == [0, 0.8, 1.6, 2.4, 3.2, 4]' "$WORK/ok.json" >/dev/null || fail "times $(jq -c .times "$WORK/ok.json")"
[ "$(jq .width "$WORK/ok.json")" = 14 ] || fail "width $(jq .width "$WORK/ok.json")"
[ "$(ls -A "$WORK/ok" | tr '\n' ' ')" = "seq.tfield " ] || fail "outputs: $(ls -A "$WORK/ok")"
[ -s "$WORK/ok.err" ] && fail "-q run wrote to stderr: $(cat "$WORK/ok.err")"
# The sequence is a valid .tfield that info reads.
"$TS_BIN/info" "$WORK/ok/seq.tfield" | jq -e '.frames == 6' >/dev/null || fail "info cannot read the sequence"
finish
