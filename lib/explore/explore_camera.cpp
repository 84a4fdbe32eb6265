// traj-opt for the explore loop (explore_stages.h).

#include <octomap/OcTree.h>

#include "camera/traj_opt.h"
#include "core/error.h"
#include "explore/explore_stages.h"
#include "map/view_quality.h"

namespace ts {

struct CameraState {
  TrajOptOptions options;      // explore's (the traj-opt tool's defaults)
  ViewQualityOptions quality;  // ... and its volume's
  std::unique_ptr<EntropyVolume> volume;
};

std::shared_ptr<CameraState> make_camera_state(const RobotProfile& robot,
                                               bool fixed_camera,
                                               bool smoothing,
                                               const TrajOptOptions& traj) {
  auto s = std::make_shared<CameraState>();
  s->options = traj;
  s->options.fixed_camera = fixed_camera;
  s->options.no_smoothing = !smoothing;
  s->options.validate();
  s->quality.robot_height = robot.height;  // as traj-opt does
  s->quality.validate();
  return s;
}

void refresh_camera_volume(CameraState& s, const octomap::OcTree& tree,
                           const EntropyVolume* same_map) {
  if (s.options.fixed_camera) return;
  // info-gain's volume differs in its ray grid only (a copy is cheaper).
  const ViewQualityOptions& g = same_map ? same_map->options() : s.quality;
  if (same_map && g.floor_z == s.quality.floor_z &&
      g.robot_height == s.quality.robot_height && g.margin == s.quality.margin)
    s.volume = std::make_unique<EntropyVolume>(*same_map, s.quality);
  else
    s.volume = std::make_unique<EntropyVolume>(tree, s.quality);
}

double camera_rate(const CameraState& s) { return s.options.rate; }

std::vector<StampedPose> camera_trajectory(CameraState& s,
                                           const RobotProfile& robot,
                                           const CameraProfile& camera,
                                           const std::vector<StampedPose>& base,
                                           const PathEvents& events,
                                           std::string* note) {
  if (s.options.fixed_camera)
    return fixed_camera_trajectory(base, robot.mount, s.options.rate);
  try {
    return optimise_camera_trajectory(base, *s.volume, robot, camera,
                                      events.events, s.options)
        .poses;
  } catch (const Error& e) {
    // No free candidate position in the workspace at some sample (the arm
    // would reach into an obstacle everywhere): the ready pose instead.
    if (note) *note = e.message();
    return fixed_camera_trajectory(base, robot.mount, s.options.rate);
  }
}

}  // namespace ts
