#include "sim/house_expo.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "sim/scene_build.h"

namespace ts {

Scene extrude_house_expo(const HouseExpoPlan& plan, const SceneOptions& options,
                         const std::string& plan_path) {
  options.validate();
  if (options.inner_wall_thickness > 0)
    throw Error("--inner-wall-thickness",
                "applies to presets only (a HouseExpo plan's interior walls "
                "are its own)");
  // Wall dimensions come from their own stream, as for the presets.
  Rng dims(Rng::derive(options.seed, 3));
  const double drawn_height =
      2.5 + 0.05 * static_cast<double>(dims.uniform_int(0, 10));
  const double drawn_thickness =
      0.02 * static_cast<double>(dims.uniform_int(7, 10));
  const double height = snap_coordinate(
      options.wall_height > 0 ? options.wall_height : drawn_height);
  const double thickness = snap_coordinate(
      options.wall_thickness > 0 ? options.wall_thickness : drawn_thickness);

  SceneDraft d;
  for (const Eigen::Vector2d& p : plan.contour) {
    if (!(std::abs(p.x()) < 1000 && std::abs(p.y()) < 1000))
      throw Error(plan_path, "verts: coordinates beyond 1 km; expected metres");
    const Eigen::Vector2d q(snap_coordinate(p.x()), snap_coordinate(p.y()));
    if (d.outline.empty() || q != d.outline.back()) d.outline.push_back(q);
  }
  if (d.outline.size() > 1 && d.outline.front() == d.outline.back())
    d.outline.pop_back();
  try {
    triangulate_polygon(d.outline);
  } catch (const Error& e) {
    throw Error(plan_path, e.what());
  }
  d.walls = walls_outside(d.outline, thickness, height, "outer_wall");
  // To the nanometre of m^2: the shoelace sum carries binary noise.
  d.area_m2 = std::round(polygon_signed_area(d.outline) * 1e9) / 1e9;
  d.wall_height = height;
  d.outer_wall_thickness = thickness;
  d.inner_wall_thickness = 0.0;

  // Rooms from the plan's boxes; the furniture of each by its category.
  std::map<std::string, int> count, seen;
  for (const HouseExpoRoom& r : plan.rooms) ++count[r.category];
  std::vector<FurnishRegion> regions;
  for (const HouseExpoRoom& r : plan.rooms) {
    SceneRoom room;
    room.type = furniture_set_for_category(r.category);
    room.name = count[r.category] > 1
                    ? r.category + "_" + std::to_string(++seen[r.category])
                    : r.category;
    room.boxes = {r.box};
    FurnishRegion region;
    region.room = static_cast<int>(d.rooms.size());
    region.set = room.type;
    region.boxes = {r.box};
    // Axis-aligned contour edges (at least 0.5 m) inside the box are the
    // walls to stand against; the floor lies to the left of each edge.
    const std::size_t n = d.outline.size();
    for (std::size_t k = 0; k < n; ++k) {
      Eigen::Vector2d a = d.outline[k], b = d.outline[(k + 1) % n];
      const Eigen::Vector2d dir = b - a;
      if (dir.x() != 0 && dir.y() != 0) continue;
      const Eigen::Vector2i inward(dir.y() > 0   ? -1
                                   : dir.y() < 0 ? 1
                                                 : 0,
                                   dir.x() > 0   ? 1
                                   : dir.x() < 0 ? -1
                                                 : 0);
      const auto clip = [&](Eigen::Vector2d& p) {
        p.x() = std::clamp(p.x(), r.box[0], r.box[2]);
        p.y() = std::clamp(p.y(), r.box[1], r.box[3]);
      };
      // The line must cross the box: clip along the edge's own axis.
      if (dir.y() == 0 && (a.y() < r.box[1] || a.y() > r.box[3])) continue;
      if (dir.x() == 0 && (a.x() < r.box[0] || a.x() > r.box[2])) continue;
      clip(a);
      clip(b);
      if ((b - a).norm() < 0.5) continue;
      region.sides.push_back({a, b, inward});
    }
    d.rooms.push_back(room);
    regions.push_back(region);
  }
  if (options.furnish) {
    Rng rng(Rng::derive(options.seed, 2));
    furnish(d, regions, rng);
  }

  SceneInfo info;
  info.source = "house_expo";
  info.plan = plan_path;
  info.plan_id = plan.id;
  info.seed = options.seed;
  info.furnished = options.furnish;
  return finish_scene(std::move(d), options, std::move(info), plan_path);
}

}  // namespace ts
