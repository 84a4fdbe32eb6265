// libFuzzer harness: OctoMap .ot / .bt (io/octomap_io.cpp guards OctoMap's reader) (fuzz/fuzz_support.h).
#include "io/octomap_io.h"

#include <octomap/OcTree.h>

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_octree(in, src))
