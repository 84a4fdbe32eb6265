// libFuzzer harness: camera intrinsics JSON (fuzz/fuzz_support.h).
#include "io/camera_intrinsics.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_intrinsics(in, src))
