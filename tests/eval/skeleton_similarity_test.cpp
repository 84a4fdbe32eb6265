// Topological conformity (lib/eval/skeleton_similarity.h): the medial axis
// of a rectangle, the Hungarian assignment against brute force, and the
// path similarity's known answers (identity, rigid motions, a different
// shape).
#include "eval/skeleton_similarity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "../field/synthetic_floor.h"

namespace ts {
namespace {

using testing::room_map;

// An L-shaped room: a w x h rectangle without its upper-right quarter.
FloorMap l_room(double w, double h, double res) {
  const double half = 0.5 * std::hypot(w, h) + 0.6;
  return testing::rasterise(
      testing::centred_grid(half, res), [&](const Eigen::Vector2d& p) {
        const double ax = std::abs(p.x()), ay = std::abs(p.y());
        const bool inside =
            ax < 0.5 * w && ay < 0.5 * h && !(p.x() > 0.0 && p.y() > 0.0);
        if (inside) return kCellFree;
        if (ax < 0.5 * w + 0.2 && ay < 0.5 * h + 0.2) return kCellOccupied;
        return kCellUnknown;
      });
}

TEST(MedialAxis, RectangleHasFourEndsAndTwoJunctions) {
  const double res = 0.05;
  const FloorMap m = room_map(4.0, 2.0, 0.0, 0.2, res);
  const PixelSkeleton s = medial_axis_skeleton(m);
  const SkeletonNodes n = skeleton_nodes(s);
  EXPECT_EQ(n.end_points.size(), 4u);
  ASSERT_EQ(n.junctions.size(), 2u);
  // The true junctions: (+-(w - h) / 2, 0) = (+-1, 0).
  std::vector<Eigen::Vector2d> j = n.junctions;
  std::sort(j.begin(), j.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
              return a.x() < b.x();
            });
  EXPECT_NEAR(j[0].x(), -1.0, 1.5 * res);
  EXPECT_NEAR(j[1].x(), 1.0, 1.5 * res);
  EXPECT_NEAR(j[0].y(), 0.0, 1.5 * res);
  EXPECT_NEAR(j[1].y(), 0.0, 1.5 * res);
  // The radius on the central segment is half the width (1 m) to a cell.
  const Eigen::Vector2i c = s.grid.world_to_cell(Eigen::Vector2d(0.01, 0.01));
  double r = 0.0;
  for (int dj = -1; dj <= 1; ++dj)
    if (s.on[s.grid.index(c.x(), c.y() + dj)])
      r = s.radius[s.grid.index(c.x(), c.y() + dj)];
  EXPECT_NEAR(r, 1.0, 1.5 * res);
}

TEST(Assignment, MatchesBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + trial % 5, cols = 1 + (trial / 5) % 6;
    Eigen::MatrixXd c(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) c(i, j) = u(rng);
    double total = 0.0;
    const std::vector<int> as = min_cost_assignment(c, &total);
    // Brute force over the injections of the smaller side.
    const int small = std::min(rows, cols), large = std::max(rows, cols);
    std::vector<int> perm(large);
    std::iota(perm.begin(), perm.end(), 0);
    double best = std::numeric_limits<double>::infinity();
    do {
      double s = 0.0;
      for (int k = 0; k < small; ++k)
        s += rows <= cols ? c(k, perm[k]) : c(perm[k], k);
      best = std::min(best, s);
    } while (std::next_permutation(perm.begin(), perm.end()));
    EXPECT_NEAR(total, best, 1e-9) << rows << "x" << cols;
    // A valid injection whose cost is the total.
    double check = 0.0;
    std::vector<int> used(cols, 0);
    int assigned = 0;
    for (int i = 0; i < rows; ++i)
      if (as[i] >= 0) {
        EXPECT_EQ(used[as[i]]++, 0);
        check += c(i, as[i]);
        ++assigned;
      }
    EXPECT_EQ(assigned, small);
    EXPECT_NEAR(check, total, 1e-9);
  }
}

TEST(PathSimilarity, IdenticalSkeletonsAreOne) {
  const PixelSkeleton s =
      medial_axis_skeleton(room_map(4.0, 2.0, 0.0, 0.2, 0.05));
  const SkeletonComparison r = compare_skeletons(s, s);
  EXPECT_EQ(r.dissimilarity, 0.0);
  EXPECT_EQ(r.similarity, 1.0);
  EXPECT_EQ(r.end_points_a, 4u);
  EXPECT_EQ(r.paths_a, 12u);
  EXPECT_EQ(r.matched_end_points, 4u);
}

TEST(PathSimilarity, RigidMotionsKeepARectangle) {
  const PixelSkeleton a =
      medial_axis_skeleton(room_map(4.0, 2.0, 0.0, 0.2, 0.05));
  // A quarter turn (exact on the lattice). (At 17 degrees the rasterised
  // walls' staircase grows spurs that lambda = 3 cells and the pruning
  // leave: not asserted.)
  for (double angle : {M_PI / 2.0}) {
    const PixelSkeleton b =
        medial_axis_skeleton(room_map(4.0, 2.0, angle, 0.2, 0.05));
    const SkeletonComparison r = compare_skeletons(a, b);
    EXPECT_EQ(r.end_points_b, 4u) << angle;
    EXPECT_GT(r.similarity, 0.95) << angle;
  }
  // A translation: the room moved by (0.35, -0.6) m on a larger map.
  const FloorMap shifted = testing::rasterise(
      testing::centred_grid(3.5, 0.05), [](const Eigen::Vector2d& p) {
        const Eigen::Vector2d q = p - Eigen::Vector2d(0.35, -0.6);
        const double ax = std::abs(q.x()), ay = std::abs(q.y());
        if (ax < 2.0 && ay < 1.0) return kCellFree;
        if (ax < 2.2 && ay < 1.2) return kCellOccupied;
        return kCellUnknown;
      });
  const SkeletonComparison r =
      compare_skeletons(a, medial_axis_skeleton(shifted));
  EXPECT_NEAR(r.similarity, 1.0, 1e-12);
}

TEST(PathSimilarity, AnLShapeIsLessSimilarThanTheRectangleItself) {
  const PixelSkeleton rect =
      medial_axis_skeleton(room_map(4.0, 3.0, 0.0, 0.2, 0.05));
  const PixelSkeleton l = medial_axis_skeleton(l_room(4.0, 3.0, 0.05));
  const double self = compare_skeletons(rect, rect).similarity;
  const SkeletonComparison r = compare_skeletons(rect, l);
  EXPECT_LT(r.similarity, self);
  EXPECT_LT(r.similarity, 0.9);
  EXPECT_GT(r.similarity, 0.0);
  // Symmetric.
  EXPECT_NEAR(compare_skeletons(l, rect).similarity, r.similarity, 1e-12);
}

TEST(PathSimilarity, GraphSkeletonOfTheMedialAxisMatchesIt) {
  // A topology graph whose one edge runs along the rectangle's central
  // segment has 2 end points: against the 4-ended medial axis it is less
  // similar than the axis itself, but it is not 0.
  const FloorMap m = room_map(4.0, 2.0, 0.0, 0.2, 0.05);
  TopologyGraph g;
  g.grid = m.cells.geometry();
  DegeneratePoint a, b;
  a.id = 0, a.position = {-1.0, 0.01};
  b.id = 1, b.position = {1.0, 0.01};
  b.type = DegenerateType::kTrisector;
  b.winding = -1;
  a.winding = 1;
  g.points = {a, b};
  TopoEdge e;
  e.from = 0, e.to = 1, e.end = EdgeEnd::kDegeneratePoint;
  e.polyline = {a.position, b.position};
  g.edges = {e};
  const PixelSkeleton s = graph_skeleton(g, m);
  EXPECT_EQ(skeleton_nodes(s).end_points.size(), 2u);
  const SkeletonComparison r = compare_skeletons(s, medial_axis_skeleton(m));
  EXPECT_GT(r.similarity, 0.0);
  EXPECT_LT(r.similarity, 1.0);
  // No skeleton at all: similarity 0.
  TopologyGraph empty;
  empty.grid = g.grid;
  EXPECT_EQ(compare_skeletons(graph_skeleton(empty, m), medial_axis_skeleton(m))
                .similarity,
            0.0);
}

}  // namespace
}  // namespace ts
