#pragma once
// Reconstruction accuracy and completeness of a fused mesh against the
// scene mesh (§7.1 reconstruction quality; DESIGN.md §6).
//
//  - accuracy: for area-uniform samples of the reconstruction
//    (surface_samples.h), the distance to the reference surface: how far
//    the reconstruction is from the truth;
//  - completeness: for samples of the reference (optionally only those in
//    a region, e.g. the ground-truth surface voxels of coverage.h), the
//    distance to the reconstruction: how much of the truth it covers.
// Each direction reports the area-weighted mean, RMS, median, 90th
// percentile and maximum distance and the fraction of the area within a
// threshold (5 cm by default).
//
// Point-to-surface distance: a k-d tree (nanoflann) over the target mesh's
// samples gives the 4 nearest samples; the distance is the exact
// point-to-triangle distance minimised over the triangles owning them. It
// is never more than the nearest sample's distance and equals the true
// point-to-mesh distance whenever the nearest triangle owns one of those 4
// samples (always, on meshes sampled finer than their features).

#include <Eigen/Core>
#include <functional>
#include <memory>

#include "core/mesh.h"
#include "eval/surface_samples.h"

namespace ts {

// Exact-refined distances to one mesh (described above).
class MeshDistance {
 public:
  // `spacing`: sample spacing on `mesh`, metres (> 0). The mesh is copied.
  MeshDistance(const TriangleMesh& mesh, double spacing);
  ~MeshDistance();
  MeshDistance(MeshDistance&&) noexcept;
  MeshDistance& operator=(MeshDistance&&) noexcept;

  // Metres from `p` to the mesh; +inf for a mesh without triangles.
  // Thread-safe.
  double distance(const Eigen::Vector3d& p) const;
  // The samples of the mesh the k-d tree holds.
  const SurfaceSamples& samples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct DistanceStats {
  std::size_t samples = 0;
  double area_m2 = 0.0;  // area the samples stand for
  double mean = 0.0, rms = 0.0, median = 0.0, p90 = 0.0, max = 0.0;  // m
  double within = 0.0;  // area fraction with distance <= threshold
};

// Area-weighted statistics of `distances` (one per sample of `samples`,
// whose `area` are the weights), keeping samples where `keep` is empty or
// true. Quantiles are weighted: the smallest distance whose cumulated
// weight reaches the fraction.
DistanceStats distance_stats(const SurfaceSamples& samples,
                             const std::vector<double>& distances,
                             double threshold,
                             const std::vector<char>& keep = {});

struct MeshCompareOptions {
  // Sample spacing on both meshes, metres. 3 cm: a marching-cubes mesh of
  // 2 cm voxels (edges up to 2.8 cm) gets one sample per triangle and a
  // medium scene's mesh about a million; the distances themselves are
  // exact point-to-triangle ones, so the spacing only sets how finely the
  // area is weighed.
  double spacing = 0.03;
  double threshold = 0.05;  // "within" distance, metres
  void validate() const;    // both > 0 and finite, else ts::Error("", ...)
};

struct MeshComparison {
  double threshold = 0.05;
  DistanceStats accuracy;      // reconstruction -> reference
  DistanceStats completeness;  // reference (region) -> reconstruction
};

// Both directions. `reference_region`, when given, selects the reference
// samples completeness is measured over. An empty reconstruction gives no
// accuracy samples and completeness 0 within (infinite distances are
// reported as max = +inf).
MeshComparison compare_meshes(
    const TriangleMesh& reference, const TriangleMesh& reconstruction,
    const MeshCompareOptions& options,
    const std::function<bool(const Eigen::Vector3d&)>& reference_region = {});

}  // namespace ts
