#pragma once
// The topology graph of one tensor-field frame (topo-extract, §4.2, §6).
//
//  1. Detection on every dual square (topo/degenerate.h).
//  2. Nodes: the detected points lying in KNOWN FREE space of the floor map
//     (points inside obstacles, in unknown space or beyond the map are only
//     counted: the robot can neither reach nor route through them). Ids
//     0..n-1 in detection order; lfs per node (topo/free_space.h).
//  3. Edges: from every node (wedges and trisectors alike) one separatrix
//     per separatrix angle, traced over the major eigenvector field
//     (topo/separatrix.h), with the reason it ended; edges ending in unknown
//     space are the open edges. A separatrix joining two points is traced
//     from both, and two rays of one point may run into the same
//     streamline: of two traces joining the same two points (either way)
//     only the one traced first is kept when they are one edge of the
//     routing graph, i.e. when their polylines lie within
//     duplicate_tolerance cells of each other (symmetric Hausdorff
//     distance) or bound a region holding no obstacle, no unknown cell and
//     no other point (homotopic paths: the robot routes the same way along
//     either). Two traces from one point with the same end elsewhere
//     (obstacle, unknown, ...) within duplicate_tolerance are one too.
//  4. Repair (§6: tracing misses connections numerically). The traced
//     edges that join two nodes split the nodes into connected components.
//     Nodes are paired through the known free space by geodesic shortest
//     paths (multi-source Dijkstra, 8-connected), and the components are
//     joined along the shortest such paths first (Kruskal over the pairs of
//     adjacent geodesic Voronoi regions), each accepted pair adding one
//     edge with end kRepaired whose polyline is that free-space path. So
//     every free-space component of the map holds one connected graph, with
//     the fewest and shortest added edges; nodes that free space does not
//     connect stay apart. Without a floor map there is no repair.
//  5. Optionally the medial axis of the free space.
// Edge ids: traced edges in tracing order (node, then angle), then the
// repaired ones. Everything is deterministic (single-threaded, fixed
// tie-breaks).

#include <cstddef>
#include <string>
#include <vector>

#include "core/tensor_field.h"
#include "core/topology.h"
#include "io/floor_map.h"
#include "topo/degenerate.h"
#include "topo/separatrix.h"

namespace ts {

struct TopologyOptions {
  DetectionOptions detection;
  TraceOptions trace;
  bool repair = true;        // join components by free-space paths (§6)
  bool medial_axis = false;  // also compute the free space's medial axis
  // Two traces between the same points closer than this (field cells,
  // symmetric Hausdorff distance) are one separatrix.
  double duplicate_tolerance = 2.0;

  // Throws ts::Error("--<option>", ...) for an invalid value.
  void validate() const;
};

// The graph of frame `frame` of `field`; `map` may be null (then every
// point is free, nothing is an obstacle, lfs is -1 and there is no repair or
// medial axis). Throws ts::Error(source, ...) when the frame is out of
// range or the field is invalid, ts::Error("", ...) on invalid options.
TopologyGraph extract_topology(const TensorField& field, std::size_t frame,
                               const FloorMap* map,
                               const TopologyOptions& options,
                               const std::string& source = "");

// Symmetric Hausdorff distance (metres) between two polylines.
double polyline_hausdorff(const std::vector<Eigen::Vector2d>& a,
                          const std::vector<Eigen::Vector2d>& b);

// The topo-extract tool in one call: reads `input` (.tfield) and `map_path`
// (.yaml), extracts the topology of frame `frame` (-1: the last frame),
// writes `output` (.json, atomically, never over an input) with
// `provenance`, and returns the JSON summary of the written graph
// (topology_info of io/topology_json.h). For a sequence (more than one
// frame, K = frames - 1) the summary also holds "followed_frames": per
// frame m..K (m = K / 2, the frames the robot follows) its wedges,
// trisectors and higher-order points in known free space: the
// interpolation matches the key frame only softly and can bring back a
// pair that topo-simplify cancelled in it. Throws ts::Error(input, ...) for a
// frame out of range, and on unreadable input or an invalid output path.
std::string extract_topology_file(const std::string& input, int frame,
                                  const std::string& map_path,
                                  const std::string& output,
                                  const TopologyOptions& options,
                                  const std::string& provenance);

}  // namespace ts
