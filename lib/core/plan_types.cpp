#include "core/plan_types.h"

namespace ts {

const char* to_string(PathEventType type) {
  switch (type) {
    case PathEventType::kWedgeStop:
      return "wedge_stop";
    case PathEventType::kTrisectorDock:
      return "trisector_dock";
    case PathEventType::kRouteBranch:
      return "route_branch";
    case PathEventType::kWallRetreat:
      return "wall_retreat";
    case PathEventType::kBlocked:
      return "blocked";
    case PathEventType::kEntersUnknown:
      return "enters_unknown";
    case PathEventType::kEnd:
      return "end";
    case PathEventType::kTransit:
      return "transit";
  }
  return "end";
}

bool parse_path_event_type(const std::string& name, PathEventType* type) {
  for (PathEventType t :
       {PathEventType::kWedgeStop, PathEventType::kTrisectorDock,
        PathEventType::kRouteBranch, PathEventType::kWallRetreat,
        PathEventType::kBlocked, PathEventType::kEntersUnknown,
        PathEventType::kEnd, PathEventType::kTransit}) {
    if (name == to_string(t)) {
      *type = t;
      return true;
    }
  }
  return false;
}

}  // namespace ts
