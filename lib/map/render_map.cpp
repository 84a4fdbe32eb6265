#include "map/render_map.h"

#include "core/field_sampler.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parse.h"
#include "io/tfield.h"
#include "io/topology_json.h"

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

Eigen::Vector2d Canvas::pixel_to_world(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d g(pixel.x() / scale_,
                          grid_.height - pixel.y() / scale_);  // cells, y up
  return grid_.origin + g * grid_.resolution;
}

void Canvas::set_pixel(int x, int y, const Rgb& colour) {
  const std::size_t k = 3 * (static_cast<std::size_t>(y) * image_.width + x);
  image_.rgb[k] = colour.r;
  image_.rgb[k + 1] = colour.g;
  image_.rgb[k + 2] = colour.b;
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

void draw_floor_map_resampled(Canvas& canvas, const FloorMap& map) {
  const RgbImage& image = canvas.image();
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Eigen::Vector2i c = map.cells.world_to_cell(
          canvas.pixel_to_world(Eigen::Vector2d(x + 0.5, y + 0.5)));
      if (map.cells.inside(c.x(), c.y()))
        canvas.set_pixel(x, y, occupancy_colour(map.cells.at(c.x(), c.y())));
    }
  }
}

int lic_half_length(const RgbImage& image) {
  return std::clamp(std::max(image.width, image.height) / 40, 6, 30);
}

Rgb anisotropy_colour(double mu) {
  // A diverging ramp: red (degenerate) - pale yellow - blue (anisotropic).
  constexpr double kLow[3] = {215, 48, 39};
  constexpr double kMid[3] = {254, 224, 144};
  constexpr double kHigh[3] = {69, 117, 180};
  const double m = std::clamp(std::isfinite(mu) ? mu : 0.0, 0.0, 1.0);
  const double* a = m < 0.5 ? kLow : kMid;
  const double* b = m < 0.5 ? kMid : kHigh;
  const double f = m < 0.5 ? 2 * m : 2 * m - 1;
  auto mix = [&](int c) {
    return static_cast<std::uint8_t>(std::lround(a[c] + f * (b[c] - a[c])));
  };
  return {mix(0), mix(1), mix(2)};
}

namespace {

// White noise in [0, 1) per pixel: splitmix64 of the pixel coordinates and
// a fixed seed (the same texture on every run and every host).
double noise(int x, int y) {
  std::uint64_t z =
      (static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) << 32) ^
      static_cast<std::uint32_t>(x) ^ 0x5eed1c0ffee5eedULL;
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 40) / 16777216.0;  // 24 bits
}

}  // namespace

void draw_tensor_field(Canvas& canvas, const TensorField& field,
                       std::size_t frame) {
  if (frame >= field.frames.size())
    throw Error("--frame", "frame " + std::to_string(frame) +
                               " is out of range (the field has " +
                               std::to_string(field.frames.size()) +
                               " frame(s))");
  const TensorFrame& f = field.frames[frame];
  const GridGeometry& g = field.grid;
  const int w = canvas.image().width, h = canvas.image().height;
  const std::size_t pixels = static_cast<std::size_t>(w) * h;

  // 1. The tensor at every pixel centre (bilinear between cell centres).
  std::vector<float> dx(pixels, 0.0f), dy(pixels, 0.0f), mag(pixels, 0.0f);
  std::vector<std::uint8_t> inside(pixels, 0);
  const Eigen::Vector2d top = g.max_corner();
  const FieldSampler sampler(field);
#pragma omp parallel for schedule(static)
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector2d p =
          canvas.pixel_to_world(Eigen::Vector2d(x + 0.5, y + 0.5));
      if (p.x() < g.origin.x() || p.y() < g.origin.y() || p.x() >= top.x() ||
          p.y() >= top.y())
        continue;
      const Eigen::Vector2d t = sampler.tensor_in_frame(p, frame);
      const double m = t.norm();
      const std::size_t k = static_cast<std::size_t>(y) * w + x;
      inside[k] = 1;
      mag[k] = static_cast<float>(m);
      if (m > 0.0) {
        // The major eigenvector; pixel y points down.
        const Eigen::Vector2d v = FieldSampler::major_eigenvector(t);
        dx[k] = static_cast<float>(v.x());
        dy[k] = static_cast<float>(-v.y());
      }
    }
  }

  // 2. The anisotropy scale: 95th percentile of |T| over the frame's cells.
  std::vector<float> norms(f.t11.size());
  for (std::size_t k = 0; k < norms.size(); ++k)
    norms[k] = std::hypot(f.t11[k], f.t12[k]);
  double mu_ref = 0.0;
  if (!norms.empty()) {
    const std::size_t at = (norms.size() - 1) * 95 / 100;
    std::nth_element(norms.begin(), norms.begin() + at, norms.end());
    mu_ref = norms[at];
  }

  // 3. LIC along the streamline through every pixel centre.
  const int half = lic_half_length(canvas.image());
  constexpr double kStep = 0.5;  // pixels
  const int steps = static_cast<int>(half / kStep);
  std::vector<Rgb> out(pixels);
#pragma omp parallel for schedule(static)
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t k0 = static_cast<std::size_t>(y) * w + x;
      if (!inside[k0]) continue;
      double sum = noise(x, y);
      int count = 1;
      for (int side = -1; side <= 1; side += 2) {
        double px = x + 0.5, py = y + 0.5;
        double vx = side * dx[k0], vy = side * dy[k0];
        if (vx == 0.0 && vy == 0.0) break;
        for (int s = 0; s < steps; ++s) {
          px += kStep * vx;
          py += kStep * vy;
          const int cx = static_cast<int>(std::floor(px));
          const int cy = static_cast<int>(std::floor(py));
          if (cx < 0 || cy < 0 || cx >= w || cy >= h) break;
          const std::size_t k = static_cast<std::size_t>(cy) * w + cx;
          if (!inside[k]) break;
          double nx = dx[k], ny = dy[k];
          if (nx == 0.0 && ny == 0.0) break;
          if (nx * vx + ny * vy < 0) {  // keep the line's sense
            nx = -nx;
            ny = -ny;
          }
          vx = nx;
          vy = ny;
          sum += noise(cx, cy);
          ++count;
        }
      }
      // The mean of n samples of U(0, 1) (about n * kStep of them
      // independent) has standard deviation 0.29 / sqrt(n * kStep): stretch
      // +-2.5 of them to the full range.
      const double mean = sum / count;
      const double gain =
          0.5 / (2.5 * 0.2887) * std::sqrt(std::max(1.0, count * kStep));
      const double v = std::clamp(0.5 + (mean - 0.5) * gain, 0.0, 1.0);
      const Rgb tint = anisotropy_colour(mu_ref > 0 ? mag[k0] / mu_ref : 0.0);
      const Rgb below = canvas.image().at(x, y);
      // Non-white pixels below (unknown space, walls) are dimmed further so
      // that the map stays readable through the field.
      const bool white = below == kFreeColour;
      const double shade = (0.3 + 0.7 * v) * (white ? 1.0 : 0.6) / 255.0;
      auto mul = [&](std::uint8_t t, std::uint8_t b) {
        return static_cast<std::uint8_t>(std::lround(t * shade * b));
      };
      out[k0] = {mul(tint.r, below.r), mul(tint.g, below.g),
                 mul(tint.b, below.b)};
    }
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * w + x;
      if (inside[k]) canvas.set_pixel(x, y, out[k]);
    }
}

TensorField line_field(const VectorField& field) {
  field.validate("");
  TensorField t;
  t.grid = field.grid;
  t.times = {field.time};
  t.provenance = field.provenance;
  TensorFrame f;
  f.t11.resize(field.vx.size());
  f.t12.resize(field.vx.size());
  for (std::size_t k = 0; k < field.vx.size(); ++k) {
    // |v| (cos 2a, sin 2a) with a = atan2(vy, vx), without the angle.
    const double x = field.vx[k], y = field.vy[k];
    const double n = std::hypot(x, y);
    f.t11[k] = n > 0.0 ? static_cast<float>((x * x - y * y) / n) : 0.0f;
    f.t12[k] = n > 0.0 ? static_cast<float>(2.0 * x * y / n) : 0.0f;
  }
  t.frames = {std::move(f)};
  return t;
}

const std::vector<LayerKind>& render_layers() {
  static const std::vector<LayerKind> layers = {
      {FileFormat::kFloorMap, "floor map", true},
      {FileFormat::kTensorField, "tensor field", true, true},
      {FileFormat::kVectorField, "vector field", true, true},
      {FileFormat::kJson, "topology", false, true},  // topo.json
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
    if (k > 0 && !layer.overlay)
      throw Error(inputs[k], std::string("only the first file can be a ") +
                                 layer.name + " (the base layer)");
  }
  if (options.frame < 0) throw Error("--frame", "must be >= 0");
  const bool map_base = layer_for(inputs[0]).format == FileFormat::kFloorMap;
  if (!options.map.empty()) {
    if (layer_for(options.map).format != FileFormat::kFloorMap)
      throw Error(options.map, "--map must be a floor map (.yaml)");
    if (map_base) throw Error("--map", "the first file is already a floor map");
  }
  auto read_map = [&](const std::string& path) {
    FloorMap map = read_floor_map(path);
    if (files_read) {
      files_read->push_back(path);
      files_read->push_back(resolve_beside(path, map.meta.image));
    }
    return map;
  };
  auto read_field = [&](const std::string& path) {
    if (format_for_path(path) == FileFormat::kVectorField) {
      // One frame, whatever --frame says: drawn as its line field.
      if (files_read) files_read->push_back(path);
      return line_field(read_vfield(path));
    }
    TensorField field = read_tfield(path);
    if (files_read) files_read->push_back(path);
    if (static_cast<std::size_t>(options.frame) >= field.frames.size())
      throw Error(path, "has " + std::to_string(field.frames.size()) +
                            " frame(s); --frame " +
                            std::to_string(options.frame) + " is out of range");
    return field;
  };
  auto make_canvas = [&](const GridGeometry& grid, const Rgb& background) {
    if (grid.width < 1 || grid.height < 1)
      throw Error(inputs[0], "the grid is empty");
    const int scale = options.scale > 0 ? options.scale : auto_scale(grid);
    return Canvas(grid, scale, background);
  };
  const auto frame = static_cast<std::size_t>(options.frame);
  auto frame_of = [&](const std::string& path) {
    return format_for_path(path) == FileFormat::kVectorField ? std::size_t{0}
                                                             : frame;
  };
  std::optional<Canvas> canvas;
  if (map_base) {
    const FloorMap base = read_map(inputs[0]);
    if (base.cells.width() < 1 || base.cells.height() < 1)
      throw Error(inputs[0], "the floor map is empty");
    canvas.emplace(make_canvas(base.cells.geometry(), kUnknownColour));
    draw_floor_map(*canvas, base);
  } else {  // a tensor or vector field
    const TensorField field = read_field(inputs[0]);
    if (options.map.empty()) {
      canvas.emplace(make_canvas(field.grid, kFreeColour));
    } else {
      const FloorMap under = read_map(options.map);
      canvas.emplace(make_canvas(field.grid, kUnknownColour));
      draw_floor_map_resampled(*canvas, under);
    }
    draw_tensor_field(*canvas, field, frame_of(inputs[0]));
  }
  for (std::size_t k = 1; k < inputs.size(); ++k) {  // overlays
    if (layer_for(inputs[k]).format == FileFormat::kJson) {
      draw_topology(*canvas, read_topology_json(inputs[k]));
      if (files_read) files_read->push_back(inputs[k]);
      continue;
    }
    draw_tensor_field(*canvas, read_field(inputs[k]), frame_of(inputs[k]));
  }
  return std::move(*canvas);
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
  if (!options.map.empty()) check_not_input(output, {options.map});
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
  if (!options.map.empty())
    j["layers"].push_back({{"path", options.map}, {"layer", "floor map"}});
  for (const std::string& in : inputs) {
    const LayerKind& layer = layer_for(in);
    nlohmann::ordered_json entry = {{"path", in}, {"layer", layer.name}};
    if (layer.format == FileFormat::kTensorField)
      entry["frame"] = options.frame;
    if (layer.format == FileFormat::kVectorField) entry["frame"] = 0;
    j["layers"].push_back(entry);
  }
  return j.dump(2);
}

}  // namespace ts
