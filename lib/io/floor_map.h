#pragma once
// 2D floor occupancy maps in the ROS map_server convention: a YAML file
// (image, resolution, origin, negate, occupied_thresh, free_thresh, mode)
// beside an 8-bit image. Values follow nav_msgs/OccupancyGrid: 0 free,
// 100 occupied, -1 unknown (1..99 in "scale" mode); row 0 is the lowest image
// row (the image is flipped vertically on reading, as map_server does).

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/grid2d.h"

namespace ts {

constexpr std::int8_t kCellFree = 0;
constexpr std::int8_t kCellOccupied = 100;
constexpr std::int8_t kCellUnknown = -1;

enum class MapMode { kTrinary, kScale, kRaw };

// The keys of a map_server YAML file.
struct MapYaml {
  std::string image;         // as written in the YAML (may be relative)
  double resolution = 0.05;  // metres per pixel
  double origin_x = 0.0;     // metres, lower-left pixel corner
  double origin_y = 0.0;
  double origin_yaw = 0.0;  // radians (kept, but grids are axis-aligned)
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
  std::string provenance;  // "# provenance:" comment, if any
};

struct FloorMap {
  MapYaml meta;               // thresholds and origin as read/written
  Grid2D<std::int8_t> cells;  // occupancy values, row 0 = lowest row
};

// Parses a map_server YAML document: flat "key: value" lines, '#' comments,
// `[x, y, yaw]` flow lists, optional "---". Missing or invalid required keys
// (image, resolution, origin, negate, occupied_thresh, free_thresh), a
// threshold outside [0, 1] or free_thresh >= occupied_thresh throw
// ts::Error(source, ...) naming the key and line. `mode` (trinary, scale,
// raw) defaults to trinary. A "# provenance: ..." comment fills provenance.
MapYaml read_map_yaml(std::istream& in, const std::string& source);

// Decodes the encoded image bytes (PNG, PGM/PPM/PBM, BMP, TIFF or JPEG, as
// OpenCV reads them, once io/image_guard.h has checked the header's size
// against the data; 8-bit gray, gray+alpha, RGB or RGBA) with negate, thresholds and mode of `meta`,
// exactly as ROS 1 map_server's image loader does: per pixel the mean of the
// colour bytes (alpha included in trinary mode), 255 - mean if negated, then
// occ = (255 - mean) / 255 against the thresholds. The grid takes `meta`'s
// resolution and origin (x, y). Throws ts::Error(source, ...) on truncated
// or corrupt images, 16-bit images and an empty size.
Grid2D<std::int8_t> decode_map_image(const std::vector<std::uint8_t>& bytes,
                                     const MapYaml& meta,
                                     const std::string& source);

// Reads YAML + image (the image path is resolved beside the YAML file).
// A non-zero origin yaw is kept in meta but logged as ignored.
FloorMap read_floor_map(const std::string& yaml_path);

// Writes the YAML document as map_saver does: `image_name` as the image key,
// resolution and origin (x, y) of map.cells' grid, yaw of map.meta, negate 0
// and the fixed thresholds occupied_thresh 0.65 / free_thresh 0.196 (with
// them the PGM's 254 / 205 / 0 read back as free / unknown / occupied), and
// map.meta.provenance as a "# provenance:" comment line when not empty.
void write_map_yaml(std::ostream& out, const FloorMap& map,
                    const std::string& image_name);
// Writes a binary P5 PGM as map_saver does, top image row = highest grid
// row: 254 for free cells (0 <= v <= 100 * meta.free_thresh), 0 for occupied
// cells (v >= 100 * meta.occupied_thresh), 205 for everything else
// (unknown -1 and the undecided values in between).
void write_map_pgm(std::ostream& out, const FloorMap& map);
// Writes <stem>.yaml and <stem>.pgm beside it, both atomically. The PGM is
// written first so that a YAML on disk always has its image. `yaml_path`
// must end in .yaml or .yml.
void write_floor_map(const std::string& yaml_path, const FloorMap& map);

// A map with the default trinary thresholds and every cell `fill`.
FloorMap make_floor_map(const GridGeometry& grid, std::int8_t fill);

}  // namespace ts
