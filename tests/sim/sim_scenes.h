#pragma once
// Meshes and poses with known geometry for the simulator's tests and
// benchmark: a box room (four walls and a floor, no ceiling), its analytic
// z-depth, and OBJ text written by hand (independent of the mesh writer).

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/mesh.h"
#include "core/pose.h"

namespace ts::testing {

constexpr double kPi = 3.14159265358979323846;

// A rectangle from corner `o` spanned by `a` and `b`, as n x n quads of two
// triangles each (n > 1 gives edges inside the rectangle for rays to hit).
inline TriangleMesh grid_rectangle(const Eigen::Vector3d& o,
                                   const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b, int n) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.vertices.push_back(
          (o + a * (double(i) / n) + b * (double(j) / n)).cast<float>());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int v = j * (n + 1) + i;
      m.triangles.emplace_back(v, v + 1, v + n + 2);
      m.triangles.emplace_back(v, v + n + 2, v + n + 1);
    }
  return m;
}

// The room [0, w] x [0, d] (floor z = 0) with walls of height h; each of the
// five rectangles split into n x n quads (10 n^2 triangles in all).
inline TriangleMesh box_room(double w, double d, double h, int n = 1) {
  using V = Eigen::Vector3d;
  TriangleMesh m;
  m.append(grid_rectangle(V(0, 0, 0), V(w, 0, 0), V(0, d, 0), n));  // floor
  m.append(grid_rectangle(V(0, 0, 0), V(w, 0, 0), V(0, 0, h), n));  // y = 0
  m.append(grid_rectangle(V(0, d, 0), V(w, 0, 0), V(0, 0, h), n));  // y = d
  m.append(grid_rectangle(V(0, 0, 0), V(0, d, 0), V(0, 0, h), n));  // x = 0
  m.append(grid_rectangle(V(w, 0, 0), V(0, d, 0), V(0, 0, h), n));  // x = w
  return m;
}

// Where a ray from `o` along `dir` first meets the box room of box_room():
// the ray parameter t (the z-depth when dir has camera z component 1), or
// +inf when it leaves over the walls. `surface` gets 0 for the floor, 1..4
// for the walls y = 0, y = d, x = 0, x = w.
inline double box_room_hit(double w, double d, double h,
                           const Eigen::Vector3d& o, const Eigen::Vector3d& dir,
                           int* surface = nullptr) {
  double best = std::numeric_limits<double>::infinity();
  int which = -1;
  auto consider = [&](int id, int axis, double plane) {
    if (dir[axis] == 0.0) return;
    const double t = (plane - o[axis]) / dir[axis];
    if (!(t > 0.0) || t >= best) return;
    const Eigen::Vector3d p = o + t * dir;
    const double tol = 1e-12;
    if (p.x() < -tol || p.x() > w + tol || p.y() < -tol || p.y() > d + tol ||
        p.z() < -tol || p.z() > h + tol)
      return;
    best = t;
    which = id;
  };
  consider(0, 2, 0.0);
  consider(1, 1, 0.0);
  consider(2, 1, d);
  consider(3, 0, 0.0);
  consider(4, 0, w);
  if (surface) *surface = which;
  return best;
}

// A square wall x = distance, 40 m across, facing a camera at the origin
// that looks along +x: every pixel's z-depth is `distance`.
inline TriangleMesh facing_wall(double distance) {
  using V = Eigen::Vector3d;
  return grid_rectangle(V(distance, -20, -20), V(0, 40, 0), V(0, 0, 40), 4);
}

// Wavefront OBJ text of a mesh ("v x y z" lines, then 1-based "f" lines).
inline std::string obj_text(const TriangleMesh& m) {
  std::string s = "# test mesh\n";
  char line[128];
  for (const Eigen::Vector3f& v : m.vertices) {
    std::snprintf(line, sizeof(line), "v %.9g %.9g %.9g\n", v.x(), v.y(),
                  v.z());
    s += line;
  }
  for (const Eigen::Vector3i& t : m.triangles) {
    std::snprintf(line, sizeof(line), "f %d %d %d\n", t[0] + 1, t[1] + 1,
                  t[2] + 1);
    s += line;
  }
  return s;
}

// One TUM line "t tx ty tz qx qy qz qw" of a pose.
inline std::string tum_line(double t, const Pose3D& p) {
  char line[256];
  const Eigen::Quaterniond q = p.rotation.normalized();
  std::snprintf(line, sizeof(line),
                "%.6f %.9f %.9f %.9f %.12f %.12f %.12f %.12f\n", t,
                p.translation.x(), p.translation.y(), p.translation.z(), q.x(),
                q.y(), q.z(), q.w());
  return line;
}

}  // namespace ts::testing
