#pragma once
// The products of local and global planning that travel between tools as
// files: the route plan of route-plan (route.json, lib/io/route_json) and
// the events of path-advect (events.json, lib/io/path_events_json), which
// traj-opt and explore read. Positions in metres, floor frame; angles in
// radians, counter-clockwise from +x; times in seconds of the field clock.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ts {

// One branch of the minimum-cost spanning tree at the routing trisector:
// the tree edge leaving the trisector and the subtree hanging off it.
struct RouteBranch {
  int edge = -1;           // topology edge id leaving the trisector
  int neighbour = -1;      // degenerate point at its other end (-1: open edge)
  double angle = 0.0;      // direction in which the edge leaves the trisector
  bool accessible = true;  // the robot body passes along every sample
  double cost = 0.0;       // the exploration cost of this branch (see
                           // route_plan.h for the exact rule)
  double max_gain = 0.0;   // largest mean edge gain in the branch's subtree
  int target_edge = -1;    // edge of the subtree holding its target
  // Added by route-plan: whether the edge is in the spanning tree (an
  // accessible edge leaving the root that the tree reaches more cheaply
  // another way is listed with in_tree = false and no subtree), its own
  // mean gain and c(e), the number of target edges (mean gain >=
  // stop_gain) and of tree edges in its subtree (the edge included).
  bool in_tree = false;
  double edge_gain = 0.0;
  double edge_cost = 0.0;
  int targets = 0;
  int subtree_edges = 0;
};

// One edge of the minimum-cost spanning tree (route-plan), in the order
// Prim's algorithm added it.
struct RouteTreeEdge {
  int edge = -1;           // topology edge id
  int parent = -1;         // its end nearer the root (a node id)
  int child = -1;          // the other end; -1 for a leaf edge (to = -1, or a
                           // loop back to its own node)
  int branch_edge = -1;    // the tree edge leaving the root above it
  double gain = 0.0;       // mean gain of the edge
  double cost = 0.0;       // c(e) used by the tree
  double path_cost = 0.0;  // sum of c along the tree path from the root,
                           // this edge included
};

struct RoutePlan {
  // True when there is an accessible edge and every accessible edge has
  // mean gain below stop_gain: the exploration of a closed scene is
  // finished (§4.2 "Terminating condition").
  bool terminate = false;
  double stop_gain = 0.01;
  double max_remaining_gain = 0.0;  // largest mean gain of accessible edges
  int accessible_edges = 0;
  int inaccessible_edges = 0;
  int trisector = -1;    // the root when it is a trisector within the
                         // trisector radius (-1: not at a trisector)
  int branch = -1;       // index into branches of the chosen one (-1: none)
  int branch_edge = -1;  // edge id to leave the trisector along
  double branch_angle = 0.0;  // its direction at the trisector
  int target_edge = -1;       // edge id of the exploration target
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  // a point on it
  std::vector<RouteBranch> branches;
  // Added by route-plan: the robot position planned from, the node the tree
  // is rooted at (the trisector when there is one, else the nearest node;
  // -1 for a graph without nodes), its position and distance from the
  // robot (metres), the contact-test radius, the largest mean gain of the
  // inaccessible edges (0 if none) and the spanning tree itself.
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();
  int root = -1;
  Eigen::Vector2d root_position = Eigen::Vector2d::Zero();
  double root_distance = 0.0;
  double robot_radius = 0.0;
  double max_inaccessible_gain = 0.0;
  std::vector<RouteTreeEdge> tree;
  std::string reason;      // one sentence: why this branch / why stop
  std::string provenance;  // tool and parameters that made it
};

enum class PathEventType {
  kWedgeStop,      // the path ends at the closest wedge ahead (replan)
  kTrisectorDock,  // the path ends docked at a trisector (route there)
  kRouteBranch,    // the path left a trisector along the routed branch
  kWallRetreat,    // the path first moved away from a near wall
  kBlocked,        // the path was cut before an obstacle / the body radius
  kEntersUnknown,  // the path comes within the look-at radius of unknown
                   // space: look there first (traj-opt)
  kEnd,            // the integration time ran out (normal end)
  kTransit,        // a transit path (lib/plan/transit.h) ends: arrived near
                   // the route's target, or at the reachable point nearest
                   // to it (target = the route's target)
  kSkeletonRoute,  // a skeleton-routing path (plan_skeleton_path) ends, as
                   // kTransit (target = the routing target)
};

struct PathEvent {
  PathEventType type = PathEventType::kEnd;
  double time = 0.0;                                   // seconds
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // robot position
  int point = -1;  // degenerate point id (wedge / trisector), or -1
  // kEntersUnknown: the unknown point to look at; kWallRetreat: the wall
  // point; otherwise equal to position.
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  std::string detail;  // free text for people
};

struct PathEvents {
  std::vector<PathEvent> events;
  std::string provenance;
};

// A disc of floor (metres, floor frame) that the known-space rule
// (path_advect.h rule 13, transit.h rule 0) takes as drivable although the
// map still calls it unknown: the sensor's blind zone around the start
// pose, which no view from there reaches (a camera fixed on the base and
// tilted little sees the floor only from a distance ahead, so the ring
// around the base stays unknown and the robot could never leave it).
// explore sets it from the camera mount (start_zone_radius, explore.h);
// radius 0: none.
struct StartZone {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
  // Throws ts::Error("--start-zone", ...) unless the centre is finite and
  // 0 <= radius <= 100 m (a larger zone is a mistake, not a blind zone).
  void validate() const;
};

// Where the robot's motion came from (issue 13 item 3): every executed
// sub-step is planned by one mode.
enum class MotionMode {
  kField,     // field advection oriented by the heading (§4.2)
  kRouted,    // field advection along a branch chosen by route-plan at a
              // trisector or after a stop (§4.2 "Stop and choose a branch")
  kSkeleton,  // skeleton routing: along the spanning-tree path of the
              // topology graph to the route's target (§4.2, Fig. 7, 8)
  kGeodesic,  // geodesic transit (not in the paper; explore --transit
              // geodesic)
  kFrontier,  // the frontier safety net of honest termination (not in the
              // paper): the graph rule said stop while reachable floor
              // still borders unknown space
  kWait,      // no path at all (the robot stands)
};
const char* to_string(MotionMode mode);

// Sub-steps and metres driven in one mode.
struct MotionShare {
  int sub_steps = 0;
  double metres = 0.0;
};

// The motion of a time step or a run, by mode. Times are seconds of robot
// time inside the executed sub-steps: turning on the spot (the base turns,
// does not move) and standing (neither), whatever the mode.
struct MotionTally {
  MotionShare field, routed, skeleton, geodesic, frontier, wait;
  double turn_s = 0.0;
  double wait_s = 0.0;
  MotionShare& operator[](MotionMode mode);
  const MotionShare& operator[](MotionMode mode) const;
  void add(const MotionTally& other);
  int sub_steps() const;
  double metres() const;
};

const char* to_string(PathEventType type);
bool parse_path_event_type(const std::string& name, PathEventType* type);

}  // namespace ts
