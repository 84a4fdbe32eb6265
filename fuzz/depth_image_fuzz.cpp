// libFuzzer harness: 16-bit depth images (PNG, PGM, TIFF by content) (fuzz/fuzz_support.h).
#include "io/depth_image.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_depth_image(in, src))
