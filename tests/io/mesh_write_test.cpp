// Our OBJ and PLY writers: exact text of a known mesh, floats written in
// their shortest exact form (bit-exact round trip), the binary PLY layout
// parsed back by hand, atomic files by extension, and invalid meshes
// refused without leaving a file.

#include <gtest/gtest.h>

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

TEST(MeshWrite, PlyIsBinaryLittleEndian) {
  std::ostringstream out;
  write_mesh_ply(out, two_triangles(), "made by a test");
  const std::string s = out.str();
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment made by a test\n"
      "element vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\n"
      "property list uchar int vertex_indices\nend_header\n";
  ASSERT_EQ(s.substr(0, header.size()), header);
  ASSERT_EQ(s.size(), header.size() + 4 * 12 + 2 * 13);
  const auto le32 = [&](std::size_t at) {
    const auto* b = reinterpret_cast<const unsigned char*>(s.data() + at);
    return static_cast<std::uint32_t>(b[0]) | (b[1] << 8) | (b[2] << 16) |
           (static_cast<std::uint32_t>(b[3]) << 24);
  };
  const TriangleMesh m = two_triangles();
  for (int v = 0; v < 4; ++v)
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t bits = le32(header.size() + 12 * v + 4 * c);
      float f;
      std::memcpy(&f, &bits, 4);
      EXPECT_EQ(f, m.vertices[v][c]);
    }
  const std::size_t faces = header.size() + 48;
  for (int t = 0; t < 2; ++t) {
    EXPECT_EQ(s[faces + 13 * t], 3);
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(le32(faces + 13 * t + 1 + 4 * c),
                static_cast<std::uint32_t>(m.triangles[t][c]));
  }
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
