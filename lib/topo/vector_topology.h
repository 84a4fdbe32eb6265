#pragma once
// The topological skeleton of a 2D VECTOR field (topo-extract of a .vfield:
// the potential and gradient fields of field-build --kind, design.md §7):
// its critical points (sources, sinks, saddles) and the separatrices of
// its saddles, in the TopologyGraph of core/topology.h, so that render,
// info and topo-conformity read it like a tensor field's graph.
//
//  1. Detection on every dual square (the four cell centres (i, j) ..
//     (i+1, j+1)): the winding of the vector's angle around the square
//     (each side's angle change wrapped to (-pi, pi]), in units of 2 pi.
//     A square with a corner where v = (0, 0) exactly (outside the
//     gradient field's domain) is skipped: no direction there.
//  2. Position: the zero of the bilinear interpolant in the square (Newton
//     from the square's centre, kept inside it; the centre when Newton
//     does not converge), and the Jacobian J of the interpolant there
//     (1/m times the field's unit). Type: winding +1 with trace J > 0 a
//     source, < 0 a sink (|trace| <= 1e-12 |J|: a centre, reported as a
//     sink), winding -1 a saddle, |winding| >= 2 higher order. Four
//     samples with each side's turn in (-pi, pi] wind twice only when every
//     side turns by exactly pi, so a zero of index +-2 of the sampled field
//     (e.g. z^2) shows up as two index +-1 points in neighbouring squares
//     (tests/topo/vector_topology_test.cpp).
//  3. Nodes: the points in known free space of the floor map (others only
//     counted, as topo-extract does). lfs: the distance to the nearest
//     occupied cell centre.
//  4. Separatrices of every saddle (real eigenvalues l1 > 0 > l2 of J,
//     eigenvectors e1, e2): the two unstable ones start at p +- r e1 and
//     follow +v, the two stable ones start at p +- r e2 and follow -v
//     (r = one field cell); RK4 with steps of `trace.step` cells over the
//     unit direction of the bilinear field. A trace ends at another
//     critical point within `trace.capture_radius` cells (kDegeneratePoint,
//     `to` = its id; also an excluded point's position ends it, as
//     kZeroField), in an occupied cell (kObstacle), an unknown cell or
//     beyond the map (kUnknown), beyond the field grid (kBorder), where v
//     vanishes (kZeroField: |v| below 1e-9 of the field's largest |v|, or
//     less than one cell of progress over the last 16 steps: stuck on a
//     line of zeros, which the potential field has along the medial axis
//     of a corridor) or after `trace.max_length` (kLengthLimit).
//     separatrix_angles of a saddle: the four start directions (radians,
//     ascending); edges in the order of the saddles, then of those angles.
// Deterministic (single-threaded, fixed order).

#include <string>

#include "core/topology.h"
#include "core/vector_field.h"
#include "io/floor_map.h"
#include "topo/separatrix.h"

namespace ts {

// The skeleton of `field` in the space of `map` (null: every point free,
// no obstacle). Throws ts::Error(source, ...) for an invalid field and
// ts::Error("--<option>", ...) for invalid trace options.
TopologyGraph extract_vector_topology(const VectorField& field,
                                      const FloorMap* map,
                                      const TraceOptions& trace,
                                      const std::string& source = "");

// topo-extract of a .vfield in one call: reads `input` and `map_path`,
// writes `output` (.json, atomically, never over an input) with
// `provenance` and returns the JSON summary (topology_info).
std::string extract_vector_topology_file(const std::string& input,
                                         const std::string& map_path,
                                         const std::string& output,
                                         const TraceOptions& trace,
                                         const std::string& provenance);

}  // namespace ts
