#include "explore/step_log.h"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parse.h"
#include "io/floor_map.h"
#include "io/octomap_io.h"
#include "io/path_events_json.h"
#include "io/route_json.h"
#include "io/tfield.h"
#include "io/topology_json.h"
#include "io/tum_trajectory.h"

namespace ts {

std::string step_name(int step) {
  char name[32];
  std::snprintf(name, sizeof name, "step_%03d", step);
  return name;
}

StepLog::StepLog(const std::string& folder, bool force, std::string provenance)
    : folder_(folder, force, "steps.mk"), provenance_(std::move(provenance)) {}

std::string StepLog::step_dir(int step) {
  const std::string dir = folder_.file(step_name(step));
  if (mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST)
    throw Error(
        dir, std::string("cannot create the folder: ") + std::strerror(errno));
  return dir;
}

void StepLog::initial_scan(const std::vector<StampedPose>& base,
                           const std::vector<StampedPose>& camera,
                           const std::vector<StampedPose>& frames,
                           double tau0) {
  const std::string dir = folder_.file("initial");
  if (mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST)
    throw Error(
        dir, std::string("cannot create the folder: ") + std::strerror(errno));
  const std::vector<std::string> comment = {"provenance: " + provenance_};
  write_tum(dir + "/path.tum", base, comment);
  write_tum(dir + "/camera.tum", camera, comment);
  write_tum(dir + "/scans.tum", frames, comment);
  tau0_ = tau0;
}

void StepLog::write_map(int step, const octomap::OcTree& tree) {
  write_octree(step_dir(step) + "/map.ot", tree, provenance_);
}

void StepLog::write_step(const StepFiles& f) {
  const std::string dir = step_dir(f.step);
  const std::vector<std::string> comment = {"provenance: " + provenance_};
  FloorMap floor = *f.floor;
  floor.meta.provenance = provenance_;
  write_floor_map(dir + "/floor.yaml", floor);
  write_tfield(dir + "/key_raw.tfield", *f.key_raw);
  write_tfield(dir + "/key.tfield", *f.key);
  write_tfield(dir + "/seq.tfield", *f.seq);
  write_topology_json(dir + "/topo_raw.json", *f.graph_raw);
  write_topology_json(dir + "/topo.json", *f.graph);
  StepClock clock{f.tau,  f.tau_next,   f.key_time, f.first_prev_time,
                  f.pose, f.terminated, {}};
  for (const SubStepFiles& sub : *f.subs) {
    const std::string s = std::to_string(sub.sub_step);
    RoutePlan route = sub.route;
    route.provenance = provenance_;
    write_route_json(dir + "/route_" + s + ".json", route);
    clock.subs.push_back({sub.sub_step, sub.pose, sub.end_time, sub.routed,
                          sub.transit, sub.skeleton, sub.transit_target,
                          sub.reference_yaw, sub.mode, sub.harvested});
    if (sub.route.terminate) break;
    write_tum(dir + "/path_" + s + ".tum", sub.path, comment);
    PathEvents events = sub.events;
    events.provenance = provenance_;
    write_path_events_json(dir + "/events_" + s + ".json", events);
  }
  if (!f.terminated) {
    write_tum(dir + "/path.tum", *f.path, comment);
    PathEvents events = *f.events;
    events.provenance = provenance_;
    write_path_events_json(dir + "/events.json", events);
    write_tum(dir + "/camera.tum", *f.camera, comment);
    write_tum(dir + "/scans.tum", *f.frames, comment);
  }
  if (static_cast<int>(clocks_.size()) <= f.step)
    clocks_.resize(static_cast<std::size_t>(f.step) + 1);
  clocks_[static_cast<std::size_t>(f.step)] = std::move(clock);
}

void StepLog::commit(const StepLogParams& p) {
  std::ostringstream mk;
  mk << "# The clock and parameters of an explore run, for the replay\n"
     << "# Makefile (examples/replay). Times in seconds, poses x,y,yaw in\n"
     << "# metres and radians (floor frame).\n"
     << "# provenance: " << provenance_ << "\n"
     << "SUB_STEPS := " << p.sub_steps << "\n"
     << "START_FRAME := " << p.start_frame << "\n"
     << "ADVECT_SUB_STEPS := " << (p.sub_steps - p.start_frame) << "\n"
     << "TIME_STEP := " << format_double(p.time_step) << "\n"
     << "MAP_STRIDE := " << p.map_stride << "\n"
     << "ADVECT_STEP := " << format_double(p.advect_step) << "\n"
     << "ROBOT := " << p.robot << "\n"
     << "ROBOT_HEIGHT := " << format_double(p.robot_height) << "\n"
     << "ROBOT_SPEED := " << format_double(p.robot_speed) << "\n"
     << "INTERP := " << p.interp << "\n"
     << "TOPO_CONTROL := " << (p.topo_control ? 1 : 0) << "\n"
     << "GLOBAL_ROUTING := " << (p.global_routing ? 1 : 0) << "\n"
     << "FIXED_CAMERA := " << (p.fixed_camera ? 1 : 0) << "\n"
     << "SMOOTHING := " << (p.smoothing ? 1 : 0) << "\n"
     << "STOP_GAIN := " << format_double(p.stop_gain) << "\n"
     << "SKELETON_WEIGHT := " << format_double(p.skeleton_weight) << "\n"
     << "SKELETON_BAND := " << format_double(p.skeleton_band) << "\n"
     << "ARRIVE_DISTANCE := " << format_double(p.arrive_distance) << "\n"
     << "UNKNOWN_BLOCKS := " << (p.unknown_blocks ? 1 : 0) << "\n"
     << "START_ZONE := "
     << (p.start_zone.radius > 0.0
             ? format_double(p.start_zone.center.x()) + "," +
                   format_double(p.start_zone.center.y()) + "," +
                   format_double(p.start_zone.radius)
             : std::string())
     << "\n"
     << "HARVESTED_RADIUS := " << format_double(p.harvested_radius) << "\n"
     << "TRAJ_SAMPLES := " << p.traj_samples << "\n"
     << "TRAJ_CANDIDATES := " << p.traj_candidates << "\n"
     << "TAU0 := " << format_double(tau0_) << "\n"
     << "INTERRUPTED := " << (p.interrupted ? 1 : 0) << "\n"
     << "# The stage flags given to explore, as the stage tools take them.\n"
     << "MAP_BUILD_STAGE_FLAGS := " << p.replay_flags.map_build << "\n"
     << "FIELD_BUILD_STAGE_FLAGS := " << p.replay_flags.field_build << "\n"
     << "SIMPLIFY_STAGE_FLAGS := " << p.replay_flags.topo_simplify << "\n"
     << "INTERP_STAGE_FLAGS := " << p.replay_flags.field_interp << "\n"
     << "TOPO_STAGE_FLAGS := " << p.replay_flags.topo_extract << "\n"
     << "ADVECT_STAGE_FLAGS := " << p.replay_flags.path_advect << "\n"
     << "TRAJ_STAGE_FLAGS := " << p.replay_flags.traj_opt << "\n";
  mk << "STEPS :=";
  for (std::size_t t = 0; t < clocks_.size(); ++t)
    mk << " " << step_name(static_cast<int>(t));
  mk << "\n";
  for (std::size_t t = 0; t < clocks_.size(); ++t) {
    const StepClock& c = clocks_[t];
    const std::string s = step_name(static_cast<int>(t));
    mk << "UNTIL_" << s << " := " << format_double(c.tau) << "\n"
       << "END_" << s << " := " << format_double(c.tau_next) << "\n"
       << "KEY_TIME_" << s << " := " << format_double(c.key_time) << "\n"
       << "POSE_" << s << " := " << format_double(c.pose.x) << ","
       << format_double(c.pose.y) << "," << format_double(c.pose.yaw) << "\n";
    mk << "TERMINATED_" << s << " := " << (c.terminated ? 1 : 0) << "\n";
    mk << "SUBS_" << s << " :=";
    for (const SubClock& sub : c.subs) mk << " " << sub.sub_step;
    mk << "\n";
    for (const SubClock& sub : c.subs) {
      mk << "HARVESTED_" << s << "_" << sub.sub_step << " :=";
      for (std::size_t k = 0; k < sub.harvested.size(); ++k)
        mk << (k ? "," : " ") << format_double(sub.harvested[k].x()) << ","
           << format_double(sub.harvested[k].y());
      mk << "\n";
    }
    for (const SubClock& sub : c.subs)
      mk << "POSE_" << s << "_" << sub.sub_step
         << " := " << format_double(sub.pose.x) << ","
         << format_double(sub.pose.y) << "," << format_double(sub.pose.yaw)
         << "\n"
         << "END_" << s << "_" << sub.sub_step
         << " := " << format_double(sub.end_time) << "\n"
         << "ROUTED_" << s << "_" << sub.sub_step
         << " := " << (sub.routed ? 1 : 0) << "\n"
         << "TRANSIT_" << s << "_" << sub.sub_step
         << " := " << (sub.transit ? 1 : 0) << "\n"
         << "SKELETON_" << s << "_" << sub.sub_step
         << " := " << (sub.skeleton ? 1 : 0) << "\n"
         << "TARGET_" << s << "_" << sub.sub_step
         << " := " << format_double(sub.transit_target.x()) << ","
         << format_double(sub.transit_target.y()) << "\n"
         << "REFYAW_" << s << "_" << sub.sub_step << " :="
         << (std::isnan(sub.reference_yaw)
                 ? std::string()
                 : " " + format_double(sub.reference_yaw))
         << "\n"
         << "MODE_" << s << "_" << sub.sub_step << " := " << to_string(sub.mode)
         << "\n";
    if (t == 0)
      mk << "FIRST_PREV_TIME := " << format_double(c.first_prev_time) << "\n";
    if (t > 0)
      mk << "PREV_" << s << " := " << step_name(static_cast<int>(t) - 1)
         << "\n";
  }
  write_atomic(folder_.file("steps.mk"),
               [&](std::ostream& out) { out << mk.str(); });
  folder_.commit();
}

}  // namespace ts
