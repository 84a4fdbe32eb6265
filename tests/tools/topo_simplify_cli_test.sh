#!/usr/bin/env bash
# topo-simplify command line: --help/--version/--print-config, usage errors
# (exit 2) and run-time errors (exit 1): one "topo-simplify: error: ..." line
# on stderr, no output and no temporary file left behind; a successful run
# prints one JSON object and writes exactly the field and the report.
source "$TS_LIB_SH"
T=topo-simplify

# mk_room <stem> <width> <height> <resolution> <origin x> <origin y>: a
# map_server map (ASCII PGM + YAML): a 2-pixel wall around free space.
mk_room() {
  local stem=$1 w=$2 h=$3 res=$4 ox=$5 oy=$6
  awk -v w="$w" -v h="$h" 'BEGIN {
    print "P2"; print w, h; print 255
    for (j = 0; j < h; ++j) { line = ""
      for (i = 0; i < w; ++i) {
        v = (i < 2 || j < 2 || i >= w - 2 || j >= h - 2) ? 0 : 254
        line = line (i ? " " : "") v }
      print line } }' >"$stem.pgm"
  printf 'image: %s.pgm\nresolution: %s\norigin: [%s, %s, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' \
    "$(basename "$stem")" "$res" "$ox" "$oy" >"$stem.yaml"
}
# mk_zero_tfield <path> <width> <height> <resolution> <origin x> <origin y> <times...>
mk_zero_tfield() {
  local path=$1 w=$2 h=$3 res=$4 ox=$5 oy=$6; shift 6
  {
    printf '# TFIELD tensor field (tensorscan)\nVERSION 1\nWIDTH %s\nHEIGHT %s\n' "$w" "$h"
    printf 'RESOLUTION %s\nORIGIN %s %s\nFRAMES %s\nTIMES %s\n' "$res" "$ox" "$oy" "$#" "$*"
    printf 'CHANNELS t11 t12\nPROVENANCE cli test\nDATA float32_le\n'
    head -c $((w * h * 8 * $#)) /dev/zero
  } >"$path"
}

mk_room "$WORK/room" 40 30 0.05 0 0
M="$WORK/room.yaml"
K="$WORK/key.tfield"
"$TS_BIN/field-build" -q "$M" -o "$K" >/dev/null || fail "field-build"
O="$WORK/out.tfield"
R="$WORK/report.json"

"$TS_BIN/$T" --help >"$WORK/help.txt" 2>&1 || fail "--help exit $?"
for word in --map --gain --robot --report --corner-angle --gain-threshold --max-move --no-cancel --trisector-reach; do
  grep -q -- "$word" "$WORK/help.txt" || fail "--help lacks $word"
done
"$TS_BIN/$T" --version | grep -q "^topo-simplify (tensorscan) [0-9]" || fail "--version"
"$TS_BIN/$T" "$K" --map "$M" -o "$O" --corner-angle 60 --print-config | grep -q "^corner-angle=60" || fail "--print-config"
[ -e "$O" ] && fail "--print-config wrote an output"

# Usage errors.
expect_error $T 2 "$O" -- "$K" -o "$O"                   # no --map
expect_error $T 2 "$O" -- "$K" --map "$M"                # no output
expect_error $T 2 "$O" -- "$K" --map "$M" -o "$O" --corner-angle 0
grep -q "corner-angle" "$WORK/stderr.txt" || fail "message does not name --corner-angle"
expect_error $T 2 "$O" -- "$K" --map "$M" -o "$O" --gain-threshold 2
expect_error $T 2 "$O" -- "$K" --map "$M" -o "$O" --max-rounds 0
expect_error $T 2 "$O" -- "$K" --map "$M" -o "$O" --initial-margin 1
expect_error $T 2 "$O" -- "$K" --map "$M" -o "$O" --no-such-option

# Inputs that cannot be used.
expect_error $T 1 "$O" -- "$WORK/missing.tfield" --map "$M" -o "$O"
expect_error $T 1 "$O" -- "$K" --map "$WORK/missing.yaml" -o "$O"
mk_zero_tfield "$WORK/zero.tfield" 60 50 0.05 -0.5 -0.5 0
expect_error $T 1 "$O" -- "$WORK/zero.tfield" --map "$M" -o "$O"
grep -q "zero.tfield: the field is zero everywhere" "$WORK/stderr.txt" || fail "zero message: $(cat "$WORK/stderr.txt")"
mk_zero_tfield "$WORK/seq.tfield" 60 50 0.05 -0.5 -0.5 0 2 4
expect_error $T 1 "$O" -- "$WORK/seq.tfield" --map "$M" -o "$O"
grep -q "has 3 frames" "$WORK/stderr.txt" || fail "frames message: $(cat "$WORK/stderr.txt")"
mk_room "$WORK/coarse" 20 15 0.1 0 0
expect_error $T 1 "$O" -- "$K" --map "$WORK/coarse.yaml" -o "$O"
grep -q "coarse.yaml: the floor map's resolution" "$WORK/stderr.txt" || fail "resolution message: $(cat "$WORK/stderr.txt")"
mk_room "$WORK/offgrid" 40 30 0.05 0.02 0
expect_error $T 1 "$O" -- "$K" --map "$WORK/offgrid.yaml" -o "$O"
grep -q "lattice" "$WORK/stderr.txt" || fail "lattice message: $(cat "$WORK/stderr.txt")"
mk_room "$WORK/far" 40 30 0.05 100 0
expect_error $T 1 "$O" -- "$K" --map "$WORK/far.yaml" -o "$O"
"$TS_BIN/topo-extract" -q "$K" --map "$M" -o "$WORK/topo.json" >/dev/null || fail "topo-extract"
expect_error $T 1 "$O" -- "$K" --map "$M" --gain "$WORK/topo.json" -o "$O"
grep -q "has no gains" "$WORK/stderr.txt" || fail "gain message: $(cat "$WORK/stderr.txt")"
# A graph without edges carries no gains and is not an error: the rules run
# without gains, as explore does after such a step (the replay gives it).
jq '.edges = [] | .nodes = []' "$WORK/topo.json" >"$WORK/edgeless.json" || fail "jq"
"$TS_BIN/$T" -q "$K" --map "$M" --gain "$WORK/edgeless.json" -o "$WORK/edgeless.tfield" ||
  fail "topo-simplify --gain with an edgeless graph"
"$TS_BIN/$T" -q "$K" --map "$M" -o "$WORK/nogain.tfield" || fail "topo-simplify without --gain"
cmp -s <(grep -av PROVENANCE "$WORK/edgeless.tfield") <(grep -av PROVENANCE "$WORK/nogain.tfield") ||
  fail "an edgeless --gain graph changed the result"
expect_error $T 1 "$O" -- "$K" --map "$M" --gain "$WORK/missing.json" -o "$O"
expect_error $T 1 "$O" -- "$K" --map "$M" --robot no-such-robot -o "$O"

# Outputs that cannot be written.
expect_error $T 1 "$WORK/nodir/out.tfield" -- "$K" --map "$M" -o "$WORK/nodir/out.tfield"
expect_error $T 1 "$WORK/out.png" -- "$K" --map "$M" -o "$WORK/out.png"
expect_error $T 1 "$O" -- "$K" --map "$M" -o "$O" --report "$WORK/report.txt"
expect_error $T 1 "$O" -- "$K" --map "$M" -o "$O" --report "$WORK/nodir/r.json"
cp "$K" "$WORK/key_copy.tfield"
expect_error $T 1 "" -- "$K" --map "$M" -o "$K"
cmp -s "$K" "$WORK/key_copy.tfield" || fail "the input was changed"
cp "$WORK/room.yaml" "$WORK/room_copy.yaml"
expect_error $T 1 "" -- "$K" --map "$M" -o "$O" --report "$M"
cmp -s "$M" "$WORK/room_copy.yaml" || fail "the map was changed"
[ -e "$O" ] && fail "a failed run left $O"

# A successful run prints one JSON object and writes exactly two files.
mkdir "$WORK/ok"
"$TS_BIN/$T" -q "$K" --map "$M" -o "$WORK/ok/s.tfield" --report "$WORK/ok/r.json" >"$WORK/ok.json" 2>"$WORK/ok.err" || fail "run failed: $(cat "$WORK/ok.err")"
[ -s "$WORK/ok.err" ] && fail "-q run wrote to stderr: $(cat "$WORK/ok.err")"
jq -e '.before.points >= .after.points and .rules.dead_end != "on"' "$WORK/ok.json" >/dev/null || fail "summary $(cat "$WORK/ok.json")"
[ "$(ls -A "$WORK/ok" | tr '\n' ' ')" = "r.json s.tfield " ] || fail "outputs: $(ls -A "$WORK/ok")"
jq -e '.format == "tensorscan-simplify-report" and .version == 1' "$WORK/ok/r.json" >/dev/null || fail "report tag"
"$TS_BIN/info" "$WORK/ok/s.tfield" | jq -e '.frames == 1' >/dev/null || fail "info cannot read the output"
finish
