#pragma once
// Local edits of the topology of a tensor (line) field (topo-simplify, §4.3;
// the two operations of Zhang et al.'s tensor field design: moving one
// degenerate point and cancelling a wedge-trisector pair).
//
// Every edit works directly on the vector field V = mu (cos 2 theta,
// sin 2 theta) = (t11, t12) of eq. 2 (the paper's alpha(T)): the degenerate
// points of T are the zeros of V, a wedge a zero of winding +1, a
// trisector one of winding -1, so editing (t11, t12) and reading it back as
// a tensor is the paper's T' = alpha^-1(V').
//
// The region. An edit changes the field only on the cells of a region R:
// for the Laplacian fills the cells whose centres lie within `margin` cells
// of the segment joining the points involved (a capsule; a disc around one
// point), for the warp move the support of its blend phi (below). Every
// cell outside R keeps its value bit for bit.
//
// The Laplacian fill. On the cells of R that are not held fixed (see
// below), t11 and t12 are replaced by the solution of the discrete Laplace
// equation (4-neighbour graph Laplacian) whose Dirichlet data are the
// current values of all the other cells: the cells around R and the fixed
// cells inside it. At the grid border a missing neighbour is left out
// (Neumann). This is the limit of the paper's iterated Laplacian smoothing
// "until each point inside the region becomes regular", solved in one
// sparse Cholesky (LDL^T) factorisation per region rather than iterated.
// A harmonic field joins the unchanged field continuously and usually has
// no more zeros than its boundary data force (the winding of V around R is
// the sum of the windings of the zeros inside, and a cancelled pair adds
// up to 0), but not always: a border whose direction folds strongly can
// keep a pair. The polar fill below never leaves a zero inside.
//
// Points kept: any other degenerate point found inside the region before
// the edit keeps the 4 x 4 cell centres around it (its own dual square and
// the ring of squares around it) fixed, so it is found again at exactly
// the same place.
//
// Move (point p of winding w to target q, a = |q - p|, e = (q - p) / a).
// First a warp: V'(x) = V(x - a e phi(x)), with phi = 1 on the segment p-q
// and a plateau of two cells (or keep_radius) beyond q and across it (so
// the 4 x 4 cells around q hold the field around p shifted by a e: p's
// linear model, separatrix directions included, now at q), falling
// smoothly (C1 smoothstep) to 0 over `warp_front` cells ahead of q, over
// max(warp_side cells, a / 2) across and over 2 a + 2 cells behind p. The map x
// -> x - a e phi(x) has the Jacobian determinant 1 - a (e . grad phi) >= 1
// - 1.5 a / (2 a + 2 cells) > 0 (phi only rises along e behind p), and is the
// identity outside phi's support, so it is a diffeomorphism of the plane: V'
// has exactly the zeros of V, with p carried to q and every other zero carried
// along if phi > 0 there. The warp is therefore used only when no other
// point lies in its support (ahead of q the field is compressed, which is
// how a wedge is moved up to a few cells from its neighbour). Otherwise
// (or if its verification fails) the Laplacian move: the 4 x 4 cell centres
// around q are set to the linear model of p translated to q, V(c) = J (c -
// q), with J the Jacobian of (t11, t12) at p (central differences over one
// cell), and the rest of the capsule around p-q is Laplacian-filled, on
// growing capsules. Cancel (wedge a and trisector b): all of the capsule
// around a-b except kept points is Laplacian-filled, in (t11, t12) and, if
// that leaves points, in polar form (below), on growing capsules.
//
// Verification: the degenerate points are detected again (topo/degenerate.h,
// restricted to the dual squares with a corner in R's bounding box) and
// compared with the points found there before. A move is kept when the
// kept points are all found again (same winding, within 0.5 cell), exactly
// one more point is found, of p's winding, within landing_tolerance cells of
// q, and there is nothing else; a cancellation when the kept points are
// found again and nothing else. Otherwise the region's values are restored
// and the edit is retried with a margin larger by margin_step, up to
// max_iterations regions (the region is "grown until it is regular").

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/grid2d.h"
#include "core/tensor_field.h"
#include "core/topology.h"
#include "topo/degenerate.h"

namespace ts {

// A block of field cells [i0, i1) x [j0, j1).
struct CellBox {
  int i0 = 0, j0 = 0, i1 = 0, j1 = 0;
  int width() const { return i1 - i0; }
  int height() const { return j1 - j0; }
  bool empty() const { return i1 <= i0 || j1 <= j0; }
  std::size_t cells() const {
    return empty() ? 0
                   : static_cast<std::size_t>(width()) *
                         static_cast<std::size_t>(height());
  }
  bool contains(int i, int j) const {
    return i >= i0 && i < i1 && j >= j0 && j < j1;
  }
  // Row-major index of cell (i, j) inside the box.
  std::size_t local(int i, int j) const {
    return static_cast<std::size_t>(j - j0) *
               static_cast<std::size_t>(width()) +
           static_cast<std::size_t>(i - i0);
  }
};

// The lower-left cell (i, j) of the dual square containing p (metres): the
// square spanned by the centres of (i, j) .. (i + 1, j + 1).
Eigen::Vector2i dual_square_of(const GridGeometry& grid,
                               const Eigen::Vector2d& p);

// The cells whose centres lie within `margin` cells (Euclidean, > 0) of the
// segment a-b (metres), clamped to the grid: their bounding box and a flag
// per box cell (row-major over the box).
struct EditRegion {
  CellBox box;
  std::vector<std::uint8_t> inside;
  std::size_t cells = 0;  // flags set
};
EditRegion capsule_region(const GridGeometry& grid, const Eigen::Vector2d& a,
                          const Eigen::Vector2d& b, double margin);

// The Laplacian fill described above on the cells of `box` whose flag in
// `unknown` (row-major over the box) is set; every other cell is Dirichlet
// data. Solved for t11 and t12 with one sparse LDL^T factorisation (Eigen
// SimplicialLDLT) in double precision, stored as float32. Returns the
// number of unknowns. Throws ts::Error("", ...) when a connected set of
// unknowns touches no fixed cell (the system would be singular) or the
// factorisation fails.
std::size_t harmonic_fill(TensorFrame& frame, const GridGeometry& grid,
                          const CellBox& box,
                          const std::vector<std::uint8_t>& unknown);

// The same fill in polar form, V = mu (cos phi, sin phi) with phi the
// doubled angle 2 theta: phi is lifted continuously along the Dirichlet
// cells (the fixed cells next to an unknown, 8-connected), then phi and mu
// are Laplacian-filled as scalars and V is rebuilt. By the discrete minimum
// principle mu > 0 on every unknown cell, so the filled cells carry no
// zero: a winding-0 border gives a regular region whatever the border data
// (the Cartesian fill of a strongly folded border can keep a pair). Returns
// 0 and writes nothing, with `reason` set, when the lift fails: the field
// vanishes on the border, its doubled angle (each step between
// 8-neighbouring border cells taken in (-pi, pi]) does not close up around
// it (a winding, e.g. around a kept point, or a jump across a valley of
// small |T| decided differently on two paths) or the border is not
// connected. Same errors as harmonic_fill otherwise.
std::size_t polar_harmonic_fill(TensorFrame& frame, const GridGeometry& grid,
                                const CellBox& box,
                                const std::vector<std::uint8_t>& unknown,
                                std::string* reason);

// The Jacobian d(t11, t12) / d(x, y) (1/m) of frame `frame` of `field` at
// p (metres) by central differences over h cells of the bilinear field.
Eigen::Matrix2d field_jacobian(const TensorField& field, std::size_t frame,
                               const Eigen::Vector2d& p, double h = 1.0);

// Degenerate points of the dual squares with a corner in `box` (options'
// region and mask are replaced).
std::vector<DegeneratePoint> detect_in_box(const TensorFrame& frame,
                                           const GridGeometry& grid,
                                           const CellBox& box,
                                           const DetectionOptions& options);

struct EditOptions {
  double initial_margin = 3.0;     // cells: the first region's margin
  double margin_step = 3.0;        // cells added per retry
  int max_iterations = 4;          // regions tried at most
  double landing_tolerance = 1.0;  // cells: a moved point's error at most
  double warp_front = 2.0;         // cells: phi's ramp ahead of a move's target
  double warp_side = 4.0;          // cells: phi's ramp across a move (at least)
  DetectionOptions detection;      // for verification (mask, region unused)

  // Throws ts::Error("--<option>", ...) unless initial_margin >= 1.5,
  // margin_step > 0, 1 <= max_iterations <= 50, landing_tolerance > 0,
  // warp_front >= 1, warp_side >= 1, and the detection options are valid.
  void validate() const;
};

struct EditOutcome {
  bool done = false;
  std::string reason;     // why not done (empty when done)
  std::string method;     // done: "warp", "laplacian" or "polar"
  CellBox box;            // bounding box of the last region tried
  std::size_t cells = 0;  // cells changed by the last region tried
  int iterations = 0;     // regions tried (a warp counts as one)
  int points_before = 0;  // degenerate points in the last verification
  int points_after = 0;   // domain, before and after the edit
  Eigen::Vector2d landed = Eigen::Vector2d::Zero();  // move: new position
  double landing_error = 0.0;  // move: |landed - target| in cells
};

// Moves `point` (a wedge or trisector of frame `frame`, as detected) to
// `target` (metres). keep_radius (metres): the warp's plateau, i.e. within
// this distance of the target (and along the way) the edited field is the
// field around the point shifted rigidly, so its separatrices keep their
// shape that far (at least 2 cells are always used). On success the field
// holds the edit; otherwise it is unchanged and `reason` says why.
EditOutcome move_degenerate_point(TensorField& field, std::size_t frame,
                                  const DegeneratePoint& point,
                                  const Eigen::Vector2d& target,
                                  const EditOptions& options,
                                  double keep_radius = 0.0);

// Cancels the pair a, b (windings summing to 0, e.g. a wedge and a
// trisector). On success the field holds the edit; otherwise it is
// unchanged.
EditOutcome cancel_degenerate_pair(TensorField& field, std::size_t frame,
                                   const DegeneratePoint& a,
                                   const DegeneratePoint& b,
                                   const EditOptions& options);

}  // namespace ts
