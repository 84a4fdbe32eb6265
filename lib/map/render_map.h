#pragma once
// Drawing artifacts into a picture (the render tool).
//
// A picture is a stack of layers drawn in argument order onto one canvas.
// The first layer is the base: it defines the canvas (its grid, with north =
// +y up). Today the only renderable artifact is the 2D floor map (free white,
// occupied black, unknown grey); later layers (tensor field, topology, paths)
// join the table of render_layers() and draw in world coordinates through
// Canvas::world_to_pixel.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/grid2d.h"
#include "io/floor_map.h"
#include "io/format_table.h"

namespace ts {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const {
    return r == o.r && g == o.g && b == o.b;
  }
};

// Colours of the floor map layer (the map_saver grey for unknown).
constexpr Rgb kFreeColour{255, 255, 255};
constexpr Rgb kOccupiedColour{0, 0, 0};
constexpr Rgb kUnknownColour{205, 205, 205};

// An 8-bit RGB picture, row-major, TOP row first (image order).
struct RgbImage {
  int width = 0;                  // pixels
  int height = 0;                 // pixels
  std::vector<std::uint8_t> rgb;  // 3 bytes per pixel
  Rgb at(int x, int y) const {
    const std::size_t k = 3 * (static_cast<std::size_t>(y) * width + x);
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
};

// The picture and its mapping to the floor frame: each grid cell is a
// `scale` x `scale` block of pixels; grid row height-1 is the top pixel row.
class Canvas {
 public:
  // Throws ts::Error("--scale", ...) when scale < 1 or a side of the picture
  // would exceed kMaxSide pixels.
  Canvas(const GridGeometry& grid, int scale, const Rgb& background);

  static constexpr int kMaxSide = 16384;

  const GridGeometry& grid() const { return grid_; }
  int scale() const { return scale_; }
  const RgbImage& image() const { return image_; }

  // Continuous pixel coordinates (x right, y down; pixel (c, r) spans
  // [c, c+1) x [r, r+1)) of a floor-frame point in metres.
  Eigen::Vector2d world_to_pixel(const Eigen::Vector2d& p) const;
  // Paints the pixel block of grid cell (i, j).
  void fill_cell(int i, int j, const Rgb& colour);

 private:
  GridGeometry grid_;
  int scale_;
  RgbImage image_;
};

// The smallest scale (pixels per cell) that makes the long side of the
// picture at least 512 pixels, and 1 for grids already that large.
int auto_scale(const GridGeometry& grid);

// The colour of an occupancy value: 0 white, 100 black, -1 grey, and in
// between (scale-mode maps) a grey level falling linearly from white to black.
Rgb occupancy_colour(std::int8_t value);

// Draws every cell of `map` (its grid must be the canvas grid).
void draw_floor_map(Canvas& canvas, const FloorMap& map);

// One entry of the layer table.
struct LayerKind {
  FileFormat format;
  const char* name;
  bool base;  // can start a picture (defines the canvas)
};
// The artifacts render can draw, in the order of the table.
const std::vector<LayerKind>& render_layers();

struct RenderOptions {
  int scale = 0;  // pixels per cell; 0: auto_scale
};

// Reads and draws `inputs` (first = base layer). Throws ts::Error(path, ...)
// for a file that cannot be read, a type render cannot draw (yet), or a
// first file that cannot be a base layer (or a later one that can only be).
// `files_read` (optional) receives every file read, including the images
// the map YAML files name, so that the caller never overwrites one.
Canvas render_files(const std::vector<std::string>& inputs,
                    const RenderOptions& options,
                    std::vector<std::string>* files_read = nullptr);

// PNG bytes of `image` (lossless, deterministic).
std::vector<std::uint8_t> encode_png(const RgbImage& image);

// The render tool in one call: renders `inputs`, writes `output` (.png)
// atomically (never over an input) and returns a JSON summary {"path",
// "width", "height", "scale", "layers": [{"path", "layer"}]}.
std::string render_to_png(const std::vector<std::string>& inputs,
                          const std::string& output,
                          const RenderOptions& options);

}  // namespace ts
