// libFuzzer harness: meshes through assimp (fuzz/fuzz_support.h). The first
// byte chooses the format hint (obj, ply, stl, off); the rest is the file.
#include "fuzz_support.h"
#include "io/mesh.h"

using namespace ts;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  if (size < 1) return 0;
  static const char* const kHints[] = {"obj", "ply", "stl", "off"};
  const char* hint = kHints[data[0] % 4];
  std::istringstream in(fuzz::as_string(data + 1, size - 1));
  fuzz::expect_clean([&] { (void)read_mesh(in, hint, "fuzz mesh"); });
  return 0;
}
