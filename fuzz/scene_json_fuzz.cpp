// libFuzzer harness: scene.json (scene-gen) (fuzz/fuzz_support.h).
#include "io/scene_info.h"

#include "fuzz_support.h"

using namespace ts;
TS_FUZZ_STREAM(read_scene_info(in, src))
