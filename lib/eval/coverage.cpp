#include "eval/coverage.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include "core/error.h"
#include "core/parse.h"
#include "eval/surface_samples.h"

namespace ts {

namespace {

// OctoMap's keys are the lattice indices shifted by 2^15.
constexpr int kKeyOffset = 32768;

// Layers k whose centre (k + 1/2) r lies in (epsilon, robot_height].
void band_layers(const SurfaceVoxelOptions& o, int* k_lo, int* k_hi) {
  const double r = o.resolution;
  *k_lo = static_cast<int>(std::floor(o.epsilon / r - 0.5)) + 1;
  while ((*k_lo - 0.5) * r > o.epsilon) --*k_lo;  // guard rounding
  while ((*k_lo + 0.5) * r <= o.epsilon) ++*k_lo;
  *k_hi = static_cast<int>(std::floor(o.robot_height / r - 0.5));
  while ((*k_hi + 1.5) * r <= o.robot_height) ++*k_hi;
  while ((*k_hi + 0.5) * r > o.robot_height) --*k_hi;
}

}  // namespace

void SurfaceVoxelOptions::validate() const {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw Error("", "surface voxel resolution must be > 0");
  if (!std::isfinite(epsilon) || !std::isfinite(robot_height) ||
      epsilon < 0.0 || epsilon >= robot_height)
    throw Error("", "need 0 <= epsilon < robot_height, got epsilon " +
                        format_double(epsilon) + ", robot_height " +
                        format_double(robot_height));
  if (!start.allFinite()) throw Error("", "start position must be finite");
  int lo = 0, hi = 0;
  band_layers(*this, &lo, &hi);
  if (hi < lo)
    throw Error("", "the band (epsilon, robot_height] holds no voxel centre");
}

GroundTruthSurface ground_truth_surface(const TriangleMesh& mesh,
                                        const SurfaceVoxelOptions& options) {
  options.validate();
  if (mesh.triangles.empty()) throw Error("", "the scene mesh is empty");
  const double r = options.resolution;
  int k_lo = 0, k_hi = 0;
  band_layers(options, &k_lo, &k_hi);
  const double z_lo = k_lo * r, z_hi = (k_hi + 1) * r;
  // Lattice box: the mesh's x-y bounding box plus one voxel on each side.
  Eigen::Vector3f lo = mesh.vertices.at(mesh.triangles[0][0]);
  Eigen::Vector3f hi = lo;
  for (const Eigen::Vector3f& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const int i0 = static_cast<int>(std::floor(lo.x() / r)) - 1;
  const int j0 = static_cast<int>(std::floor(lo.y() / r)) - 1;
  const int nx = static_cast<int>(std::floor(hi.x() / r)) + 2 - i0;
  const int ny = static_cast<int>(std::floor(hi.y() / r)) + 2 - j0;
  const int nz = k_hi - k_lo + 1;
  const std::size_t cells = std::size_t(nx) * ny * nz;
  if (cells > std::size_t(2000) * 1000 * 1000)
    throw Error("", "the scene is too large for the surface voxel grid");
  auto index = [&](int i, int j, int k) {
    return (std::size_t(k) * ny + j) * nx + i;
  };
  // 0 free, 1 surface, 2 free and reached by the flood.
  std::vector<std::uint8_t> grid(cells, 0);
  // Bin the mesh samples (r / 3 apart) of the triangles reaching the band.
  for_each_surface_sample(
      mesh, r / 3.0,
      [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b,
          const Eigen::Vector3d& c) {
        return std::max({a.z(), b.z(), c.z()}) >= z_lo &&
               std::min({a.z(), b.z(), c.z()}) < z_hi;
      },
      [&](const Eigen::Vector3d& p, int, double) {
        const int k = static_cast<int>(std::floor(p.z() / r)) - k_lo;
        if (k < 0 || k >= nz) return;
        const int i = static_cast<int>(std::floor(p.x() / r)) - i0;
        const int j = static_cast<int>(std::floor(p.y() / r)) - j0;
        grid[index(i, j, k)] = 1;
      });

  // Flood from the start column: the middle layer first, then outwards.
  const int si = static_cast<int>(std::floor(options.start.x() / r)) - i0;
  const int sj = static_cast<int>(std::floor(options.start.y() / r)) - j0;
  if (si < 1 || sj < 1 || si >= nx - 1 || sj >= ny - 1)
    throw Error("", "the start position (" + format_double(options.start.x()) +
                        ", " + format_double(options.start.y()) +
                        ") lies outside the scene mesh");
  int seed = -1;
  for (int d = 0; d < nz && seed < 0; ++d)
    for (int k : {nz / 2 - d, nz / 2 + d})
      if (seed < 0 && k >= 0 && k < nz && grid[index(si, sj, k)] == 0) seed = k;
  if (seed < 0)
    throw Error("",
                "no free voxel above the start position below the robot "
                "height");
  std::vector<std::size_t> queue{index(si, sj, seed)};
  grid[queue[0]] = 2;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const std::size_t c = queue[q];
    const int i = static_cast<int>(c % nx);
    const int j = static_cast<int>((c / nx) % ny);
    const int k = static_cast<int>(c / (std::size_t(nx) * ny));
    const int nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k},
                          {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
    for (const auto& n : nb) {
      if (n[0] < 0 || n[1] < 0 || n[2] < 0 || n[0] >= nx || n[1] >= ny ||
          n[2] >= nz)
        continue;
      const std::size_t m = index(n[0], n[1], n[2]);
      if (grid[m] != 0) continue;
      grid[m] = 2;
      queue.push_back(m);
    }
  }

  GroundTruthSurface truth;
  truth.resolution = r;
  truth.free_voxels_reached = queue.size();
  // Lattice order (k, j, i) sorted afterwards into (i, j, k) order.
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (grid[index(i, j, k)] != 1) continue;
        ++truth.surface_voxels_in_band;
        const bool touches_free =
            (i > 0 && grid[index(i - 1, j, k)] == 2) ||
            (i + 1 < nx && grid[index(i + 1, j, k)] == 2) ||
            (j > 0 && grid[index(i, j - 1, k)] == 2) ||
            (j + 1 < ny && grid[index(i, j + 1, k)] == 2) ||
            (k > 0 && grid[index(i, j, k - 1)] == 2) ||
            (k + 1 < nz && grid[index(i, j, k + 1)] == 2);
        if (touches_free) truth.voxels.emplace_back(i + i0, j + j0, k + k_lo);
      }
  std::sort(truth.voxels.begin(), truth.voxels.end(),
            [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
              return std::lexicographical_compare(a.data(), a.data() + 3,
                                                  b.data(), b.data() + 3);
            });
  return truth;
}

CoverageCount surface_coverage(const octomap::OcTree& map,
                               const GroundTruthSurface& truth, int tolerance) {
  if (tolerance < 0) throw Error("", "coverage tolerance must be >= 0");
  if (std::abs(map.getResolution() - truth.resolution) > 1e-9)
    throw Error("", "the map's resolution " +
                        format_double(map.getResolution()) +
                        " m differs from the ground truth's " +
                        format_double(truth.resolution) + " m");
  const std::size_t n = truth.voxels.size();
  std::vector<std::uint8_t> seen(n, 0);
  auto occupied = [&](int i, int j, int k) {
    const int a = i + kKeyOffset, b = j + kKeyOffset, c = k + kKeyOffset;
    if (a < 0 || b < 0 || c < 0 || a > 65535 || b > 65535 || c > 65535)
      return false;
    const octomap::OcTreeNode* node = map.search(octomap::OcTreeKey(a, b, c));
    return node != nullptr && map.isNodeOccupied(node);
  };
  // Per-voxel flags, then a serial count: the same answer on any number of
  // threads (OcTree::search is read-only).
#pragma omp parallel for schedule(dynamic, 256)
  for (std::ptrdiff_t q = 0; q < static_cast<std::ptrdiff_t>(n); ++q) {
    const Eigen::Vector3i& v = truth.voxels[q];
    if (occupied(v.x(), v.y(), v.z())) {
      seen[q] = 1;
      continue;
    }
    for (int dk = -tolerance; dk <= tolerance && !seen[q]; ++dk)
      for (int dj = -tolerance; dj <= tolerance && !seen[q]; ++dj)
        for (int di = -tolerance; di <= tolerance && !seen[q]; ++di)
          if ((di || dj || dk) && occupied(v.x() + di, v.y() + dj, v.z() + dk))
            seen[q] = 1;
  }
  CoverageCount count;
  count.total = n;
  for (std::uint8_t s : seen) count.observed += s;
  return count;
}

}  // namespace ts
