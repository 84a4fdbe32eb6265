#!/usr/bin/env bash
# scripts/bench quick end to end (about 6 min with -j2 here): 2 small
# scenes x every planner -> results.csv, results.md, figures; a second
# call finds nothing to do (Snakemake's bookkeeping), and a bad set name is
# a usage error.
source "$TS_LIB_SH"
command -v snakemake >/dev/null || { echo "SKIP: snakemake is not installed (scripts/setup)"; exit 77; }
export TS_BIN
"$TS_SOURCE/scripts/bench" nosuchset >/dev/null 2>"$WORK/err"
[ $? = 2 ] || fail "unknown set: exit status"
grep -q "^bench: error: nosuchset: unknown set" "$WORK/err" || fail "unknown set: message"

TS_BENCH_OUT="$WORK/out" "$TS_SOURCE/scripts/bench" quick -q \
  >"$WORK/log" 2>&1 || { tail -30 "$WORK/log"; fail "scripts/bench quick"; }
/usr/bin/python3 "$TS_SOURCE/tests/workflow/check_results.py" "$WORK/out" ||
  fail "results"
TS_BENCH_OUT="$WORK/out" "$TS_SOURCE/scripts/bench" quick -n \
  >"$WORK/again" 2>&1 || fail "dry run"
grep -q "Nothing to be done" "$WORK/again" || fail "a second run would redo work"
finish
