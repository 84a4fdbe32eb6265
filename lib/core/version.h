#pragma once
#include <string>

namespace ts {
// The toolkit's version, "MAJOR.MINOR.PATCH" (from CMake's project()).
std::string version();
}  // namespace ts
