#include "eval/icp_rmse.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>

#include <omp.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/error.h"

namespace ts {

void IcpOptions::validate() const {
  if (frames < 1) throw Error("--icp-frames", "must be >= 1");
  if (pixel_stride < 1) throw Error("--icp-stride", "must be >= 1");
  if (!(max_correspondence > 0.0) || !std::isfinite(max_correspondence))
    throw Error("--icp-max-distance", "must be > 0");
  if (max_iterations < 1) throw Error("--icp-iterations", "must be >= 1");
}

IcpResult frame_to_model_icp(const ScanLog& log, const TriangleMesh& model,
                             const IcpOptions& options) {
  options.validate();
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  if (model.vertices.empty())
    throw Error(log.folder(), "the model mesh has no vertices for ICP");
  std::vector<std::size_t> posed;
  for (std::size_t i = 0; i < log.entries().size(); ++i)
    if (log.entries()[i].has_pose) posed.push_back(i);
  if (posed.empty()) throw Error(log.folder(), "no frame with a pose");
  std::vector<std::size_t> chosen;
  const std::size_t want = static_cast<std::size_t>(options.frames);
  if (posed.size() <= want) {
    chosen = posed;
  } else if (want == 1) {
    chosen = {posed[0]};
  } else {
    for (std::size_t q = 0; q < want; ++q)
      chosen.push_back(posed[q * (posed.size() - 1) / (want - 1)]);
  }

  Cloud::Ptr target(new Cloud);
  target->reserve(model.vertices.size());
  for (const Eigen::Vector3f& v : model.vertices)
    target->push_back(pcl::PointXYZ(v.x(), v.y(), v.z()));
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(
      new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(target);

  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setInputTarget(target);
  icp.setSearchMethodTarget(tree, true);  // one tree for every frame
  icp.setMaxCorrespondenceDistance(options.max_correspondence);
  icp.setMaximumIterations(options.max_iterations);
  icp.setTransformationEpsilon(1e-8);
  icp.setEuclideanFitnessEpsilon(1e-8);

  const double max_range =
      log.has_intrinsics() ? log.intrinsics().max_range : 0.0;
  const double max_d2 = options.max_correspondence * options.max_correspondence;
  // PCL opens small OpenMP regions inside every ICP iteration; on a busy
  // machine their hand-offs cost more than the work, so ICP runs on one
  // thread (the thread count is restored on every exit path).
  struct SerialScope {
    int saved = omp_get_max_threads();
    SerialScope() { omp_set_num_threads(1); }
    ~SerialScope() { omp_set_num_threads(saved); }
  } serial;
  IcpResult r;
  double sum_rmse = 0.0, sum_inliers = 0.0, sum_t = 0.0, sum_r = 0.0;
  for (std::size_t index : chosen) {
    const ScanEntry& e = log.entries()[index];
    const std::vector<Eigen::Vector3f> pts =
        log.load_points(index, options.pixel_stride);
    const Eigen::Isometry3f pose = e.camera_to_world.isometry().cast<float>();
    Cloud::Ptr source(new Cloud);
    for (const Eigen::Vector3f& p : pts) {
      if (max_range > 0.0 && p.z() > max_range) continue;
      const Eigen::Vector3f w = pose * p;
      source->push_back(pcl::PointXYZ(w.x(), w.y(), w.z()));
    }
    if (source->empty()) continue;  // nothing seen: no registration
    icp.setInputSource(source);
    Cloud aligned;
    icp.align(aligned);
    const Eigen::Matrix4f T = icp.getFinalTransformation();
    // Inlier RMSE of the aligned frame against the model.
    std::vector<int> nn(1);
    std::vector<float> d2(1);
    double sum2 = 0.0;
    std::size_t inliers = 0;
    for (const pcl::PointXYZ& p : aligned.points) {
      if (tree->nearestKSearch(p, 1, nn, d2) < 1) continue;
      if (d2[0] > max_d2) continue;
      sum2 += d2[0];
      ++inliers;
    }
    const double rmse = inliers ? std::sqrt(sum2 / inliers) : 0.0;
    ++r.frames;
    sum_rmse += rmse;
    r.max_rmse = std::max(r.max_rmse, rmse);
    sum_inliers += double(inliers) / aligned.size();
    sum_t += T.block<3, 1>(0, 3).cast<double>().norm();
    const Eigen::AngleAxisd aa(T.block<3, 3>(0, 0).cast<double>());
    sum_r += std::abs(aa.angle()) * 180.0 / M_PI;
  }
  if (r.frames > 0) {
    r.mean_rmse = sum_rmse / r.frames;
    r.mean_inlier_fraction = sum_inliers / r.frames;
    r.mean_translation = sum_t / r.frames;
    r.mean_rotation_deg = sum_r / r.frames;
  }
  return r;
}

}  // namespace ts
