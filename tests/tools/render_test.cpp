// The render tool end to end and the drawing library: picture size (auto
// scale and --scale), north-up orientation and the colour of every cell.
// Error paths: render_cli_test.sh.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "io/floor_map.h"
#include "map/render_map.h"
#include "support/test_support.h"

namespace ts {
namespace {

using nlohmann::json;
using testing::quote;

// Pixel (x, y) of a decoded PNG as RGB.
Rgb pixel(const cv::Mat& bgr, int x, int y) {
  const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
  return {p[2], p[1], p[0]};
}

TEST(RenderTool, TestmapAutoScaleNorthUp) {
  testing::TempDir dir;
  const std::string yaml =
      testing::data_path("real/map_server_test/testmap.yaml");
  const testing::CommandResult r = testing::run_tool(
      "render", quote(yaml) + " -o " + quote(dir.file("t.png")));
  ASSERT_EQ(r.status, 0) << r.err;
  // 10 x 10 cells: the smallest scale with a long side >= 512 is 52.
  const json j = json::parse(r.out);
  EXPECT_EQ(j["scale"], 52);
  EXPECT_EQ(j["width"], 520);
  const cv::Mat img = cv::imread(dir.file("t.png"), cv::IMREAD_COLOR);
  ASSERT_EQ(img.cols, 520);
  ASSERT_EQ(img.rows, 520);
  // Grid row 1 (second from the bottom) is 100,100,100,100,0,0,100,... in
  // the data README; it is pixel rows 416..467, its centre row 442.
  EXPECT_EQ(pixel(img, 0 * 52 + 26, 442), kOccupiedColour);
  EXPECT_EQ(pixel(img, 4 * 52 + 26, 442), kFreeColour);
  EXPECT_EQ(pixel(img, 9 * 52 + 51, 467), kFreeColour);  // block corner
  EXPECT_EQ(pixel(img, 8 * 52 + 51, 416), kOccupiedColour);
  // Grid row 0 (the bottom pixel rows) is all free.
  for (int x = 0; x < 520; x += 13) EXPECT_EQ(pixel(img, x, 519), kFreeColour);
}

TEST(RenderTool, WillowEveryPixelMatchesItsCell) {
  testing::TempDir dir;
  const std::string yaml =
      testing::data_path("real/willow/willow-2010-02-18-0.10.yaml");
  ASSERT_EQ(
      testing::run_tool("render", quote(yaml) + " -o " +
                                      quote(dir.file("w.png")) + " --scale 2")
          .status,
      0);
  const FloorMap map = read_floor_map(yaml);
  const cv::Mat img = cv::imread(dir.file("w.png"), cv::IMREAD_COLOR);
  ASSERT_EQ(img.cols, 2 * 566);
  ASSERT_EQ(img.rows, 2 * 608);
  long wrong = 0, free = 0, occupied = 0, unknown = 0;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      const std::int8_t v = map.cells.at(x / 2, 607 - y / 2);
      const Rgb want = v == kCellFree       ? kFreeColour
                       : v == kCellOccupied ? kOccupiedColour
                                            : kUnknownColour;
      wrong += !(pixel(img, x, y) == want);
      free += v == kCellFree;
      occupied += v == kCellOccupied;
      unknown += v == kCellUnknown;
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(free, 0);  // all three colours occur
  EXPECT_GT(occupied, 0);
  EXPECT_GT(unknown, 0);
}

TEST(RenderLibrary, AutoScaleAndColours) {
  EXPECT_EQ(auto_scale(GridGeometry{10, 3, 0.1, {}}), 52);
  EXPECT_EQ(auto_scale(GridGeometry{512, 3, 0.1, {}}), 1);
  EXPECT_EQ(auto_scale(GridGeometry{300, 200, 0.1, {}}), 2);
  EXPECT_EQ(auto_scale(GridGeometry{5000, 200, 0.1, {}}), 1);
  EXPECT_EQ(occupancy_colour(kCellFree), kFreeColour);
  EXPECT_EQ(occupancy_colour(kCellOccupied), kOccupiedColour);
  EXPECT_EQ(occupancy_colour(kCellUnknown), kUnknownColour);
  EXPECT_EQ(occupancy_colour(50).r, 128);  // scale mode: linear grey
}

TEST(RenderLibrary, CanvasMapsWorldNorthUp) {
  const GridGeometry g{4, 2, 0.5, Eigen::Vector2d(-1.0, 10.0)};
  Canvas c(g, 3, kUnknownColour);
  ASSERT_EQ(c.image().width, 12);
  ASSERT_EQ(c.image().height, 6);
  // The lower-left world corner is the bottom-left picture corner.
  const Eigen::Vector2d p = c.world_to_pixel(Eigen::Vector2d(-1.0, 10.0));
  EXPECT_DOUBLE_EQ(p.x(), 0.0);
  EXPECT_DOUBLE_EQ(p.y(), 6.0);
  const Eigen::Vector2d q = c.world_to_pixel(Eigen::Vector2d(1.0, 11.0));
  EXPECT_DOUBLE_EQ(q.x(), 12.0);
  EXPECT_DOUBLE_EQ(q.y(), 0.0);
  c.fill_cell(3, 1, kOccupiedColour);  // top-right cell
  EXPECT_EQ(c.image().at(9, 0), kOccupiedColour);
  EXPECT_EQ(c.image().at(11, 2), kOccupiedColour);
  EXPECT_EQ(c.image().at(8, 0), kUnknownColour);
  EXPECT_EQ(c.image().at(9, 3), kUnknownColour);
  EXPECT_THROW(Canvas(g, 0, kUnknownColour), Error);
  EXPECT_THROW(Canvas(g, 5000, kUnknownColour), Error);  // 20000 px wide
}

TEST(RenderLibrary, EncodedPngDecodesToTheSamePixels) {
  RgbImage img;
  img.width = 3;
  img.height = 2;
  img.rgb = {255, 0,  0,  0,  255, 0,  0,  0,  255,
             10,  20, 30, 40, 50,  60, 70, 80, 90};
  const std::vector<std::uint8_t> png = encode_png(img);
  const cv::Mat m = cv::imdecode(png, cv::IMREAD_COLOR);
  ASSERT_EQ(m.cols, 3);
  ASSERT_EQ(m.rows, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) EXPECT_EQ(pixel(m, x, y), img.at(x, y));
  EXPECT_EQ(encode_png(img), png);  // deterministic bytes
}

}  // namespace
}  // namespace ts
