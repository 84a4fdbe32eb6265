#include "baseline/harmonic_planner.h"

#include <cmath>
#include <limits>

#include "field/vector_fields.h"

namespace ts {

namespace {
// The view map with its unknown cells occupied (rule 2).
FloorMap unknown_as_occupied(const FloorMap& map) {
  FloorMap out = map;
  for (std::int8_t& v : out.cells.data())
    if (v == kCellUnknown) v = kCellOccupied;
  return out;
}
}  // namespace

bool HarmonicPlanner::solve(const PlannerInput& in,
                            const std::vector<FrontierCluster>& clusters) {
  ++solves_;
  const FloorMap blocked = unknown_as_occupied(maps_.view());
  blocked_ = std::make_unique<ContactTest>(blocked, in.transit.robot_radius);
  const ReachableSpace reach(blocked, *blocked_, in.pose.position());
  grid_ = blocked.cells.geometry();
  const int w = grid_.width, h = grid_.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  domain_.assign(n, 0);
  goal_.assign(n, 0);
  phi_.assign(n, 1.0);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      if (reach.cells().at(i, j))
        domain_[static_cast<std::size_t>(j) * w + i] = 1;
  // Goal cells: D within goal_radius of a frontier cell.
  const int r = static_cast<int>(std::ceil(o_.goal_radius / grid_.resolution));
  bool any = false;
  for (const FrontierCluster& c : clusters) {
    if (!std::isfinite(c.distance)) continue;
    bool in_cluster = false;
    for (const Eigen::Vector2d& f : c.cells) {
      const Eigen::Vector2i q = grid_.world_to_cell(f);
      for (int j = q.y() - r; j <= q.y() + r; ++j)
        for (int i = q.x() - r; i <= q.x() + r; ++i) {
          if (i < 0 || j < 0 || i >= w || j >= h) continue;
          const std::size_t k = static_cast<std::size_t>(j) * w + i;
          if (domain_[k] &&
              (grid_.cell_center(i, j) - f).norm() <= o_.goal_radius + 1e-9)
            goal_[k] = 1, in_cluster = true;
        }
    }
    if (!in_cluster) {
      // The cell of D nearest to the cluster's nearest cell.
      double best = std::numeric_limits<double>::infinity();
      std::size_t pick = n;
      for (std::size_t k = 0; k < n; ++k) {
        if (!domain_[k]) continue;
        const double d = (grid_.cell_center(static_cast<int>(k % w),
                                            static_cast<int>(k / w)) -
                          c.nearest)
                             .norm();
        if (d < best) best = d, pick = k;
      }
      if (pick < n) goal_[pick] = 1, in_cluster = true;
    }
    any = any || in_cluster;
  }
  if (!any) return false;
  // Rule 3: Laplace on D \ G, 0 on G, 1 elsewhere and beyond the map.
  std::vector<std::uint8_t> unknown(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (goal_[k]) phi_[k] = 0.0;
    unknown[k] = domain_[k] && !goal_[k];
  }
  phi_ = solve_laplace_dirichlet(grid_, unknown, phi_, 1.0, "harmonic");
  return true;
}

// Bilinear interpolation of the cell-centre values (outside the grid: 1).
double HarmonicPlanner::phi_at(const Eigen::Vector2d& p) const {
  const double u = (p.x() - grid_.origin.x()) / grid_.resolution - 0.5,
               v = (p.y() - grid_.origin.y()) / grid_.resolution - 0.5;
  const int i = static_cast<int>(std::floor(u)),
            j = static_cast<int>(std::floor(v));
  const double fu = u - i, fv = v - j;
  auto at = [&](int a, int c) {
    if (a < 0 || c < 0 || a >= grid_.width || c >= grid_.height) return 1.0;
    return phi_[static_cast<std::size_t>(c) * grid_.width + a];
  };
  return (1 - fu) * (1 - fv) * at(i, j) + fu * (1 - fv) * at(i + 1, j) +
         (1 - fu) * fv * at(i, j + 1) + fu * fv * at(i + 1, j + 1);
}

Eigen::Vector2d HarmonicPlanner::gradient_at(const Eigen::Vector2d& p) const {
  const double u = (p.x() - grid_.origin.x()) / grid_.resolution - 0.5,
               v = (p.y() - grid_.origin.y()) / grid_.resolution - 0.5;
  const int i = static_cast<int>(std::floor(u)),
            j = static_cast<int>(std::floor(v));
  const double fu = u - i, fv = v - j;
  auto at = [&](int a, int c) {
    if (a < 0 || c < 0 || a >= grid_.width || c >= grid_.height) return 1.0;
    return phi_[static_cast<std::size_t>(c) * grid_.width + a];
  };
  const double p00 = at(i, j), p10 = at(i + 1, j), p01 = at(i, j + 1),
               p11 = at(i + 1, j + 1);
  return Eigen::Vector2d((1 - fv) * (p10 - p00) + fv * (p11 - p01),
                         (1 - fu) * (p01 - p00) + fu * (p11 - p10)) /
         grid_.resolution;
}

PlannerStep HarmonicPlanner::plan(const PlannerInput& in) {
  PlannerStep out;
  out.mode = MotionMode::kField;
  if (maps_.update(in)) solved_ = false;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const std::vector<FrontierCluster> cs =
        maps_.clusters(in, given_up_, o_.give_up_radius, o_.min_cells);
    bool reachable = false;
    for (const FrontierCluster& c : cs) reachable |= std::isfinite(c.distance);
    if (!reachable) {
      out.done = true;
      if (!given_up_.empty())
        for (const FrontierCluster& c :
             maps_.clusters(in, {}, o_.give_up_radius, o_.min_cells))
          if (std::isfinite(c.distance)) out.given_up_left = true;
      out.note = "no reachable frontier left";
      return out;
    }
    if (!solved_) {
      solved_ = solve(in, cs);
      if (!solved_) {
        out.note = "no goal cell the robot can reach";
        return out;  // stands
      }
    }
    // Rule 4.
    std::vector<Eigen::Vector2d> points{in.pose.position()};
    Eigen::Vector2d p = in.pose.position();
    double f = phi_at(p), travelled = 0.0;
    while (travelled < o_.horizon - 1e-9) {
      const Eigen::Vector2i c = grid_.world_to_cell(p);
      if (c.x() >= 0 && c.y() >= 0 && c.x() < grid_.width &&
          c.y() < grid_.height &&
          goal_[static_cast<std::size_t>(c.y()) * grid_.width + c.x()])
        break;
      const Eigen::Vector2d g = gradient_at(p);
      if (!(g.norm() > 0)) break;
      const Eigen::Vector2d q = p - o_.step * g.normalized();
      const Eigen::Vector2i cq = grid_.world_to_cell(q);
      if (cq.x() < 0 || cq.y() < 0 || cq.x() >= grid_.width ||
          cq.y() >= grid_.height ||
          !domain_[static_cast<std::size_t>(cq.y()) * grid_.width + cq.x()])
        break;
      const double fq = phi_at(q);
      if (!(fq < f) || blocked_->touches(q)) break;
      points.push_back(q);
      p = q;
      f = fq;
      travelled += o_.step;
    }
    out.path = timed_path(points, in.pose, in.start_time, in.sub_step_length,
                          in.sub_step, in.transit);
    if (out.path.length > 0.01) {
      still_ = 0;
      return out;
    }
    // Rule 5.
    if (++still_ < o_.patience) return out;
    still_ = 0;
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector2d pick = in.pose.position();
    for (const FrontierCluster& c : cs)
      for (const Eigen::Vector2d& q : c.cells)
        if ((q - in.pose.position()).norm() < best)
          best = (q - in.pose.position()).norm(), pick = q;
    given_up_.push_back(pick);
    out.note = "gave up the frontier at (" + std::to_string(pick.x()) + ", " +
               std::to_string(pick.y()) + ")";
    solved_ = false;
  }
  return out;
}

std::vector<std::pair<std::string, int>> HarmonicPlanner::counters() const {
  return {{"solves", solves_},
          {"given_up", static_cast<int>(given_up_.size())}};
}

}  // namespace ts
