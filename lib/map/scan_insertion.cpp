#include "map/scan_insertion.h"

#include <omp.h>

#include <vector>

namespace ts {

void insert_scan(octomap::OcTree& tree, const octomap::Pointcloud& points,
                 const octomap::point3d& origin, double max_range,
                 bool lazy_eval) {
  const int n = static_cast<int>(points.size());
  const int threads = std::max(1, omp_get_max_threads());
  std::vector<octomap::KeySet> free_sets(threads), hit_sets(threads);
  std::vector<octomap::KeyRay> rays(threads);

#pragma omp parallel for schedule(static) num_threads(threads)
  for (int i = 0; i < n; ++i) {
    const int t = omp_get_thread_num();
    const octomap::point3d& p = points[i];
    octomap::KeyRay& ray = rays[t];
    // The same decisions as OccupancyOcTreeBase::computeUpdate without a
    // bounding-box limit.
    if (max_range <= 0.0 || (p - origin).norm() <= max_range) {
      if (tree.computeRayKeys(origin, p, ray))
        free_sets[t].insert(ray.begin(), ray.end());
      octomap::OcTreeKey key;
      if (tree.coordToKeyChecked(p, key)) hit_sets[t].insert(key);
    } else {
      const octomap::point3d end =
          origin + (p - origin).normalized() * static_cast<float>(max_range);
      if (tree.computeRayKeys(origin, end, ray))
        free_sets[t].insert(ray.begin(), ray.end());
    }
  }

  octomap::KeySet& hits = hit_sets[0];
  for (int t = 1; t < threads; ++t)
    hits.insert(hit_sets[t].begin(), hit_sets[t].end());
  octomap::KeySet& misses = free_sets[0];
  for (int t = 1; t < threads; ++t) {
    misses.insert(free_sets[t].begin(), free_sets[t].end());
    octomap::KeySet().swap(free_sets[t]);
  }
  // A voxel both traversed and hit counts as a hit (OctoMap's rule).
  for (const octomap::OcTreeKey& k : misses)
    if (hits.find(k) == hits.end()) tree.updateNode(k, false, lazy_eval);
  for (const octomap::OcTreeKey& k : hits) tree.updateNode(k, true, lazy_eval);
}

}  // namespace ts
