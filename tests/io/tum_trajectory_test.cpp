// TUM trajectories: round trip, comments and the error paths.

#include "io/tum_trajectory.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/error.h"
#include "core/parse.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::TempDir;

std::vector<StampedPose> sample_poses() {
  std::vector<StampedPose> poses;
  for (int k = 0; k < 20; ++k) {
    StampedPose p;
    // Realistic TUM timestamps (1.3e9 s) with sub-microsecond parts.
    p.time = 1305031102.175304 + 0.0333333333 * k;
    p.pose.translation =
        Eigen::Vector3d(1.2345678901 * k, -0.987654321 + k, std::sin(k) * 3.0);
    p.pose.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(
        0.3 * k - 2.0, Eigen::Vector3d(1.0, 2.0 * k, -3.0).normalized()));
    poses.push_back(p);
  }
  return poses;
}

void expect_same(const std::vector<StampedPose>& a,
                 const std::vector<StampedPose>& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a[k].time, b[k].time, tol) << k;
    EXPECT_NEAR((a[k].pose.translation - b[k].pose.translation).norm(), 0.0,
                tol)
        << k;
    // q and -q are the same rotation; the writer keeps the sign.
    EXPECT_NEAR((a[k].pose.rotation.coeffs() - b[k].pose.rotation.coeffs())
                    .cwiseAbs()
                    .maxCoeff(),
                0.0, tol)
        << k;
  }
}

TEST(TumTrajectory, RoundTripWithin1e9AndEightColumns) {
  const std::vector<StampedPose> poses = sample_poses();
  std::stringstream s;
  write_tum(s, poses, {"provenance: test 1.0 a=1", "second\nline"});
  const std::string text = s.str();
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "# provenance: test 1.0 a=1");
  std::getline(lines, line);
  EXPECT_EQ(line, "# second line");  // newlines folded: one comment line
  int rows = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(split_whitespace(line).size(), 8u) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 20);
  std::istringstream in(text);
  expect_same(poses, read_tum(in, "mem"), 1e-9);
}

TEST(TumTrajectory, ReadsCommentsBlankLinesTabsAndCrlf) {
  std::istringstream in(
      "# timestamp tx ty tz qx qy qz qw\r\n"
      "\r\n"
      "1.5\t1 2 3   0 0 0 2\r\n"  // non-unit quaternion: normalised
      "   # indented comment\n"
      "2.5 -1 -2 -3 0 0 1 0\n");
  const auto poses = read_tum(in, "mem");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_DOUBLE_EQ(poses[0].time, 1.5);
  EXPECT_EQ(poses[0].pose.translation, Eigen::Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(poses[0].pose.rotation.w(), 1.0);
  EXPECT_DOUBLE_EQ(poses[1].pose.rotation.z(), 1.0);
  // Rotation by 180 degrees about z.
  EXPECT_NEAR((poses[1].pose.rotation * Eigen::Vector3d::UnitX() +
               Eigen::Vector3d::UnitX())
                  .norm(),
              0.0, 1e-12);
}

void expect_error(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  try {
    read_tum(in, "traj.txt");
    FAIL() << "no error for: " << text;
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "traj.txt");
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.message();
  }
}

TEST(TumTrajectory, ErrorsNameTheLine) {
  const std::string good = "# c\n1 0 0 0 0 0 0 1\n";
  expect_error(good + "2 0 0 0 0 0 1\n", "line 3: expected 8 columns");
  expect_error(good + "2 0 0 0 0 0 1\n", "got 7");
  expect_error(good + "\n2 0 0 0 0 0 0 1 9\n", "line 4: expected 8 columns");
  expect_error(good + "2 0 0 x 0 0 0 1\n", "line 3 tz");
  expect_error(good + "2 0 0 0 nan 0 0 1\n", "line 3 qx");
  expect_error(good + "2 0 0 0 0 0 0 0\n", "line 3: the quaternion");
}

TEST(TumTrajectory, PathOverloads) {
  TempDir dir;
  const std::vector<StampedPose> poses = sample_poses();
  write_tum(dir.file("t.tum"), poses);
  expect_same(poses, read_tum(dir.file("t.tum")), 1e-9);
  EXPECT_EQ(testing::list_dir(dir.path()), std::vector<std::string>{"t.tum"});
  try {
    read_tum(dir.file("missing.tum"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), dir.file("missing.tum"));
    EXPECT_NE(e.message().find("cannot open"), std::string::npos);
  }
  EXPECT_THROW(write_tum(dir.file("no/such/folder.tum"), poses), Error);
}

TEST(TumTrajectory, PoseFromValues) {
  const Pose3D p =
      pose_from_tum_values({1, 2, 3, 0, 0, 0.5, 0.5}, "src", "what");
  EXPECT_EQ(p.translation, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(p.rotation.norm(), 1.0, 1e-15);
  EXPECT_NEAR(p.rotation.z(), std::sqrt(0.5), 1e-15);
  EXPECT_THROW(pose_from_tum_values({0, 0, 0, 0, 0, 0, 0}, "src", "what"),
               Error);
}

}  // namespace
}  // namespace ts
