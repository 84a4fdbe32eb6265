#pragma once
// The vector fields of the paper's comparison (Fig. 2, Fig. 13): a
// potential field (PF, after Khatib 1986) and the gradient field of a
// harmonic potential (GF, after Shade & Newman 2011), built on the same
// floor map and the same field grid as the key-frame tensor field (TF) of
// key_frame.h, so that the three can be drawn and their topological
// skeletons compared side by side (field-build --kind
// tensor|potential|gradient, design.md §7).
//
// PF, as the paper's Fig. 2a ("generated with surface normals as
// constraint vectors"):
//  1. The constraints of the tensor field (key_frame.h steps 1-3b, the same
//     options): farthest-point samples of the boundary at d_s with their
//     fitted tangent θ.
//  2. Each gets the unit normal n = (-sin θ, cos θ), turned to point away
//     from the wall: the sign for which the known free cells of the map
//     within the tangent radius of the sample lie on the normal's side
//     (sum of (c - p_i) . n over them > 0; a tie, e.g. a thin wall with free
//     space on both sides, keeps (-sin θ, cos θ): the orientation conflict
//     the paper blames for the crowded singularities of vector fields).
//  3. The field is their Gaussian blend, normalised by the total weight,
//     with the tensor field's own blend (key_frame.h steps 4-5,
//     blend_constraints: the blend is linear in the constraint values, so
//     the same code blends vectors): v(p) = sum_i w_i(p) n_i / sum_i w_i(p).
//     |v| <= 1, 1 along a straight wall; it vanishes where the normals of
//     facing walls cancel, i.e. near the free space's medial axis: there
//     the field's sinks and saddles sit.
//  The potential baseline's planner (baseline/potential_planner.h) follows
//  the same normals' repulsion plus an attraction to its frontier goal; the
//  picture shows the constraint part alone, as Fig. 2a does.
//
// GF (the harmonic baseline's potential, baseline/harmonic_planner.h, on the
// whole map instead of the robot's reachable disc centres):
//  1. Every cell of the field grid (key_frame_grid) takes the class of the
//     map cell holding its centre (classify_occupancy; outside the map:
//     unknown).
//  2. phi = 1 on occupied cells, 0 on unknown cells (the frontier and
//     everything unseen) and beyond the grid, and the 5-point Laplacian of
//     phi is 0 on the known free cells (solve_laplace_dirichlet, CHOLMOD).
//  3. v = -grad phi at the free cells (central differences over the cell
//     centres, the fixed values of the neighbours included; 1/m), zero on
//     every other cell. A free region that touches no unknown cell (nor the
//     grid border) has
//     phi = 1 throughout and v = 0 exactly there (a closed, fully known room
//     has no gradient to follow: the baseline's stop).

#include <cstdint>
#include <string>
#include <vector>

#include "core/grid2d.h"
#include "core/vector_field.h"
#include "field/key_frame.h"
#include "io/floor_map.h"

namespace ts {

// The 5-point discrete Laplace equation on the cells of `grid` with
// domain[k] != 0 (row-major, grid.size() values): 4 phi_k - sum of the 4
// neighbours = 0, with the Dirichlet values value[k] on every cell outside
// the domain and `outside` beyond the grid. Solved by sparse Cholesky
// (CHOLMOD supernodal LLT through Eigen; the system is SPD when every
// connected part of the domain touches a Dirichlet cell, which a domain
// inside a finite grid always does). Returns phi for every cell (value[k]
// outside the domain). Throws ts::Error(source, ...) when the sizes differ
// or the factorisation fails.
std::vector<double> solve_laplace_dirichlet(
    const GridGeometry& grid, const std::vector<std::uint8_t>& domain,
    const std::vector<double>& value, double outside,
    const std::string& source);

struct PotentialFieldReport {
  std::size_t constraints = 0;  // normals blended
  std::size_t ambiguous = 0;    // normals with free space on both sides (tie)
};

// PF steps 1-3 on `map` with the tensor field's options (grid, d_s, sigma,
// cutoff, tangent options; `options.time` is the field's time). `normals`
// (optional) receives the constraints with `doubled` holding the unit
// normal n_i (not a doubled angle). Throws ts::Error(source, ...) as
// build_key_frame does (no boundary, no tangent).
VectorField build_potential_field(
    const FloorMap& map, const KeyFrameOptions& options,
    const std::string& provenance, const std::string& source,
    std::vector<KeyFrameConstraint>* normals = nullptr,
    PotentialFieldReport* report = nullptr);

struct GradientFieldReport {
  std::size_t free_cells = 0;      // the Laplace domain
  std::size_t obstacle_cells = 0;  // phi = 1
  std::size_t unknown_cells = 0;   // phi = 0 (inside the grid)
  std::size_t frontier_cells = 0;  // free cells with an unknown 4-neighbour
  // Free cells whose connected free region touches no unknown cell (and no
  // grid border): phi = 1 there, no gradient.
  std::size_t closed_cells = 0;
};

// GF steps 1-3 on `map` (field grid from `options`: resolution, margin,
// time). `phi` (optional) receives the potential on the field grid.
VectorField build_gradient_field(const FloorMap& map,
                                 const KeyFrameOptions& options,
                                 const std::string& provenance,
                                 const std::string& source,
                                 std::vector<double>* phi = nullptr,
                                 GradientFieldReport* report = nullptr);

enum class FieldKind { kTensor, kPotential, kGradient };
const char* to_string(FieldKind kind);
// "tensor", "potential", "gradient"; false otherwise.
bool parse_field_kind(const std::string& name, FieldKind* kind);

// field-build --kind potential|gradient in one call: reads the floor map
// `input`, builds the field, writes `output` (.vfield) atomically and
// returns the JSON summary: vector_field_info of the written field plus
// "potential_field": {"constraints", "ambiguous_normals", "ds_m",
// "sigma_m", "cutoff_sigma2"} or "gradient_field": {"free_cells",
// "obstacle_cells", "unknown_cells", "frontier_cells", "closed_cells",
// "phi_min", "phi_max"}. Throws ts::Error on unreadable input, an output
// that is not a .vfield or would overwrite an input, and as the builders.
std::string build_vector_field_file(const std::string& input,
                                    const std::string& output, FieldKind kind,
                                    const KeyFrameOptions& options,
                                    const std::string& provenance);

}  // namespace ts
