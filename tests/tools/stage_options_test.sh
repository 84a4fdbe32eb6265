#!/usr/bin/env bash
# One spelling per option (apps/common/stage_options.h): the stage flags
# explore takes are those of field-build, topo-extract and topo-simplify,
# with the same defaults, and explore's --print-config lines for them,
# given to the stage tool as options, make the tool print the same values
# (the round trip into the stage tools). The prefixed groups (map-build
# --octree-, recon-fuse --tsdf-, field-interp --interp-, path-advect
# --advect-, traj-opt --traj-) likewise: the tool takes explore's prefixed
# names, and explore's values given that way come out of the tool.
source "$TS_LIB_SH"
# key=value lines of a --print-config (comments and blank lines dropped).
config() { "$@" | grep -v '^#' | grep '=' ; }
# Options that are the tool's own (files, logging, field-build's --kind), not a
# stage's.
own='^(input|output|map|gain|robot|report|constraints|kind|frame|time|medial-axis|verbose|quiet|print-config)='
config "$TS_BIN/explore" --print-config -o "$WORK/r" >"$WORK/explore_default.cfg" ||
  fail "explore --print-config"
config "$TS_BIN/explore" --print-config -o "$WORK/r" --ds 0.35 --sigma 0.9 \
  --merge-radius 2 --step 0.5 --corner-angle 60 --no-cancel --no-repair \
  --snap-tolerance 3 >"$WORK/explore.cfg" || fail "explore --print-config with stage flags"
grep -qx 'ds=0.35' "$WORK/explore.cfg" || fail "explore did not take --ds: $(grep '^ds=' "$WORK/explore.cfg")"
for tool in field-build topo-extract topo-simplify; do
  case $tool in
    field-build) args=(in.yaml -o out.tfield) ;;
    *) args=(in.tfield --map in.yaml -o out.json) ;;
  esac
  config "$TS_BIN/$tool" --print-config "${args[@]}" | grep -Ev "$own" >"$WORK/$tool.cfg" ||
    fail "$tool --print-config"
  n=$(wc -l <"$WORK/$tool.cfg")
  [ "$n" -ge 2 ] || fail "$tool: only $n stage options"
  # Every stage option of the tool exists in explore, with the same default.
  while IFS= read -r line; do
    grep -qxF "$line" "$WORK/explore_default.cfg" ||
      fail "$tool: '$line' is not explore's default ($(grep "^${line%%=*}=" "$WORK/explore_default.cfg"))"
  done <"$WORK/$tool.cfg"
  # Round trip: explore's values of the tool's options, as options.
  opts=()
  while IFS= read -r line; do
    key=${line%%=*}
    value=$(grep "^$key=" "$WORK/explore.cfg" | head -1 | cut -d= -f2-)
    case $value in
      true) opts+=("--$key") ;;
      false) ;;
      *) opts+=("--$key" "$value") ;;
    esac
  done <"$WORK/$tool.cfg"
  config "$TS_BIN/$tool" --print-config "${args[@]}" "${opts[@]}" | grep -Ev "$own" \
    >"$WORK/$tool.round.cfg" || fail "$tool with explore's values: ${opts[*]}"
  while IFS= read -r line; do
    grep -qxF "$line" "$WORK/explore.cfg" || fail "$tool round trip: '$line' differs from explore"
  done <"$WORK/$tool.round.cfg"
  pass "$tool: $n stage options, same defaults, round trip"
done
grep -qx 'ds=0.35' "$WORK/field-build.round.cfg" || fail "field-build round trip lost --ds"
grep -qx 'no-cancel=true' "$WORK/topo-simplify.round.cfg" || fail "topo-simplify round trip lost --no-cancel"
grep -qx 'no-repair=true' "$WORK/topo-extract.round.cfg" || fail "topo-extract round trip lost --no-repair"

# The prefixed groups: tool, prefix, options in the group, its arguments.
config "$TS_BIN/explore" --print-config -o "$WORK/r" --voxel 0.08 \
  --octree-prob-hit 0.75 --tsdf-voxel 0.03 --tsdf-max-depth 3.5 \
  --interp-alpha 4000 --interp-omega-t 3 --advect-dock-distance 0.6 \
  --advect-wall-clearance 0.35 --traj-samples 6 --traj-omega-v 2 \
  --traj-tangents central >"$WORK/explore_prefixed.cfg" ||
  fail "explore --print-config with prefixed stage flags"
grep -qx 'octree-resolution=0.08' "$WORK/explore_prefixed.cfg" ||
  fail "explore's older name --voxel does not set --octree-resolution"
grep -qx 'tsdf-voxel-size=0.03' "$WORK/explore_prefixed.cfg" ||
  fail "explore's older name --tsdf-voxel does not set --tsdf-voxel-size"
check_group() {
  local tool=$1 prefix=$2 want=$3
  shift 3
  config "$TS_BIN/$tool" --print-config "$@" >"$WORK/$tool.cfg" || fail "$tool --print-config"
  opts=()
  : >"$WORK/$tool.group"
  while IFS= read -r line; do
    key=${line%%=*}
    grep -q "^$prefix$key=" "$WORK/explore_default.cfg" || continue
    echo "$key" >>"$WORK/$tool.group"
    # The same default (explore's TSDF defaults are its own, coarser).
    [ "$prefix" = tsdf- ] || grep -qxF "$prefix$line" "$WORK/explore_default.cfg" ||
      fail "$tool: '$line' is not explore's default ($(grep "^$prefix$key=" "$WORK/explore_default.cfg"))"
    value=$(grep "^$prefix$key=" "$WORK/explore_prefixed.cfg" | cut -d= -f2- | tr -d '"')
    opts+=("--$prefix$key" "$value")
  done <"$WORK/$tool.cfg"
  n=$(wc -l <"$WORK/$tool.group")
  [ "$n" -eq "$want" ] || fail "$tool: $n options of explore's --$prefix group, want $want"
  config "$TS_BIN/$tool" --print-config "$@" "${opts[@]}" >"$WORK/$tool.round.cfg" ||
    fail "$tool with explore's values: ${opts[*]}"
  while IFS= read -r key; do
    got=$(grep "^$key=" "$WORK/$tool.round.cfg" | cut -d= -f2- | tr -d '"')
    exp=$(grep "^$prefix$key=" "$WORK/explore_prefixed.cfg" | cut -d= -f2- | tr -d '"')
    [ "$got" = "$exp" ] || fail "$tool round trip: $key=$got, explore --$prefix$key=$exp"
  done <"$WORK/$tool.group"
  pass "$tool: $n options as --$prefix in explore, round trip"
}
check_group map-build octree- 6 S -o o.ot
check_group recon-fuse tsdf- 4 S -o m.ply
check_group field-interp interp- 4 a b -o c
check_group path-advect advect- 7 in.tfield --map m.yaml --pose 0,0,0 -o p.tum
check_group traj-opt traj- 12 p.tum --map m.ot -o c.tum
grep -qx 'prob-hit=0.75' "$WORK/map-build.round.cfg" || fail "map-build round trip lost --prob-hit"
grep -qx 'tangents="central"' "$WORK/traj-opt.round.cfg" || fail "traj-opt round trip lost --tangents"
# A repeated stage flag takes its last value (the replay's user flags come
# after the logged ones).
config "$TS_BIN/field-build" --print-config in.yaml -o o.tfield --ds 0.3 --ds 0.4 |
  grep -qx 'ds=0.4' || fail "field-build --ds 0.3 --ds 0.4 is not --ds 0.4"
config "$TS_BIN/map-build" --print-config S -o o.ot --octree-prob-hit 0.8 --prob-hit 0.9 |
  grep -qx 'prob-hit=0.9' || fail "map-build: the last of --octree-prob-hit / --prob-hit does not win"
# Space-time flags with the linear method are a usage error in both.
"$TS_BIN/explore" -o "$WORK/r" --interp linear --interp-alpha 3 2>"$WORK/err"
[ $? -eq 2 ] && grep -q 'interp-alpha' "$WORK/err" || fail "explore --interp linear --interp-alpha: $(cat "$WORK/err")"
"$TS_BIN/field-interp" a b -o c --interp linear --omega-s 2 2>"$WORK/err"
[ $? -eq 2 ] && grep -q 'omega-s' "$WORK/err" || fail "field-interp --interp linear --omega-s: $(cat "$WORK/err")"
# Advection flags with a baseline planner would be ignored: a usage error.
"$TS_BIN/explore" -o "$WORK/r" --planner frontier --advect-dock-distance 0.6 2>"$WORK/err"
[ $? -eq 2 ] && grep -q 'advect-dock-distance: only applies to --planner tensor' "$WORK/err" ||
  fail "explore --planner frontier --advect-dock-distance: $(cat "$WORK/err")"
finish
