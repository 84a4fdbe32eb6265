#pragma once
// The `nbv` baseline: receding-horizon next-best-view exploration.
//
// Source: A. Bircher, M. Kamel, K. Alexis, H. Oleynikova, R. Siegwart,
// "Receding Horizon "Next-Best-View" Planner for 3D Exploration", ICRA
// 2016, and its ROS package nbvplanner (ETH Zurich ASL): a rapidly-
// exploring random tree from the robot's pose, each node scored by the
// unmapped volume its sensor would see, accumulated along the branch and
// discounted by the path length; only the first edge of the best branch is
// executed, the rest of the branch seeds the next tree, and the
// exploration ends when no branch gains more than g_zero. Our own
// implementation of the published algorithm, adapted to a ground robot
// with the loop's floor map and OctoMap.
//
// Adaptation to our robot (nbvplanner plans a MAV in 3D + yaw): the tree
// lives on the floor (x, y) with a yaw per node; the collision test is the
// robot disc against the floor map instead of a bounding box against the
// OctoMap; the camera at a node is the robot's camera at its mount (ready)
// pose on a base standing at the node with the node's yaw (the eye-in-hand
// arm and traj-opt still aim the real camera while the robot drives, as
// for every planner).
//
// The rule, exactly (one call per sub-step of explore's loop):
//  1. Maps, rebuilt at every new time step (ExplorationMaps of
//     baseline/planner.h): the loop's floor map with the robot's own floor
//     (base radius + blind_margin); its unknown cells count as occupied
//     (the known-space rule of the other baselines: the disc stays in
//     known free space). The entropy volume of the OctoMap (map/
//     view_quality.h) with unknown_only: a voxel the tree holds is mapped,
//     any other unmapped, in the robot's height band.
//  2. Tree (re-grown when planning, rule 5): the root is the robot's
//     position. First the seed: the unexecuted rest of the previous best
//     branch, in order, each point attached as the random nodes below
//     (nbvplanner's memorised branch). Then random nodes until the tree has
//     `nodes` nodes besides the root: a target q drawn uniformly from the
//     reachable floor (a free cell of the map whose centre PlannerInput::
//     reach reaches, any free cell when it reaches none; then a point
//     uniformly in its square), the nearest node p (Euclidean; ties:
//     the older node), the new node p + min(1, extension / |q - p|) (q -
//     p), kept when the segment from p keeps the disc clear: its exact
//     clearance from every blocked cell square (obstacle_clearance.h) is
//     >= the base radius (for an edge from the root: >= the smaller of the
//     radius and the root's own clearance, so that a robot standing near a
//     wall may leave it) and it is longer than 1 cm. Its yaw is drawn with
//     q, uniformly in [-pi, pi). At most max_samples_per_node draws per
//     node wanted.
//     This departs from nbvplanner, which draws q in a ball round the root
//     over the exploration box, unknown space included: on the floor the
//     edges into unknown space are rejected anyway, so drawing from the
//     reachable floor wastes fewer draws.
//  3. Gain of a node n: g(n) = view quality (map/view_quality.h, the
//     distance-weighted share of the view's volume within the camera's
//     range that is unmapped and visible, occluded by occupied voxels;
//     a ray_columns x ray_rows ray grid) of the camera at n; the branch
//     gain G(n) = G(parent) + g(n) exp(-lambda c(n)), c(n) the path length
//     (metres) from the root along the tree, G(root) = 0. nbvplanner counts
//     the unmapped voxels in a box round the node; our view quality counts
//     what the depth camera's frustum would see, up to a constant factor
//     the same (the camera height and pitch are the same at every node).
//     g(n) = 0 when the camera's optical centre lies in an occupied or an
//     unmapped voxel (fetch holds it 0.5 m ahead of the base: through a
//     wall it would see the unknown outside the building).
//  4. Best branch: the node of largest G (ties: the older node). While G <
//     g_zero the tree grows by `nodes` more random nodes, up to max_nodes
//     (nbvplanner's cutoff); still below g_zero: done (given_up_left when
//     reachable frontier is left in the column-known floor map: the
//     planner judged it unobservable, it did not see it).
//  5. Execution: the straight first edge of the best branch, from the
//     robot to the branch's first node, poses every TransitOptions::step
//     metres, timed by timed_path (turn-rate limited). The rest of the
//     branch (first node included) is memorised as the next seed. Planned
//     anew (rules 2-4) at the first sub-step of every time step (the map
//     is new) and when the robot has reached the edge's end (within 1 cm);
//     otherwise it drives on straight to the edge's end (a part of the
//     edge it checked).
// Motion is counted as mode "frontier" (a drive to a chosen goal, as the
// frontier baseline's). Deterministic: the random generator is seeded by
// PlannerSettings::seed; the view qualities are computed in parallel with
// identical results.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "baseline/planner.h"
#include "core/camera.h"
#include "io/robot_profile.h"

namespace ts {

class EntropyVolume;
class FreeSpace;
class Obstacles;

struct NbvPlannerOptions {
  int nodes = 40;                 // random nodes per tree (and per extension)
  int max_nodes = 200;            // rule 4: cutoff while no gain is found
  int max_samples_per_node = 20;  // rule 2: draws per wanted node
  double extension = 1.0;         // m, longest edge
  double lambda = 0.5;            // 1/m, the paper's gain discount
  double g_zero = 0.01;           // rule 4: the least branch gain worth driving
  double blind_margin = 0.4;      // m, ExplorationMaps
  double column_blind_margin = 1.0;  // m, ExplorationMaps (rule 4)
  int ray_columns = 16;              // rule 3: the ray grid of a node's view
  int ray_rows = 12;
};

// One node of the tree: the root is node 0 (parent -1).
struct NbvNode {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m, floor frame
  double yaw = 0.0;  // rad, the base's heading at the node (its view)
  int parent = -1;
  double cost = 0.0;         // m, path length from the root
  double view_gain = 0.0;    // g(n) of rule 3
  double branch_gain = 0.0;  // G(n)
  bool seeded = false;       // from the previous best branch
};

class NbvPlanner : public BaselinePlanner {
 public:
  explicit NbvPlanner(const NbvPlannerOptions& options = {},
                      const PlannerSettings& settings = {});
  ~NbvPlanner() override;
  PlannerKind kind() const override { return PlannerKind::kNbv; }
  PlannerStep plan(const PlannerInput& in) override;
  // "trees" grown, "nodes" grown over all trees, "extensions" (rule 4:
  // trees grown past `nodes` for want of gain).
  std::vector<std::pair<std::string, int>> counters() const override;

  // The last tree grown and the index of its best node (0: none).
  const std::vector<NbvNode>& tree() const { return tree_; }
  int best() const { return best_; }

 private:
  void rebuild_maps(const PlannerInput& in);
  double uniform();  // [0, 1), from rng_ (bits, not a std distribution)
  // Rule 2: a node towards q from the nearest node, or false.
  bool extend(const Eigen::Vector2d& q, double yaw, bool seeded);
  void grow(int wanted);         // rule 2: up to `wanted` random nodes
  void score(std::size_t from);  // rule 3 for nodes [from, size)
  void choose_best();

  NbvPlannerOptions o_;
  PlannerSettings settings_;
  ExplorationMaps maps_{o_.blind_margin, o_.column_blind_margin};
  std::mt19937_64 rng_;
  double radius_ = 0.28;
  double root_clearance_ = 0.0;
  FloorMap blocked_map_;  // the view map, unknown cells occupied
  std::unique_ptr<FreeSpace> blocked_space_;
  std::unique_ptr<Obstacles> blocked_;
  std::unique_ptr<EntropyVolume> volume_;
  std::vector<Eigen::Vector2d> targets_;  // reachable cell centres
  double cell_ = 0.05;                    // m, their square's side

  std::vector<NbvNode> tree_;
  int best_ = 0;
  bool has_edge_ = false;
  Eigen::Vector2d edge_end_ = Eigen::Vector2d::Zero();
  std::vector<NbvNode> seed_;  // the rest of the best branch, in order
  int trees_ = 0, nodes_ = 0, extensions_ = 0;
};

}  // namespace ts
