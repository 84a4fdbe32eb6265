#pragma once
// The two pictures of an explore run folder (lib/explore):
//  - summary.png: the final floor map, the final key-frame field (LIC), the
//    topology graph with its edges coloured by info gain, and the robot
//    path;
//  - coverage.png: coverage and entropy over simulated time.
// Both are deterministic PNG bytes (encode_png of lib/map/render_map.h).

#include <cstdint>
#include <vector>

#include "core/pose.h"
#include "core/tensor_field.h"
#include "core/topology.h"
#include "io/floor_map.h"
#include "io/timeline_csv.h"

namespace ts {

// `field` (one or more frames; the last is drawn) defines the canvas; the
// map is drawn under it, then `graph` (may have no gains: then the plain
// topology colours), then the path (floor frame, metres), each segment in
// the colour of the motion mode `modes` gives its end pose (same length as
// path; empty or short: field advection's colour) with a legend: field
// green, routed blue, skeleton magenta, geodesic orange, frontier red,
// wait grey.
std::vector<std::uint8_t> summary_picture(
    const FloorMap& map, const TensorField& field, const TopologyGraph& graph,
    const std::vector<StampedPose>& path,
    const std::vector<MotionMode>& modes = {});

// Coverage (left axis, [0, 1]; absent when every row has coverage < 0) and
// entropy relative to the first row's (right axis) over time_s.
std::vector<std::uint8_t> coverage_picture(
    const std::vector<TimelineRow>& rows);

}  // namespace ts
