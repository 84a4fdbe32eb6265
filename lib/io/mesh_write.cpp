// Our own mesh writers (docs/formats.md "Meshes"): Wavefront OBJ as text and
// PLY as binary little-endian. Both are deterministic byte for byte: the
// same mesh and comment always give the same file on every host.

#include <Eigen/Geometry>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parse.h"
#include "io/mesh.h"

namespace ts {

namespace {

// The shortest text that reads back to exactly `v` (std::to_chars without
// a precision): a float survives a write/read cycle bit for bit, and a
// coordinate built on a decimal lattice (2.43 m) is written as that decimal,
// not as 2.43000007. -0 is written as 0.
std::string float_text(float v) {
  if (v == 0.0f) return "0";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

// Throws unless every index names a vertex and every coordinate is finite:
// a writer must not produce a file that no reader accepts.
void check_mesh(const TriangleMesh& mesh) {
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k)
    if (!mesh.vertices[k].allFinite())
      throw Error("", "mesh vertex " + std::to_string(k) +
                          " has a non-finite coordinate");
  const long n = static_cast<long>(mesh.vertices.size());
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k)
    for (int c = 0; c < 3; ++c)
      if (mesh.triangles[k][c] < 0 || mesh.triangles[k][c] >= n)
        throw Error("", "mesh triangle " + std::to_string(k) +
                            " names vertex " +
                            std::to_string(mesh.triangles[k][c]) + " of " +
                            std::to_string(n));
}

// The comment split into lines (a multi-line comment stays a comment).
std::vector<std::string> comment_lines(const std::string& comment) {
  std::vector<std::string> lines;
  if (comment.empty()) return lines;
  std::istringstream in(comment);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

void put_le32(std::ostream& out, std::uint32_t v) {
  const char b[4] = {
      static_cast<char>(v & 0xff), static_cast<char>((v >> 8) & 0xff),
      static_cast<char>((v >> 16) & 0xff), static_cast<char>((v >> 24) & 0xff)};
  out.write(b, 4);
}

}  // namespace

std::vector<Eigen::Vector3f> vertex_normals(const TriangleMesh& mesh) {
  // Accumulated in double so the sum does not depend on float rounding of
  // many small terms more than it must; the order is the triangle order, so
  // the result is deterministic.
  std::vector<Eigen::Vector3d> sum(mesh.vertices.size(),
                                   Eigen::Vector3d::Zero());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a);  // |n| = 2 * area
    for (int k = 0; k < 3; ++k) sum[t[k]] += n;
  }
  std::vector<Eigen::Vector3f> normals(sum.size());
  for (std::size_t k = 0; k < sum.size(); ++k) {
    const double len = sum[k].norm();
    // 1e-30 m^2: below any real triangle, above the rounding of a
    // degenerate one.
    if (len > 1e-30)
      normals[k] = (sum[k] / len).cast<float>();
    else
      normals[k] = Eigen::Vector3f::UnitZ();
  }
  return normals;
}

void write_obj(std::ostream& out, const TriangleMesh& mesh,
               const std::string& comment) {
  check_mesh(mesh);
  for (const std::string& line : comment_lines(comment))
    out << "# " << line << '\n';
  out << "# vertices " << mesh.vertices.size() << " triangles "
      << mesh.triangles.size() << '\n';
  for (const Eigen::Vector3f& v : mesh.vertices)
    out << "v " << float_text(v.x()) << ' ' << float_text(v.y()) << ' '
        << float_text(v.z()) << '\n';
  // OBJ indices are 1-based.
  for (const Eigen::Vector3i& t : mesh.triangles)
    out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
}

void write_mesh_ply(std::ostream& out, const TriangleMesh& mesh,
                    const std::string& comment) {
  check_mesh(mesh);
  out << "ply\nformat binary_little_endian 1.0\n";
  for (const std::string& line : comment_lines(comment))
    out << "comment " << line << '\n';
  out << "element vertex " << mesh.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "property float nx\nproperty float ny\nproperty float nz\n"
      << "element face " << mesh.triangles.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  const std::vector<Eigen::Vector3f> normals = vertex_normals(mesh);
  const auto put_float = [&](float f) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    put_le32(out, bits);
  };
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
    for (int c = 0; c < 3; ++c) put_float(mesh.vertices[k][c]);
    for (int c = 0; c < 3; ++c) put_float(normals[k][c]);
  }
  for (const Eigen::Vector3i& t : mesh.triangles) {
    out.put(3);
    for (int c = 0; c < 3; ++c) put_le32(out, static_cast<std::uint32_t>(t[c]));
  }
}

void write_mesh(const std::string& path, const TriangleMesh& mesh,
                const std::string& comment) {
  const std::string ext = file_extension(path);
  if (ext != ".obj" && ext != ".ply")
    throw Error(
        path, "unknown mesh output type '" + ext + "', expected .obj or .ply");
  try {
    check_mesh(mesh);
  } catch (const Error& e) {
    throw Error(path, e.what());
  }
  write_atomic(path, [&](std::ostream& out) {
    if (ext == ".obj")
      write_obj(out, mesh, comment);
    else
      write_mesh_ply(out, mesh, comment);
  });
}

}  // namespace ts
