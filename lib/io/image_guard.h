#pragma once
// Checks of an encoded image's header before OpenCV decodes it, for the
// image readers of lib/io (floor-map images, depth images). Internal to
// lib/io's .cpp files.
//
// cv::imdecode allocates the whole decoded image from the header's size
// before it reads the pixel data, so a short file announcing 20000 x 20000
// RGBA16 pixels costs 3.2 GB before failing (found by fuzzing, fuzz/). The
// guard reads the container's header, bounds the decoded size, and checks
// that the data can hold the announced pixels: exactly for uncompressed
// rasters (PNM, BMP), by deflate's maximum compression ratio for PNG.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ts {

enum class ImageContainer { kPng, kPnm, kBmp, kTiff, kJpeg, kOther };

struct ImageHeader {
  ImageContainer container = ImageContainer::kOther;
  long width = 0;   // pixels
  long height = 0;  // pixels
  int channels = 0;           // as OpenCV decodes it (an upper bound)
  int bytes_per_sample = 1;   // 1, 2 or 4
  std::size_t decoded_bytes() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
           static_cast<std::size_t>(channels) *
           static_cast<std::size_t>(bytes_per_sample);
  }
};

// The container, by its first bytes.
ImageContainer sniff_image(const std::vector<std::uint8_t>& bytes);

// The decoded size the reader accepts at most: 1 GiB (a 16-bit depth frame
// of 23000 x 23000 pixels; real maps and depth frames are far smaller).
constexpr std::size_t kMaxDecodedImageBytes = std::size_t{1} << 30;

// Parses the header of a PNG, PNM (P1-P6), BMP, TIFF or JPEG and throws
// ts::Error(source, ...) when it is unreadable, announces an empty image or
// more than `max_bytes` decoded, or when the data is too short for the
// announced pixels. Other containers throw (not an image these readers
// take). Returns what the header says.
ImageHeader guard_image_bytes(const std::vector<std::uint8_t>& bytes,
                              const std::string& source,
                              std::size_t max_bytes = kMaxDecodedImageBytes);

// Big-endian 32-bit value at p (PNG chunk lengths and fields).
std::uint32_t read_be32(const std::uint8_t* p);

// Reads one PNM header token (digits), skipping blanks and '#' comments;
// false when there is none.
bool pnm_token(const std::vector<std::uint8_t>& bytes, std::size_t& pos,
               std::string& token);

}  // namespace ts
