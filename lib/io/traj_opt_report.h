#pragma once
// The report of traj-opt (docs/formats.md "Camera trajectory reports"): one
// JSON object tagged "format": "tensorscan-traj-opt-report", "version": 1,
// with the energy terms of eq. 8 for the selected views, the view chosen at
// every path sample, whether the speed limits had to be relaxed, and what
// the continuous trajectory measured at its output rate. Positions in
// metres (floor frame), angles in degrees in the file (radians here),
// times in seconds.

#include <Eigen/Core>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "core/pose.h"

namespace ts {

constexpr const char* kTrajOptReportFormatTag = "tensorscan-traj-opt-report";

// One path sample of the discrete selection (§5.2).
struct TrajOptReportSample {
  double time = 0.0;   // seconds
  Pose2D base;         // the robot base at that time
  int candidates = 0;  // free candidate views
  int excluded = 0;    // pattern positions inside occupied voxels
  int chosen = -1;     // index of the selected candidate
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // selected, world
  double yaw = 0.0, pitch = 0.0;                       // selected, radians
  double quality = 0.0;                                // its view quality V
  double best_quality = 0.0;  // the best V among the sample's candidates
  bool look_at = false;       // the look-first rule set its viewing angle
};

struct TrajOptReport {
  std::string path, map, events, output;  // as given (events may be empty)
  std::string provenance;
  std::string robot, camera;  // profile names
  // "optimised" (eye-in-hand, eq. 8) or "fixed" (base pose composed with
  // the mount; nothing below the output part is filled).
  std::string mode;
  std::string
      reason;  // why this mode (e.g. "robot profile turtlebot is fixed")
  // Parameters (unit in the key), e.g. ("omega_l_per_m2", 10).
  std::vector<std::pair<std::string, double>> parameters;
  double sample_dt = 0.0;  // seconds between path samples
  // Energy terms of the selected chain (view_selection.h SelectionTerms).
  double quality_sum = 0.0, linear = 0.0, angular = 0.0, energy = 0.0;
  // Relaxation: relaxed = no chain met (v_m, a_m); both were then
  // multiplied by the smallest factor leaving a feasible chain.
  bool relaxed = false;
  double relaxation = 1.0;
  double max_speed = 0.0, max_angular_speed = 0.0;  // limits used (m/s, rad/s)
  int look_at_events = 0;  // enters_unknown events read
  std::vector<TrajOptReportSample> samples;
  // The output trajectory, measured between consecutive output poses.
  double rate = 0.0;  // Hz
  int frames = 0;
  double measured_max_speed = 0.0;          // m/s
  double measured_max_angular_speed = 0.0;  // rad/s
  int speed_violations = 0;  // output steps above the limits used
  // Segments whose Hermite tangents / RMF orientations had to be blended
  // towards the straight line / geodesic to meet the limits.
  int reduced_position_segments = 0, reduced_orientation_segments = 0;
  int projected_frames = 0;     // output positions moved back into Psi
  double max_projection = 0.0;  // metres, the largest such move
};

// Writes the report as one JSON object, keys in a fixed order, one
// top-level key per line and one sample per line, so equal reports give
// equal bytes. Throws ts::Error("", ...) for a non-finite number.
void write_traj_opt_report(std::ostream& out, const TrajOptReport& report);
// Atomic write to `path`.
void write_traj_opt_report(const std::string& path,
                           const TrajOptReport& report);

}  // namespace ts
