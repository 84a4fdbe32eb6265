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
# A 2 x 1 field with one frame needs 2*1*2*4 = 16 payload bytes.
tfield_header() {
  printf '# TFIELD tensor field (tensorscan)\nVERSION 1\nWIDTH 2\nHEIGHT 1\n'
  printf 'RESOLUTION 0.05\nORIGIN 0 0\nFRAMES %s\nTIMES %s\n' "$1" "$2"
  printf 'CHANNELS t11 t12\nPROVENANCE test\nDATA float32_le\n'
}
{ tfield_header 1 0; head -c 16 /dev/zero; } >"$WORK/good.tfield"
[ "$("$TS_BIN/$T" "$WORK/good.tfield" | jq -r .frames)" = 1 ] || fail "hand-made tfield does not read"
{ tfield_header 1 0; head -c 10 /dev/zero; } >"$WORK/cut.tfield"
expect_error $T 1 "" -- "$WORK/cut.tfield"
grep -q "16" "$WORK/stderr.txt" || fail "truncated tfield: no expected byte count"
{ tfield_header 2 "0 1"; head -c 16 /dev/zero; } >"$WORK/mismatch.tfield"
expect_error $T 1 "" -- "$WORK/mismatch.tfield"
# A PGM whose header announces more pixels than it holds.
sed 's/willow-2010-02-18-0.10.pgm/short.pgm/' "$WILLOW" >"$WORK/short.yaml"
head -c 1000 "$TS_DATA/real/willow/willow-2010-02-18-0.10.pgm" >"$WORK/short.pgm"
expect_error $T 1 "" -- "$WORK/short.yaml"
# One bad file among good ones fails the whole run, with nothing on stdout.
out=$("$TS_BIN/$T" "$WILLOW" "$WORK/text.ot" 2>/dev/null); status=$?
[ "$status" -eq 1 ] || fail "mixed run: exit $status"
[ -z "$out" ] || fail "mixed run printed: $out"
# Good files: valid JSON, an object for one, an array for two.
[ "$("$TS_BIN/$T" "$WILLOW" | jq -r .format)" = floor_map ] || fail "one file"
[ "$("$TS_BIN/$T" "$WILLOW" "$WILLOW" | jq -r 'length')" = 2 ] || fail "two files"
# CSV tables: an explore timeline (told apart by its header) and key-frame
# constraints; a timeline with a short row is refused.
{ echo "# provenance: explore test"
  echo "step,time_s,coverage,entropy_bits,travel_m,degenerate_points,wedges,trisectors,field_ms,path_ms,trajectory_ms,other_ms"
  echo "0,11,0.25,1000,0.5,3,2,1,10,20,30,40"
  echo "1,13,0.5,900,1.25,5,3,2,30,40,50,60"; } >"$WORK/timeline.csv"
"$TS_BIN/$T" "$WORK/timeline.csv" | jq -e '.content == "explore timeline" and .steps == 2 and .coverage == 0.5 and .travel_m == 1.25 and .last_time_s == 13 and .mean_step_ms.field == 20 and .mean_step_ms.other == 50 and .provenance == "explore test"' >/dev/null || fail "info on timeline.csv"
# The current layout, with the parts of the compute time: planning = field +
# path + trajectory + volumes, simulation = render + octomap + tsdf.
{ echo "step,time_s,coverage,entropy_bits,travel_m,degenerate_points,wedges,trisectors,field_ms,path_ms,trajectory_ms,other_ms,coverage_normal,field_sub,field_m,routed_sub,routed_m,skeleton_sub,skeleton_m,geodesic_sub,geodesic_m,frontier_sub,frontier_m,wait_sub,turn_s,wait_s,floor_ms,key_ms,topology_ms,contact_ms,gain_ms,routing_ms,frontier_ms,views_ms,motion_ms,volumes_ms,render_ms,octomap_ms,tsdf_ms,coverage_ms,output_ms"
  echo "0,11,0.25,1000,0.5,3,2,1,10,20,30,40,-1,0,0,0,0,0,0,0,0,0,0,0,0,0,1,1,1,1,1,1,0,0,1,5,1,2,3,4,0"; } >"$WORK/timeline41.csv"
"$TS_BIN/$T" "$WORK/timeline41.csv" | jq -e '.content == "explore timeline" and .steps == 1 and .mean_step_ms.planning == 65 and .mean_step_ms.simulation == 6' >/dev/null || fail "info on a timeline with parts"
printf 'x,y,theta\n1,2,0.5\n3,4,-0.25\n5,6,0\n' >"$WORK/constraints.csv"
"$TS_BIN/$T" "$WORK/constraints.csv" | jq -e '.content == "key-frame constraints" and .constraints == 3' >/dev/null || fail "info on constraints.csv"
# eval's metrics.json is shown whole.
echo '{"format": "tensorscan-metrics", "coverage": {"rate": 0.5}}' >"$WORK/metrics.json"
"$TS_BIN/$T" "$WORK/metrics.json" | jq -e '.content == "run metrics" and .metrics.coverage.rate == 0.5' >/dev/null || fail "info on metrics.json"
head -3 "$WORK/timeline.csv" >"$WORK/short.csv"; echo "1,13,0.5" >>"$WORK/short.csv"
expect_error $T 1 "" -- "$WORK/short.csv"
# Meshes (issue 14 item 5): a scene's OBJ and PLY, its floor at z = 0 and
# the same triangle count as scene-gen reports; a mesh assimp cannot read is
# one error line.
"$TS_BIN/scene-gen" -q --preset small --seed 4 -o "$WORK/sc" >"$WORK/sc.json" || fail "scene-gen failed"
"$TS_BIN/$T" "$WORK/sc/scene.obj" >"$WORK/mesh.json" || fail "info on scene.obj"
jq -e --argjson n "$(jq .triangles "$WORK/sc.json")" '.format == "mesh" and .triangles == $n and .floor_z == 0 and .units_guess == "metres" and .closed == false' "$WORK/mesh.json" >/dev/null ||
  fail "info on scene.obj: $(cat "$WORK/mesh.json")"
echo "solid broken" >"$WORK/broken.stl"
expect_error $T 1 "" -- "$WORK/broken.stl"
finish
