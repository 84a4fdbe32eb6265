#include "core/version.h"

namespace ts {
std::string version() { return TS_VERSION; }
}  // namespace ts
