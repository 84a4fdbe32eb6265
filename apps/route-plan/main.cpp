// route-plan: global routing at a trisector (§4.2 "Path routing at
// trisectors", "Terminating condition"; docs/design.md §5): the minimum-cost
// spanning tree of the topology graph rooted at the trisector the robot is
// at, c(e) = 1 / mean gain over the accessible edges; the branch whose
// cheapest target (an edge with gain >= the stop gain) is reached at least
// tree cost; termination when every accessible edge has gain below it
// (lib/plan/route_plan.h states the rule exactly). Writes route.json and
// prints its JSON summary.
//
//   route-plan topo_gain.json --map floor.yaml --pose x,y,yaw
//       [--stop-gain 0.01] [--robot fetch | --robot-radius r] -o route.json

#include <iostream>

#include "common/tool.h"
#include "core/error.h"
#include "core/parse.h"
#include "plan/route_plan.h"

namespace {

struct Options {
  ts::RoutePlanFiles files;
  std::string pose_text;  // "x,y,yaw" (m, m, rad)
  std::string harvested_text;  // "x1,y1,x2,y2,..." (m)
  ts::Pose2D pose;
  ts::RoutePlanOptions route;

  Options() { files.robot = "fetch"; }

  void validate() {
    pose = ts::parse_pose2d(pose_text, "--pose");
    if (!harvested_text.empty()) {
      const std::vector<double> v =
          ts::parse_double_list(harvested_text, "--harvested", "x,y,...");
      if (v.size() % 2 != 0)
        throw ts::Error("--harvested",
                        "needs x,y pairs, got " + std::to_string(v.size()) +
                            " numbers");
      for (std::size_t k = 0; k < v.size(); k += 2)
        route.harvested.emplace_back(v[k], v[k + 1]);
    }
    route.validate();
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "route-plan",
      "Global routing over the topology graph (paper §4.2): at the trisector "
      "nearest the robot (else the nearest node), the minimum-cost spanning "
      "tree (Prim) over the accessible edges with c(e) = 1 / mean gain, open "
      "edges as leaves; the branch whose cheapest target edge (mean gain >= "
      "--stop-gain) has the least tree path cost; termination when every "
      "accessible edge has mean gain below --stop-gain. An edge is "
      "accessible when the robot disc can drive from the pose to one of its "
      "samples without touching an occupied map cell. Writes route.json and "
      "prints a JSON "
      "summary.");
  Options o;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("input", o.files.input,
                 "Topology graph with gains (topo.json written by info-gain)")
      ->required();
  cli.add_option("--map", o.files.map,
                 "Floor map .yaml (ROS map_server): the contact test's "
                 "occupied cells")
      ->required();
  cli.add_option("--pose", o.pose_text,
                 "Robot pose x,y,yaw (m, m, rad; floor frame)")
      ->required();
  cli.add_option("-o,--output", o.files.output, "Route plan (.json)")
      ->required();
  cli.add_option("--stop-gain", o.route.stop_gain,
                 "Termination threshold on the mean edge gain (paper: 0.01)");
  const ts::app::RobotRadiusOption robot(
      cli, &o.files.robot, &o.route.robot_radius,
      "Robot profile (name in data/robots or a .json path): its base radius "
      "is the contact-test radius",
      "Contact-test radius (m), instead of the robot profile's base radius");
  cli.add_option("--harvested", o.harvested_text,
                 "Places x1,y1,x2,y2,... (m) the robot went to while gain "
                 "stayed there (explore's visited travel targets): gain "
                 "samples within --harvested-radius of them count 0 for "
                 "routing and termination");
  cli.add_option("--harvested-radius", o.route.harvested_radius,
                 "See --harvested (m)");
  cli.add_option("--trisector-radius", o.route.trisector_radius,
                 "The robot is at a trisector within this distance (m; the "
                 "docking distance); otherwise the tree is rooted at the "
                 "nearest node and no trisector is named");
  return tool.main(
      argc, argv,
      [&] {
        robot.resolve();
        o.validate();
      },
      [&] {
        std::cout << ts::plan_route_file(o.files, o.pose, o.route,
                                         tool.provenance())
                  << '\n';
      });
}
