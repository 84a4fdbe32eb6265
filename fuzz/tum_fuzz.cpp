// libFuzzer harness: TUM trajectories (fuzz/fuzz_support.h).
#include "io/tum_trajectory.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_tum(in, src))
