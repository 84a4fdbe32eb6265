// Load test of path advection (issue 15, item 6): seeded random start poses
// over generated small, medium and office scenes (scene-gen's presets, the
// ground-truth floor maps), through the library (PathAdvector) and, for a
// sample, through the path-advect binary. Asserts that no path crashes or
// throws from a valid start, and that the robot DISC (radius 0.28 m, the
// fetch base) never comes nearer than its radius to an occupied
// ground-truth cell anywhere along the path: exact distances from every
// straight path segment to every occupied cell square, computed here
// independently of lib/plan. Prints the event counts.
//
// The field: two key frames of the ground-truth map (field-build defaults
// at d_s = 0.2 m and at d_s = 0.35 m), blended linearly over K = 10
// sub-steps, so that the field also varies in time. Each path starts at a
// random sub-step m and runs K sub-steps (the last frame held after t_K).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry2d.h"
#include "core/plan_types.h"
#include "field/key_frame.h"
#include "io/floor_map.h"
#include "io/tfield.h"
#include "io/tum_trajectory.h"
#include "plan/path_advect.h"
#include "sim/scene_gen.h"
#include "support/test_support.h"

namespace ts {
namespace {

constexpr double kRadius = 0.28;  // m, fetch's base radius
constexpr int kSubSteps = 10;     // K
constexpr double kDt = 0.4;       // s per sub-step
constexpr double kStartMargin = 0.002;  // m, beyond the radius

// The exact distance between the segment [a, b] and the closed box
// [lo, hi]: 0 when the segment meets the box (it crosses the box, or an
// end lies inside), else the smallest of the end points' distances to the
// box and the box corners' distances to the segment (two disjoint convex
// polygons are nearest at a vertex of one of them).
double segment_square_distance(const Eigen::Vector2d& a,
                               const Eigen::Vector2d& b,
                               const Eigen::Vector2d& lo,
                               const Eigen::Vector2d& hi) {
  auto inside = [&](const Eigen::Vector2d& p) {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  };
  auto box_dist = [&](const Eigen::Vector2d& p) {
    return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
  };
  if (inside(a) || inside(b)) return 0.0;
  const Eigen::Vector2d c[4] = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  // Crossing: the segment meets one of the four edges.
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    return u.x() * v.y() - u.y() * v.x();
  };
  for (int e = 0; e < 4; ++e) {
    const Eigen::Vector2d& p = c[e];
    const Eigen::Vector2d& q = c[(e + 1) % 4];
    const double d1 = cross(b - a, p - a), d2 = cross(b - a, q - a);
    const double d3 = cross(q - p, a - p), d4 = cross(q - p, b - p);
    if (((d1 <= 0 && d2 >= 0) || (d1 >= 0 && d2 <= 0)) &&
        ((d3 <= 0 && d4 >= 0) || (d3 >= 0 && d4 <= 0)))
      return 0.0;
  }
  double d = std::min(box_dist(a), box_dist(b));
  for (const Eigen::Vector2d& corner : c)
    d = std::min(d, point_segment_distance(corner, a, b));
  return d;
}

// The occupied cells of a map as squares, for the checks.
struct Occupied {
  std::vector<Eigen::Vector2d> lo;
  double res = 0.05;
};
Occupied occupied_cells(const FloorMap& map) {
  const GridGeometry& g = map.cells.geometry();
  Occupied o;
  o.res = g.resolution;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i)
      if (map.cells.at(i, j) == kCellOccupied)
        o.lo.push_back(g.origin + Eigen::Vector2d(i, j) * g.resolution);
  return o;
}

// The smallest distance of the path's polyline to an occupied cell square
// (+infinity without cells near it), and the pose index where it occurs.
double path_clearance(const std::vector<StampedPose>& poses,
                      const Occupied& occ, std::size_t* where = nullptr) {
  double best = std::numeric_limits<double>::infinity();
  if (poses.empty()) return best;
  Eigen::Vector2d lo = poses.front().pose.translation.head<2>(), hi = lo;
  for (const StampedPose& p : poses) {
    lo = lo.cwiseMin(p.pose.translation.head<2>());
    hi = hi.cwiseMax(p.pose.translation.head<2>());
  }
  const Eigen::Vector2d grow = Eigen::Vector2d::Constant(kRadius + 0.1);
  for (const Eigen::Vector2d& c : occ.lo) {
    const Eigen::Vector2d ch = c + Eigen::Vector2d::Constant(occ.res);
    if ((c.array() > (hi + grow).array()).any() ||
        (ch.array() < (lo - grow).array()).any())
      continue;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const Eigen::Vector2d a = poses[k].pose.translation.head<2>();
      const Eigen::Vector2d b =
          poses[std::min(k + 1, poses.size() - 1)].pose.translation.head<2>();
      const double d = segment_square_distance(a, b, c, ch);
      if (d < best) {
        best = d;
        if (where) *where = k;
      }
    }
  }
  return best;
}

// A valid start: a free cell whose centre keeps more than the radius (plus
// kStartMargin) from every occupied cell square (advect refuses a start
// nearer than the radius). Starts near walls are the hard ones.
std::vector<Eigen::Vector2d> start_candidates(const FloorMap& map) {
  const GridGeometry& g = map.cells.geometry();
  const int reach = static_cast<int>(std::ceil((kRadius + kStartMargin) / g.resolution)) + 1;
  std::vector<Eigen::Vector2d> out;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      if (map.cells.at(i, j) != kCellFree) continue;
      const Eigen::Vector2d p =
          g.origin + (Eigen::Vector2d(i, j).array() + 0.5).matrix() * g.resolution;
      bool ok = true;
      for (int dj = -reach; dj <= reach && ok; ++dj)
        for (int di = -reach; di <= reach && ok; ++di) {
          const int ii = i + di, jj = j + dj;
          if (ii < 0 || jj < 0 || ii >= g.width || jj >= g.height) {
            ok = false;  // too near the map's border
            continue;
          }
          if (map.cells.at(ii, jj) != kCellOccupied) continue;
          const Eigen::Vector2d lo =
              g.origin + Eigen::Vector2d(ii, jj) * g.resolution;
          const Eigen::Vector2d c =
              p.cwiseMax(lo).cwiseMin(lo + Eigen::Vector2d::Constant(g.resolution));
          if ((p - c).norm() <= kRadius + kStartMargin) ok = false;
        }
      if (ok) out.push_back(p);
    }
  return out;
}

// K + 1 frames blending key frame a (time 0) into b (time K dt) linearly.
TensorField blended_sequence(const TensorField& a, const TensorField& b) {
  TensorField s;
  s.grid = a.grid;
  for (int k = 0; k <= kSubSteps; ++k) {
    const float w = static_cast<float>(k) / kSubSteps;
    TensorFrame f = a.frames.front();
    const TensorFrame& g = b.frames.front();
    for (std::size_t n = 0; n < f.t11.size(); ++n) {
      f.t11[n] = (1 - w) * f.t11[n] + w * g.t11[n];
      f.t12[n] = (1 - w) * f.t12[n] + w * g.t12[n];
    }
    s.times.push_back(k * kDt);
    s.frames.push_back(std::move(f));
  }
  return s;
}

struct SceneCase {
  const char* preset;
  std::uint64_t seed;
};

struct Tally {
  int paths = 0;
  int errors = 0;      // ts::Error or other exceptions from a valid start
  int collisions = 0;  // disc nearer than the radius to an occupied cell
  double min_clearance = std::numeric_limits<double>::infinity();
  double length = 0.0;
  std::map<std::string, int> events;
  std::vector<std::string> reproducers;  // the first few failures
};

// Runs `n` random starts over one scene; returns what happened.
void run_scene(const SceneCase& sc, int n, int binary_sample, Tally& t,
               testing::TempDir* tmp) {
  SceneOptions so;
  so.seed = sc.seed;
  const Scene scene = generate_scene(parse_preset(sc.preset), so);
  const FloorMap& map = scene.floor_map;
  KeyFrameOptions ka, kb;
  kb.ds = 0.35;
  const TensorField seq = blended_sequence(build_key_frame(map, ka).field,
                                           build_key_frame(map, kb).field);
  PathAdvectOptions po;
  po.robot_radius = kRadius;
  // Pathlines over the whole sequence (K sub-steps, up to 1.2 m; explore
  // advects 3): longer paths meet more walls.
  po.sub_steps = kSubSteps;
  const PathAdvector advector(seq, map, po);
  const Occupied occ = occupied_cells(map);
  const std::vector<Eigen::Vector2d> starts = start_candidates(map);
  ASSERT_GT(starts.size(), 100u) << sc.preset << " seed " << sc.seed;
  std::mt19937_64 rng(1000003 * sc.seed + std::hash<std::string>{}(sc.preset));
  std::uniform_int_distribution<std::size_t> pick(0, starts.size() - 1);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  std::uniform_int_distribution<int> frame(0, kSubSteps - 1);
  std::string seq_path, map_path;
  if (binary_sample > 0) {
    seq_path = tmp->file(std::string(sc.preset) + "_seq.tfield");
    map_path = tmp->file(std::string(sc.preset) + "_floor.yaml");
    write_tfield(seq_path, seq);
    write_floor_map(map_path, map);
  }
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d p = starts[pick(rng)];
    const Pose2D start{p.x(), p.y(), yaw(rng)};
    const int m = frame(rng);
    std::ostringstream repro;
    repro.precision(17);
    repro << sc.preset << " seed " << sc.seed << " start " << start.x << ","
          << start.y << "," << start.yaw << " start_frame " << m;
    ++t.paths;
    AdvectedPath path;
    try {
      path = advector.advect(start, nullptr, m);
    } catch (const std::exception& e) {
      ++t.errors;
      if (t.reproducers.size() < 10)
        t.reproducers.push_back(repro.str() + ": threw " + e.what());
      continue;
    }
    t.length += path.length;
    for (const PathEvent& e : path.events.events) ++t.events[to_string(e.type)];
    std::size_t where = 0;
    const double c = path_clearance(path.poses, occ, &where);
    t.min_clearance = std::min(t.min_clearance, c);
    // 1e-9 m: rounding of the segment arithmetic only.
    if (c < kRadius - 1e-9) {
      ++t.collisions;
      if (t.reproducers.size() < 10) {
        std::ostringstream s;
        s.precision(6);
        s << ": clearance " << c << " m at pose " << where << " of "
          << path.poses.size();
        t.reproducers.push_back(repro.str() + s.str());
      }
    }
    // A sample through the binary: the same check on what it wrote.
    if (k < binary_sample) {
      const std::string out = tmp->file("path.tum");
      std::ostringstream args;
      args.precision(17);
      args << testing::quote(seq_path) << " --map " << testing::quote(map_path)
           << " --robot-radius " << kRadius << " --pose " << start.x << ","
           << start.y << "," << start.yaw << " --start-frame " << m
           << " --sub-steps " << po.sub_steps << " -o " << testing::quote(out)
           << " -q";
      const testing::CommandResult r = testing::run_tool("path-advect", args.str());
      EXPECT_EQ(r.status, 0) << repro.str() << ": " << r.err;
      if (r.status != 0) continue;
      const std::vector<StampedPose> written = read_tum(out);
      ASSERT_FALSE(written.empty());
      // TUM keeps positions to about 1e-9 m (the check's tolerance).
      const double cb = path_clearance(written, occ);
      EXPECT_GE(cb, kRadius - 1e-6) << repro.str() << " (binary)";
      EXPECT_EQ(written.size(), path.poses.size()) << repro.str() << " (binary)";
    }
  }
}

void print(const char* name, const Tally& t) {
  std::printf("%-8s paths %d, errors %d, collisions %d, min clearance %.6f m, "
              "mean length %.2f m, events:",
              name, t.paths, t.errors, t.collisions, t.min_clearance,
              t.paths ? t.length / t.paths : 0.0);
  for (const auto& [k, v] : t.events) std::printf(" %s %d", k.c_str(), v);
  std::printf("\n");
  for (const std::string& r : t.reproducers)
    std::printf("  reproducer: %s\n", r.c_str());
}

// 1000 starts per preset (4 scenes of 250), 10 of each scene through the
// binary too.
void load(const char* preset) {
  testing::TempDir tmp;
  Tally total;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    Tally t;
    run_scene({preset, seed}, 250, 10, t, &tmp);
    total.paths += t.paths;
    total.errors += t.errors;
    total.collisions += t.collisions;
    total.min_clearance = std::min(total.min_clearance, t.min_clearance);
    total.length += t.length;
    for (const auto& [k, v] : t.events) total.events[k] += v;
    for (const std::string& r : t.reproducers)
      if (total.reproducers.size() < 10) total.reproducers.push_back(r);
  }
  print(preset, total);
  EXPECT_EQ(total.paths, 1000);
  EXPECT_EQ(total.errors, 0);
  EXPECT_EQ(total.collisions, 0);
  EXPECT_GE(total.min_clearance, kRadius - 1e-9);
  // Every path ends with exactly one of the ending events.
  const int ends = total.events["end"] + total.events["wedge_stop"] +
                   total.events["trisector_dock"] + total.events["blocked"];
  EXPECT_EQ(ends, total.paths - total.errors);
}

TEST(PathAdvectLoad, Small) { load("small"); }
TEST(PathAdvectLoad, Medium) { load("medium"); }
TEST(PathAdvectLoad, Office) { load("office"); }

// The check itself: a segment through, beside and away from a square.
TEST(PathAdvectLoad, SegmentSquareDistance) {
  const Eigen::Vector2d lo(0, 0), hi(1, 1);
  EXPECT_DOUBLE_EQ(segment_square_distance({-1, 0.5}, {2, 0.5}, lo, hi), 0.0);
  EXPECT_DOUBLE_EQ(segment_square_distance({0.5, 0.5}, {3, 3}, lo, hi), 0.0);
  EXPECT_DOUBLE_EQ(segment_square_distance({-1, 1.5}, {2, 1.5}, lo, hi), 0.5);
  EXPECT_NEAR(segment_square_distance({2, 2}, {3, 3}, lo, hi), std::sqrt(2.0),
              1e-12);
  EXPECT_NEAR(segment_square_distance({1.5, -1}, {1.5, 0.5}, lo, hi), 0.5,
              1e-12);
  // Nearest at the box corner (1, 0): |(1, 1.5) x (-0.5, 1)| / |(1, 1.5)|.
  EXPECT_NEAR(segment_square_distance({1.5, -1}, {2.5, 0.5}, lo, hi),
              1.75 / std::sqrt(3.25), 1e-12);
  // Diagonal past a corner: the corner's distance to the segment.
  EXPECT_NEAR(segment_square_distance({1.5, 0.5}, {0.5, 1.5}, lo, hi),
              0.0, 1e-12);
  EXPECT_NEAR(segment_square_distance({2, 1}, {1, 2}, lo, hi),
              std::sqrt(0.5), 1e-12);
}

}  // namespace
}  // namespace ts
