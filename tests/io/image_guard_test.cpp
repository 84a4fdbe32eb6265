// io/image_guard.h: the header sizes it reads from images OpenCV writes (so
// valid files of every container pass with their true size), and its
// refusals of headers the data cannot back.

#include "io/image_guard.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

std::vector<std::uint8_t> encode(const cv::Mat& m, const std::string& ext) {
  std::vector<std::uint8_t> bytes;
  EXPECT_TRUE(cv::imencode(ext, m, bytes)) << ext;
  return bytes;
}

void expect_refused(const std::vector<std::uint8_t>& bytes,
                    const std::string& part) {
  try {
    guard_image_bytes(bytes, "img");
    ADD_FAILURE() << "accepted, expected an error containing '" << part << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "img");
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(ImageGuard, ValidImagesOfEveryContainerPassWithTheirSize) {
  struct Case {
    const char* ext;
    int type;
    ImageContainer container;
    int channels;  // the bound the guard assumes
    int bytes;
  };
  const Case cases[] = {
      {".png", CV_16UC1, ImageContainer::kPng, 1, 2},
      {".png", CV_8UC3, ImageContainer::kPng, 3, 1},
      {".pgm", CV_8UC1, ImageContainer::kPnm, 1, 1},
      {".pgm", CV_16UC1, ImageContainer::kPnm, 1, 2},
      {".ppm", CV_8UC3, ImageContainer::kPnm, 3, 1},
      {".bmp", CV_8UC3, ImageContainer::kBmp, 4, 1},
      {".tif", CV_32FC1, ImageContainer::kTiff, 4, 4},
      {".tif", CV_16UC1, ImageContainer::kTiff, 4, 2},
      {".jpg", CV_8UC3, ImageContainer::kJpeg, 4, 1},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.ext) + " type " + std::to_string(c.type));
    const cv::Mat m(37, 53, c.type, cv::Scalar::all(100));
    const ImageHeader h = guard_image_bytes(encode(m, c.ext), "img");
    EXPECT_EQ(h.container, c.container);
    EXPECT_EQ(h.width, 53);
    EXPECT_EQ(h.height, 37);
    EXPECT_EQ(h.channels, c.channels);
    EXPECT_EQ(h.bytes_per_sample, c.bytes);
    EXPECT_EQ(h.decoded_bytes(), 53u * 37u * c.channels * c.bytes);
  }
}

TEST(ImageGuard, TheRepositorysRealImagesPass) {
  for (const char* f : {"real/map_server_test/testmap.png",
                        "real/willow/willow-2010-02-18-0.10.pgm",
                        "real/icl_nuim_5/depth/1.png"}) {
    SCOPED_TRACE(f);
    const std::string text = testing::read_file(testing::data_path(f));
    const std::vector<std::uint8_t> bytes(text.begin(), text.end());
    const cv::Mat m = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    const ImageHeader h = guard_image_bytes(bytes, "img");
    EXPECT_EQ(h.width, m.cols);
    EXPECT_EQ(h.height, m.rows);
  }
}

TEST(ImageGuard, HeadersTheDataCannotHoldAreRefused) {
  // A 16-bit PNG of 4000 x 4000 pixels (32 MB raw) with 100 bytes of data:
  // deflate cannot pack more than 1032 bytes into one.
  std::vector<std::uint8_t> png =
      encode(cv::Mat(4000, 4000, CV_16UC1, cv::Scalar(7)), ".png");
  png.resize(200);
  expect_refused(png, "PNG is truncated");
  // PNM and BMP rasters must be complete.
  const std::string ppm = "P6\n100 100\n255\n" + std::string(29999, 'x');
  expect_refused(std::vector<std::uint8_t>(ppm.begin(), ppm.end()),
                 "needs at least 30000 bytes, found 29999");
  std::vector<std::uint8_t> bmp =
      encode(cv::Mat(10, 10, CV_8UC3, cv::Scalar(1, 2, 3)), ".bmp");
  bmp.pop_back();
  expect_refused(bmp, "BMP data is truncated");
  // Over 1 GiB decoded (a complete raster, so the size is what is refused):
  // 30000 x 30000 gray with an 8-byte budget.
  const std::string big = "P5\n3 3\n255\n" + std::string(9, 'x');
  EXPECT_THROW(guard_image_bytes(std::vector<std::uint8_t>(big.begin(), big.end()),
                                 "img", 8),
               Error);
  expect_refused({'G', 'I', 'F', '8', '9', 'a'}, "not an image of a known kind");
  expect_refused({'P', '5', '\n', '0', ' ', '4', ' ', '2', '5', '5', '\n'},
                 "implausible size 0x4");
}

}  // namespace
}  // namespace ts
