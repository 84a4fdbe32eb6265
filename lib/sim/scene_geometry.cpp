#include "sim/scene_geometry.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/error.h"
#include "core/geometry2d.h"
#include "io/house_expo.h"

namespace ts {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Signed distance of p from the directed line a -> b, positive on the left
// (inside for a counter-clockwise polygon).
double side(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
            const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  return len > 0 ? cross(d, p - a) / len : 0.0;
}

// Removes repeated and collinear consecutive vertices (convex pieces after
// clipping and snapping).
Polygon2 clean(const Polygon2& in) {
  Polygon2 out;
  for (const Eigen::Vector2d& p : in)
    if (out.empty() || (p - out.back()).norm() > 1e-9) out.push_back(p);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= 1e-9)
    out.pop_back();
  bool changed = true;
  while (changed && out.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Eigen::Vector2d& a = out[(i + out.size() - 1) % out.size()];
      const Eigen::Vector2d& b = out[i];
      const Eigen::Vector2d& c = out[(i + 1) % out.size()];
      if (std::abs(cross(b - a, c - b)) <= 1e-12) {
        out.erase(out.begin() + static_cast<long>(i));
        changed = true;
        break;
      }
    }
  }
  return out;
}

Polygon2 snapped(const Polygon2& in) {
  Polygon2 out;
  for (const Eigen::Vector2d& p : in)
    out.emplace_back(snap_coordinate(p.x()), snap_coordinate(p.y()));
  return clean(out);
}

}  // namespace

double snap_coordinate(double metres) {
  // An integer number of 0.1 mm divided by 1e4 is the double nearest to the
  // decimal, the same double a reader of "2.4305" gets.
  return std::round(metres * 1e4) / 1e4;
}

Polygon2 box_polygon(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

bool point_in_convex(const Polygon2& q, const Eigen::Vector2d& p) {
  const std::size_t n = q.size();
  for (std::size_t k = 0; k < n; ++k)
    if (cross(q[(k + 1) % n] - q[k], p - q[k]) < 0) return false;
  return n >= 3;
}

bool point_in_polygon(const Polygon2& poly, const Eigen::Vector2d& p) {
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t k = 0, j = n - 1; k < n; j = k++) {
    const Eigen::Vector2d& a = poly[j];
    const Eigen::Vector2d& b = poly[k];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x =
          a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (x > p.x()) inside = !inside;
    }
  }
  return inside;
}

bool convex_overlap(const Polygon2& a, const Polygon2& b, double tol) {
  // Separated along some edge normal of either polygon -> no overlap.
  for (const Polygon2* poly : {&a, &b}) {
    const std::size_t n = poly->size();
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d d = (*poly)[(k + 1) % n] - (*poly)[k];
      if (d.norm() <= 0) continue;
      const Eigen::Vector2d axis = Eigen::Vector2d(-d.y(), d.x()) / d.norm();
      double a_lo = 1e300, a_hi = -1e300, b_lo = 1e300, b_hi = -1e300;
      for (const Eigen::Vector2d& p : a) {
        a_lo = std::min(a_lo, p.dot(axis));
        a_hi = std::max(a_hi, p.dot(axis));
      }
      for (const Eigen::Vector2d& p : b) {
        b_lo = std::min(b_lo, p.dot(axis));
        b_hi = std::max(b_hi, p.dot(axis));
      }
      if (a_hi <= b_lo + tol || b_hi <= a_lo + tol) return false;
    }
  }
  return true;
}

bool segment_enters_convex(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           const Polygon2& q, double tol) {
  // The set of s in [0, 1] where a + s (b - a) is more than tol inside every
  // edge is an interval; the segment enters when it is not empty.
  double lo = 0.0, hi = 1.0;
  const std::size_t n = q.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double ga = side(q[k], q[(k + 1) % n], a);
    const double gb = side(q[k], q[(k + 1) % n], b);
    const double dg = gb - ga;
    if (dg == 0.0) {
      if (!(ga > tol)) return false;
    } else if (dg > 0) {
      lo = std::max(lo, (tol - ga) / dg);
    } else {
      hi = std::min(hi, (tol - ga) / dg);
    }
    if (!(lo < hi)) return false;
  }
  return true;
}

bool rect_inside_polygon(const Polygon2& poly, double x0, double y0, double x1,
                         double y1) {
  // No boundary edge reaches into the open rectangle, so the rectangle lies
  // wholly on one side of the boundary: the side of its centre.
  const Polygon2 rect = box_polygon(x0, y0, x1, y1);
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k)
    if (segment_enters_convex(poly[k], poly[(k + 1) % n], rect, 1e-9))
      return false;
  return point_in_polygon(poly, {0.5 * (x0 + x1), 0.5 * (y0 + y1)});
}

double distance_to_convex(const Polygon2& q, const Eigen::Vector2d& p) {
  if (point_in_convex(q, p)) return 0.0;
  return distance_to_boundary(q, p);
}

double distance_to_boundary(const Polygon2& poly, const Eigen::Vector2d& p) {
  double best = 1e300;
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k)
    best =
        std::min(best, point_segment_distance(p, poly[k], poly[(k + 1) % n]));
  return best;
}

Polygon2 clip_half_plane(const Polygon2& poly, const Eigen::Vector2d& q,
                         const Eigen::Vector2d& n) {
  Polygon2 out;
  const std::size_t m = poly.size();
  for (std::size_t k = 0; k < m; ++k) {
    const Eigen::Vector2d& a = poly[k];
    const Eigen::Vector2d& b = poly[(k + 1) % m];
    const double da = (a - q).dot(n), db = (b - q).dot(n);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

std::vector<Eigen::Vector3i> triangulate_polygon(const Polygon2& poly) {
  std::vector<int> left(poly.size());
  for (std::size_t k = 0; k < poly.size(); ++k) left[k] = static_cast<int>(k);
  std::vector<Eigen::Vector3i> out;
  const auto inside_closed =
      [](const Eigen::Vector2d& a, const Eigen::Vector2d& b,
         const Eigen::Vector2d& c, const Eigen::Vector2d& p) {
        return cross(b - a, p - a) >= 0 && cross(c - b, p - b) >= 0 &&
               cross(a - c, p - c) >= 0;
      };
  while (left.size() > 3) {
    const std::size_t n = left.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const int ia = left[(i + n - 1) % n], ib = left[i],
                ic = left[(i + 1) % n];
      const Eigen::Vector2d &a = poly[ia], &b = poly[ib], &c = poly[ic];
      if (!(cross(b - a, c - b) > 0)) continue;  // reflex or collinear
      bool empty = true;
      for (std::size_t j = 0; j < n && empty; ++j) {
        const int id = left[j];
        if (id == ia || id == ib || id == ic) continue;
        if (inside_closed(a, b, c, poly[id])) empty = false;
      }
      if (!empty) continue;
      out.emplace_back(ia, ib, ic);
      left.erase(left.begin() + static_cast<long>(i));
      clipped = true;
    }
    if (clipped) continue;
    // No ear: drop a collinear vertex (it adds no area), else give up.
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const Eigen::Vector2d& a = poly[left[(i + n - 1) % n]];
      const Eigen::Vector2d& b = poly[left[i]];
      const Eigen::Vector2d& c = poly[left[(i + 1) % n]];
      if (cross(b - a, c - b) == 0.0) {
        left.erase(left.begin() + static_cast<long>(i));
        clipped = true;
      }
    }
    if (!clipped) throw Error("", "cannot triangulate the floor polygon");
  }
  if (left.size() == 3 &&
      cross(poly[left[1]] - poly[left[0]], poly[left[2]] - poly[left[1]]) > 0)
    out.emplace_back(left[0], left[1], left[2]);
  double sum = 0.0;
  for (const Eigen::Vector3i& t : out)
    sum += 0.5 * cross(poly[t[1]] - poly[t[0]], poly[t[2]] - poly[t[0]]);
  const double area = polygon_signed_area(poly);
  if (!(std::abs(sum - area) <= 1e-9 * std::max(1.0, std::abs(area))))
    throw Error("", "cannot triangulate the floor polygon (triangles cover " +
                        std::to_string(sum) + " of " + std::to_string(area) +
                        " m^2)");
  return out;
}

std::vector<ScenePrism> walls_outside(const Polygon2& floor, double thickness,
                                      double height, const std::string& kind) {
  const std::size_t n = floor.size();
  std::vector<Eigen::Vector2d> dir(n), normal(n);  // of edge k: floor[k] -> k+1
  for (std::size_t k = 0; k < n; ++k) {
    dir[k] = (floor[(k + 1) % n] - floor[k]).normalized();
    normal[k] = Eigen::Vector2d(dir[k].y(), -dir[k].x());  // outward
  }
  // Turn at vertex k (between edge k-1 and edge k): > 0 convex.
  const auto turn = [&](std::size_t k) {
    return cross(dir[(k + n - 1) % n], dir[k]);
  };

  // The slab of edge k with thickness t, trimmed at reflex ends.
  const auto slab = [&](std::size_t k, double t) {
    const Eigen::Vector2d& a = floor[k];
    const Eigen::Vector2d& b = floor[(k + 1) % n];
    Polygon2 p = {a, a + normal[k] * t, b + normal[k] * t, b};
    if (turn(k) < 0) p = clip_half_plane(p, a, normal[(k + n - 1) % n]);
    if (turn((k + 1) % n) < 0) p = clip_half_plane(p, b, normal[(k + 1) % n]);
    return p;
  };
  // The corner piece at convex vertex k: a square-like kite up to 90 degrees
  // of turn, otherwise points on the circle of radius t (bevelled).
  const auto corner = [&](std::size_t k, double t) {
    const Eigen::Vector2d& v = floor[k];
    const Eigen::Vector2d& n1 = normal[(k + n - 1) % n];
    const Eigen::Vector2d& n2 = normal[k];
    const double c = n1.dot(n2);
    if (c >= -1e-12)
      return Polygon2{v, v + n1 * t, v + (n1 + n2) / (1 + c) * t, v + n2 * t};
    const Eigen::Vector2d s = (n1 + n2).norm() > 1e-9
                                  ? Eigen::Vector2d((n1 + n2).normalized())
                                  : Eigen::Vector2d(dir[(k + n - 1) % n]);
    return Polygon2{v, v + n1 * t, v + s * t, v + n2 * t};
  };
  const auto intrudes = [&](const Polygon2& piece) {
    for (std::size_t j = 0; j < n; ++j)
      if (segment_enters_convex(floor[j], floor[(j + 1) % n], piece))
        return true;
    return false;
  };

  std::vector<ScenePrism> walls;
  const auto add = [&](const std::function<Polygon2(double)>& make) {
    double t = thickness;
    for (int attempt = 0; attempt <= 6; ++attempt, t *= 0.5) {
      const Polygon2 piece = snapped(make(t));
      if (piece.size() < 3 || std::abs(polygon_signed_area(piece)) < 1e-8)
        return;
      if (intrudes(piece)) continue;
      ScenePrism w;
      w.kind = kind;
      w.footprint = piece;
      w.z_min = 0.0;
      w.z_max = height;
      walls.push_back(std::move(w));
      return;
    }
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (turn(k) > 0) add([&](double t) { return corner(k, t); });
    add([&](double t) { return slab(k, t); });
  }
  return walls;
}

void append_prism(TriangleMesh& mesh, const ScenePrism& prism) {
  const int n = static_cast<int>(prism.footprint.size());
  const int base = static_cast<int>(mesh.vertices.size());
  for (const double z : {prism.z_min, prism.z_max})
    for (const Eigen::Vector2d& p : prism.footprint)
      mesh.vertices.emplace_back(static_cast<float>(p.x()),
                                 static_cast<float>(p.y()),
                                 static_cast<float>(z));
  for (int k = 1; k + 1 < n; ++k) {
    mesh.triangles.emplace_back(base + n, base + n + k, base + n + k + 1);
    mesh.triangles.emplace_back(base, base + k + 1, base + k);
  }
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    mesh.triangles.emplace_back(base + k, base + k1, base + n + k1);
    mesh.triangles.emplace_back(base + k, base + n + k1, base + n + k);
  }
}

void append_polygon(TriangleMesh& mesh, const Polygon2& polygon, double z,
                    bool facing_up) {
  const int base = static_cast<int>(mesh.vertices.size());
  for (const Eigen::Vector2d& p : polygon)
    mesh.vertices.emplace_back(static_cast<float>(p.x()),
                               static_cast<float>(p.y()),
                               static_cast<float>(z));
  for (const Eigen::Vector3i& t : triangulate_polygon(polygon)) {
    const Eigen::Vector3i s = t + Eigen::Vector3i::Constant(base);
    mesh.triangles.push_back(facing_up ? s : Eigen::Vector3i(s[0], s[2], s[1]));
  }
}

void paint_convex(Grid2D<std::int8_t>& grid, const Polygon2& convex,
                  std::int8_t value) {
  if (convex.size() < 3) return;
  Eigen::Vector2d lo = convex.front(), hi = convex.front();
  for (const Eigen::Vector2d& p : convex) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double r = grid.resolution();
  // One cell of slack each way; the point test decides.
  const int i0 = std::max(
      0, static_cast<int>(std::floor((lo.x() - grid.origin().x()) / r - 0.5)));
  const int j0 = std::max(
      0, static_cast<int>(std::floor((lo.y() - grid.origin().y()) / r - 0.5)));
  const int i1 =
      std::min(grid.width() - 1,
               static_cast<int>(std::ceil((hi.x() - grid.origin().x()) / r)));
  const int j1 =
      std::min(grid.height() - 1,
               static_cast<int>(std::ceil((hi.y() - grid.origin().y()) / r)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      if (point_in_convex(convex, grid.cell_center(i, j)))
        grid.at(i, j) = value;
}

void paint_polygon(Grid2D<std::int8_t>& grid, const Polygon2& polygon,
                   std::int8_t value) {
  for (int j = 0; j < grid.height(); ++j)
    for (int i = 0; i < grid.width(); ++i)
      if (point_in_polygon(polygon, grid.cell_center(i, j)))
        grid.at(i, j) = value;
}

GridGeometry scene_grid(const Eigen::Vector2d& min, const Eigen::Vector2d& max,
                        double resolution, double margin) {
  const double i0 = std::floor((min.x() - margin) / resolution);
  const double j0 = std::floor((min.y() - margin) / resolution);
  const double i1 = std::ceil((max.x() + margin) / resolution);
  const double j1 = std::ceil((max.y() + margin) / resolution);
  if (!((i1 - i0) * (j1 - j0) <= 1e8))
    throw Error("",
                "the scene's floor map would exceed 10^8 cells; use a "
                "coarser --resolution");
  // The same lattice as map-project's maps.
  return GridGeometry::from_lattice(i0, j0, i1, j1, resolution);
}

}  // namespace ts
