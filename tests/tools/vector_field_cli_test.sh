#!/usr/bin/env bash
# The vector fields of the comparison end to end (field-build --kind
# potential|gradient, design.md §7): on a generated floor map, partly
# unobserved, field-build writes a .vfield that info recognises, topo-extract
# makes its skeleton (source/sink/saddle nodes), render draws it; a bad
# --kind is a usage error; the default kind writes what field-build wrote
# before --kind existed.
source "$TS_LIB_SH"
T=field-build
"$TS_BIN/scene-gen" -q --preset small --seed 2 -o "$WORK/scene" >/dev/null || fail "scene-gen failed"
FULL="$WORK/scene/floor.yaml"
# The same floor with everything right of 60 % of its width unobserved
# (205: the map_server grey between the thresholds), so that the harmonic
# potential has a frontier to flow to.
/usr/bin/python3 - "$WORK/scene/floor.pgm" "$WORK/scene/part.pgm" <<'PY' || fail "could not cut the map"
import sys
data = open(sys.argv[1], 'rb').read()
pos, tokens = 0, []
while len(tokens) < 4:  # P5 width height maxval, '#' comments skipped
    while data[pos:pos + 1].isspace():
        pos += 1
    if data[pos:pos + 1] == b'#':
        pos = data.index(b'\n', pos)
        continue
    end = pos
    while not data[end:end + 1].isspace():
        end += 1
    tokens.append(data[pos:end])
    pos = end
pos += 1
w, h = int(tokens[1]), int(tokens[2])
pix = bytearray(data[pos:pos + w * h])
for y in range(h):
    for x in range(int(0.6 * w), w):
        pix[y * w + x] = 205
open(sys.argv[2], 'wb').write(b'P5\n%d %d\n255\n' % (w, h) + bytes(pix))
PY
sed 's/^image:.*/image: part.pgm/' "$FULL" >"$WORK/scene/part.yaml"
MAP="$WORK/scene/part.yaml"

for kind in potential gradient; do
  V="$WORK/$kind.vfield"
  "$TS_BIN/$T" -q "$MAP" --kind $kind -o "$V" >"$WORK/$kind.json" || fail "--kind $kind failed"
  [ "$(head -c 8 "$V")" = "# VFIELD" ] || fail "$kind: not a .vfield"
  jq -e ".format == \"vector_field\" and .width > 0 and .${kind}_field != null" "$WORK/$kind.json" >/dev/null ||
    fail "$kind: summary $(head -c 300 "$WORK/$kind.json")"
  "$TS_BIN/info" "$V" >"$WORK/$kind.info" || fail "info cannot read $kind.vfield"
  jq -e '.format == "vector_field" and .norm.max > 0' "$WORK/$kind.info" >/dev/null || fail "info: $(head -c 300 "$WORK/$kind.info")"
  grep -q "kind=\"$kind\"" "$V" || fail "$kind: provenance lacks the kind"
  # Deterministic: a second run writes the same bytes.
  cp "$V" "$WORK/first.vfield"
  "$TS_BIN/$T" -q "$MAP" --kind $kind -o "$V" >/dev/null || fail "--kind $kind rerun failed"
  cmp -s "$V" "$WORK/first.vfield" || fail "$kind: two runs differ"

  "$TS_BIN/topo-extract" -q "$V" --map "$MAP" -o "$WORK/$kind.topo.json" >"$WORK/$kind.topo.out" || fail "topo-extract of $kind.vfield failed"
  jq -e '.format == "tensorscan-topology" and (.nodes | length) > 0 and
         all(.nodes[]; .type == "source" or .type == "sink" or .type == "saddle")' \
    "$WORK/$kind.topo.json" >/dev/null || fail "$kind: topo.json nodes $(jq -c '[.nodes[].type]' "$WORK/$kind.topo.json")"
  # The summary counts what the graph holds.
  jq -e --slurpfile g "$WORK/$kind.topo.json" \
    '.sources + .sinks + .saddles == (.nodes) and .nodes == ($g[0].nodes | length) and
     .saddles == ([$g[0].nodes[] | select(.type == "saddle")] | length) and
     .edges == 4 * .saddles' "$WORK/$kind.topo.out" >/dev/null || fail "$kind: topo summary $(head -c 400 "$WORK/$kind.topo.out")"
  "$TS_BIN/info" "$WORK/$kind.topo.json" | jq -e '.content == "topology"' >/dev/null || fail "info does not read $kind.topo.json"

  "$TS_BIN/render" -q "$V" --map "$MAP" -o "$WORK/$kind.png" >/dev/null || fail "render of $kind.vfield failed"
  [ "$(head -c 4 "$WORK/$kind.png" | tail -c 3)" = "PNG" ] || fail "$kind.png is not a PNG"
done
# The harmonic potential has no interior extremum: its gradient's critical
# points are saddles only. The normals' blend has its sink(s) in the room.
jq -e '.sources == 0 and .sinks == 0 and .saddles >= 1' "$WORK/gradient.topo.out" >/dev/null ||
  fail "gradient: $(jq -c '{sources, sinks, saddles}' "$WORK/gradient.topo.out")"
jq -e '.sinks >= 1' "$WORK/potential.topo.out" >/dev/null ||
  fail "potential: $(jq -c '{sources, sinks, saddles}' "$WORK/potential.topo.out")"
jq -e '.gradient_field.frontier_cells > 0 and .gradient_field.closed_cells == 0' "$WORK/gradient.json" >/dev/null ||
  fail "gradient: $(jq -c .gradient_field "$WORK/gradient.json")"

# The fully observed floor is closed: phi = 1, v = 0 on every cell, no node.
"$TS_BIN/$T" -q "$FULL" --kind gradient -o "$WORK/closed.vfield" >"$WORK/closed.json" || fail "closed floor failed"
jq -e '.gradient_field.frontier_cells == 0 and .gradient_field.closed_cells == .gradient_field.free_cells and
       .zero_cells == .width * .height' "$WORK/closed.json" >/dev/null || fail "closed: $(jq -c '{zero_cells, gradient_field}' "$WORK/closed.json")"
"$TS_BIN/topo-extract" -q "$WORK/closed.vfield" --map "$FULL" -o "$WORK/closed.topo.json" >"$WORK/closed.topo.out" || fail "topo-extract of the closed field failed"
jq -e '.nodes == 0 and .edges == 0' "$WORK/closed.topo.out" >/dev/null || fail "closed: nodes $(jq .nodes "$WORK/closed.topo.out")"

# Usage errors: a bad --kind, --constraints with a vector field.
expect_error $T 2 "$WORK/bad.vfield" -- "$MAP" --kind vector -o "$WORK/bad.vfield"
grep -q "expected tensor, potential or gradient, got 'vector'" "$WORK/stderr.txt" || fail "bad kind message: $(cat "$WORK/stderr.txt")"
expect_error $T 2 "$WORK/bad.vfield" -- "$MAP" --kind "" -o "$WORK/bad.vfield"
expect_error $T 2 "$WORK/bad.vfield" -- "$MAP" --kind potential --constraints "$WORK/c.csv" -o "$WORK/bad.vfield"
[ -e "$WORK/c.csv" ] && fail "--constraints file written"
# Wrong output extensions for the kind.
expect_error $T 1 "$WORK/bad.tfield" -- "$MAP" --kind gradient -o "$WORK/bad.tfield"
expect_error $T 1 "$WORK/bad.vfield" -- "$MAP" --kind tensor -o "$WORK/bad.vfield"
# A reader of one kind refuses the other.
expect_error topo-extract 1 "$WORK/x.json" -- "$WORK/gradient.vfield" --map "$WORK/gradient.vfield" -o "$WORK/x.json"
cp "$WORK/gradient.vfield" "$WORK/renamed.tfield"
expect_error topo-extract 1 "$WORK/x.json" -- "$WORK/renamed.tfield" --map "$MAP" -o "$WORK/x.json"
grep -q "a vector field (tensorscan) (.vfield), not a tensor field" "$WORK/stderr.txt" || fail "vfield as tfield: $(cat "$WORK/stderr.txt")"

# The default kind: the same bytes with and without --kind tensor (same
# output name, so that the provenance's output= agrees).
"$TS_BIN/$T" -q "$MAP" -o "$WORK/key.tfield" >/dev/null || fail "default kind failed"
mv "$WORK/key.tfield" "$WORK/default.tfield"
"$TS_BIN/$T" -q "$MAP" --kind tensor -o "$WORK/key.tfield" >/dev/null || fail "--kind tensor failed"
cmp -s "$WORK/key.tfield" "$WORK/default.tfield" || fail "--kind tensor differs from the default"
grep -q 'kind=' "$WORK/key.tfield" && fail "the tensor field's provenance names the kind"
finish
