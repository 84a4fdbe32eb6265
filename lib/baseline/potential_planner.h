#pragma once
// The `potential` baseline: an artificial potential field with random-walk
// escapes from local minima.
//
// Source: O. Khatib, "Real-time obstacle avoidance for manipulators and
// mobile robots", IJRR 5(1), 1986 (attractive and repulsive potentials),
// with the random-walk escape of Barraquand & Latombe's randomized path
// planner (IJRR 1991) as the standard way out of a local minimum. Our own
// implementation on the loop's floor map; as the paper's Fig. 2a, the
// repulsion acts along the surface normals of the known walls (the
// gradient of the distance to the nearest occupied cell).
//
// The rule, exactly (one call per sub-step of explore's loop):
//  1. Goal: the nearest frontier cell (least geodesic distance; ties: the
//     earlier cluster) of the column-known floor map (ExplorationMaps of
//     baseline/planner.h, remembering the floor the robot stood next to,
//     given-up goals excluded), chosen at the first sub-step of every time
//     step. None reached: done.
//  2. Force at p: F = k_att (g - p) / |g - p| (a conic attraction of unit
//     strength) + sum over the walls of k_rep (1/rho - 1/rho0) / rho^2 n,
//     with rho the clearance of the robot disc at p (distance from p to
//     the nearest occupied cell centre minus the base radius, at least
//     1 cm) and n the unit normal pointing away from the wall (the
//     distance field's gradient, central differences), for rho < rho0.
//  3. Path: steps of `step` metres along F / |F| from the robot, until the
//     disc would touch an occupied or unknown cell (ContactTest on the view
//     map with unknown cells occupied: the disc stays in known free
//     space), the goal is within arrive_distance, |F| < 1e-6, or `horizon`
//     metres; timed by timed_path.
//  4. Local minimum: the robot moved less than `stall_distance` over the
//     last `stall_substeps` sub-steps away from the goal: the next
//     `escape_steps` steps are a random walk instead (a direction drawn
//     uniformly, kept while it is free, re-drawn when the disc would touch;
//     the generator is seeded by PlannerSettings::seed, so runs repeat).
//     Each such walk counts as one escape.
//  5. Giving up: a goal the robot started `patience` sub-steps within
//     arrive_distance of is given up (give_up_radius), as frontier's rule 4;
//     and after max_escapes escapes towards the same goal.
// Motion is counted as mode "field".

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "baseline/planner.h"
#include "core/grid2d.h"

namespace ts {

struct PotentialPlannerOptions {
  double blind_margin = 0.4;         // m, ExplorationMaps
  double column_blind_margin = 1.0;  // m, ExplorationMaps
  int min_cells = 1;
  double k_att = 1.0;      // attraction (unit force)
  double k_rep = 0.02;     // repulsion gain (m^2 per force unit)
  double rho0 = 0.6;       // m, repulsion range of a wall (clearance)
  double step = 0.05;      // m
  double horizon = 1.0;    // m
  int stall_substeps = 5;  // rule 4 window
  double stall_distance = 0.1;  // m
  int escape_steps = 30;   // random-walk steps of one escape (1.5 m)
  int max_escapes = 4;     // per goal, rule 5
  int patience = 5;        // rule 5
  double give_up_radius = 0.5;  // m
};

class PotentialPlanner : public BaselinePlanner {
 public:
  explicit PotentialPlanner(const PotentialPlannerOptions& options = {},
                            std::uint64_t seed = 0)
      : o_(options), rng_(seed) {}
  PlannerKind kind() const override { return PlannerKind::kPotential; }
  PlannerStep plan(const PlannerInput& in) override;
  // "escapes" (random walks), "given_up" goals.
  std::vector<std::pair<std::string, int>> counters() const override;
  // Rule 2's force at p on the current maps (tests, pictures).
  Eigen::Vector2d force(const Eigen::Vector2d& p) const;

 private:
  bool choose_goal(const PlannerInput& in, PlannerStep* out);
  void give_up();
  double uniform();  // [0, 1), from rng_ (bits, not a std distribution)
  double clearance(const Eigen::Vector2d& p) const;

  PotentialPlannerOptions o_;
  ExplorationMaps maps_{o_.blind_margin, o_.column_blind_margin, true};
  std::mt19937_64 rng_;
  double radius_ = 0.28;
  Grid2D<float> distance_;  // cells, to the nearest occupied cell centre
  std::unique_ptr<ContactTest> blocked_;
  bool has_goal_ = false;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  int at_goal_ = 0, goal_escapes_ = 0;
  std::deque<Eigen::Vector2d> recent_;  // robot positions, last sub-steps
  std::vector<Eigen::Vector2d> given_up_;
  int escapes_ = 0;
};

}  // namespace ts
