// libFuzzer harness: key-frame constraints CSV (fuzz/fuzz_support.h).
#include "io/constraints_csv.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_constraints_csv(in, src))
