#pragma once
// The information gain of the topology graph's edges (§4.2 "Extraction and
// utility of field topology", design.md §5 info-gain): the gain of a floor
// point is the best view quality (map/view_quality.h) over the candidate
// views a robot has there; the gain of an edge is the mean of the point
// gain along it, i.e. the integral of §4.2 divided by the edge length
// l(e); its routing cost is c(e) = 1 / mean gain.
//
// Frames and units: floor frame of the map (the OctoMap's frame, +z up),
// metres, radians counter-clockwise from +x; gains in [0, 1].

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/camera.h"
#include "core/topology.h"
#include "io/robot_profile.h"
#include "map/view_quality.h"

namespace ts {

// An edge whose mean gain is below kMinEdgeGain (in particular 0) costs
// kMaxEdgeCost: JSON has no infinity, and a finite cap keeps minimum-cost
// trees well defined while making such an edge costlier than any edge with
// a measurable gain (1 / gain <= 1e6).
constexpr double kMinEdgeGain = 1e-6;
constexpr double kMaxEdgeCost = 1e6;

// c(e) = 1 / max(mean_gain, kMinEdgeGain).
double edge_cost(double mean_gain);

struct InfoGainOptions {
  // Volume and ray grid of the views (robot_height is replaced by the
  // robot profile's height unless robot_height below is > 0). The reduced
  // ray grid of info-gain defaults to 16 x 12 rays per view.
  ViewQualityOptions view;
  double robot_height = 0.0;  // metres; 0: the robot profile's height
  // Camera profile (name or path) replacing the robot's own; empty: the
  // robot's.
  std::string camera;
  double sample_spacing = 0.5;  // metres of arc length between edge samples
  int yaws = 8;                 // yaw samples all around (the base can turn)
  int heights = 1;  // eye-in-hand: camera heights across the workspace
                    // (1: its middle, 0.95 m for fetch)
  int pitches = 3;  // eye-in-hand: pitches across the workspace

  InfoGainOptions() {
    view.ray_columns = 16;
    view.ray_rows = 12;
  }
  // Throws ts::Error("--<option>", ...) for invalid values.
  void validate() const;
};

// A candidate view at a floor point: the optical centre stands above the
// point at `height` metres over the floor, looking along yaw (world) and
// pitch (+ = down).
struct GainView {
  double height = 0.0;
  double yaw = 0.0;
  double pitch = 0.0;
};

// The views of `robot` at a point, in this order: for each yaw
// 2 pi k / yaws (k = 0 .. yaws-1), for each height, for each pitch.
//  - fixed camera (turtlebot): the mount's height and pitch (the mount's
//    horizontal offset from the base centre, a few centimetres, is
//    neglected: the point's view is taken from the point itself);
//  - eye-in-hand (fetch): `heights` heights evenly spread over the
//    workspace's [min_height, max_height] (ends included; 1: the middle)
//    and likewise `pitches` pitches over [min_pitch, max_pitch]. The camera
//    stands above the point; the arm's reach (the workspace radius) is the
//    business of traj-opt, which places real camera poses.
std::vector<GainView> candidate_views(const RobotProfile& robot,
                                      const InfoGainOptions& options);

// Samples along a polyline (metres): n + 1 points evenly spaced in arc
// length, n = ceil(length / spacing) >= 1, both ends included; one point
// for a polyline of zero length.
std::vector<Eigen::Vector2d> edge_samples(
    const std::vector<Eigen::Vector2d>& polyline, double spacing);

// The mean of per-sample gains of evenly spaced samples: the trapezoidal
// rule of the integral divided by the length (end samples weigh 1/2);
// the single value for one sample; 0 for none.
double mean_edge_gain(const std::vector<double>& sample_gain);

// The gain of one floor point: the best view quality over `views` with the
// optical centre at (p, floor_z + height). `camera` needs a valid range.
double point_gain(const EntropyVolume& volume, const CameraIntrinsics& camera,
                  const std::vector<GainView>& views, const Eigen::Vector2d& p);

// point_gain of every point (same order), all views of all points scored
// in one parallel pass (best_view_qualities); deterministic. None for no
// points.
std::vector<double> point_gains(const EntropyVolume& volume,
                                const CameraIntrinsics& camera,
                                const std::vector<GainView>& views,
                                const std::vector<Eigen::Vector2d>& points);

struct InfoGainSummary {
  int edges = 0;
  int samples = 0;        // over all edges (shared end points counted each)
  int unique_points = 0;  // distinct sample positions evaluated
  int views_per_point = 0;
  double mean_gain = 0.0;        // mean over edges of their mean gain
  double max_gain = 0.0;         // largest edge mean gain
  double max_sample_gain = 0.0;  // largest point gain
  int zero_gain_edges = 0;       // mean gain < kMinEdgeGain (cost capped)
};

// Fills samples, sample_gain, mean_gain and cost of every edge of `graph`
// (replacing earlier values). Each distinct sample position is evaluated
// once, by best_view_qualities (branch and bound over its views, points in
// parallel with OpenMP), deterministic. Throws ts::Error
// for invalid spacing, no views, or an invalid camera range.
InfoGainSummary compute_info_gain(const EntropyVolume& volume,
                                  const CameraIntrinsics& camera,
                                  const std::vector<GainView>& views,
                                  double sample_spacing, TopologyGraph* graph);

// The info-gain tool in one call: reads the OctoMap (.ot/.bt) and
// topo.json, loads the robot profile (name or path) and its camera
// profile, computes the gains and writes the graph with gains to `output`
// (.json, atomic; never over an input) with provenance
// "<provenance> | <the input graph's provenance>". Returns the JSON
// summary: output, robot, camera, the InfoGainSummary fields, the volume
// (size in voxels, resolution, band) and its total_entropy (bits). No
// timings (the summary is deterministic).
std::string info_gain_file(const std::string& map_path,
                           const std::string& topo_path,
                           const std::string& output, const std::string& robot,
                           const InfoGainOptions& options,
                           const std::string& provenance);

}  // namespace ts
