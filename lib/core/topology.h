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
};

struct DegeneratePoint {
  int id = 0;
  DegenerateType type = DegenerateType::kWedge;
  // Winding of phi = atan2(t12, t11) around the point, in units of 2 pi:
  // +1 wedge, -1 trisector, +-2 ... higher order. Index = winding / 2.
  int winding = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // metres
  // Directions of the major-field separatrices leaving the point (radians):
  // 3 for a trisector, 1 or 3 for a wedge.
  std::vector<double> separatrix_angles;
  // delta = |A|^2 - |B|^2 of the linearisation (> 0 wedge, < 0 trisector).
  double delta = 0.0;
  // Local feature size: distance to the nearest occupied cell (metres);
  // negative when unknown.
  double lfs = -1.0;
};

enum class EdgeEnd {
  kDegeneratePoint,  // reached another (or the same) degenerate point
  kObstacle,         // entered an occupied cell
  kUnknown,          // entered unknown space: an open edge
  kBorder,           // left the domain
  kLoop,             // closed on itself
  kLengthLimit,      // reached the maximum length
  kRepaired,         // not traced: a 2D shortest path added by the repair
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

struct TopologyGraph {
  GridGeometry grid;        // the field's grid
  double time = 0.0;        // seconds: the time of the frame analysed
  int frame = 0;            // the frame index in its .tfield
  std::vector<DegeneratePoint> points;
  std::vector<TopoEdge> edges;
  std::string provenance;   // tool and parameters that made it
};

const char* to_string(DegenerateType type);
const char* to_string(EdgeEnd end);

}  // namespace ts
