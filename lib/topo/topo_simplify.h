#pragma once
// Topological control of a key frame (topo-simplify, §4.3 of the paper;
// docs/design.md §5), run on every key frame before interpolation. The rules
// decide WHICH degenerate points to move or cancel; the edits themselves
// (on V = (t11, t12), with their verification and undo) are in
// topo/field_edit.h.
//
// Rounds. Each round extracts the topology graph of the current field
// (topo/topo_graph.h: nodes = degenerate points in known free space, with
// lfs), then considers the candidates of the four rules in this order:
// (d) cancellations, (a) corner wedges, (b) dead-end wedges, (c)
// trisectors. A candidate whose points lie in (or within two cells of) a
// region edited earlier in the same round waits for the next round, whose
// graph sees the edit. A degenerate point takes part in at most one
// operation per run (a moved point is not moved again or cancelled), and a
// candidate refused once is not reconsidered while its points stay where
// they are. The rounds end when one does nothing, or after max_rounds
// (candidates still waiting are then reported as refused).
//
// (d) Cancel. For every node its nearest node of the opposite type
// (wedge <-> trisector) along the graph, d_skel = the length of the
// shortest path through the edges that join two nodes (traced separatrices
// and repaired free-space paths). The pair is cancellable when d_skel <
// lfs(W) + lfs(T) (eq. 6, lfs = distance to the nearest occupied cell);
// pairs are tried by increasing d_skel. Refused when an lfs is unknown, when
// eq. 6 fails (a topologically significant pair) or when no region up to
// the largest margin becomes regular.
//
// (a) Corner. A wedge with three separatrix rays has one hyperbolic sector
// (index 1/2 = 1 - h/2 with no elliptic sector); its two bounding rays are
// "its two separatrices", and the angle between them is the sector's width
// or 360 degrees minus it, whichever is smaller. Below corner_angle the
// wedge sits in a sharp corner: the corner lies in the middle of the
// hyperbolic sector (the streamlines that turn around the wedge sweep it).
// Walking from the wedge in that direction, the first cell that is not free
// is the corner's apex; the target is the farthest point of that walk whose
// distance to the nearest occupied cell centre is still at least
// corner_clearance cells. Refused when the walk meets unknown space first,
// finds nothing within max_move, or the target is within a cell of the
// wedge. A wedge with one separatrix ray (the end of a skeleton branch)
// is left to rule (b). For a linear wedge A z + B conj(z) with three rays
// the angle lies in (0, 90) degrees; rasterised right-angle room corners
// measure just under 90 (89.7-89.9), a knife edge at the paper's 90. So
// the wall geometry at the apex decides too: the boundary cells within
// 0.4 m (at least 4 cells) of the apex but farther than 3 cells, split by
// the side of the walk's line, give each wall's principal axis, and the angle between the two
// (oriented away from the apex) must lie below corner_angle minus
// corner_margin (default 90 - 10 degrees). A rasterised right angle
// measures 90 to a few degrees (staircases), so the junction wedges of
// rectangular rooms stay, at any rotation; a 60-degree corner is sharp.
// A walk that meets one wall, not a corner (a side with fewer than 3
// cells), measures 180: refused.
//
// (b) Dead end (only with gains, e.g. topo.json written by info-gain): a
// wedge whose surroundings offer no more information, i.e. the largest of
// the mean gains of the gain graph's edges at the matching gain node (same
// type, within two cells) and of the sample gains within gain_radius of
// the wedge is below gain_threshold (the paper's termination threshold,
// 0.01), and that ends a branch of the skeleton: it has one separatrix ray,
// and that separatrix (the end path) reaches another node. The wedge is
// moved inward along it to dead_end_keep cells of arc short of that node,
// so the end path (and the robot's U-turn at its end) disappears. Refused
// without gain data around the wedge, when information is left, when the
// wedge has more rays or its separatrix ends elsewhere, or when the end
// path is already that short or longer than max_move.
//
// (c) Trisector. A trisector is in collision for the robot (a disc of
// robot_radius) where its distance to the nearest occupied cell centre is
// below robot_radius + half a map cell; so are the samples of its routing
// separatrices (edges that end at another node or in unknown space) within
// trisector_reach metres of arc. Target positions are the dual-square
// centres within max_move, nearest first, where the point and the samples
// shifted with it would be collision-free; up to trisector_attempts of them
// are tried; a move is kept when, traced again in the edited field, the
// point's routing separatrices are collision-free within the reach.
//
// Everything is deterministic (fixed orders, single-threaded).

#include <cstddef>
#include <string>
#include <vector>

#include "core/tensor_field.h"
#include "core/topology.h"
#include "io/floor_map.h"
#include "io/simplify_report.h"
#include "topo/field_edit.h"
#include "topo/topo_graph.h"

namespace ts {

struct SimplifyOptions {
  TopologyOptions topology;    // the graph extracted every round
  EditOptions edit;            // field edits; verified with topology.detection
  bool cancel = true;          // rule (d)
  bool corner = true;          // rule (a)
  bool trisector = true;       // rule (c); rule (b) is on iff gains are given
  double corner_angle = 90.0;  // degrees: sharper wedges are moved (a)
  // degrees: (a) also needs the walls at the apex to meet at less than
  // corner_angle - corner_margin
  double corner_margin = 10.0;
  double corner_clearance = 1.5;  // cells to the nearest occupied centre
  double gain_threshold = 0.01;   // (b): gain below which nothing is left
  double gain_radius = 1.0;       // metres: (b) gain samples considered
  double dead_end_keep = 6.0;     // cells: (b) distance left to neighbour
  double robot_radius = 0.28;     // metres: (c) the robot's base radius
  double trisector_reach = 0.5;   // metres of separatrix checked (c)
  int trisector_attempts = 4;     // (c) targets tried at most
  double max_move = 2.0;          // metres: the longest move (a, b, c)
  int max_rounds = 4;

  // Throws ts::Error("--<option>", ...) for a value out of range.
  void validate() const;
};

struct SimplifyResult {
  TensorField field;      // the edited key frame
  SimplifyReport report;  // counts, rules, rounds, operations (no paths)
};

// Runs the rules on the key frame `key` (one frame) over `map` (same
// resolution, origin on the field's lattice, overlapping it); `gains` may
// be null (rule (b) off). Throws ts::Error(source, ...) for a field that is
// not one frame, or zero everywhere, ts::Error(map_source, ...) for a map
// on another grid, ts::Error("", ...) on invalid options.
SimplifyResult simplify_topology(const TensorField& key, const FloorMap& map,
                                 const TopologyGraph* gains,
                                 const SimplifyOptions& options,
                                 const std::string& source = "",
                                 const std::string& map_source = "");

// Graph distance d_skel (metres) from node `source` to every node along
// the edges joining two nodes (edge length = polyline length); +infinity
// where unreachable.
std::vector<double> skeleton_distances(const TopologyGraph& graph, int source);

// The hyperbolic sector of a wedge (rule (a)), from its separatrix angles
// and the field sampled on a circle of radius_cells around it: a sector
// between two consecutive rays is hyperbolic when the angle between the
// major direction and the radial one passes through 90 degrees in it.
struct WedgeSector {
  bool found = false;           // exactly one hyperbolic sector
  double width = 0.0;           // radians, counter-clockwise from ray `first`
  double angle = 0.0;           // radians in [0, pi]: between its two rays
  double direction = 0.0;       // radians: the middle of the sector
  int first = -1, second = -1;  // indices into separatrix_angles
};
WedgeSector wedge_hyperbolic_sector(const TensorField& field, std::size_t frame,
                                    const DegeneratePoint& wedge,
                                    double radius_cells = 1.5);

// The topo-simplify tool in one call.
struct SimplifyFiles {
  std::string input;   // key frame .tfield
  std::string map;     // floor map .yaml
  std::string gain;    // topology .json with gains; empty: rule (b) off
  std::string robot;   // robot profile name or path (base radius)
  std::string report;  // report .json; empty: none
  std::string output;  // edited .tfield
};
// Reads the inputs, sets options.robot_radius from the robot profile,
// simplifies, writes the output (provenance `provenance`, then " | " and
// the input's provenance) and the report, each atomically and never over
// an input, and returns the JSON summary (simplify_summary, plus
// "verified_on": every edit is verified on the key frame only, not on the
// interpolated frames the robot follows; see extract_topology_file's
// "followed_frames"). Throws
// ts::Error(file, ...) on unreadable or mismatched inputs, a gain file
// without gains, or invalid output paths (.tfield, .json).
std::string simplify_topology_file(const SimplifyFiles& files,
                                   SimplifyOptions options,
                                   const std::string& provenance);

}  // namespace ts
