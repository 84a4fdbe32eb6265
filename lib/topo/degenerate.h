#pragma once
// Degenerate points of one tensor-field frame (topo-extract, §4.1, §6).
//
// The samples of a frame sit at the cell centres of its grid; the "dual
// squares" of detection are the squares spanned by four neighbouring centres
// (i, j), (i+1, j), (i+1, j+1), (i, j+1), named by their lower-left sample
// (i, j). On each square the field is the bilinear interpolant of its four
// corners (exactly what FieldSampler evaluates), so on each side of the
// square (t11, t12) moves along a straight segment, and the winding of the
// doubled angle phi = atan2(t12, t11) around the square is the winding of
// the quadrilateral of the four corner values around the origin.
//
// Index (winding). Counted as signed crossings of the ray {t12 = 0,
// t11 > 0} by the four sides. Values with |t| <= zero_tolerance * max|T|
// are first set to exactly 0 (they carry no information at float32
// precision). Ties are then broken by a symbolic perturbation (simulation
// of simplicity): every sample's value tau = t11 + i t12 becomes
//
//   tau' = tau + eps (g + i h) + eps^8 + i eps^4,   0 < eps infinitesimal,
//
// with g + i h = -(d tau / dz)^2 at that sample (d/dz = (d/dx - i d/dy) / 2,
// central differences of the snapped values; |g|, |h| <= (zero_tolerance *
// max|T|)^2 are zeros too), so a sign of tau' is the sign of the first
// non-zero of (value, perturbation, constant), and the crossing of a side
// is decided by the first non-zero coefficient of the perturbed determinant
// (all of them exact: products of float32 values are exact in double, and
// a sum of four is signed exactly; a determinant below zero_tolerance *
// |tau_p| |tau_q| counts as zero: values collinear with the origin to within
// rounding, as across a zero line of tau = f c). One value per sample, the same
// for every square holding it, so neighbouring squares agree on their shared
// side: the index of any block of squares is the winding around its
// outline, and every square has a well-defined index in {-1, 0, +1}.
// Why this perturbation: on a line of zeros (t12 = 0 exactly in the field
// of axis-aligned walls, t11 changing sign across a corner bisector) the
// data cannot say which way the line field turns across the line. Where
// t12 = 0, h = t11_x t11_y / 2, so the perturbed field turns through the
// diagonal nearest the zero line's normal (exactly the normal for a corner
// bisector), as a field tangent to both walls of a corner does: the index
// sum of a closed room stays +1, and the zero line leaves a point only
// where its normal turns (where two corner bisectors meet: the wedges of a
// rectangle). It is rotation-equivariant (it transforms like tau), and it
// moves a regular zero (d tau / dz != 0) by an infinitesimal only. Where it
// vanishes too (a constant field), the constant term decides. So
// floating-point noise never decides the topology, and exact zeros give a
// small, stable set of points.
//
// Location (bilinear solve). Inside each square t11 = t12 = 0 is solved
// exactly: eliminating the second cell coordinate leaves a quadratic in the
// first; each root inside the square is Newton-polished on the bilinear
// interpolant and gets the sign of the Jacobian determinant there. If the
// signs of the roots strictly inside the square add up to the square's
// index, those roots are the square's points (so two opposite zeros sharing
// one square, index 0, are both found). Otherwise (a zero on the square's
// side, a line of zeros, a degenerate quadratic) the square contributes
// |index| points: a root of the right sign on its closed outline if there is
// one, else the minimiser of |T| in the square (Gauss-Newton from the
// centre). Roots with |det J| <= 1e-4 |J|^2 count as not isolated (their
// position and sign would be rounding). Points are never snapped to a cell
// centre.
//
// Higher order. A square's index is at most 1 in size, so a zero of index
// +-1 (winding +-2) of the sampled field shows as two same-sign points in
// neighbouring squares; points of the same sign closer than merge_radius
// cells are merged into one point at their mean position whose winding is
// their sum (type kHigherOrder when |winding| >= 2).
//
// Classification (Delmarcelle & Hesselink). With the Jacobian J of
// (t11, t12) with respect to (x, y) at the point, the linearised field is
// alpha + i beta = A z + B conj(z), z = x + i y, A = ((J00 + J11) + i (J10 -
// J01)) / 2, B = ((J00 - J11) + i (J10 + J01)) / 2, and delta = |A|^2 -
// |B|^2 = det J (> 0 wedge, < 0 trisector). Along the ray at angle theta the
// doubled angle of the field is arg(A e^{i theta} + B e^{-i theta}); the
// ray is a major-field separatrix where the major direction is radial,
// i.e. A e^{-i theta} + B e^{-3 i theta} is real and positive: Im(...) = 0
// with Re(...) > 0 (3 rays for a trisector, 1 or 3 for a wedge). The rays
// are found the same way on a circle around the point (the field sampled at
// radius r: Im(tau e^{-2 i theta}) = 0, Re > 0 and at least 1e-3 of the
// circle's largest |tau|, so that a zero line crossing the circle is no ray;
// exact for a linear field at any r) when the Jacobian disagrees with the index
// (a point on a line of zeros, a merged higher-order point) or when the circle
// of separatrix_check_radius cells has a different number of rays than the
// linearisation: near the valleys of small |T| that corner bisectors make,
// the field is far from linear within a cell, and a wedge whose Jacobian
// shows a hyperbolic sector smaller than a cell gets extra rays that trace
// into the very streamline of its main separatrix.

#include <climits>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/grid2d.h"
#include "core/tensor_field.h"
#include "core/topology.h"

namespace ts {

struct DetectionOptions {
  // Only squares whose four corners all have mask != 0 are searched (e.g.
  // the known free space); the mask's grid must be the field's grid.
  const Grid2D<std::uint8_t>* mask = nullptr;
  // Only squares (i, j) with i_begin <= i < i_end, j_begin <= j < j_end are
  // searched (clamped to the grid): detection restricted to a region, e.g.
  // to verify a local edit. The default is every square.
  int i_begin = 0;
  int j_begin = 0;
  int i_end = INT_MAX;
  int j_end = INT_MAX;
  // Values with |t11| or |t12| <= zero_tolerance * max_cells |T| are exact
  // zeros (relative; the maximum is over the WHOLE frame, so region and
  // full detections agree), and two samples whose values are collinear with
  // the origin to within this (relative determinant) pass through it. 1e-6
  // is about 8 float32 ulps of the largest value: below it a value is
  // rounding, not signal.
  double zero_tolerance = 1e-6;
  // Same-sign points closer than this (cells) merge into one higher-order
  // point; 0: never merge.
  double merge_radius = 1.0;
  // Radius (cells) of the circle on which the Jacobian's separatrix rays are
  // checked: if the field there has a different number of radial rays, the
  // circle's rays are used. 0: never check (pure linearisation).
  double separatrix_check_radius = 1.5;

  // Throws ts::Error("--zero-tolerance" / "--merge-radius" /
  // "--separatrix-check-radius", ...) unless 0 <= zero_tolerance < 1,
  // 0 <= merge_radius <= 10 and 0 <= separatrix_check_radius <= 10.
  void validate() const;
};

// All degenerate points of `frame` on `grid`, ids 0..n-1 in a deterministic
// order (by square, row-major from the lowest row; within a square by the
// first cell coordinate). Positions in metres; lfs is left at -1. Throws
// ts::Error("", ...) when the frame does not have grid.size() values per
// channel, a value is not finite, or the mask's grid differs.
std::vector<DegeneratePoint> detect_degenerate_points(
    const TensorFrame& frame, const GridGeometry& grid,
    const DetectionOptions& options = {});

// The index of one dual square as a winding in units of 2 pi (-1, 0, +1),
// from its corner values in counter-clockwise order (i, j), (i+1, j),
// (i+1, j+1), (i, j+1), already zero-snapped, and the corners' geometric
// perturbation (g, h) (null: zero, only the constant term breaks ties); the
// symbolic perturbation described above decides every tie. All values must
// be float32 values (held in doubles) for the signs to be exact.
// `kappa`: a side's determinant below kappa |tau_p| |tau_q| counts as zero
// (detection passes zero_tolerance; 0 for exact arithmetic).
int square_winding(const double t11[4], const double t12[4],
                   const double g11[4] = nullptr, const double g12[4] = nullptr,
                   double kappa = 0.0);

// The linear classification of a degenerate point from the Jacobian
// J = d(t11, t12) / d(x, y) (1/m): delta = det J and the major-field
// separatrix angles in [0, 2 pi), ascending.
struct LinearClassification {
  double delta = 0.0;
  std::vector<double> separatrix_angles;
};
LinearClassification classify_jacobian(const Eigen::Matrix2d& jacobian);

// The major-field separatrix angles ([0, 2 pi), ascending) of the point
// `centre` (metres) found on the circle of `radius` metres around it: the
// angles theta where the major eigenvector of the bilinearly interpolated
// field is radial and points outwards.
std::vector<double> separatrix_angles_on_circle(const TensorFrame& frame,
                                                const GridGeometry& grid,
                                                const Eigen::Vector2d& centre,
                                                double radius);

}  // namespace ts
