// libFuzzer harness: camera profiles (data/cameras) (fuzz/fuzz_support.h).
#include "io/camera_profile.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_camera_profile(in, src))
