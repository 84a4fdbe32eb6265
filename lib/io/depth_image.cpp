#include "io/depth_image.h"

#include <cctype>
#include <cstring>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parse.h"
#include "io/image_guard.h"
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

// The three containers, recognised by their first bytes.
enum class Container { kPng, kPgm, kTiff, kOther };

Container sniff(const std::vector<unsigned char>& b) {
  if (b.size() >= sizeof(kPngSignature) &&
      std::memcmp(b.data(), kPngSignature, sizeof(kPngSignature)) == 0)
    return Container::kPng;
  // Binary PGM ("P5"); the plain-text variant P2 is decoded by OpenCV too.
  if (b.size() >= 3 && b[0] == 'P' && (b[1] == '5' || b[1] == '2') &&
      std::isspace(b[2]))
    return Container::kPgm;
  // TIFF: "II*\0" (little-endian) or "MM\0*" (big-endian).
  if (b.size() >= 4 &&
      ((b[0] == 'I' && b[1] == 'I' && b[2] == 42 && b[3] == 0) ||
       (b[0] == 'M' && b[1] == 'M' && b[2] == 0 && b[3] == 42)))
    return Container::kTiff;
  return Container::kOther;
}

const char* container_name(Container c) {
  switch (c) {
    case Container::kPng:
      return "PNG";
    case Container::kPgm:
      return "PGM";
    case Container::kTiff:
      return "TIFF";
    case Container::kOther:
      break;
  }
  return "image";
}

std::vector<unsigned char> read_bytes(std::istream& in,
                                      const std::string& source) {
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(source, "read error");
  return bytes;
}

// Decodes `bytes` (a PNG, PGM or TIFF) into a DepthImage: 16-bit unsigned
// single-channel images as stored values, 32-bit float ones (TIFF only) as
// metres. `expected` names what the caller accepts, for the messages.
DepthImage decode(const std::vector<unsigned char>& bytes, Container container,
                  const std::string& source, const std::string& expected) {
  const std::string kind = container_name(container);
  // Size and data length before OpenCV allocates the decoded image
  // (io/image_guard.h).
  try {
    guard_image_bytes(bytes, source);
  } catch (const Error& e) {
    throw Error(source, "cannot decode the " + kind + ": " + e.what());
  }
  cv::Mat mat;
  try {
    mat = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw Error(source, "cannot decode the " + kind + ": " + e.what());
  }
  if (mat.empty())
    throw Error(source,
                "cannot decode the " + kind + " (corrupt or truncated)");
  const bool raw16 = mat.channels() == 1 && mat.depth() == CV_16U;
  const bool metric = mat.channels() == 1 && mat.depth() == CV_32F &&
                      container == Container::kTiff;
  if (!raw16 && !metric)
    throw Error(source, std::string("is a ") +
                            (mat.depth() == CV_32F ? "32-bit float"
                                                   : depth_name(mat.depth())) +
                            " " + std::to_string(mat.channels()) +
                            "-channel image; expected " + expected);
  DepthImage image;
  image.width = mat.cols;
  image.height = mat.rows;
  const std::size_t n = static_cast<std::size_t>(mat.cols) * mat.rows;
  if (raw16) {
    image.raw.resize(n);
    for (int r = 0; r < mat.rows; ++r)
      std::memcpy(&image.raw[static_cast<std::size_t>(r) * mat.cols],
                  mat.ptr<std::uint16_t>(r), sizeof(std::uint16_t) * mat.cols);
  } else {
    image.metres.resize(n);
    for (int r = 0; r < mat.rows; ++r)
      std::memcpy(&image.metres[static_cast<std::size_t>(r) * mat.cols],
                  mat.ptr<float>(r), sizeof(float) * mat.cols);
  }
  return image;
}

}  // namespace

DepthImage read_depth_png(std::istream& in, const std::string& source) {
  const std::vector<unsigned char> bytes = read_bytes(in, source);
  if (sniff(bytes) != Container::kPng)
    throw Error(source, "not a PNG file (expected a 16-bit depth PNG)");
  return decode(bytes, Container::kPng, source,
                "a single-channel 16-bit depth PNG");
}

DepthImage read_depth_image(std::istream& in, const std::string& source) {
  const std::vector<unsigned char> bytes = read_bytes(in, source);
  const Container c = sniff(bytes);
  if (c == Container::kOther)
    throw Error(source,
                "not a depth image (expected a 16-bit PNG, a 16-bit PGM or "
                "a 32-bit float TIFF)");
  return decode(
      bytes, c, source,
      c == Container::kTiff
          ? "a single-channel 32-bit float (metres) or 16-bit TIFF"
          : std::string("a single-channel 16-bit depth ") + container_name(c));
}

DepthImage read_depth_image(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_depth_image(in, path);
}

DepthImage read_depth_png(const std::string& path) {
  std::ifstream in = open_input(path);
  return read_depth_png(in, path);
}

namespace {
// Throws ts::Error(target, ...) unless the image has values for exactly
// width x height > 0 pixels, raw ones when `metric` is false, metres
// otherwise.
void check_image(const DepthImage& image, const std::string& target,
                 bool metric = false) {
  const std::size_t n = metric ? image.metres.size() : image.raw.size();
  const std::size_t other = metric ? image.raw.size() : image.metres.size();
  if (image.width <= 0 || image.height <= 0 ||
      n != static_cast<std::size_t>(image.width) * image.height)
    throw Error(target, "depth image of " + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + " pixels holds " +
                            std::to_string(n) +
                            (metric ? " metric values" : " raw values"));
  if (other != 0)
    throw Error(target, metric ? "a float depth image must not hold raw values"
                               : "a metric (float) depth image can only be "
                                 "written as a TIFF");
}

void write_bytes(std::ostream& out, const std::vector<unsigned char>& bytes) {
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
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
  write_bytes(out, bytes);
}

void write_depth_png(const std::string& path, const DepthImage& image) {
  check_image(image, path);
  write_atomic(path, [&](std::ostream& out) { write_depth_png(out, image); });
}

void write_depth_image(std::ostream& out, const DepthImage& image,
                       DepthFormat format) {
  switch (format) {
    case DepthFormat::kPng16:
      write_depth_png(out, image);
      return;
    case DepthFormat::kPgm16: {
      check_image(image, "");
      // Binary P5, maxval 65535: every sample is two bytes, most significant
      // first (Netpbm). Written here rather than by OpenCV so that the
      // header is fixed (no comment line) and the output byte-stable.
      out << "P5\n" << image.width << ' ' << image.height << "\n65535\n";
      std::vector<unsigned char> bytes(image.raw.size() * 2);
      for (std::size_t k = 0; k < image.raw.size(); ++k) {
        bytes[2 * k] = static_cast<unsigned char>(image.raw[k] >> 8);
        bytes[2 * k + 1] = static_cast<unsigned char>(image.raw[k] & 0xff);
      }
      write_bytes(out, bytes);
      return;
    }
    case DepthFormat::kTiffFloat: {
      check_image(image, "", /*metric=*/true);
      const cv::Mat mat(image.height, image.width, CV_32FC1,
                        const_cast<float*>(image.metres.data()));
      std::vector<unsigned char> bytes;
      // 1 = no compression, so that any TIFF reader takes the file.
      const std::vector<int> params = {cv::IMWRITE_TIFF_COMPRESSION, 1};
      if (!cv::imencode(".tiff", mat, bytes, params))
        throw Error("", "cannot encode the depth image as TIFF");
      write_bytes(out, bytes);
      return;
    }
  }
}

bool depth_format_for_path(const std::string& path, DepthFormat& format) {
  const std::string ext = file_extension(path);
  if (ext == ".png") {
    format = DepthFormat::kPng16;
  } else if (ext == ".pgm") {
    format = DepthFormat::kPgm16;
  } else if (ext == ".tif" || ext == ".tiff") {
    format = DepthFormat::kTiffFloat;
  } else {
    return false;
  }
  return true;
}

void write_depth_image(const std::string& path, const DepthImage& image) {
  DepthFormat format;
  if (!depth_format_for_path(path, format))
    throw Error(path,
                "unknown depth image extension (expected .png, .pgm, .tif "
                "or .tiff)");
  check_image(image, path, format == DepthFormat::kTiffFloat);
  write_atomic(
      path, [&](std::ostream& out) { write_depth_image(out, image, format); });
}

}  // namespace ts
