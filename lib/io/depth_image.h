#pragma once
// Depth images as data sets store them (docs/formats.md "Logged scans"):
//  - 16-bit single-channel PNG (TUM RGB-D, ICL-NUIM): stored value = depth in
//    metres * depth_scale, 0 = no measurement;
//  - 16-bit binary PGM (P5 with maxval > 255; big-endian samples as the
//    Netpbm format prescribes), the same stored values;
//  - 32-bit float single-channel TIFF: depth in metres directly (the camera's
//    depth_scale does not apply); 0, negative or non-finite = no measurement.
// Depth is z-depth (along the optical axis), top image row first.

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace ts {

struct DepthImage {
  int width = 0;
  int height = 0;
  // Exactly one of the two holds width * height values, row-major, top row
  // first (image order): `raw` for the 16-bit formats, `metres` for float
  // images (then `raw` is empty).
  std::vector<std::uint16_t> raw;  // stored values; metres = raw / depth_scale
  std::vector<float> metres;       // metres

  bool is_metric() const { return !metres.empty(); }
  std::size_t pixels() const {
    return is_metric() ? metres.size() : raw.size();
  }
  // z-depth of pixel k (row-major index) in metres; 0 when the pixel holds no
  // measurement. `depth_scale` (stored units per metre) converts raw values
  // and is ignored for metric images.
  double depth_m(std::size_t k, double depth_scale) const {
    if (!is_metric()) return raw[k] / depth_scale;
    const float z = metres[k];
    return z > 0.0f && z < 1e30f ? z : 0.0;  // also rejects NaN and inf
  }
};

// The file formats of depth images (the extension a writer chooses by).
enum class DepthFormat { kPng16, kPgm16, kTiffFloat };

// Decodes a single-channel 16-bit PNG; anything else throws ts::Error.
DepthImage read_depth_png(std::istream& in, const std::string& source);
DepthImage read_depth_png(const std::string& path);

// Decodes any of the three formats, recognised by the file's first bytes
// (not its name): PNG, P5 PGM, TIFF. A 16-bit TIFF is read like a PNG
// (stored values). Throws ts::Error(source, ...) on any other file, an 8-bit
// or multi-channel image, a truncated file, or a 16-bit PGM whose samples
// exceed its maxval.
DepthImage read_depth_image(std::istream& in, const std::string& source);
DepthImage read_depth_image(const std::string& path);

void write_depth_png(std::ostream& out, const DepthImage& image);
void write_depth_png(const std::string& path, const DepthImage& image);

// Writes `image` in `format`: kPng16 and kPgm16 need a raw image (maxval
// 65535 for the PGM), kTiffFloat a metric one (uncompressed). Throws
// ts::Error otherwise.
void write_depth_image(std::ostream& out, const DepthImage& image,
                       DepthFormat format);
// Chooses the format by the extension of `path`: .png, .pgm, .tif / .tiff;
// writes atomically.
void write_depth_image(const std::string& path, const DepthImage& image);

// The format of a file named `path` by its extension (lower case .png, .pgm,
// .tif, .tiff); false when it is none of them.
bool depth_format_for_path(const std::string& path, DepthFormat& format);

}  // namespace ts
