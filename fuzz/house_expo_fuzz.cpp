// libFuzzer harness: HouseExpo JSON plans (fuzz/fuzz_support.h).
#include "io/house_expo.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_house_expo(in, src))
