#!/usr/bin/env bash
# Outputs that other tools read (issue 14, item 7): the TUM trajectories
# the tools write (path-advect's path.tum, traj-opt's camera.tum, scan-sim's
# groundtruth.txt) parsed the way evo parses them, and the PLY meshes
# (recon-fuse's mesh.ply on the repo's real ICL-NUIM frames, scene-gen's
# scene.ply) checked for unit per-vertex normals. The parser is
# evo_formats_check.py run with Debian's python3 (/usr/bin/python3 and
# python3-numpy, installed by scripts/setup), not whatever python3 comes
# first on PATH: that is the interpreter a user's evo runs on.
source "$TS_LIB_SH"
PY=/usr/bin/python3
CHECK="$TS_SOURCE/tests/tools/evo_formats_check.py"
"$PY" -c 'import numpy' 2>/dev/null || { echo "FAIL: $PY has no numpy (scripts/setup installs python3-numpy)" >&2; exit 1; }

# The checker itself must refuse what evo refuses: 7 columns, time going
# back, a quaternion that is not unit, a PLY without normals.
printf '0 1 2 3 0 0 0 1\n1 1 2 3 0 0 0\n' >"$WORK/cols.tum"
printf '0 1 2 3 0 0 0 1\n0 1 2 3 0 0 0 1\n' >"$WORK/time.tum"
printf '0 1 2 3 0 0 0 1\n1 1 2 3 0 0 0 1.01\n' >"$WORK/quat.tum"
for bad in cols time quat; do
  "$PY" "$CHECK" tum "$WORK/$bad.tum" >/dev/null && fail "the checker accepted $bad.tum"
done
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$WORK/plain.ply"
"$PY" "$CHECK" ply "$WORK/plain.ply" >/dev/null && fail "the checker accepted a PLY without normals"

# A generated scene, its floor field, a robot path from the start pose.
"$TS_BIN/scene-gen" -q --preset small --seed 3 --mesh-format ply -o "$WORK/scene" >/dev/null || fail "scene-gen failed"
MAP="$WORK/scene/floor.yaml"
"$TS_BIN/field-build" -q "$MAP" -o "$WORK/key.tfield" >/dev/null || fail "field-build failed"
"$TS_BIN/field-interp" -q "$WORK/key.tfield" "$WORK/key.tfield" -o "$WORK/seq.tfield" >/dev/null || fail "field-interp failed"
"$TS_BIN/path-advect" -q "$WORK/seq.tfield" --map "$MAP" --pose 2.325,1.475,0 -o "$WORK/path.tum" >/dev/null || fail "path-advect failed"
"$PY" "$CHECK" tum "$WORK/path.tum" || fail "path.tum is not a trajectory evo reads"
# Column order: the first pose is the start (x y in columns 2 and 3), the
# base is on the floor (z, column 4, is 0) and turns about +z only (qx qy,
# columns 5 and 6, are 0; qw, last, carries the rest of the unit norm).
awk '!/^#/ && !n++ { exit !($2 == 2.325 && $3 == 1.475 && $4 == 0 && $5 == 0 && $6 == 0 && $8 > 0) }' "$WORK/path.tum" ||
  fail "path.tum's first pose is not '2.325 1.475 0 0 0 qz qw': $(grep -v '^#' "$WORK/path.tum" | head -1)"

# Simulated scans along a short camera sweep at the start (camera z forward,
# looking along +x, then +y), a map of them, and the camera trajectory
# traj-opt plans under the path in that map.
cat >"$WORK/sweep.tum" <<'TUM'
0.0 2.325 1.475 1.0 -0.5 0.5 -0.5 0.5
1.0 2.325 1.475 1.0 -0.707106781 0 0 0.707106781
TUM
"$TS_BIN/scan-sim" --scene "$WORK/scene" --trajectory "$WORK/sweep.tum" --no-noise -o "$WORK/scans" >/dev/null || fail "scan-sim failed"
"$PY" "$CHECK" tum "$WORK/scans/groundtruth.txt" || fail "scan-sim's groundtruth.txt is not a trajectory evo reads"
"$TS_BIN/map-build" -q "$WORK/scans" -o "$WORK/map.ot" >/dev/null || fail "map-build failed"
"$TS_BIN/traj-opt" -q "$WORK/path.tum" --map "$WORK/map.ot" --ray-columns 16 --ray-rows 12 -o "$WORK/camera.tum" >/dev/null || fail "traj-opt failed"
"$PY" "$CHECK" tum "$WORK/camera.tum" || fail "camera.tum is not a trajectory evo reads"
# The camera rides above the floor: tz (column 4) between 0.3 and 2 m.
awk '!/^#/ { if (!($4 > 0.3 && $4 < 2.0)) bad = 1; n++ } END { exit (bad || n < 2) }' "$WORK/camera.tum" ||
  fail "camera.tum's column 4 is not a camera height"

# Meshes: the scene's PLY and the TSDF mesh of the real ICL-NUIM frames.
"$PY" "$CHECK" ply "$WORK/scene/scene.ply" || fail "scene.ply has no valid normals"
"$TS_BIN/recon-fuse" -q "$TS_DATA/real/icl_nuim_5" --camera icl-nuim --voxel-size 0.04 --truncation 0.12 -o "$WORK/mesh.ply" >/dev/null ||
  fail "recon-fuse failed"
"$PY" "$CHECK" ply "$WORK/mesh.ply" || fail "recon-fuse's mesh.ply has no valid normals"
finish
