#!/usr/bin/env bash
# Fig. 13 (bottom row) for one logged tensor run: the topological conformity
# of the tensor (TF), potential (PF) and gradient (GF) fields of the same
# partial floor maps, at several levels of scene completeness, to the
# medial axis of the ground-truth floor (topo-conformity, Bai & Latecki's
# skeleton path similarity; design.md §6).
#
#   bench/conformity.sh BIN STEPS TIMELINE TRUTH.yaml LEVELS SCENE SEED OUT.csv
#
# BIN       the tools' folder (build/bin)
# STEPS     the run's step log (explore --log-steps)
# TIMELINE  the run's timeline.csv
# TRUTH     the scene's ground-truth floor map (scene-gen's floor.yaml)
# LEVELS    completeness levels, comma-separated fractions of the run's
#           final strict coverage, e.g. 0.3,0.6,1
# SCENE, SEED  copied into the rows
#
# The partial map of level L is the floor projection the explorer itself
# used: step_<t+1>/floor.yaml, where t is the first time step after which
# the strict coverage (timeline.csv) reached L x the final coverage (the
# map at the start of step t + 1 holds step t's scans); the last logged
# step's map when t + 1 was not logged; level 1 is always the last logged
# step's map (the state in which the run stopped) with the final coverage.
# Each field is built by field-build --kind tensor|potential|gradient with
# the run's own field-build and topo-extract stage flags (steps.mk), on
# the same map, so only the kind of field differs. One row per (level, kind):
#   scene,seed,level,step,coverage,kind,similarity,skeleton_end_points,
#   medial_axis_end_points
# Written to a temporary file beside OUT and renamed into place.
set -euo pipefail
if [ $# -ne 8 ]; then
  echo "conformity: usage: bench/conformity.sh BIN STEPS TIMELINE TRUTH.yaml LEVELS SCENE SEED OUT.csv" >&2
  exit 2
fi
bin=$1 steps=$2 timeline=$3 truth=$4 levels=$5 scene=$6 seed=$7 out=$8
for f in "$steps/steps.mk" "$timeline" "$truth"; do
  if [ ! -f "$f" ]; then
    echo "conformity: error: $f: not found" >&2
    exit 1
  fi
done
flag_line() { sed -n "s/^$1 := //p" "$steps/steps.mk"; }
field_flags=$(flag_line FIELD_BUILD_STAGE_FLAGS)
topo_flags=$(flag_line TOPO_STAGE_FLAGS)
read -r -a step_dirs <<<"$(flag_line STEPS)"
if [ ${#step_dirs[@]} -eq 0 ]; then
  echo "conformity: error: $steps/steps.mk: no logged steps" >&2
  exit 1
fi
last=${step_dirs[-1]}
# The coverage column of timeline.csv (after its comment lines, the
# header), and the final coverage. awk reads the file itself: an early
# exit inside a pipe would fail the pipe (SIGPIPE under pipefail).
col=$(awk -F, '!/^#/ { for (i = 1; i <= NF; ++i) if ($i == "coverage") print i; exit }' "$timeline")
if [ -z "$col" ]; then
  echo "conformity: error: $timeline: no coverage column" >&2
  exit 1
fi
final=$(awk -F, -v c="$col" '/^#/ { next } !h { h = 1; next } { v = $c } END { print v }' "$timeline")
if [ -z "$final" ]; then
  echo "conformity: error: $timeline: no time step" >&2
  exit 1
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/conformity.XXXXXX")
trap 'rm -rf "$work"' EXIT
tmp="$work/out.csv"
echo "scene,seed,level,step,coverage,kind,similarity,skeleton_end_points,medial_axis_end_points" >"$tmp"
IFS=, read -r -a level_list <<<"$levels"
for level in "${level_list[@]}"; do
  # First step t with coverage >= level x final: its row and step number.
  pick=$(awk -F, -v c="$col" -v goal="$level" -v fin="$final" \
    '/^#/ { next } !h { h = 1; next } $c + 0 >= goal * fin - 1e-12 { print $1 "," $c; exit }' "$timeline")
  if [ -z "$pick" ]; then
    echo "conformity: error: $timeline: coverage never reaches $level of $final" >&2
    exit 1
  fi
  t=${pick%%,*}
  coverage=${pick#*,}
  dir=$(printf 'step_%03d' $((t + 1)))
  if [ ! -f "$steps/$dir/floor.yaml" ]; then dir=$last; fi
  # Level 1: the state the run stopped in (coverage may dip below its
  # final value on the way, as depth noise clears voxels).
  if awk -v l="$level" 'BEGIN { exit !(l >= 1) }'; then
    dir=$last
    coverage=$final
  fi
  map="$steps/$dir/floor.yaml"
  for kind in tensor potential gradient; do
    ext=vfield
    if [ "$kind" = tensor ]; then ext=tfield; fi
    # shellcheck disable=SC2086
    "$bin/field-build" -q --kind "$kind" $field_flags "$map" -o "$work/f.$ext" >/dev/null
    # shellcheck disable=SC2086
    "$bin/topo-extract" -q $topo_flags "$work/f.$ext" --map "$map" -o "$work/topo.json" >/dev/null
    "$bin/topo-conformity" -q "$work/topo.json" --map "$truth" -o "$work/c.json" >/dev/null
    row=$(jq -r '"\(.similarity),\(.skeleton.end_points),\(.medial_axis.end_points)"' "$work/c.json")
    echo "$scene,$seed,$level,${dir#step_},$coverage,$kind,$row" >>"$tmp"
  done
done
mv "$tmp" "$out.tmp.$$"
mv "$out.tmp.$$" "$out"
