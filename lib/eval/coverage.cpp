#include "eval/coverage.h"

#include <octomap/OcTree.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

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

// The 13 lattice directions up to sign, in the order of the tie rule.
constexpr int kSteps[13][3] = {{1, 0, 0},  {0, 1, 0}, {0, 0, 1},  {1, 1, 0},
                               {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1},
                               {0, 1, -1}, {1, 1, 1}, {1, 1, -1}, {1, -1, 1},
                               {1, -1, -1}};

// Area-weighted scatter sum_i a_i n_i n_i^T of one voxel's samples (upper
// triangle: xx, xy, xz, yy, yz, zz).
using Scatter = std::array<double, 6>;

// The principal eigenvector of a scatter, signed by the rule of coverage.h.
Eigen::Vector3d normal_axis(const Scatter& s) {
  Eigen::Matrix3d m;
  m << s[0], s[1], s[2], s[1], s[3], s[4], s[2], s[4], s[5];
  // computeDirect: closed form for 3x3, ample for unit-normal scatters.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(m);
  Eigen::Vector3d n = eig.eigenvectors().col(2).normalized();  // largest
  int big = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(n[c]) > std::abs(n[big])) big = c;
  return n[big] < 0.0 ? Eigen::Vector3d(-n) : n;
}

}  // namespace

Eigen::Vector3i normal_lattice_step(const Eigen::Vector3d& axis) {
  int best = 0;
  double best_cos = -1.0;
  for (int q = 0; q < 13; ++q) {
    const Eigen::Vector3d d(kSteps[q][0], kSteps[q][1], kSteps[q][2]);
    const double c = std::abs(axis.dot(d)) / d.norm();
    if (c > best_cos) {
      best_cos = c;
      best = q;
    }
  }
  return Eigen::Vector3i(kSteps[best][0], kSteps[best][1], kSteps[best][2]);
}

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
  // Bin the mesh samples (r / 3 apart) of the triangles reaching the band,
  // summing each surface cell's normal scatter (slot per cell; consecutive
  // samples mostly share a cell and a triangle, so the last is cached).
  std::unordered_map<std::size_t, std::uint32_t> slot_of;
  std::vector<Scatter> scatter;
  std::size_t last_cell = cells;
  std::uint32_t last_slot = 0;
  int last_triangle = -1;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for_each_surface_sample(
      mesh, r / 3.0,
      [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b,
          const Eigen::Vector3d& c) {
        return std::max({a.z(), b.z(), c.z()}) >= z_lo &&
               std::min({a.z(), b.z(), c.z()}) < z_hi;
      },
      [&](const Eigen::Vector3d& p, int triangle, double area) {
        const int k = static_cast<int>(std::floor(p.z() / r)) - k_lo;
        if (k < 0 || k >= nz) return;
        const int i = static_cast<int>(std::floor(p.x() / r)) - i0;
        const int j = static_cast<int>(std::floor(p.y() / r)) - j0;
        const std::size_t cell = index(i, j, k);
        grid[cell] = 1;
        if (cell != last_cell) {
          const auto [it, added] =
              slot_of.emplace(cell, static_cast<std::uint32_t>(scatter.size()));
          if (added) scatter.push_back(Scatter{});
          last_cell = cell;
          last_slot = it->second;
        }
        if (triangle != last_triangle) {
          const Eigen::Vector3i& t = mesh.triangles[triangle];
          const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
          n = (mesh.vertices[t[1]].cast<double>() - a)
                  .cross(mesh.vertices[t[2]].cast<double>() - a)
                  .normalized();
          last_triangle = triangle;
        }
        Scatter& m = scatter[last_slot];
        m[0] += area * n.x() * n.x();
        m[1] += area * n.x() * n.y();
        m[2] += area * n.x() * n.z();
        m[3] += area * n.y() * n.y();
        m[4] += area * n.y() * n.z();
        m[5] += area * n.z() * n.z();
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
  std::vector<Eigen::Vector3i> voxels;
  std::vector<Eigen::Vector3f> normals;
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
        if (!touches_free) continue;
        voxels.emplace_back(i + i0, j + j0, k + k_lo);
        normals.push_back(
            normal_axis(scatter[slot_of.at(index(i, j, k))]).cast<float>());
      }
  std::vector<std::size_t> order(voxels.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::lexicographical_compare(voxels[a].data(), voxels[a].data() + 3,
                                        voxels[b].data(), voxels[b].data() + 3);
  });
  truth.voxels.reserve(order.size());
  truth.normals.reserve(order.size());
  truth.normal_steps.reserve(order.size());
  for (std::size_t q : order) {
    truth.voxels.push_back(voxels[q]);
    truth.normals.push_back(normals[q]);
    truth.normal_steps.push_back(
        normal_lattice_step(normals[q].cast<double>()));
  }
  return truth;
}

std::vector<VoxelState> coverage_states(const octomap::OcTree& map,
                                        const GroundTruthSurface& truth) {
  if (std::abs(map.getResolution() - truth.resolution) > 1e-9)
    throw Error("", "the map's resolution " +
                        format_double(map.getResolution()) +
                        " m differs from the ground truth's " +
                        format_double(truth.resolution) + " m");
  const std::size_t n = truth.voxels.size();
  if (truth.normal_steps.size() != n)
    throw Error("", "the ground-truth surface has no normal steps");
  // The leaf holding lattice voxel v, or nullptr (unknown or off the tree).
  auto leaf = [&](const Eigen::Vector3i& v) -> const octomap::OcTreeNode* {
    const int a = v.x() + kKeyOffset, b = v.y() + kKeyOffset,
              c = v.z() + kKeyOffset;
    if (a < 0 || b < 0 || c < 0 || a > 65535 || b > 65535 || c > 65535)
      return nullptr;
    return map.search(octomap::OcTreeKey(a, b, c));
  };
  auto occupied = [&](const Eigen::Vector3i& v) {
    const octomap::OcTreeNode* node = leaf(v);
    return node != nullptr && map.isNodeOccupied(node);
  };
  // Per-voxel states, each written by one thread: the same answer on any
  // number of threads (OcTree::search is read-only).
  std::vector<VoxelState> states(n, VoxelState::kMissedUnknown);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::ptrdiff_t q = 0; q < static_cast<std::ptrdiff_t>(n); ++q) {
    const Eigen::Vector3i& v = truth.voxels[q];
    const Eigen::Vector3i& d = truth.normal_steps[q];
    if (occupied(v))
      states[q] = VoxelState::kStrict;
    else if (occupied(v + d) || occupied(v - d))
      states[q] = VoxelState::kNormalOnly;
    else if (leaf(v) != nullptr)
      states[q] = VoxelState::kMissedFree;
  }
  return states;
}

CoverageRates surface_coverage(const octomap::OcTree& map,
                               const GroundTruthSurface& truth) {
  return count_coverage(coverage_states(map, truth));
}

CoverageRates count_coverage(const std::vector<VoxelState>& states) {
  CoverageRates rates;
  rates.strict.total = rates.normal.total = states.size();
  for (VoxelState s : states) {
    rates.strict.observed += s == VoxelState::kStrict;
    rates.normal.observed +=
        s == VoxelState::kStrict || s == VoxelState::kNormalOnly;
    rates.missed_free += s == VoxelState::kMissedFree;
    rates.missed_unknown += s == VoxelState::kMissedUnknown;
  }
  return rates;
}

}  // namespace ts
