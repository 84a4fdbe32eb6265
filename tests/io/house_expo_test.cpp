// The HouseExpo plan reader on the repo's real plan and on broken plans:
// every malformed input is a ts::Error naming the source and the key.

#include "io/house_expo.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

HouseExpoPlan parse(const std::string& text) {
  std::istringstream in(text);
  return read_house_expo(in, "plan.json");
}

// The error message of parsing `text` ("" when it parses).
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "plan.json");
    return e.what();
  }
  return "";
}

TEST(HouseExpo, ReadsTheSharedPlan) {
  const HouseExpoPlan p =
      read_house_expo(testing::data_path("real/house_expo/0004d52d.json"));
  EXPECT_EQ(p.id, "0004d52d1aeeb8ae6de39d6bd993e992");
  EXPECT_EQ(p.contour.size(), 147u);  // 147 distinct vertices, one contour
  // Stored clockwise; read counter-clockwise with the same area.
  EXPECT_NEAR(polygon_signed_area(p.contour), 57.30435, 1e-9);
  ASSERT_EQ(p.rooms.size(), 3u);
  EXPECT_EQ(p.rooms[0].category, "Storage");  // file order
  EXPECT_EQ(p.rooms[1].category, "Bedroom");
  EXPECT_EQ(p.rooms[2].category, "Room");
  EXPECT_EQ(p.rooms[1].box, Eigen::Vector4d(5.03, -0.04, 10.28, 3.7));
  EXPECT_EQ(p.room_num, 4);
}

TEST(HouseExpo, NormalisesTheContour) {
  // Clockwise, with a repeated vertex and the first vertex repeated last.
  const HouseExpoPlan p =
      parse(R"({"verts": [[0,0],[0,2],[0,2],[3,2],[3,0],[0,0]]})");
  ASSERT_EQ(p.contour.size(), 4u);
  EXPECT_DOUBLE_EQ(polygon_signed_area(p.contour), 6.0);
  EXPECT_TRUE(p.rooms.empty());
  EXPECT_EQ(p.room_num, -1);
  EXPECT_EQ(p.id, "");
}

TEST(HouseExpo, MalformedPlansAreErrors) {
  const auto expect = [](const std::string& text, const std::string& part) {
    const std::string what = error_of(text);
    EXPECT_NE(what.find(part), std::string::npos)
        << "input " << text << " gave '" << what << "'";
  };
  expect("", "not valid JSON");
  expect("{\"verts\": [[0,0],[1,0]", "not valid JSON");
  expect("[1, 2]", "expected a JSON object");
  expect("{}", "missing required key 'verts'");
  expect(R"({"verts": 3})", "'verts' must be an array");
  expect(R"({"verts": [[[0,0],[1,0],[1,1]]]})", "several polygons");
  expect(R"({"verts": [[0,0],[1,0]]})", "at least 3 distinct points");
  expect(R"({"verts": [[0,0],[1,0],[1,1,2]]})", "verts[2] must be an [x, y]");
  expect(R"({"verts": [[0,0],["a",0],[1,1]]})", "verts[1] must be an [x, y]");
  expect(R"({"verts": [[0,0],[2,2],[2,0],[0,2]]})", "cross or touch");
  expect(R"({"verts": [[0,0],[1,0],[2,0]]})", "folds back");
  expect(R"({"verts": [[0,0],[2,0],[1,0],[1,1]]})", "folds back");
  expect(R"({"verts": [[0,0],[1,0],[1,1]], "room_category": []})",
         "'room_category' must be an object");
  expect(
      R"({"verts": [[0,0],[1,0],[1,1]], "room_category": {"Bed": [[0,0,1]]}})",
      "room_category.Bed[0] must be [x1, y1, x2, y2]");
  expect(
      R"({"verts": [[0,0],[1,0],[1,1]], "room_category": {"Bed": [[1,0,0,1]]}})",
      "x1 < x2");
  expect(R"({"verts": [[0,0],[1,0],[1,1]], "room_num": -2})", "room_num");
  expect(R"({"verts": [[0,0],[1,0],[1,1]], "id": 7})", "'id' must be a string");
  EXPECT_EQ(error_of(R"({"verts": [[0,0],[1,0],[1,1]], "bbox": "ignored"})"),
            "");
}

TEST(HouseExpo, MissingFileIsAnError) {
  testing::TempDir dir;
  try {
    read_house_expo(dir.file("none.json"));
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), dir.file("none.json"));
  }
}

}  // namespace
}  // namespace ts
