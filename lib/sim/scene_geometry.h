#pragma once
// Geometry of simulated scenes (scene-gen): 2D polygons in the floor plane,
// vertical prisms (walls, furniture boxes) and the floor polygon, their
// triangle meshes, and the exact rasterisation of footprints onto a floor
// grid. Frame: the floor frame (+z up, floor at z = 0); units: metres.
//
// Every scene coordinate is snapped to a 0.1 mm lattice (snap_coordinate),
// which float32 mesh vertices written in their shortest form (write_obj)
// reproduce exactly for |coordinates| < 100 m, so the ground-truth map and
// anything rasterised later from the mesh file see the same numbers.

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "core/grid2d.h"
#include "core/mesh.h"
#include "io/scene_info.h"

namespace ts {

using Polygon2 = std::vector<Eigen::Vector2d>;

// Rounds metres to the nearest 0.1 mm (the scene lattice).
double snap_coordinate(double metres);

// Counter-clockwise rectangle x0..x1 by y0..y1 (metres).
Polygon2 box_polygon(double x0, double y0, double x1, double y1);

// Point inside a convex counter-clockwise polygon, boundary included.
bool point_in_convex(const Polygon2& convex, const Eigen::Vector2d& p);
// Point inside a simple polygon of either orientation (crossing rule: the
// horizontal ray towards +x crosses the boundary an odd number of times;
// edges count half-open in y, the rule the floor rasteriser uses per row).
bool point_in_polygon(const Polygon2& polygon, const Eigen::Vector2d& p);
// The open interiors of two convex polygons overlap by more than `tol`
// metres (separating axis test); touching polygons do not overlap.
bool convex_overlap(const Polygon2& a, const Polygon2& b, double tol = 1e-6);
// Segment a-b passes more than `tol` metres inside convex polygon q.
bool segment_enters_convex(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           const Polygon2& q, double tol = 1e-9);
// The rectangle x0..x1 by y0..y1 lies inside the simple polygon (touching
// its boundary from inside is allowed).
bool rect_inside_polygon(const Polygon2& polygon, double x0, double y0,
                         double x1, double y1);
// Euclidean distance (metres) from p to a convex polygon (0 inside).
double distance_to_convex(const Polygon2& convex, const Eigen::Vector2d& p);
// Distance (metres) from p to the boundary of any polygon.
double distance_to_boundary(const Polygon2& polygon, const Eigen::Vector2d& p);
// The part of a convex polygon where (p - q) . n >= 0.
Polygon2 clip_half_plane(const Polygon2& convex, const Eigen::Vector2d& q,
                         const Eigen::Vector2d& n);

// Triangles (indices into `polygon`) covering a simple counter-clockwise
// polygon, by ear clipping. Throws ts::Error("", ...) if the polygon is not
// simple enough to triangulate (the triangle areas must sum to its area).
std::vector<Eigen::Vector3i> triangulate_polygon(const Polygon2& polygon);

// Walls of `thickness` metres standing OUTSIDE a simple counter-clockwise
// floor polygon, from z = 0 to `height`: one slab per edge, a corner piece
// at each convex vertex, slabs trimmed at reflex vertices so that they stay
// outside. A piece that would reach into the polygon elsewhere (a slit of
// the contour narrower than the thickness) is made thinner, halving up to
// 6 times, and dropped if it still does. So no wall ever covers floor inside
// the polygon. Pieces are convex, snapped to the lattice, kind = `kind`.
std::vector<ScenePrism> walls_outside(const Polygon2& floor, double thickness,
                                      double height, const std::string& kind);

// Appends a closed prism (caps and sides, outward-facing triangles, its own
// vertices) to the mesh.
void append_prism(TriangleMesh& mesh, const ScenePrism& prism);
// Appends a triangulated polygon at height z, facing up (+z) or down.
void append_polygon(TriangleMesh& mesh, const Polygon2& polygon, double z,
                    bool facing_up);

// The height band (low, high] of the ground-truth floor map (metres above
// the floor): a prism takes part when its extent overlaps the band with
// positive length (touching an edge of the band does not count), the rule
// of map-project.
struct HeightBand {
  double low = 0.05;
  double high = 1.5;
  bool overlaps(double z_min, double z_max) const {
    return std::min(z_max, high) > std::max(z_min, low);
  }
};

// Sets `value` in every cell of `grid` whose centre lies inside the convex
// footprint (boundary included).
void paint_convex(Grid2D<std::int8_t>& grid, const Polygon2& convex,
                  std::int8_t value);
// Sets `value` in every cell whose centre lies inside the simple polygon
// (point_in_polygon's rule).
void paint_polygon(Grid2D<std::int8_t>& grid, const Polygon2& polygon,
                   std::int8_t value);

// The grid of a scene: [min - margin, max + margin] snapped outwards to
// multiples of `resolution` (the lattice map-project uses).
GridGeometry scene_grid(const Eigen::Vector2d& min, const Eigen::Vector2d& max,
                        double resolution, double margin);

}  // namespace ts
