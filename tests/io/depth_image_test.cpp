// Depth images: 16-bit PNGs (round trip, real ICL-NUIM frames, rejection of
// 8-bit, multi-channel, non-PNG and truncated files), 16-bit PGMs and 32-bit
// float TIFFs (round trips through our writers, and files written byte by
// byte here, so that the byte order and the sample format are checked
// independently of OpenCV), and the format dispatch by content.

#include "io/depth_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

std::string encode(const cv::Mat& m, const char* ext = ".png") {
  std::vector<unsigned char> bytes;
  EXPECT_TRUE(cv::imencode(ext, m, bytes));
  return std::string(bytes.begin(), bytes.end());
}

void expect_error(const std::string& bytes, const std::string& needle) {
  std::istringstream in(bytes);
  try {
    read_depth_png(in, "d.png");
    FAIL() << "no error, expected " << needle;
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "d.png");
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.message();
  }
}

TEST(DepthImage, RoundTripKeepsEveryValueAndTheOrientation) {
  DepthImage image;
  image.width = 7;
  image.height = 5;
  for (int k = 0; k < 35; ++k)
    image.raw.push_back(static_cast<std::uint16_t>(k * 1871 % 65536));
  image.raw[0] = 0;      // invalid pixel
  image.raw[6] = 65535;  // top-right: 13.107 m at scale 5000
  std::stringstream s;
  write_depth_png(s, image);
  const DepthImage r = read_depth_png(s, "mem");
  EXPECT_EQ(r.width, 7);
  EXPECT_EQ(r.height, 5);
  EXPECT_EQ(r.raw, image.raw);

  // OpenCV sees the same pixel at (row 0, column 6): top row first.
  const std::string bytes = [&] {
    std::stringstream t;
    write_depth_png(t, image);
    return t.str();
  }();
  const cv::Mat m =
      cv::imdecode(std::vector<unsigned char>(bytes.begin(), bytes.end()),
                   cv::IMREAD_UNCHANGED);
  ASSERT_EQ(m.type(), CV_16UC1);
  EXPECT_EQ(m.at<std::uint16_t>(0, 6), 65535);

  testing::TempDir dir;
  write_depth_png(dir.file("d.png"), image);
  EXPECT_EQ(read_depth_png(dir.file("d.png")).raw, image.raw);
}

TEST(DepthImage, RealIclNuimFrame) {
  const DepthImage d =
      read_depth_png(testing::data_path("real/icl_nuim_5/depth/1.png"));
  EXPECT_EQ(d.width, 640);
  EXPECT_EQ(d.height, 480);
  // A living room seen from inside: every depth between 0.3 m and 10 m.
  std::size_t valid = 0;
  for (std::uint16_t v : d.raw)
    if (v > 0) {
      ++valid;
      EXPECT_GT(v / 5000.0, 0.3);
      EXPECT_LT(v / 5000.0, 10.0);
    }
  EXPECT_GT(valid, d.raw.size() * 9 / 10);
}

TEST(DepthImage, RejectsOtherImages) {
  expect_error(encode(cv::Mat(4, 4, CV_8UC1, cv::Scalar(7))),
               "is a 8-bit 1-channel image; expected a single-channel "
               "16-bit depth PNG");
  expect_error(encode(cv::Mat(4, 4, CV_16UC3, cv::Scalar(1, 2, 3))),
               "16-bit 3-channel image");
  expect_error(encode(cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3)), ".bmp"),
               "not a PNG file");
  expect_error("", "not a PNG file");
  std::string png = encode(cv::Mat(40, 40, CV_16UC1, cv::Scalar(1234)));
  png.resize(png.size() / 2);
  expect_error(png, "cannot decode the PNG");
}

TEST(DepthImage, WriterChecksTheImage) {
  DepthImage bad;
  bad.width = 3;
  bad.height = 2;
  bad.raw.assign(5, 0);
  std::stringstream s;
  EXPECT_THROW(write_depth_png(s, bad), Error);
  EXPECT_THROW(read_depth_png("/nonexistent.png"), Error);
}

// --- 16-bit PGM and 32-bit float TIFF -------------------------------------

DepthImage ramp_image() {
  DepthImage image;
  image.width = 7;
  image.height = 5;
  for (int k = 0; k < 35; ++k)
    image.raw.push_back(static_cast<std::uint16_t>(k * 1871 % 65536));
  image.raw[0] = 0;
  image.raw[6] = 65535;
  return image;
}

DepthImage read_image_bytes(const std::string& bytes,
                            const std::string& source = "d") {
  std::istringstream in(bytes);
  return read_depth_image(in, source);
}

void expect_image_error(const std::string& bytes, const std::string& needle) {
  try {
    read_image_bytes(bytes, "d.img");
    FAIL() << "no error, expected " << needle;
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "d.img");
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.message();
  }
}

TEST(DepthImage, PgmRoundTripIsBigEndianWithAFixedHeader) {
  const DepthImage image = ramp_image();
  std::stringstream s;
  write_depth_image(s, image, DepthFormat::kPgm16);
  const std::string bytes = s.str();
  const std::string header = "P5\n7 5\n65535\n";
  ASSERT_EQ(bytes.size(), header.size() + 35 * 2);
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  // Pixel 1 = 1871 = 0x074f: most significant byte first (Netpbm).
  EXPECT_EQ(static_cast<unsigned char>(bytes[header.size() + 2]), 0x07);
  EXPECT_EQ(static_cast<unsigned char>(bytes[header.size() + 3]), 0x4f);
  const DepthImage r = read_image_bytes(bytes);
  EXPECT_EQ(r.width, 7);
  EXPECT_EQ(r.height, 5);
  EXPECT_FALSE(r.is_metric());
  EXPECT_EQ(r.raw, image.raw);

  testing::TempDir dir;
  write_depth_image(dir.file("1.pgm"), image);
  EXPECT_EQ(testing::read_file(dir.file("1.pgm")), bytes);
  EXPECT_EQ(read_depth_image(dir.file("1.pgm")).raw, image.raw);
}

TEST(DepthImage, PgmWrittenByHandWithACommentAndASmallMaxval) {
  // 3 x 2, maxval 4095 (12-bit sensors store this way), a comment line.
  std::string pgm = "P5\n# depth x 1000\n3 2\n4095\n";
  const std::uint16_t values[6] = {0, 1000, 4095, 258, 2, 3000};
  for (std::uint16_t v : values) {
    pgm.push_back(static_cast<char>(v >> 8));
    pgm.push_back(static_cast<char>(v & 0xff));
  }
  const DepthImage r = read_image_bytes(pgm);
  ASSERT_EQ(r.raw.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(r.raw[k], values[k]) << k;
  EXPECT_DOUBLE_EQ(r.depth_m(1, 1000.0), 1.0);
  EXPECT_EQ(r.depth_m(0, 1000.0), 0.0);

  // 8-bit PGMs (floor maps, pictures) are not depth images.
  expect_image_error(std::string("P5\n2 2\n255\n") + std::string(4, '\x10'),
                     "is a 8-bit 1-channel image; expected a single-channel "
                     "16-bit depth PGM");
  // Truncated: half the samples.
  expect_image_error(pgm.substr(0, pgm.size() - 6), "cannot decode the PGM");
}

// An uncompressed little-endian TIFF of float32 samples (one strip), built
// byte by byte: header, one IFD of ten entries, then the pixels.
std::string float_tiff(int width, int height, const std::vector<float>& v,
                       int bits = 32, int sample_format = 3) {
  std::string t;
  auto u16 = [&](unsigned x) {
    t.push_back(static_cast<char>(x & 0xff));
    t.push_back(static_cast<char>(x >> 8));
  };
  auto u32 = [&](unsigned x) {
    for (int k = 0; k < 4; ++k) t.push_back(static_cast<char>(x >> (8 * k)));
  };
  auto entry = [&](unsigned tag, unsigned type, unsigned value) {
    u16(tag);
    u16(type);
    u32(1);
    if (type == 3) {  // SHORT: left-justified in the 4-byte field
      u16(value);
      u16(0);
    } else {
      u32(value);
    }
  };
  const unsigned bytes_per = static_cast<unsigned>(bits / 8);
  const unsigned data = 8 + 2 + 10 * 12 + 4;
  t += "II";
  u16(42);
  u32(8);
  u16(10);
  entry(256, 4, static_cast<unsigned>(width));   // ImageWidth
  entry(257, 4, static_cast<unsigned>(height));  // ImageLength
  entry(258, 3, static_cast<unsigned>(bits));    // BitsPerSample
  entry(259, 3, 1);                              // Compression: none
  entry(262, 3, 1);                              // BlackIsZero
  entry(273, 4, data);                           // StripOffsets
  entry(277, 3, 1);                              // SamplesPerPixel
  entry(278, 4, static_cast<unsigned>(height));  // RowsPerStrip
  entry(279, 4, static_cast<unsigned>(width * height) * bytes_per);
  entry(339, 3, static_cast<unsigned>(sample_format));  // 3 float, 1 uint
  u32(0);                                               // no next IFD
  for (float f : v) {
    if (bits == 32) {
      std::uint32_t w;
      std::memcpy(&w, &f, 4);
      u32(w);
    } else {
      u16(static_cast<unsigned>(f));
    }
  }
  return t;
}

TEST(DepthImage, FloatTiffWrittenByHandIsReadInMetres) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> v = {1.25f, 0.0f, 3.5f, nan, -1.0f, inf};
  const DepthImage r = read_image_bytes(float_tiff(3, 2, v));
  EXPECT_EQ(r.width, 3);
  EXPECT_EQ(r.height, 2);
  ASSERT_TRUE(r.is_metric());
  EXPECT_TRUE(r.raw.empty());
  ASSERT_EQ(r.pixels(), 6u);
  // The depth scale does not apply to metres.
  EXPECT_EQ(r.depth_m(0, 5000.0), 1.25);
  EXPECT_EQ(r.depth_m(2, 5000.0), 3.5);
  // 0, NaN, negative and infinite values hold no measurement.
  for (std::size_t k : {1u, 3u, 4u, 5u}) EXPECT_EQ(r.depth_m(k, 5000.0), 0.0);
  // Row order: the second row starts with the NaN.
  EXPECT_TRUE(std::isnan(r.metres[3]));

  // A 16-bit unsigned TIFF holds stored values, like a PNG.
  const DepthImage u =
      read_image_bytes(float_tiff(2, 1, {5000.0f, 65535.0f}, 16, 1));
  EXPECT_FALSE(u.is_metric());
  EXPECT_EQ(u.raw, (std::vector<std::uint16_t>{5000, 65535}));
  EXPECT_DOUBLE_EQ(u.depth_m(0, 5000.0), 1.0);

  std::string cut = float_tiff(3, 2, v);
  cut.resize(cut.size() - 12);
  expect_image_error(cut, "cannot decode the TIFF");
}

TEST(DepthImage, FloatTiffRoundTrip) {
  DepthImage image;
  image.width = 4;
  image.height = 3;
  for (int k = 0; k < 12; ++k) image.metres.push_back(0.5f + 0.37f * k);
  image.metres[5] = 0.0f;
  testing::TempDir dir;
  write_depth_image(dir.file("a.tiff"), image);
  write_depth_image(dir.file("b.tif"), image);
  const DepthImage r = read_depth_image(dir.file("a.tiff"));
  ASSERT_TRUE(r.is_metric());
  EXPECT_EQ(r.width, 4);
  EXPECT_EQ(r.height, 3);
  EXPECT_EQ(r.metres, image.metres);  // bit for bit
  EXPECT_EQ(read_depth_image(dir.file("b.tif")).metres, image.metres);
  // Written uncompressed: the 48 sample bytes appear verbatim.
  const std::string bytes = testing::read_file(dir.file("a.tiff"));
  const std::string samples(reinterpret_cast<const char*>(image.metres.data()),
                            48);
  EXPECT_NE(bytes.find(samples), std::string::npos);
}

TEST(DepthImage, DispatchIsByContentNotByName) {
  const DepthImage image = ramp_image();
  testing::TempDir dir;
  write_depth_png(dir.file("x.png"), image);
  // A PNG named .pgm is still a PNG.
  testing::write_file(dir.file("y.pgm"), testing::read_file(dir.file("x.png")));
  EXPECT_EQ(read_depth_image(dir.file("y.pgm")).raw, image.raw);
  EXPECT_EQ(read_depth_image(dir.file("x.png")).raw, image.raw);
  // The PNG-only reader stays strict.
  std::stringstream pgm;
  write_depth_image(pgm, image, DepthFormat::kPgm16);
  expect_error(pgm.str(), "not a PNG file");
  expect_image_error("",
                     "not a depth image (expected a 16-bit PNG, a 16-bit "
                     "PGM or a 32-bit float TIFF)");
  expect_image_error("BM......", "not a depth image");
  // A float PNG cannot exist, but a float image cannot be written as PNG
  // or PGM, nor a raw one as float TIFF.
  DepthImage metric;
  metric.width = metric.height = 1;
  metric.metres = {1.0f};
  std::stringstream out;
  EXPECT_THROW(write_depth_image(out, metric, DepthFormat::kPng16), Error);
  EXPECT_THROW(write_depth_image(out, metric, DepthFormat::kPgm16), Error);
  EXPECT_THROW(write_depth_image(out, image, DepthFormat::kTiffFloat), Error);
  EXPECT_THROW(write_depth_image(dir.file("z.jpg"), image), Error);
  EXPECT_FALSE(testing::file_exists(dir.file("z.jpg")));
  DepthFormat f;
  EXPECT_TRUE(depth_format_for_path("a/1305031102.175304.TIFF", f));
  EXPECT_EQ(f, DepthFormat::kTiffFloat);
  EXPECT_TRUE(depth_format_for_path("1.pgm", f));
  EXPECT_EQ(f, DepthFormat::kPgm16);
  EXPECT_FALSE(depth_format_for_path("1.jpg", f));
}

}  // namespace
}  // namespace ts
