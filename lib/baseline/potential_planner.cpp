#include "baseline/potential_planner.h"

#include <cmath>
#include <limits>

#include "topo/free_space.h"

namespace ts {

double PotentialPlanner::uniform() {
  return static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0);
}

void PotentialPlanner::give_up() {
  if (!has_goal_) return;
  given_up_.push_back(goal_);
  has_goal_ = false;
  at_goal_ = 0;
  goal_escapes_ = 0;
}

bool PotentialPlanner::choose_goal(const PlannerInput& in, PlannerStep* out) {
  const std::vector<FrontierCluster> cs =
      maps_.clusters(in, given_up_, o_.give_up_radius, o_.min_cells);
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d pick = Eigen::Vector2d::Zero();
  for (const FrontierCluster& c : cs)
    if (c.distance < best) best = c.distance, pick = c.nearest;
  if (!std::isfinite(best)) {
    out->done = true;
    if (!given_up_.empty())
      for (const FrontierCluster& c :
           maps_.clusters(in, {}, o_.give_up_radius, o_.min_cells))
        if (std::isfinite(c.distance)) out->given_up_left = true;
    has_goal_ = false;
    return false;
  }
  if (!has_goal_ || (pick - goal_).norm() > o_.give_up_radius)
    at_goal_ = 0, goal_escapes_ = 0;
  has_goal_ = true;
  goal_ = pick;
  return true;
}

// Clearance of the disc at p (m): distance field, bilinear.
double PotentialPlanner::clearance(const Eigen::Vector2d& p) const {
  const GridGeometry& g = distance_.geometry();
  const Eigen::Vector2i c = g.world_to_cell(p);
  if (c.x() < 0 || c.y() < 0 || c.x() >= g.width || c.y() >= g.height)
    return 0.0;
  const double d = distance_.at(c.x(), c.y());
  if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
  return d * g.resolution - radius_;
}

Eigen::Vector2d PotentialPlanner::force(const Eigen::Vector2d& p) const {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  if (has_goal_ && (goal_ - p).norm() > 1e-9)
    f += o_.k_att * (goal_ - p).normalized();
  const double rho = std::max(0.01, clearance(p));
  if (rho < o_.rho0) {
    // The wall's normal: the distance field's gradient (central
    // differences, one cell apart).
    const double h = distance_.geometry().resolution;
    const Eigen::Vector2d n(clearance(p + Eigen::Vector2d(h, 0)) -
                                clearance(p - Eigen::Vector2d(h, 0)),
                            clearance(p + Eigen::Vector2d(0, h)) -
                                clearance(p - Eigen::Vector2d(0, h)));
    if (n.allFinite() && n.norm() > 0)
      f += o_.k_rep * (1.0 / rho - 1.0 / o_.rho0) / (rho * rho) *
           n.normalized();
  }
  return f;
}

PlannerStep PotentialPlanner::plan(const PlannerInput& in) {
  PlannerStep out;
  out.mode = MotionMode::kField;
  radius_ = in.transit.robot_radius;
  if (maps_.update(in)) {
    FloorMap blocked = maps_.view();
    for (std::int8_t& v : blocked.cells.data())
      if (v == kCellUnknown) v = kCellOccupied;
    blocked_ = std::make_unique<ContactTest>(blocked, radius_);
    distance_ = obstacle_distance(FreeSpace(maps_.view()));
  }
  // Rule 5.
  if (has_goal_ && (in.pose.position() - goal_).norm() <=
                       in.transit.arrive_distance + 1e-9 &&
      ++at_goal_ >= o_.patience)
    give_up();
  if (has_goal_ && goal_escapes_ >= o_.max_escapes) give_up();
  if ((!has_goal_ || in.first_sub_step) && !choose_goal(in, &out)) {
    out.note = "no reachable frontier left";
    return out;
  }
  // Rule 4: a local minimum?
  recent_.push_back(in.pose.position());
  while (static_cast<int>(recent_.size()) > o_.stall_substeps + 1)
    recent_.pop_front();
  bool escape = false;
  if (static_cast<int>(recent_.size()) > o_.stall_substeps &&
      (in.pose.position() - goal_).norm() > in.transit.arrive_distance) {
    double moved = 0.0;
    for (std::size_t k = 1; k < recent_.size(); ++k)
      moved += (recent_[k] - recent_[k - 1]).norm();
    escape = moved < o_.stall_distance;
  }
  std::vector<Eigen::Vector2d> points{in.pose.position()};
  Eigen::Vector2d p = in.pose.position();
  if (escape) {
    ++escapes_;
    ++goal_escapes_;
    recent_.clear();
    double angle = 2.0 * 3.14159265358979323846 * uniform();
    for (int k = 0, tries = 0; k < o_.escape_steps && tries < 200; ++tries) {
      const Eigen::Vector2d q =
          p + o_.step * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      if (blocked_->touches(q)) {
        angle = 2.0 * 3.14159265358979323846 * uniform();
        continue;
      }
      points.push_back(q);
      p = q;
      ++k;
    }
    out.note = "escape " + std::to_string(escapes_) + ": random walk of " +
               std::to_string(points.size() - 1) + " steps";
  } else {
    for (double travelled = 0.0; travelled < o_.horizon - 1e-9;
         travelled += o_.step) {
      if ((goal_ - p).norm() <= in.transit.arrive_distance) break;
      const Eigen::Vector2d f = force(p);
      if (!(f.norm() > 1e-6)) break;
      const Eigen::Vector2d q = p + o_.step * f.normalized();
      if (blocked_->touches(q)) break;
      points.push_back(q);
      p = q;
    }
  }
  out.path = timed_path(points, in.pose, in.start_time, in.sub_step_length,
                        in.sub_step, in.transit);
  return out;
}

std::vector<std::pair<std::string, int>> PotentialPlanner::counters() const {
  return {{"escapes", escapes_},
          {"given_up", static_cast<int>(given_up_.size())}};
}

}  // namespace ts
