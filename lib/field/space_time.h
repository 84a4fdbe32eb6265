#pragma once
// Space-time interpolation between two key frames (the field-interp tool,
// §4.1 eq. 4-5 of the paper, docs/design.md §5).
//
// Given the previous key frame T^{t-1} = a and the current one T^t = b, both
// on the same floor grid of W x H cells, the sequence tau_0..tau_K (K + 1
// frames, K = sub-steps) of each channel tau = t11 and tau = t12 is the
// minimiser of eq. 4,
//
//   E(tau) = ||D tau||^2 + alpha ||tau_0 - a||^2 + alpha ||tau_K - b||^2,
//
// where D is the space-time Laplacian of eq. 5 on the (K+1)-frame grid:
//
//   D = L / w,  L = w_S (I_t (x) L_s) + w_T (L_t (x) I_s),  w = 4 w_S + 2 w_T.
//
// L_s = I_H (x) P_W + P_H (x) I_W is the combinatorial Laplacian of the
// 4-neighbour grid graph of one frame and L_t = P_{K+1} that of the chain of
// frames, with P_n the path-graph Laplacian (degree - adjacency: [1 -1; -1 2
// -1; ...; -1 1]), i.e. Neumann (free) boundaries at the grid border and at
// the first and last frame. w is the paper's normalisation weight at an
// interior vertex (4 spatial neighbours, 2 temporal ones); we divide every
// row by that same constant. So D equals eq. 5 exactly at every interior
// vertex; at the grid border and in frames 0 and K a vertex has fewer
// neighbours and its row is the combinatorial one (its own degree on the
// diagonal) scaled by the interior w, rather than divided by its own smaller
// degree. That keeps L a Kronecker sum, which is what makes the DCT solve
// below exact. The two channels are independent problems with the same
// matrix. The normal equations are
//
//   (D^T D + alpha (E_0 + E_K)) tau = alpha (E_0 a + E_K b),
//
// with E_k the selector of frame k; the matrix on the left is symmetric
// positive definite for alpha > 0, w_T > 0, w_S >= 0. The key frames are
// soft constraints: optimality in frame 0 reads alpha (tau_0 - a) =
// -(D^T D tau)_0, and the rows of |D^T D| sum to at most 4, so
// |tau_0 - a| <= 4 max|tau| / alpha (likewise frame K); with the paper's
// alpha = 5e3 that is below 1e-3 of the field's magnitude.
//
// Solvers (same system, same answer up to rounding):
//  - kDct: L_s is diagonalised by the 2D DCT-II (eigenvalues
//    lambda_ij = 2 - 2 cos(pi i / W) + 2 - 2 cos(pi j / H)), so per spatial
//    frequency the system is the (K+1) x (K+1) pentadiagonal SPD system
//    (M^2 + alpha (e_0 e_0^T + e_K e_K^T)) x = alpha (e_0 a^ + e_K b^),
//    M = (w_S lambda I + w_T P_{K+1}) / w, solved by a banded LDL^T
//    factorisation in double precision; the transforms are FFTW's REDFT10
//    (forward) and REDFT01 (inverse), any W and H, in double precision with
//    FFTW_ESTIMATE plans (deterministic). Cost: 4 forward and 2 (K + 1)
//    inverse 2D DCTs, O(W H K log(W H)). OpenMP threads split the work
//    into tasks whose results do not depend on the thread count. Scratch
//    memory ((K + 5 + 2 threads) doubles per cell) is kept per calling
//    thread for the next call (first-touching fresh pages can cost as much
//    as the transforms) and only grows.
//  - kCholmod: the same normal equations assembled as a sparse matrix of
//    W H (K+1) unknowns and solved by CHOLMOD's supernodal Cholesky: the
//    reference for tests and benchmarks, for small grids only.
//
// Frame times: frame k is at prev_time + k * time_step / K seconds, where
// prev_time is the time of the previous key frame (its single frame) and
// time_step is the duration of one planning time step (the paper's 4 s).
// The current key frame's own time is not used.
//
// Key frames on different grids (the map grew between the two time steps):
// the result lives on the grid of the CURRENT key frame. The previous key
// frame must have the same resolution (within 1e-9 relative) and its origin
// must lie on the same lattice (offset a whole number of cells, within 1e-6
// cell; map-project snaps its origins to multiples of the resolution);
// otherwise ts::Error. Its cells are copied to the cells they coincide with;
// cells of the new grid it did not cover start from zero (T = 0, no
// direction), and its cells outside the new grid are dropped. A zero start
// value means the new region's tensors grow in over the sub-steps (linearly
// for kLinear, smoothly and already spatially blended with the neighbouring
// known field for kSpaceTime).

#include <string>

#include "core/tensor_field.h"

namespace ts {

enum class InterpMethod {
  kSpaceTime,  // eq. 4-5: space-time bi-harmonic interpolation
  kLinear,     // point-wise linear interpolation (the paper's baseline)
};

enum class SpaceTimeSolver {
  kDct,      // exact, fast: spatial DCT-II + one banded solve per frequency
  kCholmod,  // reference: sparse Cholesky of the whole system
};

struct InterpOptions {
  int sub_steps = 10;  // K: the sequence has K + 1 frames
  InterpMethod method = InterpMethod::kSpaceTime;
  SpaceTimeSolver solver = SpaceTimeSolver::kDct;
  double alpha = 5e3;      // eq. 4: weight of the key-frame (Dirichlet) terms
  double omega_s = 1.0;    // eq. 5: intra-frame (spatial) Laplacian weight
  double omega_t = 2.0;    // eq. 5: inter-frame (temporal) Laplacian weight
  double time_step = 4.0;  // seconds between the two key frames

  // Throws ts::Error("--<option>", ...) unless 1 <= sub_steps <= 10000,
  // alpha > 0, omega_s >= 0, omega_t > 0, time_step > 0, all finite.
  void validate() const;
};

// The previous key frame `older` (exactly one frame) on the grid `target`,
// as described above (same resolution, lattice-aligned origin, uncovered
// cells zero). Throws ts::Error(source, ...) on a different resolution, a
// non-aligned origin, or a field without exactly one frame.
TensorFrame resample_key_frame(const TensorField& older,
                               const GridGeometry& target,
                               const std::string& source = "");

// The K + 1 frames between key frames `prev` (T^{t-1}) and `key` (T^t), on
// key's grid, with the times described above and empty provenance. Both
// inputs must have exactly one frame (a key frame, as field-build writes
// it); a multi-frame sequence is rejected rather than guessing which of its
// frames is meant. Throws ts::Error(prev_source or key_source, ...) on bad
// input and ts::Error("", ...) on invalid options or a failed factorisation.
TensorField interpolate_key_frames(const TensorField& prev,
                                   const TensorField& key,
                                   const InterpOptions& options,
                                   const std::string& prev_source = "",
                                   const std::string& key_source = "");

// The same, written into `seq` (which must not be `prev` or `key`): frames
// already in `seq` are reused, so a loop that interpolates every time step
// on a grid of unchanged size allocates no new memory for the sequence.
void interpolate_key_frames_into(const TensorField& prev,
                                 const TensorField& key,
                                 const InterpOptions& options, TensorField& seq,
                                 const std::string& prev_source = "",
                                 const std::string& key_source = "");

// The field-interp tool in one call: reads `prev` and `key` (.tfield),
// interpolates, writes `output` atomically with `provenance`, and returns
// the JSON summary of the written field (tensor_field_info). Throws
// ts::Error on unreadable or invalid input, or an output that would
// overwrite an input.
std::string interpolate_key_frame_files(const std::string& prev,
                                        const std::string& key,
                                        const std::string& output,
                                        const InterpOptions& options,
                                        const std::string& provenance);

}  // namespace ts
