// 16-bit depth PNGs: round trip, real ICL-NUIM frames, and rejection of
// 8-bit, multi-channel, non-PNG and truncated files.

#include "io/depth_image.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ts
