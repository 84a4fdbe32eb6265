// libFuzzer harness: map_server floor maps (fuzz/fuzz_support.h). The first
// byte chooses the part: even -> the YAML document (read_map_yaml), odd ->
// the image bytes (PGM, PNG, ... through decode_map_image) with the mode and
// negate flag taken from that byte's other bits.
#include <vector>

#include "fuzz_support.h"
#include "io/floor_map.h"

using namespace ts;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t selector = data[0];
  const std::string rest = fuzz::as_string(data + 1, size - 1);
  fuzz::expect_clean([&] {
    if ((selector & 1) == 0) {
      std::istringstream in(rest);
      (void)read_map_yaml(in, "fuzz.yaml");
    } else {
      MapYaml meta;
      const int mode = (selector >> 1) % 3;
      meta.mode = mode == 0 ? MapMode::kTrinary
                            : mode == 1 ? MapMode::kScale : MapMode::kRaw;
      meta.negate = (selector >> 3) & 1;
      const std::vector<std::uint8_t> bytes(rest.begin(), rest.end());
      (void)decode_map_image(bytes, meta, "fuzz.pgm");
    }
  });
  return 0;
}
