#pragma once
// route.json: the route plan of route-plan (core/plan_types.h RoutePlan),
// one JSON object with "format": "tensorscan-route" (docs/formats.md
// "Route plans"): the top-level keys one per line, then one branch and one
// spanning-tree edge per line. Positions in metres (floor frame), angles in
// radians; every number is written exactly (shortest round-trip text), so
// read_route_json(write_route_json(plan)) == plan. Ids meaning "none" (-1)
// are written as null, an infinite branch cost (no target) as null.

#include <istream>
#include <ostream>
#include <string>

#include "core/plan_types.h"

namespace ts {

constexpr const char* kRouteFormatTag = "tensorscan-route";

// Throws ts::Error("", ...) for a plan that would not read back (see
// read_route_json).
void write_route_json(std::ostream& out, const RoutePlan& plan);
void write_route_json(const std::string& path,
                      const RoutePlan& plan);  // atomic

// Throws ts::Error(source, ...) naming the key on a missing or invalid field:
// the tag and version, unknown keys, every key's type, ids >= -1, finite
// numbers (costs >= 0; a branch cost may be null = +infinity), branch an
// index into branches (or null) whose edge is branch_edge.
RoutePlan read_route_json(std::istream& in, const std::string& source);
RoutePlan read_route_json(const std::string& path);

// The route-plan tool's summary of a plan written to `path`: path,
// terminate, stop_gain, max_remaining_gain, max_inaccessible_gain,
// accessible / inaccessible edge counts, trisector, root, root_distance,
// branch, branch_edge, branch_angle, target_edge, target, target_cost (the
// chosen branch's cost, null without one), branches, reason. Pretty JSON.
std::string route_summary(const RoutePlan& plan, const std::string& path);

}  // namespace ts
