// Camera profiles: the built-in Kinect v1 profile against docs/design.md §4,
// the public data sets' profiles (TUM RGB-D fr1/fr2/fr3, ICL-NUIM) against
// their published intrinsics, round trip, every built-in profile readable,
// one error per required key, and the resolution of built-in names.

#include "io/camera_profile.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "io/camera_intrinsics.h"
#include "support/test_support.h"

namespace ts {
namespace {

const std::string kKinectPath =
    testing::source_path("data/cameras/kinect-v1.json");

TEST(CameraProfile, KinectV1IsTheDesignsCamera) {
  const CameraProfile p = load_camera_profile("kinect-v1");
  EXPECT_EQ(p.name, "kinect-v1");
  const CameraIntrinsics& c = p.intrinsics;
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.height, 480);
  EXPECT_EQ(c.fx, 525.0);
  EXPECT_EQ(c.fy, 525.0);
  EXPECT_EQ(c.cx, 319.5);
  EXPECT_EQ(c.cy, 239.5);
  EXPECT_EQ(c.depth_scale, 5000.0);
  EXPECT_EQ(c.min_range, 0.5);
  EXPECT_EQ(c.max_range, 4.0);
  EXPECT_EQ(p.noise.type, DepthNoise::Type::kAxialQuadratic);
  EXPECT_EQ(p.noise.a, 0.0012);
  EXPECT_EQ(p.noise.b, 0.0019);
  EXPECT_EQ(p.noise.z0, 0.4);
  // sigma(z) = 0.0012 + 0.0019 (z - 0.4)^2: 1.2 mm at 0.4 m, 14.0 mm at 3 m.
  EXPECT_DOUBLE_EQ(p.noise.sigma(0.4), 0.0012);
  EXPECT_NEAR(p.noise.sigma(3.0), 0.014044, 1e-12);
  // A profile is an intrinsics file too.
  EXPECT_EQ(read_intrinsics(kKinectPath).fx, 525.0);
  // A name and the path name the same file.
  EXPECT_EQ(profile_path("cameras", "kinect-v1"), kKinectPath);
  EXPECT_EQ(profile_path("cameras", "./my.json"), "./my.json");
  EXPECT_EQ(profile_path("cameras", "my.json"), "my.json");
}

TEST(CameraProfile, EveryBuiltInProfileReads) {
  for (const std::string& name :
       testing::list_dir(testing::source_path("data/cameras"))) {
    if (name.size() < 5 || name.substr(name.size() - 5) != ".json") continue;
    const CameraProfile p =
        load_camera_profile(name.substr(0, name.size() - 5));
    EXPECT_EQ(p.name + ".json", name) << "the name key matches the file";
  }
}

// The TUM RGB-D benchmark's published colour-camera calibration per
// Freiburg sensor (the depth images are registered to the colour images),
// depth stored x 5000; and the ICL-NUIM camera with its flipped y axis.
TEST(CameraProfile, PublicDataSetProfiles) {
  struct Expected {
    const char* name;
    double fx, fy, cx, cy;
  };
  const Expected cases[] = {
      {"tum-fr1", 517.306408, 516.469215, 318.643040, 255.313989},
      {"tum-fr2", 520.908620, 521.007327, 325.141442, 249.701764},
      {"tum-fr3", 535.4, 539.2, 320.1, 247.6},
      {"icl-nuim", 481.2, -480.0, 319.5, 239.5},
  };
  for (const Expected& x : cases) {
    const CameraProfile p = load_camera_profile(x.name);
    EXPECT_EQ(p.name, x.name);
    const CameraIntrinsics& c = p.intrinsics;
    EXPECT_EQ(c.width, 640) << x.name;
    EXPECT_EQ(c.height, 480) << x.name;
    EXPECT_EQ(c.fx, x.fx) << x.name;
    EXPECT_EQ(c.fy, x.fy) << x.name;
    EXPECT_EQ(c.cx, x.cx) << x.name;
    EXPECT_EQ(c.cy, x.cy) << x.name;
    EXPECT_EQ(c.depth_scale, 5000.0) << x.name;
    // The intrinsics-only loader reads the same numbers from the name.
    const CameraIntrinsics k = load_camera_intrinsics(x.name);
    EXPECT_EQ(k.fx, c.fx);
    EXPECT_EQ(k.cy, c.cy);
    EXPECT_EQ(k.max_range, c.max_range);
  }
  // The TUM sequences were recorded with Kinect v1s: its range and noise.
  const CameraProfile kinect = load_camera_profile("kinect-v1");
  for (const char* name : {"tum-fr1", "tum-fr2", "tum-fr3"}) {
    const CameraProfile p = load_camera_profile(name);
    EXPECT_EQ(p.intrinsics.min_range, kinect.intrinsics.min_range);
    EXPECT_EQ(p.intrinsics.max_range, kinect.intrinsics.max_range);
    EXPECT_EQ(p.noise.sigma(3.0), kinect.noise.sigma(3.0));
  }
  // A plain intrinsics file (no name, no noise) is fine for the
  // intrinsics-only loader, not for a profile.
  testing::TempDir dir;
  testing::write_file(dir.file("k.json"),
                      R"({"width": 4, "height": 3, "fx": 2, "fy": 2,
                          "cx": 1.5, "cy": 1})");
  EXPECT_EQ(load_camera_intrinsics(dir.file("k.json")).width, 4);
  EXPECT_THROW(load_camera_profile(dir.file("k.json")), Error);
  EXPECT_THROW(load_camera_intrinsics("tum-fr4"), Error);
}

TEST(CameraProfile, RoundTrip) {
  CameraProfile p;
  p.name = "test-cam";
  p.intrinsics.width = 320;
  p.intrinsics.height = 240;
  p.intrinsics.fx = 262.25;
  p.intrinsics.fy = -263.5;
  p.intrinsics.min_range = 0.25;
  p.intrinsics.max_range = 6.5;
  p.noise = {DepthNoise::Type::kAxialQuadratic, 0.001, 0.002, 0.3};
  std::stringstream s;
  write_camera_profile(s, p);
  const CameraProfile r = read_camera_profile(s, "mem");
  EXPECT_EQ(r.name, "test-cam");
  EXPECT_EQ(r.intrinsics.width, 320);
  EXPECT_EQ(r.intrinsics.fy, -263.5);
  EXPECT_EQ(r.intrinsics.max_range, 6.5);
  EXPECT_EQ(r.noise.type, DepthNoise::Type::kAxialQuadratic);
  EXPECT_EQ(r.noise.a, 0.001);
  EXPECT_EQ(r.noise.b, 0.002);
  EXPECT_EQ(r.noise.z0, 0.3);

  p.noise = DepthNoise{};
  testing::TempDir dir;
  write_camera_profile(dir.file("c.json"), p);
  const CameraProfile q = read_camera_profile(dir.file("c.json"));
  EXPECT_EQ(q.noise.type, DepthNoise::Type::kNone);
  EXPECT_EQ(q.noise.sigma(2.0), 0.0);
}

// The error of reading the Kinect profile after `edit`.
std::string error_after(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json doc = nlohmann::json::parse(testing::read_file(kKinectPath));
  edit(doc);
  std::istringstream in(doc.dump());
  try {
    read_camera_profile(in, "cam.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "cam.json");
    return e.what();
  }
  ADD_FAILURE() << "accepted " << doc.dump();
  return "";
}

TEST(CameraProfile, EveryMissingKeyIsNamed) {
  for (const char* key : {"name", "width", "height", "fx", "fy", "cx", "cy",
                          "depth_scale", "min_range", "max_range", "noise"}) {
    const std::string what =
        error_after([&](nlohmann::json& d) { d.erase(key); });
    EXPECT_NE(what.find(std::string("'") + key + "'"), std::string::npos)
        << key << ": " << what;
  }
  for (const char* key : {"type", "a", "b", "z0"}) {
    const std::string what =
        error_after([&](nlohmann::json& d) { d["noise"].erase(key); });
    EXPECT_NE(what.find(std::string("'noise.") + key + "'"), std::string::npos)
        << key << ": " << what;
  }
}

TEST(CameraProfile, InvalidValues) {
  EXPECT_NE(error_after([](nlohmann::json& d) {
              d["noise"]["a"] = -0.1;
            }).find("'noise.a' must be >= 0"),
            std::string::npos);
  EXPECT_NE(error_after([](nlohmann::json& d) {
              d["noise"]["type"] = "tof";
            }).find("'noise.type'"),
            std::string::npos);
  EXPECT_NE(error_after([](nlohmann::json& d) {
              d["noise"]["c"] = 1;
            }).find("unknown key 'noise.c'"),
            std::string::npos);
  EXPECT_NE(
      error_after([](nlohmann::json& d) { d["name"] = ""; }).find("'name'"),
      std::string::npos);
  EXPECT_NE(error_after([](nlohmann::json& d) { d["fx"] = 0; }).find("'fx'"),
            std::string::npos);
  EXPECT_NE(error_after([](nlohmann::json& d) {
              d["max_range"] = 0.2;
            }).find("'max_range'"),
            std::string::npos);
  std::istringstream broken("{\"name\": ");
  EXPECT_THROW(read_camera_profile(broken, "x"), Error);
}

TEST(CameraProfile, UnknownBuiltInNameListsTheKnownOnes) {
  try {
    load_camera_profile("kinect-v9");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "kinect-v9");
    EXPECT_NE(std::string(e.what()).find("kinect-v1"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(load_camera_profile("/no/such/profile.json"), Error);
}

}  // namespace
}  // namespace ts
