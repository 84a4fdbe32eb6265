// The TUM RGB-D writer: what it writes is what ScanLog reads (frames,
// timestamps, poses, depths, intrinsics), the folder appears only on commit,
// and existing folders are refused or replaced by the rules of the header.

#include "io/scan_log_write.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "core/error.h"
#include "io/depth_image.h"
#include "io/scan_log.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::list_dir;
using testing::TempDir;

CameraIntrinsics camera() {
  CameraIntrinsics c;
  c.width = 8;
  c.height = 6;
  c.fx = c.fy = 10.0;
  c.cx = 3.5;
  c.cy = 2.5;
  c.min_range = 0.5;
  c.max_range = 4.0;
  return c;
}

// Frame k: every pixel (k + 1) m, pixel 0 invalid.
DepthImage image(int k) {
  DepthImage d;
  d.width = 8;
  d.height = 6;
  d.raw.assign(48, static_cast<std::uint16_t>(5000 * (k + 1)));
  d.raw[0] = 0;
  return d;
}

Pose3D pose(int k) {
  Pose3D p;
  p.translation = Eigen::Vector3d(0.5 * k, -1.0, 1.25);
  p.rotation = Eigen::Quaterniond(
      Eigen::AngleAxisd(0.3 * k, Eigen::Vector3d(0.2, 0.1, 1).normalized()));
  return p;
}

const double kTimes[] = {1305031102.175304, 1305031102.211214,
                         1305031102.243211};

void write_three(const std::string& folder, bool replace = false) {
  TumRgbdWriter w(folder, camera(), replace, {"provenance: test"});
  for (int k = 0; k < 3; ++k) w.add(kTimes[k], pose(k), image(k));
  EXPECT_EQ(w.frames(), 3u);
  w.commit();
}

TEST(TumRgbdWriter, ScanLogReadsWhatItWrites) {
  TempDir dir;
  const std::string out = dir.file("scans");
  write_three(out);
  EXPECT_EQ(list_dir(out),
            (std::vector<std::string>{"depth", "depth.txt", "groundtruth.txt",
                                      "intrinsics.json"}));
  EXPECT_EQ(list_dir(out + "/depth"),
            (std::vector<std::string>{"1305031102.175304.png",
                                      "1305031102.211214.png",
                                      "1305031102.243211.png"}));
  EXPECT_EQ(list_dir(dir.path()), std::vector<std::string>{"scans"});
  const ScanLog log = ScanLog::open(out);
  EXPECT_EQ(log.layout(), ScanLayout::kTumRgbd);
  EXPECT_EQ(log.intrinsics().fx, 10.0);
  EXPECT_EQ(log.intrinsics().max_range, 4.0);
  ASSERT_EQ(log.entries().size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const ScanEntry& e = log.entries()[k];
    EXPECT_NEAR(e.time, kTimes[k], 1e-6);
    ASSERT_TRUE(e.has_pose) << e.skip_reason;
    EXPECT_LT((e.camera_to_world.translation - pose(k).translation).norm(),
              1e-8);
    EXPECT_LT(e.camera_to_world.rotation.angularDistance(pose(k).rotation),
              1e-8);
    EXPECT_EQ(read_depth_png(e.file).raw, image(k).raw);
    // 47 valid pixels at (k + 1) m.
    const auto points = log.load_points(k);
    ASSERT_EQ(points.size(), 47u);
    EXPECT_FLOAT_EQ(points[0].z(), k + 1.0f);
  }
  const std::string index = testing::read_file(out + "/depth.txt");
  EXPECT_NE(index.find("# provenance: test\n"), std::string::npos);
  EXPECT_NE(index.find("1305031102.211214 depth/1305031102.211214.png\n"),
            std::string::npos);
  EXPECT_EQ(tum_timestamp(1.5), "1.500000");
}

TEST(TumRgbdWriter, NothingAppearsWithoutCommit) {
  TempDir dir;
  {
    TumRgbdWriter w(dir.file("scans"), camera(), false);
    w.add(1.0, pose(0), image(0));
    // The frames go into a hidden temporary folder beside the output.
    const auto names = list_dir(dir.path());
    ASSERT_EQ(names.size(), 1u);
    EXPECT_EQ(names[0].rfind(".scans.tmp.", 0), 0u) << names[0];
  }
  EXPECT_TRUE(list_dir(dir.path()).empty());
}

TEST(TumRgbdWriter, ExistingFolders) {
  TempDir dir;
  const std::string out = dir.file("scans");
  // An empty folder is filled.
  mkdir(out.c_str(), 0755);
  write_three(out);
  EXPECT_EQ(ScanLog::open(out).entries().size(), 3u);
  // A non-empty one is refused, even before the first frame.
  EXPECT_THROW(TumRgbdWriter(out, camera(), false), Error);
  // With replace, a previous scan folder is replaced as a whole.
  {
    TumRgbdWriter w(out, camera(), true);
    w.add(7.0, pose(1), image(1));
    w.commit();
  }
  ASSERT_EQ(ScanLog::open(out).entries().size(), 1u);
  EXPECT_EQ(list_dir(dir.path()), std::vector<std::string>{"scans"});
  // A non-empty folder that is not a scan folder is never replaced.
  const std::string other = dir.file("other");
  mkdir(other.c_str(), 0755);
  testing::write_file(other + "/notes.txt", "keep me");
  try {
    TumRgbdWriter w(other, camera(), true);
    FAIL() << "would replace a folder that is not a scan folder";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), other);
  }
  EXPECT_EQ(testing::read_file(other + "/notes.txt"), "keep me");
  // A file, or a missing parent.
  testing::write_file(dir.file("file"), "x");
  EXPECT_THROW(TumRgbdWriter(dir.file("file"), camera(), true), Error);
  EXPECT_THROW(TumRgbdWriter(dir.file("no/scans"), camera(), false), Error);
}

TEST(TumRgbdWriter, BadFrames) {
  TempDir dir;
  TumRgbdWriter w(dir.file("scans"), camera(), false);
  w.add(1.0, pose(0), image(0));
  EXPECT_THROW(w.add(1.0, pose(1), image(1)), Error);  // same time
  EXPECT_THROW(w.add(0.5, pose(1), image(1)), Error);  // earlier
  DepthImage small = image(1);
  small.width = 4;
  small.raw.resize(24);
  EXPECT_THROW(w.add(2.0, pose(1), small), Error);
  w.add(2.0, pose(1), image(1));
  w.commit();
  EXPECT_EQ(ScanLog::open(dir.file("scans")).entries().size(), 2u);
}

}  // namespace
}  // namespace ts
