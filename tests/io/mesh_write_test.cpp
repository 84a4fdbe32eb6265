// Our OBJ and PLY writers: exact text of a known mesh, floats written in
// their shortest exact form (bit-exact round trip), the binary PLY layout
// parsed back by hand, atomic files by extension, and invalid meshes
// refused without leaving a file.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "core/error.h"
#include "io/mesh.h"
#include "support/test_support.h"

namespace ts {
namespace {

TriangleMesh two_triangles() {
  TriangleMesh m;
  m.vertices = {{0.f, 0.f, 0.f},
                {2.43f, 0.f, 0.f},
                {2.43f, -1.5f, 0.1f},
                {0.f, -1.5f, 1e-5f}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TEST(MeshWrite, ObjTextIsExact) {
  std::ostringstream out;
  write_obj(out, two_triangles(), "scene-gen 0.1.0 seed=1\nsecond line");
  EXPECT_EQ(out.str(),
            "# scene-gen 0.1.0 seed=1\n"
            "# second line\n"
            "# vertices 4 triangles 2\n"
            "v 0 0 0\n"
            "v 2.43 0 0\n"
            "v 2.43 -1.5 0.1\n"
            "v 0 -1.5 1e-05\n"
            "f 1 2 3\n"
            "f 1 3 4\n");
}

TEST(MeshWrite, ObjFloatsRoundTripBitExactly) {
  TriangleMesh m;
  std::uint32_t state = 12345;
  for (int k = 0; k < 3000; ++k) {
    Eigen::Vector3f v;
    for (int c = 0; c < 3; ++c) {
      state = state * 1664525u + 1013904223u;
      float f;
      std::uint32_t bits =
          (state & 0x807fffffu) | (((state >> 23) % 40 + 107) << 23);
      std::memcpy(&f, &bits, 4);
      v[c] = f;
    }
    m.vertices.push_back(v);
  }
  m.triangles = {{0, 1, 2}};
  std::ostringstream out;
  write_obj(out, m);
  std::istringstream in(out.str());
  std::string line;
  std::size_t k = 0;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) != 0) continue;
    std::istringstream l(line.substr(2));
    std::string x, y, z;
    l >> x >> y >> z;
    ASSERT_LT(k, m.vertices.size());
    EXPECT_EQ(std::strtof(x.c_str(), nullptr), m.vertices[k].x()) << line;
    EXPECT_EQ(std::strtof(y.c_str(), nullptr), m.vertices[k].y()) << line;
    EXPECT_EQ(std::strtof(z.c_str(), nullptr), m.vertices[k].z()) << line;
    ++k;
  }
  EXPECT_EQ(k, m.vertices.size());
}

TEST(MeshWrite, PlyIsBinaryLittleEndianWithNormals) {
  std::ostringstream out;
  write_mesh_ply(out, two_triangles(), "made by a test");
  const std::string s = out.str();
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment made by a test\n"
      "element vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nproperty float nx\nproperty float ny\n"
      "property float nz\nelement face 2\n"
      "property list uchar int vertex_indices\nend_header\n";
  ASSERT_EQ(s.substr(0, header.size()), header);
  // A vertex is 6 floats (24 bytes), a face 1 + 3 * 4 bytes.
  ASSERT_EQ(s.size(), header.size() + 4 * 24 + 2 * 13);
  const auto le32 = [&](std::size_t at) {
    const auto* b = reinterpret_cast<const unsigned char*>(s.data() + at);
    return static_cast<std::uint32_t>(b[0]) | (b[1] << 8) | (b[2] << 16) |
           (static_cast<std::uint32_t>(b[3]) << 24);
  };
  const auto float_at = [&](std::size_t at) {
    const std::uint32_t bits = le32(at);
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  };
  const TriangleMesh m = two_triangles();
  const std::vector<Eigen::Vector3f> normals = vertex_normals(m);
  ASSERT_EQ(normals.size(), 4u);
  for (int v = 0; v < 4; ++v) {
    Eigen::Vector3f n;
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(float_at(header.size() + 24 * v + 4 * c), m.vertices[v][c]);
      n[c] = float_at(header.size() + 24 * v + 12 + 4 * c);
      EXPECT_EQ(n[c], normals[v][c]);
    }
    EXPECT_NEAR(n.norm(), 1.0f, 1e-6f);
    // Both triangles wind clockwise seen from +z: the normals point down.
    EXPECT_LT(n.z(), -0.99f);
  }
  const std::size_t faces = header.size() + 4 * 24;
  for (int t = 0; t < 2; ++t) {
    EXPECT_EQ(s[faces + 13 * t], 3);
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(le32(faces + 13 * t + 1 + 4 * c),
                static_cast<std::uint32_t>(m.triangles[t][c]));
  }
}

TEST(MeshWrite, VertexNormalsAreAreaWeightedAndUnit) {
  TriangleMesh m;
  // Vertex 0 is shared by a triangle in the xy plane (cross product
  // (0, 0, 4), area 2) and one in the xz plane (cross product (0, 1, 0),
  // area 0.5): the sum (0, 1, 4) normalised.
  m.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 1}, {1, 0, 0},
                // a zero-area triangle (three collinear points), and an
                // unused vertex: both get +z
                {5, 5, 5}, {6, 6, 6}, {7, 7, 7}, {9, 9, 9}};
  m.triangles = {{0, 1, 2}, {0, 3, 4}, {5, 6, 7}};
  const std::vector<Eigen::Vector3f> n = vertex_normals(m);
  ASSERT_EQ(n.size(), m.vertices.size());
  const float s17 = std::sqrt(17.0f);
  EXPECT_NEAR(n[0].x(), 0.0f, 1e-7f);
  EXPECT_NEAR(n[0].y(), 1.0f / s17, 1e-6f);
  EXPECT_NEAR(n[0].z(), 4.0f / s17, 1e-6f);
  EXPECT_EQ(n[1], Eigen::Vector3f(0, 0, 1));  // only the xy triangle
  EXPECT_EQ(n[3], Eigen::Vector3f(0, 1, 0));  // only the xz triangle
  for (int k : {5, 6, 7, 8}) EXPECT_EQ(n[k], Eigen::Vector3f::UnitZ()) << k;
  // Reversing the winding flips every non-degenerate normal.
  for (Eigen::Vector3i& t : m.triangles) std::swap(t[1], t[2]);
  const std::vector<Eigen::Vector3f> r = vertex_normals(m);
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(r[k].isApprox(-n[k], 1e-6f)) << k;
}

TEST(MeshWrite, WriteMeshByExtensionAtomically) {
  testing::TempDir dir;
  write_mesh(dir.file("a.obj"), two_triangles(), "c");
  write_mesh(dir.file("a.ply"), two_triangles(), "c");
  std::ostringstream obj, ply;
  write_obj(obj, two_triangles(), "c");
  write_mesh_ply(ply, two_triangles(), "c");
  EXPECT_EQ(testing::read_file(dir.file("a.obj")), obj.str());
  EXPECT_EQ(testing::read_file(dir.file("a.ply")), ply.str());
  EXPECT_THROW(write_mesh(dir.file("a.stl"), two_triangles()), Error);
  TriangleMesh bad = two_triangles();
  bad.triangles.push_back({0, 1, 4});
  try {
    write_mesh(dir.file("bad.obj"), bad);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), dir.file("bad.obj"));
    EXPECT_NE(std::string(e.what()).find("names vertex 4 of 4"),
              std::string::npos);
  }
  bad = two_triangles();
  bad.vertices[1].x() = std::nanf("");
  EXPECT_THROW(write_mesh(dir.file("bad.ply"), bad), Error);
  EXPECT_EQ(testing::list_dir(dir.path()),
            (std::vector<std::string>{"a.obj", "a.ply"}));
}

}  // namespace
}  // namespace ts
