#!/usr/bin/env bash
# The replay pipeline: explore --log-steps on a small scene for a few time
# steps, then examples/replay/Makefile rebuilds every logged step from the
# logged scans with the individual tools (make -j2), and compare.sh asserts
# that every replayed file equals the logged one byte for byte apart from
# the provenance (which names the tool that wrote it). Also: the step log's
# layout. (Interrupted runs and the Makefile: interrupt_test.sh.)
source "$TS_LIB_SH"
LOG="$WORK/log"
# A light scan and camera load keeps the test short (the stages are the same).
LIGHT="--scan-rate 2 --map-stride 8 --fuse-every 4 --traj-samples 5 --traj-candidates 5"
# Seven steps: small seed 2 has field, routed and skeleton-routing
# sub-steps in them (MODE_* and SKELETON_* in steps.mk).
"$TS_BIN/explore" --preset small --scene-seed 2 --max-steps 7 $LIGHT --log-steps "$LOG" \
  -o "$WORK/run" >"$WORK/summary.json" 2>"$WORK/explore.err" ||
  fail "explore: $(cat "$WORK/explore.err")"
for f in steps.mk scans/depth.txt initial/path.tum step_000/map.ot \
         step_000/floor.yaml step_000/key.tfield step_000/seq.tfield \
         step_000/topo.json step_000/route_5.json step_000/path_5.tum \
         step_000/path.tum step_000/camera.tum step_001/scans.tum; do
  [ -s "$LOG/$f" ] || fail "the step log lacks $f"
done
grep -q '^STEPS := step_000 step_001 step_002 step_003 step_004 step_005 step_006$' "$LOG/steps.mk" ||
  fail "steps.mk: $(grep STEPS "$LOG/steps.mk")"
# The new routing is in the log, so the replay below covers it.
grep -q '^SKELETON_step_00[0-9]_[0-9] := 1$' "$LOG/steps.mk" || fail "no skeleton routing in the logged run"
grep -q '^MODE_step_00[0-9]_[0-9] := routed$' "$LOG/steps.mk" || fail "no routed sub-step in the logged run"
make -s -f "$TS_SOURCE/examples/replay/Makefile" LOG="$LOG" OUT="$WORK/replay" \
  BIN="$TS_BIN" -j2 >"$WORK/make.out" 2>&1 || fail "make: $(tail -5 "$WORK/make.out")"
n=$(cd "$WORK/replay" && find . -type f | wc -l)
[ "$n" -ge 50 ] || fail "the replay made only $n files"
if "$TS_SOURCE/examples/replay/compare.sh" "$LOG" "$WORK/replay" >"$WORK/compare.out"; then
  pass "replay: $(tail -1 "$WORK/compare.out")"
else
  fail "replay: $(cat "$WORK/compare.out")"
fi
# The comparison can fail: a changed parameter changes the replayed file.
make -s -f "$TS_SOURCE/examples/replay/Makefile" LOG="$LOG" OUT="$WORK/replay2" \
  BIN="$TS_BIN" "$WORK/replay2/step_000/key_raw.tfield" FIELD_BUILD_FLAGS="--ds 0.3" \
  >/dev/null 2>&1 || fail "make with --ds 0.3"
cmp -s <(grep -av PROVENANCE "$LOG/step_000/key_raw.tfield") \
  <(grep -av PROVENANCE "$WORK/replay2/step_000/key_raw.tfield") &&
  fail "field-build --ds 0.3 gave the logged key frame"

# A fixed camera (--fixed-camera, Fetch's ready pose): steps.mk carries the
# start zone (START_ZONE, path-advect --start-zone) and the replay of its
# paths reproduces the logged ones.
FLOG="$WORK/flog"
"$TS_BIN/explore" --preset small --scene-seed 2 --max-steps 3 $LIGHT --fixed-camera \
  --log-steps "$FLOG" -o "$WORK/frun" >/dev/null 2>"$WORK/fexplore.err" ||
  fail "explore --fixed-camera: $(cat "$WORK/fexplore.err")"
grep -q '^START_ZONE := [-0-9.]*,[-0-9.]*,1\.83' "$FLOG/steps.mk" ||
  fail "steps.mk: $(grep START_ZONE "$FLOG/steps.mk")"
grep -q '^FIXED_CAMERA := 1$' "$FLOG/steps.mk" || fail "steps.mk: no FIXED_CAMERA := 1"
make -s -f "$TS_SOURCE/examples/replay/Makefile" LOG="$FLOG" OUT="$WORK/freplay" \
  BIN="$TS_BIN" -j2 >"$WORK/fmake.out" 2>&1 || fail "make (fixed camera): $(tail -5 "$WORK/fmake.out")"
if "$TS_SOURCE/examples/replay/compare.sh" "$FLOG" "$WORK/freplay" >"$WORK/fcompare.out"; then
  pass "replay with a fixed camera: $(tail -1 "$WORK/fcompare.out")"
else
  fail "replay with a fixed camera: $(cat "$WORK/fcompare.out")"
fi

# Stage flags given to explore (one of each group, apps/common/stage_options.h)
# reach steps.mk as the stage tools take them, and the replay uses them:
# without that, the replay would run the tools with their defaults.
SLOG="$WORK/slog"
"$TS_BIN/explore" --preset small --scene-seed 2 --max-steps 3 $LIGHT \
  --ds 0.35 --no-repair --merge-radius 2 --corner-angle 80 --octree-prob-hit 0.75 \
  --interp-omega-t 3 --advect-wall-clearance 0.35 --traj-omega-v 2 \
  --log-steps "$SLOG" -o "$WORK/srun" >/dev/null 2>"$WORK/sexplore.err" ||
  fail "explore with stage flags: $(cat "$WORK/sexplore.err")"
for want in 'MAP_BUILD_STAGE_FLAGS := --octree-prob-hit 0.75' \
            'FIELD_BUILD_STAGE_FLAGS := --ds 0.35' \
            'SIMPLIFY_STAGE_FLAGS := --corner-angle 80 --merge-radius 2' \
            'INTERP_STAGE_FLAGS := --interp-omega-t 3' \
            'TOPO_STAGE_FLAGS := --no-repair --merge-radius 2' \
            'ADVECT_STAGE_FLAGS := --advect-wall-clearance 0.35' \
            'TRAJ_STAGE_FLAGS := --traj-samples 5 --traj-candidates 5 --traj-omega-v 2'; do
  grep -qxF "$want" "$SLOG/steps.mk" || fail "steps.mk lacks '$want': $(grep "^${want%% :=*}" "$SLOG/steps.mk")"
done
make -s -f "$TS_SOURCE/examples/replay/Makefile" LOG="$SLOG" OUT="$WORK/sreplay" \
  BIN="$TS_BIN" -j2 >"$WORK/smake.out" 2>&1 || fail "make (stage flags): $(tail -5 "$WORK/smake.out")"
if "$TS_SOURCE/examples/replay/compare.sh" "$SLOG" "$WORK/sreplay" >"$WORK/scompare.out"; then
  pass "replay with explore's stage flags: $(tail -1 "$WORK/scompare.out")"
else
  fail "replay with explore's stage flags: $(cat "$WORK/scompare.out")"
fi

finish
