#include "core/topology.h"

namespace ts {

const char* to_string(DegenerateType type) {
  switch (type) {
    case DegenerateType::kWedge: return "wedge";
    case DegenerateType::kTrisector: return "trisector";
    case DegenerateType::kHigherOrder: return "higher_order";
  }
  return "?";
}

const char* to_string(EdgeEnd end) {
  switch (end) {
    case EdgeEnd::kDegeneratePoint: return "degenerate_point";
    case EdgeEnd::kObstacle: return "obstacle";
    case EdgeEnd::kUnknown: return "unknown";
    case EdgeEnd::kBorder: return "border";
    case EdgeEnd::kLoop: return "loop";
    case EdgeEnd::kLengthLimit: return "length_limit";
    case EdgeEnd::kRepaired: return "repaired";
  }
  return "?";
}

}  // namespace ts
