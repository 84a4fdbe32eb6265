#pragma once
// The topological skeleton of a tensor (line) field: degenerate points
// (wedges, trisectors) as nodes and separatrices as edges (§4.2, §6). This is
// the routing graph of global planning; topo-extract writes it as topo.json
// (lib/io/topology_json), info-gain adds gains and costs to its edges.
// Positions in metres, floor frame; angles in radians, counter-clockwise
// from +x.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/grid2d.h"

namespace ts {

enum class DegenerateType {
  kWedge,        // index +1/2 (winding of the doubled angle +2 pi)
  kTrisector,    // index -1/2 (winding -2 pi)
  kHigherOrder,  // |index| >= 1 (winding +-4 pi or more), reported as such
  // The critical points of a VECTOR field (topo-extract of a .vfield,
  // topo/vector_topology.h): there `winding` is the winding of the vector
  // itself in units of 2 pi (the Poincare index), +1 for a source (the
  // Jacobian's trace > 0) or a sink (trace < 0), -1 for a saddle; a
  // higher-order point of a vector field has |winding| >= 2.
  kSource,
  kSink,
  kSaddle,
};
// True for the three vector-field types.
inline bool is_vector_critical_point(DegenerateType t) {
  return t == DegenerateType::kSource || t == DegenerateType::kSink ||
         t == DegenerateType::kSaddle;
}

struct DegeneratePoint {
  int id = 0;
  DegenerateType type = DegenerateType::kWedge;
  // Winding of phi = atan2(t12, t11) around the point, in units of 2 pi:
  // +1 wedge, -1 trisector, +-2 ... higher order. Index = winding / 2.
  int winding = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // metres
  // Directions of the major-field separatrices leaving the point (radians,
  // in [0, 2 pi), ascending): 3 for a trisector, 1 or 3 for a wedge, 2 |w|
  // + ... for a higher-order point (found on a circle around it).
  std::vector<double> separatrix_angles;
  // delta = |A|^2 - |B|^2 of the linearisation (> 0 wedge, < 0 trisector),
  // i.e. the determinant of the Jacobian of (t11, t12) in 1/m^2.
  double delta = 0.0;
  // Local feature size: distance to the nearest occupied cell (metres);
  // negative when unknown (no floor map, or no occupied cell in it).
  double lfs = -1.0;
  // How the detection found the point (topo/degenerate.h), so that a
  // silent fallback shows in topo.json:
  //  - kBilinearRoot: an isolated zero strictly inside its dual square;
  //  - kOutlineRoot: the index was decided by the symbolic perturbation
  //    and a zero of the right sign lies on the square's closed outline;
  //  - kMinimumNorm: no such zero (a line of zeros, a degenerate
  //    quadratic): the minimiser of |T| in the square.
  // For a merged point, the weakest of its members' (the later one above).
  enum class Location { kBilinearRoot, kOutlineRoot, kMinimumNorm };
  Location location = Location::kBilinearRoot;
  // Where the separatrix directions came from: the linearisation (the
  // Jacobian) or the field sampled on a circle around the point (the
  // Jacobian disagreed with the index or with the field a little farther
  // out, or the point is merged).
  enum class RaySource { kJacobian, kCircle };
  RaySource rays = RaySource::kJacobian;
  // Number of same-sign detections merged into this point (1: none); the
  // winding is their sum, so a merged pair of wedges is one point of
  // winding +2 whose parts the edits may have to treat one by one.
  int merged = 1;
};

const char* to_string(DegeneratePoint::Location location);
const char* to_string(DegeneratePoint::RaySource rays);
bool parse_point_location(const std::string& s,
                          DegeneratePoint::Location* location);
bool parse_ray_source(const std::string& s, DegeneratePoint::RaySource* rays);

enum class EdgeEnd {
  kDegeneratePoint,  // reached another (or the same) degenerate point
  kObstacle,         // entered an occupied cell
  kUnknown,          // entered unknown space: an open edge
  kBorder,           // left the domain
  kLoop,             // closed on itself
  kLengthLimit,      // reached the maximum length
  kRepaired,         // not traced: a 2D shortest path added by the repair
  kZeroField,        // the field vanished (no direction) away from any node
};

struct TopoEdge {
  int id = 0;
  int from = -1;  // degenerate point id
  int to = -1;    // degenerate point id, or -1 when the edge ends elsewhere
  EdgeEnd end = EdgeEnd::kLengthLimit;
  std::vector<Eigen::Vector2d> polyline;  // metres, from 'from' onwards
  double length = 0.0;                    // metres along the polyline
  // Filled by info-gain (empty before): gain per sample along the edge, the
  // sample positions, the mean gain (in [0, 1]) and the cost 1 / mean gain.
  std::vector<Eigen::Vector2d> samples;
  std::vector<double> sample_gain;
  double mean_gain = -1.0;
  double cost = -1.0;
  bool open() const { return end == EdgeEnd::kUnknown; }
};

// One cell of the medial axis (skeleton) of the known free space: its centre
// and the radius of the largest free disc there (distance to the nearest
// occupied cell), both in metres.
struct MedialAxisPoint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

struct TopologyGraph {
  GridGeometry grid;  // the field's grid
  double time = 0.0;  // seconds: the time of the frame analysed
  int frame = 0;      // the frame index in its .tfield
  std::vector<DegeneratePoint> points;
  std::vector<TopoEdge> edges;
  // Degenerate points detected outside the known free space (inside
  // obstacles, in unknown space or beyond the floor map): counted, but not
  // nodes of the routing graph.
  int excluded_occupied = 0;
  int excluded_unknown = 0;
  // Optional (topo-extract --medial-axis): the medial axis of the free
  // space, for the conformity metric; empty when not computed.
  std::vector<MedialAxisPoint> medial_axis;
  std::string provenance;  // tool and parameters that made it
};

const char* to_string(DegenerateType type);
const char* to_string(EdgeEnd end);
// Connected components of the points through the edges that join two of
// them (to >= 0): a label per point, 0, 1, ... in order of the smallest point
// index. Edges naming an id outside [0, points) are ignored.
std::vector<int> node_components(const TopologyGraph& graph);

// The inverses of to_string; false for an unknown name.
bool parse_degenerate_type(const std::string& name, DegenerateType* type);
bool parse_edge_end(const std::string& name, EdgeEnd* end);

}  // namespace ts
