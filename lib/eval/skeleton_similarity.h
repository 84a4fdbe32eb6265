#pragma once
// Topological conformity (design.md §6, the paper's §7 Fig. 13 bottom row):
// how well the skeleton of a guiding field (a topology graph of
// topo-extract: tensor, potential or gradient field) matches the medial
// axis of the ground-truth free floor, by the skeleton path similarity of
// Bai & Latecki ("Path similarity skeleton graph matching", IEEE TPAMI
// 30(7), 2008). Our own implementation; what is ours is stated.
//
// Skeletons are pixel skeletons on the ground-truth map's grid: one-cell
// wide sets of cells (8-connected), each cell with the radius of the
// largest free disc there (distance to the nearest occupied cell centre of
// the ground truth, metres).
//  - Medial axis (medial_axis_skeleton): the lambda-medial axis (Chazal &
//    Lieutier 2005) of the truth's free cells: a free cell is on it when
//    the nearest occupied cells (exact feature transform) of it and of a
//    4-neighbour lie more than lambda_cells apart (two walls touch its
//    maximal disc), on the neighbour pair's side of larger distance;
//    thinned to one cell (Zhang-Suen, topo/free_space.h medial_axis); a
//    convex corner's branch so ends about lambda / sqrt 2 cells short of
//    it. (Thinning the free cells themselves would not do: Zhang-Suen
//    erodes a rectangle to its central segment, without the corner
//    branches.) Then PRUNED: a branch
//    (the chain of cells from an end point up to, not including, its
//    junction) whose length is below prune_factor times the radius at its
//    junction is removed, repeatedly until none is (the spurs that the
//    staircase of rasterised walls grows; a rectangle's corner branches are
//    sqrt 2 times that radius long and stay at the default 1.0).
//  - A field's skeleton (graph_skeleton): its nodes and edge polylines
//    drawn into the truth's grid (cells the segments pass through, sampled
//    at a quarter cell; only the truth's free cells), thinned the same way,
//    with the truth's radii. Not pruned: its branches are the field's.
//  End points: cells whose cyclic 8-neighbourhood has exactly one run of
//  skeleton cells (crossing number 1); junctions: 8-connected clusters of
//  cells with three or more runs.
//
// Similarity (Bai & Latecki's path similarity, with the assignment the
// brief of issue 16 names in place of their order-preserving matching):
//  1. Paths: for every end point, the shortest skeleton paths (8-connected,
//     steps of 1 and sqrt 2 cells) to every other end point of its
//     component; each sampled at M points equally spaced along it (ends
//     included), the radii linearly interpolated: (r_1 .. r_M) and its
//     length l. Radii and lengths are divided by common scales of the two
//     skeletons (R: the mean radius over all cells of both; L: the mean
//     path length over all paths of both), so the measure does not depend
//     on the unit and is invariant under rotations and translations.
//  2. Path distance pd(p, q) = (1/M) sum_m (r_m - s_m)^2 / (r_m + s_m)
//     + alpha (l_p - l_q)^2 / (l_p + l_q)  (a term 0 / 0 counts 0);
//     against no path (an unmatched one): pd(p, 0) = mean r_m + alpha l_p.
//  3. End-point dissimilarity c(u, v): the minimum-cost assignment
//     (Hungarian) between u's paths and v's paths, unmatched paths at
//     pd(p, 0), divided by the larger of the two path counts.
//  4. Skeleton dissimilarity D: the minimum-cost assignment between the end
//     points of the two skeletons on c, an unmatched end point at c(u, 0)
//     (the mean of its paths' pd(p, 0)), divided by the larger end-point
//     count.
//  5. Similarity S = 1 / (1 + D), in (0, 1]: 1 exactly when D = 0 (e.g.
//     identical skeletons). A skeleton with fewer than two end points has
//     no path: two such skeletons have S = 1, one against a skeleton with
//     paths S = 0.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/grid2d.h"
#include "core/topology.h"
#include "io/floor_map.h"

namespace ts {

struct PixelSkeleton {
  GridGeometry grid;
  std::vector<std::uint8_t> on;  // grid.size(): 1 on the skeleton
  std::vector<double> radius;    // grid.size(): metres (where on)
  std::size_t cells() const;
};

struct SkeletonNodes {
  std::vector<int> end_points;             // cell indices, ascending
  std::vector<Eigen::Vector2d> junctions;  // cluster centroids, metres
};
SkeletonNodes skeleton_nodes(const PixelSkeleton& s);

struct MedialAxisOptions {
  // The lambda of the lambda-medial axis: two nearest wall cells closer
  // than this (cells) do not make a ridge.
  double lambda_cells = 3.0;
  double prune_factor = 1.0;  // branch length / junction radius
};
// The pruned medial axis of the free cells of `truth` (classify_occupancy).
// Throws ts::Error("--prune", ...) for a negative factor.
PixelSkeleton medial_axis_skeleton(const FloorMap& truth,
                                   const MedialAxisOptions& options = {});

// The skeleton of `graph` on the grid of `truth` (nodes and edges).
PixelSkeleton graph_skeleton(const TopologyGraph& graph, const FloorMap& truth);

// Minimum-cost assignment of the rows of `cost` to distinct columns (all
// rows when rows <= cols, else all columns): returns, per row, its column
// or -1, and the total cost in `total`. Kuhn-Munkres with potentials,
// O(n^2 m). Costs must be finite.
std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost,
                                     double* total = nullptr);

struct PathSimilarityOptions {
  int samples = 50;    // M
  double alpha = 1.0;  // weight of the length term
};

struct SkeletonComparison {
  double dissimilarity = 0.0;  // D
  double similarity = 1.0;     // S = 1 / (1 + D)
  std::size_t end_points_a = 0, end_points_b = 0;
  std::size_t paths_a = 0, paths_b = 0;
  std::size_t matched_end_points = 0;
};
// Steps 1-5. Both skeletons must be on grids of the same resolution
// (positions do not enter). Throws ts::Error("--samples", ...) for M < 2.
SkeletonComparison compare_skeletons(const PixelSkeleton& a,
                                     const PixelSkeleton& b,
                                     const PathSimilarityOptions& options = {});

// The topo-conformity tool in one call: the similarity of the skeleton of
// `topology_path` (topo.json) to the medial axis of the floor map
// `truth_path`, as a JSON summary {"topology", "map", "field_kind"
// ("tensor" or "vector"), "similarity", "dissimilarity", "samples",
// "alpha", "prune_factor", "medial_axis": {"cells", "end_points",
// "junctions", "paths"}, "skeleton": {...the same}, "matched_end_points"}.
// Written atomically to `output` when not empty (.json).
std::string topo_conformity_file(const std::string& topology_path,
                                 const std::string& truth_path,
                                 const std::string& output,
                                 const MedialAxisOptions& axis,
                                 const PathSimilarityOptions& options,
                                 const std::string& provenance);

}  // namespace ts
