#include "eval/surface_samples.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace ts {

namespace {

// The sub-triangle count n of one triangle (0: skip it) and its corners.
struct Subdivision {
  Eigen::Vector3d a, u, v;
  int n = 0;
  double weight = 0.0;
};

Subdivision subdivide(
    const TriangleMesh& mesh, std::size_t t, double spacing,
    const std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&,
                             const Eigen::Vector3d&)>& keep) {
  const int nv = static_cast<int>(mesh.vertices.size());
  const Eigen::Vector3i& tri = mesh.triangles[t];
  for (int k = 0; k < 3; ++k)
    if (tri[k] < 0 || tri[k] >= nv)
      throw Error("", "triangle " + std::to_string(t) +
                          " has a vertex index out of range");
  const Eigen::Vector3d a = mesh.vertices[tri[0]].cast<double>();
  const Eigen::Vector3d b = mesh.vertices[tri[1]].cast<double>();
  const Eigen::Vector3d c = mesh.vertices[tri[2]].cast<double>();
  Subdivision s;
  if (keep && !keep(a, b, c)) return s;
  const double area = 0.5 * (b - a).cross(c - a).norm();
  if (!(area > 0.0)) return s;
  const double longest =
      std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  s.n = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
  s.weight = area / (double(s.n) * s.n);
  s.a = a;
  s.u = (b - a) / s.n;
  s.v = (c - a) / s.n;
  return s;
}

void check_spacing(double spacing) {
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw Error("", "surface sample spacing must be > 0");
}

// Sub-triangles pointing like abc have corners a + i u + j v, + (i+1) u,
// + (j+1) v (i + j <= n - 1); the flipped ones (i+1) u + j v, i u + (j+1) v,
// (i+1) u + (j+1) v (i + j <= n - 2). Their centroids, in a fixed order.
template <typename Visit>
void visit_centroids(const Subdivision& s, Visit&& visit) {
  const int n = s.n;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i + j < n; ++i) {
      visit(
          Eigen::Vector3d(s.a + (i + 1.0 / 3.0) * s.u + (j + 1.0 / 3.0) * s.v));
      if (i + j <= n - 2)
        visit(Eigen::Vector3d(s.a + (i + 2.0 / 3.0) * s.u +
                              (j + 2.0 / 3.0) * s.v));
    }
}

}  // namespace

void for_each_surface_sample(
    const TriangleMesh& mesh, double spacing,
    const std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&,
                             const Eigen::Vector3d&)>& keep_triangle,
    const std::function<void(const Eigen::Vector3d&, int, double)>& visit) {
  check_spacing(spacing);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Subdivision s = subdivide(mesh, t, spacing, keep_triangle);
    if (s.n == 0) continue;
    visit_centroids(s, [&](const Eigen::Vector3d& p) {
      visit(p, static_cast<int>(t), s.weight);
    });
  }
}

SurfaceSamples sample_surface(
    const TriangleMesh& mesh, double spacing,
    const std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&,
                             const Eigen::Vector3d&)>& keep_triangle) {
  check_spacing(spacing);
  std::vector<Subdivision> parts(mesh.triangles.size());
  std::size_t total = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    parts[t] = subdivide(mesh, t, spacing, keep_triangle);
    total += std::size_t(parts[t].n) * parts[t].n;
  }
  SurfaceSamples out;
  out.points.reserve(total);
  out.triangle.reserve(total);
  out.area.reserve(total);
  for (std::size_t t = 0; t < parts.size(); ++t) {
    if (parts[t].n == 0) continue;
    visit_centroids(parts[t], [&](const Eigen::Vector3d& p) {
      out.points.push_back(p);
      out.triangle.push_back(static_cast<int>(t));
      out.area.push_back(parts[t].weight);
    });
  }
  return out;
}

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p,
                                          const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  // Voronoi regions of the vertices, edges and face in turn (the standard
  // barycentric case analysis).
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double den = d1 - d3;
    return den > 0.0 ? Eigen::Vector3d(a + (d1 / den) * ab) : a;
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double den = d2 - d6;
    return den > 0.0 ? Eigen::Vector3d(a + (d2 / den) * ac) : a;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double den = (d4 - d3) + (d5 - d6);
    return den > 0.0 ? Eigen::Vector3d(b + ((d4 - d3) / den) * (c - b)) : b;
  }
  const double sum = va + vb + vc;
  if (!(std::abs(sum) > 0.0)) {
    // Degenerate (collinear) triangle: the nearest of its three edges.
    auto on_segment = [&](const Eigen::Vector3d& s, const Eigen::Vector3d& e) {
      const Eigen::Vector3d d = e - s;
      const double len2 = d.squaredNorm();
      const double t =
          len2 > 0.0 ? std::clamp((p - s).dot(d) / len2, 0.0, 1.0) : 0.0;
      return Eigen::Vector3d(s + t * d);
    };
    Eigen::Vector3d best = on_segment(a, b);
    for (const Eigen::Vector3d& q : {on_segment(b, c), on_segment(c, a)})
      if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    return best;
  }
  const double v = vb / sum, w = vc / sum;
  return a + v * ab + w * ac;
}

}  // namespace ts
