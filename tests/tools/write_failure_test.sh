#!/usr/bin/env bash
# No partial state (issue 15, item 4): an output that cannot be written, in
# a read-only folder or on a full disk (a file size limit, ulimit -f), gives
# exit 1, one line "tool: error: <file>: <what>" on stderr, no output and no
# temporary file or folder left behind; an existing output stays as it was.
# For the tools writing big outputs (map-build, field-build, recon-fuse,
# scan-sim) and explore's run folder.
source "$TS_LIB_SH"

# A 4 x 3 m room (floor and four walls, 2.5 m high) and four camera poses
# at its middle, 1 m up, looking along +x, +y, -x, -y (camera z forward).
write_room_obj "$WORK/room.obj"
cat >"$WORK/cam.tum" <<'TUM'
# timestamp tx ty tz qx qy qz qw
0.0 2 1.5 1 -0.5 0.5 -0.5 0.5
1.0 2 1.5 1 -0.707106781 0 0 0.707106781
2.0 2 1.5 1 -0.5 -0.5 0.5 0.5
3.0 2 1.5 1 0 -0.707106781 0.707106781 0
TUM
# The inputs, made the normal way.
"$TS_BIN/scan-sim" -q --scene "$WORK/room.obj" --trajectory "$WORK/cam.tum" \
  -o "$WORK/scans" >/dev/null || fail "scan-sim"
"$TS_BIN/map-build" -q "$WORK/scans" -o "$WORK/map.ot" >/dev/null || fail "map-build"
"$TS_BIN/map-project" -q "$WORK/map.ot" -o "$WORK/floor.yaml" >/dev/null || fail "map-project"
"$TS_BIN/field-build" -q "$WORK/floor.yaml" -o "$WORK/key.tfield" >/dev/null || fail "field-build"
"$TS_BIN/recon-fuse" -q "$WORK/scans" -o "$WORK/mesh.ply" >/dev/null || fail "recon-fuse"
for f in scans/depth.txt map.ot key.tfield mesh.ply; do
  [ -s "$WORK/$f" ] || fail "no $f"
done
# Every output must exceed the 16 KiB limit of FULL_DISK to test it.
for f in map.ot key.tfield mesh.ply; do
  size=$(stat -c %s "$WORK/$f")
  [ "$size" -gt 16384 ] || fail "$f has only $size bytes: the full-disk case would not fill it"
done

# expect_write_error: expect_error, and the message names the output the
# user gave, not a temporary file or folder.
expect_write_error() {
  expect_error "$@"
  if grep -q '\.tmp\.' "$WORK/stderr.txt"; then fail "$1 names a temporary path: $(cat "$WORK/stderr.txt")"; fi
}

# failing_writes DIR: every tool writes into DIR, where writes fail.
failing_writes() {
  local d=$1
  expect_write_error map-build 1 "$d/map.ot" -- -q "$WORK/scans" -o "$d/map.ot"
  expect_write_error field-build 1 "$d/key.tfield" -- -q "$WORK/floor.yaml" -o "$d/key.tfield"
  expect_write_error recon-fuse 1 "$d/mesh.ply" -- -q "$WORK/scans" -o "$d/mesh.ply"
  expect_write_error scan-sim 1 "$d/scans" -- -q --scene "$WORK/room.obj" \
    --trajectory "$WORK/cam.tum" -o "$d/scans"
  expect_write_error explore 1 "$d/run" -- -q --preset small --max-steps 1 \
    --scan-rate 2 --map-stride 8 --fuse-every 4 --traj-samples 5 \
    --traj-candidates 5 -o "$d/run"
  # Nothing at all was left in DIR (expect_error checks for ".tmp.").
  [ -z "$(ls -A "$d")" ] || fail "$d holds $(ls -A "$d")"
}

# A read-only folder (as root, without the capability to override it).
mkdir "$WORK/ro"
chmod 555 "$WORK/ro"
if "${NO_DAC[@]}" touch "$WORK/ro/probe" 2>/dev/null; then
  fail "cannot make a read-only folder here (root without setpriv?)"
  rm -f "$WORK/ro/probe"
else
  WRAP=("${NO_DAC[@]}")
  failing_writes "$WORK/ro"
  grep -q "Permission denied" "$WORK/stderr.txt" || fail "read-only: $(cat "$WORK/stderr.txt")"
fi

# A full disk: writes fail with EFBIG past 16 KiB.
mkdir "$WORK/full"
WRAP=("${FULL_DISK[@]}")
failing_writes "$WORK/full"

# An existing output is kept when the new one cannot be written.
cp "$WORK/map.ot" "$WORK/full/map.ot"
expect_error map-build 1 "" -- -q "$WORK/scans" --resolution 0.04 -o "$WORK/full/map.ot"
cmp -s "$WORK/map.ot" "$WORK/full/map.ot" || fail "the failed map-build changed the old map.ot"
WRAP=()
finish
