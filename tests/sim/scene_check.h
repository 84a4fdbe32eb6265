#pragma once
// Independent checks of generated scenes, shared by the sim tests: a
// minimal OBJ parser and the ground-truth floor map rebuilt from the mesh
// text alone (no scene-gen code), flood fill and clearance.
//
// Rebuilding the map: the triangles are grouped into solids by shared
// vertex indices (scene-gen writes every prism with its own vertices). A
// solid whose z extent overlaps the band (low, high] with positive length
// marks every cell whose centre lies in the xy projection of one of its
// triangles (vertical faces project to segments and mark nothing; caps
// cover the footprint). A flat solid at z = 0 is floor: its cells are free
// unless marked. Everything else is unknown.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "core/grid2d.h"

namespace ts::testing {

struct ObjMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;  // 0-based
};

inline ObjMesh parse_obj(const std::string& text) {
  ObjMesh mesh;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream l(line);
    std::string tag;
    l >> tag;
    if (tag == "v") {
      Eigen::Vector3d v;
      l >> v.x() >> v.y() >> v.z();
      EXPECT_TRUE(l) << line;
      mesh.vertices.push_back(v);
    } else if (tag == "f") {
      std::array<int, 3> f;
      l >> f[0] >> f[1] >> f[2];
      EXPECT_TRUE(l) << line;
      for (int& k : f) --k;
      mesh.faces.push_back(f);
    } else {
      ADD_FAILURE() << "unexpected OBJ line: " << line;
    }
  }
  return mesh;
}

struct Solid {
  double z_min = 1e300, z_max = -1e300;
  std::vector<std::array<Eigen::Vector2d, 3>> triangles;  // projected, area > 0
};

inline std::vector<Solid> solids_of(const ObjMesh& mesh) {
  std::vector<int> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> root = [&](int v) {
    return parent[v] == v ? v : parent[v] = root(parent[v]);
  };
  for (const auto& f : mesh.faces) {
    parent[root(f[1])] = root(f[0]);
    parent[root(f[2])] = root(f[0]);
  }
  std::vector<int> index(mesh.vertices.size(), -1);
  std::vector<Solid> solids;
  const auto solid_of = [&](int v) -> Solid& {
    int& k = index[root(v)];
    if (k < 0) {
      k = static_cast<int>(solids.size());
      solids.emplace_back();
    }
    return solids[k];
  };
  for (const auto& f : mesh.faces) {
    Solid& s = solid_of(f[0]);
    std::array<Eigen::Vector2d, 3> t;
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d& v = mesh.vertices[f[c]];
      s.z_min = std::min(s.z_min, v.z());
      s.z_max = std::max(s.z_max, v.z());
      t[c] = v.head<2>();
    }
    const double area = (t[1] - t[0]).x() * (t[2] - t[0]).y() -
                        (t[1] - t[0]).y() * (t[2] - t[0]).x();
    if (std::abs(area) > 1e-12) s.triangles.push_back(t);
  }
  return solids;
}

inline bool in_triangle(const std::array<Eigen::Vector2d, 3>& t,
                        const Eigen::Vector2d& p) {
  double s[3];
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d e = t[(k + 1) % 3] - t[k], q = p - t[k];
    s[k] = e.x() * q.y() - e.y() * q.x();
  }
  return (s[0] >= 0 && s[1] >= 0 && s[2] >= 0) ||
         (s[0] <= 0 && s[1] <= 0 && s[2] <= 0);
}

// Occupancy values 0 free, 100 occupied, -1 unknown, row-major from row 0.
inline std::vector<std::int8_t> rasterise_mesh(const ObjMesh& mesh,
                                               const GridGeometry& g,
                                               double low, double high) {
  std::vector<std::int8_t> cells(g.size(), -1);
  const auto mark = [&](const Solid& s, std::int8_t value, bool only_unknown) {
    for (const auto& t : s.triangles) {
      Eigen::Vector2d lo = t[0].cwiseMin(t[1]).cwiseMin(t[2]);
      Eigen::Vector2d hi = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
      const int i0 = std::max(
          0,
          static_cast<int>(std::floor((lo.x() - g.origin.x()) / g.resolution)) -
              1);
      const int j0 = std::max(
          0,
          static_cast<int>(std::floor((lo.y() - g.origin.y()) / g.resolution)) -
              1);
      const int i1 = std::min(
          g.width - 1,
          static_cast<int>(std::ceil((hi.x() - g.origin.x()) / g.resolution)) +
              1);
      const int j1 = std::min(
          g.height - 1,
          static_cast<int>(std::ceil((hi.y() - g.origin.y()) / g.resolution)) +
              1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          std::int8_t& c = cells[g.index(i, j)];
          if (only_unknown && c != -1) continue;
          if (in_triangle(t, g.cell_center(i, j))) c = value;
        }
    }
  };
  const std::vector<Solid> solids = solids_of(mesh);
  for (const Solid& s : solids)
    if (std::min(s.z_max, high) > std::max(s.z_min, low)) mark(s, 100, false);
  for (const Solid& s : solids)
    if (s.z_min == 0.0 && s.z_max == 0.0) mark(s, 0, true);
  return cells;
}

// 4-connected components of the free (0) cells.
inline int free_components(const std::vector<std::int8_t>& cells, int w,
                           int h) {
  std::vector<char> seen(cells.size(), 0);
  int count = 0;
  std::deque<int> queue;
  for (int s = 0; s < static_cast<int>(cells.size()); ++s) {
    if (cells[s] != 0 || seen[s]) continue;
    ++count;
    seen[s] = 1;
    queue.push_back(s);
    while (!queue.empty()) {
      const int c = queue.front();
      queue.pop_front();
      const int i = c % w, j = c / w;
      const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& n : nb) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= w || n[1] >= h) continue;
        const int k = n[1] * w + n[0];
        if (cells[k] == 0 && !seen[k]) {
          seen[k] = 1;
          queue.push_back(k);
        }
      }
    }
  }
  return count;
}

inline double segment_distance(const Eigen::Vector2d& a,
                               const Eigen::Vector2d& b,
                               const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double s = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + s * d - p).norm();
}

// Distance from p to the footprint of the nearest solid overlapping the
// band (low, high], from the mesh alone.
inline double mesh_clearance(const ObjMesh& mesh, const Eigen::Vector2d& p,
                             double low, double high) {
  double best = 1e300;
  for (const Solid& s : solids_of(mesh)) {
    if (!(std::min(s.z_max, high) > std::max(s.z_min, low))) continue;
    for (const auto& t : s.triangles) {
      if (in_triangle(t, p)) return 0.0;
      for (int k = 0; k < 3; ++k)
        best = std::min(best, segment_distance(t[k], t[(k + 1) % 3], p));
    }
  }
  return best;
}

// Shoelace area (signed) and crossing-number inside test of a polygon.
inline double shoelace(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector2d& u = p[k];
    const Eigen::Vector2d& v = p[(k + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

}  // namespace ts::testing
