#!/usr/bin/env bash
# scan-sim command line: --help/--version/--print-config, usage errors
# (exit 2) and run-time errors (exit 1): one "scan-sim: error: ..." line on
# stderr, no output folder and no temporary folder left behind; --force
# replaces only a scan folder.
source "$TS_LIB_SH"
T=scan-sim

# A 4 x 3 m room (floor and four walls, 2.5 m high) and two camera poses
# looking along +x and +y from its middle at 1 m (camera z forward).
write_room_obj "$WORK/room.obj"
cat >"$WORK/cam.tum" <<'TUM'
# timestamp tx ty tz qx qy qz qw
0.0 2 1.5 1 -0.5 0.5 -0.5 0.5
1.0 2 1.5 1 -0.707106781 0 0 0.707106781
TUM
OK=(--scene "$WORK/room.obj" --trajectory "$WORK/cam.tum")

"$TS_BIN/$T" --help >"$WORK/help.txt" 2>&1 || fail "--help exit $?"
for opt in --scene --trajectory --camera --rate --no-noise --seed --force; do
  grep -q -- "$opt" "$WORK/help.txt" || fail "--help lacks $opt"
done
"$TS_BIN/$T" --version | grep -q "^scan-sim (tensorscan) [0-9]" || fail "--version"
"$TS_BIN/$T" "${OK[@]}" -o "$WORK/cfg" --print-config | grep -q "^camera" || fail "--print-config"
[ -e "$WORK/cfg" ] && fail "--print-config wrote the output"

# Usage errors.
expect_error $T 2 "$WORK/s" -- --trajectory "$WORK/cam.tum" -o "$WORK/s"
expect_error $T 2 "$WORK/s" -- --scene "$WORK/room.obj" -o "$WORK/s"
expect_error $T 2 "$WORK/s" -- "${OK[@]}"
expect_error $T 2 "$WORK/s" -- "${OK[@]}" -o "$WORK/s" --rate -1
expect_error $T 2 "$WORK/s" -- "${OK[@]}" -o "$WORK/s" --rate 2000
expect_error $T 2 "$WORK/s" -- "${OK[@]}" -o "$WORK/s" --rate fast
expect_error $T 2 "$WORK/s" -- "${OK[@]}" -o "$WORK/s" --seed -3

# Meshes that cannot be used.
expect_error $T 1 "$WORK/s" -- --scene "$WORK/missing.obj" --trajectory "$WORK/cam.tum" -o "$WORK/s"
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2 3\n' >"$WORK/lines.obj"
expect_error $T 1 "$WORK/s" -- --scene "$WORK/lines.obj" --trajectory "$WORK/cam.tum" -o "$WORK/s"
: >"$WORK/empty.obj"
expect_error $T 1 "$WORK/s" -- --scene "$WORK/empty.obj" --trajectory "$WORK/cam.tum" -o "$WORK/s"
mkdir "$WORK/noscene"
expect_error $T 1 "$WORK/s" -- --scene "$WORK/noscene" --trajectory "$WORK/cam.tum" -o "$WORK/s"

# Trajectories that cannot be used.
printf '# no poses\n' >"$WORK/empty.tum"
expect_error $T 1 "$WORK/s" -- --scene "$WORK/room.obj" --trajectory "$WORK/empty.tum" -o "$WORK/s"
printf '0.0 2 1.5 1 -0.5 0.5 -0.5\n' >"$WORK/short.tum"
expect_error $T 1 "$WORK/s" -- --scene "$WORK/room.obj" --trajectory "$WORK/short.tum" -o "$WORK/s"
printf '1.0 2 1.5 1 0 0 0 1\n0.5 2 1.5 1 0 0 0 1\n' >"$WORK/back.tum"
expect_error $T 1 "$WORK/s" -- --scene "$WORK/room.obj" --trajectory "$WORK/back.tum" -o "$WORK/s"
expect_error $T 1 "$WORK/s" -- --scene "$WORK/room.obj" --trajectory "$WORK/none.tum" -o "$WORK/s"

# Camera profiles that cannot be used.
jq 'del(.max_range)' "$TS_SOURCE/data/cameras/kinect-v1.json" >"$WORK/nomax.json"
expect_error $T 1 "$WORK/s" -- "${OK[@]}" --camera "$WORK/nomax.json" -o "$WORK/s"
grep -q "'max_range'" "$WORK/stderr.txt" || fail "the error does not name max_range"
jq 'del(.noise.b)' "$TS_SOURCE/data/cameras/kinect-v1.json" >"$WORK/nob.json"
expect_error $T 1 "$WORK/s" -- "${OK[@]}" --camera "$WORK/nob.json" -o "$WORK/s"
grep -q "'noise.b'" "$WORK/stderr.txt" || fail "the error does not name noise.b"
expect_error $T 1 "$WORK/s" -- "${OK[@]}" --camera kinect-v7 -o "$WORK/s"

# Outputs that cannot be written.
expect_error $T 1 "$WORK/nodir/s" -- "${OK[@]}" -o "$WORK/nodir/s"
mkdir "$WORK/keep" && echo data >"$WORK/keep/notes.txt"
expect_error $T 1 "" -- "${OK[@]}" -o "$WORK/keep" --force
[ "$(cat "$WORK/keep/notes.txt")" = data ] || fail "--force touched a non-scan folder"

# A successful run: one JSON object, the TUM RGB-D files, nothing else.
"$TS_BIN/$T" -q "${OK[@]}" --rate 4 -o "$WORK/s" >"$WORK/ok.json" 2>"$WORK/ok.err" || fail "run failed: $(cat "$WORK/ok.err")"
[ -s "$WORK/ok.err" ] && fail "-q run wrote to stderr: $(cat "$WORK/ok.err")"
[ "$(jq .frames "$WORK/ok.json")" = 5 ] || fail "frames $(jq .frames "$WORK/ok.json")"
[ "$(ls -A "$WORK/s" | tr '\n' ' ')" = "depth depth.txt groundtruth.txt intrinsics.json " ] || fail "outputs: $(ls -A "$WORK/s")"
[ "$(ls "$WORK/s/depth" | wc -l)" -eq 5 ] || fail "depth images: $(ls "$WORK/s/depth")"
ls -a "$WORK" | grep -q '\.tmp\.' && fail "a temporary folder was left"
# The folder is a scan folder for the toolkit.
[ "$(jq -r .layout "$("$TS_BIN/info" "$WORK/s" >"$WORK/info.json"; echo "$WORK/info.json")")" = tum-rgbd ] || fail "info: $(cat "$WORK/info.json")"
[ "$(jq .frames_with_pose "$WORK/info.json")" = 5 ] || fail "info: $(cat "$WORK/info.json")"

# It exists now: refused without --force (and left as it was), replaced with.
cp -r "$WORK/s" "$WORK/s.before"
expect_error $T 1 "" -- "${OK[@]}" -o "$WORK/s"
diff -r "$WORK/s" "$WORK/s.before" >/dev/null || fail "a refused run changed the folder"
"$TS_BIN/$T" -q "${OK[@]}" -o "$WORK/s" --force >"$WORK/force.json" || fail "--force run failed"
[ "$(jq .frames "$WORK/force.json")" = 2 ] || fail "--force frames $(jq .frames "$WORK/force.json")"
[ "$(ls "$WORK/s/depth" | wc -l)" -eq 2 ] || fail "--force left old frames: $(ls "$WORK/s/depth")"
finish
