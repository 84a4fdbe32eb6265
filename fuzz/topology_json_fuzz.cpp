// libFuzzer harness: topo.json (fuzz/fuzz_support.h).
#include "io/topology_json.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_topology_json(in, src))
