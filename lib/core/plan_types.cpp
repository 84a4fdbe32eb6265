#include "core/plan_types.h"

#include <cmath>

#include "core/error.h"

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
    case PathEventType::kSkeletonRoute:
      return "skeleton_route";
  }
  return "end";
}

bool parse_path_event_type(const std::string& name, PathEventType* type) {
  for (PathEventType t :
       {PathEventType::kWedgeStop, PathEventType::kTrisectorDock,
        PathEventType::kRouteBranch, PathEventType::kWallRetreat,
        PathEventType::kBlocked, PathEventType::kEntersUnknown,
        PathEventType::kEnd, PathEventType::kTransit,
        PathEventType::kSkeletonRoute}) {
    if (name == to_string(t)) {
      *type = t;
      return true;
    }
  }
  return false;
}

const char* to_string(MotionMode mode) {
  switch (mode) {
    case MotionMode::kField:
      return "field";
    case MotionMode::kRouted:
      return "routed";
    case MotionMode::kSkeleton:
      return "skeleton";
    case MotionMode::kGeodesic:
      return "geodesic";
    case MotionMode::kFrontier:
      return "frontier";
    case MotionMode::kWait:
      return "wait";
  }
  return "wait";
}

MotionShare& MotionTally::operator[](MotionMode mode) {
  switch (mode) {
    case MotionMode::kField:
      return field;
    case MotionMode::kRouted:
      return routed;
    case MotionMode::kSkeleton:
      return skeleton;
    case MotionMode::kGeodesic:
      return geodesic;
    case MotionMode::kFrontier:
      return frontier;
    case MotionMode::kWait:
      break;
  }
  return wait;
}

const MotionShare& MotionTally::operator[](MotionMode mode) const {
  return const_cast<MotionTally&>(*this)[mode];
}

void MotionTally::add(const MotionTally& o) {
  for (MotionMode mode :
       {MotionMode::kField, MotionMode::kRouted, MotionMode::kSkeleton,
        MotionMode::kGeodesic, MotionMode::kFrontier, MotionMode::kWait}) {
    (*this)[mode].sub_steps += o[mode].sub_steps;
    (*this)[mode].metres += o[mode].metres;
  }
  turn_s += o.turn_s;
  wait_s += o.wait_s;
}

int MotionTally::sub_steps() const {
  return field.sub_steps + routed.sub_steps + skeleton.sub_steps +
         geodesic.sub_steps + frontier.sub_steps + wait.sub_steps;
}

double MotionTally::metres() const {
  return field.metres + routed.metres + skeleton.metres + geodesic.metres +
         frontier.metres + wait.metres;
}

void StartZone::validate() const {
  if (!center.allFinite())
    throw Error("--start-zone", "the centre must be finite");
  if (!(std::isfinite(radius) && radius >= 0.0 && radius <= 100.0))
    throw Error("--start-zone", "the radius must lie in [0, 100] metres");
}

}  // namespace ts
