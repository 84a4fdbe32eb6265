// PCD and PLY point clouds: writer round trips, hand-written ascii and binary
// files with extra fields, and the error paths.

#include "io/point_cloud.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

PointList sample_points() {
  PointList p;
  for (int k = 0; k < 100; ++k)
    p.emplace_back(0.01f * k - 0.3f, std::sin(0.1f * k), 1e-3f * k * k);
  return p;
}

template <typename T>
void put(std::string& s, T value) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  s.append(b, sizeof(T));
}

void expect_error(PointList (*reader)(std::istream&, const std::string&),
                  const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  try {
    reader(in, "c");
    FAIL() << "no error, expected " << needle;
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "c");
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.message();
  }
}

TEST(PointCloud, BinaryWritersRoundTripExactly) {
  const PointList points = sample_points();
  std::stringstream pcd, ply;
  write_pcd(pcd, points);
  write_ply(ply, points);
  EXPECT_EQ(read_pcd(pcd, "mem"), points);
  EXPECT_EQ(read_ply(ply, "mem"), points);

  testing::TempDir dir;
  write_point_cloud(dir.file("a.pcd"), points);
  write_point_cloud(dir.file("b.PLY"), points);
  EXPECT_EQ(read_point_cloud(dir.file("a.pcd")), points);
  EXPECT_EQ(read_point_cloud(dir.file("b.PLY")), points);
  EXPECT_THROW(write_point_cloud(dir.file("c.xyz"), points), Error);
  EXPECT_THROW(read_point_cloud(dir.file("missing.pcd")), Error);
  EXPECT_THROW(read_point_cloud(dir.file("a.xyz")), Error);
}

TEST(PointCloud, EmptyCloud) {
  std::stringstream pcd, ply;
  write_pcd(pcd, {});
  write_ply(ply, {});
  EXPECT_TRUE(read_pcd(pcd, "mem").empty());
  EXPECT_TRUE(read_ply(ply, "mem").empty());
}

TEST(PointCloud, AsciiPcdWithOtherFieldsAndNan) {
  std::istringstream in(
      "# .PCD v0.7 - Point Cloud Data file format\n"
      "VERSION 0.7\n"
      "FIELDS intensity x normal y z label\n"
      "SIZE 4 8 4 4 8 1\n"
      "TYPE F F F F F U\n"
      "COUNT 1 1 3 1 1 1\n"
      "WIDTH 3\n"
      "HEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\n"
      "POINTS 3\n"
      "DATA ascii\n"
      "0.5 1.25 0 0 1 -2.5 3.75 7\n"
      "0.5 nan 0 0 1 nan nan 0\n"  // no measurement: dropped
      "9 -1e-3 1 1 1 2e2 0 255\n");
  const PointList p = read_pcd(in, "mem");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], Eigen::Vector3f(1.25f, -2.5f, 3.75f));
  EXPECT_EQ(p[1], Eigen::Vector3f(-1e-3f, 200.0f, 0.0f));
}

TEST(PointCloud, BinaryPcdWithDoublesAndPadding) {
  std::string s =
      "VERSION .7\nFIELDS x rgb y z _ \nSIZE 8 4 8 4 1\nTYPE F U F F U\n"
      "COUNT 1 1 1 1 3\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary\n";
  for (int k = 0; k < 2; ++k) {
    put<double>(s, 0.1 + k);
    put<std::uint32_t>(s, 0xffffffu);
    put<double>(s, -2.0 * k);
    put<float>(s, 3.5f);
    s.append("abc");
  }
  std::istringstream in(s);
  const PointList p = read_pcd(in, "mem");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], Eigen::Vector3f(0.1f, 0.0f, 3.5f));
  EXPECT_EQ(p[1], Eigen::Vector3f(1.1f, -2.0f, 3.5f));

  // The same file cut inside the second point.
  expect_error(read_pcd, s.substr(0, s.size() - 5),
               "truncated: the data ends inside point 1 of 2");
}

TEST(PointCloud, PcdErrors) {
  const std::string head = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n";
  expect_error(read_pcd,
               head + "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n",
               "truncated: the header announces 2 points");
  expect_error(read_pcd, head + "POINTS 1\nDATA ascii\n1 2\n",
               "expected 3 values, got 2");
  expect_error(read_pcd, head + "POINTS 1\nDATA binary_compressed\n",
               "binary_compressed");
  expect_error(read_pcd,
               "FIELDS x y\nSIZE 4 4\nTYPE F F\nPOINTS 0\nDATA ascii\n",
               "no field 'z'");
  expect_error(read_pcd,
               "FIELDS x y z\nSIZE 4 4 4\nTYPE F F I\nPOINTS 0\n"
               "DATA ascii\n",
               "field 'z' must be one float");
  expect_error(read_pcd,
               "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nPOINTS 0\n"
               "DATA ascii\n",
               "SIZE and TYPE");
  expect_error(read_pcd, head + "POINTS 1\n", "ends before its DATA line");
  expect_error(read_pcd, head + "WIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n",
               "differs from POINTS");
}

TEST(PointCloud, AsciiPlyWithOtherPropertiesAndFaces) {
  std::istringstream in(
      "ply\n"
      "format ascii 1.0\n"
      "comment made by hand\n"
      "element camera 1\n"
      "property float f\n"
      "property list uchar int ids\n"
      "element vertex 3\n"
      "property uchar red\n"
      "property double x\n"
      "property float y\n"
      "property list uchar float extra\n"
      "property float z\n"
      "element face 1\n"
      "property list uchar int vertex_indices\n"
      "end_header\n"
      "1.0 2 7 8\n"
      "255 0.5 1.5 2 9 9 2.5\n"
      "0 -1 -2 0 -3\n"
      "1 nan 2 1 7 3\n"  // dropped: not finite
      "3 0 1 2\n");
  const PointList p = read_ply(in, "mem");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], Eigen::Vector3f(0.5f, 1.5f, 2.5f));
  EXPECT_EQ(p[1], Eigen::Vector3f(-1.0f, -2.0f, -3.0f));
}

TEST(PointCloud, BinaryPlyWithDoublesListsAndLeadingElement) {
  std::string s =
      "ply\nformat binary_little_endian 1.0\n"
      "element material 2\nproperty ushort id\n"
      "element vertex 2\nproperty float64 x\nproperty int16 a\n"
      "property float32 y\nproperty list uint8 uint16 idx\n"
      "property double z\nproperty uchar alpha\n"
      "element face 0\nproperty list uchar int vertex_indices\nend_header\n";
  put<std::uint16_t>(s, 1);
  put<std::uint16_t>(s, 2);
  for (int k = 0; k < 2; ++k) {
    put<double>(s, 1.0 + k);
    put<std::int16_t>(s, -5);
    put<float>(s, 2.0f);
    put<std::uint8_t>(s, static_cast<std::uint8_t>(k + 1));  // list length
    for (int m = 0; m <= k; ++m) put<std::uint16_t>(s, 77);
    put<double>(s, -0.25 * k);
    put<std::uint8_t>(s, 200);
  }
  std::istringstream in(s);
  const PointList p = read_ply(in, "mem");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], Eigen::Vector3f(1.0f, 2.0f, 0.0f));
  EXPECT_EQ(p[1], Eigen::Vector3f(2.0f, 2.0f, -0.25f));
  expect_error(read_ply, s.substr(0, s.size() - 3),
               "truncated: the data ends inside vertex 1 of 2");
}

TEST(PointCloud, PlyErrors) {
  expect_error(read_ply, "pcd\n", "not a PLY file");
  expect_error(read_ply,
               "ply\nformat binary_big_endian 1.0\nelement vertex 0\n"
               "end_header\n",
               "binary_big_endian");
  expect_error(read_ply,
               "ply\nformat ascii 1.0\nelement face 0\nproperty list uchar "
               "int vertex_indices\nend_header\n",
               "no vertex element");
  expect_error(read_ply,
               "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
               "property float y\nend_header\n1 2\n",
               "no property 'z'");
  expect_error(read_ply,
               "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
               "property float y\nproperty int z\nend_header\n1 2 3\n",
               "'z' must be a float or double");
  expect_error(read_ply,
               "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
               "property float y\nproperty float z\nend_header\n1 2 3\n4\n",
               "truncated");
  expect_error(read_ply, "ply\nelement vertex 0\nend_header\n",
               "no format line");
  expect_error(read_ply, "ply\nformat ascii 1.0\nelement vertex 0\n",
               "ends before 'end_header'");
}

}  // namespace
}  // namespace ts
