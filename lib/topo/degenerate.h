#pragma once
// Degenerate points of one tensor-field frame (topo-extract, §4.1, §6).
//
// The samples of a frame sit at the cell centres of its grid; the "dual
// cells" of detection are the squares spanned by four neighbouring centres
// (i, j), (i+1, j), (i+1, j+1), (i, j+1). On each: the winding of the
// doubled angle phi = atan2(t12, t11) around the square (steps wrapped into
// (-pi, pi]), and the bilinear solve of t11 = t12 = 0 inside it, so that two
// opposite-index zeros sharing a square are both found. Zeros of the sampled
// values are resolved by a consistent symbolic perturbation (simulation of
// simplicity) so that every square gets a well-defined index and floating-
// point noise never decides the topology. Each point is located inside its
// square (Newton-polished on the bilinear interpolant) and classified from
// the Jacobian of (t11, t12) there: with alpha + i beta ~ A z + B conj(z),
// delta = |A|^2 - |B|^2 > 0 wedge, < 0 trisector; separatrix angles theta
// solve Im(A e^{-i theta} + B e^{-3 i theta}) = 0 (major-field rays: those
// with positive real part).

#include <vector>

#include "core/grid2d.h"
#include "core/tensor_field.h"
#include "core/topology.h"

namespace ts {

struct DetectionOptions {
  // Only squares whose four corners all satisfy `inside` (when given) are
  // searched; e.g. the known free space of the floor map.
  const Grid2D<std::uint8_t>* mask = nullptr;  // non-zero = search here
};

// All degenerate points of `frame` on `grid`, ids 0..n-1 in a deterministic
// order (by square index). Positions in metres.
std::vector<DegeneratePoint> detect_degenerate_points(
    const TensorFrame& frame, const GridGeometry& grid,
    const DetectionOptions& options = {});

}  // namespace ts
