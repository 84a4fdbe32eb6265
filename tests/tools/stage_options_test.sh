#!/usr/bin/env bash
# One spelling per option (apps/common/stage_options.h): the stage flags
# explore takes are those of field-build, topo-extract and topo-simplify,
# with the same defaults, and explore's --print-config lines for them,
# given to the stage tool as options, make the tool print the same values
# (the round trip into the stage tools).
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
finish
