#include "baseline/planner.h"

#include <octomap/OcTree.h>

#include <cmath>

#include "baseline/frontier_planner.h"
#include "core/error.h"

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

std::unique_ptr<BaselinePlanner> make_planner(PlannerKind kind,
                                              const PlannerSettings& settings) {
  (void)settings;
  switch (kind) {
    case PlannerKind::kFrontier:
      return std::make_unique<FrontierPlanner>();
    case PlannerKind::kTensor:
      break;
  }
  throw Error("--planner", std::string("no baseline object for planner '") +
                               to_string(kind) + "'");
}

}  // namespace ts
