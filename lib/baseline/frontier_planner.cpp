#include "baseline/frontier_planner.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace ts {

std::vector<FrontierCluster> FrontierPlanner::clusters(const PlannerInput& in,
                                                       bool skip) const {
  return maps_.clusters(in, skip ? given_up_ : std::vector<Eigen::Vector2d>(),
                        o_.give_up_radius, o_.min_cells);
}

void FrontierPlanner::give_up() {
  if (!has_goal_) return;
  given_up_.push_back(goal_);
  has_goal_ = false;
  at_goal_ = 0;
}

// Rule 2 (false and `out` done: rule 5).
bool FrontierPlanner::choose_goal(const PlannerInput& in, PlannerStep* out) {
  const std::vector<FrontierCluster> cs = clusters(in, true);
  const double res = in.map->cells.resolution();
  double best = std::numeric_limits<double>::infinity();
  const FrontierCluster* pick = nullptr;
  for (const FrontierCluster& c : cs) {
    if (!std::isfinite(c.distance)) continue;
    const double cost = o_.distance_weight * c.distance -
                        o_.size_weight * static_cast<double>(c.cells.size()) *
                            res;
    if (cost < best) {
      best = cost;
      pick = &c;
    }
  }
  if (!pick) {
    out->done = true;
    out->note = "no reachable frontier left (" + std::to_string(cs.size()) +
                " clusters, " + std::to_string(given_up_.size()) +
                " goals given up)";
    if (!given_up_.empty())
      for (const FrontierCluster& c : clusters(in, false))
        if (std::isfinite(c.distance)) out->given_up_left = true;
    has_goal_ = false;
    return false;
  }
  // A goal that moved by more than give_up_radius is a new one (the middle
  // of a cluster shifts a little as the map grows: the same goal).
  if (!has_goal_ || (pick->middle - goal_).norm() > o_.give_up_radius) {
    goal_step_ = in.step;
    at_goal_ = 0;
    ++goals_;
  }
  has_goal_ = true;
  goal_ = pick->middle;
  out->note = "frontier goal (" + std::to_string(goal_.x()) + ", " +
              std::to_string(goal_.y()) + ") of " +
              std::to_string(pick->cells.size()) + " cells at " +
              std::to_string(pick->distance) + " m";
  return true;
}

PlannerStep FrontierPlanner::plan(const PlannerInput& in) {
  PlannerStep out;
  out.mode = MotionMode::kFrontier;
  maps_.update(in);
  // Rule 4: patience at the goal, and no progress.
  if (has_goal_ && (in.pose.position() - goal_).norm() <=
                       in.transit.arrive_distance + 1e-9 &&
      ++at_goal_ >= o_.patience)
    give_up();
  if (has_goal_ && in.step - goal_step_ >= o_.max_goal_steps) give_up();
  bool chosen = false;
  if (!has_goal_ || in.first_sub_step) {
    if (!choose_goal(in, &out)) return out;
    chosen = true;
  }
  // At most a few goals per sub-step: a goal given up for want of a path,
  // or reached, makes way for the next best one.
  for (int attempt = 0; attempt < 4; ++attempt) {
    AdvectedPath path;
    bool ok = true;
    try {
      path = plan_transit(maps_.view(), in.pose, goal_, in.start_time,
                          in.sub_step_length, in.sub_step, in.transit);
    } catch (const Error& e) {
      ok = false;
      out.note = "no path to the frontier goal: " + e.message();
      give_up();
    }
    if (ok && (path.length > 1e-6 || chosen)) {
      // A path, or a goal chosen on this very map that the robot stands at
      // already: it stands and scans (rule 4 counts the sub-steps).
      out.path = std::move(path);
      return out;
    }
    // Arrived at a goal of an earlier choice, or no path: choose again.
    if (!choose_goal(in, &out)) return out;
    chosen = true;
  }
  return out;  // no poses: stands
}

std::vector<std::pair<std::string, int>> FrontierPlanner::counters() const {
  return {{"goals", goals_}, {"given_up", static_cast<int>(given_up_.size())}};
}

}  // namespace ts
