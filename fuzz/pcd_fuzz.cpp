// libFuzzer harness: PCD point clouds (fuzz/fuzz_support.h).
#include "io/point_cloud.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_pcd(in, src))
