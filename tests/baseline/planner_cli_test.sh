#!/usr/bin/env bash
# explore --planner: a name not in the list is a usage error (exit 2, no
# run folder); short frontier, harmonic, potential and nbv runs record
# their planner in run.json and the JSON summary, and a tensor run (the
# default) says tensor.
source "$TS_LIB_SH"
T=explore
OUT="$WORK/run"

"$TS_BIN/$T" --help >"$WORK/help.txt" 2>&1 || fail "--help exit $?"
grep -q -- "--planner" "$WORK/help.txt" || fail "--help lacks --planner"
expect_error $T 2 "$OUT" -- --planner straight -o "$OUT"

"$TS_BIN/$T" -q --planner frontier --preset small --scene-seed 1 \
  --max-steps 2 -o "$WORK/f" >"$WORK/f.json" || fail "frontier run exit $?"
[ "$(jq -r .planner "$WORK/f/run.json")" = frontier ] || fail "run.json planner"
[ "$(jq -r .planner "$WORK/f.json")" = frontier ] || fail "summary planner"
jq -e '.planner_counters.goals >= 1' "$WORK/f.json" >/dev/null ||
  fail "no frontier goal chosen"
jq -e '.motion.modes.frontier.sub_steps >= 1' "$WORK/f.json" >/dev/null ||
  fail "no frontier motion counted"
"$TS_BIN/$T" -q --planner harmonic --preset small --scene-seed 1 \
  --max-steps 2 -o "$WORK/h" >"$WORK/h.json" || fail "harmonic run exit $?"
[ "$(jq -r .planner "$WORK/h/run.json")" = harmonic ] || fail "run.json planner"
jq -e '.planner_counters.solves >= 1' "$WORK/h.json" >/dev/null ||
  fail "no potential solved"
jq -e '.motion.modes.field.metres > 0' "$WORK/h.json" >/dev/null ||
  fail "no harmonic motion counted"
"$TS_BIN/$T" -q --planner potential --preset small --scene-seed 1 \
  --max-steps 2 -o "$WORK/p" >"$WORK/p.json" || fail "potential run exit $?"
[ "$(jq -r .planner "$WORK/p/run.json")" = potential ] || fail "run.json planner"
jq -e '.planner_counters | has("escapes")' "$WORK/p.json" >/dev/null ||
  fail "escapes not counted"
"$TS_BIN/$T" -q --planner nbv --preset small --scene-seed 1 \
  --max-steps 2 -o "$WORK/n" >"$WORK/n.json" || fail "nbv run exit $?"
[ "$(jq -r .planner "$WORK/n/run.json")" = nbv ] || fail "run.json planner"
jq -e '.planner_counters.trees >= 1 and .planner_counters.nodes >= 40' \
  "$WORK/n.json" >/dev/null || fail "no nbv tree grown"
jq -e '.motion.modes.frontier.metres > 0' "$WORK/n.json" >/dev/null ||
  fail "no nbv motion counted"
"$TS_BIN/$T" -q --preset small --scene-seed 1 --max-steps 1 -o "$WORK/t" \
  >"$WORK/t.json" || fail "tensor run exit $?"
[ "$(jq -r .planner "$WORK/t.json")" = tensor ] || fail "default planner"
jq -e '.planner_counters == {}' "$WORK/t.json" >/dev/null ||
  fail "tensor has planner counters"
finish
