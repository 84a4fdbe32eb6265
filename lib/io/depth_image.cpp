#include "io/depth_image.h"

#include <cstring>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/open_input.h"

namespace ts {

namespace {
// The eight bytes every PNG starts with.
constexpr unsigned char kPngSignature[8] = {0x89, 'P',  'N',  'G',
                                            '\r', '\n', 0x1a, '\n'};

const char* depth_name(int depth) {
  switch (depth) {
    case CV_8U:
    case CV_8S:
      return "8-bit";
    case CV_16U:
      return "16-bit";
    case CV_16S:
      return "signed 16-bit";
    case CV_32S:
    case CV_32F:
      return "32-bit";
    default:
      return "64-bit";
  }
}
}  // namespace

DepthImage read_depth_png(std::istream& in, const std::string& source) {
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(source, "read error");
  if (bytes.size() < sizeof(kPngSignature) ||
      std::memcmp(bytes.data(), kPngSignature, sizeof(kPngSignature)) != 0)
    throw Error(source, "not a PNG file (expected a 16-bit depth PNG)");
  cv::Mat mat;
  try {
    mat = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw Error(source, std::string("cannot decode the PNG: ") + e.what());
  }
  if (mat.empty())
    throw Error(source, "cannot decode the PNG (corrupt or truncated)");
  if (mat.channels() != 1 || mat.depth() != CV_16U)
    throw Error(source, std::string("is a ") + depth_name(mat.depth()) + " " +
                            std::to_string(mat.channels()) +
                            "-channel image; expected a single-channel 16-bit "
                            "depth PNG");
  DepthImage image;
  image.width = mat.cols;
  image.height = mat.rows;
  image.raw.resize(static_cast<std::size_t>(mat.cols) * mat.rows);
  for (int r = 0; r < mat.rows; ++r)
    std::memcpy(&image.raw[static_cast<std::size_t>(r) * mat.cols],
                mat.ptr<std::uint16_t>(r), sizeof(std::uint16_t) * mat.cols);
  return image;
}

DepthImage read_depth_png(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_depth_png(in, path);
}

namespace {
// Throws ts::Error(target, ...) unless the image has raw values for exactly
// width x height > 0 pixels.
void check_image(const DepthImage& image, const std::string& target) {
  if (image.width <= 0 || image.height <= 0 ||
      image.raw.size() != static_cast<std::size_t>(image.width) * image.height)
    throw Error(target, "depth image of " + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + " pixels holds " +
                            std::to_string(image.raw.size()) + " values");
}
}  // namespace

void write_depth_png(std::ostream& out, const DepthImage& image) {
  check_image(image, "");
  // The Mat only wraps the pixels; imencode does not modify them.
  const cv::Mat mat(image.height, image.width, CV_16UC1,
                    const_cast<std::uint16_t*>(image.raw.data()));
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", mat, bytes))
    throw Error("", "cannot encode the depth image as PNG");
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

void write_depth_png(const std::string& path, const DepthImage& image) {
  check_image(image, path);
  write_atomic(path, [&](std::ostream& out) { write_depth_png(out, image); });
}

}  // namespace ts
