// Scan folders: the TUM RGB-D layout generated in a temporary folder (with a
// frame whose pose is missing), the simple layout on the real ICL-NUIM
// frames and on generated PGM / float TIFF frames named by number or by
// timestamp, the stamped-files layout, the point-cloud layout, and the error
// paths (pose lists that match no frame list, empty depth folders).

#include "io/scan_log.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <limits>

#include "core/error.h"
#include "io/camera_intrinsics.h"
#include "io/depth_image.h"
#include "io/point_cloud.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::TempDir;
using testing::write_file;

// 16 x 12 pixels, f = 10 px, principal point on pixel (8, 6), 0.5 m minimum.
CameraIntrinsics small_camera() {
  CameraIntrinsics c;
  c.width = 16;
  c.height = 12;
  c.fx = c.fy = 10.0;
  c.cx = 8.0;
  c.cy = 6.0;
  c.depth_scale = 5000.0;
  c.min_range = 0.5;
  return c;
}

// A plane 2 m in front of the camera, one invalid pixel (3, 2) and one pixel
// (5, 5) closer than min_range.
DepthImage plane_image() {
  DepthImage d;
  d.width = 16;
  d.height = 12;
  d.raw.assign(16 * 12, 10000);  // 2 m * 5000
  d.raw[2 * 16 + 3] = 0;
  d.raw[5 * 16 + 5] = 1000;  // 0.2 m
  return d;
}

// TUM RGB-D folder: depth.txt lists frames out of time order; the frame at
// 10.5 s has no groundtruth pose within 0.02 s; frames 20.000 and 20.010
// compete for the single pose at 20.008 (associate.py gives it to the closer
// 20.010).
void make_tum_folder(const std::string& dir, bool with_json = true) {
  mkdir((dir + "/depth").c_str(), 0755);
  for (const char* name : {"a", "b", "c", "d", "e"})
    write_depth_png(dir + "/depth/" + name + ".png", plane_image());
  write_file(dir + "/depth.txt",
             "# depth maps\n# timestamp filename\n"
             "10.000000 depth/a.png\n"
             "10.500000 depth/c.png\n"
             "10.250000 depth/b.png\n"
             "20.000000 depth/d.png\n"
             "20.010000 depth/e.png\n");
  write_file(dir + "/groundtruth.txt",
             "# timestamp tx ty tz qx qy qz qw\n"
             "10.012 9 9 9 0 0 0 1\n"
             "10.005 1 2 3 0 0 0 1\n"
             "10.260 4 5 6 0 0 1 0\n"
             "10.560 7 7 7 0 0 0 1\n"
             "20.008 8 8 8 0 0 0 1\n");
  if (with_json) write_intrinsics(dir + "/intrinsics.json", small_camera());
}

TEST(ScanLog, TumRgbdLayoutAssociationAndSkippedFrame) {
  TempDir dir;
  make_tum_folder(dir.path());
  const ScanLog log = ScanLog::open(dir.path());
  EXPECT_EQ(log.layout(), ScanLayout::kTumRgbd);
  ASSERT_TRUE(log.has_intrinsics());
  EXPECT_EQ(log.intrinsics().fx, 10.0);
  const auto& e = log.entries();
  ASSERT_EQ(e.size(), 5u);
  // Sorted by time.
  EXPECT_EQ(e[0].time, 10.0);
  EXPECT_EQ(e[1].time, 10.25);
  EXPECT_EQ(e[2].time, 10.5);
  EXPECT_EQ(e[0].file, dir.path() + "/depth/a.png");
  EXPECT_EQ(e[1].file, dir.path() + "/depth/b.png");
  // Nearest pose (10.005, not 10.012).
  ASSERT_TRUE(e[0].has_pose);
  EXPECT_EQ(e[0].camera_to_world.translation, Eigen::Vector3d(1, 2, 3));
  ASSERT_TRUE(e[1].has_pose);
  EXPECT_EQ(e[1].camera_to_world.translation, Eigen::Vector3d(4, 5, 6));
  EXPECT_DOUBLE_EQ(e[1].camera_to_world.rotation.z(), 1.0);
  // 10.56 is 0.06 s away: reported, not fatal.
  EXPECT_FALSE(e[2].has_pose);
  EXPECT_NE(e[2].skip_reason.find("no pose in groundtruth.txt within 0.02 s"),
            std::string::npos)
      << e[2].skip_reason;
  // One pose serves one frame: the closer one.
  EXPECT_FALSE(e[3].has_pose);
  ASSERT_TRUE(e[4].has_pose);
  EXPECT_EQ(e[4].camera_to_world.translation, Eigen::Vector3d(8, 8, 8));

  // A wider tolerance finds a pose for 10.5 (10.56).
  ScanLogOptions wide;
  wide.association_tolerance = 0.1;
  EXPECT_TRUE(ScanLog::open(dir.path(), wide).entries()[2].has_pose);
}

TEST(ScanLog, LoadPointsBackProjectsZDepth) {
  TempDir dir;
  make_tum_folder(dir.path());
  const ScanLog log = ScanLog::open(dir.path() + "/");  // trailing slash ok
  const auto points = log.load_points(0);
  ASSERT_EQ(points.size(), 16u * 12u - 2u);  // minus invalid and too close
  for (const auto& p : points) EXPECT_FLOAT_EQ(p.z(), 2.0f);
  // Pixel (0, 0): ((0 - 8) * 2 / 10, (0 - 6) * 2 / 10, 2).
  EXPECT_FLOAT_EQ(points[0].x(), -1.6f);
  EXPECT_FLOAT_EQ(points[0].y(), -1.2f);
  // Last pixel (15, 11).
  EXPECT_FLOAT_EQ(points.back().x(), 1.4f);
  EXPECT_FLOAT_EQ(points.back().y(), 1.0f);
  // Stride 2: even u and v only (8 x 6); the two special pixels are odd.
  const auto strided = log.load_points(0, 2);
  EXPECT_EQ(strided.size(), 48u);
  EXPECT_FLOAT_EQ(strided[1].x(), (2 - 8) * 0.2f);
  EXPECT_THROW(log.load_points(5), Error);
  EXPECT_THROW(log.load_points(0, 0), Error);
}

TEST(ScanLog, IntrinsicsOverrideAndSizeCheck) {
  TempDir dir;
  make_tum_folder(dir.path());
  ScanLogOptions o;
  CameraIntrinsics other = small_camera();
  other.width = 640;
  other.height = 480;
  o.intrinsics = other;
  const ScanLog log = ScanLog::open(dir.path(), o);
  EXPECT_EQ(log.intrinsics().width, 640);  // the option wins over the JSON
  try {
    log.load_points(0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), dir.path() + "/depth/a.png");
    EXPECT_NE(e.message().find("is 16x12 pixels, the camera intrinsics say "
                               "640x480"),
              std::string::npos)
        << e.message();
  }
}

TEST(ScanLog, DepthLayoutWithoutIntrinsicsIsAnError) {
  TempDir dir;
  make_tum_folder(dir.path(), /*with_json=*/false);
  try {
    ScanLog::open(dir.path());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), dir.path());
    EXPECT_NE(e.message().find("no camera intrinsics"), std::string::npos);
  }
  ScanLogOptions o;
  o.intrinsics = small_camera();
  EXPECT_EQ(ScanLog::open(dir.path(), o).entries().size(), 5u);
}

TEST(ScanLog, IclNuimSimpleLayout) {
  TempDir dir;
  // The intrinsics published with the data, as a JSON file of our own.
  write_file(dir.file("icl.json"),
             R"({"width": 640, "height": 480, "fx": 481.2, "fy": -480.0,
                 "cx": 319.5, "cy": 239.5, "depth_scale": 5000})");
  ScanLogOptions o;
  o.intrinsics = read_intrinsics(dir.file("icl.json"));
  const ScanLog log = ScanLog::open(testing::data_path("real/icl_nuim_5"), o);
  EXPECT_EQ(log.layout(), ScanLayout::kSimple);
  ASSERT_EQ(log.entries().size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(log.entries()[k].time, k + 1.0);
    EXPECT_TRUE(log.entries()[k].has_pose);
  }
  // pose.txt line 2: -0.101611 0.08215 -2.33163 -0.0231916 -0.376659
  // -0.17448 0.909476.
  const Pose3D& p = log.entries()[1].camera_to_world;
  EXPECT_NEAR(
      (p.translation - Eigen::Vector3d(-0.101611, 0.08215, -2.33163)).norm(),
      0.0, 1e-12);
  EXPECT_NEAR(p.rotation.w(), 0.909476, 1e-5);
  EXPECT_NEAR(p.rotation.y(), -0.376659, 1e-5);
  EXPECT_EQ(log.entries()[4].file,
            testing::data_path("real/icl_nuim_5") + "/depth/5.png");

  const auto points = log.load_points(0);
  EXPECT_EQ(points.size(), 640u * 480u);  // synthetic data: no holes
  // Negative fy: the top-left pixel is left (x < 0) and up (y > 0).
  EXPECT_LT(points[0].x(), 0.0f);
  EXPECT_GT(points[0].y(), 0.0f);
  EXPECT_EQ(log.load_points(0, 4).size(), 160u * 120u);

  // Without intrinsics the depth frames cannot be used.
  EXPECT_THROW(ScanLog::open(testing::data_path("real/icl_nuim_5")), Error);
}

TEST(ScanLog, PointCloudLayout) {
  TempDir dir;
  mkdir(dir.file("clouds").c_str(), 0755);
  PointList cloud;
  for (int k = 0; k < 10; ++k) cloud.emplace_back(k, 0.5f * k, 1.0f);
  write_point_cloud(dir.file("clouds/0.ply"), cloud);
  write_point_cloud(dir.file("clouds/1.pcd"), cloud);
  write_file(dir.file("clouds.txt"), "1.0 clouds/0.ply\n2.0 clouds/1.pcd\n");
  write_file(dir.file("groundtruth.txt"),
             "1.0 0 0 0 0 0 0 1\n2.0 0 0 1 0 0 0 1\n");
  const ScanLog log = ScanLog::open(dir.path());
  EXPECT_EQ(log.layout(), ScanLayout::kPointClouds);
  EXPECT_FALSE(log.has_intrinsics());
  ASSERT_EQ(log.entries().size(), 2u);
  EXPECT_EQ(log.load_points(1), cloud);
  const auto every_third = log.load_points(0, 3);
  ASSERT_EQ(every_third.size(), 4u);  // points 0, 3, 6, 9
  EXPECT_EQ(every_third[3], cloud[9]);
}

void expect_error(const std::string& folder, const std::string& file,
                  const std::string& needle) {
  try {
    ScanLog::open(folder);
    FAIL() << "no error, expected " << needle;
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.message();
  }
}

TEST(ScanLog, Errors) {
  TempDir dir;
  expect_error(dir.file("missing"), dir.file("missing"),
               "scan folder does not exist");
  expect_error(dir.path(), dir.path(), "matches no scan layout");
  write_file(dir.file("plain"), "x");
  expect_error(dir.file("plain"), dir.file("plain"), "is not a folder");

  make_tum_folder(dir.path());
  write_file(dir.file("groundtruth.txt"),
             "# header\n10.0 1 2 3 0 0 0 1\n10.5 1 2 3 0 0 1\n");
  expect_error(dir.path(), dir.file("groundtruth.txt"),
               "line 3: expected 8 columns");
  write_file(dir.file("groundtruth.txt"), "10.0 1 2 3 0 0 0 1\n");
  write_file(dir.file("depth.txt"), "10.0 depth/a.png extra\n");
  expect_error(dir.path(), dir.file("depth.txt"), "line 1: expected 2 columns");
  write_file(dir.file("depth.txt"), "ten depth/a.png\n");
  expect_error(dir.path(), dir.file("depth.txt"), "line 1 timestamp");
  write_file(dir.file("clouds.txt"), "");
  expect_error(dir.path(), dir.path(), "both depth.txt and clouds.txt");
}

// The plane of plane_image() as a float TIFF in metres (NaN for the invalid
// pixel), so that metric frames give the same points as the PNG.
DepthImage plane_metres() {
  const DepthImage raw = plane_image();
  DepthImage d;
  d.width = raw.width;
  d.height = raw.height;
  for (std::uint16_t v : raw.raw)
    d.metres.push_back(v == 0 ? std::numeric_limits<float>::quiet_NaN()
                              : static_cast<float>(v / 5000.0));
  return d;
}

// pose.txt with `n` poses, pose k (1-based) at x = k.
std::string pose_lines(int n) {
  std::string text = "# tx ty tz qx qy qz qw\n";
  for (int k = 1; k <= n; ++k) text += std::to_string(k) + " 0 0 0 0 0 1\n";
  return text;
}

TEST(ScanLog, SimpleLayoutPgmFramesByNumber) {
  TempDir dir;
  mkdir(dir.file("depth").c_str(), 0755);
  // Zero-padded numbers sort numerically; a README is ignored.
  for (const char* name : {"0010", "0002", "0001"})
    write_depth_image(dir.file(std::string("depth/") + name + ".pgm"),
                      plane_image());
  write_file(dir.file("depth/README.txt"), "not a frame");
  write_file(dir.file("pose.txt"), pose_lines(3));
  write_intrinsics(dir.file("intrinsics.json"), small_camera());
  const ScanLog log = ScanLog::open(dir.path());
  EXPECT_EQ(log.layout(), ScanLayout::kSimple);
  ASSERT_EQ(log.entries().size(), 3u);
  // One pose per frame in the order of the numbers (3 poses, 3 frames).
  const double times[3] = {1, 2, 10};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(log.entries()[k].time, times[k]);
    ASSERT_TRUE(log.entries()[k].has_pose);
    EXPECT_EQ(log.entries()[k].camera_to_world.translation.x(), k + 1.0);
  }
  EXPECT_EQ(log.entries()[2].file, dir.file("depth/0010.pgm"));
  EXPECT_EQ(log.load_points(2).size(), 16u * 12u - 2u);

  // Ten poses for frames 1, 2, 10: one line per number, line n for frame n.
  write_file(dir.file("pose.txt"), pose_lines(10));
  const ScanLog by_number = ScanLog::open(dir.path());
  EXPECT_EQ(by_number.entries()[2].camera_to_world.translation.x(), 10.0);
  EXPECT_EQ(by_number.entries()[1].camera_to_world.translation.x(), 2.0);

  // Any other count matches no frame list.
  for (int n : {2, 4, 11}) {
    write_file(dir.file("pose.txt"), pose_lines(n));
    try {
      ScanLog::open(dir.path());
      FAIL() << n << " poses accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), dir.file("pose.txt"));
      EXPECT_NE(e.message().find("holds " + std::to_string(n) +
                                 " poses, but depth/ holds 3 frames "
                                 "numbered 1 to 10: the pose list matches no "
                                 "frame list"),
                std::string::npos)
          << e.message();
    }
  }

  // Two files for one number.
  write_file(dir.file("pose.txt"), pose_lines(3));
  write_depth_png(dir.file("depth/1.png"), plane_image());
  try {
    ScanLog::open(dir.path());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("has the same frame number as"),
              std::string::npos)
        << e.message();
  }
}

TEST(ScanLog, SimpleLayoutFloatTiffFramesByTimestamp) {
  TempDir dir;
  mkdir(dir.file("depth").c_str(), 0755);
  const char* stamps[3] = {"1305031102.275", "1305031102.175304",
                           "1305031103.0"};
  for (const char* t : stamps)
    write_depth_image(dir.file(std::string("depth/") + t + ".tiff"),
                      plane_metres());
  write_file(dir.file("pose.txt"), pose_lines(3));
  // A depth scale that would be wrong for raw values: metres ignore it.
  CameraIntrinsics cam = small_camera();
  cam.depth_scale = 1000.0;
  ScanLogOptions o;
  o.intrinsics = cam;
  const ScanLog log = ScanLog::open(dir.path(), o);
  ASSERT_EQ(log.entries().size(), 3u);
  EXPECT_DOUBLE_EQ(log.entries()[0].time, 1305031102.175304);
  EXPECT_DOUBLE_EQ(log.entries()[1].time, 1305031102.275);
  EXPECT_EQ(log.entries()[2].time, 1305031103.0);
  // Line k for the k-th frame in time order.
  EXPECT_EQ(log.entries()[0].camera_to_world.translation.x(), 1.0);
  EXPECT_EQ(log.entries()[0].file, dir.file("depth/1305031102.175304.tiff"));
  const auto points = log.load_points(0);
  ASSERT_EQ(points.size(), 16u * 12u - 2u);  // NaN and too close dropped
  for (const auto& p : points) EXPECT_FLOAT_EQ(p.z(), 2.0f);
  EXPECT_FLOAT_EQ(points[0].x(), -1.6f);

  // Timestamps are not frame numbers: only one pose per frame matches.
  write_file(dir.file("pose.txt"), pose_lines(4));
  try {
    ScanLog::open(dir.path(), o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("holds 4 poses, but depth/ holds 3 frames: "
                               "the pose list matches no frame list"),
              std::string::npos)
        << e.message();
  }
}

TEST(ScanLog, StampedFilesWithGroundtruth) {
  // depth/<timestamp>.png and groundtruth.txt, no depth.txt.
  TempDir dir;
  mkdir(dir.file("depth").c_str(), 0755);
  for (const char* t : {"10.000", "10.250", "10.500"})
    write_depth_png(dir.file(std::string("depth/") + t + ".png"),
                    plane_image());
  write_file(dir.file("groundtruth.txt"),
             "10.005 1 2 3 0 0 0 1\n10.260 4 5 6 0 0 1 0\n10.600 7 7 7 0 0 0 "
             "1\n");
  write_intrinsics(dir.file("intrinsics.json"), small_camera());
  const ScanLog log = ScanLog::open(dir.path());
  EXPECT_EQ(log.layout(), ScanLayout::kStampedFiles);
  const auto& e = log.entries();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].time, 10.0);
  ASSERT_TRUE(e[0].has_pose);
  EXPECT_EQ(e[0].camera_to_world.translation, Eigen::Vector3d(1, 2, 3));
  ASSERT_TRUE(e[1].has_pose);
  EXPECT_EQ(e[1].camera_to_world.translation, Eigen::Vector3d(4, 5, 6));
  EXPECT_FALSE(e[2].has_pose);  // 0.1 s away
  EXPECT_NE(e[2].skip_reason.find("within 0.02 s"), std::string::npos);
}

TEST(ScanLog, EmptyDepthFolders) {
  TempDir dir;
  mkdir(dir.file("depth").c_str(), 0755);
  write_file(dir.file("depth/frame_a.png"), "x");  // not a number: ignored
  write_file(dir.file("pose.txt"), pose_lines(1));
  ScanLogOptions o;
  o.intrinsics = small_camera();
  try {
    ScanLog::open(dir.path(), o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), dir.file("depth"));
    EXPECT_NE(e.message().find("holds no depth frame named <number>.png"),
              std::string::npos)
        << e.message();
  }
  std::remove(dir.file("pose.txt").c_str());
  write_file(dir.file("groundtruth.txt"), "1.0 0 0 0 0 0 0 1\n");
  try {
    ScanLog::open(dir.path(), o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("holds no depth frame named <timestamp>"),
              std::string::npos)
        << e.message();
  }
}

}  // namespace
}  // namespace ts
