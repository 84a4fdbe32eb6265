#!/usr/bin/env bash
# Exits pipelines can trust (issue 15, item 3): explore stopped by SIGINT
# (Ctrl-C) or SIGTERM (kill, timeout, a batch scheduler) finishes the step in
# progress, writes a consistent run folder and step log marked
# "interrupted", and exits 128 + the signal number (130, 143), so that make
# stops. The replay Makefile refuses the log of an interrupted run, and the
# benchmark script (bench/loop_table.sh) does not reuse its folder.
source "$TS_LIB_SH"
# A light scan and camera load keeps the test short (the stages are the same).
LIGHT="--scan-rate 2 --map-stride 8 --fuse-every 4 --traj-samples 5 --traj-candidates 5"

# interrupt NAME SIGNAL: runs explore into $WORK/NAME (step log
# $WORK/NAME.log), sends SIGNAL once time step 1 has begun, and sets
# $status to its exit status.
interrupt() {
  local name=$1 sig=$2 pid
  "$TS_BIN/explore" --preset small --max-steps 50 $LIGHT \
    --log-steps "$WORK/$name.log" -o "$WORK/$name" \
    >"$WORK/$name.json" 2>"$WORK/$name.err" &
  pid=$!
  for _ in $(seq 1 600); do
    grep -q "time step 1/" "$WORK/$name.err" && break
    sleep 0.2
  done
  kill -"$sig" $pid
  wait $pid; status=$?
}

# check_run NAME: the folder is complete and says it was interrupted.
check_run() {
  local run="$WORK/$1" f steps rows
  jq -e '.stop_reason == "interrupted" and .steps >= 1 and .steps < 50' \
    "$run/run.json" >/dev/null || fail "$1: run.json: $(cat "$run/run.json")"
  jq -e '.stop_reason == "interrupted"' "$WORK/$1.json" >/dev/null ||
    fail "$1: the summary on stdout: $(cat "$WORK/$1.json")"
  for f in map.ot path.tum camera.tum timeline.csv metrics.json summary.png \
           coverage.png mesh.ply; do
    [ -s "$run/$f" ] || fail "$1: the interrupted run lacks $f"
  done
  steps=$(jq .steps "$run/run.json")
  rows=$(grep -c '^[0-9]' "$run/timeline.csv")
  [ "$rows" -eq "$steps" ] || fail "$1: timeline has $rows rows for $steps steps"
  grep -q '^INTERRUPTED := 1$' "$WORK/$1.log/steps.mk" ||
    fail "$1: steps.mk lacks INTERRUPTED := 1"
  # Nothing temporary is left beside the folders.
  if ls -a "$WORK" | grep -q '\.tmp\.'; then fail "$1: left $(ls -a "$WORK" | grep '\.tmp\.')"; fi
}

interrupt int INT
[ "$status" -eq 130 ] || fail "SIGINT: explore exited $status, expected 130: $(tail -2 "$WORK/int.err")"
check_run int
pass "SIGINT -> exit $status, $(jq .steps "$WORK/int/run.json") steps, run.json interrupted"

interrupt term TERM
[ "$status" -eq 143 ] || fail "SIGTERM: explore exited $status, expected 143: $(tail -2 "$WORK/term.err")"
check_run term
pass "SIGTERM -> exit $status, $(jq .steps "$WORK/term/run.json") steps, run.json interrupted"

# A complete run says INTERRUPTED := 0 and exits 0.
"$TS_BIN/explore" --preset small --max-steps 1 $LIGHT --log-steps "$WORK/done.log" \
  -o "$WORK/done" >/dev/null 2>"$WORK/done.err" || fail "explore --max-steps 1: exit $?"
grep -q '^INTERRUPTED := 0$' "$WORK/done.log/steps.mk" || fail "complete run: steps.mk lacks INTERRUPTED := 0"

# The replay Makefile fails on the interrupted log before running anything,
# naming the reason; ALLOW_INTERRUPTED=1 lets it through (dry run).
if make -s -f "$TS_SOURCE/examples/replay/Makefile" LOG="$WORK/int.log" \
     OUT="$WORK/replay" BIN="$TS_BIN" >"$WORK/make.out" 2>&1; then
  fail "make replayed an interrupted run"
else
  grep -q "interrupted explore run" "$WORK/make.out" || fail "make: $(cat "$WORK/make.out")"
  [ ! -e "$WORK/replay" ] || fail "make on an interrupted log made $WORK/replay"
  pass "replay Makefile refuses the interrupted log: $(head -1 "$WORK/make.out")"
fi
make -n -f "$TS_SOURCE/examples/replay/Makefile" LOG="$WORK/int.log" OUT="$WORK/replay" \
  BIN="$TS_BIN" ALLOW_INTERRUPTED=1 >/dev/null 2>&1 || fail "make ALLOW_INTERRUPTED=1 -n"
make -n -f "$TS_SOURCE/examples/replay/Makefile" LOG="$WORK/done.log" OUT="$WORK/replay" \
  BIN="$TS_BIN" >/dev/null 2>&1 || fail "make -n on a complete log"

# A Makefile that runs explore stops when explore is interrupted (make
# itself is not signalled here: a batch job's SIGTERM to the tool alone).
# The recipe records its shell's pid, which exec hands on to explore.
cat >"$WORK/sweep.mk" <<EOF
$WORK/sweep/run.json:
	echo \$\$\$\$ >"$WORK/sweep.pid"; exec "$TS_BIN/explore" --preset small --max-steps 50 $LIGHT -o \$(@D) 2>"$WORK/sweep.err"
EOF
make -f "$WORK/sweep.mk" >/dev/null 2>"$WORK/make2.err" &
mpid=$!
started=0
for _ in $(seq 1 600); do
  if grep -q "time step 1/" "$WORK/sweep.err" 2>/dev/null; then started=1; break; fi
  sleep 0.2
done
[ "$started" -eq 1 ] || fail "the sweep's explore did not start"
kill -TERM "$(cat "$WORK/sweep.pid")"
wait $mpid; mstatus=$?
[ "$mstatus" -ne 0 ] || fail "make took the interrupted explore as built (exit 0)"
grep -q "Error 143" "$WORK/make2.err" || fail "make: $(cat "$WORK/make2.err")"
pass "a make recipe running explore fails on SIGTERM (make exit $mstatus: $(grep -o 'Error 143' "$WORK/make2.err"))"
finish
