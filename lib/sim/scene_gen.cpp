#include "sim/scene_gen.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/parse.h"
#include "io/mesh.h"
#include "sim/floor_map_scene.h"
#include "sim/house_expo.h"
#include "sim/scene_build.h"

namespace ts {

namespace {

// ---- layouts in whole centimetres ----

struct CmRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int w() const { return x1 - x0; }
  int h() const { return y1 - y0; }
  long area() const { return static_cast<long>(w()) * h(); }
};

double m(int centimetres) { return centimetres / 100.0; }
Eigen::Vector4d box_m(const CmRect& r) {
  return {m(r.x0), m(r.y0), m(r.x1), m(r.y1)};
}

// The union area (cm^2) of `rects` inside `clip`, exact by coordinate
// compression.
long union_area(const std::vector<CmRect>& rects, const CmRect& clip) {
  std::vector<int> xs = {clip.x0, clip.x1}, ys = {clip.y0, clip.y1};
  std::vector<CmRect> in;
  for (const CmRect& r : rects) {
    const CmRect c{std::max(r.x0, clip.x0), std::max(r.y0, clip.y0),
                   std::min(r.x1, clip.x1), std::min(r.y1, clip.y1)};
    if (c.x0 >= c.x1 || c.y0 >= c.y1) continue;
    in.push_back(c);
    xs.push_back(c.x0);
    xs.push_back(c.x1);
    ys.push_back(c.y0);
    ys.push_back(c.y1);
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  long total = 0;
  for (std::size_t a = 0; a + 1 < xs.size(); ++a)
    for (std::size_t b = 0; b + 1 < ys.size(); ++b) {
      const int cx = xs[a], cy = ys[b];
      for (const CmRect& r : in)
        if (r.x0 <= cx && cx < r.x1 && r.y0 <= cy && cy < r.y1) {
          total += static_cast<long>(xs[a + 1] - xs[a]) * (ys[b + 1] - ys[b]);
          break;
        }
    }
  return total;
}

// A layout: the outline as disjoint rectangles (and as a polygon), cut
// into leaves, each leaf belonging to a room.
struct Plan {
  std::vector<CmRect> pieces;
  std::vector<Eigen::Vector2i> outline;  // counter-clockwise, cm
  std::vector<CmRect> leaves;
  std::vector<int> room;  // of each leaf
  int rooms = 0;
  std::vector<std::string> types;  // of each room
};

// The piece of boundary two leaves share (positive length).
struct Shared {
  int a = 0, b = 0;       // leaves
  bool vertical = false;  // on the line x = line (else y = line)
  int line = 0, s0 = 0, s1 = 0;
  int length() const { return s1 - s0; }
};

bool shared_boundary(const CmRect& a, const CmRect& b, Shared& s) {
  const auto overlap = [](int a0, int a1, int b0, int b1, int& lo, int& hi) {
    lo = std::max(a0, b0);
    hi = std::min(a1, b1);
    return hi > lo;
  };
  if (a.x1 == b.x0 || b.x1 == a.x0) {
    s.vertical = true;
    s.line = a.x1 == b.x0 ? a.x1 : a.x0;
    return overlap(a.y0, a.y1, b.y0, b.y1, s.s0, s.s1);
  }
  if (a.y1 == b.y0 || b.y1 == a.y0) {
    s.vertical = false;
    s.line = a.y1 == b.y0 ? a.y1 : a.y0;
    return overlap(a.x0, a.x1, b.x0, b.x1, s.s0, s.s1);
  }
  return false;
}

// a and b (sharing boundary s) form an L: one's side spans the other's
// and they are flush at exactly one end.
bool forms_l(const CmRect& a, const CmRect& b, const Shared& s) {
  const int a0 = s.vertical ? a.y0 : a.x0, a1 = s.vertical ? a.y1 : a.x1;
  const int b0 = s.vertical ? b.y0 : b.x0, b1 = s.vertical ? b.y1 : b.x1;
  const bool spans = (a0 <= b0 && b1 <= a1) || (b0 <= a0 && a1 <= b1);
  return spans && ((a0 == b0) != (a1 == b1)) && s.length() >= 150;
}

struct Dimensions {
  int height = 270, door_height = 205, outer = 18, inner = 12;  // cm
};

// Wall dimensions from their own random stream; options override.
Dimensions draw_dimensions(const SceneOptions& o, Rng& rng, bool office) {
  Dimensions d;
  d.height = 250 + 5 * static_cast<int>(rng.uniform_int(0, 10));
  d.door_height = static_cast<int>(rng.uniform_int(200, 210));
  d.outer = 2 * static_cast<int>(rng.uniform_int(7, 10));
  d.inner = 2 * static_cast<int>(rng.uniform_int(5, office ? 6 : 7));
  if (o.wall_height > 0)
    d.height = static_cast<int>(std::lround(o.wall_height * 100));
  d.door_height = std::min(d.door_height, d.height - 10);
  if (o.wall_thickness > 0)
    d.outer = 2 * static_cast<int>(std::lround(o.wall_thickness * 50));
  if (o.inner_wall_thickness > 0)
    d.inner = 2 * static_cast<int>(std::lround(o.inner_wall_thickness * 50));
  return d;
}

// ---- apartments: recursive splits of a rectangle or an L ----

struct ApartmentConfig {
  double min_area, max_area;
  int min_rooms, max_rooms;
  double l_chance;
  int min_side;     // cm, smallest room side
  int max_merges;   // L-shaped rooms made of two leaves
  int extra_doors;  // at most, beyond the spanning tree
};

ApartmentConfig apartment_config(ScenePreset p) {
  const PresetLimits l = preset_limits(p);
  switch (p) {
    case ScenePreset::kSmall:
      return {l.min_area_m2, l.max_area_m2, l.min_rooms, l.max_rooms,
              0.3,           200,           0,           0};
    case ScenePreset::kMedium:
      return {l.min_area_m2, l.max_area_m2, l.min_rooms, l.max_rooms,
              0.35,          200,           1,           1};
    default:
      return {l.min_area_m2, l.max_area_m2, l.min_rooms, l.max_rooms,
              0.4,           240,           2,           2};
  }
}

const std::vector<std::string>& apartment_types(int rooms) {
  static const std::vector<std::vector<std::string>> table = {
      {"studio"},
      {"living_room", "bedroom"},
      {"living_room", "bedroom", "bathroom"},
      {"living_room", "bedroom", "kitchen", "bathroom"},
      {"living_room", "bedroom", "bedroom", "kitchen", "bathroom"},
      {"living_room", "bedroom", "bedroom", "kitchen", "study", "bathroom"},
      {"living_room", "bedroom", "bedroom", "bedroom", "kitchen", "study",
       "bathroom"},
      {"living_room", "dining_room", "bedroom", "bedroom", "bedroom", "kitchen",
       "study", "bathroom"},
      {"living_room", "dining_room", "bedroom", "bedroom", "bedroom", "kitchen",
       "study", "bathroom", "bathroom"},
  };
  return table[std::clamp(rooms, 1, 9) - 1];
}

// Outline pieces and polygon of a W x D rectangle, or of the W x D box
// with the corner box nx x ny removed at corner `corner` (0 top right, 1
// top left, 2 bottom left, 3 bottom right), cut into two pieces along the
// notch (`cut_vertical`: along x = notch edge, else y = notch edge).
void make_outline(int W, int D, bool l_shape, int nx, int ny, int corner,
                  bool cut_vertical, Plan& plan) {
  if (!l_shape) {
    plan.pieces = {{0, 0, W, D}};
    plan.outline = {{0, 0}, {W, 0}, {W, D}, {0, D}};
    return;
  }
  // Build for corner 0 and mirror.
  const int xn = W - nx, yn = D - ny;
  std::vector<Eigen::Vector2i> poly = {{0, 0},   {W, 0},  {W, yn},
                                       {xn, yn}, {xn, D}, {0, D}};
  std::vector<CmRect> pieces =
      cut_vertical ? std::vector<CmRect>{{0, 0, xn, D}, {xn, 0, W, yn}}
                   : std::vector<CmRect>{{0, 0, W, yn}, {0, yn, xn, D}};
  const bool mx = corner == 1 || corner == 2, my = corner == 2 || corner == 3;
  for (Eigen::Vector2i& p : poly) {
    if (mx) p.x() = W - p.x();
    if (my) p.y() = D - p.y();
  }
  if (mx != my) std::reverse(poly.begin(), poly.end());  // keep CCW
  for (CmRect& r : pieces) {
    if (mx) r = {W - r.x1, r.y0, W - r.x0, r.y1};
    if (my) r = {r.x0, D - r.y1, r.x1, D - r.y0};
  }
  plan.pieces = pieces;
  plan.outline = poly;
}

// One attempt at an apartment layout; false when the draw does not work
// out (the caller draws again).
bool apartment_plan(const ApartmentConfig& c, Rng& rng, Plan& plan) {
  const double span = c.max_area - c.min_area;
  const double target =
      rng.uniform(c.min_area + 0.1 * span, c.max_area - 0.1 * span) * 1e4;
  const bool l_shape = rng.chance(c.l_chance);
  const double aspect = rng.uniform(1.0, 1.6);
  const double fx = rng.uniform(0.3, 0.5), fy = rng.uniform(0.3, 0.5);
  const int corner = static_cast<int>(rng.uniform_int(0, 3));
  const bool cut_vertical = rng.chance(0.5);
  const double box_area = l_shape ? target / (1 - fx * fy) : target;
  int W = static_cast<int>(std::lround(std::sqrt(box_area * aspect)));
  int D = static_cast<int>(std::lround(box_area / W));
  if (rng.chance(0.5)) std::swap(W, D);
  make_outline(W, D, l_shape, static_cast<int>(std::lround(W * fx)),
               static_cast<int>(std::lround(D * fy)), corner, cut_vertical,
               plan);
  for (const CmRect& p : plan.pieces)
    if (std::min(p.w(), p.h()) < c.min_side) return false;

  const int rooms = static_cast<int>(rng.uniform_int(c.min_rooms, c.max_rooms));
  int merges = static_cast<int>(rng.uniform_int(0, c.max_merges));
  // A one-room L is the two pieces merged.
  if (l_shape && rooms == 1) merges = 1;
  const int want_leaves = rooms + merges;
  plan.leaves = plan.pieces;
  while (static_cast<int>(plan.leaves.size()) < want_leaves) {
    // Split a leaf chosen with probability proportional to its area.
    std::vector<int> can;
    double total = 0;
    for (std::size_t k = 0; k < plan.leaves.size(); ++k)
      if (std::max(plan.leaves[k].w(), plan.leaves[k].h()) >= 2 * c.min_side) {
        can.push_back(static_cast<int>(k));
        total += plan.leaves[k].area();
      }
    if (can.empty()) return false;
    double pick = rng.uniform() * total;
    int k = can.back();
    for (int i : can) {
      pick -= plan.leaves[i].area();
      if (pick < 0) {
        k = i;
        break;
      }
    }
    const CmRect r = plan.leaves[k];
    bool split_x = r.w() > r.h();
    if (std::max(r.w(), r.h()) < 1.25 * std::min(r.w(), r.h()))
      split_x = rng.chance(0.5);
    if ((split_x ? r.w() : r.h()) < 2 * c.min_side) split_x = !split_x;
    const int len = split_x ? r.w() : r.h();
    const int at =
        std::clamp(static_cast<int>(std::lround(len * rng.uniform(0.35, 0.65))),
                   c.min_side, len - c.min_side);
    CmRect a = r, b = r;
    if (split_x) {
      a.x1 = b.x0 = r.x0 + at;
    } else {
      a.y1 = b.y0 = r.y0 + at;
    }
    plan.leaves[k] = a;
    plan.leaves.push_back(b);
  }
  // Rooms: one per leaf, then merge pairs into L-shaped rooms.
  const int n = static_cast<int>(plan.leaves.size());
  plan.room.resize(n);
  for (int k = 0; k < n; ++k) plan.room[k] = k;
  std::vector<int> size(n, 1);
  for (int done = 0; done < merges; ++done) {
    std::vector<std::pair<int, int>> cand;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        Shared s;
        if (size[plan.room[a]] == 1 && size[plan.room[b]] == 1 &&
            shared_boundary(plan.leaves[a], plan.leaves[b], s) &&
            forms_l(plan.leaves[a], plan.leaves[b], s))
          cand.emplace_back(a, b);
      }
    if (cand.empty()) break;
    const auto [a, b] = cand[rng.uniform_int(0, cand.size() - 1)];
    const int ra = plan.room[a], rb = plan.room[b];
    for (int& r : plan.room)
      if (r == rb) r = ra;
    size[ra] = 2;
    size[rb] = 0;
  }
  // Renumber the rooms by decreasing area (room 0 = the largest) and give
  // them their types.
  std::map<int, long> area;
  for (int k = 0; k < n; ++k) area[plan.room[k]] += plan.leaves[k].area();
  std::vector<std::pair<long, int>> order;
  for (const auto& [r, a] : area) order.emplace_back(-a, r);
  std::sort(order.begin(), order.end());
  plan.rooms = static_cast<int>(order.size());
  if (plan.rooms < c.min_rooms || plan.rooms > c.max_rooms) return false;
  std::map<int, int> renumber;
  for (std::size_t k = 0; k < order.size(); ++k)
    renumber[order[k].second] = static_cast<int>(k);
  for (int& r : plan.room) r = renumber[r];
  plan.types = apartment_types(plan.rooms);
  return true;
}

// ---- office: a corridor spine with rooms on both sides ----

bool office_plan(Rng& rng, Plan& plan) {
  const PresetLimits lim = preset_limits(ScenePreset::kOffice);
  const double span = lim.max_area_m2 - lim.min_area_m2;
  const double target = rng.uniform(lim.min_area_m2 + 0.08 * span,
                                    lim.max_area_m2 - 0.08 * span) *
                        1e4;
  const int D = static_cast<int>(rng.uniform_int(1400, 2000));
  const int W = static_cast<int>(std::lround(target / D));
  const int c = 2 * static_cast<int>(rng.uniform_int(90, 120));  // corridor
  const int y0 = (D - c) / 2 + static_cast<int>(rng.uniform_int(-100, 100));
  const int y1 = y0 + c;
  plan.pieces = {{0, 0, W, D}};
  plan.outline = {{0, 0}, {W, 0}, {W, D}, {0, D}};
  plan.leaves = {{0, y0, W, y1}};  // the spine
  std::vector<std::pair<int, int>> spans = {{0, W}};
  if (W >= 3600) {  // a cross corridor through both rows of rooms
    const int x0 =
        static_cast<int>(rng.uniform_int(W * 35 / 100, W * 65 / 100 - c));
    plan.leaves.push_back({x0, 0, x0 + c, y0});
    plan.leaves.push_back({x0, y1, x0 + c, D});
    spans = {{0, x0}, {x0 + c, W}};
  }
  const int corridor_leaves = static_cast<int>(plan.leaves.size());
  for (const auto& row : {std::make_pair(0, y0), std::make_pair(y1, D)})
    for (const auto& [xa, xb] : spans) {
      int x = xa;
      while (x < xb) {
        int w = rng.chance(0.15) ? static_cast<int>(rng.uniform_int(800, 1200))
                                 : static_cast<int>(rng.uniform_int(300, 550));
        if (xb - (x + w) < 300) w = xb - x;
        plan.leaves.push_back({x, row.first, x + w, row.second});
        x += w;
      }
    }
  const int n = static_cast<int>(plan.leaves.size());
  plan.room.assign(n, 0);
  plan.rooms = 1 + n - corridor_leaves;
  plan.types = {"corridor"};
  std::vector<int> offices;
  for (int k = corridor_leaves; k < n; ++k) {
    const int r = k - corridor_leaves + 1;
    plan.room[k] = r;
    const bool open = plan.leaves[k].w() >= 800;
    plan.types.push_back(open ? "open_office" : "office");
    if (!open) offices.push_back(r);
  }
  if (offices.size() < 4) return false;
  // A meeting room (the largest office), a kitchen, a toilet (the
  // smallest) and, on big floors, a storage room.
  const auto area = [&](int r) {
    return plan.leaves[r - 1 + corridor_leaves].area();
  };
  std::sort(offices.begin(), offices.end(), [&](int a, int b) {
    return area(a) != area(b) ? area(a) > area(b) : a < b;
  });
  plan.types[offices.front()] = "meeting_room";
  plan.types[offices.back()] = "toilet";
  offices.erase(offices.begin());
  offices.pop_back();
  const auto take = [&](const char* type) {
    const std::size_t k = rng.uniform_int(0, offices.size() - 1);
    plan.types[offices[k]] = type;
    offices.erase(offices.begin() + static_cast<long>(k));
  };
  take("kitchen");
  if (offices.size() >= 8) take("storage");
  return true;
}

// ---- from a plan to walls, doors and rooms ----

struct DoorPlan {
  int seg = 0;  // index into the shared segments
  int d0 = 0, width = 0;
};

// Builds the draft from a plan: doors on a spanning tree of the room
// adjacency (edges at room 0 first when `hub`), `extra` more doors, the
// interior walls with the door openings and lintels, the outer walls,
// rooms and furnishing regions. False when no tree reaches every room or
// the area misses the preset's range.
bool build_draft(const Plan& plan, const Dimensions& dim, double min_area,
                 double max_area, bool hub, int extra, Rng& rng,
                 SceneDraft& draft, std::vector<FurnishRegion>& regions) {
  const int n = static_cast<int>(plan.leaves.size());
  std::vector<Shared> segs;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      Shared s;
      if (plan.room[a] != plan.room[b] &&
          shared_boundary(plan.leaves[a], plan.leaves[b], s)) {
        s.a = a;
        s.b = b;
        segs.push_back(s);
      }
    }
  // Door-able room pairs and their longest segment.
  const int margin = dim.inner / 2 + 20;
  std::map<std::pair<int, int>, int> best;
  for (int k = 0; k < static_cast<int>(segs.size()); ++k) {
    if (segs[k].length() < 80 + 2 * margin) continue;
    int ra = plan.room[segs[k].a], rb = plan.room[segs[k].b];
    if (ra > rb) std::swap(ra, rb);
    const auto it = best.find({ra, rb});
    if (it == best.end() || segs[it->second].length() < segs[k].length())
      best[{ra, rb}] = k;
  }
  std::vector<std::pair<double, std::pair<int, int>>> edges;
  for (const auto& [pair, seg] : best) {
    const double bonus = hub && pair.first == 0 ? 10.0 : 0.0;
    edges.push_back(
        {rng.uniform() - bonus - (pair.first == 0 ? 0.3 : 0.0), pair});
  }
  std::sort(edges.begin(), edges.end());
  std::vector<int> parent(plan.rooms);
  for (int r = 0; r < plan.rooms; ++r) parent[r] = r;
  const std::function<int(int)> root = [&](int r) {
    return parent[r] == r ? r : parent[r] = root(parent[r]);
  };
  std::vector<std::pair<int, int>> door_pairs, spare;
  for (const auto& [key, pair] : edges) {
    const int a = root(pair.first), b = root(pair.second);
    if (a != b) {
      parent[a] = b;
      door_pairs.push_back(pair);
    } else {
      spare.push_back(pair);
    }
  }
  if (static_cast<int>(door_pairs.size()) != plan.rooms - 1) return false;
  const int more = static_cast<int>(rng.uniform_int(0, extra));
  for (int k = 0; k < more && !spare.empty(); ++k) {
    const std::size_t i = rng.uniform_int(0, spare.size() - 1);
    door_pairs.push_back(spare[i]);
    spare.erase(spare.begin() + static_cast<long>(i));
  }
  std::map<int, DoorPlan> door_on;  // segment -> door
  std::vector<DoorPlan> doors;
  for (const auto& pair : door_pairs) {
    DoorPlan d;
    d.seg = best.at(pair);
    const Shared& s = segs[d.seg];
    d.width = static_cast<int>(
        rng.uniform_int(80, std::min(100, s.length() - 2 * margin)));
    d.d0 = static_cast<int>(
        rng.uniform_int(s.s0 + margin, s.s1 - margin - d.width));
    door_on[d.seg] = d;
    doors.push_back(d);
  }

  // Interior walls along every shared segment, each end pushed half a wall
  // into the wall it meets; openings cut where the doors are.
  const int half = dim.inner / 2;
  std::vector<CmRect> inner_boxes;
  const auto wall_box = [&](const Shared& s, int from, int to) {
    return s.vertical ? CmRect{s.line - half, from, s.line + half, to}
                      : CmRect{from, s.line - half, to, s.line + half};
  };
  const auto add_prism = [&](const CmRect& r, int z0, int z1,
                             const char* kind) {
    ScenePrism p;
    p.kind = kind;
    p.footprint = box_polygon(m(r.x0), m(r.y0), m(r.x1), m(r.y1));
    p.z_min = m(z0);
    p.z_max = m(z1);
    draft.walls.push_back(p);
  };
  draft.outline.clear();
  for (const Eigen::Vector2i& p : plan.outline)
    draft.outline.emplace_back(m(p.x()), m(p.y()));
  draft.walls =
      walls_outside(draft.outline, m(dim.outer), m(dim.height), "outer_wall");
  for (int k = 0; k < static_cast<int>(segs.size()); ++k) {
    const Shared& s = segs[k];
    const auto door = door_on.find(k);
    std::vector<std::pair<int, int>> runs;
    if (door == door_on.end()) {
      runs = {{s.s0 - half, s.s1 + half}};
    } else {
      const DoorPlan& d = door->second;
      runs = {{s.s0 - half, d.d0}, {d.d0 + d.width, s.s1 + half}};
    }
    for (const auto& [from, to] : runs) {
      inner_boxes.push_back(wall_box(s, from, to));
      add_prism(inner_boxes.back(), 0, dim.height, "inner_wall");
    }
    if (door != door_on.end()) {
      const DoorPlan& d = door->second;
      const CmRect opening = wall_box(s, d.d0, d.d0 + d.width);
      add_prism(opening, dim.door_height, dim.height, "lintel");
      SceneDoor out;
      out.room_a = std::min(plan.room[s.a], plan.room[s.b]);
      out.room_b = std::max(plan.room[s.a], plan.room[s.b]);
      out.opening = box_m(opening);
      out.width = m(d.width);
      out.height = m(dim.door_height);
      draft.doors.push_back(out);
      const CmRect clear = s.vertical
                               ? CmRect{s.line - 100, d.d0 - 10, s.line + 100,
                                        d.d0 + d.width + 10}
                               : CmRect{d.d0 - 10, s.line - 100,
                                        d.d0 + d.width + 10, s.line + 100};
      draft.keep_clear.push_back(box_m(clear));
    }
  }

  // Exact floor area inside the walls.
  long floor_cm2 = 0;
  for (const CmRect& p : plan.pieces)
    floor_cm2 += p.area() - union_area(inner_boxes, p);
  draft.area_m2 = floor_cm2 / 1e4;
  if (draft.area_m2 < min_area || draft.area_m2 > max_area) return false;
  draft.wall_height = m(dim.height);
  draft.outer_wall_thickness = m(dim.outer);
  draft.inner_wall_thickness = m(dim.inner);

  // Rooms, named by type ("bedroom_2" when there are several).
  std::map<std::string, int> count, seen;
  for (const std::string& type : plan.types) ++count[type];
  draft.rooms.assign(plan.rooms, SceneRoom());
  regions.assign(plan.rooms, FurnishRegion());
  for (int r = 0; r < plan.rooms; ++r) {
    const std::string& type = plan.types[r];
    draft.rooms[r].type = type;
    draft.rooms[r].name =
        count[type] > 1 ? type + "_" + std::to_string(++seen[type]) : type;
    regions[r].room = r;
    regions[r].set = type;
  }
  const auto on_floor = [&](int x, int y) {
    for (const CmRect& p : plan.pieces)
      if (p.x0 < x && x < p.x1 && p.y0 < y && y < p.y1) return true;
    return false;
  };
  for (int k = 0; k < n; ++k) {
    const CmRect& leaf = plan.leaves[k];
    const int r = plan.room[k];
    draft.rooms[r].boxes.push_back(box_m(leaf));
    // The part of the leaf clear of the interior walls on its sides: a
    // side is interior if the floor continues beyond any part of it.
    const auto interior = [&](int side) {
      const bool vertical = side < 2;  // the west and east sides run along y
      const int len = vertical ? leaf.h() : leaf.w();
      for (int step = 0;; step += 10) {
        const int at = std::min(step, len - 1);
        const int x =
            vertical ? (side == 0 ? leaf.x0 - 1 : leaf.x1 + 1) : leaf.x0 + at;
        const int y =
            vertical ? leaf.y0 + at : (side == 2 ? leaf.y0 - 1 : leaf.y1 + 1);
        if (on_floor(x, y)) return true;
        if (at >= len - 1) return false;
      }
    };
    const CmRect in{
        leaf.x0 + (interior(0) ? half : 0), leaf.y0 + (interior(2) ? half : 0),
        leaf.x1 - (interior(1) ? half : 0), leaf.y1 - (interior(3) ? half : 0)};
    regions[r].boxes.push_back(box_m(in));
    const Eigen::Vector2d a(m(in.x0), m(in.y0)), b(m(in.x1), m(in.y0)),
        c(m(in.x1), m(in.y1)), d(m(in.x0), m(in.y1));
    regions[r].sides.push_back({a, b, {0, 1}});
    regions[r].sides.push_back({b, c, {-1, 0}});
    regions[r].sides.push_back({c, d, {0, -1}});
    regions[r].sides.push_back({d, a, {1, 0}});
  }
  return true;
}

}  // namespace

ScenePreset parse_preset(const std::string& name) {
  if (name == "small") return ScenePreset::kSmall;
  if (name == "medium") return ScenePreset::kMedium;
  if (name == "large") return ScenePreset::kLarge;
  if (name == "office") return ScenePreset::kOffice;
  throw Error("--preset", "unknown preset '" + name +
                              "' (expected small, medium, large or office)");
}

const char* preset_name(ScenePreset p) {
  switch (p) {
    case ScenePreset::kSmall:
      return "small";
    case ScenePreset::kMedium:
      return "medium";
    case ScenePreset::kLarge:
      return "large";
    case ScenePreset::kOffice:
      return "office";
  }
  return "";
}

PresetLimits preset_limits(ScenePreset p) {
  switch (p) {
    case ScenePreset::kSmall:
      return {20, 30, 1, 2};
    case ScenePreset::kMedium:
      return {50, 70, 3, 5};
    case ScenePreset::kLarge:
      return {100, 200, 6, 9};
    case ScenePreset::kOffice:
      return {500, 1000, 10, 80};
  }
  return {};
}

void SceneOptions::validate() const {
  if (!(wall_height == 0 || (wall_height >= 2.2 && wall_height <= 10)))
    throw Error("--wall-height",
                "must be 0 (drawn from the seed) or 2.2 to 10 m (doors are "
                "2.0-2.1 m high)");
  if (!(wall_thickness == 0 || (wall_thickness >= 0.02 && wall_thickness <= 1)))
    throw Error("--wall-thickness",
                "must be 0 (drawn from the seed) or 0.02 to 1 m");
  if (!(inner_wall_thickness == 0 ||
        (inner_wall_thickness >= 0.02 && inner_wall_thickness <= 1)))
    throw Error("--inner-wall-thickness",
                "must be 0 (drawn from the seed) or 0.02 to 1 m");
  if (!(robot_height > 0 && robot_height <= 1.95))
    throw Error("--robot-height",
                "must be in (epsilon, 1.95] m (below every door lintel)");
  if (!(epsilon >= 0.02 && epsilon < robot_height))
    throw Error("--epsilon",
                "must be at least 0.02 m (rugs are floor) and below "
                "--robot-height");
  if (!(resolution >= 0.01 && resolution <= 0.5))
    throw Error("--resolution", "must be 0.01 to 0.5 m");
}

Scene generate_scene(ScenePreset preset, const SceneOptions& options) {
  options.validate();
  const bool office = preset == ScenePreset::kOffice;
  Rng dims_rng(Rng::derive(options.seed, 3));
  const Dimensions dim = draw_dimensions(options, dims_rng, office);
  Rng rng(Rng::derive(options.seed, 1));
  const PresetLimits lim = preset_limits(preset);
  for (int attempt = 0; attempt < 200; ++attempt) {
    Plan plan;
    bool ok;
    int extra = 0;
    if (office) {
      ok = office_plan(rng, plan);
      extra = 4;
    } else {
      const ApartmentConfig c = apartment_config(preset);
      ok = apartment_plan(c, rng, plan);
      extra = c.extra_doors;
    }
    SceneDraft draft;
    std::vector<FurnishRegion> regions;
    if (!ok || !build_draft(plan, dim, lim.min_area_m2, lim.max_area_m2, office,
                            extra, rng, draft, regions))
      continue;
    if (options.furnish) {
      Rng furniture_rng(Rng::derive(options.seed, 2));
      furnish(draft, regions, furniture_rng);
    }
    SceneInfo info;
    info.source = "preset";
    info.preset = preset_name(preset);
    info.seed = options.seed;
    info.furnished = options.furnish;
    return finish_scene(std::move(draft), options, std::move(info),
                        std::string("--preset ") + preset_name(preset));
  }
  throw Error("--preset", std::string("could not lay out a '") +
                              preset_name(preset) + "' scene for seed " +
                              std::to_string(options.seed));
}

// ---- the scene folder ----

namespace {

struct stat stat_of(const std::string& path, bool& exists) {
  struct stat st {};
  exists = stat(path.c_str(), &st) == 0;
  return st;
}

bool folder_is_empty(const std::string& dir) {
  DIR* d = opendir(dir.c_str());
  if (!d) return false;
  bool empty = true;
  while (const dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name != "." && name != "..") {
      empty = false;
      break;
    }
  }
  closedir(d);
  return empty;
}

std::string strip_slashes(std::string dir) {
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir;
}

// The files of a scene folder, in writing order (scene.json last).
std::vector<std::string> scene_files(const std::string& mesh_format) {
  return {"scene." + mesh_format, "floor.pgm", "floor.yaml", "scene.json"};
}

// Throws unless `dir` can receive a scene (see write_scene_folder).
bool check_output_folder(const std::string& dir, bool force,
                         const std::string& mesh_format,
                         const std::vector<std::string>& inputs) {
  if (dir.empty()) throw Error("", "empty output folder name");
  if (mesh_format != "obj" && mesh_format != "ply")
    throw Error("--mesh-format",
                "must be obj or ply, got '" + mesh_format + "'");
  const std::string parent = parent_path(dir);
  bool exists = false;
  struct stat st = stat_of(parent, exists);
  if (!exists || !S_ISDIR(st.st_mode))
    throw Error(dir, "the parent folder '" + parent + "' does not exist");
  st = stat_of(dir, exists);
  if (exists && !S_ISDIR(st.st_mode))
    throw Error(dir, "exists and is not a folder");
  const bool filled = exists && !folder_is_empty(dir);
  if (filled && !force)
    throw Error(dir,
                "the output folder exists and is not empty (--force replaces "
                "its scene files)");
  for (const std::string& f : scene_files(mesh_format)) {
    const std::string path = dir + "/" + f;
    for (const std::string& in : inputs) check_not_input(path, {in});
  }
  return filled;
}

void write_files(const Scene& scene, const std::string& dir,
                 const std::string& mesh_format,
                 const std::string& provenance) {
  write_mesh(dir + "/scene." + mesh_format, scene.mesh,
             provenance + "\nfloor frame: +z up, floor at z = 0, metres");
  write_floor_map(dir + "/floor.yaml", scene.floor_map);
  write_scene_info(dir + "/scene.json", scene.info);
}

}  // namespace

void write_scene_folder(Scene scene, const std::string& dir_in, bool force,
                        const std::string& mesh_format,
                        const std::string& provenance,
                        const std::vector<std::string>& inputs) {
  const std::string dir = strip_slashes(dir_in);
  const bool filled = check_output_folder(dir, force, mesh_format, inputs);
  scene.info.provenance = provenance;
  scene.info.mesh_file = "scene." + mesh_format;
  scene.info.floor_map_file = "floor.yaml";
  scene.floor_map.meta.provenance = provenance;
  if (filled) {  // --force: replace the files one by one, scene.json last
    write_files(scene, dir, mesh_format, provenance);
    return;
  }
  // A fresh folder: write into a temporary sibling, then rename it into
  // place (over an empty folder, or nothing).
  const std::string parent = parent_path(dir);
  const auto slash = dir.find_last_of('/');
  const std::string name =
      slash == std::string::npos ? dir : dir.substr(slash + 1);
  std::string tmpl = parent + "/." + name + ".tmp.XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data()))
    throw Error(dir, std::string("cannot create a folder in '") + parent +
                         "': " + std::strerror(errno));
  const std::string tmp = buf.data();
  const mode_t mask = umask(0);
  umask(mask);
  chmod(tmp.c_str(), 0777 & ~mask);
  const auto cleanup = [&] {
    for (const std::string& f : scene_files(mesh_format))
      std::remove((tmp + "/" + f).c_str());
    rmdir(tmp.c_str());
  };
  try {
    write_files(scene, tmp, mesh_format, provenance);
  } catch (const Error& e) {
    cleanup();
    throw Error(dir, e.what());
  }
  if (std::rename(tmp.c_str(), dir.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    cleanup();
    throw Error(dir, "cannot move the scene folder into place: " + reason);
  }
}

std::string scene_summary(const Scene& scene, const std::string& dir) {
  const SceneInfo& s = scene.info;
  nlohmann::ordered_json j;
  j["output"] = dir;
  j["source"] = s.source;
  j["preset"] = s.preset.empty() ? nlohmann::ordered_json(nullptr)
                                 : nlohmann::ordered_json(s.preset);
  j["plan"] = s.plan.empty() ? nlohmann::ordered_json(nullptr)
                             : nlohmann::ordered_json(s.plan);
  j["seed"] = s.seed;
  j["area_m2"] = s.area_m2;
  j["free_area_m2"] = s.free_area_m2;
  j["rooms"] = s.rooms.size();
  j["doors"] = s.doors.size();
  j["furniture"] = s.furniture.size();
  j["triangles"] = scene.mesh.triangle_count();
  j["wall_height"] = s.wall_height;
  j["floor_map"] = {{"width", scene.floor_map.cells.width()},
                    {"height", scene.floor_map.cells.height()},
                    {"resolution", scene.floor_map.cells.resolution()}};
  j["start"] = {{"x", s.start.x},
                {"y", s.start.y},
                {"yaw", s.start.yaw},
                {"clearance", s.start_clearance}};
  return j.dump(2);
}

std::string run_scene_gen(const SceneGenRequest& r) {
  if (r.preset.empty() + r.house_expo.empty() + r.floor_map.empty() != 2)
    throw Error("",
                "give exactly one of --preset, --house-expo and --floor-map");
  r.options.validate();
  std::vector<std::string> inputs;
  if (!r.house_expo.empty()) inputs.push_back(r.house_expo);
  FloorMap floor_map;
  if (!r.floor_map.empty()) {
    // Read before the folder check so that the image is an input too.
    floor_map = read_floor_map(r.floor_map);
    inputs.push_back(r.floor_map);
    inputs.push_back(resolve_beside(r.floor_map, floor_map.meta.image));
  }
  // Fail before the work when the folder cannot take the scene.
  check_output_folder(strip_slashes(r.output), r.force, r.mesh_format, inputs);
  Scene scene;
  if (!r.preset.empty()) {
    scene = generate_scene(parse_preset(r.preset), r.options);
  } else if (!r.floor_map.empty()) {
    scene = extrude_floor_map(floor_map, r.options, r.robot_radius,
                              r.floor_map);
  } else {
    scene = extrude_house_expo(read_house_expo(r.house_expo), r.options,
                               r.house_expo);
  }
  const std::string summary = scene_summary(scene, r.output);
  log_info("scene: " + std::to_string(scene.info.rooms.size()) + " rooms, " +
           std::to_string(scene.info.furniture.size()) + " furniture items, " +
           std::to_string(scene.mesh.triangle_count()) + " triangles, " +
           format_double(scene.info.area_m2) + " m^2");
  write_scene_folder(std::move(scene), r.output, r.force, r.mesh_format,
                     r.provenance, inputs);
  return summary;
}

}  // namespace ts
