#pragma once
// A triangle mesh: the scene geometry of the simulator and the output of
// TSDF fusion. Units: metres; frame: the floor frame (+z up, floor z = 0)
// unless a function says otherwise.

#include <Eigen/Core>
#include <vector>

namespace ts {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices, CCW

  std::size_t triangle_count() const { return triangles.size(); }
  // Appends another mesh (indices shifted).
  void append(const TriangleMesh& other) {
    const int base = static_cast<int>(vertices.size());
    vertices.insert(vertices.end(), other.vertices.begin(),
                    other.vertices.end());
    for (const Eigen::Vector3i& t : other.triangles)
      triangles.push_back(t + Eigen::Vector3i::Constant(base));
  }
};

}  // namespace ts
