// libFuzzer harness: path-advect's events.json (fuzz/fuzz_support.h).
#include "io/path_events_json.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_path_events_json(in, src))
