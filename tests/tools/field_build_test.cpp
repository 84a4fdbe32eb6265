// field-build end to end on real maps (Willow Garage; geb079 through
// map-project) and on generated rooms, and the tensor-field layer of
// render on its output: picture size, walls, streak direction, tint,
// determinism. Error paths: field_build_cli_test.sh.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "field/synthetic_floor.h"
#include "io/constraints_csv.h"
#include "io/floor_map.h"
#include "io/tfield.h"
#include "support/test_support.h"

namespace ts {
namespace {

using nlohmann::json;
using testing::quote;

TEST(FieldBuildTool, WillowGarage) {
  testing::TempDir dir;
  const std::string yaml =
      testing::data_path("real/willow/willow-2010-02-18-0.10.yaml");
  const testing::CommandResult r = testing::run_tool(
      "field-build", quote(yaml) + " -o " + quote(dir.file("w.tfield")) +
                         " --constraints " + quote(dir.file("w.csv")));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  // 566 x 608 cells at 0.1 m plus 0.5 m = 5 cells on every side.
  EXPECT_EQ(j["width"], 576);
  EXPECT_EQ(j["height"], 618);
  EXPECT_EQ(j["origin"][0], -0.5);
  EXPECT_EQ(j["frames"], 1);
  EXPECT_EQ(j["non_finite_cells"], 0);
  EXPECT_LE(j["norm"]["max"].get<double>(), 1.0 + 1e-6);
  EXPECT_GT(j["norm"]["min"].get<double>(), 0.0);
  const json& k = j["key_frame"];
  // This map marks walls mostly as uncertain grey: only 544 cells are
  // occupied, most of them isolated specks. Each speck is a sample of its
  // own (so samples come close to the boundary cells), and specks have no
  // tangent (so about half the samples carry a constraint).
  const double cells = k["boundary_cells"], samples = k["samples"],
               constraints = k["constraints"];
  EXPECT_GT(cells, 400);
  EXPECT_LE(samples, cells);
  EXPECT_GE(samples, k["boundary_length_m"].get<double>() / (2 * 0.2));
  EXPECT_LT(constraints, samples);
  EXPECT_GT(constraints, 0.3 * samples);
  const std::vector<TangentConstraint> csv =
      read_constraints_csv(dir.file("w.csv"));
  EXPECT_EQ(csv.size(), static_cast<std::size_t>(constraints));
  const TensorField f = read_tfield(dir.file("w.tfield"));
  EXPECT_NE(f.provenance.find("blend=weight_normalised sigma_m=0.5"),
            std::string::npos);
  EXPECT_EQ(f.provenance.rfind("field-build ", 0), 0u);
}

TEST(FieldBuildTool, Geb079ThroughMapProject) {
  testing::TempDir dir;
  const std::string bt = testing::data_path("real/octomap_geb079/geb079.bt");
  ASSERT_EQ(testing::run_tool("map-project", "-q " + quote(bt) + " -o " +
                                                 quote(dir.file("geb.yaml")))
                .status,
            0);
  const testing::CommandResult r =
      testing::run_tool("field-build", quote(dir.file("geb.yaml")) + " -o " +
                                           quote(dir.file("geb.tfield")));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  const FloorMap map = read_floor_map(dir.file("geb.yaml"));
  EXPECT_EQ(j["width"], map.cells.width() + 20);
  EXPECT_EQ(j["height"], map.cells.height() + 20);
  const json& k = j["key_frame"];
  // Farthest-point samples are d_s to 2 d_s apart along the boundary; the
  // boundary length estimate (cells x resolution) overcounts staircases
  // and both faces of thin walls, so samples x d_s / length lies well
  // inside [0.25, 1].
  const double length = k["boundary_length_m"], samples = k["samples"];
  EXPECT_GT(length, 300.0);
  const double ratio = samples * 0.2 / length;
  EXPECT_GT(ratio, 0.4) << samples << " samples, " << length << " m";
  EXPECT_LT(ratio, 0.9) << samples << " samples, " << length << " m";
  EXPECT_GT(k["constraints"].get<double>(), 0.7 * samples);
  EXPECT_EQ(j["non_finite_cells"], 0);
}

TEST(FieldBuildTool, DeterministicOptionsAndResolution) {
  testing::TempDir dir;
  write_floor_map(dir.file("room.yaml"),
                  testing::room_map(6, 6, 17 * M_PI / 180, 0.075, 0.05));
  const std::string in = quote(dir.file("room.yaml"));
  // Same input and options (and output name: it is in the provenance),
  // same bytes.
  const std::string out = " -o " + quote(dir.file("a.tfield"));
  ASSERT_EQ(testing::run_tool("field-build", "-q " + in + out).status, 0);
  ASSERT_EQ(std::rename(dir.file("a.tfield").c_str(),
                        dir.file("first.tfield").c_str()),
            0);
  ASSERT_EQ(testing::run_tool("field-build", "-q " + in + out).status, 0);
  const std::string a = testing::read_file(dir.file("a.tfield"));
  EXPECT_TRUE(a == testing::read_file(dir.file("first.tfield")));
  // The provenance records the options, but no path other than the inputs
  // and outputs given.
  EXPECT_EQ(a.find(dir.path() + "/."), std::string::npos);
  // A coarser grid over the same extent, a frame time, a wider margin.
  const testing::CommandResult r = testing::run_tool(
      "field-build", in + " -o " + quote(dir.file("c.tfield")) +
                         " --resolution 0.1 --time 4 --margin 1 --ds 0.3");
  ASSERT_EQ(r.status, 0) << r.err;
  const TensorField c = read_tfield(dir.file("c.tfield"));
  const FloorMap map = read_floor_map(dir.file("room.yaml"));
  EXPECT_EQ(c.grid.resolution, 0.1);
  EXPECT_EQ(c.grid.width,
            static_cast<int>(std::ceil(map.cells.width() * 0.05 / 0.1)) + 20);
  EXPECT_EQ(c.times, std::vector<double>{4.0});
  EXPECT_NE(c.provenance.find("ds=0.3"), std::string::npos);
  EXPECT_NE(c.provenance.find("sigma_m=0.75"), std::string::npos);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["key_frame"]["sigma_m"], 0.75);
  EXPECT_LT(j["key_frame"]["samples"].get<int>(), 76);  // fewer than at 0.2
}

// Pixel (x, y) of a decoded PNG as (r, g, b).
cv::Vec3d rgb(const cv::Mat& bgr, int x, int y) {
  const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
  return {double(p[2]), double(p[1]), double(p[0])};
}

TEST(FieldBuildTool, RenderDrawsTheFieldOverTheMap) {
  testing::TempDir dir;
  const FloorMap map = testing::room_map(6, 6, 0.0, 0.075, 0.05);
  write_floor_map(dir.file("room.yaml"), map);
  ASSERT_EQ(
      testing::run_tool("field-build", "-q " + quote(dir.file("room.yaml")) +
                                           " -o " + quote(dir.file("k.tfield")))
          .status,
      0);
  const std::string args = quote(dir.file("k.tfield")) + " --map " +
                           quote(dir.file("room.yaml")) + " --scale 3 -o ";
  const testing::CommandResult r =
      testing::run_tool("render", args + quote(dir.file("f.png")));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["layers"].size(), 2u);
  EXPECT_EQ(j["layers"][0]["layer"], "floor map");
  EXPECT_EQ(j["layers"][1]["layer"], "tensor field");
  EXPECT_EQ(j["layers"][1]["frame"], 0);
  const TensorField field = read_tfield(dir.file("k.tfield"));
  const cv::Mat img = cv::imread(dir.file("f.png"), cv::IMREAD_COLOR);
  ASSERT_EQ(img.cols, 3 * field.grid.width);
  ASSERT_EQ(img.rows, 3 * field.grid.height);
  auto pixel_of = [&](double x, double y) {  // world point -> pixel
    const Eigen::Vector2d g = field.grid.world_to_grid(Eigen::Vector2d(x, y));
    return cv::Point(static_cast<int>(g.x() * 3),
                     static_cast<int>((field.grid.height - g.y()) * 3));
  };
  // Occupied wall cells stay black under the multiplied field.
  const cv::Point wall = pixel_of(0.0, 3.03);
  EXPECT_EQ(rgb(img, wall.x, wall.y), cv::Vec3d(0, 0, 0));
  // Streaks run along the walls: in a 30 x 30 pixel patch 0.5 m inside the
  // bottom wall the intensity varies far less along x than along y, and
  // the other way round next to the left wall.
  auto roughness = [&](cv::Point c, int dx, int dy) {
    double sum = 0;
    for (int v = -15; v < 15; ++v)
      for (int u = -15; u < 15; ++u) {
        const cv::Vec3d a = rgb(img, c.x + u, c.y + v);
        const cv::Vec3d b = rgb(img, c.x + u + dx, c.y + v + dy);
        sum += std::abs((a[0] + a[1] + a[2]) - (b[0] + b[1] + b[2]));
      }
    return sum;
  };
  const cv::Point bottom = pixel_of(0.0, -2.5), left = pixel_of(-2.5, 0.0);
  EXPECT_LT(roughness(bottom, 1, 0), 0.5 * roughness(bottom, 0, 1));
  EXPECT_LT(roughness(left, 0, 1), 0.5 * roughness(left, 1, 0));
  // Tint: blue next to a wall (|T| = 1), red at the room centre where the
  // four walls cancel (a degenerate point).
  auto mean = [&](cv::Point c) {
    cv::Vec3d s(0, 0, 0);
    for (int v = -3; v <= 3; ++v)
      for (int u = -3; u <= 3; ++u) s += rgb(img, c.x + u, c.y + v);
    return s / 49.0;
  };
  const cv::Vec3d near_wall = mean(bottom), centre = mean(pixel_of(0, 0));
  EXPECT_GT(near_wall[2], 1.5 * near_wall[0]) << near_wall;
  EXPECT_GT(centre[0], 1.5 * centre[2]) << centre;
  // Same input, same bytes; the field over a floor-map base layer takes
  // the map's grid.
  ASSERT_EQ(testing::run_tool("render", "-q " + args + quote(dir.file("g.png")))
                .status,
            0);
  EXPECT_EQ(testing::read_file(dir.file("f.png")),
            testing::read_file(dir.file("g.png")));
  const testing::CommandResult over = testing::run_tool(
      "render", quote(dir.file("room.yaml")) + " " +
                    quote(dir.file("k.tfield")) + " --scale 2 -o " +
                    quote(dir.file("h.png")));
  ASSERT_EQ(over.status, 0) << over.err;
  EXPECT_EQ(json::parse(over.out)["width"], 2 * map.cells.width());
}

}  // namespace
}  // namespace ts
