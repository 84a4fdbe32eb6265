#!/usr/bin/env bash
# The loop test scenes (tests/explore/loop_test.cpp) explored with the
# default routing (skeleton) and with --transit geodesic, one markdown table
# of strict coverage, the normal-tolerance coverage, stop reason, travel,
# robot time and the motion shares (sub-steps per mode, turning seconds).
#
#   bench/loop_table.sh [OUT_DIR] [extra explore options]
#
# OUT_DIR (default out/loop_table) keeps every run folder; a run folder
# already there with a run.json is reused (delete it to run again), unless
# the run was interrupted (stop_reason "interrupted"): that one is run
# again. An interrupted explore (exit 130/143) stops the script (set -e).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/loop_table}
shift || true
extra=("$@")
bin=${TS_BIN:-build/bin}
mkdir -p "$out"
scenes=("small 1" "small 2" "small 3" "medium 7" "large 3" "house_expo")
if [ ! -d "$out/house_expo_scene" ]; then
  "$bin/scene-gen" -q --house-expo tests/data/real/house_expo/0004d52d.json \
    -o "$out/house_expo_scene" >/dev/null
fi
printf '| scene | routing | stop | coverage (strict) | coverage (normal tol.) | travel m | robot time s | field | routed | skeleton | geodesic | frontier | wait | turning s |\n'
printf '|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n'
for scene in "${scenes[@]}"; do
  read -r preset seed <<<"$scene"
  if [ "$preset" = house_expo ]; then
    args=(--scene "$out/house_expo_scene"); name=house_expo
  else
    args=(--preset "$preset" --scene-seed "$seed"); name="${preset}_$seed"
  fi
  for routing in skeleton geodesic; do
    run="$out/${name}_$routing"
    if [ ! -s "$run/run.json" ] ||
       jq -e '.stop_reason == "interrupted"' "$run/run.json" >/dev/null; then
      "$bin/explore" -q "${args[@]}" --transit "$routing" ${extra[@]+"${extra[@]}"} --force \
        -o "$run" >/dev/null
    fi
    jq -r --arg scene "$scene" --arg routing "$routing" '
      def pct: (. * 1000 | round / 10 | tostring) + " %";
      def share(m): (.motion.modes[m].sub_step_share * 1000 | round / 10 | tostring) + " %";
      "| \($scene) | \($routing) | \(.stop_reason) | \(.coverage | pct) | \(if .coverage_normal_tolerance == null then "-" else (.coverage_normal_tolerance | pct) end) | \(.travel_m * 10 | round / 10) | \(.robot_time_s) | \(share("field")) | \(share("routed")) | \(share("skeleton")) | \(share("geodesic")) | \(share("frontier")) | \(share("wait")) | \(.motion.turning_s * 10 | round / 10) |"' \
      "$run/run.json"
  done
done
