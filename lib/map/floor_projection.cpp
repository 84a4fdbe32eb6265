#include "map/floor_projection.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/parse.h"
#include "info/artifact_info.h"
#include "io/octomap_io.h"

namespace ts {
namespace {

// Larger grids are almost certainly a mistake in --bounds or --resolution
// (10^8 cells = 500 m x 500 m at 0.05 m) and would exhaust memory.
constexpr double kMaxCells = 1e8;

// Slack (in cells) when snapping bounds to the lattice, so that a bound that
// is a multiple of the resolution up to rounding is not moved by one cell.
constexpr double kSnapSlack = 1e-6;

// Slack (metres) for comparing leaf extents with the band edges: a leaf that
// only touches an edge (up to floating-point noise) does not overlap it.
constexpr double kTouchSlack = 1e-9;

bool finite(double v) { return std::isfinite(v); }

// OctoMap key (at the finest depth) of coordinate `c`, clamped to the
// addressable range so that bounds far outside the tree stay valid.
octomap::key_type clamped_key(const octomap::OcTree& tree, double c) {
  const double k = std::floor(c / tree.getResolution()) + 32768.0;
  return static_cast<octomap::key_type>(std::clamp(k, 0.0, 65535.0));
}

// Cells [begin, end) along one axis whose centres origin + (i + 0.5) * res
// lie in [lo, hi); if none does, the one cell containing `centre`.
void cell_range(double lo, double hi, double centre, double origin, double res,
                int count, int* begin, int* end) {
  long b = static_cast<long>(std::ceil((lo - origin) / res - 0.5));
  long e = static_cast<long>(std::ceil((hi - origin) / res - 0.5));
  if (e <= b) {
    b = static_cast<long>(std::floor((centre - origin) / res));
    e = b + 1;
  }
  *begin = static_cast<int>(std::clamp<long>(b, 0, count));
  *end = static_cast<int>(std::clamp<long>(e, 0, count));
}

}  // namespace

void ProjectionOptions::validate() const {
  if (!finite(resolution) || !(resolution > 0.0))
    throw Error("--resolution", "must be a positive number of metres");
  if (!finite(floor_z)) throw Error("--floor-z", "must be a finite number");
  if (!finite(epsilon) || epsilon < 0.0)
    throw Error("--epsilon", "must be a finite number >= 0");
  if (!finite(margin) || margin < 0.0)
    throw Error("--margin", "must be a finite number >= 0");
  if (!finite(robot_height) || !(robot_height > epsilon))
    throw Error("--robot-height",
                "must be above epsilon (the height band is empty)");
  if (bounds) {
    const Eigen::Vector4d& b = *bounds;
    if (!b.allFinite()) throw Error("--bounds", "must be finite numbers");
    if (!(b[0] < b[2]) || !(b[1] < b[3]))
      throw Error(
          "--bounds",
          "must be min_x,min_y,max_x,max_y with min < max on both axes");
  }
}

GridGeometry projection_grid(const octomap::OcTree& tree,
                             const ProjectionOptions& options,
                             const std::string& source) {
  double min_x, min_y, max_x, max_y;
  if (options.bounds) {
    min_x = (*options.bounds)[0];
    min_y = (*options.bounds)[1];
    max_x = (*options.bounds)[2];
    max_y = (*options.bounds)[3];
  } else {
    if (tree.size() == 0)
      throw Error(
          source,
          "the octree has no known voxels; give --bounds to project it");
    double min_z, max_z;
    // getMetricMin/Max are non-const in OctoMap but only read the tree.
    auto& t = const_cast<octomap::OcTree&>(tree);
    t.getMetricMin(min_x, min_y, min_z);
    t.getMetricMax(max_x, max_y, max_z);
    min_x -= options.margin;
    min_y -= options.margin;
    max_x += options.margin;
    max_y += options.margin;
  }
  const double r = options.resolution;
  const double i0 = std::floor(min_x / r + kSnapSlack);
  const double j0 = std::floor(min_y / r + kSnapSlack);
  const double i1 = std::max(i0 + 1, std::ceil(max_x / r - kSnapSlack));
  const double j1 = std::max(j0 + 1, std::ceil(max_y / r - kSnapSlack));
  const double cells = (i1 - i0) * (j1 - j0);
  if (!(cells <= kMaxCells))
    throw Error(source, "the floor map would have " +
                            std::to_string(static_cast<long long>(i1 - i0)) +
                            " x " +
                            std::to_string(static_cast<long long>(j1 - j0)) +
                            " cells (more than 10^8); give tighter --bounds "
                            "or a coarser --resolution");
  return GridGeometry::from_lattice(i0, j0, i1, j1, r);
}

namespace {

// The projection onto a given grid (options already validated). When `top`
// is given it receives, per cell (row-major, lower row first as the map),
// the highest top (metres, floor frame) of the occupied leaves that mark the
// cell, -inf where none does.
FloorMap project_onto(const octomap::OcTree& tree,
                      const ProjectionOptions& options,
                      const GridGeometry& grid,
                      std::vector<double>* top_z = nullptr) {
  FloorMap map = make_floor_map(grid, kCellUnknown);
  if (top_z)
    top_z->assign(static_cast<std::size_t>(grid.width) * grid.height,
                  -std::numeric_limits<double>::infinity());
  if (tree.size() == 0) return map;

  const double band_lo = options.floor_z + options.epsilon;
  const double band_hi = options.floor_z + options.robot_height;
  const Eigen::Vector2d top = grid.max_corner();
  // Key box of the grid's xy extent and the band, one key wider on every
  // side (the exact overlap test is done per leaf below).
  const auto widen = [](octomap::key_type k, int d) {
    return static_cast<octomap::key_type>(
        std::clamp(static_cast<int>(k) + d, 0, 65535));
  };
  const octomap::OcTreeKey key_min(
      widen(clamped_key(tree, grid.origin.x()), -1),
      widen(clamped_key(tree, grid.origin.y()), -1),
      widen(clamped_key(tree, band_lo), -1));
  const octomap::OcTreeKey key_max(widen(clamped_key(tree, top.x()), 1),
                                   widen(clamped_key(tree, top.y()), 1),
                                   widen(clamped_key(tree, band_hi), 1));

  auto& cells = map.cells;
  for (auto it = tree.begin_leafs_bbx(key_min, key_max),
            end = tree.end_leafs_bbx();
       it != end; ++it) {
    const unsigned depth = it.getDepth();
    const octomap::OcTreeKey key = it.getKey();
    const double half = 0.5 * it.getSize();
    // Leaf centre in double precision (the iterator's point3d is float).
    const double cx = tree.keyToCoord(key[0], depth);
    const double cy = tree.keyToCoord(key[1], depth);
    const double cz = tree.keyToCoord(key[2], depth);
    if (!(cz + half > band_lo + kTouchSlack &&
          cz - half < band_hi - kTouchSlack))
      continue;
    int i_begin, i_end, j_begin, j_end;
    cell_range(cx - half, cx + half, cx, grid.origin.x(), grid.resolution,
               grid.width, &i_begin, &i_end);
    cell_range(cy - half, cy + half, cy, grid.origin.y(), grid.resolution,
               grid.height, &j_begin, &j_end);
    const bool occupied = tree.isNodeOccupied(*it);
    for (int j = j_begin; j < j_end; ++j) {
      for (int i = i_begin; i < i_end; ++i) {
        std::int8_t& c = cells.at(i, j);
        if (occupied) {
          c = kCellOccupied;
          if (top_z) {
            double& t = (*top_z)[static_cast<std::size_t>(j) * grid.width + i];
            t = std::max(t, cz + half);
          }
        } else if (c == kCellUnknown)
          c = kCellFree;
      }
    }
  }
  return map;
}

// The share of occupied cells whose highest occupied leaf top (`top`, from
// project_onto) is at most options.low_height above the floor.
double low_fraction_of(const FloorMap& map, const std::vector<double>& top,
                       const ProjectionOptions& options) {
  std::size_t occupied = 0, low = 0;
  const double limit = options.floor_z + options.low_height + kTouchSlack;
  for (int j = 0; j < map.cells.height(); ++j)
    for (int i = 0; i < map.cells.width(); ++i) {
      if (map.cells.at(i, j) != kCellOccupied) continue;
      ++occupied;
      if (top[static_cast<std::size_t>(j) * map.cells.width() + i] <= limit)
        ++low;
    }
  return occupied == 0 ? 0.0 : static_cast<double>(low) / occupied;
}

}  // namespace

double low_occupied_fraction(const octomap::OcTree& tree,
                             const ProjectionOptions& options,
                             const FloorMap& map) {
  options.validate();
  std::vector<double> top;
  const FloorMap again =
      project_onto(tree, options, map.cells.geometry(), &top);
  return low_fraction_of(again, top, options);
}

FloorMap project_floor(const octomap::OcTree& tree,
                       const ProjectionOptions& options) {
  options.validate();
  return project_onto(tree, options, projection_grid(tree, options));
}

std::string project_floor_file(const std::string& input,
                               const std::string& output,
                               const ProjectionOptions& options,
                               const std::string& provenance) {
  options.validate();
  const std::string ext = file_extension(output);
  if (ext != ".yaml" && ext != ".yml")
    throw Error(output,
                "the output must be a map_server .yaml file (the .pgm is "
                "written beside it)");
  const std::string pgm = output.substr(0, output.size() - ext.size()) + ".pgm";
  check_not_input(output, {input});
  check_not_input(pgm, {input});
  const OctreeFile file = read_octree(input);
  ProjectionOptions used = options;
  nlohmann::ordered_json floor;
  if (options.floor_auto) {
    const FloorEstimate est =
        estimate_floor(*file.tree, options.floor_estimate, input);
    used.floor_z = est.floor_z;
    if (!options.epsilon_given)
      used.epsilon = est.suggested_epsilon(options.epsilon);
    used.validate();
    floor["mode"] = "auto";
    floor["floor_z"] = used.floor_z;
    floor["epsilon"] = used.epsilon;
    floor["tilt_deg"] = est.tilt_deg;
    floor["normal"] = {est.normal.x(), est.normal.y(), est.normal.z()};
    floor["plane_z"] = est.plane_z;
    floor["spread"] = est.spread;
    floor["residual_rms"] = est.residual_rms;
    floor["inliers"] = est.inliers;
    floor["area_m2"] = est.area_m2;
    floor["points"] = est.points;
    floor["planes"] = est.planes;
    log_info(input + ": floor at z = " + format_double(used.floor_z) +
             " m, tilt " + format_double(est.tilt_deg) + " deg, spread " +
             format_double(est.spread) + " m; epsilon " +
             format_double(used.epsilon) + " m");
  } else {
    floor["mode"] = "given";
    floor["floor_z"] = used.floor_z;
    floor["epsilon"] = used.epsilon;
  }
  std::vector<double> top;
  FloorMap map = project_onto(*file.tree, used,
                              projection_grid(*file.tree, used, input), &top);
  const double low = low_fraction_of(map, top, used);
  floor["low_occupied_fraction"] = low;
  if (!options.floor_auto && low > options.low_warning_fraction)
    log_warning(input + ": " + format_double(std::round(low * 1000) / 10) +
                " % of the occupied cells hold nothing higher than " +
                format_double(used.low_height) +
                " m above the floor (z = " + format_double(used.floor_z) +
                " m): the floor height or epsilon is probably wrong; try "
                "--floor auto");
  // The estimated floor is a parameter of the map too.
  map.meta.provenance =
      options.floor_auto
          ? provenance + " floor_z_used=" + format_double(used.floor_z) +
                " epsilon_used=" + format_double(used.epsilon)
          : provenance;
  write_floor_map(output, map);
  nlohmann::ordered_json summary =
      nlohmann::ordered_json::parse(floor_map_info(map, output));
  summary["floor"] = floor;
  return summary.dump(2);
}

}  // namespace ts
