#pragma once
// Drawing artifacts into a picture (the render tool).
//
// A picture is a stack of layers drawn in argument order onto one canvas.
// The first layer is the base: it defines the canvas (its grid, with north =
// +y up). Renderable artifacts: the 2D floor map (free white, occupied
// black, unknown grey) and a frame of a tensor field (line integral
// convolution of its major eigenvectors, tinted by anisotropy; as the base
// or over a floor map); later layers (topology, paths) join the table of
// render_layers() and draw in world coordinates through
// Canvas::world_to_pixel.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/grid2d.h"
#include "core/tensor_field.h"
#include "core/topology.h"
#include "core/vector_field.h"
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
  // The floor-frame point (metres) of continuous pixel coordinates (the
  // inverse of world_to_pixel).
  Eigen::Vector2d pixel_to_world(const Eigen::Vector2d& pixel) const;
  // One pixel (0 <= x < width, 0 <= y < height; image order, top row 0).
  void set_pixel(int x, int y, const Rgb& colour);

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

// Draws `map` onto a canvas of any grid: every pixel whose centre lies in a
// map cell takes that cell's colour; pixels outside the map stay as they
// are. (On the map's own grid this equals draw_floor_map.)
void draw_floor_map_resampled(Canvas& canvas, const FloorMap& map);

// The tensor field layer: draws frame `frame` of `field` as a line integral
// convolution (LIC) of its major eigenvector field, tinted by anisotropy.
// Per pixel centre p (inside the field's grid; pixels outside it are left
// as they are):
//  - T(p) = bilinear interpolation of t11, t12 between the cell centres
//    (clamped at the border), major eigenvector v = (cos θ, sin θ),
//    θ = ½ atan2(t12, t11);
//  - intensity: the mean of a white-noise texture (a hash of the pixel
//    coordinates, fixed seed: the same picture every run) along the
//    streamline through p, traced both ways with steps of half a pixel for
//    lic_half_length(picture) pixels each way (sign kept continuous, stopped
//    at a zero tensor or the picture border), contrast-stretched by the
//    square root of the samples;
//  - tint by the normalised anisotropy mu = min(1, |T(p)| / |T|_95) with
//    |T|_95 the 95th percentile of |T| over the frame's cells: red (mu = 0,
//    degenerate points, where wedges and trisectors sit) through pale
//    yellow (0.5) to blue (1);
//  - the colour tint * (0.3 + 0.7 intensity) MULTIPLIES the pixel below,
//    and a pixel below that is not white is dimmed to 60% more (white free
//    space: the pure colour; black occupied cells stay black; grey unknown
//    space shows at 0.6 * 205/255 = 48%).
// Throws ts::Error("--frame", ...) when `frame` is out of range.
void draw_tensor_field(Canvas& canvas, const TensorField& field,
                       std::size_t frame);
// A vector field (.vfield) as the line field the LIC draws: per cell
// |v| (cos 2a, sin 2a) with a the vector's angle, so the streaks follow v
// and the tint shows |v| (red where the field vanishes: its critical
// points). The arrow is not drawn; the skeleton's sources, sinks and
// saddles (topo-extract of the .vfield) tell the flow's sense.
TensorField line_field(const VectorField& field);

// Streak half-length (pixels) of the LIC: the picture's long side / 40,
// clamped to [6, 30].
int lic_half_length(const RgbImage& image);
// The tint of normalised anisotropy mu in [0, 1] (see draw_tensor_field).
Rgb anisotropy_colour(double mu);

// The topology layer (a topo.json; lib/map/render_topology.cpp), as in the
// paper's figures: traced separatrices as solid polylines, open edges (into
// unknown space) and repaired edges (free-space paths) dashed, wedges as
// filled circles, trisectors as filled triangles, higher-order points as
// circles of their own colour, each outlined in black; the medial axis
// cells (when the file has them) as single pixels. Line width and marker
// size grow with the picture (2 px and 5 px on a 600-pixel picture).
constexpr Rgb kSeparatrixColour{235, 120, 0};
constexpr Rgb kOpenEdgeColour{0, 170, 230};
constexpr Rgb kRepairedEdgeColour{150, 60, 200};
constexpr Rgb kWedgeColour{40, 190, 40};
constexpr Rgb kTrisectorColour{230, 30, 160};
constexpr Rgb kHigherOrderColour{250, 220, 0};
constexpr Rgb kMedialAxisColour{90, 90, 255};
// The critical points of a vector field's skeleton (topo-extract of a
// .vfield): sources and sinks as discs, saddles as squares.
constexpr Rgb kSourceColour{255, 140, 0};
constexpr Rgb kSinkColour{220, 0, 0};
constexpr Rgb kSaddleColour{40, 190, 40};
void draw_topology(Canvas& canvas, const TopologyGraph& graph);

// One entry of the layer table.
struct LayerKind {
  FileFormat format;
  const char* name;
  bool base;             // can start a picture (defines the canvas)
  bool overlay = false;  // can be drawn over the base layer
};
// The artifacts render can draw, in the order of the table.
const std::vector<LayerKind>& render_layers();

struct RenderOptions {
  int scale = 0;  // pixels per cell; 0: auto_scale
  int frame = 0;  // the frame of every tensor-field layer (0-based)
  // A floor map .yaml drawn under a base layer that is not a floor map
  // (e.g. a tensor field, on the field's grid); empty: none (the picture
  // starts white).
  std::string map;
};

// Reads and draws `inputs` (first = base layer). Throws ts::Error(path, ...)
// for a file that cannot be read, a type render cannot draw (yet), or a
// first file that cannot be a base layer (or a later one that can only be),
// a tensor field without frame options.frame, and ts::Error("--map", ...)
// for a --map that is not a floor map or goes under a floor-map base.
// `files_read` (optional) receives every file read, including the images
// the map YAML files name, so that the caller never overwrites one.
Canvas render_files(const std::vector<std::string>& inputs,
                    const RenderOptions& options,
                    std::vector<std::string>* files_read = nullptr);

// PNG bytes of `image` (lossless, deterministic).
std::vector<std::uint8_t> encode_png(const RgbImage& image);

// The render tool in one call: renders `inputs`, writes `output` (.png)
// atomically (never over an input) and returns a JSON summary {"path",
// "width", "height", "scale", "layers": [{"path", "layer"}]}; the --map
// layer comes first, and tensor-field layers also have "frame".
std::string render_to_png(const std::vector<std::string>& inputs,
                          const std::string& output,
                          const RenderOptions& options);

}  // namespace ts
