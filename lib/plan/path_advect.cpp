#include "plan/path_advect.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/field_sampler.h"
#include "core/geometry2d.h"
#include "core/parse.h"
#include "io/floor_map.h"
#include "io/path_events_json.h"
#include "io/robot_profile.h"
#include "io/route_json.h"
#include "io/tfield.h"
#include "io/topology_json.h"
#include "io/tum_trajectory.h"
#include "plan/obstacle_clearance.h"
#include "plan/route_plan.h"
#include "plan/transit.h"
#include "plan/turn_rate.h"
#include "topo/free_space.h"

namespace ts {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Cells of margin around a detection window: the central differences of the
// symbolic perturbation and the separatrix check circle (1.5 cells) of the
// squares searched then see the same samples as on the whole frame.
constexpr int kWindowMargin = 4;
// Bisection of a blocked segment stops at this length (metres).
constexpr double kCutTolerance = 1e-4;

// The largest fraction u in [0, 1) (to kCutTolerance metres, bisection)
// such that a + u (q - a) is still `safe`, for a segment whose end q is
// not (rules 8 and 13 cut a blocked segment there); `unsafe` (optional)
// receives the first unsafe fraction found.
template <typename Safe>
double last_safe_fraction(const Eigen::Vector2d& a, const Eigen::Vector2d& q,
                          Safe safe, double* unsafe = nullptr) {
  double lo = 0.0, hi = 1.0;
  const double len = (q - a).norm();
  while ((hi - lo) * len > kCutTolerance) {
    const double mid = 0.5 * (lo + hi);
    (safe(a + mid * (q - a)) ? lo : hi) = mid;
  }
  if (unsafe) *unsafe = hi;
  return lo;
}
// Path clearance is reported up to this distance (metres).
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

// The largest |T| of a frame (the scale of detection's zero tolerance).
double frame_scale(const TensorFrame& f) {
  double m2 = 0.0;
  for (std::size_t k = 0; k < f.t11.size(); ++k) {
    const double a = f.t11[k], b = f.t12[k];
    m2 = std::max(m2, a * a + b * b);
  }
  return std::sqrt(m2);
}

// The degenerate points of `frame` in the dual squares holding points of
// [lo, hi] (metres), found on a copy of that window plus kWindowMargin
// cells, with the zero tolerance rescaled so that the absolute tolerance is
// the whole frame's (`scale` = its largest |T|): the same points as
// detection on the whole frame, for the cost of the window.
std::vector<DegeneratePoint> detect_in_window(const TensorFrame& frame,
                                              const GridGeometry& grid,
                                              double scale,
                                              const Eigen::Vector2d& lo,
                                              const Eigen::Vector2d& hi,
                                              const DetectionOptions& det) {
  if (grid.width < 2 || grid.height < 2) return {};
  const Eigen::Vector2d glo = grid.world_to_grid(lo).array() - 0.5;
  const Eigen::Vector2d ghi = grid.world_to_grid(hi).array() - 0.5;
  const int si0 =
      std::clamp(static_cast<int>(std::floor(glo.x())), 0, grid.width - 2);
  const int sj0 =
      std::clamp(static_cast<int>(std::floor(glo.y())), 0, grid.height - 2);
  const int si1 =
      std::clamp(static_cast<int>(std::floor(ghi.x())), 0, grid.width - 2);
  const int sj1 =
      std::clamp(static_cast<int>(std::floor(ghi.y())), 0, grid.height - 2);
  const int wi0 = std::max(0, si0 - kWindowMargin);
  const int wj0 = std::max(0, sj0 - kWindowMargin);
  const int wi1 = std::min(grid.width - 1, si1 + 1 + kWindowMargin);
  const int wj1 = std::min(grid.height - 1, sj1 + 1 + kWindowMargin);
  GridGeometry wg;
  wg.width = wi1 - wi0 + 1;
  wg.height = wj1 - wj0 + 1;
  wg.resolution = grid.resolution;
  wg.origin = grid.origin + Eigen::Vector2d(wi0, wj0) * grid.resolution;
  TensorFrame w;
  w.t11.resize(wg.size());
  w.t12.resize(wg.size());
  double m2 = 0.0;
  for (int j = 0; j < wg.height; ++j)
    for (int i = 0; i < wg.width; ++i) {
      const std::size_t from = grid.index(wi0 + i, wj0 + j);
      const std::size_t to = wg.index(i, j);
      w.t11[to] = frame.t11[from];
      w.t12[to] = frame.t12[from];
      const double a = w.t11[to], b = w.t12[to];
      m2 = std::max(m2, a * a + b * b);
    }
  const double window_scale = std::sqrt(m2);
  const double tol = det.zero_tolerance * scale;
  // Every value at or below the tolerance: all zeros, no point.
  if (!(window_scale > tol)) return {};
  DetectionOptions o = det;
  o.mask = nullptr;
  o.zero_tolerance = tol / window_scale;
  o.i_begin = si0 - wi0;
  o.j_begin = sj0 - wj0;
  o.i_end = si1 - wi0 + 1;
  o.j_end = sj1 - wj0 + 1;
  return detect_degenerate_points(w, wg, o);
}

// A point of the pathline: position and nominal arc length s (metres).
struct Node {
  Eigen::Vector2d p;
  double s;
};

// The closest point to x on the segments either side of node n.
struct Closest {
  Eigen::Vector2d p;
  double s = 0.0;
  double distance = kInf;
  std::size_t segment_end = 0;  // nodes before this index precede p
};
Closest closest_near(const std::vector<Node>& line, std::size_t n,
                     const Eigen::Vector2d& x) {
  Closest best;
  best.p = line[n].p;
  best.s = line[n].s;
  best.distance = (line[n].p - x).norm();
  best.segment_end = n;
  for (std::size_t a : {n - 1, n}) {
    if (n == 0 && a != n) continue;
    const std::size_t b = a + 1;
    if (b >= line.size()) continue;
    const Eigen::Vector2d ab = line[b].p - line[a].p;
    const double l2 = ab.squaredNorm();
    if (l2 <= 0.0) continue;
    const double u = std::clamp((x - line[a].p).dot(ab) / l2, 0.0, 1.0);
    const Eigen::Vector2d q = line[a].p + u * ab;
    const double d = (q - x).norm();
    if (d < best.distance) {
      best.distance = d;
      best.p = q;
      best.s = line[a].s + u * (line[b].s - line[a].s);
      best.segment_end = u > 0.0 ? b : a;
    }
  }
  return best;
}

// Oriented unit direction: `d` (or `ref` where d = 0) with the sign making
// a non-negative dot product with `ref`.
Eigen::Vector2d oriented(const Eigen::Vector2d& d, const Eigen::Vector2d& ref) {
  if (d.x() == 0.0 && d.y() == 0.0) return ref;
  return d.dot(ref) < 0.0 ? Eigen::Vector2d(-d) : d;
}

PathEvent make_event(PathEventType type, const Eigen::Vector2d& position,
                     const Eigen::Vector2d& target, std::string detail,
                     int point = -1) {
  PathEvent e;
  e.type = type;
  e.position = position;
  e.target = target;
  e.point = point;
  e.detail = std::move(detail);
  return e;
}

}  // namespace

void PathAdvectOptions::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw Error(name, "must be a finite number > 0");
  };
  auto non_negative = [](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v))
      throw Error(name, "must be a finite number >= 0");
  };
  positive(speed, "--speed");
  if (start_frame < -1)
    throw Error("--start-frame", "must be >= 0 (or -1: K / 2)");
  if (sub_steps < 1 || sub_steps > 10000)
    throw Error("--sub-steps", "must be in [1, 10000]");
  positive(step, "--step");
  if (step > 1.0) throw Error("--step", "must be <= 1 m");
  non_negative(dock_distance, "--dock-distance");
  non_negative(wall_clearance, "--wall-clearance");
  non_negative(robot_radius, "--robot-radius");
  non_negative(look_ahead_unknown, "--look-ahead-unknown");
  non_negative(wedge_distance, "--wedge-distance");
  non_negative(slow_down_distance, "--slow-down-distance");
  non_negative(branch_leave_distance, "--branch-leave-distance");
  non_negative(retreat_deadband, "--retreat-deadband");
  start_zone.validate();
  if (!std::isfinite(angular_speed))
    throw Error("--angular-speed", "must be finite (<= 0: no turn-rate limit)");
  detection.validate();
  if (detection.mask)
    throw Error("--detection",
                "path advection takes no detection mask (the floor map "
                "decides which points count)");
}

struct PathAdvector::Impl {
  const TensorField& seq;
  const FloorMap& map;
  PathAdvectOptions options;
  std::string source;
  FieldSampler sampler;
  FreeSpace space;
  Obstacles obstacles;
  std::vector<double> scales;  // per frame, the largest |T|
  double sub_step = 0.0;       // seconds

  Impl(const TensorField& s, const FloorMap& m, const PathAdvectOptions& o,
       const std::string& src)
      : seq(s),
        map(m),
        options(o),
        source(src),
        sampler(s, src),
        space(m),
        obstacles(space) {}

  std::size_t nearest_frame(double t) const {
    const std::vector<double>& times = seq.times;
    const std::size_t k = static_cast<std::size_t>(
        std::upper_bound(times.begin(), times.end(), t) - times.begin());
    if (k == 0) return 0;
    if (k == times.size()) return k - 1;
    return t - times[k - 1] <= times[k] - t ? k - 1 : k;
  }

  bool in_map(const Eigen::Vector2d& p) const {
    const Eigen::Vector2i c = map.cells.world_to_cell(p);
    return map.cells.inside(c.x(), c.y());
  }

  AdvectedPath advect(const Pose2D& start, const RoutePlan* route,
                      int frame) const;

  // advect's stages (see each definition).
  struct Trace;
  struct Minimum;
  struct NearPoints;
  struct PathEnd;
  struct Polyline;
  class KnownSpace;
  int first_frame(int frame) const;
  double check_start(const Pose2D& start, Eigen::Vector2d* wall_point) const;
  void retreat_from_wall(Trace& tr, double c0,
                         const Eigen::Vector2d& wall_point) const;
  bool extend(Trace& tr, const Eigen::Vector2d& q, double s_q) const;
  void leave_along_branch(Trace& tr, const RoutePlan& route) const;
  void trace_pathline(Trace& tr, double s_probe) const;
  int first_unknown_node(const std::vector<Node>& line) const;
  NearPoints points_near(const Trace& tr) const;
  PathEnd choose_end(const Trace& tr, const NearPoints& near,
                     bool probe_blocked_before_end) const;
  void cut_at_unknown(Trace& tr, const KnownSpace& known, PathEnd& end) const;
  Polyline polyline(const Trace& tr, const PathEnd& end,
                    const KnownSpace& known) const;
  double travel_time(const Polyline& pl, double x) const;
  void time_poses(const Trace& tr, const Polyline& pl, double start_yaw,
                  AdvectedPath* out) const;
  void add_events(const Trace& tr, const Polyline& pl, const PathEnd& end,
                  const NearPoints& near, int unknown_node, int m,
                  AdvectedPath* out) const;
  void mark_sub_step_end(const Trace& tr, const Polyline& pl,
                         AdvectedPath* out) const;
};

PathAdvector::PathAdvector(const TensorField& sequence, const FloorMap& map,
                           const PathAdvectOptions& options,
                           const std::string& source) {
  options.validate();
  sequence.validate(source);
  if (sequence.frame_count() < 2)
    throw Error(source, "the sequence has " +
                            std::to_string(sequence.frame_count()) +
                            " frame; path advection needs the sub-step "
                            "frames 0..K of field-interp (at least two)");
  const double span = sequence.times.back() - sequence.times.front();
  if (!(span > 0.0))
    throw Error(source, "the frame times do not increase (" +
                            format_double(sequence.times.front()) + " .. " +
                            format_double(sequence.times.back()) + " s)");
  impl_ = std::make_unique<Impl>(sequence, map, options, source);
  impl_->sub_step = span / static_cast<double>(sequence.frame_count() - 1);
  impl_->scales.reserve(sequence.frame_count());
  for (const TensorFrame& f : sequence.frames)
    impl_->scales.push_back(frame_scale(f));
}

PathAdvector::~PathAdvector() = default;

const PathAdvectOptions& PathAdvector::options() const {
  return impl_->options;
}

AdvectedPath PathAdvector::advect(const Pose2D& start, const RoutePlan* route,
                                  int start_frame, double reference_yaw) const {
  if (!std::isfinite(reference_yaw)) reference_yaw = start.yaw;
  Pose2D oriented = start;
  oriented.yaw = reference_yaw;
  AdvectedPath out = impl_->advect(oriented, route, start_frame);
  // A path without length keeps the robot's own heading.
  if (out.poses.size() == 1) out.poses.front().pose = Pose3D::from_2d(start);
  // Rule 12: from the robot's physical heading.
  limit_turn_rate(&out, start.yaw, impl_->options.angular_speed,
                  impl_->sub_step);
  return out;
}

// ---------------------------------------------------------------------------
// The stages of Impl::advect, in order. A Trace carries what one advection
// has found so far from stage to stage.

struct PathAdvector::Impl::Trace {
  Eigen::Vector2d p0;       // the start position (m, floor frame)
  Eigen::Vector2d heading;  // unit; the route's branch or the start yaw
  double t_m = 0.0;         // time of frame m (s)
  double S = 0.0;           // arc length of the path (m)
  std::vector<Node> line;   // the pathline, path and probe, from p0
  std::vector<PathEvent> start_events;  // wall retreat, route branch
  // The end of the pathline by blocking: kBlocked event data.
  bool blocked = false;
  std::string blocked_detail;
  Eigen::Vector2d blocked_wall = Eigen::Vector2d::Zero();
};

// The first approach-minimum of a distance along the pathline (rules 7
// and 9): node, nearest point of the line, the degenerate point.
struct PathAdvector::Impl::Minimum {
  bool found = false;
  Closest closest;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  double distance = kInf;
};

// Rule 6: the degenerate points of each frame near the nodes tested for
// wedges and docks (s <= S + slow-down), per node the frame nearest its
// time.
struct PathAdvector::Impl::NearPoints {
  std::size_t n_test = 0;               // nodes [0, n_test) are tested
  std::vector<std::size_t> node_frame;  // per node of the line
  std::vector<std::vector<DegeneratePoint>> points;  // per frame

  // Distance from node n to the nearest point of its frame with winding of
  // sign `sign`; `at` receives that point's position.
  double distance_to(const std::vector<Node>& line, std::size_t n, int sign,
                     Eigen::Vector2d* at) const {
    double best = kInf;
    for (const DegeneratePoint& p : points[node_frame[n]]) {
      if ((p.winding > 0 ? 1 : -1) != sign) continue;
      const double d = (p.position - line[n].p).norm();
      if (d < best) {
        best = d;
        if (at) *at = p.position;
      }
    }
    return best;
  }

  // The first approach-minimum among nodes [0, n_end): d[n] < limit,
  // d[n] <= d[n - 1], a larger distance before, and d[n + 1] > d[n] (or n
  // the last node when `last_counts`).
  Minimum first_minimum(const std::vector<Node>& line, int sign, double limit,
                        std::size_t n_end, bool last_counts) const {
    Minimum best;
    std::vector<double> d(n_end);
    std::vector<Eigen::Vector2d> at(n_end);
    for (std::size_t n = 0; n < n_end; ++n)
      d[n] = distance_to(line, n, sign, &at[n]);
    double before = -kInf;  // largest distance before n
    for (std::size_t n = 0; n < n_end; ++n) {
      if (n > 0 && std::isfinite(d[n]) && d[n] < limit && d[n] <= d[n - 1] &&
          before > d[n]) {
        const bool last = n + 1 == n_end;
        if ((!last && d[n + 1] > d[n]) || (last && last_counts)) {
          best.found = true;
          best.point = at[n];
          best.closest = closest_near(line, n, at[n]);
          best.distance = best.closest.distance;
          return best;
        }
      }
      before = std::max(before, d[n]);
    }
    return best;
  }
};

// How the path ends (rules 7, 9, 13) and where (arc length of the line).
struct PathAdvector::Impl::PathEnd {
  double s_end = 0.0;
  PathEventType type = PathEventType::kEnd;
  Minimum wedge, dock;
  bool unknown_cut = false;  // rule 13 cut the path
  Eigen::Vector2d unknown_point = Eigen::Vector2d::Zero();
};

// The path polyline with its arc lengths and time profile.
struct PathAdvector::Impl::Polyline {
  std::vector<Eigen::Vector2d> path;
  std::vector<double> sigma;  // polyline arc length (m)
  bool docked_at_point = false;
  double sigma_stop = kInf;  // arc length of the stop point, +inf: none

  void push(const Eigen::Vector2d& p) {
    if (!path.empty() && (p - path.back()).norm() < 1e-9) return;
    sigma.push_back(path.empty() ? 0.0
                                 : sigma.back() + (p - path.back()).norm());
    path.push_back(p);
  }
};

// Rule 13's test: the disc moving a -> b keeps out of space unknown at the
// step's start, but for the start disc and the start zone (always true
// when the rule is off).
class PathAdvector::Impl::KnownSpace {
 public:
  KnownSpace(const FreeSpace& space, const PathAdvectOptions& o,
             const Eigen::Vector2d& p0)
      : unknown_(space, SpaceClass::kUnknown), o_(o) {
    unknown_.exclude_disc(p0, o.robot_radius);
    unknown_.exclude_disc(o.start_zone.center, o.start_zone.radius);
  }
  bool clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    return !o_.unknown_blocks ||
           !(unknown_.clearance(a, b, o_.robot_radius) < o_.robot_radius);
  }
  const Obstacles& unknown() const { return unknown_; }

 private:
  Obstacles unknown_;
  const PathAdvectOptions& o_;
};

int PathAdvector::Impl::first_frame(int frame) const {
  const int K = static_cast<int>(seq.frame_count()) - 1;
  const int m = frame >= 0
                    ? frame
                    : (options.start_frame >= 0 ? options.start_frame : K / 2);
  if (m > K)
    throw Error("--start-frame", "sub-step " + std::to_string(m) +
                                     " is out of range: the sequence has "
                                     "frames 0.." +
                                     std::to_string(K));
  return m;
}

double PathAdvector::Impl::check_start(const Pose2D& start,
                                       Eigen::Vector2d* wall_point) const {
  const PathAdvectOptions& o = options;
  const Eigen::Vector2d p0 = start.position();
  if (!p0.allFinite() || !std::isfinite(start.yaw))
    throw Error("--pose", "the start pose must be finite");
  if (!in_map(p0)) {
    const Eigen::Vector2d lo = map.cells.origin(),
                          hi = map.cells.geometry().max_corner();
    throw Error("--pose", "the start " + fmt_point(p0) +
                              " is outside the floor map " + fmt_point(lo) +
                              " .. " + fmt_point(hi));
  }
  {
    const Eigen::Vector2i c = seq.grid.world_to_cell(p0);
    if (!seq.grid.inside(c.x(), c.y()))
      throw Error("--pose", "the start " + fmt_point(p0) +
                                " is outside the grid of the field " + source);
  }
  if (space.classify(p0) == SpaceClass::kOccupied)
    throw Error("--pose", "the start " + fmt_point(p0) +
                              " lies in an occupied cell of the floor map");
  *wall_point = p0;
  const double reach0 = std::max(o.robot_radius, o.wall_clearance);
  const double c0 = obstacles.clearance(p0, p0, reach0, wall_point);
  if (c0 < o.robot_radius)
    throw Error("--pose", "the start " + fmt_point(p0) + " is " + fmt(c0) +
                              " m from an occupied cell, nearer than the "
                              "robot radius " +
                              fmt(o.robot_radius) + " m");
  return c0;
}

// Rule 3: nearer than wall_clearance to a wall (clearance c0, nearest wall
// point wall_point), the robot first moves away along the wall's normal.
void PathAdvector::Impl::retreat_from_wall(
    Trace& tr, double c0, const Eigen::Vector2d& wall_point) const {
  const PathAdvectOptions& o = options;
  if (!(c0 < o.wall_clearance - o.retreat_deadband && c0 > 0.0 &&
        std::isfinite(c0)))
    return;
  const double reach0 = std::max(o.robot_radius, o.wall_clearance);
  const double h_max = o.step;
  const Eigen::Vector2d n = (tr.p0 - wall_point) / c0;
  const double want = o.wall_clearance - c0;
  const double inc = std::min(h_max, 0.5 * map.cells.resolution());
  double moved = 0.0, clear = c0;
  Eigen::Vector2d at = tr.p0;
  while (moved < want - 1e-12) {
    const double l = std::min(inc, want - moved);
    const Eigen::Vector2d q = at + l * n;
    if (!in_map(q) || space.classify(q) != SpaceClass::kFree) break;
    const double cq = obstacles.clearance(q, q, reach0 + h_max);
    if (!(cq > clear)) break;
    if (obstacles.clearance(at, q, o.robot_radius) < o.robot_radius) break;
    at = q;
    moved += l;
    clear = cq;
  }
  if (moved > 0.0) {
    tr.line.push_back({at, moved});
    tr.start_events.push_back(make_event(
        PathEventType::kWallRetreat, tr.p0, wall_point,
        "moved " + fmt(moved) + " m along the wall normal: clearance " +
            fmt(c0) + " -> " + fmt(std::min(clear, reach0)) + " m"));
  }
}

// Appends the straight move line.back() -> q (arc length s_q) unless it is
// blocked; on a block, appends the last safe point, sets tr.blocked and
// returns false.
bool PathAdvector::Impl::extend(Trace& tr, const Eigen::Vector2d& q,
                                double s_q) const {
  const PathAdvectOptions& o = options;
  const Node a = tr.line.back();
  auto safe = [&](const Eigen::Vector2d& x) {
    return in_map(x) &&
           !(obstacles.clearance(a.p, x, o.robot_radius) < o.robot_radius);
  };
  if (safe(q)) {
    tr.line.push_back({q, s_q});
    return true;
  }
  double hi = 1.0;
  const double lo = last_safe_fraction(a.p, q, safe, &hi);
  const Eigen::Vector2d cut = a.p + lo * (q - a.p);
  if (lo > 0.0) tr.line.push_back({cut, a.s + lo * (s_q - a.s)});
  tr.blocked = true;
  if (!in_map(a.p + hi * (q - a.p))) {
    tr.blocked_detail = "the path leaves the floor map at " + fmt_point(cut);
    tr.blocked_wall = cut;
  } else {
    obstacles.clearance(cut, cut, o.robot_radius + o.step, &tr.blocked_wall);
    tr.blocked_detail = "cut at " + fmt_point(cut) +
                        ": going on would bring the robot nearer than " +
                        fmt(o.robot_radius) + " m to an occupied cell";
  }
  return false;
}

// Rule 4: out of a trisector, straight along the routed branch first; the
// route_branch event either way.
void PathAdvector::Impl::leave_along_branch(Trace& tr,
                                            const RoutePlan& route) const {
  const PathAdvectOptions& o = options;
  Eigen::Vector2d end = tr.line.back().p;
  if (route.trisector >= 0 && o.branch_leave_distance > 0.0) {
    const Eigen::Vector2d base = tr.line.back().p;
    const double s0 = tr.line.back().s;
    const int n = std::max(
        1, static_cast<int>(std::ceil(o.branch_leave_distance / o.step)));
    for (int k = 1; k <= n && !tr.blocked; ++k) {
      const double l = o.branch_leave_distance * k / n;
      extend(tr, base + l * tr.heading, s0 + l);
    }
    end = tr.line.back().p;
  }
  tr.start_events.insert(
      tr.start_events.begin(),
      make_event(PathEventType::kRouteBranch, tr.p0, end,
                 "branch along edge " + std::to_string(route.branch_edge) +
                     " at " + fmt(route.branch_angle * 180.0 / M_PI) +
                     " deg towards edge " + std::to_string(route.target_edge),
                 route.trisector));
}

// Rules 1-2, 5, 8: the pathline (path and probe, up to arc length s_probe)
// by RK4 along the major eigenvector field of the time-varying sequence,
// oriented continuously from the heading; S is a node.
void PathAdvector::Impl::trace_pathline(Trace& tr, double s_probe) const {
  const PathAdvectOptions& o = options;
  Eigen::Vector2d ref = tr.heading;
  while (!tr.blocked && tr.line.back().s < s_probe - 1e-12) {
    const Node a = tr.line.back();
    double h = std::min(o.step, s_probe - a.s);
    if (a.s < tr.S - 1e-12 && a.s + h > tr.S) h = tr.S - a.s;
    const double t = tr.t_m + a.s / o.speed, dt = h / o.speed;
    auto dir = [&](const Eigen::Vector2d& p, double tt,
                   const Eigen::Vector2d& r) {
      return oriented(sampler.major_direction(p, tt), r);
    };
    const Eigen::Vector2d k1 = dir(a.p, t, ref);
    const Eigen::Vector2d k2 = dir(a.p + 0.5 * h * k1, t + 0.5 * dt, k1);
    const Eigen::Vector2d k3 = dir(a.p + 0.5 * h * k2, t + 0.5 * dt, k2);
    const Eigen::Vector2d k4 = dir(a.p + h * k3, t + dt, k3);
    const Eigen::Vector2d q = a.p + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (!extend(tr, q, a.s + h)) break;
    ref = k4;
  }
}

// Rule 10: the first pathline node within look_ahead_unknown outside known
// space, or -1.
int PathAdvector::Impl::first_unknown_node(
    const std::vector<Node>& line) const {
  for (std::size_t n = 0; n < line.size(); ++n) {
    if (line[n].s > options.look_ahead_unknown + 1e-12) break;
    const SpaceClass c = space.classify(line[n].p);
    if (c != SpaceClass::kFree && c != SpaceClass::kOccupied)
      return static_cast<int>(n);
  }
  return -1;
}

PathAdvector::Impl::NearPoints PathAdvector::Impl::points_near(
    const Trace& tr) const {
  const PathAdvectOptions& o = options;
  const std::vector<Node>& line = tr.line;
  NearPoints near;
  while (near.n_test < line.size() &&
         line[near.n_test].s <= tr.S + o.slow_down_distance + 1e-9)
    ++near.n_test;
  near.node_frame.resize(line.size());
  for (std::size_t n = 0; n < line.size(); ++n)
    near.node_frame[n] = nearest_frame(tr.t_m + line[n].s / o.speed);
  struct Box {
    bool used = false;
    Eigen::Vector2d lo, hi;
  };
  std::vector<Box> boxes(seq.frame_count());
  for (std::size_t n = 0; n < near.n_test; ++n) {
    Box& b = boxes[near.node_frame[n]];
    if (!b.used) {
      b.used = true;
      b.lo = b.hi = line[n].p;
    }
    b.lo = b.lo.cwiseMin(line[n].p);
    b.hi = b.hi.cwiseMax(line[n].p);
  }
  near.points.resize(seq.frame_count());
  const double radius =
      std::max(o.dock_distance, o.wedge_distance) + map.cells.resolution();
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const Box& b = boxes[k];
    if (!b.used) continue;
    std::vector<DegeneratePoint> found = detect_in_window(
        seq.frames[k], seq.grid, scales[k], b.lo.array() - radius,
        b.hi.array() + radius, o.detection);
    for (DegeneratePoint& p : found)
      if (p.winding != 0 && space.classify(p.position) == SpaceClass::kFree)
        near.points[k].push_back(p);
  }
  return near;
}

// Rules 7 and 9: the end of the path at S, at the line's blocked end, at
// the closest wedge ahead or at a trisector passed before that.
PathAdvector::Impl::PathEnd PathAdvector::Impl::choose_end(
    const Trace& tr, const NearPoints& near,
    bool probe_blocked_before_end) const {
  const PathAdvectOptions& o = options;
  const std::vector<Node>& line = tr.line;
  PathEnd end;
  const bool line_ends_blocked =
      probe_blocked_before_end && near.n_test == line.size();
  end.wedge = near.first_minimum(line, +1, o.wedge_distance, near.n_test,
                                 line_ends_blocked);
  end.s_end = std::min(tr.S, line.back().s);
  if (tr.blocked && line.back().s <= tr.S + 1e-12)
    end.type = PathEventType::kBlocked;
  if (end.wedge.found && end.wedge.closest.s <= end.s_end + 1e-12) {
    end.s_end = end.wedge.closest.s;
    end.type = PathEventType::kWedgeStop;
  }
  std::size_t n_path = 0;
  while (n_path < line.size() && line[n_path].s <= end.s_end + 1e-12) ++n_path;
  end.dock = near.first_minimum(line, -1, o.dock_distance,
                                std::min(n_path, near.n_test), false);
  if (end.dock.found && end.dock.closest.s < end.s_end - 1e-12) {
    end.s_end = end.dock.closest.s;
    end.type = PathEventType::kTrisectorDock;
  }
  return end;
}

// Rule 13: the path is cut where the disc would reach into unknown space.
void PathAdvector::Impl::cut_at_unknown(Trace& tr, const KnownSpace& known,
                                        PathEnd& end) const {
  const PathAdvectOptions& o = options;
  const std::vector<Node>& line = tr.line;
  end.unknown_point = tr.p0;
  for (std::size_t n = 1; o.unknown_blocks && n < line.size(); ++n) {
    const Node& a = line[n - 1];
    if (a.s >= end.s_end - 1e-12) break;
    const Node& b = line[n];
    const double s_b = std::min(b.s, end.s_end);
    const Eigen::Vector2d q =
        b.s > a.s
            ? Eigen::Vector2d(a.p + (s_b - a.s) / (b.s - a.s) * (b.p - a.p))
            : b.p;
    if (known.clear(a.p, q)) continue;
    const double lo = last_safe_fraction(
        a.p, q, [&](const Eigen::Vector2d& x) { return known.clear(a.p, x); });
    end.s_end = a.s + lo * (s_b - a.s);
    end.type = PathEventType::kBlocked;
    end.unknown_cut = true;
    const Eigen::Vector2d cut = a.p + lo * (q - a.p);
    known.unknown().clearance(cut, cut, o.robot_radius + o.step,
                              &end.unknown_point);
    tr.blocked_wall = end.unknown_point;
    tr.blocked_detail = "cut at " + fmt_point(cut) +
                        ": going on would bring the robot nearer than " +
                        fmt(o.robot_radius) +
                        " m to unknown space (the known-space rule)";
    break;
  }
}

// The path polyline up to the end, with the stop point (wedge stop) or the
// trisector itself (dock, when the disc can reach it).
PathAdvector::Impl::Polyline PathAdvector::Impl::polyline(
    const Trace& tr, const PathEnd& end, const KnownSpace& known) const {
  const PathAdvectOptions& o = options;
  const std::vector<Node>& line = tr.line;
  Polyline pl;
  for (const Node& n : line) {
    if (n.s > end.s_end + 1e-12) break;
    pl.push(n.p);
  }
  // The end point inside a segment (wedge stop, dock, or S itself).
  {
    std::size_t k = 0;
    while (k + 1 < line.size() && line[k + 1].s <= end.s_end + 1e-12) ++k;
    if (k + 1 < line.size() && line[k].s < end.s_end - 1e-12) {
      const double u = (end.s_end - line[k].s) / (line[k + 1].s - line[k].s);
      pl.push(line[k].p + u * (line[k + 1].p - line[k].p));
    }
  }
  if (end.type == PathEventType::kWedgeStop) pl.push(end.wedge.closest.p);
  if (end.type == PathEventType::kTrisectorDock) {
    pl.push(end.dock.closest.p);
    const Eigen::Vector2d a = pl.path.back();
    if (in_map(end.dock.point) &&
        !(obstacles.clearance(a, end.dock.point, o.robot_radius) <
          o.robot_radius) &&
        known.clear(a, end.dock.point)) {
      pl.push(end.dock.point);
      pl.docked_at_point = true;
    }
  }
  // Rule 7's slow-down ends at the stop point: its polyline arc length.
  if (end.type == PathEventType::kTrisectorDock) {
    pl.sigma_stop = pl.sigma.back();
  } else if (end.wedge.found) {
    // Polyline length of the pathline up to the stop point (it may lie in
    // the probe beyond the path).
    double acc = 0.0;
    for (std::size_t n = 1; n < line.size(); ++n) {
      if (line[n].s > end.wedge.closest.s) {
        acc += (end.wedge.closest.p - line[n - 1].p).norm();
        break;
      }
      acc += (line[n].p - line[n - 1].p).norm();
    }
    pl.sigma_stop = acc;
  }
  return pl;
}

// Travel time (s) from arc length 0 to x of the polyline at the speed
// profile: constant speed, then a uniform deceleration over the last
// slow_down_distance before a stop.
double PathAdvector::Impl::travel_time(const Polyline& pl, double x) const {
  const double D = options.slow_down_distance, v0 = options.speed;
  const double zone = pl.sigma_stop - D;  // deceleration starts here
  if (!(D > 0.0) || x <= zone) return x / v0;
  const double before = std::max(0.0, zone);
  const double d0 = pl.sigma_stop - before,
               d1 = std::max(0.0, pl.sigma_stop - x);
  return before / v0 +
         2.0 * std::sqrt(D) / v0 * (std::sqrt(d0) - std::sqrt(d1));
}

// Poses with times, length, duration, curvature and clearance of `out`.
void PathAdvector::Impl::time_poses(const Trace& tr, const Polyline& pl,
                                    double start_yaw, AdvectedPath* out) const {
  const std::vector<Eigen::Vector2d>& path = pl.path;
  out->poses.resize(path.size());
  for (std::size_t k = 0; k < path.size(); ++k) {
    Eigen::Vector2d tangent = tr.heading;
    if (k + 1 < path.size())
      tangent = path[k + 1] - path[k];
    else if (k > 0)
      tangent = path[k] - path[k - 1];
    Pose2D pose{path[k].x(), path[k].y(), std::atan2(tangent.y(), tangent.x())};
    if (path.size() == 1) pose.yaw = start_yaw;
    out->poses[k].time = tr.t_m + travel_time(pl, pl.sigma[k]);
    out->poses[k].pose = Pose3D::from_2d(pose);
  }
  out->length = pl.sigma.back();
  out->duration = out->poses.back().time - out->poses.front().time;
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    const Eigen::Vector2d u = path[k] - path[k - 1], v = path[k + 1] - path[k];
    const double turn = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
    out->max_curvature = std::max(
        out->max_curvature, std::abs(turn) / (0.5 * (u.norm() + v.norm())));
  }
  out->clearance = kInf;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Eigen::Vector2d& b = k + 1 < path.size() ? path[k + 1] : path[k];
    out->clearance = std::min(out->clearance,
                              obstacles.clearance(path[k], b, kClearanceReach));
  }
  out->clearance = std::min(out->clearance, kClearanceReach);
}

// The events in time order: the start events, enters_unknown (rule 10 or
// the disc's cut), and the end event.
void PathAdvector::Impl::add_events(const Trace& tr, const Polyline& pl,
                                    const PathEnd& end, const NearPoints& near,
                                    int unknown_node, int m,
                                    AdvectedPath* out) const {
  const std::vector<Eigen::Vector2d>& path = pl.path;
  const double t_end = out->poses.back().time;
  const Eigen::Vector2d p_end = path.back();
  std::vector<PathEvent>& ev = out->events.events;
  for (PathEvent e : tr.start_events) {
    e.time = tr.t_m;
    ev.push_back(e);
  }
  if (unknown_node >= 0) {
    const Eigen::Vector2d target = tr.line[unknown_node].p;
    std::size_t best = 0;
    for (std::size_t k = 1; k < path.size(); ++k)
      if ((path[k] - target).norm() < (path[best] - target).norm()) best = k;
    PathEvent e = make_event(PathEventType::kEntersUnknown, path[best], target,
                             "the pathline reaches unknown space " +
                                 fmt(tr.line[unknown_node].s) + " m ahead at " +
                                 fmt_point(target));
    e.time = out->poses[best].time;
    ev.push_back(e);
  }
  if (end.unknown_cut && unknown_node < 0) {
    // The disc, not the centre, meets unknown space: look there (§6).
    PathEvent e = make_event(PathEventType::kEntersUnknown, path.back(),
                             end.unknown_point,
                             "the robot disc reaches unknown space at " +
                                 fmt_point(end.unknown_point));
    e.time = out->poses.back().time;
    ev.push_back(e);
  }
  out->unknown_stop = end.unknown_cut;
  PathEvent last;
  switch (end.type) {
    case PathEventType::kWedgeStop:
      last = make_event(
          end.type, p_end, end.wedge.point,
          "stopped " + fmt(end.wedge.distance) + " m from the wedge at " +
              fmt_point(end.wedge.point) + " (frame " +
              std::to_string(near.node_frame[end.wedge.closest.segment_end]) +
              "): replan");
      break;
    case PathEventType::kTrisectorDock:
      last = make_event(
          end.type, p_end, end.dock.point,
          std::string(pl.docked_at_point ? "docked at" : "stopped next to") +
              " the trisector at " + fmt_point(end.dock.point) +
              " (passed at " + fmt(end.dock.distance) + " m, frame " +
              std::to_string(near.node_frame[end.dock.closest.segment_end]) +
              "): choose a branch");
      break;
    case PathEventType::kBlocked:
      last = make_event(end.type, p_end, tr.blocked_wall, tr.blocked_detail);
      break;
    default:
      last = make_event(PathEventType::kEnd, p_end, p_end,
                        "the path covers " + std::to_string(options.sub_steps) +
                            " sub-step(s) from frame " + std::to_string(m));
      break;
  }
  last.time = t_end;
  ev.push_back(last);
  std::stable_sort(
      ev.begin(), ev.end(),
      [](const PathEvent& a, const PathEvent& b) { return a.time < b.time; });
}

// The executed part: a pose at the end of the first sub-step (t_m + one
// sub-step), inserted where the time profile reaches it.
void PathAdvector::Impl::mark_sub_step_end(const Trace& tr, const Polyline& pl,
                                           AdvectedPath* out) const {
  const std::vector<Eigen::Vector2d>& path = pl.path;
  const std::vector<double>& sigma = pl.sigma;
  const double t_exec = tr.t_m + sub_step;
  out->sub_step_end = out->poses.size() - 1;
  for (std::size_t k = 0; k + 1 < out->poses.size(); ++k) {
    if (out->poses[k].time == t_exec) {
      out->sub_step_end = k;
      break;
    }
    if (!(out->poses[k].time < t_exec && t_exec < out->poses[k + 1].time))
      continue;
    // The arc length where the time profile reaches t_exec (monotone).
    double lo = sigma[k], hi = sigma[k + 1];
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (tr.t_m + travel_time(pl, mid) < t_exec ? lo : hi) = mid;
    }
    const double u = (0.5 * (lo + hi) - sigma[k]) / (sigma[k + 1] - sigma[k]);
    const Eigen::Vector2d d = path[k + 1] - path[k];
    const Eigen::Vector2d q = path[k] + u * d;
    StampedPose at;
    at.time = t_exec;
    at.pose = Pose3D::from_2d({q.x(), q.y(), std::atan2(d.y(), d.x())});
    out->poses.insert(out->poses.begin() + static_cast<std::ptrdiff_t>(k + 1),
                      at);
    out->sub_step_end = k + 1;
    break;
  }
}

// The rules of path_advect.h, stage by stage.
AdvectedPath PathAdvector::Impl::advect(const Pose2D& start,
                                        const RoutePlan* route,
                                        int frame) const {
  const PathAdvectOptions& o = options;
  const int m = first_frame(frame);
  Trace tr;
  tr.p0 = start.position();
  Eigen::Vector2d wall_point;
  const double c0 = check_start(start, &wall_point);
  tr.blocked_wall = tr.p0;
  tr.heading = Eigen::Vector2d(std::cos(start.yaw), std::sin(start.yaw));
  if (route) {
    if (route->terminate)
      throw Error("route", "the route plan terminates the exploration (" +
                               route->reason +
                               "): there is no branch to "
                               "follow");
    if (route->branch < 0)
      throw Error("route", "the route plan has no branch to follow (" +
                               route->reason + ")");
    tr.heading = Eigen::Vector2d(std::cos(route->branch_angle),
                                 std::sin(route->branch_angle));
  }
  tr.t_m = seq.times[static_cast<std::size_t>(m)];
  tr.S = o.sub_steps * sub_step * o.speed;
  const double s_probe = std::max(tr.S + o.slow_down_distance,
                                  std::max(tr.S, o.look_ahead_unknown));
  tr.line = {{tr.p0, 0.0}};

  retreat_from_wall(tr, c0, wall_point);      // rule 3
  if (route) leave_along_branch(tr, *route);  // rule 4
  trace_pathline(tr, s_probe);                // rules 1-2, 5, 8
  const bool probe_blocked_before_end = tr.blocked;
  const int unknown_node = first_unknown_node(tr.line);          // rule 10
  const NearPoints near = points_near(tr);                       // rule 6
  PathEnd end = choose_end(tr, near, probe_blocked_before_end);  // 7, 9
  const KnownSpace known(space, o, tr.p0);
  cut_at_unknown(tr, known, end);  // rule 13
  const Polyline pl = polyline(tr, end, known);

  AdvectedPath out;
  out.start_frame = m;
  out.start_time = tr.t_m;
  time_poses(tr, pl, start.yaw, &out);
  add_events(tr, pl, end, near, unknown_node, m, &out);
  mark_sub_step_end(tr, pl, &out);
  return out;
}

AdvectedPath advect_path(const TensorField& sequence, const FloorMap& map,
                         const Pose2D& start, const RoutePlan* route,
                         const PathAdvectOptions& options) {
  return PathAdvector(sequence, map, options).advect(start, route);
}

std::string advect_path_file(const PathAdvectFiles& files, const Pose2D& start,
                             PathAdvectOptions options,
                             const std::string& provenance) {
  if (!files.events.empty() && file_extension(files.events) != ".json")
    throw Error(files.events, "the events output must be a .json file");
  if (!files.events.empty() && files.events == files.output)
    throw Error(files.events, "the events and the path need two files");
  std::vector<std::string> outputs{files.output};
  if (!files.events.empty()) outputs.push_back(files.events);
  for (const std::string& out : outputs) {
    check_not_input(out, {files.input, files.map});
    if (!files.route.empty()) check_not_input(out, {files.route});
  }
  if (!files.robot.empty()) {
    const RobotProfile robot = load_robot_profile(files.robot);
    options.robot_radius = robot.base_radius;
    options.angular_speed = robot.max_angular_speed;
  }
  if (!std::isnan(files.angular_speed_deg))
    options.angular_speed =
        files.angular_speed_deg * 3.14159265358979323846 / 180.0;
  options.validate();
  if (files.skeleton && files.transit)
    throw Error("--skeleton", "and --transit exclude each other");
  if (files.skeleton &&
      (!files.has_target || files.route.empty() || files.topology.empty()))
    throw Error("--skeleton",
                "needs --target x,y, --route route.json and --topology "
                "topo.json");
  const TensorField seq = read_tfield(files.input);
  const FloorMap map = read_floor_map(files.map);
  for (const std::string& out : outputs)
    check_not_input(out, {resolve_beside(files.map, map.meta.image)});
  RoutePlan route;
  if (!files.route.empty()) route = read_route_json(files.route);
  TopologyGraph graph;
  if (files.skeleton) graph = read_topology_json(files.topology);
  AdvectedPath path;
  try {
    if (files.transit || files.skeleton) {
      if (!files.has_target && files.route.empty())
        throw Error("--transit", "needs --target x,y or --route route.json");
      if (!files.has_target && route.target_edge < 0)
        throw Error(files.route, "the route has no target to transit to");
      const PathAdvector advector(seq, map, options, files.input);
      const int frames = static_cast<int>(seq.frame_count());
      const int m =
          options.start_frame < 0 ? (frames - 1) / 2 : options.start_frame;
      if (m >= frames - 1)
        throw Error("--start-frame", "must be below the last frame index " +
                                         std::to_string(frames - 1));
      TransitOptions t;
      t.speed = options.speed;
      t.robot_radius = options.robot_radius;
      t.arrive_distance = files.arrive_distance;
      t.step = options.step;
      t.angular_speed = options.angular_speed;
      t.unknown_blocks = options.unknown_blocks;
      t.start_zone = options.start_zone;
      const double t0 = seq.times[static_cast<std::size_t>(m)];
      const double dt = (seq.times.back() - seq.times.front()) / (frames - 1);
      if (files.skeleton) {
        const SkeletonCorridor corridor =
            skeleton_corridor(graph, route, files.target, files.skeleton_weight,
                              files.skeleton_band);
        if (corridor.polylines.empty())
          throw Error(files.topology, "the topology graph has no edges");
        path = plan_skeleton_path(map, start, files.target, corridor, t0, dt, m,
                                  t);
      } else {
        path = plan_transit(map, start,
                            files.has_target ? files.target : route.target, t0,
                            dt, m, t);
      }
    } else {
      path = PathAdvector(seq, map, options, files.input)
                 .advect(start, files.route.empty() ? nullptr : &route, -1,
                         files.has_reference_yaw
                             ? files.reference_yaw
                             : std::numeric_limits<double>::quiet_NaN());
    }
  } catch (const Error& e) {
    if (e.file() == "route") throw Error(files.route, e.what());
    throw;
  }
  path.events.provenance = provenance;

  // Both outputs are prepared before either is committed.
  AtomicFile tum(files.output);
  write_tum(tum.stream(), path.poses,
            {"provenance: " + provenance,
             "robot base path (z = 0, yaw from the tangent) from frame " +
                 std::to_string(path.start_frame) +
                 " at t = " + format_double(path.start_time) + " s"});
  std::unique_ptr<AtomicFile> events;
  if (!files.events.empty()) {
    events = std::make_unique<AtomicFile>(files.events);
    write_path_events_json(events->stream(), path.events);
  }
  tum.commit();
  if (events) events->commit();

  nlohmann::ordered_json j;
  j["content"] = "robot_path";
  j["output"] = files.output;
  j["events_output"] = files.events.empty()
                           ? nlohmann::ordered_json(nullptr)
                           : nlohmann::ordered_json(files.events);
  j["start_frame"] = path.start_frame;
  j["start_time_s"] = path.start_time;
  j["poses"] = path.poses.size();
  j["sub_step_end"] = path.sub_step_end;
  j["length_m"] = path.length;
  j["duration_s"] = path.duration;
  j["max_curvature"] = path.max_curvature;
  j["clearance_m"] = path.clearance;
  j["robot_radius_m"] = options.robot_radius;
  j["end"] = to_string(path.events.events.back().type);
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  for (const PathEvent& e : path.events.events) {
    const char* name = to_string(e.type);
    counts[name] = counts.contains(name) ? counts[name].get<int>() + 1 : 1;
  }
  j["events"] = counts;
  return j.dump(2);
}

}  // namespace ts
