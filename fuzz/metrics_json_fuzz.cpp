// libFuzzer harness: eval's metrics.json and the JSON dispatch of `info`
// (artifact_info tells scene.json, topo.json, route.json, events.json,
// metrics.json and intrinsics apart by content). The input is written to a
// scratch file metrics.json, as info only takes paths.
#include "fuzz_support.h"
#include "io/artifact_info.h"

using namespace ts;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string path =
      fuzz::ScratchDir::write("metrics.json", fuzz::as_string(data, size));
  fuzz::expect_clean([&] { (void)artifact_info(path); });
  return 0;
}
