// Reading meshes through assimp: OBJ (quads and polygons triangulated), PLY
// (our own reader),
// a COLLADA scene whose node transforms must be applied, the stream
// overload, round trips through our OBJ and PLY writers, and the errors
// (missing file, folder, empty file, no triangles, garbage).

#include "io/mesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::TempDir;
using testing::write_file;

// A unit square as one quad, a triangle beside it and a regular pentagon
// above it: 2 + 1 + 3 triangles.
const char kObj[] =
    "# test\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "v 2 0 0\nv 3 0 0\nv 2 1 0\n"
    "v 0 0 2\nv 1 0 2\nv 1.309 0.951 2\nv 0.5 1.539 2\nv -0.309 0.951 2\n"
    "f 1 2 3 4\n"
    "f 5 6 7\n"
    "f 8 9 10 11 12\n";

// Sum of the triangle areas (independent of how polygons are split).
double area(const TriangleMesh& m) {
  double a = 0.0;
  for (const Eigen::Vector3i& t : m.triangles) {
    const Eigen::Vector3f e1 = m.vertices[t[1]] - m.vertices[t[0]];
    const Eigen::Vector3f e2 = m.vertices[t[2]] - m.vertices[t[0]];
    a += 0.5 * e1.cross(e2).norm();
  }
  return a;
}

void expect_valid_indices(const TriangleMesh& m) {
  for (const Eigen::Vector3i& t : m.triangles) {
    EXPECT_GE(t.minCoeff(), 0);
    EXPECT_LT(t.maxCoeff(), static_cast<int>(m.vertices.size()));
  }
}

TEST(ReadMesh, ObjQuadsAndPolygonsAreTriangulated) {
  TempDir dir;
  write_file(dir.file("m.obj"), kObj);
  const TriangleMesh m = read_mesh(dir.file("m.obj"));
  EXPECT_EQ(m.triangle_count(), 6u);
  EXPECT_EQ(m.vertices.size(), 12u);  // shared corners merged
  expect_valid_indices(m);
  // 1 (square) + 0.5 (triangle) + pentagon of side 1 (1.720477).
  EXPECT_NEAR(area(m), 1.0 + 0.5 + 1.720477, 2e-3);
  // The coordinates are read as stored (no axis conversion).
  float max_z = 0;
  for (const Eigen::Vector3f& v : m.vertices) max_z = std::max(max_z, v.z());
  EXPECT_EQ(max_z, 2.0f);

  // The same from a stream with a format hint.
  std::istringstream in(kObj);
  const TriangleMesh s = read_mesh(in, "obj", "memory");
  EXPECT_EQ(s.triangle_count(), 6u);
  EXPECT_NEAR(area(s), area(m), 1e-6);
}

// PLY is read by our own parser (io/ply_mesh.h). A binary PLY whose data
// starts with a whitespace byte (here the first x, a float whose lowest
// byte is 0x0a, then 0x20, 0x09, 0x0d) reads back exactly; assimp 5.2
// skipped that byte and refused the file (explore's TSDF meshes hit it).
TEST(ReadMesh, BinaryPlyStartingWithAWhitespaceByte) {
  for (const std::uint32_t bits :
       {0x3f80000au, 0x3f800020u, 0x3f800009u, 0x3f80000du}) {
    float x;
    std::memcpy(&x, &bits, 4);
    TriangleMesh m;
    m.vertices = {{x, 0.25f, 0.5f}, {2.0f, 0.0f, 0.0f}, {2.0f, 3.0f, 0.0f},
                  {0.0f, 3.0f, 1.0f}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    TempDir dir;
    write_mesh(dir.file("w.ply"), m);
    const TriangleMesh r = read_mesh(dir.file("w.ply"));
    ASSERT_EQ(r.vertices.size(), 4u) << bits;
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_EQ(r.vertices[k], m.vertices[k]) << bits << " vertex " << k;
    ASSERT_EQ(r.triangles.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k)
      EXPECT_EQ(r.triangles[k], m.triangles[k]) << bits;
  }
}

// Polygons become fans (0, k, k + 1) with their winding; faces of one or
// two corners are skipped; double coordinates and extra properties and
// elements are read past; identical vertices stay apart.
TEST(ReadMesh, PlyPolygonsFansAndExtras) {
  std::istringstream in(
      "ply\nformat ascii 1.0\ncomment c\nelement vertex 6\n"
      "property double x\nproperty float y\nproperty uchar red\n"
      "property float z\nelement face 4\n"
      "property list uchar int vertex_indices\nproperty float q\n"
      "element edge 1\nproperty int a\nproperty int b\nend_header\n"
      "0 0 7 0\n1 0 7 0\n1 1 7 0\n0 1 7 0\n0.5 1.5 7 0\n0 0 7 0\n"
      "5 0 1 2 4 3 0.5\n2 0 1 0.5\n1 5 0.5\n3 1 2 5 0.5\n0 1\n");
  const TriangleMesh m = read_mesh(in, "ply", "memory");
  ASSERT_EQ(m.vertices.size(), 6u);
  EXPECT_EQ(m.vertices[4], Eigen::Vector3f(0.5f, 1.5f, 0.0f));
  EXPECT_EQ(m.vertices[5], m.vertices[0]);
  ASSERT_EQ(m.triangles.size(), 4u);
  EXPECT_EQ(m.triangles[0], Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(m.triangles[1], Eigen::Vector3i(0, 2, 4));
  EXPECT_EQ(m.triangles[2], Eigen::Vector3i(0, 4, 3));
  EXPECT_EQ(m.triangles[3], Eigen::Vector3i(1, 2, 5));
  // Points and lines only: no triangles, an error naming the source.
  std::istringstream lines(
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n2 0 1\n");
  try {
    read_mesh(lines, "ply", "memory");
    ADD_FAILURE() << "a mesh of lines was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "memory");
    EXPECT_NE(std::string(e.what()).find("no triangles"), std::string::npos);
  }
}

TEST(ReadMesh, AsciiPly) {
  TempDir dir;
  write_file(dir.file("m.ply"),
             "ply\nformat ascii 1.0\nelement vertex 4\n"
             "property float x\nproperty float y\nproperty float z\n"
             "element face 2\nproperty list uchar int vertex_indices\n"
             "end_header\n"
             "0 0 0\n2 0 0\n2 3 0\n0 3 1\n"
             "3 0 1 2\n3 0 2 3\n");
  const TriangleMesh m = read_mesh(dir.file("m.ply"));
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.vertices.size(), 4u);
  expect_valid_indices(m);
  // 3 + 0.5 * |(2,3,0) x (0,3,1)| = 3 + 0.5 * sqrt(9 + 4 + 36).
  EXPECT_NEAR(area(m), 3.0 + 0.5 * std::sqrt(49.0), 1e-5);
}

// One triangle instanced by two nodes: one translated by (10, 0, 0), one
// rotated 90 degrees about z and lifted by 5. The file says Z_UP, which must
// not rotate anything (coordinates are read as stored).
const char kCollada[] = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri"><mesh>
      <source id="tri-pos">
        <float_array id="tri-pos-array" count="9">0 0 0 1 0 0 0 2 0</float_array>
        <technique_common><accessor source="#tri-pos-array" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="a"><matrix>1 0 0 10 0 1 0 0 0 0 1 0 0 0 0 1</matrix>
        <instance_geometry url="#tri"/></node>
      <node id="b"><matrix>0 -1 0 0 1 0 0 0 0 0 1 5 0 0 0 1</matrix>
        <instance_geometry url="#tri"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";

TEST(ReadMesh, NodeTransformsAreApplied) {
  TempDir dir;
  write_file(dir.file("m.dae"), kCollada);
  const TriangleMesh m = read_mesh(dir.file("m.dae"));
  ASSERT_EQ(m.triangle_count(), 2u);
  expect_valid_indices(m);
  // Collect the transformed corners of both instances (order of the nodes
  // and of the corners is assimp's; compare as sets).
  std::vector<std::array<float, 3>> corners;
  for (const Eigen::Vector3i& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& v = m.vertices[t[k]];
      corners.push_back({std::round(v.x() * 1e4f) / 1e4f,
                         std::round(v.y() * 1e4f) / 1e4f,
                         std::round(v.z() * 1e4f) / 1e4f});
    }
  std::sort(corners.begin(), corners.end());
  std::vector<std::array<float, 3>> expected = {
      {10, 0, 0}, {11, 0, 0}, {10, 2, 0},   // translated
      {0, 0, 5},  {0, 1, 5},  {-2, 0, 5}};  // rotated: (x, y) -> (-y, x)
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(corners, expected);
}

// The triangles as corner coordinates, each rotated to start at its
// smallest corner (keeping the winding), sorted: equal for meshes with the
// same triangles whatever the vertex numbering.
std::vector<std::array<float, 9>> triangle_set(const TriangleMesh& m) {
  std::vector<std::array<float, 9>> out;
  for (const Eigen::Vector3i& t : m.triangles) {
    std::array<std::array<float, 3>, 3> c;
    for (int k = 0; k < 3; ++k)
      c[k] = {m.vertices[t[k]].x(), m.vertices[t[k]].y(), m.vertices[t[k]].z()};
    const int first =
        static_cast<int>(std::min_element(c.begin(), c.end()) - c.begin());
    std::array<float, 9> row;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) row[3 * k + j] = c[(first + k) % 3][j];
    out.push_back(row);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ReadMesh, RoundTripThroughOurWriters) {
  // Coordinates that are not short decimals, a shared edge, two
  // orientations: the writers' shortest float text and binary PLY must give
  // back every triangle bit for bit, with its winding.
  TriangleMesh m;
  m.vertices = {{0.1f, 0.2f, 0.3f},
                {1.0f / 3, 2.5f, -0.7f},
                {3.14159f, -2.71828f, 1e-4f},
                {12.375f, 7.0f / 9, 2.43f},
                {-5.5f, 0.0f, 2.7f}};
  m.triangles = {{0, 1, 2}, {2, 1, 3}, {3, 4, 0}, {4, 3, 1}};
  TempDir dir;
  for (const char* name : {"m.obj", "m.ply"}) {
    write_mesh(dir.file(name), m, "round trip\nsecond line");
    const TriangleMesh r = read_mesh(dir.file(name));
    EXPECT_EQ(r.vertices.size(), 5u) << name;
    EXPECT_EQ(triangle_set(r), triangle_set(m)) << name;
  }
}

std::string error_of(const std::string& path) {
  try {
    read_mesh(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), path);
    return e.what();
  }
  ADD_FAILURE() << path << " was accepted";
  return "";
}

// The formats no structure check covers are read by assimp in a child
// process (read_isolated): the triangles come back through a pipe intact.
TEST(ReadMesh, UncheckedFormatsComeBackFromTheIsolatedReader) {
  for (const char* name : {"tetra.dae", "tetra.glb", "tetra.3ds"}) {
    // assimp's 3DS exporter and loader disagree on the sign of z (the
    // loader mirrors it), so for 3DS the corners are compared up to it.
    const bool mirrored_z = std::string(name) == "tetra.3ds";
    const TriangleMesh m =
        read_mesh(testing::data_path(std::string("meshes/") + name));
    ASSERT_EQ(m.triangle_count(), 4u) << name;
    ASSERT_EQ(m.vertices.size(), 4u) << name;
    expect_valid_indices(m);
    // The tetrahedron's corners, as exported: the origin and the three unit
    // points.
    std::vector<std::array<float, 3>> corners;
    for (const Eigen::Vector3f& v : m.vertices)
      corners.push_back(
          {std::round(v.x() * 1e4f) / 1e4f, std::round(v.y() * 1e4f) / 1e4f,
           std::round((mirrored_z ? std::abs(v.z()) : v.z()) * 1e4f) / 1e4f});
    std::sort(corners.begin(), corners.end());
    const std::vector<std::array<float, 3>> want = {
        {0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
    EXPECT_EQ(corners, want) << name;
  }
  const TriangleMesh tri = read_mesh(testing::data_path("meshes/tri.gltf"));
  ASSERT_EQ(tri.triangle_count(), 1u);
  EXPECT_FLOAT_EQ(tri.vertices[1].x() + tri.vertices[2].x(), 1.0f);
  // A reader error in the child arrives as one ts::Error naming the file.
  std::istringstream broken(
      "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": 7}");
  try {
    (void)read_mesh(broken, "gltf", "broken.gltf");
    FAIL() << "a broken glTF was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "broken.gltf");
    EXPECT_EQ(e.message().find('\n'), std::string::npos);
  }
}

TEST(ReadMesh, Errors) {
  TempDir dir;
  EXPECT_NE(error_of(dir.file("missing.obj")).find("cannot open"),
            std::string::npos);
  EXPECT_NE(error_of(dir.path()).find("folder"), std::string::npos);
  write_file(dir.file("empty.obj"), "");
  EXPECT_FALSE(error_of(dir.file("empty.obj")).empty());
  // Vertices and a polyline but no face: nothing a camera could see.
  write_file(dir.file("lines.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2 3\n");
  EXPECT_FALSE(error_of(dir.file("lines.obj")).empty());
  write_file(dir.file("points.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\n");
  EXPECT_FALSE(error_of(dir.file("points.obj")).empty());
  write_file(dir.file("garbage.ply"), "ply\nthis is not a mesh\n");
  EXPECT_FALSE(error_of(dir.file("garbage.ply")).empty());
  std::istringstream none("");
  EXPECT_THROW(read_mesh(none, "obj", "memory"), Error);
}

}  // namespace
}  // namespace ts

namespace ts {
namespace {

// The checks before assimp (fuzz findings, docs/fuzzing.md): valid OFF and
// PLY meshes pass them with their triangles, headers the data cannot back
// are refused with ts::Error.
TEST(ReadMesh, OffAndPlyChecksPassValidFilesAndRefuseLyingHeaders) {
  std::istringstream off(
      "OFF\n# a comment\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
      "3 0 1 2\n3 0 2 3\n");
  EXPECT_EQ(read_mesh(off, "off", "memory").triangle_count(), 2u);
  std::istringstream big("OFF\n1000 1 0\n0 0 0\n");
  EXPECT_THROW(read_mesh(big, "off", "memory"), Error);

  const std::string ply_head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n";
  std::istringstream ply(ply_head + "3 0 1 2\n");
  EXPECT_EQ(read_mesh(ply, "ply", "memory").triangle_count(), 1u);
  std::istringstream outside(ply_head + "3 0 1 3\n");
  EXPECT_THROW(read_mesh(outside, "ply", "memory"), Error);
  std::istringstream empty_face(ply_head + "0\n");
  EXPECT_THROW(read_mesh(empty_face, "ply", "memory"), Error);
}

}  // namespace
}  // namespace ts

namespace ts {
namespace {

TriangleMesh read_text(const std::string& text, const std::string& hint) {
  std::istringstream in(text);
  return read_mesh(in, hint, "memory");
}

void expect_refused(const std::string& text, const std::string& hint,
                    const std::string& needle) {
  try {
    read_text(text, hint);
    ADD_FAILURE() << "accepted, expected " << needle;
  } catch (const Error& e) {
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.message();
    EXPECT_EQ(e.message().find('\n'), std::string::npos) << e.message();
  }
}

// The OBJ check (io/mesh_check.h): assimp 5.2 leaks its meshes when a face
// names a vertex that does not exist (fuzz finding), so such files are
// refused before assimp reads them; valid files pass unchanged.
TEST(ReadMesh, ObjCheckPassesValidFilesAndRefusesBadIndices) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  // Every index form, relative indices, a continued line, a comment, a byte
  // order mark, CRLF line ends, a face before its vertices (assimp resolves
  // positive indices after the whole file).
  const TriangleMesh m = read_text(
      "\xEF\xBB\xBF# square\r\n" + v +
          "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
          "f 1/1/1 2/2/1 3/3/1\n# the other half\nf -4//1 -2//1 \\\n -1//1\n",
      "obj");
  EXPECT_EQ(m.triangle_count(), 2u);
  EXPECT_NEAR(area(m), 1.0, 1e-6);
  EXPECT_EQ(read_text("f 1 2 3\n" + v, "obj").triangle_count(), 1u);

  expect_refused(v + "f 1 2 5\n", "obj",
                 "line 5: vertex index 5 but the file has 4 v lines");
  expect_refused(v + "f -1 -2 -5\n", "obj",
                 "line 5: relative vertex index -5 with only 4 defined above");
  expect_refused("f -1 -2 -3\n" + v, "obj", "relative vertex index -1");
  expect_refused(v + "vt 0 0\nf 1/1 2/2 3/1\n", "obj",
                 "texture coordinate index 2 but the file has 1 vt lines");
  // Without a vt line assimp reads "1/1" as vertex/normal.
  expect_refused(v + "vn 0 0 1\nf 1/1 2/1 3/1\n", "obj",
                 "a texture coordinate index before any 'vt' line");
  expect_refused(v + "vn 0 0 1\nf 1//1 2//1 3//2\n", "obj",
                 "normal index 2 but the file has 1 vn lines");
  expect_refused(v + "vn 0 0 1\nf 1//1 2 3\n", "obj",
                 "corners of different forms ('1//1', '2')");
  expect_refused(v + "f 1 2 03\n", "obj", "'03' in corner '03' is not a");
  expect_refused(v + "f 1 2 +3\n", "obj", "'+3' in corner '+3' is not a");
  expect_refused(v + "f 1 2 3/\n", "obj", "ends in a '/'");
  expect_refused(v + "f 1 2 3 4/1/1/1\n", "obj", "more than three indices");
  expect_refused(v + "l 1\n", "obj", "a line element with one corner");
  // Vertex lines assimp would skip or misread (so count other vertices).
  expect_refused("v 0 0\n" + v + "f 1 2 3\n", "obj",
                 "line 1: a 'v' line with 2 values");
  expect_refused("v .5 0 0\n" + v, "obj", "'.5' in a 'v' line is not a number");
  expect_refused("v 0 0 0#1\n" + v, "obj", "'0#1' in a 'v' line");
  expect_refused("v 0 0 0 0\n" + v, "obj", "w = 0");
  expect_refused(v + "vt 0\n", "obj", "a 'vt' line with 1 values");
  expect_refused("cstype bspline\n" + v, "obj", "cstype");

  // A file on disk: by its extension, and by its content for an extension
  // no assimp loader claims.
  TempDir dir;
  for (const char* name : {"bad.obj", "bad.txt"}) {
    write_file(dir.file(name), v + "o a\nf 1 2 3\no b\nf 1 2 9\n");
    EXPECT_NE(error_of(dir.file(name)).find("vertex index 9"),
              std::string::npos)
        << name;
  }
}

// A binary STL announcing `announced` triangles and holding `triangles`
// records (normal 0 0 1, corners (0,0,0), (1,0,0), (0,1,0)).
std::string binary_stl(std::uint32_t announced, int triangles) {
  std::string s(80, ' ');
  s.append(reinterpret_cast<const char*>(&announced), 4);
  for (int t = 0; t < triangles; ++t) {
    const float f[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
    s.append(reinterpret_cast<const char*>(f), sizeof f);
    s.append(2, '\0');
  }
  return s;
}

TEST(ReadMesh, StlCheckPassesValidFilesAndRefusesWrongSizes) {
  const std::string one = binary_stl(1, 1);
  ASSERT_EQ(one.size(), 134u);
  const TriangleMesh m = read_text(one, "stl");
  EXPECT_EQ(m.triangle_count(), 1u);
  EXPECT_NEAR(area(m), 0.5, 1e-6);
  EXPECT_EQ(read_text("solid t\n facet normal 0 0 1\n  outer loop\n"
                      "   vertex 0 0 0\n   vertex 2 0 0\n   vertex 0 1 0\n"
                      "  endloop\n endfacet\nendsolid t\n",
                      "stl")
                .triangle_count(),
            1u);
  expect_refused(one.substr(0, 133), "stl",
                 "a binary STL of 1 triangles is 134 bytes, this one 133");
  expect_refused(binary_stl(3, 2), "stl", "of 3 triangles is 234 bytes");
  // 84 + 50 n is 88 modulo 2^32: a 32-bit size test takes this 88-byte
  // file for 85899346 triangles.
  std::string wrapped = binary_stl(85899346u, 0) + "abcd";
  expect_refused(wrapped, "stl",
                 "binary STL of 85899346 triangles needs 4294967384 bytes, "
                 "the file has 88");
  expect_refused("not a mesh at all", "stl", "too short for a binary STL");
}

}  // namespace
}  // namespace ts

namespace ts {
namespace {

// ASCII STL: the grammar assimp needs to read a solid without throwing
// half-way (it leaks its mesh then: a fuzz finding).
TEST(ReadMesh, AsciiStlCheckRefusesFacetsAssimpWouldStopIn) {
  const std::string facet =
      "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n"
      "  vertex 0 1 0\n endloop\nendfacet\n";
  // Two solids, CRLF line ends.
  const std::string two =
      "solid a\r\n" + facet + "endsolid a\r\nsolid b\n" + facet + "endsolid\n";
  EXPECT_EQ(read_text(two, "stl").triangle_count(), 2u);
  std::string vert = "solid t\n" + facet + "endsolid t\n";
  vert.replace(vert.find("vertex 1"), 6, "vert^x");
  expect_refused(vert, "stl", "line 5: expected 'vertex' (corner 2 of 3)");
  std::string no_normal = "solid t\n" + facet + "endsolid t\n";
  no_normal.replace(no_normal.find("normal 0 0 1"), 12, "0 0 1");
  expect_refused(no_normal, "stl", "expected 'facet normal' or 'endsolid'");
  std::string bad_number = "solid t\n" + facet + "endsolid t\n";
  bad_number.replace(bad_number.find("vertex 0 1 0"), 12, "vertex 0 1,5 0");
  expect_refused(bad_number, "stl", "'1,5' is not a number");
  expect_refused("solid t\n" + facet, "stl", "truncated ASCII STL");
  expect_refused("solid t\nendsolid t\n", "stl", "a solid without facets");
  expect_refused("\xEF\xBB\xBFsolid t\n" + facet + "endsolid t\n", "stl",
                 "byte order mark");
}

}  // namespace
}  // namespace ts
