#pragma once
// Honest termination (issue 13 item 2): the exploration is only finished
// when no floor the robot can drive to still borders unknown space. The
// §4.2 rule (every accessible edge has gain < 0.01) looks at the topology
// graph only; a part of the scene the graph does not reach (a room behind
// an open door whose separatrices end at the doorway, a corridor the field
// never entered) would end the run with unknown floor left. This test
// looks at the floor map itself. Positions in metres, floor frame.
//
// The rule, exactly:
//  1. Reachable cells: the cells of ReachableSpace (route_plan.h) from the
//     robot: known free, the robot disc at the centre touches no occupied
//     cell, 8-connected to the robot.
//  2. A reachable cell is a frontier cell when one of its 4 neighbours is
//     unknown (not known free, not occupied; map cells outside the grid
//     count as unknown) AND that neighbour lies inside the scene
//     (`inside_scene` of its centre; explore passes the ground-truth floor
//     map's extent, so the never-observable outside of a building is not a
//     frontier).
//  3. Frontier clusters: frontier cells 8-connected to each other. Clusters
//     of fewer than `min_cells` cells are ignored (1: none are).
//  4. The nearest frontier: the first frontier cell (of a cluster that
//     counts) reached by a breadth-first search over the reachable cells
//     from the robot's cell (8-connected, neighbours in a fixed order:
//     deterministic), with its BFS step count.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "io/floor_map.h"
#include "plan/route_plan.h"

namespace ts {

struct FrontierReport {
  std::size_t frontier_cells = 0;  // in clusters that count
  std::size_t clusters = 0;        // clusters that count
  bool has_nearest = false;
  Eigen::Vector2d nearest = Eigen::Vector2d::Zero();  // cell centre, metres
  int nearest_steps = 0;  // BFS steps from the robot's cell
};

// Rules above. `reach` must be built on `map` from the robot's position
// `robot` (metres). `inside_scene` null: every cell is inside.
FrontierReport find_frontier(
    const FloorMap& map, const ReachableSpace& reach,
    const Eigen::Vector2d& robot,
    const std::function<bool(const Eigen::Vector2d&)>& inside_scene,
    int min_cells = 1);

// The frontier clusters themselves, for planners that choose among them
// (the frontier-exploration baseline, lib/baseline/frontier_planner.h):
// rules 1-3 above, and per cluster the geodesic distance from the robot
// over the reachable cells: Dijkstra from the robot's cell (8-connected, a
// side step costs one resolution, a diagonal sqrt(2), neighbours in a
// fixed order; the robot's own cell starts the search even when it is not
// reachable, as rule 4). Clusters in the row-major order of their first
// cell (deterministic), members in the order they were found.
struct FrontierCluster {
  std::vector<Eigen::Vector2d> cells;  // member cell centres, metres
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // mean of the cells
  // The member cell nearest to the centroid (Euclidean; ties: the earlier
  // member): a reachable point in the middle of the cluster.
  Eigen::Vector2d middle = Eigen::Vector2d::Zero();
  // The member cell of least geodesic distance (ties: the earlier member)
  // and that distance in metres (+infinity: no member is reached).
  Eigen::Vector2d nearest = Eigen::Vector2d::Zero();
  double distance = 0.0;
};
std::vector<FrontierCluster> frontier_clusters(
    const FloorMap& map, const ReachableSpace& reach,
    const Eigen::Vector2d& robot,
    const std::function<bool(const Eigen::Vector2d&)>& inside_scene,
    int min_cells = 1);

}  // namespace ts
