// TSDF fusion and coverage for the explore loop (explore_stages.h).

#include <octomap/OcTree.h>

#include "eval/coverage.h"
#include "explore/explore_stages.h"
#include "io/mesh.h"
#include "recon/tsdf_fusion.h"

namespace ts {

struct MeasureState {
  GroundTruthSurface truth;
  std::unique_ptr<TsdfFusion> tsdf;
};

std::shared_ptr<MeasureState> make_measure_state(
    const TriangleMesh& mesh, const Pose2D& start, double resolution,
    double epsilon, double robot_height, const TsdfOptions& tsdf) {
  auto s = std::make_shared<MeasureState>();
  SurfaceVoxelOptions o;
  o.resolution = resolution;
  o.epsilon = epsilon;
  o.robot_height = robot_height;
  o.start = start.position();
  s->truth = ground_truth_surface(mesh, o);
  s->tsdf = std::make_unique<TsdfFusion>(tsdf);
  return s;
}

void integrate_frame(MeasureState& s, const DepthImage& depth,
                     const CameraIntrinsics& intrinsics,
                     const Pose3D& camera_to_world) {
  s.tsdf->integrate(depth, intrinsics, camera_to_world);
}

CoverageRates coverage(const MeasureState& s, const octomap::OcTree& tree) {
  return surface_coverage(tree, s.truth);
}

void write_fused_mesh(const MeasureState& s, const std::string& path,
                      const std::string& provenance) {
  write_mesh(path, s.tsdf->extract_mesh(), "provenance: " + provenance);
}

}  // namespace ts
