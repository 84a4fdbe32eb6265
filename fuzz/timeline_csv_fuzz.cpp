// libFuzzer harness: explore's timeline.csv (fuzz/fuzz_support.h).
#include "io/timeline_csv.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_timeline(in, src))
