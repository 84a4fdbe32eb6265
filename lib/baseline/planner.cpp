#include "baseline/planner.h"

#include <octomap/OcTree.h>

#include <cmath>

#include "baseline/frontier_planner.h"
#include "baseline/harmonic_planner.h"
#include "baseline/nbv_planner.h"
#include "baseline/potential_planner.h"
#include "core/error.h"
#include "plan/transit.h"
#include "plan/turn_rate.h"

namespace ts {

namespace {
struct Named {
  PlannerKind kind;
  const char* name;
};
// The order of planner_names().
constexpr Named kPlanners[] = {
    {PlannerKind::kTensor, "tensor"},
    {PlannerKind::kFrontier, "frontier"},
    {PlannerKind::kHarmonic, "harmonic"},
    {PlannerKind::kPotential, "potential"},
    {PlannerKind::kNbv, "nbv"},
};
}  // namespace

const char* to_string(PlannerKind kind) {
  for (const Named& p : kPlanners)
    if (p.kind == kind) return p.name;
  return "?";
}

bool parse_planner(const std::string& name, PlannerKind* kind) {
  for (const Named& p : kPlanners)
    if (name == p.name) {
      *kind = p.kind;
      return true;
    }
  return false;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> out;
  for (const Named& p : kPlanners) out.push_back(p.name);
  return out;
}

FloorMap with_robot_floor(const FloorMap& map, const Eigen::Vector2d& robot,
                          double radius) {
  FloorMap out = map;
  Grid2D<std::int8_t>& c = out.cells;
  // The robot's footprint: free.
  const double h = 0.5 * c.resolution();
  const Eigen::Vector2i q = c.world_to_cell(robot);
  const int n = static_cast<int>(std::ceil(radius / c.resolution())) + 1;
  for (int j = q.y() - n; j <= q.y() + n; ++j)
    for (int i = q.x() - n; i <= q.x() + n; ++i) {
      if (!c.inside(i, j) || c.at(i, j) != kCellUnknown) continue;
      const Eigen::Vector2d d =
          ((c.cell_center(i, j) - robot).cwiseAbs().array() - h).max(0.0);
      if (d.norm() < radius) c.at(i, j) = kCellFree;
    }
  return out;
}

FloorMap column_known_floor(const FloorMap& map, const octomap::OcTree& tree,
                            double floor_z, double epsilon,
                            double robot_height) {
  FloorMap out = map;
  Grid2D<std::int8_t>& c = out.cells;
  const double res = tree.getResolution();
  const double z0 = (std::floor((floor_z + epsilon) / res) + 0.5) * res;
  const double top = floor_z + robot_height;
  for (int j = 0; j < c.height(); ++j)
    for (int i = 0; i < c.width(); ++i) {
      if (c.at(i, j) != kCellFree) continue;
      const Eigen::Vector2d p = c.cell_center(i, j);
      for (double z = z0; z < top; z += res)
        if (!tree.search(p.x(), p.y(), z)) {
          c.at(i, j) = kCellUnknown;
          break;
        }
    }
  return out;
}

bool ExplorationMaps::update(const PlannerInput& in) {
  if (in.step == step_ && column_contact_) return false;
  const double r = in.transit.robot_radius;
  view_ = with_robot_floor(*in.map, in.pose.position(), r + blind_margin_);
  column_ = in.tree ? with_robot_floor(
                          column_known_floor(*in.map, *in.tree, in.floor_z,
                                             in.epsilon, in.robot_height),
                          in.pose.position(), r + column_blind_margin_)
                    : view_;
  if (remember_ && in.tree) {
    // Lattice keys: maps of successive steps share one lattice (map-
    // project snaps the origin to the resolution).
    Grid2D<std::int8_t>& c = column_.cells;
    const double res = c.resolution();
    auto key = [&](int i, int j) {
      const Eigen::Vector2d p = c.cell_center(i, j);
      return std::make_pair(std::lround(std::floor(p.x() / res)),
                            std::lround(std::floor(p.y() / res)));
    };
    const double reach = r + column_blind_margin_;
    for (int j = 0; j < c.height(); ++j)
      for (int i = 0; i < c.width(); ++i) {
        if (in.map->cells.at(i, j) != kCellFree) continue;
        const auto k = key(i, j);
        if ((c.cell_center(i, j) - in.pose.position()).norm() <= reach)
          visited_.insert(k);
        if (c.at(i, j) == kCellUnknown && visited_.count(k))
          c.at(i, j) = kCellFree;
      }
  }
  column_contact_ = std::make_unique<ContactTest>(column_, r);
  step_ = in.step;
  return true;
}

std::vector<FrontierCluster> ExplorationMaps::clusters(
    const PlannerInput& in, const std::vector<Eigen::Vector2d>& given_up,
    double give_up_radius, int min_cells) const {
  const ReachableSpace reach(column_, *column_contact_, in.pose.position());
  return frontier_clusters(
      column_, reach, in.pose.position(),
      [&](const Eigen::Vector2d& p) {
        if (in.inside_scene && !in.inside_scene(p)) return false;
        for (const Eigen::Vector2d& q : given_up)
          if ((p - q).norm() <= give_up_radius) return false;
        return true;
      },
      min_cells);
}

AdvectedPath timed_path(const std::vector<Eigen::Vector2d>& in,
                        const Pose2D& start, double start_time,
                        double sub_step_length, int start_frame,
                        const TransitOptions& transit) {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> arc;
  for (const Eigen::Vector2d& p : in) {
    if (!points.empty() && (p - points.back()).norm() < 1e-9) continue;
    arc.push_back(points.empty() ? 0.0
                                 : arc.back() + (p - points.back()).norm());
    points.push_back(p);
  }
  if (points.empty()) points.push_back(start.position()), arc.push_back(0.0);
  AdvectedPath out =
      stamp_polyline(&points, &arc, start, start_time, sub_step_length,
                     start_frame, transit.speed);
  limit_turn_rate(&out, start.yaw, transit.angular_speed, sub_step_length);
  return out;
}

std::unique_ptr<BaselinePlanner> make_planner(PlannerKind kind,
                                              const PlannerSettings& settings) {
  switch (kind) {
    case PlannerKind::kFrontier:
      return std::make_unique<FrontierPlanner>();
    case PlannerKind::kHarmonic:
      return std::make_unique<HarmonicPlanner>();
    case PlannerKind::kPotential:
      return std::make_unique<PotentialPlanner>(PotentialPlannerOptions{},
                                                settings.seed);
    case PlannerKind::kNbv:
      return std::make_unique<NbvPlanner>(NbvPlannerOptions{}, settings);
    case PlannerKind::kTensor:
      break;
  }
  throw Error("--planner", std::string("no baseline object for planner '") +
                               to_string(kind) + "'");
}

}  // namespace ts
