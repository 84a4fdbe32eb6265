// The simulator end to end with the real binaries: scene-gen --preset small
// -> a scripted camera circuit (a 360 degree turn at the start pose, then a
// loop through every room with a turn in each, back to the start) ->
// scan-sim (Kinect v1 with noise, --rate) -> map-build -> map-project. In
// the observed area the projected map must agree with scene-gen's
// ground-truth floor map.
//
// Agreement: the cells compared are those known (free or occupied) in both
// maps. A wall face that does not fall on a cell border marks the voxel
// (and so the cell) it lies in, whose centre can be just outside the wall
// in the ground truth: the two maps may place a boundary one cell apart.
// So occupied cells are matched within a one-cell band (Chebyshev distance
// 1): precision p = share of projected occupied cells with a ground-truth
// occupied cell within one cell, recall r = the converse, and the banded
// IoU = 1 / (1/p + 1/r - 1) (the IoU of two sets with those matched
// shares) must be >= 0.9. The strict cell-by-cell IoU is reported too.

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/parse.h"
#include "io/floor_map.h"
#include "io/robot_profile.h"
#include "sim/sim_scenes.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::kPi;
using testing::quote;
using testing::run_tool;
using testing::TempDir;

constexpr double kCameraHeight = 1.0;             // metres above the floor
constexpr double kPitch = 12.0 * kPi / 180.0;     // looking slightly down
constexpr double kClearance = 0.35;               // metres to any obstacle
constexpr double kSpeed = 0.5;                    // metres per second
constexpr double kTurnRate = 90.0 * kPi / 180.0;  // radians per second
constexpr double kRate = 2.0;  // frames per second: 0.25 m or 45 degrees
                               // apart (the Kinect sees 63 degrees across)

// The distance (metres) from every cell centre to the nearest cell that is
// not free (occupied or unknown), searched up to `limit` metres.
Grid2D<float> clearance(const FloorMap& map, double limit) {
  const Grid2D<std::int8_t>& c = map.cells;
  Grid2D<float> out(c.geometry(), static_cast<float>(limit));
  const int r = static_cast<int>(std::ceil(limit / c.resolution()));
  for (int j = 0; j < c.height(); ++j)
    for (int i = 0; i < c.width(); ++i) {
      if (c.at(i, j) != kCellFree) {
        out.at(i, j) = 0.0f;
        continue;
      }
      for (int dj = -r; dj <= r; ++dj)
        for (int di = -r; di <= r; ++di) {
          const int x = i + di, y = j + dj;
          const bool blocked = !c.inside(x, y) || c.at(x, y) != kCellFree;
          if (!blocked) continue;
          const float d =
              static_cast<float>(std::hypot(di, dj) * c.resolution());
          out.at(i, j) = std::min(out.at(i, j), d);
        }
    }
  return out;
}

// Shortest 8-connected path of cells from `from` to `to` through cells
// with enough clearance (breadth first; diagonal steps count as one).
std::vector<Eigen::Vector2i> cell_path(const Grid2D<float>& room,
                                       Eigen::Vector2i from,
                                       Eigen::Vector2i to) {
  const GridGeometry& g = room.geometry();
  std::vector<long> parent(g.size(), -2);
  std::deque<Eigen::Vector2i> queue{from};
  parent[g.index(from.x(), from.y())] = -1;
  while (!queue.empty()) {
    const Eigen::Vector2i c = queue.front();
    queue.pop_front();
    if (c == to) break;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const Eigen::Vector2i n(c.x() + di, c.y() + dj);
        if (!g.inside(n.x(), n.y()) || room.at(n.x(), n.y()) < kClearance ||
            parent[g.index(n.x(), n.y())] != -2)
          continue;
        parent[g.index(n.x(), n.y())] =
            static_cast<long>(g.index(c.x(), c.y()));
        queue.push_back(n);
      }
  }
  std::vector<Eigen::Vector2i> path;
  if (parent[g.index(to.x(), to.y())] == -2) return path;
  for (long k = static_cast<long>(g.index(to.x(), to.y())); k >= 0;
       k = parent[static_cast<std::size_t>(k)])
    path.emplace_back(static_cast<int>(k % g.width),
                      static_cast<int>(k / g.width));
  std::reverse(path.begin(), path.end());
  return path;
}

// Appends camera poses to a TUM text, keeping time and heading.
struct Script {
  std::string tum = "# timestamp tx ty tz qx qy qz qw\n";
  double time = 0.0;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  int poses = 0;

  void emit() {
    tum += testing::tum_line(
        time, optical_pose({at.x(), at.y(), kCameraHeight}, yaw, kPitch));
    ++poses;
  }
  // A full turn on the spot in 8 steps of 45 degrees.
  void turn() {
    for (int k = 0; k < 8; ++k) {
      yaw += kPi / 4;
      time += (kPi / 4) / kTurnRate;
      emit();
    }
  }
  // Along the path, a pose every 6 cells (0.3 m), facing the way ahead.
  void follow(const std::vector<Eigen::Vector2i>& cells,
              const GridGeometry& g) {
    for (std::size_t k = 6; k < cells.size() + 5; k += 6) {
      const Eigen::Vector2i& c = cells[std::min(k, cells.size() - 1)];
      const Eigen::Vector2d next = g.cell_center(c.x(), c.y());
      if ((next - at).norm() < 1e-9) continue;
      const double heading = std::atan2(next.y() - at.y(), next.x() - at.x());
      const double turn = std::abs(std::remainder(heading - yaw, 2.0 * kPi));
      time += turn / kTurnRate + (next - at).norm() / kSpeed;
      yaw = yaw + std::remainder(heading - yaw, 2.0 * kPi);
      at = next;
      emit();
    }
  }
};

TEST(ScanSimEndToEnd, ProjectedMapAgreesWithGroundTruth) {
  TempDir dir;
  const std::string scene = dir.file("scene");
  auto r =
      run_tool("scene-gen", "--preset small --seed 3 -q -o " + quote(scene));
  ASSERT_EQ(r.status, 0) << r.err;
  // scene.json: the start pose, the rooms' boxes and the map's band.
  const auto info =
      nlohmann::json::parse(testing::read_file(scene + "/scene.json"));
  const Pose2D start_pose{info["start"]["x"].get<double>(),
                          info["start"]["y"].get<double>(),
                          info["start"]["yaw"].get<double>()};
  const FloorMap truth = read_floor_map(scene + "/floor.yaml");
  const GridGeometry& g = truth.cells.geometry();
  const Grid2D<float> room = clearance(truth, 1.0);

  // The circuit: turn at the start, then visit the room cell with the most
  // clearance of every room (nearest unvisited first), turn there, return.
  Script script;
  script.at = start_pose.position();
  script.yaw = start_pose.yaw;
  script.emit();
  script.turn();
  const Eigen::Vector2i start = g.world_to_cell(start_pose.position());
  ASSERT_GE(room.at(start.x(), start.y()), kClearance);
  std::vector<Eigen::Vector2i> targets;
  for (const auto& rm : info["rooms"]) {
    Eigen::Vector2i best(-1, -1);
    float most = 0.0f;
    for (int j = 0; j < g.height; ++j)
      for (int i = 0; i < g.width; ++i) {
        const Eigen::Vector2d p = g.cell_center(i, j);
        bool inside = false;
        for (const auto& b : rm["boxes"])
          inside = inside ||
                   (p.x() > b[0].get<double>() && p.y() > b[1].get<double>() &&
                    p.x() < b[2].get<double>() && p.y() < b[3].get<double>());
        if (inside && room.at(i, j) > most) {
          most = room.at(i, j);
          best = {i, j};
        }
      }
    ASSERT_GE(most, kClearance) << rm["name"];
    targets.push_back(best);
  }
  Eigen::Vector2i here = start;
  while (!targets.empty()) {
    std::size_t pick = 0, shortest = std::numeric_limits<std::size_t>::max();
    std::vector<Eigen::Vector2i> best_path;
    for (std::size_t k = 0; k < targets.size(); ++k) {
      auto path = cell_path(room, here, targets[k]);
      if (!path.empty() && path.size() < shortest) {
        shortest = path.size();
        pick = k;
        best_path = std::move(path);
      }
    }
    ASSERT_FALSE(best_path.empty()) << "a room cannot be reached";
    script.follow(best_path, g);
    script.turn();
    here = targets[pick];
    targets.erase(targets.begin() + static_cast<long>(pick));
  }
  script.follow(cell_path(room, here, start), g);
  testing::write_file(dir.file("camera.tum"), script.tum);

  // Scans along the circuit, then the map and its projection with the
  // ground truth's own band.
  const std::string scans = dir.file("scans");
  r = run_tool("scan-sim", "--scene " + quote(scene) + " --trajectory " +
                               quote(dir.file("camera.tum")) + " --rate " +
                               format_double(kRate) + " --seed 11 -q -o " +
                               quote(scans));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto sim = nlohmann::json::parse(r.out);
  EXPECT_NEAR(sim["frames"].get<double>(), kRate * script.time, 1.5);
  r = run_tool("map-build",
               quote(scans) + " --stride 4 -q -o " + quote(dir.file("map.ot")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["frames_used"], sim["frames"]);
  char band[128];
  std::snprintf(band, sizeof(band), " --robot-height %.17g --epsilon %.17g",
                info["robot_height"].get<double>(),
                info["epsilon"].get<double>());
  r = run_tool("map-project", quote(dir.file("map.ot")) + band + " -q -o " +
                                  quote(dir.file("floor.yaml")));
  ASSERT_EQ(r.status, 0) << r.err;
  const FloorMap seen = read_floor_map(dir.file("floor.yaml"));
  ASSERT_EQ(seen.cells.resolution(), g.resolution);

  // Compare on the cells known in both maps.
  auto truth_at = [&](const Eigen::Vector2d& p) -> int {
    const Eigen::Vector2i c = g.world_to_cell(p);
    return g.inside(c.x(), c.y()) ? truth.cells.at(c.x(), c.y()) : kCellUnknown;
  };
  auto seen_at = [&](const Eigen::Vector2d& p) -> int {
    const Eigen::Vector2i c = seen.cells.world_to_cell(p);
    return seen.cells.inside(c.x(), c.y()) ? seen.cells.at(c.x(), c.y())
                                           : kCellUnknown;
  };
  auto near = [&](const Eigen::Vector2d& p, auto&& at) {
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (at(p + Eigen::Vector2d(di, dj) * g.resolution) == kCellOccupied)
          return true;
    return false;
  };
  std::size_t compared = 0, both = 0, seen_occ = 0, truth_occ = 0;
  std::size_t seen_matched = 0, truth_matched = 0, truth_free = 0;
  for (int j = 0; j < seen.cells.height(); ++j)
    for (int i = 0; i < seen.cells.width(); ++i) {
      const Eigen::Vector2d p = seen.cells.cell_center(i, j);
      const int s = seen.cells.at(i, j), t = truth_at(p);
      if (s == kCellUnknown || t == kCellUnknown) continue;
      ++compared;
      truth_free += t == kCellFree;
      const bool so = s == kCellOccupied, to = t == kCellOccupied;
      seen_occ += so;
      truth_occ += to;
      both += so && to;
      if (so && near(p, truth_at)) ++seen_matched;
      if (to && near(p, seen_at)) ++truth_matched;
    }
  // The circuit observes most of the floor.
  std::size_t free_total = 0;
  for (std::int8_t v : truth.cells.data()) free_total += v == kCellFree;
  EXPECT_GT(truth_free, free_total * 3 / 4) << "too little of the floor seen";
  ASSERT_GT(seen_occ, 100u);
  ASSERT_GT(truth_occ, 100u);
  const double strict =
      static_cast<double>(both) / (seen_occ + truth_occ - both);
  const double p = static_cast<double>(seen_matched) / seen_occ;
  const double rc = static_cast<double>(truth_matched) / truth_occ;
  const double banded = 1.0 / (1.0 / p + 1.0 / rc - 1.0);
  RecordProperty("strict_iou", std::to_string(strict));
  RecordProperty("banded_iou", std::to_string(banded));
  std::printf(
      "%d poses, %d frames; %zu cells compared; occupied: %zu projected, %zu "
      "true; strict IoU %.3f; one-cell band: precision %.3f recall %.3f "
      "IoU %.3f\n",
      script.poses, sim["frames"].get<int>(), compared, seen_occ, truth_occ,
      strict, p, rc, banded);
  EXPECT_GE(banded, 0.9);
  EXPECT_GE(p, 0.9);
  EXPECT_GE(rc, 0.9);
}

}  // namespace
}  // namespace ts
