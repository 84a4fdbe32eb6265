#include "sim/scene_build.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <deque>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "io/floor_map.h"
#include "sim/furniture.h"

namespace ts {

namespace {

// ---- centimetre rectangles (furniture placement) ----

struct IRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

bool overlaps(const IRect& a, const IRect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}
bool contains(const IRect& outer, const IRect& r) {
  return outer.x0 <= r.x0 && r.x1 <= outer.x1 && outer.y0 <= r.y0 &&
         r.y1 <= outer.y1;
}
int cm(double metres) { return static_cast<int>(std::lround(metres * 100.0)); }
double metres(int centimetres) { return centimetres / 100.0; }
// A box in metres as centimetres, rounded inwards.
IRect inner_cm(const Eigen::Vector4d& b) {
  return {static_cast<int>(std::ceil(b[0] * 100.0 - 1e-6)),
          static_cast<int>(std::ceil(b[1] * 100.0 - 1e-6)),
          static_cast<int>(std::floor(b[2] * 100.0 + 1e-6)),
          static_cast<int>(std::floor(b[3] * 100.0 + 1e-6))};
}
Eigen::Vector4d box_m(const IRect& r) {
  return {metres(r.x0), metres(r.y0), metres(r.x1), metres(r.y1)};
}
Polygon2 rect_polygon(const IRect& r) {
  return box_polygon(metres(r.x0), metres(r.y0), metres(r.x1), metres(r.y1));
}

// ---- grids ----

// True when the cells that were together in one component of `before`
// (and are still labelled in `after`) are still together.
bool keeps_components(const std::vector<int>& before,
                      const std::vector<int>& after) {
  int count = 0;
  for (int b : before) count = std::max(count, b + 1);
  std::vector<int> image(count, -1);
  for (std::size_t k = 0; k < before.size(); ++k) {
    if (before[k] < 0 || after[k] < 0) continue;
    int& m = image[before[k]];
    if (m < 0)
      m = after[k];
    else if (m != after[k])
      return false;
  }
  return true;
}

// Rounds to the nanometre: cell counts times 0.0025 m^2 and cell centres
// carry binary noise (19.540000000000003) that would only clutter scene.json.
double tidy(double v) { return std::round(v * 1e9) / 1e9; }

// Walls standing on the floor (door lintels start at 2 m and do not).
bool floor_standing(const ScenePrism& wall) { return wall.z_min < 1.0; }

// Furniture parts the checks count as obstacles (rugs are floor).
constexpr int kFlatCm = 2;
// The radius of the robot the free space must stay navigable for (Fetch's
// base, 0.28 m).
constexpr double kRobotRadius = 0.28;
// Access zone kept free beside each item side that is not against a wall.
constexpr int kAccessCm = 60;
// Attempts per item before it is given up.
constexpr int kAttempts = 40;

struct Placed {
  IRect f, k;         // footprint and access zone
  std::size_t index;  // into draft.furniture
};

// The furniture placement of furnish() (see scene_build.h).
class Placer {
 public:
  explicit Placer(SceneDraft& draft) : d_(draft) {
    Eigen::Vector2d lo = d_.outline.front(), hi = lo;
    for (const Eigen::Vector2d& p : d_.outline) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    for (const ScenePrism& w : d_.walls) {
      if (!floor_standing(w)) continue;
      walls_.push_back(w.footprint);
      Eigen::Vector2d a = w.footprint.front(), b = a;
      for (const Eigen::Vector2d& p : w.footprint) {
        a = a.cwiseMin(p);
        b = b.cwiseMax(p);
      }
      wall_boxes_.emplace_back(a.x(), a.y(), b.x(), b.y());
      lo = lo.cwiseMin(a);
      hi = hi.cwiseMax(b);
    }
    // The checks run on a fixed 0.05 m grid, so the geometry never depends
    // on the ground-truth map's options.
    base_ = Grid2D<std::int8_t>(scene_grid(lo, hi, 0.05, 0.25), 0);
    paint_polygon(base_, d_.outline, 1);
    for (const Polygon2& w : walls_) paint_convex(base_, w, 0);
    free_before_ = label_components(base_);
    eroded_before_ = label_components(eroded(base_));
  }

  void furnish_region(const FurnishRegion& region, Rng& rng) {
    std::vector<IRect> boxes;
    for (const Eigen::Vector4d& b : region.boxes) boxes.push_back(inner_cm(b));
    double area = 0;
    for (const IRect& b : boxes)
      area += metres(b.x1 - b.x0) * metres(b.y1 - b.y0);
    const std::size_t first = placed_.size();
    for (const std::string& entry : furniture_list(region.set, area, rng)) {
      std::size_t start = 0;
      while (start <= entry.size()) {
        const std::size_t bar = std::min(entry.find('|', start), entry.size());
        if (try_item(entry.substr(start, bar - start), region, boxes, rng))
          break;
        start = bar + 1;
      }
    }
    // Drop the room's items, last first, until the free space keeps its
    // connections.
    while (placed_.size() > first && !connected()) {
      d_.furniture.erase(d_.furniture.begin() +
                         static_cast<long>(placed_.back().index));
      placed_.pop_back();
    }
  }

 private:
  // Cells at least kRobotRadius from every non-free cell.
  Grid2D<std::int8_t> eroded(const Grid2D<std::int8_t>& free) const {
    const std::vector<float> dist = distance_cells(free);
    Grid2D<std::int8_t> out(free.geometry(), 0);
    const float r = static_cast<float>(kRobotRadius / free.resolution());
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = dist[k] >= r;
    return out;
  }

  bool connected() const {
    Grid2D<std::int8_t> free = base_;
    for (const SceneFurniture& f : d_.furniture)
      for (const ScenePrism& p : f.parts)
        if (p.z_max > metres(kFlatCm)) paint_convex(free, p.footprint, 0);
    return keeps_components(free_before_, label_components(free)) &&
           keeps_components(eroded_before_, label_components(eroded(free)));
  }

  // Inside a floor-standing wall or outside the floor.
  bool solid_at(const Eigen::Vector2d& p) const {
    for (std::size_t k = 0; k < walls_.size(); ++k) {
      const Eigen::Vector4d& b = wall_boxes_[k];
      if (p.x() < b[0] || p.x() > b[2] || p.y() < b[1] || p.y() > b[3])
        continue;
      if (point_in_convex(walls_[k], p)) return true;
    }
    return !point_in_polygon(d_.outline, p);
  }

  bool hits_walls(const IRect& r) const {
    const Polygon2 poly = rect_polygon(r);
    for (std::size_t k = 0; k < walls_.size(); ++k) {
      const Eigen::Vector4d& b = wall_boxes_[k];
      if (metres(r.x1) <= b[0] || metres(r.x0) >= b[2] ||
          metres(r.y1) <= b[1] || metres(r.y0) >= b[3])
        continue;
      if (convex_overlap(poly, walls_[k])) return true;
    }
    return false;
  }

  // Side s of r (0 west, 1 east, 2 south, 3 north) is against walls over
  // its whole length: points 1 cm outside it, every 5 cm, are solid.
  bool flush(const IRect& r, int s) const {
    const bool vertical = s < 2;
    const int lo = vertical ? r.y0 : r.x0, hi = vertical ? r.y1 : r.x1;
    const double line = metres(s == 0   ? r.x0 - 1
                               : s == 1 ? r.x1 + 1
                               : s == 2 ? r.y0 - 1
                                        : r.y1 + 1);
    for (int t = lo + 1;; t = std::min(t + 5, hi - 1)) {
      const Eigen::Vector2d p = vertical ? Eigen::Vector2d(line, metres(t))
                                         : Eigen::Vector2d(metres(t), line);
      if (!solid_at(p)) return false;
      if (t >= hi - 1) return true;
    }
  }

  bool inside_floor(const IRect& r) const {
    return rect_inside_polygon(d_.outline, metres(r.x0), metres(r.y0),
                               metres(r.x1), metres(r.y1));
  }

  bool try_item(const std::string& type, const FurnishRegion& region,
                const std::vector<IRect>& boxes, Rng& rng) {
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      const ItemSpec item = make_item(type, rng, cm(d_.wall_height));
      Eigen::Vector2i n, o;  // inward normal and the item's origin, cm
      if (item.against_wall) {
        if (region.sides.empty()) return false;
        const WallSide& side =
            region.sides[rng.uniform_int(0, region.sides.size() - 1)];
        n = side.inward;
        const Eigen::Vector2i u(n.y(), -n.x());
        const Eigen::Vector2i a(cm(side.a.x()), cm(side.a.y()));
        const Eigen::Vector2i b(cm(side.b.x()), cm(side.b.y()));
        const int lo = std::min(a.dot(u), b.dot(u));
        const int hi = std::max(a.dot(u), b.dot(u));
        if (hi - lo < item.w) continue;
        int along = static_cast<int>(rng.uniform_int(lo, hi - item.w));
        if (rng.chance(0.35)) along = rng.chance(0.5) ? lo : hi - item.w;
        o = along * u + a.dot(n) * n;
      } else {
        static const int dirs[4][2] = {{0, 1}, {1, 0}, {0, -1}, {-1, 0}};
        const int k = static_cast<int>(rng.uniform_int(0, 3));
        n = Eigen::Vector2i(dirs[k][0], dirs[k][1]);
        const Eigen::Vector2i u(n.y(), -n.x());
        const int ex = item.w * std::abs(u.x()) + item.d * std::abs(n.x());
        const int ey = item.w * std::abs(u.y()) + item.d * std::abs(n.y());
        const IRect& box = boxes[rng.uniform_int(0, boxes.size() - 1)];
        if (box.x1 - box.x0 < ex || box.y1 - box.y0 < ey) continue;
        const int fx = static_cast<int>(rng.uniform_int(box.x0, box.x1 - ex));
        const int fy = static_cast<int>(rng.uniform_int(box.y0, box.y1 - ey));
        o = Eigen::Vector2i(
            fx - std::min(0, item.w * u.x()) - std::min(0, item.d * n.x()),
            fy - std::min(0, item.w * u.y()) - std::min(0, item.d * n.y()));
      }
      const Eigen::Vector2i u(n.y(), -n.x());
      const auto world = [&](int uu, int vv, int uu1, int vv1) {
        const Eigen::Vector2i p = o + uu * u + vv * n;
        const Eigen::Vector2i q = o + uu1 * u + vv1 * n;
        return IRect{std::min(p.x(), q.x()), std::min(p.y(), q.y()),
                     std::max(p.x(), q.x()), std::max(p.y(), q.y())};
      };
      const IRect f = world(0, 0, item.w, item.d);
      if (std::none_of(boxes.begin(), boxes.end(),
                       [&](const IRect& b) { return contains(b, f); }))
        continue;
      if (!fits(f)) continue;
      // Sides against walls need no access zone; the back must be one.
      bool against[4];
      for (int s = 0; s < 4; ++s) against[s] = flush(f, s);
      if (item.against_wall) {
        const int back = n.x() > 0 ? 0 : n.x() < 0 ? 1 : n.y() > 0 ? 2 : 3;
        if (!against[back]) continue;
      }
      const IRect k{f.x0 - (against[0] ? 0 : kAccessCm),
                    f.y0 - (against[2] ? 0 : kAccessCm),
                    f.x1 + (against[1] ? 0 : kAccessCm),
                    f.y1 + (against[3] ? 0 : kAccessCm)};
      if (!access_free(k)) continue;

      SceneFurniture out;
      out.type = item.type;
      out.room = region.room;
      out.footprint = box_m(f);
      for (const ItemPart& part : item.parts) {
        const IRect r = world(part.u0, part.v0, part.u1, part.v1);
        ScenePrism p;
        p.kind = part.kind;
        p.footprint = rect_polygon(r);
        p.z_min = metres(part.z0);
        p.z_max = metres(part.z1);
        out.parts.push_back(p);
      }
      d_.furniture.push_back(out);
      placed_.push_back({f, k, d_.furniture.size() - 1});
      return true;
    }
    return false;
  }

  // The footprint is clear of door clearances, other items and their
  // access zones, walls, and lies on the floor.
  bool fits(const IRect& f) const {
    for (const Eigen::Vector4d& c : d_.keep_clear) {
      const IRect r{cm(c[0]), cm(c[1]), cm(c[2]), cm(c[3])};
      if (overlaps(f, r)) return false;
    }
    for (const Placed& p : placed_)
      if (overlaps(f, p.f) || overlaps(f, p.k)) return false;
    return !hits_walls(f) && inside_floor(f);
  }

  // The access zone holds no other item and no wall, and lies on the floor.
  bool access_free(const IRect& k) const {
    for (const Placed& p : placed_)
      if (overlaps(k, p.f)) return false;
    return !hits_walls(k) && inside_floor(k);
  }

  SceneDraft& d_;
  std::vector<Polygon2> walls_;  // floor-standing wall footprints
  std::vector<Eigen::Vector4d> wall_boxes_;
  Grid2D<std::int8_t> base_;  // 1 = free floor before furniture
  std::vector<int> free_before_, eroded_before_;
  std::vector<Placed> placed_;
};

}  // namespace

// 4-connected components of the cells where mask != 0; -1 elsewhere.
std::vector<int> label_components(const Grid2D<std::int8_t>& mask) {
  const int w = mask.width(), h = mask.height();
  std::vector<int> label(mask.size(), -1);
  int next = 0;
  std::deque<int> queue;
  for (int start = 0; start < static_cast<int>(mask.size()); ++start) {
    if (!mask[start] || label[start] >= 0) continue;
    label[start] = next;
    queue.push_back(start);
    while (!queue.empty()) {
      const int c = queue.front();
      queue.pop_front();
      const int i = c % w, j = c / w;
      const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& n : nb) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= w || n[1] >= h) continue;
        const int k = n[1] * w + n[0];
        if (mask[k] && label[k] < 0) {
          label[k] = next;
          queue.push_back(k);
        }
      }
    }
    ++next;
  }
  return label;
}

// Distance (in cells, centre to centre) from every cell with mask != 0 to
// the nearest cell with mask == 0: OpenCV's exact Euclidean transform.
std::vector<float> distance_cells(const Grid2D<std::int8_t>& mask) {
  cv::Mat src(mask.height(), mask.width(), CV_8U);
  for (int j = 0; j < mask.height(); ++j)
    for (int i = 0; i < mask.width(); ++i)
      src.at<std::uint8_t>(j, i) = mask.at(i, j) ? 255 : 0;
  cv::Mat dist;
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  std::vector<float> out(mask.size());
  for (int j = 0; j < mask.height(); ++j)
    for (int i = 0; i < mask.width(); ++i)
      out[mask.geometry().index(i, j)] = dist.at<float>(j, i);
  return out;
}

int longest_free_axis(const Grid2D<std::int8_t>& free_mask, int i0, int j0) {
  static const int dirs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  int best_dir = 0, best_run = -1;
  for (int k = 0; k < 4; ++k) {
    int run = 0, i = i0, j = j0;
    while (free_mask.geometry().inside(i + dirs[k][0], j + dirs[k][1]) &&
           free_mask.at(i + dirs[k][0], j + dirs[k][1])) {
      i += dirs[k][0];
      j += dirs[k][1];
      ++run;
    }
    if (run > best_run) {
      best_run = run;
      best_dir = k;
    }
  }
  return best_dir;
}


void furnish(SceneDraft& draft, const std::vector<FurnishRegion>& regions,
             Rng& rng) {
  Placer placer(draft);
  for (const FurnishRegion& region : regions)
    placer.furnish_region(region, rng);
}

std::string furniture_set_for_category(const std::string& category) {
  std::string c;
  for (char ch : category) c += static_cast<char>(std::tolower(ch));
  const auto has = [&](const char* s) {
    return c.find(s) != std::string::npos;
  };
  if (has("bed")) return "bedroom";
  if (has("kitchen")) return "kitchen";
  if (has("bath") || has("toilet")) return "bathroom";
  if (has("living") || has("lounge")) return "living_room";
  if (has("dining")) return "dining_room";
  if (has("storage") || has("closet")) return "storage";
  if (has("office") || has("study")) return "study";
  if (has("hall") || has("corridor") || has("lobby") || has("entr"))
    return "corridor";
  return "room";
}

Scene finish_scene(SceneDraft d, const SceneOptions& o, SceneInfo info,
                   const std::string& source_name) {
  Scene scene;
  TriangleMesh& mesh = scene.mesh;
  append_polygon(mesh, d.outline, 0.0, true);
  if (o.ceiling) append_polygon(mesh, d.outline, d.wall_height, false);
  for (const ScenePrism& w : d.walls) append_prism(mesh, w);
  for (const SceneFurniture& f : d.furniture)
    for (const ScenePrism& p : f.parts) append_prism(mesh, p);

  // Every prism of the scene, for the map and the clearance.
  std::vector<const ScenePrism*> prisms;
  for (const ScenePrism& w : d.walls) prisms.push_back(&w);
  for (const SceneFurniture& f : d.furniture)
    for (const ScenePrism& p : f.parts) prisms.push_back(&p);

  Eigen::Vector3d lo(d.outline[0].x(), d.outline[0].y(), 0.0), hi = lo;
  for (const Eigen::Vector2d& p : d.outline) {
    lo.head<2>() = lo.head<2>().cwiseMin(p);
    hi.head<2>() = hi.head<2>().cwiseMax(p);
  }
  if (o.ceiling) hi.z() = std::max(hi.z(), d.wall_height);
  for (const ScenePrism* p : prisms) {
    for (const Eigen::Vector2d& q : p->footprint) {
      lo.head<2>() = lo.head<2>().cwiseMin(q);
      hi.head<2>() = hi.head<2>().cwiseMax(q);
    }
    lo.z() = std::min(lo.z(), p->z_min);
    hi.z() = std::max(hi.z(), p->z_max);
  }

  // Ground truth: free inside the outline, occupied under everything that
  // overlaps the band, unknown elsewhere.
  const GridGeometry grid =
      scene_grid(lo.head<2>(), hi.head<2>(), o.resolution, 0.25);
  FloorMap map = make_floor_map(grid, kCellUnknown);
  paint_polygon(map.cells, d.outline, kCellFree);
  Grid2D<std::int8_t> floor(grid, 0);  // inside the walls
  paint_polygon(floor, d.outline, 1);
  const HeightBand band{o.epsilon, o.robot_height};
  for (const ScenePrism* p : prisms)
    if (band.overlaps(p->z_min, p->z_max))
      paint_convex(map.cells, p->footprint, kCellOccupied);
  for (const ScenePrism& w : d.walls)
    if (floor_standing(w)) paint_convex(floor, w.footprint, 0);

  // Room areas and the free area.
  const double cell_area = o.resolution * o.resolution;
  std::vector<long> room_cells(d.rooms.size(), 0);
  std::vector<int> room_of(grid.size(), -1);
  long free_cells = 0;
  for (int j = 0; j < grid.height; ++j)
    for (int i = 0; i < grid.width; ++i) {
      const std::size_t k = grid.index(i, j);
      free_cells += map.cells[k] == kCellFree;
      if (!floor[k]) continue;
      const Eigen::Vector2d c = grid.cell_center(i, j);
      for (std::size_t r = 0; r < d.rooms.size() && room_of[k] < 0; ++r)
        for (const Eigen::Vector4d& b : d.rooms[r].boxes)
          if (c.x() >= b[0] && c.x() <= b[2] && c.y() >= b[1] &&
              c.y() <= b[3]) {
            room_of[k] = static_cast<int>(r);
            break;
          }
      if (room_of[k] >= 0) ++room_cells[room_of[k]];
    }
  for (std::size_t r = 0; r < d.rooms.size(); ++r)
    d.rooms[r].area_m2 = tidy(room_cells[r] * cell_area);

  // Start: the free cell of room 0 farthest from any non-free cell.
  Grid2D<std::int8_t> free_mask(grid, 0);
  for (std::size_t k = 0; k < grid.size(); ++k)
    free_mask[k] = map.cells[k] == kCellFree;
  const std::vector<float> dist = distance_cells(free_mask);
  const double need = (0.5 + o.resolution) / o.resolution;  // cells
  const auto best_cell = [&](bool room0_only) {
    long best = -1;
    for (std::size_t k = 0; k < grid.size(); ++k) {
      if (!free_mask[k] || (room0_only && room_of[k] != 0)) continue;
      if (best < 0 || dist[k] > dist[best]) best = static_cast<long>(k);
    }
    return best;
  };
  long start = best_cell(true);
  if (start < 0 || dist[start] < need) start = best_cell(false);
  if (start < 0 || dist[start] < need)
    throw Error(source_name,
                "the scene has no free start pose with 0.5 m clearance");
  const int si = static_cast<int>(start % grid.width);
  const int sj = static_cast<int>(start / grid.width);
  const Eigen::Vector2d sp(tidy(grid.cell_center(si, sj).x()),
                           tidy(grid.cell_center(si, sj).y()));
  double clearance = distance_to_boundary(d.outline, sp);
  for (const ScenePrism* p : prisms)
    if (band.overlaps(p->z_min, p->z_max))
      clearance = std::min(clearance, distance_to_convex(p->footprint, sp));
  if (clearance < 0.5)
    throw Error(source_name,
                "the scene has no free start pose with 0.5 m clearance");
  const int best_dir = longest_free_axis(free_mask, si, sj);

  info.ceiling = o.ceiling;
  info.robot_height = o.robot_height;
  info.epsilon = o.epsilon;
  info.resolution = o.resolution;
  info.wall_height = d.wall_height;
  info.outer_wall_thickness = d.outer_wall_thickness;
  info.inner_wall_thickness = d.inner_wall_thickness;
  info.area_m2 = d.area_m2;
  info.free_area_m2 = tidy(free_cells * cell_area);
  info.bbox_min = lo;
  info.bbox_max = hi;
  info.start.x = sp.x();
  info.start.y = sp.y();
  info.start.yaw = best_dir * (M_PI / 2);
  info.start_clearance = tidy(clearance);
  info.outline = d.outline;
  info.rooms = std::move(d.rooms);
  info.doors = std::move(d.doors);
  info.walls = std::move(d.walls);
  info.furniture = std::move(d.furniture);
  scene.info = std::move(info);
  scene.floor_map = std::move(map);
  return scene;
}

FreeStart largest_free_start(const Grid2D<std::int8_t>& free_mask) {
  const GridGeometry& g = free_mask.geometry();
  const std::vector<int> label = label_components(free_mask);
  std::vector<long> size;
  for (int l : label)
    if (l >= 0) {
      if (l >= static_cast<int>(size.size())) size.resize(l + 1, 0);
      ++size[l];
    }
  if (size.empty()) throw Error("", "the map has no free cell");
  const int biggest = static_cast<int>(
      std::max_element(size.begin(), size.end()) - size.begin());

  // Distances on the mask padded by one non-free cell all round, so the
  // map's edge counts as an obstacle.
  GridGeometry pg = g;
  pg.width += 2;
  pg.height += 2;
  pg.origin -= Eigen::Vector2d::Constant(g.resolution);
  Grid2D<std::int8_t> padded(pg, 0);
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i)
      padded.at(i + 1, j + 1) = free_mask.at(i, j);
  const std::vector<float> dist = distance_cells(padded);
  FreeStart out;
  out.cells = size[static_cast<std::size_t>(biggest)];
  long best = -1;
  float best_dist = -1.0f;
  int lo_i = g.width, lo_j = g.height, hi_i = -1, hi_j = -1;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const std::size_t k = g.index(i, j);
      if (label[k] != biggest) continue;
      lo_i = std::min(lo_i, i);
      lo_j = std::min(lo_j, j);
      hi_i = std::max(hi_i, i);
      hi_j = std::max(hi_j, j);
      const float d = dist[pg.index(i + 1, j + 1)];
      if (d > best_dist) {
        best_dist = d;
        best = static_cast<long>(k);
      }
    }
  out.i = static_cast<int>(best % g.width);
  out.j = static_cast<int>(best / g.width);
  out.lo = {lo_i, lo_j};
  out.hi = {hi_i, hi_j};
  // The exact clearance: distance from the centre to the nearest non-free
  // cell square (padding included), searched within the transform's
  // centre distance plus one cell (the nearest square is no farther).
  const int reach = static_cast<int>(std::ceil(best_dist)) + 1;
  double clearance_cells = best_dist;
  for (int dj = -reach; dj <= reach; ++dj)
    for (int di = -reach; di <= reach; ++di) {
      const int pi = out.i + 1 + di, pj = out.j + 1 + dj;
      if (!pg.inside(pi, pj) || padded.at(pi, pj)) continue;
      // Square [di - 0.5, di + 0.5] x [dj - 0.5, dj + 0.5] seen from 0.
      const double dx = std::max(0.0, std::abs(di) - 0.5);
      const double dy = std::max(0.0, std::abs(dj) - 0.5);
      clearance_cells = std::min(clearance_cells, std::hypot(dx, dy));
    }
  out.clearance = clearance_cells * g.resolution;
  out.yaw = longest_free_axis(free_mask, out.i, out.j) * (M_PI / 2);
  return out;
}

}  // namespace ts
