// libFuzzer harness: route.json (fuzz/fuzz_support.h).
#include "io/route_json.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_route_json(in, src))
