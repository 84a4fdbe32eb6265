// libFuzzer harness: robot profiles (data/robots) (fuzz/fuzz_support.h).
#include "io/robot_profile.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_robot_profile(in, src))
