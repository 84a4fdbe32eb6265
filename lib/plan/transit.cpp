#include "plan/transit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/parse.h"
#include "plan/obstacle_clearance.h"
#include "plan/route_plan.h"
#include "plan/route_plan.h"
#include "plan/turn_rate.h"
#include "topo/free_space.h"

namespace ts {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Path clearance is reported up to this distance (metres), as path-advect.
constexpr double kClearanceReach = 1.0;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << v;
  return s.str();
}
std::string fmt_point(const Eigen::Vector2d& p) {
  return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ")";
}

// Rule 1: the drivable cells as a floor map (drivable: free, else
// occupied), on the grid of `map`.
FloorMap drivable_map(const FloorMap& map, const ContactTest& contact,
                      const Eigen::Vector2d& start, std::size_t* count) {
  const FreeSpace space(map);
  const ReachableSpace reach(map, contact, start);
  const GridGeometry& g = map.cells.geometry();
  FloorMap out = map;
  *count = 0;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const bool ok = reach.reachable(g.cell_center(i, j));
      out.cells.at(i, j) = ok ? kCellFree : kCellOccupied;
      if (ok) ++*count;
    }
  const Eigen::Vector2i s = g.world_to_cell(start);
  if (!contact.touches(g.cell_center(s.x(), s.y()))) return out;
  // The window: no nearer to a wall than the robot stands (so that the
  // path leaves the wall instead of running along it).
  const Obstacles obstacles(space);
  const double window_reach = 2.0 * contact.radius() + 2.0 * g.resolution;
  const double c0 =
      std::min(obstacles.clearance(start, start, window_reach), contact.radius());
  // Just wide enough to get clear: the missing clearance plus two cells.
  const int w =
      static_cast<int>(std::ceil((contact.radius() - c0) / g.resolution)) + 2;
  const auto free = static_cast<std::uint8_t>(SpaceClass::kFree);
  for (int j = std::max(0, s.y() - w); j <= std::min(g.height - 1, s.y() + w);
       ++j)
    for (int i = std::max(0, s.x() - w); i <= std::min(g.width - 1, s.x() + w);
         ++i) {
      if (space.classes().at(i, j) != free) continue;
      const Eigen::Vector2d c = g.cell_center(i, j);
      if (obstacles.clearance(c, c, window_reach) >= c0 - 1e-9 ||
          (i == s.x() && j == s.y()))
        out.cells.at(i, j) = kCellFree;
    }
  return out;
}

// Rule 5: the first parameter u in [0, 1] at which a + u (b - a) is within
// r of c, or -1 when the segment never comes that near.
double first_within(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    const Eigen::Vector2d& c, double r) {
  if ((a - c).norm() <= r) return 0.0;
  const Eigen::Vector2d d = b - a, f = a - c;
  const double qa = d.squaredNorm(), qb = 2.0 * f.dot(d),
               qc = f.squaredNorm() - r * r;
  if (qa == 0.0) return -1.0;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc < 0.0) return -1.0;
  const double u = (-qb - std::sqrt(disc)) / (2.0 * qa);
  return u >= 0.0 && u <= 1.0 ? u : -1.0;
}

}  // namespace

void TransitOptions::validate() const {
  if (!(std::isfinite(speed) && speed > 0))
    throw Error("--speed", "must be > 0 m/s");
  if (!(std::isfinite(robot_radius) && robot_radius >= 0))
    throw Error("--robot-radius", "must be >= 0 metres");
  if (!(std::isfinite(arrive_distance) && arrive_distance >= 0))
    throw Error("--arrive-distance", "must be >= 0 metres");
  if (!(std::isfinite(step) && step > 0 && step <= 1))
    throw Error("--step", "must lie in (0, 1] metres");
  if (!std::isfinite(angular_speed))
    throw Error("--angular-speed", "must be finite (<= 0: no turn-rate limit)");
  start_zone.validate();
}

// Rule 6 after the subdivision (transit.h stamp_polyline).
AdvectedPath stamp_polyline(std::vector<Eigen::Vector2d>* points_io,
                            std::vector<double>* arc_io, const Pose2D& start,
                            double start_time, double sub_step,
                            int start_frame, double speed) {
  std::vector<Eigen::Vector2d>& points = *points_io;
  std::vector<double>& arc = *arc_io;
  AdvectedPath out;
  out.start_frame = start_frame;
  out.start_time = start_time;
  // Insert the sub-step end.
  const double s_exec = speed * sub_step;
  out.sub_step_end = points.size() - 1;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    if (arc[k] == s_exec) {
      out.sub_step_end = k;
      break;
    }
    if (arc[k] < s_exec && s_exec < arc[k + 1]) {
      const double u = (s_exec - arc[k]) / (arc[k + 1] - arc[k]);
      points.insert(points.begin() + static_cast<std::ptrdiff_t>(k + 1),
                    points[k] + u * (points[k + 1] - points[k]));
      arc.insert(arc.begin() + static_cast<std::ptrdiff_t>(k + 1), s_exec);
      out.sub_step_end = k + 1;
      break;
    }
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    double yaw = start.yaw;
    if (k + 1 < points.size()) {
      const Eigen::Vector2d d = points[k + 1] - points[k];
      yaw = std::atan2(d.y(), d.x());
    } else if (k > 0) {
      const Eigen::Vector2d d = points[k] - points[k - 1];
      yaw = std::atan2(d.y(), d.x());
    }
    StampedPose p;
    p.time = k == out.sub_step_end && s_exec <= arc.back() && k > 0
                 ? start_time + sub_step
                 : start_time + arc[k] / speed;
    p.pose = Pose3D::from_2d({points[k].x(), points[k].y(), yaw});
    out.poses.push_back(p);
  }
  out.length = arc.back();
  out.duration = out.poses.back().time - out.poses.front().time;
  return out;
}

namespace {

// Per map cell, the 3-4 chamfer distance (metres) to the nearest cell
// holding a skeleton point (rule 3' of plan_skeleton_path).
std::vector<double> skeleton_distance(const GridGeometry& g,
                                      const SkeletonCorridor& skeleton) {
  const double big = 1e30;
  std::vector<double> d(static_cast<std::size_t>(g.width) * g.height, big);
  auto mark = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2i c = g.world_to_cell(p);
    if (c.x() >= 0 && c.y() >= 0 && c.x() < g.width && c.y() < g.height)
      d[static_cast<std::size_t>(c.y()) * g.width + c.x()] = 0.0;
  };
  for (const std::vector<Eigen::Vector2d>& line : skeleton.polylines) {
    for (std::size_t k = 0; k < line.size(); ++k) {
      mark(line[k]);
      if (k + 1 == line.size()) break;
      const double len = (line[k + 1] - line[k]).norm();
      const int n = static_cast<int>(std::ceil(len / (0.5 * g.resolution)));
      for (int q = 1; q < n; ++q)
        mark(line[k] + (line[k + 1] - line[k]) * (static_cast<double>(q) / n));
    }
  }
  // Two chamfer passes (3-4 mask: side res, diagonal 4/3 res).
  const double a = g.resolution, b = g.resolution * 4.0 / 3.0;
  auto at = [&](int i, int j) -> double& {
    return d[static_cast<std::size_t>(j) * g.width + i];
  };
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      double& v = at(i, j);
      if (i > 0) v = std::min(v, at(i - 1, j) + a);
      if (j > 0) {
        v = std::min(v, at(i, j - 1) + a);
        if (i > 0) v = std::min(v, at(i - 1, j - 1) + b);
        if (i + 1 < g.width) v = std::min(v, at(i + 1, j - 1) + b);
      }
    }
  for (int j = g.height - 1; j >= 0; --j)
    for (int i = g.width - 1; i >= 0; --i) {
      double& v = at(i, j);
      if (i + 1 < g.width) v = std::min(v, at(i + 1, j) + a);
      if (j + 1 < g.height) {
        v = std::min(v, at(i, j + 1) + a);
        if (i + 1 < g.width) v = std::min(v, at(i + 1, j + 1) + b);
        if (i > 0) v = std::min(v, at(i - 1, j + 1) + b);
      }
    }
  return d;
}

// Rule 3': the least-cost path over the drivable cells from the start cell
// to `goal` (cell centres, start cell first), or empty when unreachable.
std::vector<Eigen::Vector2d> skeleton_cell_path(const FloorMap& drivable,
                                                const std::vector<double>& dist,
                                                const Eigen::Vector2d& p0,
                                                int goal, double weight) {
  const GridGeometry& g = drivable.cells.geometry();
  const int n = g.width * g.height;
  auto free = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < g.width && j < g.height &&
           drivable.cells.at(i, j) == kCellFree;
  };
  const Eigen::Vector2i s = g.world_to_cell(p0);
  if (!free(s.x(), s.y())) return {};
  std::vector<double> cost(static_cast<std::size_t>(n), kInf);
  std::vector<int> parent(static_cast<std::size_t>(n), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  const int start = s.y() * g.width + s.x();
  cost[static_cast<std::size_t>(start)] = 0.0;
  queue.push({0.0, start});
  while (!queue.empty()) {
    const auto [c, cell] = queue.top();
    queue.pop();
    if (c > cost[static_cast<std::size_t>(cell)]) continue;
    if (cell == goal) break;
    const int i = cell % g.width, j = cell / g.width;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if (!di && !dj) continue;
        const int ni = i + di, nj = j + dj;
        if (!free(ni, nj)) continue;
        if (di && dj && !(free(i + di, j) && free(i, j + dj))) continue;
        const int next = nj * g.width + ni;
        const double len = (di && dj ? std::sqrt(2.0) : 1.0) * g.resolution;
        const double w =
            1.0 + weight * 0.5 *
                      (dist[static_cast<std::size_t>(cell)] +
                       dist[static_cast<std::size_t>(next)]);
        const double nc = c + len * w;
        if (nc < cost[static_cast<std::size_t>(next)]) {
          cost[static_cast<std::size_t>(next)] = nc;
          parent[static_cast<std::size_t>(next)] = cell;
          queue.push({nc, next});
        }
      }
  }
  if (goal < 0 || !std::isfinite(cost[static_cast<std::size_t>(goal)]))
    return {};
  std::vector<Eigen::Vector2d> path;
  for (int c = goal; c >= 0; c = parent[static_cast<std::size_t>(c)])
    path.push_back(g.cell_center(c % g.width, c / g.width));
  std::reverse(path.begin(), path.end());
  return path;
}

// Rule 0 (unknown_blocks): `map` with its unknown cells occupied, except
// those whose square the disc of `radius` at `robot` overlaps (free: the
// robot stands there) or the start zone does.
FloorMap known_space_map(const FloorMap& map, const Eigen::Vector2d& robot,
                         double radius, const StartZone& zone) {
  FloorMap out = map;
  const FreeSpace space(map);
  const GridGeometry& g = map.cells.geometry();
  const auto unknown = static_cast<std::uint8_t>(SpaceClass::kUnknown);
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      if (space.classes().at(i, j) != unknown) continue;
      const Eigen::Vector2d lo =
          g.origin + Eigen::Vector2d(i, j) * g.resolution;
      const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(g.resolution);
      const bool drivable =
          point_box_distance(robot, lo, hi) < radius ||
          point_box_distance(zone.center, lo, hi) < zone.radius;
      out.cells.at(i, j) = drivable ? kCellFree : kCellOccupied;
    }
  return out;
}

// plan_transit (skeleton == nullptr) and plan_skeleton_path.
AdvectedPath plan_drivable_path(const FloorMap& input, const Pose2D& start,
                                const Eigen::Vector2d& target,
                                const SkeletonCorridor* skeleton,
                                double start_time, double sub_step,
                                int start_frame, const TransitOptions& o) {
  o.validate();
  const Eigen::Vector2d p0 = start.position();
  const FloorMap known = o.unknown_blocks
                             ? known_space_map(input, p0, o.robot_radius, o.start_zone)
                             : FloorMap();
  const FloorMap& map = o.unknown_blocks ? known : input;
  const FreeSpace space(map);
  if (space.classify(p0) != SpaceClass::kFree)
    throw Error("--pose", "the start " + fmt_point(p0) +
                              " is not in a known-free cell of the map");
  if (!target.allFinite())
    throw Error("route", "the transit target is not finite");
  const ContactTest contact(map, o.robot_radius);
  std::size_t drivable_cells = 0;
  const FloorMap drivable = drivable_map(map, contact, p0, &drivable_cells);
  if (drivable_cells == 0)
    throw Error("--pose", "the robot disc (radius " + fmt(o.robot_radius) +
                              " m) reaches no clear cell from " +
                              fmt_point(p0));
  const GridGeometry& g = map.cells.geometry();

  // Rule 2: the goal cell.
  int goal = -1;
  double goal_distance = kInf;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      if (drivable.cells.at(i, j) != kCellFree) continue;
      // Only the cells of ReachableSpace proper are goals (not the start
      // window of rule 1, which may touch a wall).
      if (contact.touches(g.cell_center(i, j))) continue;
      const double d = (g.cell_center(i, j) - target).norm();
      if (d < goal_distance) {
        goal_distance = d;
        goal = j * g.width + i;
      }
    }

  // Rule 3: the geodesic path, robot first (3': the skeleton's path).
  std::vector<Eigen::Vector2d> raw{p0};
  std::vector<double> skel;
  if (skeleton) skel = skeleton_distance(g, *skeleton);
  if (goal >= 0 && skeleton) {
    std::vector<Eigen::Vector2d> cells =
        skeleton_cell_path(drivable, skel, p0, goal, skeleton->weight);
    if (cells.empty())
      throw Error("--pose", "no drivable path from " + fmt_point(p0));
    for (std::size_t k = 1; k < cells.size(); ++k) raw.push_back(cells[k]);
    if (cells.size() == 1 && (cells[0] - p0).norm() > 0)
      raw.push_back(cells[0]);
  } else if (goal >= 0) {
    const GeodesicVoronoi vor =
        geodesic_voronoi(FreeSpace(drivable), std::vector<Eigen::Vector2d>{p0});
    if (vor.source[static_cast<std::size_t>(goal)] < 0)
      throw Error("--pose", "no drivable path from " + fmt_point(p0));
    std::vector<Eigen::Vector2d> cells = path_to_source(vor, goal);
    std::reverse(cells.begin(), cells.end());
    // The first cell centre is the robot's own cell: start from the robot.
    for (std::size_t k = 1; k < cells.size(); ++k) raw.push_back(cells[k]);
    if (cells.size() == 1 && (cells[0] - p0).norm() > 0)
      raw.push_back(cells[0]);
  }

  // Rule 4: shortcuts.
  const Obstacles obstacles(space);
  auto allowed = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    if (obstacles.clearance(a, b, o.robot_radius) < o.robot_radius)
      return false;
    const double len = (b - a).norm();
    const int n =
        std::max(1, static_cast<int>(std::ceil(len / (0.5 * g.resolution))));
    auto skel_at = [&](const Eigen::Vector2d& p) {
      const Eigen::Vector2i c = g.world_to_cell(p);
      if (c.x() < 0 || c.y() < 0 || c.x() >= g.width || c.y() >= g.height)
        return kInf;
      return skel[static_cast<std::size_t>(c.y()) * g.width + c.x()];
    };
    // (One cell diagonal of slack: d is the distance of a point's cell, so
    // a straight jump between two points of equal d may cross cells a
    // fraction of a cell farther; without it the first jump from a robot
    // off the skeleton goes to the next cell centre, in any direction.)
    const double band =
        skeleton ? std::max({skeleton->band, skel_at(a), skel_at(b)}) +
                       std::sqrt(2.0) * g.resolution
                 : kInf;
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(k) / n);
      if (space.classify(q) != SpaceClass::kFree) return false;
      if (skeleton && skel_at(q) > band + 1e-9) return false;
    }
    return true;
  };
  std::vector<Eigen::Vector2d> smooth{raw.front()};
  for (std::size_t i = 0; i + 1 < raw.size();) {
    std::size_t j = i + 1;
    while (j + 1 < raw.size() && allowed(raw[i], raw[j + 1])) ++j;
    smooth.push_back(raw[j]);
    i = j;
  }

  // Rule 5: arrival.
  // A robot nearer than its radius to a wall first gets clear (the
  // arrival counts from the first clear point on).
  std::size_t first_clear = 0;
  while (first_clear < smooth.size() && contact.touches(smooth[first_clear]))
    ++first_clear;
  bool arrived = first_clear == 0 && (p0 - target).norm() <= o.arrive_distance;
  std::vector<Eigen::Vector2d> path{smooth.front()};
  if (!arrived)
    for (std::size_t k = 0; k + 1 < smooth.size(); ++k) {
      const double u = k < first_clear
                           ? -1.0
                           : first_within(smooth[k], smooth[k + 1], target,
                                          o.arrive_distance);
      if (u >= 0.0) {
        const Eigen::Vector2d q = smooth[k] + u * (smooth[k + 1] - smooth[k]);
        if ((q - path.back()).norm() > 1e-9) path.push_back(q);
        arrived = true;
        break;
      }
      path.push_back(smooth[k + 1]);
    }

  // Rule 6: poses.
  std::vector<Eigen::Vector2d> points{path.front()};
  std::vector<double> arc{0.0};
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Eigen::Vector2d d = path[k + 1] - path[k];
    const double len = d.norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / o.step - 1e-9)));
    for (int q = 1; q <= n; ++q) {
      points.push_back(path[k] + d * (static_cast<double>(q) / n));
      arc.push_back(arc.back() + len / n);
    }
  }
  AdvectedPath out = stamp_polyline(&points, &arc, start, start_time,
                                    sub_step, start_frame, o.speed);
  out.clearance = kInf;
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    out.clearance =
        std::min(out.clearance,
                 obstacles.clearance(path[k], path[k + 1], kClearanceReach));
  if (path.size() == 1)
    out.clearance = obstacles.clearance(path[0], path[0], kClearanceReach);
  if (!std::isfinite(out.clearance)) out.clearance = kClearanceReach;
  for (std::size_t k = 1; k + 1 < points.size(); ++k) {
    const Eigen::Vector2d a = points[k] - points[k - 1],
                          b = points[k + 1] - points[k];
    const double la = a.norm(), lb = b.norm();
    if (la <= 0 || lb <= 0) continue;
    const double turn =
        std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
    out.max_curvature = std::max(out.max_curvature, turn / (0.5 * (la + lb)));
  }

  // Rule 7: the event.
  PathEvent e;
  e.type = skeleton ? PathEventType::kSkeletonRoute : PathEventType::kTransit;
  e.time = out.poses.back().time;
  e.position = path.back();
  e.target = target;
  const std::string what = skeleton ? "skeleton route" : "transit";
  e.detail =
      arrived
          ? what + " of " + fmt(out.length) + " m to within " +
                fmt(o.arrive_distance) + " m of the target " + fmt_point(target)
          : what + " of " + fmt(out.length) +
                " m to the drivable point nearest to the target " +
                fmt_point(target) + ", " + fmt(goal_distance) + " m from it";
  out.events.events.push_back(e);
  limit_turn_rate(&out, start.yaw, o.angular_speed, sub_step);
  return out;
}

}  // namespace

AdvectedPath plan_transit(const FloorMap& map, const Pose2D& start,
                          const Eigen::Vector2d& target, double start_time,
                          double sub_step, int start_frame,
                          const TransitOptions& options) {
  return plan_drivable_path(map, start, target, nullptr, start_time, sub_step,
                            start_frame, options);
}

AdvectedPath plan_skeleton_path(const FloorMap& map, const Pose2D& start,
                                const Eigen::Vector2d& target,
                                const SkeletonCorridor& skeleton,
                                double start_time, double sub_step,
                                int start_frame,
                                const TransitOptions& options) {
  bool any = false;
  for (const auto& line : skeleton.polylines) any = any || !line.empty();
  if (!any)
    throw Error("route", "the skeleton to follow is empty");
  if (!(std::isfinite(skeleton.weight) && skeleton.weight >= 0) ||
      !(std::isfinite(skeleton.band) && skeleton.band >= 0))
    throw Error("--skeleton-weight",
                "the skeleton weight and band must be finite and >= 0");
  return plan_drivable_path(map, start, target, &skeleton, start_time,
                            sub_step, start_frame, options);
}

SkeletonCorridor skeleton_corridor(const TopologyGraph& graph,
                                   const RoutePlan& route,
                                   const Eigen::Vector2d& target,
                                   double weight, double band) {
  SkeletonCorridor c;
  c.polylines = route_skeleton(graph, route, target);
  c.weight = weight;
  c.band = band;
  return c;
}

}  // namespace ts
