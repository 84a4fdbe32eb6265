// libFuzzer harness: .tfield tensor fields (fuzz/fuzz_support.h).
#include "io/tfield.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_tfield(in, src))
