#pragma once
// 16-bit depth images (PNG), stored value = depth in metres * depth_scale,
// 0 = invalid, as in the TUM RGB-D benchmark.

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace ts {

struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint16_t> raw;  // row-major, top row first (image order)
};

// Decodes a single-channel 16-bit PNG; anything else throws ts::Error.
DepthImage read_depth_png(std::istream& in, const std::string& source);
DepthImage read_depth_png(const std::string& path);

void write_depth_png(std::ostream& out, const DepthImage& image);
void write_depth_png(const std::string& path, const DepthImage& image);

}  // namespace ts
