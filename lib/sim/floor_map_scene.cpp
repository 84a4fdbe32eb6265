#include "sim/floor_map_scene.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "core/error.h"
#include "core/parse.h"
#include "sim/scene_build.h"
#include "sim/scene_geometry.h"

namespace ts {

namespace {

// Rounded to the nanometre: origin + i * resolution carries binary noise
// (2.3000000000000003) that would otherwise reach scene.json.
double nm(double metres) { return std::round(metres * 1e9) / 1e9; }

// A rectangle of cells [i0, i1) x [j0, j1).
struct CellRect {
  int i0, j0, i1, j1;
};

// The cells where mask != 0 as rectangles: the runs of each row, a run
// extended upwards while the next row has the same run. Deterministic
// (ordered by first row, then column).
std::vector<CellRect> merge_cells(const Grid2D<std::int8_t>& mask) {
  std::vector<CellRect> rects;
  std::map<std::pair<int, int>, std::size_t> open;  // run -> rect index
  for (int j = 0; j < mask.height(); ++j) {
    std::map<std::pair<int, int>, std::size_t> next;
    for (int i = 0; i < mask.width();) {
      if (!mask.at(i, j)) {
        ++i;
        continue;
      }
      int e = i;
      while (e < mask.width() && mask.at(e, j)) ++e;
      const std::pair<int, int> run(i, e);
      const auto it = open.find(run);
      if (it != open.end()) {
        rects[it->second].j1 = j + 1;
        next[run] = it->second;
      } else {
        next[run] = rects.size();
        rects.push_back({i, j, e, j + 1});
      }
      i = e;
    }
    open = std::move(next);
  }
  return rects;
}

Polygon2 rect_footprint(const GridGeometry& g, const CellRect& r) {
  return box_polygon(nm(g.origin.x() + r.i0 * g.resolution),
                     nm(g.origin.y() + r.j0 * g.resolution),
                     nm(g.origin.x() + r.i1 * g.resolution),
                     nm(g.origin.y() + r.j1 * g.resolution));
}

}  // namespace

Scene extrude_floor_map(const FloorMap& map, const SceneOptions& options,
                        double robot_radius, const std::string& map_path) {
  options.validate();
  if (!(robot_radius > 0 && robot_radius <= 2.0))
    throw Error("--robot-radius",
                "must be in (0, 2] m, got " + format_double(robot_radius));
  const GridGeometry& g = map.cells.geometry();
  const double res = g.resolution;
  const double height = options.wall_height > 0 ? options.wall_height : 2.5;

  // The three classes, by the map's own thresholds.
  FloorMap truth = make_floor_map(g, kCellUnknown);
  Grid2D<std::int8_t> free_mask(g, 0), wall_mask(g, 0);
  const double occupied_at = 100.0 * map.meta.occupied_thresh;
  const double free_up_to = 100.0 * map.meta.free_thresh;
  long free_cells = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const int v = map.cells[k];
    if (v < 0) continue;
    if (v >= occupied_at) {
      truth.cells[k] = kCellOccupied;
      wall_mask[k] = 1;
    } else if (v <= free_up_to) {
      truth.cells[k] = kCellFree;
      free_mask[k] = 1;
      ++free_cells;
    }
  }
  if (free_cells == 0) throw Error(map_path, "the map has no free cell");

  const FreeStart fs = largest_free_start(free_mask);
  const int si = fs.i, sj = fs.j;
  const int lo_i = fs.lo.x(), lo_j = fs.lo.y(), hi_i = fs.hi.x(),
            hi_j = fs.hi.y();
  const double clearance = nm(fs.clearance);
  const double need = robot_radius + res;
  if (clearance < need - 1e-9)
    throw Error(map_path,
                "no start pose: the largest free area (" +
                    format_double(nm(fs.cells * res * res)) +
                    " m^2) has at most " + format_double(clearance) +
                    " m of clearance, the robot needs " +
                    format_double(nm(need)) + " m (--robot-radius " +
                    format_double(robot_radius) + " + one cell)");

  Scene scene;
  // Mesh: floor rectangles first, then the walls (closed prisms).
  for (const CellRect& r : merge_cells(free_mask))
    append_polygon(scene.mesh, rect_footprint(g, r), 0.0, true);
  SceneInfo& info = scene.info;
  for (const CellRect& r : merge_cells(wall_mask)) {
    ScenePrism w;
    w.kind = "wall";
    w.footprint = rect_footprint(g, r);
    w.z_min = 0.0;
    w.z_max = height;
    append_prism(scene.mesh, w);
    info.walls.push_back(std::move(w));
  }

  info.source = "floor_map";
  info.plan = map_path;
  info.seed = options.seed;
  info.furnished = false;
  info.ceiling = false;
  info.robot_height = options.robot_height;
  info.epsilon = options.epsilon;
  info.resolution = res;
  info.wall_height = height;
  info.outer_wall_thickness = res;
  info.inner_wall_thickness = 0.0;
  info.free_area_m2 = nm(free_cells * res * res);
  const Polygon2 box = rect_footprint(g, {lo_i, lo_j, hi_i + 1, hi_j + 1});
  info.outline = box;
  SceneRoom room;
  room.name = "floor_map";
  room.type = "room";
  room.boxes = {Eigen::Vector4d(box[0].x(), box[0].y(), box[2].x(),
                                box[2].y())};
  room.area_m2 = nm(fs.cells * res * res);
  info.rooms.push_back(room);
  info.area_m2 = room.area_m2;
  // The bounding box of the mesh: the map's free and occupied cells, from
  // the cell edges in double (the float vertices would add noise).
  int bi0 = g.width, bj0 = g.height, bi1 = 0, bj1 = 0;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i)
      if (free_mask.at(i, j) || wall_mask.at(i, j)) {
        bi0 = std::min(bi0, i);
        bj0 = std::min(bj0, j);
        bi1 = std::max(bi1, i + 1);
        bj1 = std::max(bj1, j + 1);
      }
  const Polygon2 all = rect_footprint(g, {bi0, bj0, bi1, bj1});
  info.bbox_min = Eigen::Vector3d(all[0].x(), all[0].y(), 0.0);
  info.bbox_max =
      Eigen::Vector3d(all[2].x(), all[2].y(), info.walls.empty() ? 0.0 : height);
  const Eigen::Vector2d sp = g.cell_center(si, sj);
  info.start.x = nm(sp.x());
  info.start.y = nm(sp.y());
  info.start.yaw = fs.yaw;
  info.start_clearance = clearance;
  scene.floor_map = std::move(truth);
  return scene;
}

}  // namespace ts
