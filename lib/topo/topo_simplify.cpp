#include "topo/topo_simplify.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <queue>
#include <set>
#include <sstream>
#include <utility>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/field_sampler.h"
#include "core/geometry2d.h"
#include "core/lattice.h"
#include "core/parse.h"
#include "io/robot_profile.h"
#include "io/tfield.h"
#include "io/topology_json.h"
#include "topo/degenerate.h"
#include "topo/free_space.h"
#include "topo/separatrix.h"

namespace ts {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Radius (m) of the boundary around a corner apex whose walls are measured.
constexpr double kApexRadius = 0.4;
// Cells this close to the apex (cells) are left out of the wall fit.
constexpr double kApexHole = 3.0;

double degrees(double radians) { return radians * 180.0 / kPi; }


SimplifyCounts count_points(const std::vector<DegeneratePoint>& points) {
  SimplifyCounts c;
  c.points = static_cast<int>(points.size());
  for (const DegeneratePoint& p : points) {
    c.wedges += p.type == DegenerateType::kWedge;
    c.trisectors += p.type == DegenerateType::kTrisector;
    c.higher_order += p.type == DegenerateType::kHigherOrder;
  }
  return c;
}

SimplifyCounts frame_counts(const TensorField& field,
                            const TopologyOptions& topology,
                            const FloorMap& map, const std::string& source) {
  DetectionOptions d = topology.detection;
  SimplifyCounts c =
      count_points(detect_degenerate_points(field.frames[0], field.grid, d));
  c.nodes = static_cast<int>(
      extract_topology(field, 0, &map, topology, source).points.size());
  return c;
}

SimplifyReportPoint report_point(const DegeneratePoint& p) {
  SimplifyReportPoint r;
  r.id = p.id;
  r.type = to_string(p.type);
  r.position = p.position;
  r.lfs = p.lfs;
  return r;
}

// A key for "this candidate with these points", stable while the points do
// not move (positions of untouched points are reproduced bit for bit).
std::string candidate_key(const std::string& rule,
                          std::vector<const DegeneratePoint*> points) {
  std::ostringstream s;
  s << rule;
  for (const DegeneratePoint* p : points)
    s << ' ' << format_double(p->position.x()) << ','
      << format_double(p->position.y());
  return s.str();
}

// The routing graph's point p and a polyline oriented away from it.
std::vector<Eigen::Vector2d> oriented_polyline(const TopoEdge& e, int from) {
  std::vector<Eigen::Vector2d> line = e.polyline;
  if (e.from != from) std::reverse(line.begin(), line.end());
  return line;
}

// The point at arc length s along a polyline (clamped to its ends).
Eigen::Vector2d point_at_arc(const std::vector<Eigen::Vector2d>& line,
                             double s) {
  for (std::size_t k = 1; k < line.size(); ++k) {
    const double l = (line[k] - line[k - 1]).norm();
    if (s <= l && l > 0.0)
      return line[k - 1] + (s / l) * (line[k] - line[k - 1]);
    s -= l;
  }
  return line.back();
}

// The polyline points within `reach` metres of arc from its start (the
// start itself excluded).
std::vector<Eigen::Vector2d> near_samples(
    const std::vector<Eigen::Vector2d>& line, double reach) {
  std::vector<Eigen::Vector2d> out;
  double s = 0.0;
  for (std::size_t k = 1; k < line.size(); ++k) {
    s += (line[k] - line[k - 1]).norm();
    if (s > reach) break;
    out.push_back(line[k]);
  }
  return out;
}

bool routing_end(EdgeEnd end) {
  return end == EdgeEnd::kDegeneratePoint || end == EdgeEnd::kUnknown;
}

// The map must be on the field's lattice (same resolution, origins a whole
// number of cells apart) and overlap it.
void check_grids(const GridGeometry& field, const GridGeometry& map,
                 const std::string& map_source) {
  if (!same_resolution(map, field)) {
    std::ostringstream s;
    s << "the floor map's resolution (" << map.resolution
      << " m) differs from the field's (" << field.resolution << " m)";
    throw Error(map_source, s.str());
  }
  if (!on_common_lattice(map, field))
    throw Error(map_source,
                "the floor map's origin is not on the field's "
                "cell lattice (mismatched grids)");
  const Eigen::Vector2d flo = field.origin, fhi = field.max_corner();
  const Eigen::Vector2d mlo = map.origin, mhi = map.max_corner();
  if (!(mlo.x() < fhi.x() && mlo.y() < fhi.y() && flo.x() < mhi.x() &&
        flo.y() < mhi.y()))
    throw Error(map_source, "the floor map does not overlap the field");
}

// The obstacle clearance of the robot at p: lfs (metres), +infinity where
// it is unknown (no occupied cell, or p outside the map). clear() decides
// "clearance >= need" from the distance transform where the value at the
// centre of p's map cell settles it (lfs moves by at most half a cell
// diagonal within a cell) and computes lfs exactly only otherwise.
struct Clearance {
  const FreeSpace& space;
  const Grid2D<float>& distance;  // cells, per map cell

  double at(const Eigen::Vector2d& p) const {
    const double l = local_feature_size(space, p);
    return l < 0.0 ? kInf : l;
  }
  bool clear(const Eigen::Vector2d& p, double need) const {
    if (!space.has_map() || distance.size() == 0) return true;
    const Eigen::Vector2i c = distance.world_to_cell(p);
    if (!distance.inside(c.x(), c.y())) return true;
    const double res = distance.resolution();
    const double d = static_cast<double>(distance.at(c.x(), c.y())) * res;
    const double slack = 0.7072 * res;
    if (d - slack >= need) return true;
    if (d + slack < need) return false;
    return at(p) >= need;
  }
};

class Simplifier {
 public:
  Simplifier(TensorField& field, const FloorMap& map,
             const TopologyGraph* gains, const SimplifyOptions& options,
             const std::string& source)
      : field_(field),
        map_(map),
        gains_(gains),
        o_(synced(options)),
        source_(source),
        space_(map),
        distance_(obstacle_distance(space_)),
        clearance_{space_, distance_},
        res_(field.grid.resolution) {}

  void run(SimplifyReport& report) {
    for (int round = 0; round < o_.max_rounds; ++round) {
      round_ = round;
      last_round_ = round + 1 == o_.max_rounds;
      graph_ = extract_topology(field_, 0, &map_, o_.topology, source_);
      if (round == 0)
        report.before.nodes = static_cast<int>(graph_.points.size());
      edited_.clear();
      used_.assign(graph_.points.size(), 0);
      did_ = false;
      report.rounds = round + 1;
      if (o_.cancel) cancel_rule(report);
      if (o_.corner) corner_rule(report);
      if (gains_) dead_end_rule(report);
      if (o_.trisector) trisector_rule(report);
      if (!did_) break;
    }
  }

 private:
  // The edits verify with the detection the graph is extracted with.
  static SimplifyOptions synced(SimplifyOptions o) {
    o.edit.detection = o.topology.detection;
    return o;
  }

  // --- bookkeeping ---------------------------------------------------------

  // A point moved by an operation of this run (never operated on again).
  bool moved_before(const DegeneratePoint& p) const {
    for (const Eigen::Vector2d& m : moved_)
      if ((m - p.position).norm() <= 0.5 * res_) return true;
    return false;
  }
  // In (or within two cells of) a region edited in this round.
  bool in_edited(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d c =
        (p - field_.grid.origin) / res_ - Eigen::Vector2d(0.5, 0.5);
    for (const CellBox& b : edited_)
      if (c.x() >= b.i0 - 2 && c.x() <= b.i1 + 1 && c.y() >= b.j0 - 2 &&
          c.y() <= b.j1 + 1)
        return true;
    return false;
  }

  // Common gate of every candidate: true when it is to be evaluated now.
  // Records a refusal when it would wait beyond the last round.
  bool admit(const std::string& rule, const std::vector<int>& ids,
             const std::string& key, SimplifyReport& report) {
    for (int id : ids)
      if (used_[id] || moved_before(graph_.points[id])) return false;
    if (settled_.count(key)) return false;
    bool waits = false;
    for (int id : ids) waits = waits || in_edited(graph_.points[id].position);
    if (!waits) return true;
    if (last_round_) {
      SimplifyReportEntry e = entry(rule, ids);
      e.reason = "next to an edit of the last round (raise --max-rounds)";
      report.operations.push_back(e);
      settled_.insert(key);
    }
    return false;
  }

  SimplifyReportEntry entry(const std::string& rule,
                            const std::vector<int>& ids) const {
    SimplifyReportEntry e;
    e.round = round_;
    e.rule = rule;
    for (int id : ids) e.points.push_back(report_point(graph_.points[id]));
    return e;
  }

  void refuse(SimplifyReportEntry& e, const std::string& key,
              const std::string& reason, SimplifyReport& report) {
    e.done = false;
    e.reason = reason;
    settled_.insert(key);
    report.operations.push_back(e);
  }

  static void record_edit(SimplifyReportEntry& e, const EditOutcome& out) {
    e.i0 = out.box.i0;
    e.j0 = out.box.j0;
    e.i1 = out.box.i1;
    e.j1 = out.box.j1;
    e.region_cells = out.cells;
    e.iterations = out.iterations;
  }

  // A move of node `id` to `target` for `rule`, recorded in `e`.
  bool apply_move(int id, const Eigen::Vector2d& target, SimplifyReportEntry& e,
                  const std::string& key, const std::string& what,
                  SimplifyReport& report) {
    const DegeneratePoint& p = graph_.points[id];
    e.has_target = true;
    e.target = target;
    e.numbers.emplace_back("move_m", (target - p.position).norm());
    const EditOutcome out =
        move_degenerate_point(field_, 0, p, target, o_.edit);
    record_edit(e, out);
    if (!out.done) {
      refuse(e, key, "edit not verified: " + out.reason, report);
      return false;
    }
    commit_move(id, out);
    e.done = true;
    e.has_landed = true;
    e.landed = out.landed;
    e.numbers.emplace_back("landing_error_cells", out.landing_error);
    e.reason = what + " (" + out.method + ")";
    report.operations.push_back(e);
    return true;
  }

  void commit_move(int id, const EditOutcome& out) {
    used_[id] = 1;
    moved_.push_back(out.landed);
    edited_.push_back(out.box);
    did_ = true;
  }

  // --- (d) cancellation ----------------------------------------------------

  void cancel_rule(SimplifyReport& report) {
    const int n = static_cast<int>(graph_.points.size());
    std::vector<std::vector<double>> dist(n);
    for (int a = 0; a < n; ++a) dist[a] = skeleton_distances(graph_, a);
    // Each node's nearest node of the opposite type (ties: lower id).
    std::set<std::pair<int, int>> pairs;  // (wedge, trisector)
    for (int a = 0; a < n; ++a) {
      const int wa = graph_.points[a].winding;
      if (std::abs(wa) != 1) continue;
      int best = -1;
      for (int b = 0; b < n; ++b)
        if (graph_.points[b].winding == -wa && std::isfinite(dist[a][b]) &&
            (best < 0 || dist[a][b] < dist[a][best]))
          best = b;
      if (best < 0) continue;
      pairs.insert(wa > 0 ? std::make_pair(a, best) : std::make_pair(best, a));
    }
    std::vector<std::pair<int, int>> order(pairs.begin(), pairs.end());
    std::stable_sort(order.begin(), order.end(),
                     [&](const auto& x, const auto& y) {
                       return dist[x.first][x.second] < dist[y.first][y.second];
                     });
    for (const auto& [w, t] : order) {
      const DegeneratePoint& pw = graph_.points[w];
      const DegeneratePoint& pt = graph_.points[t];
      const std::string key = candidate_key("cancel", {&pw, &pt});
      // A shortest path through a node cancelled this round is stale: the
      // pair waits for the next round's graph.
      bool stale = false;
      for (int u = 0; u < n; ++u)
        stale = stale || (used_[u] && u != w && u != t &&
                          dist[w][u] + dist[u][t] <= dist[w][t] * (1 + 1e-12));
      if (stale) {
        if (last_round_ && !settled_.count(key)) {
          SimplifyReportEntry e = entry("cancel", {w, t});
          e.reason =
              "its shortest path crossed an edit of the last round "
              "(raise --max-rounds)";
          report.operations.push_back(e);
          settled_.insert(key);
        }
        continue;
      }
      if (!admit("cancel", {w, t}, key, report)) continue;
      SimplifyReportEntry e = entry("cancel", {w, t});
      const double d = dist[w][t];
      e.numbers.emplace_back("d_skel_m", d);
      e.numbers.emplace_back("lfs_wedge_m", pw.lfs);
      e.numbers.emplace_back("lfs_trisector_m", pt.lfs);
      if (pw.lfs < 0.0 || pt.lfs < 0.0) {
        refuse(e, key, "local feature size unknown (no occupied cell)", report);
        continue;
      }
      const double sum = pw.lfs + pt.lfs;
      e.numbers.emplace_back("lfs_sum_m", sum);
      if (!(d < sum)) {
        refuse(e, key,
               "d_skel >= lfs(W) + lfs(T): a topologically significant pair",
               report);
        continue;
      }
      const EditOutcome out =
          cancel_degenerate_pair(field_, 0, pw, pt, o_.edit);
      record_edit(e, out);
      if (!out.done) {
        refuse(e, key, "edit not verified: " + out.reason, report);
        continue;
      }
      used_[w] = used_[t] = 1;
      edited_.push_back(out.box);
      did_ = true;
      e.done = true;
      e.reason = "cancelled: the region is regular (" + out.method + ")";
      report.operations.push_back(e);
    }
  }

  // --- (a) corner wedges ---------------------------------------------------

  void corner_rule(SimplifyReport& report) {
    for (const DegeneratePoint& p : graph_.points) {
      if (p.winding != 1) continue;
      const std::string key = candidate_key("corner", {&p});
      if (!admit("corner", {p.id}, key, report)) continue;
      SimplifyReportEntry e = entry("corner", {p.id});
      e.numbers.emplace_back("separatrices", p.separatrix_angles.size());
      if (p.separatrix_angles.size() != 3) {
        refuse(e, key, "one separatrix: an end of the skeleton, not a corner",
               report);
        continue;
      }
      const WedgeSector sector = wedge_hyperbolic_sector(field_, 0, p);
      if (!sector.found) {
        refuse(e, key, "no single hyperbolic sector", report);
        continue;
      }
      e.numbers.emplace_back("angle_deg", degrees(sector.angle));
      e.numbers.emplace_back("threshold_deg", o_.corner_angle);
      e.numbers.emplace_back("direction_deg", degrees(sector.direction));
      if (!(degrees(sector.angle) < o_.corner_angle)) {
        refuse(e, key,
               "its separatrices meet at no less than the threshold: "
               "not a sharp corner",
               report);
        continue;
      }
      // Walk towards the corner until the first cell that is not free.
      const Eigen::Vector2d dir(std::cos(sector.direction),
                                std::sin(sector.direction));
      const double step = 0.25 * res_, clearance = o_.corner_clearance * res_;
      Eigen::Vector2d target = p.position;
      bool apex = false;
      SpaceClass hit = SpaceClass::kFree;
      double apex_distance = 0.0;
      for (double s = step; s <= o_.max_move + clearance; s += step) {
        const Eigen::Vector2d q = p.position + s * dir;
        hit = space_.classify(q);
        if (hit != SpaceClass::kFree) {
          apex = true;
          apex_distance = s;
          break;
        }
        if (s <= o_.max_move && clearance_.clear(q, clearance)) target = q;
      }
      if (!apex) {
        refuse(e, key, "no obstacle within --max-move towards the corner",
               report);
        continue;
      }
      e.numbers.emplace_back("apex_distance_m", apex_distance);
      if (hit == SpaceClass::kUnknown) {
        refuse(e, key, "the way to the corner runs into unknown space", report);
        continue;
      }
      // The walls at the apex decide, not the sector alone: a rasterised
      // right angle makes sectors of 89.7-89.9 degrees (a knife edge at
      // the paper's 90), its walls measure 90 to a few degrees.
      const double wall_angle = apex_wall_angle(p.position + apex_distance * dir,
                                                dir);
      e.numbers.emplace_back("wall_angle_deg", wall_angle);
      e.numbers.emplace_back("wall_threshold_deg",
                             o_.corner_angle - o_.corner_margin);
      if (!(wall_angle < o_.corner_angle - o_.corner_margin)) {
        refuse(e, key,
               wall_angle >= 180.0
                   ? "no corner at the apex: one wall only"
                   : "the walls at the apex meet at no less than "
                     "--corner-angle minus --corner-margin",
               report);
        continue;
      }
      if ((target - p.position).norm() < res_) {
        refuse(e, key, "already within one cell of its corner target", report);
        continue;
      }
      apply_move(p.id, target, e, key, "moved into the corner", report);
    }
  }

  // The opening angle (degrees) of the walls at `apex`, reached along `dir`:
  // the boundary cells (occupied, with a free 4-neighbour) within
  // kApexRadius of it but not within kApexHole cells are split by the side of the line through the apex
  // along dir, each side's principal axis is oriented away from the apex,
  // and the angle between the two is the corner's. 180 when a side holds
  // fewer than 3 cells (the walk met a wall, not a corner).
  double apex_wall_angle(const Eigen::Vector2d& apex,
                         const Eigen::Vector2d& dir) const {
    const Grid2D<std::uint8_t>& c = space_.classes();
    const auto kFree = static_cast<std::uint8_t>(SpaceClass::kFree);
    const auto kOcc = static_cast<std::uint8_t>(SpaceClass::kOccupied);
    const double radius = std::max(4.0 * res_, kApexRadius);
    const Eigen::Vector2i a = c.world_to_cell(apex);
    const int r = static_cast<int>(std::ceil(radius / c.resolution()));
    Eigen::Vector2d sum[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
    Eigen::Matrix2d outer[2] = {Eigen::Matrix2d::Zero(),
                                Eigen::Matrix2d::Zero()};
    int n[2] = {0, 0};
    auto free_at = [&](int i, int j) {
      return c.inside(i, j) && c.at(i, j) == kFree;
    };
    for (int j = a.y() - r; j <= a.y() + r; ++j)
      for (int i = a.x() - r; i <= a.x() + r; ++i) {
        if (!c.inside(i, j) || c.at(i, j) != kOcc) continue;
        if (!(free_at(i - 1, j) || free_at(i + 1, j) || free_at(i, j - 1) ||
              free_at(i, j + 1)))
          continue;
        const Eigen::Vector2d d = c.cell_center(i, j) - apex;
        // An annulus: the walk ends on one wall near the apex, whose cells
        // next to it would fall on the other side of the walk's line.
        if (d.norm() > radius || d.norm() < kApexHole * res_) continue;
        const int side = dir.x() * d.y() - dir.y() * d.x() >= 0.0 ? 0 : 1;
        sum[side] += d;
        outer[side] += d * d.transpose();
        ++n[side];
      }
    if (n[0] < 3 || n[1] < 3) return 180.0;
    Eigen::Vector2d u[2];
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d m = sum[k] / n[k];
      const Eigen::Matrix2d cov = outer[k] / n[k] - m * m.transpose();
      const double phi =
          0.5 * std::atan2(2.0 * cov(0, 1), cov(0, 0) - cov(1, 1));
      u[k] = Eigen::Vector2d(std::cos(phi), std::sin(phi));
      if (u[k].dot(m) < 0.0) u[k] = -u[k];
    }
    return degrees(std::acos(std::clamp(u[0].dot(u[1]), -1.0, 1.0)));
  }

  // --- (b) dead-end wedges -------------------------------------------------

  // The largest gain around p in the gain graph; -1 without data.
  double gain_around(const DegeneratePoint& p) const {
    double g = -1.0;
    int node = -1;
    double best = 2.0 * res_;
    for (const DegeneratePoint& q : gains_->points)
      if (q.winding == p.winding && (q.position - p.position).norm() <= best) {
        best = (q.position - p.position).norm();
        node = q.id;
      }
    for (const TopoEdge& e : gains_->edges) {
      if (node >= 0 && (e.from == node || e.to == node) && e.mean_gain >= 0.0)
        g = std::max(g, e.mean_gain);
      for (std::size_t k = 0; k < e.samples.size() && k < e.sample_gain.size();
           ++k)
        if ((e.samples[k] - p.position).norm() <= o_.gain_radius)
          g = std::max(g, e.sample_gain[k]);
    }
    return g;
  }

  // The separatrix that leaves wedge p along its one ray and ends at another
  // node (traced from p, or from that node and kept instead as the same
  // separatrix), oriented from p; the shortest if several; null if none.
  const std::vector<Eigen::Vector2d>* end_path(const DegeneratePoint& p) {
    const Eigen::Vector2d ray(std::cos(p.separatrix_angles[0]),
                              std::sin(p.separatrix_angles[0]));
    double best = kInf;
    end_path_.clear();
    for (const TopoEdge& edge : graph_.edges) {
      if (edge.end != EdgeEnd::kDegeneratePoint || edge.to == edge.from ||
          (edge.from != p.id && edge.to != p.id))
        continue;
      std::vector<Eigen::Vector2d> line = oriented_polyline(edge, p.id);
      // Its direction one cell out must be the ray's (within 30 degrees).
      const Eigen::Vector2d d = point_at_arc(line, res_) - p.position;
      if (d.norm() <= 0.0 || d.normalized().dot(ray) < std::cos(kPi / 6))
        continue;
      if (edge.length < best) {
        best = edge.length;
        end_path_ = std::move(line);
      }
    }
    return std::isfinite(best) ? &end_path_ : nullptr;
  }

  void dead_end_rule(SimplifyReport& report) {
    for (const DegeneratePoint& p : graph_.points) {
      if (p.winding != 1) continue;
      const std::string key = candidate_key("dead_end", {&p});
      if (!admit("dead_end", {p.id}, key, report)) continue;
      SimplifyReportEntry e = entry("dead_end", {p.id});
      const double gain = gain_around(p);
      e.numbers.emplace_back("gain", gain);
      e.numbers.emplace_back("threshold", o_.gain_threshold);
      if (gain < 0.0) {
        refuse(e, key, "no gain data around the wedge", report);
        continue;
      }
      if (!(gain < o_.gain_threshold)) {
        refuse(e, key, "information is left around it", report);
        continue;
      }
      // An end of the skeleton: one separatrix ray, and that separatrix
      // reaches another point (the end path to retreat along).
      e.numbers.emplace_back("separatrices", p.separatrix_angles.size());
      if (p.separatrix_angles.size() != 1) {
        refuse(e, key, "not a dead end: more than one separatrix", report);
        continue;
      }
      const std::vector<Eigen::Vector2d>* path = end_path(p);
      if (!path) {
        refuse(e, key,
               "not a dead end: its separatrix reaches no other "
               "point",
               report);
        continue;
      }
      const std::vector<Eigen::Vector2d>& line = *path;
      const double length = polyline_length(line);
      const double s = length - o_.dead_end_keep * res_;
      e.numbers.emplace_back("end_path_m", length);
      if (s < res_) {
        refuse(e, key, "the end path is already short (--dead-end-keep)",
               report);
        continue;
      }
      if (s > o_.max_move) {
        refuse(e, key, "the end path is longer than --max-move", report);
        continue;
      }
      apply_move(p.id, point_at_arc(line, s), e, key,
                 "moved along its separatrix: the end path is gone", report);
    }
  }

  // --- (c) trisectors ------------------------------------------------------

  double required_clearance() const {
    return o_.robot_radius + 0.5 * map_.cells.resolution();
  }

  // The routing separatrices' samples of node `id` within the reach.
  std::vector<Eigen::Vector2d> trisector_samples(int id) const {
    std::vector<Eigen::Vector2d> out;
    for (const TopoEdge& edge : graph_.edges) {
      if (edge.from != id && edge.to != id) continue;
      if (!routing_end(edge.end)) continue;
      const std::vector<Eigen::Vector2d> s =
          near_samples(oriented_polyline(edge, id), o_.trisector_reach);
      out.insert(out.end(), s.begin(), s.end());
    }
    return out;
  }

  // The smallest clearance of p and the samples (exact, metres).
  double min_clearance(const Eigen::Vector2d& p,
                       const std::vector<Eigen::Vector2d>& samples) const {
    double c = clearance_.at(p);
    for (const Eigen::Vector2d& s : samples) c = std::min(c, clearance_.at(s));
    return c;
  }
  // Whether p and the samples, shifted by `shift`, are all collision-free.
  bool collision_free(const Eigen::Vector2d& p,
                      const std::vector<Eigen::Vector2d>& samples,
                      const Eigen::Vector2d& shift, double need) const {
    if (!clearance_.clear(p + shift, need)) return false;
    for (const Eigen::Vector2d& s : samples)
      if (!clearance_.clear(s + shift, need)) return false;
    return true;
  }

  // After a move: the moved point's routing separatrices traced again.
  double traced_clearance(const Eigen::Vector2d& landed) const {
    std::vector<DegeneratePoint> points = detect_degenerate_points(
        field_.frames[0], field_.grid, o_.topology.detection);
    int id = -1;
    for (std::size_t k = 0; k < points.size(); ++k) {
      points[k].id = static_cast<int>(k);
      if (points[k].winding == -1 &&
          (id < 0 || (points[k].position - landed).norm() <
                         (points[id].position - landed).norm()))
        id = static_cast<int>(k);
    }
    if (id < 0) return -1.0;
    const SeparatrixTracer tracer(field_, 0, points, space_, o_.topology.trace);
    double c = clearance_.at(points[id].position);
    for (double angle : points[id].separatrix_angles) {
      const SeparatrixTrace t = tracer.trace(id, angle);
      if (!routing_end(t.end)) continue;
      for (const Eigen::Vector2d& s :
           near_samples(t.polyline, o_.trisector_reach))
        c = std::min(c, clearance_.at(s));
    }
    return c;
  }

  void trisector_rule(SimplifyReport& report) {
    const double need = required_clearance();
    for (const DegeneratePoint& p : graph_.points) {
      if (p.winding != -1) continue;
      const std::string key = candidate_key("trisector", {&p});
      if (!admit("trisector", {p.id}, key, report)) continue;
      SimplifyReportEntry e = entry("trisector", {p.id});
      const std::vector<Eigen::Vector2d> samples = trisector_samples(p.id);
      const double now = min_clearance(p.position, samples);
      e.numbers.emplace_back("required_clearance_m", need);
      e.numbers.emplace_back("clearance_m", std::isfinite(now) ? now : -1.0);
      e.numbers.emplace_back("samples", samples.size());
      if (now >= need) {
        refuse(e, key, "nothing to do: already collision-free", report);
        continue;
      }
      // Dual-square centres (cell corners) within max_move, nearest first.
      const GridGeometry& g = field_.grid;
      const int r = static_cast<int>(std::ceil(o_.max_move / res_));
      const Eigen::Vector2i c0 = dual_square_of(g, p.position);
      std::vector<std::pair<double, Eigen::Vector2d>> targets;
      for (int dj = -r; dj <= r; ++dj)
        for (int di = -r; di <= r; ++di) {
          const Eigen::Vector2d q =
              g.origin +
              Eigen::Vector2d(c0.x() + di + 1, c0.y() + dj + 1) * res_;
          const double d = (q - p.position).norm();
          if (d <= o_.max_move && d >= res_) targets.emplace_back(d, q);
        }
      std::stable_sort(
          targets.begin(), targets.end(),
          [](const auto& a, const auto& b) { return a.first < b.first; });
      int attempts = 0;
      bool done = false;
      std::string last = "no collision-free position within --max-move";
      for (const auto& [d, q] : targets) {
        if (attempts >= o_.trisector_attempts) break;
        if (space_.classify(q) != SpaceClass::kFree) continue;
        if (!collision_free(p.position, samples, q - p.position, need))
          continue;
        ++attempts;
        const TensorField saved = field_;
        // Its separatrices within the reach move rigidly with it.
        const EditOutcome out =
            move_degenerate_point(field_, 0, p, q, o_.edit, o_.trisector_reach);
        record_edit(e, out);
        if (!out.done) {
          last = "edit not verified: " + out.reason;
          continue;
        }
        const double after = traced_clearance(out.landed);
        if (after < need) {
          field_ = saved;  // undo: the traced separatrices still collide
          std::ostringstream s;
          s << "after the move its separatrices come within " << after
            << " m of an obstacle";
          last = s.str();
          continue;
        }
        commit_move(p.id, out);
        e.done = true;
        e.has_target = e.has_landed = true;
        e.target = q;
        e.landed = out.landed;
        e.numbers.emplace_back("move_m", d);
        e.numbers.emplace_back("clearance_after_m",
                               std::isfinite(after) ? after : -1.0);
        e.numbers.emplace_back("landing_error_cells", out.landing_error);
        e.numbers.emplace_back("attempts", attempts);
        e.reason = "moved away from obstacles (" + out.method + ")";
        report.operations.push_back(e);
        done = true;
        break;
      }
      if (!done) {
        e.numbers.emplace_back("attempts", attempts);
        refuse(e, key, last, report);
      }
    }
  }

  TensorField& field_;
  const FloorMap& map_;
  const TopologyGraph* gains_;
  const SimplifyOptions o_;
  std::string source_;
  FreeSpace space_;
  Grid2D<float> distance_;
  Clearance clearance_;
  double res_;
  TopologyGraph graph_;
  int round_ = 0;
  bool last_round_ = false;
  bool did_ = false;
  std::vector<char> used_;                 // node took part this round
  std::vector<Eigen::Vector2d> moved_;     // where moved points are now
  std::vector<CellBox> edited_;            // regions edited this round
  std::vector<Eigen::Vector2d> end_path_;  // scratch of end_path()
  std::set<std::string> settled_;          // refused candidates
};

}  // namespace

void SimplifyOptions::validate() const {
  topology.validate();
  edit.validate();
  const auto check = [](bool ok, const char* option, const char* what) {
    if (!ok) throw Error(option, what);
  };
  check(corner_margin >= 0.0 && corner_margin < 90.0, "--corner-margin",
        "must lie in [0, 90) degrees");
  check(corner_angle > 0.0 && corner_angle <= 180.0, "--corner-angle",
        "must be in (0, 180] degrees");
  check(corner_clearance >= 0.5 && corner_clearance <= 20.0,
        "--corner-clearance", "must be in [0.5, 20] cells");
  check(gain_threshold > 0.0 && gain_threshold <= 1.0, "--gain-threshold",
        "must be in (0, 1]");
  check(gain_radius > 0.0 && std::isfinite(gain_radius), "--gain-radius",
        "must be positive");
  check(dead_end_keep >= 1.0 && dead_end_keep <= 100.0, "--dead-end-keep",
        "must be in [1, 100] cells");
  check(robot_radius > 0.0 && std::isfinite(robot_radius), "--robot",
        "the robot's base radius must be positive");
  check(trisector_reach >= 0.0 && std::isfinite(trisector_reach),
        "--trisector-reach", "must be >= 0");
  check(trisector_attempts >= 1 && trisector_attempts <= 100,
        "--trisector-attempts", "must be in [1, 100]");
  check(max_move > 0.0 && max_move <= 20.0, "--max-move",
        "must be in (0, 20] metres");
  check(max_rounds >= 1 && max_rounds <= 100, "--max-rounds",
        "must be in [1, 100]");
}

std::vector<double> skeleton_distances(const TopologyGraph& graph, int source) {
  const int n = static_cast<int>(graph.points.size());
  std::vector<std::vector<std::pair<int, double>>> adjacent(n);
  for (const TopoEdge& e : graph.edges) {
    if (e.from < 0 || e.to < 0 || e.from >= n || e.to >= n || e.from == e.to)
      continue;
    const double l = std::max(e.length, 0.0);
    adjacent[e.from].emplace_back(e.to, l);
    adjacent[e.to].emplace_back(e.from, l);
  }
  std::vector<double> dist(n, kInf);
  if (source < 0 || source >= n) return dist;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[source] = 0.0;
  queue.emplace(0.0, source);
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    for (const auto& [v, l] : adjacent[u])
      if (d + l < dist[v]) {
        dist[v] = d + l;
        queue.emplace(dist[v], v);
      }
  }
  return dist;
}

WedgeSector wedge_hyperbolic_sector(const TensorField& field, std::size_t frame,
                                    const DegeneratePoint& wedge,
                                    double radius_cells) {
  WedgeSector out;
  const std::vector<double>& rays = wedge.separatrix_angles;
  const int n = static_cast<int>(rays.size());
  if (n < 2) return out;
  const FieldSampler sampler(field);
  const double r = radius_cells * field.grid.resolution;
  // g(t) = arg V(c + r e^{it}) - 2 t is 0 (mod 2 pi) where the major
  // direction is radial and pi where it is tangential.
  const auto g = [&](double t) {
    const Eigen::Vector2d v = sampler.tensor_in_frame(
        wedge.position + r * Eigen::Vector2d(std::cos(t), std::sin(t)), frame);
    return std::atan2(v.y(), v.x()) - 2.0 * t;
  };
  constexpr int kSamples = 64;
  int hyperbolic = 0;
  for (int k = 0; k < n; ++k) {
    const double t0 = rays[k];
    const double t1 = k + 1 < n ? rays[k + 1] : rays[0] + 2.0 * kPi;
    double change = 0.0, prev = g(t0);
    for (int s = 1; s <= kSamples; ++s) {
      const double cur = g(t0 + (t1 - t0) * s / kSamples);
      change += wrap_angle_pi(cur - prev);
      prev = cur;
    }
    if (std::abs(change) > kPi) {
      ++hyperbolic;
      out.first = k;
      out.second = (k + 1) % n;
      out.width = t1 - t0;
    }
  }
  if (hyperbolic != 1) return WedgeSector();
  out.found = true;
  out.angle = std::min(out.width, 2.0 * kPi - out.width);
  out.direction = std::fmod(rays[out.first] + 0.5 * out.width, 2.0 * kPi);
  return out;
}

SimplifyResult simplify_topology(const TensorField& key, const FloorMap& map,
                                 const TopologyGraph* gains,
                                 const SimplifyOptions& options,
                                 const std::string& source,
                                 const std::string& map_source) {
  options.validate();
  key.validate(source);
  if (key.frame_count() != 1)
    throw Error(source, "has " + std::to_string(key.frame_count()) +
                            " frames, but topo-simplify edits a key frame "
                            "(one frame)");
  const TensorFrame& f = key.frames[0];
  bool nonzero = false;
  for (std::size_t k = 0; k < f.t11.size() && !nonzero; ++k)
    nonzero = f.t11[k] != 0.0f || f.t12[k] != 0.0f;
  if (!nonzero)
    throw Error(source,
                "the field is zero everywhere (no direction, no "
                "topology to simplify)");
  check_grids(key.grid, map.cells.geometry(), map_source);

  SimplifyResult result;
  result.field = key;
  SimplifyReport& report = result.report;
  report.rules = {
      {"cancel", options.cancel ? "on" : "off: --no-cancel"},
      {"corner", options.corner ? "on" : "off: --no-corner"},
      {"dead_end", gains ? "on" : "off: no --gain (no information gain known)"},
      {"trisector", options.trisector ? "on" : "off: --no-trisector"}};
  report.parameters = {
      {"corner_angle_deg", options.corner_angle},
      {"corner_margin_deg", options.corner_margin},
      {"corner_clearance_cells", options.corner_clearance},
      {"gain_threshold", options.gain_threshold},
      {"gain_radius_m", options.gain_radius},
      {"dead_end_keep_cells", options.dead_end_keep},
      {"robot_radius_m", options.robot_radius},
      {"trisector_reach_m", options.trisector_reach},
      {"max_move_m", options.max_move},
      {"initial_margin_cells", options.edit.initial_margin},
      {"margin_step_cells", options.edit.margin_step},
      {"max_iterations", static_cast<double>(options.edit.max_iterations)},
      {"max_rounds", static_cast<double>(options.max_rounds)}};
  report.before = count_points(
      detect_degenerate_points(f, key.grid, options.topology.detection));
  Simplifier(result.field, map, gains, options, source).run(report);
  report.after = frame_counts(result.field, options.topology, map, source);
  return result;
}

std::string simplify_topology_file(const SimplifyFiles& files,
                                   SimplifyOptions options,
                                   const std::string& provenance) {
  if (file_extension(files.output) != ".tfield")
    throw Error(files.output, "the output must be a .tfield file");
  if (!files.report.empty() && file_extension(files.report) != ".json")
    throw Error(files.report, "the report must be a .json file");
  check_not_input(files.output, {files.input, files.map, files.gain});
  if (!files.report.empty()) {
    check_not_input(files.report, {files.input, files.map, files.gain});
    check_not_input(files.report, {files.output});
    if (files.report == files.output)
      throw Error(files.report, "the report and the output are one file");
  }
  const RobotProfile robot = load_robot_profile(files.robot);
  options.robot_radius = robot.base_radius;
  const TensorField key = read_tfield(files.input);
  const FloorMap map = read_floor_map(files.map);
  const std::string image = resolve_beside(files.map, map.meta.image);
  check_not_input(files.output, {image});
  if (!files.report.empty()) check_not_input(files.report, {image});
  TopologyGraph gains;
  bool use_gains = false;
  if (!files.gain.empty()) {
    gains = read_topology_json(files.gain);
    bool any = false;
    for (const TopoEdge& e : gains.edges)
      any = any || e.mean_gain >= 0.0 || !e.sample_gain.empty();
    // A graph without edges has nothing to carry gains: the rules run
    // without gains, as explore does after such a step. Edges without
    // gains mean info-gain was not run.
    if (!any && !gains.edges.empty())
      throw Error(files.gain,
                  "the topology graph has no gains (run "
                  "info-gain on it first)");
    use_gains = any;
  }
  SimplifyResult result =
      simplify_topology(key, map, use_gains ? &gains : nullptr, options,
                        files.input, files.map);
  result.field.provenance =
      key.provenance.empty() ? provenance : provenance + " | " + key.provenance;
  SimplifyReport& report = result.report;
  report.input = files.input;
  report.map = files.map;
  report.gain = files.gain;
  report.output = files.output;
  report.provenance = provenance;
  // Both outputs are prepared before either is committed.
  AtomicFile out(files.output);
  write_tfield(out.stream(), result.field, files.output);
  std::unique_ptr<AtomicFile> rep;
  if (!files.report.empty()) {
    rep = std::make_unique<AtomicFile>(files.report);
    write_simplify_report(rep->stream(), report);
  }
  out.commit();
  if (rep) rep->commit();
  // What "after" was checked on: this key frame only. The robot follows the
  // interpolated frames m..K, which match it only softly and can bring a
  // cancelled pair back: topo-extract on the sequence counts their points.
  nlohmann::ordered_json j =
      nlohmann::ordered_json::parse(simplify_summary(report, files.report));
  j["verified_on"] =
      "the key frame only; topo-extract on the interpolated sequence reports "
      "the points of the followed frames m..K (followed_frames)";
  return j.dump(2);
}

}  // namespace ts
