// info-gain and route-plan for the explore loop (explore_stages.h).

#include <octomap/OcTree.h>

#include "explore/explore_stages.h"
#include "map/info_gain.h"
#include "map/view_quality.h"
#include "plan/route_plan.h"

namespace ts {

struct GainState {
  InfoGainOptions options;  // the info-gain tool's defaults
  std::vector<GainView> views;
  RoutePlanOptions route;
  std::unique_ptr<EntropyVolume> volume;
};

std::shared_ptr<GainState> make_gain_state(const RobotProfile& robot,
                                           double stop_gain) {
  auto s = std::make_shared<GainState>();
  // As info-gain does: the volume's band ends at the robot's height.
  s->options.view.robot_height = robot.height;
  s->options.validate();
  s->views = candidate_views(robot, s->options);
  s->route.stop_gain = stop_gain;
  s->route.robot_radius = robot.base_radius;
  s->route.validate();
  return s;
}

double refresh_gain_volume(GainState& s, const octomap::OcTree& tree) {
  s.volume = std::make_unique<EntropyVolume>(tree, s.options.view);
  return s.volume->total_entropy();
}

const EntropyVolume& gain_volume(const GainState& s) { return *s.volume; }

void score_graph(GainState& s, const CameraIntrinsics& camera,
                 TopologyGraph& graph) {
  if (graph.edges.empty()) return;
  compute_info_gain(*s.volume, camera, s.views, s.options.sample_spacing,
                    &graph);
}

RoutePlan route_at(GainState& s, const TopologyGraph& graph,
                   const FloorMap& floor, const Pose2D& pose,
                   const std::vector<Eigen::Vector2d>& harvested,
                   double harvested_radius, const ContactTest& contact,
                   const ReachableSpace& reach) {
  // A graph without edges goes through plan_route too, so that the step
  // log's route equals route-plan's (the replay compares them).
  RoutePlanOptions o = s.route;
  o.harvested = harvested;
  o.harvested_radius = harvested_radius;
  return plan_route(graph, floor, pose, o, contact, reach);
}

std::vector<double> view_gains(GainState& s, const CameraIntrinsics& camera,
                               const std::vector<Eigen::Vector2d>& points) {
  return point_gains(*s.volume, camera, s.views, points);
}

bool graph_has_gains(const TopologyGraph& graph) {
  for (const TopoEdge& e : graph.edges)
    if (e.mean_gain >= 0.0) return true;
  return false;
}

}  // namespace ts
