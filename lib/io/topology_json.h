#pragma once
// The topology graph file, topo.json (docs/formats.md "Topology graphs"):
// one JSON object tagged "format": "tensorscan-topology", "version": 1,
// with the field's grid, the frame's time and index, the provenance, the
// degenerate points as "nodes" and the separatrices as "edges" (their
// polylines, lengths, why they ended, and the gain fields once info-gain
// has filled them), optionally the medial axis of the free space.
// Positions in metres (floor frame), angles in radians.

#include <istream>
#include <ostream>
#include <string>

#include "core/topology.h"

namespace ts {

// The value of the "format" key that identifies a topology file among the
// other .json artifacts.
constexpr const char* kTopologyFormatTag = "tensorscan-topology";

// Writes `graph`: the top-level keys one per line, then one node and one
// edge per line (so that `grep` and `diff` work on it). Node positions,
// angles and all scalars are written exactly (shortest round-trip text);
// polyline, sample and medial-axis coordinates are rounded to 1e-6 m. Gain
// fields are written for edges that have samples or a mean gain >= 0.
// Throws ts::Error("", ...) for a graph that would not read back (see
// read_topology_json).
void write_topology_json(std::ostream& out, const TopologyGraph& graph);
// Atomic write to `path` (temporary file + rename).
void write_topology_json(const std::string& path, const TopologyGraph& graph);

// Reads and validates a topology file: the tag and version, every key's
// type, node ids 0..n-1 in order and edge ids 0..m-1 in order, types and
// windings that agree (wedge +1, trisector -1, higher order |w| >= 2),
// edge ends by name, "to" a node id exactly for degenerate_point and
// repaired ends (null otherwise), "open" equal to (end == unknown),
// non-empty polylines, samples and sample_gain of equal length. Unknown
// keys are errors (a misspelt key would otherwise be silently dropped).
// Throws ts::Error(source, "<key path>: <what>").
TopologyGraph read_topology_json(std::istream& in, const std::string& source);
TopologyGraph read_topology_json(const std::string& path);

// True when `path` is a JSON object whose "format" is the topology tag
// (false for other JSON, unreadable or non-JSON files).
bool is_topology_json(const std::string& path);

// The info summary of a graph: "path", "format": "json", "content":
// "topology", grid, time, frame, node counts by type, winding_sum (twice
// the index sum), excluded points, edge counts (open, by end), connected
// components of the nodes, total edge length, has_gain, medial-axis point
// count (or null) and provenance. Pretty-printed JSON.
std::string topology_info(const TopologyGraph& graph, const std::string& path);

}  // namespace ts
