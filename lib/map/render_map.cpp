#include "map/render_map.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parse.h"

namespace ts {

Canvas::Canvas(const GridGeometry& grid, int scale, const Rgb& background)
    : grid_(grid), scale_(scale) {
  if (scale < 1) throw Error("--scale", "must be at least 1 pixel per cell");
  const long w = static_cast<long>(grid.width) * scale;
  const long h = static_cast<long>(grid.height) * scale;
  if (grid.width < 1 || grid.height < 1)
    throw Error("", "cannot draw an empty grid");
  if (w > kMaxSide || h > kMaxSide)
    throw Error("--scale", "the picture would be " + std::to_string(w) + " x " +
                               std::to_string(h) + " pixels; the limit is " +
                               std::to_string(kMaxSide) + " per side");
  image_.width = static_cast<int>(w);
  image_.height = static_cast<int>(h);
  image_.rgb.resize(3 * static_cast<std::size_t>(w) * h);
  for (std::size_t k = 0; k < image_.rgb.size(); k += 3) {
    image_.rgb[k] = background.r;
    image_.rgb[k + 1] = background.g;
    image_.rgb[k + 2] = background.b;
  }
}

Eigen::Vector2d Canvas::world_to_pixel(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d g = grid_.world_to_grid(p);  // cells, y up
  return {g.x() * scale_, (grid_.height - g.y()) * scale_};
}

void Canvas::fill_cell(int i, int j, const Rgb& colour) {
  if (!grid_.inside(i, j)) return;
  const int x0 = i * scale_;
  const int y0 = (grid_.height - 1 - j) * scale_;  // north up
  for (int y = y0; y < y0 + scale_; ++y) {
    std::uint8_t* row =
        image_.rgb.data() + 3 * (static_cast<std::size_t>(y) * image_.width);
    for (int x = x0; x < x0 + scale_; ++x) {
      row[3 * x] = colour.r;
      row[3 * x + 1] = colour.g;
      row[3 * x + 2] = colour.b;
    }
  }
}

int auto_scale(const GridGeometry& grid) {
  constexpr int kMinLongSide = 512;  // pixels: small maps stay visible
  const int long_side = std::max(1, std::max(grid.width, grid.height));
  return std::max(1, (kMinLongSide + long_side - 1) / long_side);
}

Rgb occupancy_colour(std::int8_t value) {
  if (value == kCellFree) return kFreeColour;
  if (value == kCellOccupied) return kOccupiedColour;
  if (value < 0 || value > 100) return kUnknownColour;
  const auto g =
      static_cast<std::uint8_t>(std::lround(255.0 * (100 - value) / 100.0));
  return {g, g, g};
}

void draw_floor_map(Canvas& canvas, const FloorMap& map) {
  if (!map.cells.geometry().same_as(canvas.grid()))
    throw Error("", "the floor map's grid differs from the picture's grid");
  for (int j = 0; j < map.cells.height(); ++j)
    for (int i = 0; i < map.cells.width(); ++i)
      canvas.fill_cell(i, j, occupancy_colour(map.cells.at(i, j)));
}

const std::vector<LayerKind>& render_layers() {
  static const std::vector<LayerKind> layers = {
      {FileFormat::kFloorMap, "floor map", true},
  };
  return layers;
}

namespace {

const LayerKind& layer_for(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw Error(path, "no such file or folder");
  const FileFormat format = format_for_path(path);
  for (const LayerKind& l : render_layers())
    if (l.format == format) return l;
  std::string can;
  for (const LayerKind& l : render_layers())
    can += std::string(can.empty() ? "" : ", ") + l.name;
  throw Error(path, std::string("render cannot draw ") +
                        (format == FileFormat::kUnknown
                             ? std::string("files of this type")
                             : std::string(format_name(format)) + " files") +
                        " yet (it draws: " + can + ")");
}

}  // namespace

Canvas render_files(const std::vector<std::string>& inputs,
                    const RenderOptions& options,
                    std::vector<std::string>* files_read) {
  if (inputs.empty()) throw Error("", "nothing to render");
  if (options.scale < 0) throw Error("--scale", "must be >= 0 (0: automatic)");
  // Check every file's type before the (slow) reading.
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const LayerKind& layer = layer_for(inputs[k]);
    if (k == 0 && !layer.base)
      throw Error(inputs[k], std::string("a ") + layer.name +
                                 " cannot be the first (base) layer");
    if (k > 0 && layer.base)
      throw Error(inputs[k], std::string("only the first file can be a ") +
                                 layer.name + " (the base layer)");
  }
  const FloorMap base = read_floor_map(inputs[0]);
  if (files_read) {
    files_read->push_back(inputs[0]);
    files_read->push_back(resolve_beside(inputs[0], base.meta.image));
  }
  const GridGeometry& grid = base.cells.geometry();
  if (grid.width < 1 || grid.height < 1)
    throw Error(inputs[0], "the floor map is empty");
  const int scale = options.scale > 0 ? options.scale : auto_scale(grid);
  Canvas canvas(grid, scale, kUnknownColour);
  draw_floor_map(canvas, base);
  return canvas;
}

std::vector<std::uint8_t> encode_png(const RgbImage& image) {
  // OpenCV stores BGR; copy into a BGR matrix.
  cv::Mat bgr(image.height, image.width, CV_8UC3);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* src =
        image.rgb.data() + 3 * static_cast<std::size_t>(y) * image.width;
    auto* dst = bgr.ptr<std::uint8_t>(y);
    for (int x = 0; x < image.width; ++x) {
      dst[3 * x] = src[3 * x + 2];
      dst[3 * x + 1] = src[3 * x + 1];
      dst[3 * x + 2] = src[3 * x];
    }
  }
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", bgr, bytes)) throw Error("", "PNG encoding failed");
  return bytes;
}

std::string render_to_png(const std::vector<std::string>& inputs,
                          const std::string& output,
                          const RenderOptions& options) {
  if (file_extension(output) != ".png")
    throw Error(output, "the output must be a .png file");
  for (const std::string& in : inputs) check_not_input(output, {in});
  std::vector<std::string> read;
  const Canvas canvas = render_files(inputs, options, &read);
  for (const std::string& in : read) check_not_input(output, {in});
  const RgbImage& image = canvas.image();
  const std::vector<std::uint8_t> png = encode_png(image);
  write_atomic(output, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(png.data()),
              static_cast<std::streamsize>(png.size()));
  });
  nlohmann::ordered_json j;
  j["path"] = output;
  j["width"] = image.width;
  j["height"] = image.height;
  j["scale"] = canvas.scale();
  j["layers"] = nlohmann::ordered_json::array();
  for (const std::string& in : inputs)
    j["layers"].push_back({{"path", in}, {"layer", layer_for(in).name}});
  return j.dump(2);
}

}  // namespace ts
