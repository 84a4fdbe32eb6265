#pragma once
// Global routing over the topology graph (§4.2 "Path routing at
// trisectors", "Terminating condition"; the route-plan tool).
//
// Inputs: a topology graph whose edges carry info-gain's per-sample gains
// and costs c(e) = 1 / mean gain, the floor map (for the contact test of
// the robot body along every edge sample) and the robot pose. Output: the
// RoutePlan of core/plan_types.h (route.json).
//
// The rule, exactly (positions in metres, floor frame):
//  1. Accessibility (§4.2: "the physical accessibility of sample points
//     along that edge, based on a contact test of robot body"). A point is
//     accessible when the robot can drive there from its pose: its map
//     cell is known free, the robot disc (robot_radius) at the cell centre
//     touches no occupied cell (ContactTest below), and the cell is
//     connected to the robot through such cells (ReachableSpace below). An
//     edge is accessible when at least one of its samples (its polyline
//     points without samples) is: the robot can get onto it and scan from
//     there. (Requiring every point would reject nearly every real edge:
//     separatrices end inside walls, repaired edges hug them, and wedges
//     sit near corners.) Inaccessible edges take no part in the tree or in
//     the termination test.
//  2. Termination. max_remaining_gain = the largest mean gain of the
//     accessible edges (0 if none). terminate = there is at least one
//     accessible edge and max_remaining_gain < stop_gain. (A graph with no
//     accessible edge gives no grounds to stop: terminate = false.)
//  3. Root. The node with negative winding (a trisector, or merged
//     trisectors) nearest to the robot, if within trisector_radius: then
//     `trisector` = `root` = that node. Otherwise the nearest node of any
//     type is the root and `trisector` = -1 (the branch fields then name
//     the direction to head for, but the robot is not at a branching
//     point). Ties in distance go to the lower node id.
//  4. Tree. Prim's algorithm from the root over the accessible edges with
//     c(e) = 1 / max(mean_gain, kMinRouteGain) (the paper's cost; the floor
//     keeps zero-gain edges finite). An edge with to = -1 (open, dead end,
//     obstacle, border ...) or with to = from (a loop) is a leaf hanging off
//     its node. Ties in cost go to the lower edge id. path_cost(e) = the sum
//     of c along the tree path from the root, e included.
//  5. Branches. Each tree edge leaving the root starts a branch (its
//     subtree). The targets are the tree edges with mean gain >= stop_gain.
//     A branch's cost = the smallest path_cost of a target in its subtree
//     (+infinity when it has none), its target_edge = that target (ties:
//     lower edge id). The chosen branch is the one of least cost (ties:
//     lower edge id): the exploration of least total cost. Accessible
//     non-tree and inaccessible edges at the root are listed as branches
//     with in_tree / accessible false and infinite cost, for the record.
//  6. No reachable target but not terminated (the gain lies in a part of
//     the graph the root cannot reach through accessible edges): branch =
//     -1 and the target is the accessible edge of largest mean gain (ties:
//     lower id).
//  The target point is the target edge's sample of largest gain (on ties
//  the one nearest the middle of its samples, the lower index of two), or
//  its middle polyline point without samples.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/grid2d.h"
#include "core/plan_types.h"
#include "core/pose.h"
#include "core/topology.h"
#include "io/floor_map.h"

namespace ts {

// Gains below this count as this in c(e) = 1 / gain (c <= 1e6).
constexpr double kMinRouteGain = 1e-6;

struct RoutePlanOptions {
  double stop_gain = 0.01;        // §4.2 termination threshold on edge gain
  double robot_radius = 0.28;     // metres: the contact-test disc
  double trisector_radius = 0.5;  // metres: the robot is at a trisector
                                  // within this distance (§6 docking)
  // Harvested places (metres, floor frame; explore's visited travel
  // targets): the robot went there and the gain stayed, so what is left
  // cannot be scanned from there (§4.3's dead end "whose round trip gains
  // nothing"). Every gain sample within harvested_radius of one counts 0,
  // each such edge's mean gain is recomputed over its samples, and routing
  // and the termination rule both see the result. Empty: the gains as
  // info-gain wrote them.
  std::vector<Eigen::Vector2d> harvested;
  double harvested_radius = 1.0;  // metres
  // Throws ts::Error("--stop-gain" / "--robot-radius" /
  // "--trisector-radius" / "--harvested-radius", ...) when invalid:
  // stop_gain in (0, 1], robot_radius >= 0, trisector_radius >= 0,
  // harvested_radius >= 0, all finite (the harvested points too).
  void validate() const;
};

// Plans at the trisector nearest to `pose` (or reports termination).
// Throws ts::Error when the graph has no gains (info-gain not run) or the
// pose is not finite.
RoutePlan plan_route(const TopologyGraph& graph, const FloorMap& map,
                     const Pose2D& pose, const RoutePlanOptions& options);

class ContactTest;
class ReachableSpace;
// The same with the caller's contact test of `map` (radius
// options.robot_radius, else ts::Error) and reachable space from
// pose.position() (what plan_route builds itself, so the plan is the same):
// explore builds both once per map and pose and shares them among routing,
// transit and accessibility.
RoutePlan plan_route(const TopologyGraph& graph, const FloorMap& map,
                     const Pose2D& pose, const RoutePlanOptions& options,
                     const ContactTest& contact, const ReachableSpace& reach);

// The robot body contact test against a floor map: a disc of `radius`
// metres centred at p touches an occupied cell when its distance to the
// cell's square is < radius (a tangent disc does not touch). Built once per
// map (one distance transform, lib/topo/free_space.h obstacle_distance),
// then queried per point: the transform decides most points, the occupied
// cells in the disc's window decide the rest exactly.
class ContactTest {
 public:
  ContactTest(const FloorMap& map, double radius);
  ~ContactTest();
  ContactTest(ContactTest&&) noexcept;
  ContactTest& operator=(ContactTest&&) noexcept;

  double radius() const;
  // True when the disc at p (metres) touches an occupied cell. Cells
  // outside the map are not occupied.
  bool touches(const Eigen::Vector2d& p) const;
  // True when no sample and no polyline point of `edge` touches.
  bool accessible(const TopoEdge& edge) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The strict per-point test: a disc of robot_radius at every one of the
// edge's samples (and polyline points) touches no occupied map cell.
// (ContactTest(map, robot_radius).accessible(edge); build one ContactTest
// to test many edges.)
bool edge_accessible(const TopoEdge& edge, const FloorMap& map,
                     double robot_radius);

// The cells the robot disc can reach from `start` (metres): known-free map
// cells whose centre disc touches no occupied cell (ContactTest),
// 8-connected to the start. When the start cell itself is not clear (the
// robot stands nearer than its radius to a wall), the clear cells within
// 2 radius + 1 cell of it that connect to it through known-free cells seed
// the search. Points outside the map are never reachable.
class ReachableSpace {
 public:
  ReachableSpace(const FloorMap& map, const ContactTest& contact,
                 const Eigen::Vector2d& start);
  bool reachable(const Eigen::Vector2d& p) const;
  // True when a sample of `edge` (its polyline points when it has no
  // samples) is reachable: rule 1 above.
  bool accessible(const TopoEdge& edge) const;
  std::size_t reachable_cells() const { return cells_; }
  // Per map cell: 1 = reachable (the map's grid).
  const Grid2D<std::uint8_t>& cells() const { return reach_; }
  // The centres (metres) of the reachable cells on the world lattice of
  // `spacing` metres: cells whose world indices floor(c / resolution) are
  // both multiples of k = max(1, round(spacing / resolution)), so the
  // points stay put while the map's grid grows; row by row from the
  // grid's first row, as the grid is stored. spacing > 0.
  std::vector<Eigen::Vector2d> lattice_points(double spacing) const;

 private:
  Grid2D<std::uint8_t> reach_;  // 1 = reachable, on the map's grid
  std::size_t cells_ = 0;
};

// The polylines the robot follows when it is routed along the skeleton to
// `target` (metres; skeleton routing, plan_skeleton_path of transit.h): the
// spanning-tree path of `route` from its root to the tree edge that passes
// nearest to `target` (its polyline point nearest to the target; ties: the
// earlier tree edge), that edge included, root first, each polyline as in
// the graph. A route without a tree (or whose tree names no edge of the
// graph) gives every edge polyline of the graph, in edge order; a graph
// without edges, none.
std::vector<std::vector<Eigen::Vector2d>> route_skeleton(
    const TopologyGraph& graph, const RoutePlan& route,
    const Eigen::Vector2d& target);

// The files of the route-plan tool.
struct RoutePlanFiles {
  std::string input;   // topology graph with gains (info-gain's topo.json)
  std::string map;     // floor map .yaml (map_server)
  std::string output;  // route.json
  // Robot profile (name in data/robots or path): its base_radius replaces
  // options.robot_radius. Empty: options.robot_radius as given.
  std::string robot;
};

// Reads the inputs, plans, writes route.json atomically (never over an
// input) and returns the tool's JSON summary (route_summary). Throws
// ts::Error(input, ...) for a graph without gains, ts::Error(map, ...) for
// a pose outside the floor map.
std::string plan_route_file(const RoutePlanFiles& files, const Pose2D& pose,
                            RoutePlanOptions options,
                            const std::string& provenance);

}  // namespace ts
