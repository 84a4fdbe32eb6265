#!/usr/bin/env bash
# Determinism across threads (issue 15, item 5): every tool that runs
# threads (OpenMP; TBB through Embree, Open3D and OpenCV, which the tools
# limit to OMP_NUM_THREADS too, see apps/common/tool.h) writes byte-identical
# outputs with OMP_NUM_THREADS=1 and =2. Inputs come from one short explore
# run on the small scene (its step log, with the scans, and run folder). Every output
# is written to the same path in both runs (the provenance names it) and
# moved aside before the next run. Prints one table row per tool.
source "$TS_LIB_SH"
LIGHT="--scan-rate 2 --map-stride 8 --fuse-every 4 --traj-samples 5 --traj-candidates 5"
EXPLORE=(--preset small --max-steps 2 $LIGHT)
O="$WORK/out"
mkdir "$O"

# same_across_threads OUTPUT -- tool args...: runs the tool twice, with 1
# and 2 OpenMP threads, and compares OUTPUT (a file or a folder) byte for
# byte; $O/OUTPUT.1 and $O/OUTPUT.2 are kept for further checks. OUTPUT
# "NAME/" is a folder made before each run (for outputs of several files).
same_across_threads() {
  local out_arg=$1 out=${1%/} tool=$3 n; shift 3
  for n in 1 2; do
    rm -rf "${O:?}/$out"
    [ "$out" = "$out_arg" ] || mkdir "$O/$out"
    OMP_NUM_THREADS=$n "$TS_BIN/$tool" -q "$@" >/dev/null 2>"$WORK/$tool.err" ||
      fail "$tool (OMP_NUM_THREADS=$n): $(cat "$WORK/$tool.err")"
    rm -rf "${O:?}/$out.$n"
    mv "$O/$out" "$O/$out.$n"
  done
  if diff -r -q "$O/$out.1" "$O/$out.2" >"$WORK/diff.txt"; then
    pass "| $tool | $out | $(du -sb "$O/$out.1" | cut -f1) bytes | identical |"
  else
    fail "| $tool | $out | differs: $(head -3 "$WORK/diff.txt" | tr '\n' ' ')"
  fi
}

# explore, whose run folder and step log hold everything the other tools
# read. Only the wall-clock timings may differ: run.json's wall_time_s and
# realtime_factor, every "*_ms" key of run.json and metrics.json, and
# timeline.csv's *_ms columns (9-12 and the parts, 27-41).
NO_MS='walk(if type == "object" then with_entries(select(.key | endswith("_ms") | not)) else . end)'
for n in 1 2; do
  rm -rf "$O/run" "$O/log" "$O/run.$n" "$O/log.$n"
  OMP_NUM_THREADS=$n "$TS_BIN/explore" -q "${EXPLORE[@]}" --log-steps "$O/log" \
    -o "$O/run" >/dev/null 2>"$WORK/explore.err" || fail "explore: $(cat "$WORK/explore.err")"
  mv "$O/run" "$O/run.$n"
  mv "$O/log" "$O/log.$n"
  # The copy compared: without the timings.
  cp -r "$O/run.$n" "$WORK/cmp.$n"
  jq "$NO_MS"' | del(.wall_time_s, .realtime_factor)' "$O/run.$n/run.json" >"$WORK/cmp.$n/run.json"
  jq "$NO_MS" "$O/run.$n/metrics.json" >"$WORK/cmp.$n/metrics.json"
  cut -d, -f9-12,27-41 --complement "$O/run.$n/timeline.csv" >"$WORK/cmp.$n/timeline.csv"
done
grep -v '^#' "$WORK/cmp.1/timeline.csv" | head -1 | grep -q '^step,time_s,coverage,entropy_bits,travel_m,degenerate_points,wedges,trisectors,coverage_normal,' ||
  fail "timeline.csv columns moved: $(grep -v '^#' "$WORK/cmp.1/timeline.csv" | head -1)"
for d in cmp log; do
  [ $d = cmp ] && a="$WORK/cmp.1" b="$WORK/cmp.2" || a="$O/log.1" b="$O/log.2"
  if diff -r -q "$a" "$b" >"$WORK/diff.txt"; then
    pass "| explore | ${d/cmp/run} folder ($(find "$a" -type f | wc -l) files) | $(du -sb "$a" | cut -f1) bytes | identical (timings left out) |"
  else
    fail "| explore | ${d/cmp/run} folder | differs: $(head -5 "$WORK/diff.txt" | tr '\n' ' ')"
  fi
done
R="$O/run.1" L="$O/log.1"
S="$L/step_001"

same_across_threads map.ot -- map-build "$L/scans" --stride 4 -o "$O/map.ot"
same_across_threads map.bt -- map-build "$L/scans" --stride 4 -o "$O/map.bt"
same_across_threads floor/ -- map-project "$S/map.ot" --floor auto -o "$O/floor/floor.yaml"
same_across_threads key.tfield -- field-build "$S/floor.yaml" -o "$O/key.tfield"
same_across_threads seq.tfield -- field-interp "$L/step_000/key.tfield" "$S/key.tfield" -o "$O/seq.tfield"
same_across_threads simplified.tfield -- topo-simplify "$S/key_raw.tfield" --map "$S/floor.yaml" -o "$O/simplified.tfield"
same_across_threads topo.json -- topo-extract "$S/seq.tfield" --map "$S/floor.yaml" -o "$O/topo.json"
same_across_threads topo_gain.json -- info-gain "$S/map.ot" "$S/topo_raw.json" -o "$O/topo_gain.json"
same_across_threads path.tum -- path-advect "$S/seq.tfield" --map "$S/floor.yaml" \
  --pose "$(grep '^POSE_step_001 ' "$L/steps.mk" | sed 's/.*:= //')" -o "$O/path.tum"
same_across_threads camera.tum -- traj-opt "$S/path.tum" --map "$S/map.ot" -o "$O/camera.tum"
same_across_threads scans -- scan-sim --scene "$R/scene" --trajectory "$R/camera.tum" -o "$O/scans"
same_across_threads mesh.ply -- recon-fuse "$L/scans" -o "$O/mesh.ply"
same_across_threads mesh.obj -- recon-fuse "$L/scans" -o "$O/mesh.obj"
same_across_threads metrics.json -- eval --scene "$R/scene" --run "$R" -o "$O/metrics.json"
same_across_threads field.png -- render "$S/seq.tfield" --map "$S/floor.yaml" -o "$O/field.png"

# OMP_NUM_THREADS=1 holds TBB (Embree's BVH build in scan-sim) to one thread
# too. Sampled every 20 ms: without the cap TBB's workers, once started,
# stay until exit (most samples show 2-3 threads); with it at most a
# transient one at start or exit may be caught (2 samples allowed). Not
# under AddressSanitizer (scripts/test --sanitize), whose leak check at exit
# runs a thread of its own.
if ldd "$TS_BIN/scan-sim" | grep -q libasan; then finish; fi
rm -rf "$O/scans"
OMP_NUM_THREADS=1 "$TS_BIN/scan-sim" -q --scene "$R/scene" --trajectory "$R/camera.tum" \
  -o "$O/scans" >/dev/null &
pid=$!
multi=0 samples=0
while kill -0 $pid 2>/dev/null; do
  t=$(awk '/^Threads:/ {print $2}' /proc/$pid/status 2>/dev/null)
  if [ -n "$t" ]; then
    samples=$((samples + 1))
    [ "$t" -gt 1 ] && multi=$((multi + 1))
  fi
  sleep 0.02
done
wait $pid || fail "scan-sim under OMP_NUM_THREADS=1"
[ "$multi" -le 2 ] || fail "scan-sim ran more than one thread in $multi of $samples samples with OMP_NUM_THREADS=1"
pass "scan-sim with OMP_NUM_THREADS=1: more than one thread in $multi of $samples samples"
finish
