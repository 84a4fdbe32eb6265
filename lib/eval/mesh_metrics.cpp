#include "eval/mesh_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>
#include <numeric>

#include "core/error.h"

namespace ts {

namespace {

// nanoflann's view of the sample points.
struct SampleCloud {
  const std::vector<Eigen::Vector3d>* points = nullptr;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const {
    return (*points)[i][static_cast<int>(d)];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<double, SampleCloud>, SampleCloud, 3,
    std::uint32_t>;

constexpr std::size_t kNeighbours = 4;

}  // namespace

struct MeshDistance::Impl {
  TriangleMesh mesh;
  SurfaceSamples samples;
  SampleCloud cloud;
  std::unique_ptr<KdTree> tree;
};

MeshDistance::MeshDistance(const TriangleMesh& mesh, double spacing)
    : impl_(std::make_unique<Impl>()) {
  impl_->mesh = mesh;
  impl_->samples = sample_surface(impl_->mesh, spacing);
  if (impl_->samples.size() > std::numeric_limits<std::uint32_t>::max())
    throw Error("", "too many surface samples; use a larger spacing");
  impl_->cloud.points = &impl_->samples.points;
  if (impl_->samples.size() > 0)
    impl_->tree = std::make_unique<KdTree>(
        3, impl_->cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
}

MeshDistance::~MeshDistance() = default;
MeshDistance::MeshDistance(MeshDistance&&) noexcept = default;
MeshDistance& MeshDistance::operator=(MeshDistance&&) noexcept = default;

const SurfaceSamples& MeshDistance::samples() const { return impl_->samples; }

double MeshDistance::distance(const Eigen::Vector3d& p) const {
  if (!impl_->tree) return std::numeric_limits<double>::infinity();
  std::uint32_t idx[kNeighbours];
  double d2[kNeighbours];
  const std::size_t found =
      impl_->tree->knnSearch(p.data(), kNeighbours, idx, d2);
  double best = std::numeric_limits<double>::infinity();
  int last_triangle = -1;
  for (std::size_t n = 0; n < found; ++n) {
    const int t = impl_->samples.triangle[idx[n]];
    if (t == last_triangle) continue;  // neighbours often share a triangle
    last_triangle = t;
    const Eigen::Vector3i& tri = impl_->mesh.triangles[t];
    const Eigen::Vector3d q = closest_point_on_triangle(
        p, impl_->mesh.vertices[tri[0]].cast<double>(),
        impl_->mesh.vertices[tri[1]].cast<double>(),
        impl_->mesh.vertices[tri[2]].cast<double>());
    best = std::min(best, (q - p).norm());
  }
  return best;
}

DistanceStats distance_stats(const SurfaceSamples& samples,
                             const std::vector<double>& distances,
                             double threshold, const std::vector<char>& keep) {
  if (distances.size() != samples.size() ||
      (!keep.empty() && keep.size() != samples.size()))
    throw Error("", "distance_stats: one distance per sample expected");
  DistanceStats s;
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (keep.empty() || keep[i]) order.push_back(i);
  s.samples = order.size();
  if (order.empty()) return s;
  double sum = 0.0, sum2 = 0.0, within = 0.0;
  for (std::size_t i : order) {
    const double w = samples.area[i], d = distances[i];
    s.area_m2 += w;
    sum += w * d;
    sum2 += w * d * d;
    if (d <= threshold) within += w;
  }
  s.mean = sum / s.area_m2;
  s.rms = std::sqrt(sum2 / s.area_m2);
  s.within = within / s.area_m2;
  // Weighted quantiles; ties broken by sample index so the order is fixed.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return distances[a] != distances[b] ? distances[a] < distances[b] : a < b;
  });
  s.max = distances[order.back()];
  auto quantile = [&](double f) {
    double acc = 0.0;
    for (std::size_t i : order) {
      acc += samples.area[i];
      if (acc >= f * s.area_m2) return distances[i];
    }
    return distances[order.back()];
  };
  s.median = quantile(0.5);
  s.p90 = quantile(0.9);
  return s;
}

void MeshCompareOptions::validate() const {
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw Error("", "mesh sample spacing must be > 0");
  if (!(threshold > 0.0) || !std::isfinite(threshold))
    throw Error("", "distance threshold must be > 0");
}

namespace {

// Distances of every sample to `target`, in parallel (one result per
// sample, so the outcome does not depend on the thread count).
std::vector<double> distances_to(const SurfaceSamples& samples,
                                 const MeshDistance& target,
                                 const std::vector<char>& keep) {
  std::vector<double> d(samples.size(), 0.0);
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(d.size()); ++i)
    if (keep.empty() || keep[i]) d[i] = target.distance(samples.points[i]);
  return d;
}

}  // namespace

MeshComparison compare_meshes(
    const TriangleMesh& reference, const TriangleMesh& reconstruction,
    const MeshCompareOptions& options,
    const std::function<bool(const Eigen::Vector3d&)>& reference_region) {
  options.validate();
  MeshComparison c;
  c.threshold = options.threshold;
  const MeshDistance to_reference(reference, options.spacing);
  const MeshDistance to_reconstruction(reconstruction, options.spacing);

  const SurfaceSamples& rec = to_reconstruction.samples();
  c.accuracy = distance_stats(rec, distances_to(rec, to_reference, {}),
                              options.threshold);

  const SurfaceSamples& ref = to_reference.samples();
  std::vector<char> keep;
  if (reference_region) {
    keep.resize(ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i)
      keep[i] = reference_region(ref.points[i]) ? 1 : 0;
  }
  c.completeness = distance_stats(
      ref, distances_to(ref, to_reconstruction, keep), options.threshold, keep);
  return c;
}

}  // namespace ts
