#pragma once
// Key-frame tensor fields (the field-build tool, §4.1 of the paper, design.md
// §5): boundary constraints sampled from a floor map, blended by Gaussian
// radial basis functions (eq. 3).
//
// The steps, all in the floor frame (metres):
//  1. Boundary cells: occupied cells that share an EDGE with a known free
//     cell, both classed with the map's own thresholds by
//     classify_occupancy (core/cell_class.h), as the topology stages class
//     them (exactly 100 and 0 in a trinary map); cells outside the map
//     count as unknown.
//     Edge (4-) adjacency is used because the cell faces between a free and
//     an occupied cell are the rasterised surface itself: an occupied cell
//     that touches free space only at a corner lies behind two surface cells
//     (the inside of a concave staircase step) and would thicken the
//     boundary without adding surface.
//  2. Farthest-point sampling of the boundary cell centres at d_s (2D
//     Euclidean): the first sample is the boundary cell of lowest index
//     (row-major, lowest row first); each next sample is the cell farthest
//     from all samples so far, ties going to the lowest index; sampling stops
//     when that distance is below d_s. So the samples are pairwise >= d_s
//     apart and every boundary cell is within d_s of one. Distances are
//     computed exactly in whole cells.
//  3. Tangent at each sample, from the boundary cells within the tangent
//     radius r (a disc; default 2 d_s), as a principal axis θ = 1/2
//     atan2(2 C_xy, C_xx - C_yy) of cell centres with covariance C (exact
//     integer moments of the cell offsets):
//      - if every cell of the disc lies within 1.5 cells of the disc's own
//        principal axis, the disc holds one line (a wall, both faces of a
//        thin wall, an arc, a wall cut short by the map's edge): that axis;
//      - otherwise (a corner or junction): by default still the disc's
//        principal axis, so the tangents turn through the corner; with
//        corner_own_wall the sample's own wall: the line
//        through the sample that holds the most cells within 0.75 cell
//        (candidate directions towards the farther half of the disc's
//        cells, exact integer tests, the first found winning a tie), then
//        the principal axis of those cells, then of the cells within 0.6
//        cell of that axis, until that set stays the same.
//     So the tangent follows the boundary geometry, not the grid axes (a
//     wall at 17 degrees gets 17 degrees to the accuracy of its staircase,
//     within about 1 degree at the default radius and 0.05 m cells); with
//     corner_own_wall a sample near a corner follows the wall that holds
//     more of its disc rather than turning diagonal. It is a line direction
//     (orientation-free).
//     The basis tensor T_i = [cos2θ sin2θ; sin2θ −cos2θ] is formed from the
//     normalised vector (C_xx − C_yy, 2 C_xy) directly, so a wall along a
//     grid axis gets t12 = 0 exactly (no rounding noise). The coherence
//     (λ1 − λ2) / (λ1 + λ2) of the covariance of ALL the disc's cells (1: a
//     straight line of cells, 0: no dominant direction, e.g. an isolated
//     occupied cell or a small blob) must reach min_coherence for the
//     sample to become a constraint: a sample without a tangent has no
//     basis tensor (it still counts for the sampling distance of step 2).
//  3b. Dominant wall orientations and the snap (snap_tolerance_deg > 0,
//     the default). Why: in a rectangular room the tangents of two
//     perpendicular walls cancel along the corner bisectors, so the
//     room's wedges sit where a component of T that only the corner
//     samples feed (e^-16 of the walls' weight at a 6 x 4 m room's
//     junctions) changes sign; an error of 0.01 degree between the two
//     walls' tangents already moves them along the bisector or adds a
//     wedge-trisector pair. The disc fit of step 3 errs by up to 5
//     degrees on a staircase (one stair step in a short window at small
//     angles). So the tangents must be consistent, not just accurate:
//      - the tangent angles of the "one line" samples, taken modulo 90
//        degrees, are grouped: the window of 2 x tolerance holding the
//        most of them (ties: the lowest angle) gives an orientation, the
//        circular mean (in 4 theta) of those within the tolerance of it,
//        iterated three times; its members are removed and the next
//        orientation sought, while a window holds at least snap_min_length
//        / d_s samples and at least 3 times as many as it would if the
//        remaining angles were spread evenly (a peak, not the scatter of a
//        noisy scan or of curved walls; 8 orientations at most);
//      - every line sample whose tangent lies within the tolerance of an
//        orientation m (modulo 90 degrees) gets m + q 90 degrees exactly,
//        with the basis tensor (-1)^q T(m), so perpendicular walls get
//        exactly opposite tensors and the field of a turned rectangle is
//        the turned field of the unturned one (up to sample positions).
//     The orientation itself is within 0.5 degree of the true wall angle
//     (measured on a 10 x 2 m corridor at every degree and two lattice
//     offsets, tests/topo/rotation_test.cpp). Corner samples (discs that
//     are not one line) keep their fit (they turn through the corner by
//     design). Walls within the tolerance of a dominant orientation but
//     not on it (a wall at 3 degrees to the others) are straightened to
//     it: the price of the consistency, 0 turns it off.
//     Position: a line sample is moved onto its fitted line (the
//     projection of its cell centre onto the line through the centroid of
//     the disc's cells along the tangent), not left on a stair step; corner
//     samples stay at their cell centre.
//  3c. Wall runs and corners (whenever step 3b found an orientation). Why:
//     the samples of 2-3b sit where the farthest-point sampling happens to
//     put them, so the comb of samples along a wall, and the corner samples
//     whose disc fits turn through the corner, shift with the lattice and
//     the room's angle; next to a corner the field's direction is set by the
//     balance of the two walls' weights and of the corner samples, and it
//     turned by more than 2 degrees in up to 30 % of the free cells
//     (tests/topo/rotation_test.cpp). So, in the wall's own geometry:
//      - runs: snapped samples of one orientation and quarter turn whose
//        line offsets (n . p) chain within one cell, split along the wall
//        where neighbours lie more than 2 d_s + 2 cells apart; a run needs
//        two samples. Its line: the mean offset of its samples (each on its
//        disc's fitted line, step 3b); its ends: the farthest boundary cells
//        within a cell of the line near its end samples. The line's offset
//        is that of the boundary cells' centres: on a grid axis it is known
//        to +-half a cell only (a rasterised wall covers the same cells
//        wherever it lies in a cell), turned it averages over the staircase
//        (a bias of 0.35-0.5 cell towards the occupied side);
//      - junctions: two run ends of walls at least 30 degrees apart whose
//        lines cross within tangent radius + d_s of both ends; candidates
//        crossing within 2 cells of each other form one junction (an end
//        keeps only the candidates within 2 cells of its nearest). A
//        junction of exactly two walls becomes a corner: both runs end at
//        the crossing X (its foot on each line), the corner samples (not
//        "one line") within tangent radius + 2 cells of X are dropped, and
//        X gets one sample whose tangent is the principal axis of the two
//        walls' arms from X (equal arms, continuous moments): the chamfer,
//        perpendicular to the corner's bisector, as the disc fit gives it at
//        the apex of an ideal corner, but from the fitted lines (exact to
//        the orientation's 0.5 degree) instead of the staircase. With
//        corner_own_wall no chamfer: both walls are sampled up to X. A T or
//        a cross (the faces of a thin wall meeting another wall, which the
//        disc fit merges into one line) is left to its corner samples: its
//        rooms' corners would get opposite chamfers at one point;
//      - each run is resampled evenly between its ends at the spacing
//        L / ceil(L / d_s) <= d_s (its end samples dropped where it ends at
//        a corner), with the run's snapped tangent, on its line.
//     So a turned room gets the turned samples to the accuracy of its
//     fitted lines and their crossings (the offsets above), independently
//     of the sampling phase. Other samples (unsnapped, single, corner
//     samples away from corners) are kept as they are, after the runs and
//     the corners.
//  4. Blend (eq. 3) at every cell centre p of the field grid, stored
//     NORMALISED by the total weight (a normalised convolution):
//
//       T^(p) = sum_i w_i(p) T_i / sum_i w_i(p),
//       w_i(p) = exp(-(|p - p_i|^2 - d_min(p)^2) / sigma^2),
//       d_min(p) = min_i |p - p_i|,
//
//     i.e. T^(p) = T(p) / W(p) with T(p) the raw sum of eq. 3 and W(p) =
//     sum_i exp(-|p - p_i|^2 / sigma^2) > 0; the weights are computed
//     relative to the nearest constraint's (which gets w = 1) so that
//     nothing underflows. The factor 1/W is positive and smooth, so T^ has
//     exactly the direction and the degenerate points (zeros) of the raw
//     blend, is as smooth as it, and stays representable everywhere: the raw
//     sum underflows (to zero in float32 beyond about 10 sigma = 5 m from
//     every constraint, in double beyond about 27 sigma = 13.6 m, with the
//     default sigma = 0.5 m) but T^ does not. |T^| lies in [0, 1]: it is
//     the anisotropy mu of eq. 2 normalised, 1 where all nearby constraints
//     agree (along a straight wall), 0 at a degenerate point; far from every
//     constraint T^ tends to the basis tensor of the nearest one. The raw
//     value is T(p) = W(p) T^(p), with W from the constraints CSV.
//  5. Cut-off: terms whose relative weight w_i is below e^-C (i.e.
//     |p - p_i|^2 - d_min^2 > C sigma^2; C = cutoff, default 30) are
//     skipped. Each skipped weight is below e^-30 = 9.4e-14 of the nearest
//     constraint's weight 1 <= sum w, so even 10^5 skipped constraints
//     change T^ by less than 1e-8, below the float32 resolution (6e-8) of
//     its O(1) values. Each cell thus visits only the constraints within
//     sqrt(d_min^2 + C sigma^2) of it, found with a k-d tree (nanoflann)
//     once per tile of about sigma x sigma cells, so the cost is linear in
//     the number of cells. Within a tile whose nearest constraint is closer
//     than about 24 sigma, exp(-|p - p_i|^2 / sigma^2) is representable and
//     separable, w = gx(i) gy(j) with per-tile tables along x and y (the
//     common factor exp(d_min^2/sigma^2) cancels in the quotient); farther
//     out every term is exp(-(|p - p_i|^2 - d_min^2) / sigma^2) directly.
//     Either way each cell sums its terms in constraint order (split into
//     fixed SIMD lanes), independently of the other cells, the tiling's
//     threads and the thread count: the same bytes on every run.
//
// The field grid (key_frame_grid) covers the map's extent plus the margin on
// every side, at the map's resolution unless another is asked for.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/grid2d.h"
#include "core/tensor_field.h"
#include "io/constraints_csv.h"
#include "io/floor_map.h"

namespace ts {

struct KeyFrameOptions {
  // Field cell size, metres; 0: the floor map's resolution.
  double resolution = 0.0;
  // d_s, the farthest-point sampling distance of the constraints (metres).
  double ds = 0.2;
  // sigma, the Gaussian band width of eq. 3 (metres); 0: 2.5 d_s.
  double sigma = 0.0;
  // Added around the map's extent on every side (metres; rounded up to
  // whole field cells).
  double margin = 0.5;
  // Radius of the boundary neighbourhood of the tangent fit (metres);
  // 0: 2 d_s (the staircase of a rasterised wall at 0.05 m needs about 8
  // cells either way to average out). At least one map cell is used.
  double tangent_radius = 0.0;
  // Terms with |p - p_i|^2 - d_min^2 > cutoff * sigma^2 are skipped.
  double cutoff = 30.0;
  // Samples whose tangent fit has a lower coherence carry no constraint.
  double min_coherence = 0.25;
  // Tangent of a sample whose disc holds a corner (step 3): false (default)
  // the disc's principal axis, so the tangents turn through the corner
  // (diagonal at its apex), which keeps the field generic there and gives a
  // rectangular room its two wedges, also when rotated (the topology of
  // issue 5 relies on it); true: the sample's own wall, so the directions
  // follow each wall right up to the corner (--corner-own-wall).
  bool corner_own_wall = false;
  // Step 3b: line tangents within this many degrees (modulo 90) of a
  // dominant wall orientation of the map are replaced by it; 0: no snap.
  // For tangent discs of fewer than 8 cells radius (coarser maps: 4 cells
  // at 0.1 m) the tolerance grows as 8 / radius (the disc fit's staircase
  // error does), to at most 10 degrees.
  double snap_tolerance_deg = 5.0;
  // A dominant orientation needs line samples covering at least this much
  // wall (metres; in samples: snap_min_length / d_s, at least 2).
  double snap_min_length = 2.0;
  // Time of the key frame, seconds (the .tfield frame time).
  double time = 0.0;

  double effective_sigma() const { return sigma > 0.0 ? sigma : 2.5 * ds; }
  double effective_tangent_radius() const {
    return tangent_radius > 0.0 ? tangent_radius : 2.0 * ds;
  }
  // Throws ts::Error("--<option>", ...) unless ds > 0, sigma >= 0,
  // resolution >= 0, margin >= 0, tangent_radius >= 0, cutoff > 0,
  // 0 <= min_coherence <= 1 and every value is finite.
  void validate() const;
};

// One constraint of eq. 3: the point p_i and its basis tensor T_i.
struct KeyFrameConstraint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // p_i, metres
  // (cos 2θ, sin 2θ) of the tangent θ: the (t11, t12) of T_i, unit length.
  Eigen::Vector2d doubled = Eigen::Vector2d(1.0, 0.0);
  // The tangent direction θ in (-pi/2, pi/2], radians.
  double theta() const;
};

// Step 1: 1 for the boundary cells of `map` (same grid), else 0.
Grid2D<std::uint8_t> boundary_cells(const FloorMap& map);

// Steps 2-3: the constraints of `map`, in sampling order (samples without
// a tangent left out). Empty when the map has no boundary cell. Throws
// ts::Error on invalid options. `samples` (optional) receives the number of
// farthest-point samples, with and without a tangent.
// `report` (optional) receives the dominant orientations and the number of
// snapped tangents of step 3b.
struct SamplingReport {
  std::vector<double> orientations;  // radians in [0, pi/2), ascending
  std::size_t snapped = 0;
  std::size_t walls = 0;      // step 3c: wall runs resampled
  std::size_t junctions = 0;  // step 3c: corners and other junctions
};
std::vector<KeyFrameConstraint> sample_constraints(
    const FloorMap& map, const KeyFrameOptions& options,
    std::size_t* samples = nullptr, SamplingReport* report = nullptr);

// Step 3 alone, around cell (i, j) of `boundary` from the boundary cells
// within `radius_cells` cells of it.
struct BoundaryTangent {
  Eigen::Vector2d doubled = Eigen::Vector2d(1.0, 0.0);  // (cos 2θ, sin 2θ)
  double coherence = 0.0;  // (λ1 − λ2) / (λ1 + λ2), 0 when undefined
  // The disc holds one line (or, with corner_own_wall, the sample's own
  // wall was fitted): the tangent is that line's.
  bool line = false;
  // Centroid of the fitted cells, offset from (i, j) in cells: the fitted
  // line passes through it along the tangent.
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
};
BoundaryTangent boundary_tangent(const Grid2D<std::uint8_t>& boundary, int i,
                                 int j, double radius_cells,
                                 bool corner_own_wall = true);

// The field grid for a map grid: resolution options.resolution (or the
// map's), lower-left corner = the map's minus the margin rounded up to whole
// field cells, and enough cells to cover the map's extent plus the margin
// (at the map's resolution: exactly width + 2 m by height + 2 m cells, on
// the map's lattice). Throws ts::Error("", ...) beyond 10^8 cells.
GridGeometry key_frame_grid(const GridGeometry& map,
                            const KeyFrameOptions& options);

// Steps 4-5: the normalised blend T^ of `constraints` at the cell centres of
// `grid` with band width `sigma` (metres) and the given cutoff (units of
// sigma^2). Deterministic and independent of the thread count (step 5).
// Throws ts::Error("", ...) when
// `constraints` is empty or sigma/cutoff are not positive.
TensorFrame blend_constraints(
    const std::vector<KeyFrameConstraint>& constraints,
    const GridGeometry& grid, double sigma, double cutoff);

struct KeyFrame {
  TensorField field;  // one frame, at options.time, on key_frame_grid
  std::vector<KeyFrameConstraint> constraints;
  std::size_t boundary_cell_count = 0;
  std::size_t sample_count = 0;  // farthest-point samples (>= constraints)
  std::vector<double> wall_orientations;  // step 3b, radians in [0, pi/2)
  std::size_t snapped_count = 0;          // constraints snapped in step 3b
  std::size_t wall_count = 0;             // step 3c: wall runs
  std::size_t junction_count = 0;         // step 3c: junctions of runs
};

// Steps 1-5 on `map`. The field's provenance is `provenance` followed by
// the normalisation and effective parameters ("... blend=weight_normalised
// sigma_m=0.5 cutoff_sigma2=30"). Throws ts::Error(source, ...) when the map
// has no boundary cell (no occupied cell next to a free one) or no sample
// with a tangent, and on invalid options.
KeyFrame build_key_frame(const FloorMap& map, const KeyFrameOptions& options,
                         const std::string& provenance = "",
                         const std::string& source = "");

// The constraints as the CSV records of io/constraints_csv.h.
std::vector<TangentConstraint> tangent_constraints(
    const std::vector<KeyFrameConstraint>& constraints);

// The field-build tool in one call: reads the floor map `input` (.yaml),
// builds its key frame, writes `output` (.tfield) and, when not empty,
// `constraints_output` (.csv), each atomically (both outputs are prepared
// before either is committed), and returns the JSON summary: the
// tensor_field_info of the written field plus "key_frame": {"boundary_cells",
// "boundary_length_m" (boundary cells x resolution), "samples",
// "constraints", "ds_m", "sigma_m", "cutoff_sigma2", "tangent_radius_m",
// "min_coherence", "constraints_path"}.
// Throws ts::Error on unreadable input, a map without boundary, an output
// that would overwrite an input (or the other output), or outputs not ending
// in .tfield / .csv.
std::string build_key_frame_file(const std::string& input,
                                 const std::string& output,
                                 const std::string& constraints_output,
                                 const KeyFrameOptions& options,
                                 const std::string& provenance);

}  // namespace ts
