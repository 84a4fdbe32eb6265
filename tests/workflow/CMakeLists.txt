# The benchmark workflow (issue 16): scripts/bench quick end to end, and the
# same set through a one-node Slurm cluster on localhost. Each takes about
# 5 min (the Slurm test 10: it also runs the local reference) on this
# 2-core machine, so both carry the label `loop` (scripts/test leaves them
# out; run them with `ctest -L workflow`) and `workflow`.
foreach(t quick slurm)
  add_test(NAME workflow/${t}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.sh)
  set_tests_properties(workflow/${t} PROPERTIES
    ENVIRONMENT "TS_BIN=${PROJECT_BINARY_DIR}/bin;TS_SOURCE=${PROJECT_SOURCE_DIR};TS_LIB_SH=${PROJECT_SOURCE_DIR}/tests/e2e/lib.sh"
    LABELS "loop;workflow" TIMEOUT 2400 SKIP_RETURN_CODE 77)
endforeach()
# bench/conformity.sh (Fig. 13's sweep) on a 3-step logged run, in CI.
ts_shell_test(workflow conformity_test.sh)
