#include "map/floor_estimate.h"

#include <octomap/OcTree.h>
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parse.h"

namespace ts {

namespace {

constexpr double kPi = 3.14159265358979323846;

// A plane through `centroid` with unit normal `normal` (z > 0).
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double distance(const Eigen::Vector3d& p) const {
    return normal.dot(p - centroid);
  }
};

// Least-squares plane of points[idx]: through their centroid, normal along
// the smallest principal axis, oriented up.
Plane fit_plane(const std::vector<Eigen::Vector3d>& points,
                const std::vector<int>& idx) {
  Plane plane;
  for (int i : idx) plane.centroid += points[i];
  plane.centroid /= static_cast<double>(idx.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : idx) {
    const Eigen::Vector3d d = points[i] - plane.centroid;
    cov += d * d.transpose();
  }
  // Eigenvalues in increasing order: column 0 is the normal.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  plane.normal = eig.eigenvectors().col(0).normalized();
  if (plane.normal.z() < 0) plane.normal = -plane.normal;
  return plane;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const std::size_t k = static_cast<std::size_t>(
      std::floor(p * static_cast<double>(v.size() - 1) + 0.5));
  return v[std::min(k, v.size() - 1)];
}

// One horizontal plane of the RANSAC search: its inliers (indices into the
// full point list) and the height at their centroid.
struct Found {
  std::vector<int> inliers;
  double height = 0.0;
  double area = 0.0;  // m^2 of distinct xy cells
  bool surface = false;
};

// Step 3 of the header: the xy cells (voxel squares) the inliers cover, how
// much of their bounding box they fill and its shorter side.
void judge_surface(const std::vector<Eigen::Vector3d>& points, double res,
                   const FloorEstimateOptions& o, Found& f) {
  std::vector<std::pair<long, long>> cells;
  cells.reserve(f.inliers.size());
  for (int i : f.inliers)
    cells.emplace_back(static_cast<long>(std::floor(points[i].x() / res)),
                       static_cast<long>(std::floor(points[i].y() / res)));
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  long i0 = cells.front().first, i1 = i0, j0 = cells.front().second, j1 = j0;
  for (const auto& [i, j] : cells) {
    i0 = std::min(i0, i);
    i1 = std::max(i1, i);
    j0 = std::min(j0, j);
    j1 = std::max(j1, j);
  }
  const double box = static_cast<double>(i1 - i0 + 1) * (j1 - j0 + 1);
  const double shorter = std::min(i1 - i0 + 1, j1 - j0 + 1) * res;
  f.area = static_cast<double>(cells.size()) * res * res;
  f.surface = f.area >= o.min_area_m2 &&
              static_cast<double>(cells.size()) >= o.min_fill * box &&
              shorter >= o.min_side;
}

// The inliers `idx` of `plane` that lie in open-floor columns: a column (xy
// voxel square) where some point rises above the band, up to kRise above it,
// holds the foot of a wall or of furniture, whose lowest voxels are obstacles
// standing on the floor rather than floor; fitting or measuring them would
// tilt the plane towards the walls and inflate the spread. Falls back to
// all of `idx` when fewer than `min_points` remain.
constexpr double kRise = 0.3;  // metres above the band
std::vector<int> open_floor(const std::vector<Eigen::Vector3d>& points,
                            const std::vector<int>& idx, const Plane& plane,
                            double band, double res, std::size_t min_points) {
  auto column = [res](const Eigen::Vector3d& p) {
    return std::make_pair(static_cast<long>(std::floor(p.x() / res)),
                          static_cast<long>(std::floor(p.y() / res)));
  };
  std::vector<std::pair<long, long>> raised;
  for (const Eigen::Vector3d& p : points) {
    const double d = plane.distance(p);
    if (d > band && d <= band + kRise) raised.push_back(column(p));
  }
  std::sort(raised.begin(), raised.end());
  std::vector<int> open;
  for (int i : idx)
    if (!std::binary_search(raised.begin(), raised.end(), column(points[i])))
      open.push_back(i);
  return open.size() >= min_points ? open : idx;
}

}  // namespace

void FloorEstimateOptions::validate() const {
  if (!(max_tilt_deg > 0.0 && max_tilt_deg < 45.0))
    throw Error("--floor-max-tilt", "must be in (0, 45) degrees");
  if (!(distance_threshold >= 0.0) || !std::isfinite(distance_threshold))
    throw Error("--floor-band", "must be a finite number >= 0 (metres)");
  if (max_planes < 1) throw Error("--floor", "max_planes must be >= 1");
  if (max_iterations < 1) throw Error("--floor", "max_iterations must be >= 1");
  if (min_inliers < 3) throw Error("--floor", "min_inliers must be >= 3");
  if (!(min_area_m2 >= 0.0) || !(min_fill >= 0.0 && min_fill <= 1.0) ||
      !(min_side >= 0.0))
    throw Error("--floor",
                "min_area_m2, min_side must be >= 0 and min_fill "
                "in [0, 1]");
  if (!(large_fraction > 0.0 && large_fraction <= 1.0))
    throw Error("--floor", "large_fraction must be in (0, 1]");
}

double FloorEstimate::suggested_epsilon(double default_epsilon) const {
  // Rounded to micrometres so that 0.1 + 0.05 reads 0.15 in the summaries.
  return std::max(default_epsilon,
                  std::round((spread + resolution) * 1e6) / 1e6);
}

std::vector<Eigen::Vector3d> occupied_voxel_centres(
    const octomap::OcTree& tree) {
  std::vector<Eigen::Vector3d> points;
  const double res = tree.getResolution();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const octomap::OcTreeKey key = it.getKey();
    const unsigned depth = it.getDepth();
    const Eigen::Vector3d c(tree.keyToCoord(key[0], depth),
                            tree.keyToCoord(key[1], depth),
                            tree.keyToCoord(key[2], depth));
    // A pruned leaf covers n^3 finest voxels.
    const int n = static_cast<int>(std::lround(it.getSize() / res));
    const Eigen::Vector3d lo = c - Eigen::Vector3d::Constant(0.5 * n * res);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          points.emplace_back(lo.x() + (i + 0.5) * res,
                              lo.y() + (j + 0.5) * res,
                              lo.z() + (k + 0.5) * res);
  }
  return points;
}

FloorEstimate estimate_floor(const std::vector<Eigen::Vector3d>& points,
                             double resolution,
                             const FloorEstimateOptions& options,
                             const std::string& source) {
  options.validate();
  // PCL reports degenerate samples on stderr; a tool's stderr carries only
  // its own messages.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  if (!(resolution > 0.0))
    throw Error(source, "the voxel resolution must be > 0");
  const double band = options.distance_threshold > 0.0
                          ? options.distance_threshold
                          : 2.0 * resolution;
  FloorEstimate est;
  est.points = points.size();
  est.resolution = resolution;

  // The candidate cloud shrinks as planes are found; `index` maps its
  // points back to `points`.
  std::vector<int> index(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    index[k] = static_cast<int>(k);
  std::vector<Found> planes;
  while (static_cast<int>(planes.size()) < options.max_planes &&
         index.size() >= options.min_inliers) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(
        new pcl::PointCloud<pcl::PointXYZ>);
    cloud->reserve(index.size());
    for (int i : index)
      cloud->push_back(pcl::PointXYZ(static_cast<float>(points[i].x()),
                                     static_cast<float>(points[i].y()),
                                     static_cast<float>(points[i].z())));
    // random = false: PCL seeds its generator with a fixed value.
    pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ>::Ptr model(
        new pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ>(cloud,
                                                                       false));
    model->setAxis(Eigen::Vector3f::UnitZ());
    model->setEpsAngle(options.max_tilt_deg * kPi / 180.0);
    pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, band);
    ransac.setMaxIterations(options.max_iterations);
    ransac.setNumberOfThreads(1);  // the same result on every run
    if (!ransac.computeModel()) break;
    pcl::Indices in;
    ransac.getInliers(in);
    if (in.size() < options.min_inliers) break;
    Found f;
    std::vector<bool> taken(index.size(), false);
    double z = 0.0;
    for (int k : in) {
      taken[static_cast<std::size_t>(k)] = true;
      f.inliers.push_back(index[static_cast<std::size_t>(k)]);
      z += points[index[static_cast<std::size_t>(k)]].z();
    }
    f.height = z / static_cast<double>(in.size());
    judge_surface(points, resolution, options, f);
    std::vector<int> rest;
    for (std::size_t k = 0; k < index.size(); ++k)
      if (!taken[k]) rest.push_back(index[k]);
    index.swap(rest);
    planes.push_back(std::move(f));
  }
  double largest = 0.0;
  for (const Found& f : planes) {
    if (!f.surface) continue;
    largest = std::max(largest, f.area);
    ++est.planes;
  }
  if (est.planes == 0)
    throw Error(source,
                "no floor found: no near-horizontal surface (tilt <= " +
                    format_double(options.max_tilt_deg) + " deg, at least " +
                    format_double(options.min_area_m2) + " m^2) among the " +
                    std::to_string(points.size()) +
                    " occupied voxels; give the floor height (--floor-z)");
  const Found* floor = nullptr;
  for (const Found& f : planes)
    if (f.surface && f.area >= options.large_fraction * largest &&
        (!floor || f.height < floor->height))
      floor = &f;
  est.area_m2 = floor->area;

  // Refit by least squares on the open-floor inliers, re-select the
  // inliers within the band among all points, refit once more.
  Plane plane = fit_plane(points, floor->inliers);
  std::vector<int> open = open_floor(points, floor->inliers, plane, band,
                                     resolution, options.min_inliers);
  plane = fit_plane(points, open);
  std::vector<int> inliers;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (std::abs(plane.distance(points[k])) <= band)
      inliers.push_back(static_cast<int>(k));
  open =
      open_floor(points, inliers, plane, band, resolution, options.min_inliers);
  plane = fit_plane(points, open);

  std::vector<double> heights;
  double sum_sq = 0.0;
  for (int i : open) {
    heights.push_back(points[i].z());
    const double d = plane.distance(points[i]);
    sum_sq += d * d;
  }
  est.normal = plane.normal;
  est.centroid = plane.centroid;
  est.tilt_deg =
      std::acos(std::clamp(plane.normal.z(), -1.0, 1.0)) * 180.0 / kPi;
  est.plane_z = plane.centroid.z();
  est.inliers = inliers.size();
  est.residual_rms = std::sqrt(sum_sq / static_cast<double>(open.size()));
  const double lo = percentile(heights, 0.02), hi = percentile(heights, 0.98);
  est.floor_z = lo - 0.5 * resolution;
  est.spread = hi - lo;
  return est;
}

FloorEstimate estimate_floor(const octomap::OcTree& tree,
                             const FloorEstimateOptions& options,
                             const std::string& source) {
  return estimate_floor(occupied_voxel_centres(tree), tree.getResolution(),
                        options, source);
}

}  // namespace ts
