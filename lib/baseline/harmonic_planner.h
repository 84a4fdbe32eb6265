#pragma once
// The `harmonic` baseline: exploration along the gradient of a harmonic
// potential.
//
// Source: E. Shade and P. Newman, "Choosing where to go: complete 3D
// exploration with stereo", ICRA 2011 (after Connolly et al. 1990's
// harmonic path planning): a potential that solves Laplace's equation on
// the free space, 1 on obstacles and 0 on the frontier, has no local
// minima inside the free space, so following its negative gradient from
// anywhere leads to a frontier. Our own implementation on the loop's floor
// map (the paper's is a 3D field; ours is the robot's 2D floor).
//
// The rule, exactly (one call per sub-step of explore's loop):
//  1. Frontier: the clusters of the column-known floor map
//     (ExplorationMaps of baseline/planner.h, as frontier_planner.h rule 1,
//     given-up points excluded), remembering the floor the robot stood
//     next to (ExplorationMaps `remember`: phi's zero set would otherwise
//     be the unseen ring around the robot). None reached from the robot:
//     done.
//  2. Domain D: the cells whose centre the robot disc can take, on the
//     loop's floor map with the robot's own floor (ExplorationMaps::view)
//     whose unknown cells count as occupied (the disc stays in known free
//     space, as plan/transit.h rule 0), 8-connected to the robot
//     (ReachableSpace). Goal cells G: the cells of D within goal_radius of
//     a frontier cell (none: the cell of D nearest to the nearest frontier
//     cell of each cluster).
//  3. Potential phi: phi = 0 on G, phi = 1 on every cell outside D, and the
//     5-point discrete Laplacian of phi is 0 on D \ G; the SPD system
//     (4 phi_i - sum of the 4 neighbours = the Dirichlet values) is solved
//     by sparse Cholesky (CHOLMOD through Eigen, the solver field-interp's
//     reference solve uses). Solved at the first sub-step of every time
//     step (the map is new).
//  4. Path: from the robot, steps of `step` metres along -grad phi (the
//     gradient of phi's bilinear interpolation of the cell-centre values,
//     normalised), until the step lands in a cell of G, phi stops
//     decreasing, the disc would touch an occupied or unknown cell
//     (ContactTest), or `horizon` metres; timed by timed_path (speed, turn-
//     rate limit; the executed part is one sub-step). A step that would
//     leave D ends the path.
//  5. Giving up: when the path has (nearly) no length for `patience`
//     consecutive sub-steps, the frontier cell nearest to the robot is
//     given up (unknown cells within give_up_radius of it no longer count)
//     and phi is solved again.
// Motion is counted as mode "field" (a potential field). Deterministic.

#include <Eigen/Core>
#include <vector>

#include "baseline/planner.h"

namespace ts {

struct HarmonicPlannerOptions {
  double blind_margin = 0.4;         // m, ExplorationMaps
  double column_blind_margin = 1.0;  // m, ExplorationMaps
  int min_cells = 1;                 // frontier clusters smaller are ignored
  double goal_radius = 0.4;          // m, rule 2
  double step = 0.05;                // m, rule 4
  double horizon = 1.5;              // m, rule 4
  int patience = 5;                  // sub-steps, rule 5
  double give_up_radius = 0.5;       // m, rule 5
};

class HarmonicPlanner : public BaselinePlanner {
 public:
  explicit HarmonicPlanner(const HarmonicPlannerOptions& options = {})
      : o_(options) {}
  PlannerKind kind() const override { return PlannerKind::kHarmonic; }
  PlannerStep plan(const PlannerInput& in) override;
  // "solves" of the potential, "given_up" frontier points.
  std::vector<std::pair<std::string, int>> counters() const override;
  // The potential of the last solve on the map's grid (row-major; 1
  // outside D), for pictures and tests.
  const std::vector<double>& potential() const { return phi_; }

 private:
  // Rules 2-3 for `clusters`; false when D holds no goal cell.
  bool solve(const PlannerInput& in,
             const std::vector<FrontierCluster>& clusters);
  double phi_at(const Eigen::Vector2d& p) const;
  Eigen::Vector2d gradient_at(const Eigen::Vector2d& p) const;

  HarmonicPlannerOptions o_;
  ExplorationMaps maps_{o_.blind_margin, o_.column_blind_margin, true};
  GridGeometry grid_;
  std::vector<double> phi_;
  std::vector<std::uint8_t> goal_, domain_;
  std::unique_ptr<ContactTest> blocked_;  // occupied or unknown
  bool solved_ = false;
  int still_ = 0;  // sub-steps in a row without motion
  std::vector<Eigen::Vector2d> given_up_;
  int solves_ = 0;
};

}  // namespace ts
