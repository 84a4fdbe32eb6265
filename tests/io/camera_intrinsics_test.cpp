// Camera intrinsics JSON: round trip, defaults, and one error per key.

#include "io/camera_intrinsics.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

CameraIntrinsics parse(const std::string& text) {
  std::istringstream in(text);
  return read_intrinsics(in, "cam.json");
}

const char kMinimal[] =
    R"({"width": 640, "height": 480, "fx": 481.2, "fy": -480.0,
        "cx": 319.5, "cy": 239.5})";

TEST(CameraIntrinsics, RoundTrip) {
  CameraIntrinsics c;
  c.width = 320;
  c.height = 240;
  c.fx = 262.5;
  c.fy = -262.123456789012;
  c.cx = 159.75;
  c.cy = 119.25;
  c.depth_scale = 1000;
  c.min_range = 0.5;
  c.max_range = 4.0;
  std::stringstream s;
  write_intrinsics(s, c);
  const CameraIntrinsics r = read_intrinsics(s, "mem");
  EXPECT_EQ(r.width, 320);
  EXPECT_EQ(r.height, 240);
  EXPECT_EQ(r.fx, c.fx);
  EXPECT_EQ(r.fy, c.fy);  // bit-exact: JSON numbers round-trip
  EXPECT_EQ(r.cx, c.cx);
  EXPECT_EQ(r.cy, c.cy);
  EXPECT_EQ(r.depth_scale, 1000);
  EXPECT_EQ(r.min_range, 0.5);
  EXPECT_EQ(r.max_range, 4.0);

  testing::TempDir dir;
  write_intrinsics(dir.file("c.json"), c);
  EXPECT_EQ(read_intrinsics(dir.file("c.json")).fy, c.fy);
}

TEST(CameraIntrinsics, DefaultsNegativeFyAndUnknownKeys) {
  std::string text = kMinimal;
  text.insert(text.size() - 1,
              R"(, "noise": {"model": "kinect", "sigma": [0.0012, 0.0019]})");
  const CameraIntrinsics c = parse(text);
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.fy, -480.0);
  EXPECT_EQ(c.depth_scale, 5000.0);
  EXPECT_EQ(c.min_range, 0.0);
  EXPECT_EQ(c.max_range, 0.0);
  // Negative fy: a pixel above the centre row goes to +y.
  EXPECT_GT(c.backproject(319.5, 0.0, 2.0).y(), 0.0);
}

void expect_error(const std::string& text, const std::string& needle) {
  try {
    parse(text);
    FAIL() << "no error for " << text;
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "cam.json");
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.message();
  }
}

std::string with(const std::string& key_value) {
  std::string text = kMinimal;
  text.insert(text.size() - 1, ", " + key_value);
  return text;
}

TEST(CameraIntrinsics, ErrorsNameTheKey) {
  expect_error(R"({"width": 640, "height": 480, "fy": 1, "cx": 1, "cy": 1})",
               "missing required key 'fx'");
  expect_error(R"({"width": 640, "fx": 1, "fy": 1, "cx": 1, "cy": 1})",
               "missing required key 'height'");
  expect_error(R"({"width": 0, "height": 480, "fx": 1, "fy": 1, "cx": 1,
                   "cy": 1})",
               "'width' must be a positive whole number");
  expect_error(R"({"width": -640, "height": 480, "fx": 1, "fy": 1, "cx": 1,
                   "cy": 1})",
               "'width'");
  expect_error(R"({"width": 640.5, "height": 480, "fx": 1, "fy": 1, "cx": 1,
                   "cy": 1})",
               "'width'");
  expect_error(R"({"width": 640, "height": 480, "fx": 0, "fy": 1, "cx": 1,
                   "cy": 1})",
               "'fx' must not be 0");
  expect_error(R"({"width": 640, "height": 480, "fx": "525", "fy": 1,
                   "cx": 1, "cy": 1})",
               "'fx' must be a number");
  expect_error(with(R"("depth_scale": 0)"), "'depth_scale' must be > 0");
  expect_error(with(R"("depth_scale": -5000)"), "'depth_scale'");
  expect_error(with(R"("min_range": 2, "max_range": 1)"),
               "'max_range' must be greater than 'min_range'");
  expect_error(with(R"("max_range": -1)"), "'max_range'");
  expect_error(with(R"("min_range": -0.1)"), "'min_range'");
  expect_error("{\"width\": 640,", "not valid JSON");
  expect_error("[1, 2]", "expected a JSON object");
}

TEST(CameraIntrinsics, MissingFile) {
  EXPECT_THROW(read_intrinsics("/nonexistent/cam.json"), Error);
}

}  // namespace
}  // namespace ts
