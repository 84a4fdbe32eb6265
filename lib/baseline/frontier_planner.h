#pragma once
// The `frontier` baseline: classic frontier-based exploration.
//
// Source: B. Yamauchi, "A frontier-based approach for autonomous
// exploration", IEEE CIRA 1997, in the form of the ROS package
// explore_lite (Horner 2016: frontier clusters ranked by distance minus a
// size bonus, replanned periodically, unreachable goals blacklisted). Our
// own implementation of the published behaviour, on the loop's floor map.
//
// The rule, exactly (one call per sub-step of explore's loop):
//  1. Frontier clusters (plan/frontier.h rules 1-3: reachable cells with an
//     unknown 4-neighbour inside the scene, 8-connected clusters of >=
//     min_cells cells) of the COLUMN-KNOWN floor map, each with its
//     geodesic distance d (metres) from the robot over the reachable cells
//     (frontier_clusters). The column-known map (column_known_floor of
//     baseline/planner.h) calls a floor cell free only when every voxel of
//     its column in the robot's band is known, and the cells within base
//     radius + column_blind_margin of the robot its own floor
//     (with_robot_floor). A departure from 2D frontier exploration, whose
//     laser map would be complete after the first turn in a room: the
//     loop's floor projection calls a column free as soon as one voxel of
//     it was seen free, and on the `small` scenes the 2D frontier ran out
//     at 72-88 % strict coverage (walls behind furniture, the low parts of
//     the room still unseen). The low voxels near the base are seen only
//     from afar (depth from 0.5 m, the camera looks ahead), hence the
//     blind margin; without it the robot chases the unseen ring around
//     itself. Rebuilt at the first sub-step of every time step. Unknown
//     cells within give_up_radius of a given-up goal do not count (rule 4).
//  2. Goal choice, at the first sub-step of every time step (the map is
//     new: "replan every time step"), when the robot arrived at the goal
//     (the path to it has no length) and when the goal was given up: the
//     cluster of least cost  c = distance_weight d - size_weight L, L =
//     cells x resolution (its length, metres; explore_lite's
//     potential_scale 3 and gain_scale 1 are the defaults); ties: the
//     earlier cluster. Clusters no reachable cell leads to (d infinite)
//     are skipped. The goal point is the cluster's middle cell (the member
//     nearest to its centroid: explore_lite drives to the centroid, which
//     may lie off the floor; the middle cell is reachable floor).
//  3. Path: the collision-free shortest path of the robot disc to the goal
//     (plan_transit of plan/transit.h on the loop's floor map with the
//     robot's floor, radius base + blind_margin: geodesic through the
//     drivable known free cells, shortcut where the disc stays clear, turn-rate limited),
//     planned from the robot's pose at every sub-step; it ends within
//     TransitOptions::arrive_distance of the goal.
//  4. Giving up (explore_lite's blacklist): a goal is given up when the
//     robot started `patience` sub-steps within arrive_distance of it and
//     its cluster is still there, when no drivable path leads to it, or
//     after max_goal_steps time steps chasing it (no progress).
//  5. Termination: no cluster left by rule 1 (given_up_left when a cluster
//     would be left without the given-up goals).
// Motion is counted as mode "frontier". Deterministic: no random choice.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "baseline/planner.h"
#include "plan/frontier.h"

namespace ts {

struct FrontierPlannerOptions {
  double distance_weight = 3.0;  // per metre of geodesic distance
  double size_weight = 1.0;      // per metre of cluster length
  int min_cells = 1;             // smaller clusters are ignored
  double blind_margin = 0.4;      // m, unseen floor around the base that
                                  // counts as the robot's own (paths)
  double column_blind_margin = 1.0;  // m, the same for rule 1's map
  int patience = 5;              // sub-steps at the goal before giving up
  int max_goal_steps = 15;       // time steps on one goal before giving up
  double give_up_radius = 0.5;   // m, unknown cells near a given-up goal
                                 // no longer count
};

class FrontierPlanner : public BaselinePlanner {
 public:
  explicit FrontierPlanner(const FrontierPlannerOptions& options = {})
      : o_(options) {}
  PlannerKind kind() const override { return PlannerKind::kFrontier; }
  PlannerStep plan(const PlannerInput& in) override;
  // "goals" chosen, "given_up" goals.
  std::vector<std::pair<std::string, int>> counters() const override;

 private:
  // Rule 1 with (skip = true) or without the given-up goals.
  std::vector<FrontierCluster> clusters(const PlannerInput& in,
                                        bool skip) const;
  bool choose_goal(const PlannerInput& in, PlannerStep* out);
  void give_up();

  FrontierPlannerOptions o_;
  ExplorationMaps maps_{o_.blind_margin, o_.column_blind_margin};
  bool has_goal_ = false;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  int goal_step_ = 0;   // the time step the goal was chosen
  int at_goal_ = 0;     // sub-steps started within arrive_distance of it
  std::vector<Eigen::Vector2d> given_up_;
  int goals_ = 0;
};

}  // namespace ts
